//! Keeping the arm on one posture from frame to frame. The placement picks, per target, the
//! best of a few discrete arm solutions (elbow out or down, wrist angles held or not); along
//! a path that choice can flip between neighbouring frames and throw the elbow across in one
//! frame. When the fresh solution jumps like that, the arm moves from the posture it had to
//! the new one over [`CROSSFADE_TIME`], ending before the hand's next notated target moment:
//! by a bridge (swivel and hand rotation interpolated, the hand part kept on its path) where
//! that is smooth, else by blending each segment along its shortest arc. A branch change
//! becomes a quick swing of the elbow and the hand is exactly placed when the notation says;
//! everywhere else the fresh solution is shown unchanged.

use std::f32::consts::{PI, TAU};

use crate::synth::arm::{ArmEnvironment, ArmPose, ArmRequest, ArmRig, solve_arm};
use crate::synth::place::hand_point::{PointRequest, place_hand_point_from};

/// How long a cross-fade between two arm solutions takes (s): 0.2 s, a quick but visible
/// swing of the elbow (a transition between signs is 0.2–0.6 s).
pub const CROSSFADE_TIME: f32 = 0.2;
/// An elbow moving this much further than its wrist from one frame to the next (m) has
/// jumped to another solution: 2 cm, more than an elbow moves in a frame at 30 fps in a
/// continuous reach except on a branch change (those move it 5–50 cm).
pub const ELBOW_JUMP: f32 = 0.02;

/// A warm-started placement that misses its point by more than this (m) is tried again from
/// cold: 1 mm, the touch accuracy the notation's contacts need.
pub const COLD_RETRY: f32 = 1e-3;

/// A move from one arm solution to another.
#[derive(Clone, Debug, PartialEq)]
struct Fade {
    /// The arm it started from.
    from: ArmPose,
    /// Time elapsed (s).
    elapsed: f32,
    /// How long it takes (s).
    length: f32,
    /// Once a bridge was not smooth, the rest of the move blends (switching back and forth
    /// between the two would itself jerk).
    blending: bool,
}

/// One arm's continuity state.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ArmContinuity {
    /// The fresh solution of the previous frame.
    fresh: Option<ArmPose>,
    /// The arm shown in the previous frame.
    shown: Option<ArmPose>,
    /// A cross-fade in progress.
    fade: Option<Fade>,
}

impl ArmContinuity {
    /// Whether a cross-fade is under way (the arm moves even if the hand's target does not).
    pub fn fading(&self) -> bool {
        self.fade.is_some()
    }

    /// Place `request`'s hand point for the next frame, `dt` seconds after the last, the
    /// hand's next notated target moment being `until_target` seconds away: a cross-fade ends
    /// by then, so the hand is exactly placed when the notation says.
    pub fn solve(
        &mut self,
        rig: &ArmRig,
        environment: &ArmEnvironment,
        request: &PointRequest,
        dt: f32,
        until_target: f32,
    ) -> ArmPose {
        let miss = |arm: &ArmPose| {
            (arm.wrist + arm.hand_rotation * request.hand_point).distance(request.target)
        };
        let mut fresh = place_hand_point_from(rig, environment, request, None);
        if self.fresh.is_some() && miss(&fresh) > COLD_RETRY {
            // The warm start can settle on held wrist angles that no longer place the point;
            // a cold solve may.
            let cold = place_hand_point_from(rig, environment, request, None);
            if miss(&cold) < miss(&fresh) {
                fresh = cold;
            }
        }
        if let (Some(before), Some(shown)) = (&self.fresh, &self.shown) {
            let elbow = fresh.elbow.distance(before.elbow);
            let wrist = fresh.wrist.distance(before.wrist);
            let length = CROSSFADE_TIME.min(until_target);
            if elbow - wrist > ELBOW_JUMP && length > dt {
                self.fade = Some(Fade {
                    from: *shown,
                    elapsed: 0.0,
                    length,
                    blending: false,
                });
            }
        }
        let previous_shown = self.shown;
        let shown = match &mut self.fade {
            Some(fade) => {
                fade.elapsed += dt;
                let u = (fade.elapsed / fade.length).clamp(0.0, 1.0);
                let w = u * u * (3.0 - 2.0 * u);
                let arm = if u >= 1.0 {
                    fresh
                } else if fade.blending {
                    blend(&fade.from, &fresh, w)
                } else {
                    let bridged = bridge(rig, environment, request, &fade.from, &fresh, w);
                    let smooth = previous_shown.is_none_or(|before| {
                        bridged.elbow.distance(before.elbow) - bridged.wrist.distance(before.wrist)
                            <= ELBOW_JUMP
                    });
                    // The bridge keeps the hand part on its path; where it cannot do so
                    // smoothly, the rest of the move blends segment by segment.
                    if smooth && miss(&bridged) <= miss(&fresh) + BRIDGE_SLACK {
                        bridged
                    } else {
                        fade.blending = true;
                        blend(&fade.from, &fresh, w)
                    }
                };
                if u >= 1.0 {
                    self.fade = None;
                }
                arm
            }
            None => fresh,
        };
        self.fresh = Some(fresh);
        self.shown = Some(shown);
        shown
    }
}

/// The arm `w` of the way from solution `a` to `b` with the hand part kept on its target:
/// swivel and hand rotation interpolated, the arm solved for them (the clearance search off,
/// so the swivel is the one asked for), asking again for the rotation the wrist reached until
/// the point sits.
fn bridge(
    rig: &ArmRig,
    environment: &ArmEnvironment,
    request: &PointRequest,
    a: &ArmPose,
    b: &ArmPose,
    w: f32,
) -> ArmPose {
    let free = ArmEnvironment {
        torso: None,
        head: None,
        ..*environment
    };
    let rotation = a.hand_rotation.slerp(b.hand_rotation, w).normalize();
    let mut arm_request = ArmRequest {
        wrist: request.target - rotation * request.hand_point,
        hand_rotation: Some(rotation),
        swivel: Some(a.swivel + wrap(b.swivel - a.swivel) * w),
        use_clavicle: true,
    };
    let miss = |arm: &ArmPose| {
        (arm.wrist + arm.hand_rotation * request.hand_point).distance(request.target)
    };
    let mut arm = solve_arm(rig, &free, &arm_request);
    for _ in 0..BRIDGE_ROUNDS {
        if miss(&arm) < BRIDGE_TOLERANCE {
            break;
        }
        arm_request.hand_rotation = Some(arm.hand_rotation);
        arm_request.wrist = request.target - arm.hand_rotation * request.hand_point;
        arm = solve_arm(rig, &free, &arm_request);
    }
    arm.orientation_error = arm.hand_rotation.angle_between(request.hand_rotation);
    arm
}

/// Rounds of "ask for the rotation the wrist reached" in a bridge; they converge
/// geometrically when the reached rotation is itself reachable.
const BRIDGE_ROUNDS: usize = 4;
/// A bridged hand point is placed once this close to its target (m): 0.01 mm.
const BRIDGE_TOLERANCE: f32 = 1e-5;
/// A bridge may place the hand part this much worse than the fresh solution (m): 1 mm.
const BRIDGE_SLACK: f32 = 1e-3;

/// `a` turned `w` of the way to `b`, segment by segment (the hand part may leave its target
/// for the moment).
fn blend(a: &ArmPose, b: &ArmPose, w: f32) -> ArmPose {
    let lerp = |x: f32, y: f32| x + (y - x) * w;
    ArmPose {
        clavicle_rotation: a.clavicle_rotation.slerp(b.clavicle_rotation, w),
        shoulder: a.shoulder.lerp(b.shoulder, w),
        elbow: a.elbow.lerp(b.elbow, w),
        wrist: a.wrist.lerp(b.wrist, w),
        shoulder_rotation: a.shoulder_rotation.slerp(b.shoulder_rotation, w),
        elbow_flexion: lerp(a.elbow_flexion, b.elbow_flexion),
        forearm_rotation: a.forearm_rotation.slerp(b.forearm_rotation, w),
        hand_rotation: a.hand_rotation.slerp(b.hand_rotation, w),
        pronation: lerp(a.pronation, b.pronation),
        wrist_flexion: lerp(a.wrist_flexion, b.wrist_flexion),
        wrist_deviation: lerp(a.wrist_deviation, b.wrist_deviation),
        swivel: a.swivel + wrap(b.swivel - a.swivel) * w,
        shortfall: a.shortfall.max(b.shortfall),
        orientation_error: a.orientation_error.max(b.orientation_error),
        constraints_violated: a.constraints_violated || b.constraints_violated,
    }
}

fn wrap(angle: f32) -> f32 {
    (angle + PI).rem_euclid(TAU) - PI
}
