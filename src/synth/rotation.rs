//! The rotation channel of a ball joint (Kennaway 2001): the joint moves along the 1-D
//! great-circle path (slerp) from where it was to where it should be, with its progress
//! along that path driven by the same damped controller as every other channel.
//!
//! When the target changes mid-move the path is re-planned from the current orientation.
//! To keep the angular velocity continuous too, the velocity component along the new path
//! seeds the path's controller and the component across it goes to a small residual
//! rotation that its own controller brings back to zero:
//! `q(t) = exp(δ(t)) · exp(s(t)·a) · q₀`, with `a` the path axis, `s` the angle along the path
//! and `δ` the residual rotation vector (all in world axes).

use glam::{Quat, Vec3};

use super::controller::{ScalarState, StepCoefficients, VectorState};
use crate::numeric::axis_angle;

/// Path angles below this (radians, ≈ 0.00006°) count as "already there": the axis of such
/// a rotation is numerically meaningless.
const NEGLIGIBLE_ANGLE: f32 = 1e-6;

/// A ball joint's orientation channel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotationChannel {
    start: Quat,
    target: Quat,
    axis: Vec3,
    path_angle: f32,
    along: ScalarState,
    residual: VectorState,
}

impl RotationChannel {
    /// A channel resting at `orientation`.
    pub fn at_rest(orientation: Quat) -> Self {
        let q = orientation.normalize();
        RotationChannel {
            start: q,
            target: q,
            axis: Vec3::X,
            path_angle: 0.0,
            along: ScalarState::default(),
            residual: VectorState::default(),
        }
    }

    /// The current orientation.
    pub fn orientation(&self) -> Quat {
        let on_path = Quat::from_axis_angle(self.axis, self.along.position) * self.start;
        (Quat::from_scaled_axis(self.residual.position) * on_path).normalize()
    }

    /// The orientation the channel is heading for.
    pub fn target(&self) -> Quat {
        self.target
    }

    /// The angle still to go to the target, in radians.
    pub fn remaining_angle(&self) -> f32 {
        self.orientation().angle_between(self.target)
    }

    /// The current angular velocity in world axes (rad/s), exactly:
    /// `ω = J(δ)·δ̇ + R(δ)·a·ṡ` with `J` the left Jacobian of the rotation-vector map.
    pub fn angular_velocity(&self) -> Vec3 {
        let delta = self.residual.position;
        let along = Quat::from_scaled_axis(delta) * (self.axis * self.along.velocity);
        along + left_jacobian_times(delta, self.residual.velocity)
    }

    /// Head for a new orientation, re-planning the path from the current state with no jump
    /// in orientation or angular velocity.
    pub fn set_target(&mut self, target: Quat) {
        let current = self.orientation();
        let omega = self.angular_velocity();
        let mut target = target.normalize();
        let mut delta = target * current.conjugate();
        if delta.w < 0.0 {
            // Keep the target in the current orientation's hemisphere: the short way round.
            delta = -delta;
            target = -target;
        }
        let (axis, angle) = axis_angle(delta);
        let (axis, angle) = if angle < NEGLIGIBLE_ANGLE || !axis.is_finite() {
            (omega.try_normalize().unwrap_or(Vec3::X), 0.0)
        } else {
            (axis, angle)
        };
        let along_speed = omega.dot(axis);
        self.start = current;
        self.target = target;
        self.axis = axis;
        self.path_angle = angle;
        self.along = ScalarState {
            position: 0.0,
            velocity: along_speed,
        };
        self.residual = VectorState {
            position: Vec3::ZERO,
            velocity: omega - axis * along_speed,
        };
    }

    /// Advance one controller step towards the target.
    pub fn step(&mut self, coeffs: &StepCoefficients) {
        self.along.step(self.path_angle, coeffs);
        self.residual.step(Vec3::ZERO, coeffs);
    }
}

/// `J_l(φ)·v` for the left Jacobian of SO(3):
/// `J = I + (1 − cos θ)/θ² [φ]× + (θ − sin θ)/θ³ [φ]×²`, with its series near θ = 0.
fn left_jacobian_times(phi: Vec3, v: Vec3) -> Vec3 {
    let theta2 = phi.length_squared();
    let (c1, c2) = if theta2 < 1e-8 {
        (0.5 - theta2 / 24.0, 1.0 / 6.0 - theta2 / 120.0)
    } else {
        let theta = theta2.sqrt();
        (
            (1.0 - theta.cos()) / theta2,
            (theta - theta.sin()) / (theta2 * theta),
        )
    };
    let pv = phi.cross(v);
    v + pv * c1 + phi.cross(pv) * c2
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synth::controller::ControllerParams;

    fn numeric_angular_velocity(channel: &RotationChannel, time_constant: f32, dt: f32) -> Vec3 {
        let mut next = *channel;
        let p = ControllerParams::new(time_constant, 1.0).unwrap();
        next.step(&p.step(dt).unwrap());
        let d = next.orientation() * channel.orientation().conjugate();
        let d = if d.w < 0.0 { -d } else { d };
        d.to_scaled_axis() / dt
    }

    #[test]
    fn reaches_the_target_along_one_great_circle() {
        let target = Quat::from_rotation_y(1.2) * Quat::from_rotation_x(0.4);
        let mut ch = RotationChannel::at_rest(Quat::IDENTITY);
        ch.set_target(target);
        let c = ControllerParams::critical_for_duration(0.3)
            .unwrap()
            .step(1.0 / 60.0)
            .unwrap();
        let (axis, _) = target.to_axis_angle();
        for _ in 0..60 {
            ch.step(&c);
            let (a, angle) = ch.orientation().to_axis_angle();
            if angle > 1e-3 {
                assert!(a.dot(axis) > 0.9999, "off the slerp path");
            }
        }
        assert!(ch.remaining_angle() < 1e-3);
    }

    #[test]
    fn angular_velocity_formula_matches_finite_differences() {
        let params = ControllerParams::new(0.06, 1.0).unwrap();
        let c = params.step(1.0 / 30.0).unwrap();
        let mut ch = RotationChannel::at_rest(Quat::IDENTITY);
        ch.set_target(Quat::from_rotation_z(1.5));
        for _ in 0..4 {
            ch.step(&c);
        }
        ch.set_target(Quat::from_rotation_x(-1.0));
        for _ in 0..2 {
            ch.step(&c);
        }
        let analytic = ch.angular_velocity();
        let numeric = numeric_angular_velocity(&ch, 0.06, 1e-4);
        assert!(
            (analytic - numeric).length() < 2e-2 * analytic.length().max(1.0),
            "{analytic} vs {numeric}"
        );
    }

    #[test]
    fn retargeting_mid_move_keeps_orientation_and_velocity() {
        let c = ControllerParams::new(0.05, 1.0)
            .unwrap()
            .step(1.0 / 60.0)
            .unwrap();
        let mut ch = RotationChannel::at_rest(Quat::IDENTITY);
        ch.set_target(Quat::from_rotation_y(1.0));
        for _ in 0..5 {
            ch.step(&c);
        }
        let (q, w) = (ch.orientation(), ch.angular_velocity());
        ch.set_target(Quat::from_rotation_x(1.0));
        assert!(ch.orientation().angle_between(q) < 1e-5);
        assert!((ch.angular_velocity() - w).length() < 1e-4);
        for _ in 0..120 {
            ch.step(&c);
        }
        assert!(ch.remaining_angle() < 1e-3);
    }

    #[test]
    fn goes_the_short_way_round() {
        let mut ch = RotationChannel::at_rest(Quat::IDENTITY);
        // 350° about Y is −10° the short way.
        ch.set_target(Quat::from_rotation_y(350f32.to_radians()));
        assert!((ch.path_angle - 10f32.to_radians()).abs() < 1e-4);
    }
}
