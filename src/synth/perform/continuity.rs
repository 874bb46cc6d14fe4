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

use glam::{Quat, Vec3};

use super::clearance::SOLVED_WRIST_PUSH;
use crate::synth::arm::{ArmEnvironment, ArmPose, ArmRequest, ArmRig, solve_arm};
use crate::synth::place::hand_point::PointRequest;

/// How long a cross-fade between two arm solutions takes (s): 0.2 s, a quick but visible
/// swing of the elbow (a transition between signs is 0.2–0.6 s).
pub const CROSSFADE_TIME: f32 = 0.2;
/// An elbow moving this much further than its wrist from one frame to the next (m) has
/// jumped to another solution: 2 cm, more than an elbow moves in a frame at 30 fps in a
/// continuous reach except on a branch change (those move it 5–50 cm).
pub const ELBOW_JUMP: f32 = 0.02;

/// A hand turning this much further than its wanted rotation from one frame to the next
/// (rad) has jumped to another solution: 10°, more than a notated rotation turns the hand
/// in a frame at 30 fps (45° in a 0.3 s stroke peaks near 6°), while a point solve switching
/// between its held wrist angles turns it 20–170° at once, often about a fingertip that
/// stays put, so that the elbow need not jump.
pub const HAND_TURN_JUMP: f32 = 10.0 * PI / 180.0;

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
    /// The far ends' signs, kept from frame to frame.
    ends: Ends,
    /// The hand rotation the last bridge asked for.
    asked: Option<Quat>,
}

/// The far end of each rotation a cross-fade interpolates, as last used: a rotation is a
/// quaternion up to sign, and the shortest arc from the start flips its direction when the
/// two are about half a turn apart, so a fresh solution moving a little could throw the
/// fade's mid-point across to the other side (NGT VERJAARDAGSFEEST's hand turned 177° in one
/// frame half-way through a bridge). Each frame's far end is taken with the sign nearest
/// the previous frame's, so the arc moves with it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Ends {
    clavicle: Option<Quat>,
    shoulder: Option<Quat>,
    wrist: Option<Quat>,
    hand: Option<Quat>,
    /// The swivel's change (radians), likewise kept within half a turn of the last one.
    swivel: Option<f32>,
}

impl Ends {
    /// `to` with the sign of the far end last used in `slot` (or, the first time, of the
    /// shortest arc from `from`); recorded as the new far end.
    fn rotation(slot: &mut Option<Quat>, from: Quat, to: Quat) -> Quat {
        let reference = slot.unwrap_or(from);
        let to = if reference.dot(to) < 0.0 { -to } else { to };
        *slot = Some(to);
        to
    }

    /// The swivel change from `from` to `to` nearest the last one used (the shortest the
    /// first time).
    fn swivel(&mut self, from: f32, to: f32) -> f32 {
        let shortest = wrap(to - from);
        let delta = self
            .swivel
            .map_or(shortest, |last| last + wrap(shortest - last));
        self.swivel = Some(delta);
        delta
    }
}

/// The great-circle arc from `a` to `b` as signed, `w` of the way (glam's `slerp` takes the
/// shorter arc, which [`Ends`] has already chosen at the fade's start).
fn arc(a: Quat, b: Quat, w: f32) -> Quat {
    let theta = a.dot(b).clamp(-1.0, 1.0).acos();
    let sin = theta.sin();
    if sin < 1e-4 {
        // The two ends coincide (or are a full turn apart, where any arc will do).
        return a.slerp(b, w);
    }
    ((a * (((1.0 - w) * theta).sin() / sin)) + b * ((w * theta).sin() / sin)).normalize()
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
    /// The hand rotation asked for in the previous frame.
    wanted: Option<Quat>,
}

impl ArmContinuity {
    /// Whether a cross-fade is under way (the arm moves even if the hand's target does not).
    pub fn fading(&self) -> bool {
        self.fade.is_some()
    }

    /// The arm to show for the next frame, `dt` seconds after the last, given `fresh`, this
    /// frame's own placement of `request` (`place_hand_point_from`, cold), the hand's next
    /// notated target moment being `until_target` seconds away: a cross-fade ends by then,
    /// so the hand is exactly placed when the notation says. `keep_out(arm)` is the move
    /// that takes an arm's hand out of the body's keep-out zones (`clearance.rs`), which the
    /// fresh solution has made: a cross-fade between two solutions clear of the head can
    /// still turn the palm into it (NGT KAST's fists under the chin, 29 mm), and is moved
    /// out that much.
    #[allow(clippy::too_many_arguments)]
    pub fn solve(
        &mut self,
        rig: &ArmRig,
        environment: &ArmEnvironment,
        request: &PointRequest,
        fresh: ArmPose,
        dt: f32,
        until_target: f32,
        keep_out: impl Fn(&ArmPose) -> Vec3,
    ) -> ArmPose {
        let miss = |arm: &ArmPose| {
            (arm.wrist + arm.hand_rotation * request.hand_point).distance(request.target)
        };
        if let (Some(before), Some(shown)) = (&self.fresh, &self.shown) {
            let elbow = fresh.elbow.distance(before.elbow);
            let wrist = fresh.wrist.distance(before.wrist);
            let turn = fresh.hand_rotation.angle_between(before.hand_rotation)
                - self
                    .wanted
                    .map_or(0.0, |w| w.angle_between(request.hand_rotation));
            let length = CROSSFADE_TIME.min(until_target);
            if (elbow - wrist > ELBOW_JUMP || turn > HAND_TURN_JUMP) && length > dt {
                self.fade = Some(Fade {
                    from: *shown,
                    elapsed: 0.0,
                    length,
                    blending: false,
                    ends: Ends::default(),
                    asked: None,
                });
            }
        }
        let previous_shown = self.shown;
        let shown = match &mut self.fade {
            Some(fade) => {
                fade.elapsed += dt;
                let smoothstep = |fade: &Fade| {
                    let u = (fade.elapsed / fade.length).clamp(0.0, 1.0);
                    u * u * (3.0 - 2.0 * u)
                };
                let mut bridged = None;
                if !fade.blending && fade.elapsed < fade.length {
                    let (arm, asked) = bridge(
                        rig,
                        environment,
                        request,
                        &fade.from,
                        &fresh,
                        smoothstep(fade),
                        &mut fade.ends,
                    );
                    // Smooth: the elbow moves with the wrist, and the hand turns no more than
                    // the rotation asked for does (the arm solve can split an unreachable
                    // rotation into quite another reachable one from one frame to the next:
                    // NGT VERJAARDAGSFEEST turned 177° half-way through a bridge).
                    let asked_before = fade.asked.unwrap_or(fade.from.hand_rotation);
                    let smooth = previous_shown.is_none_or(|before| {
                        arm.elbow.distance(before.elbow) - arm.wrist.distance(before.wrist)
                            <= ELBOW_JUMP
                            && arm.hand_rotation.angle_between(before.hand_rotation)
                                <= asked.angle_between(asked_before) + HAND_TURN_JUMP
                    });
                    fade.asked = Some(asked);
                    // The bridge keeps the hand part on its path; where it cannot do so
                    // smoothly, the rest of the move blends segment by segment.
                    if smooth && miss(&arm) <= miss(&fresh) + BRIDGE_SLACK {
                        bridged = Some(arm);
                    } else {
                        fade.blending = true;
                        // From the arm last shown: a blend from the fade's start is another
                        // arm than the bridge at the same progress (switching to it turned
                        // NGT VERJAARDAGSFEEST's hand 116° in one frame).
                        if let Some(before) = previous_shown.filter(|_| fade.elapsed > dt) {
                            fade.length -= fade.elapsed - dt;
                            fade.elapsed = dt;
                            fade.from = before;
                            fade.ends = Ends::default();
                        }
                    }
                }
                let arm = match bridged {
                    Some(arm) => kept_out(rig, environment, request, arm, &keep_out),
                    None if fade.elapsed < fade.length => {
                        let w = smoothstep(fade);
                        let arm = blend(rig, &fade.from, &fresh, w, &mut fade.ends);
                        kept_out(rig, environment, request, arm, &keep_out)
                    }
                    None => fresh,
                };
                if fade.elapsed >= fade.length {
                    self.fade = None;
                }
                arm
            }
            None => fresh,
        };
        self.fresh = Some(fresh);
        self.shown = Some(shown);
        self.wanted = Some(request.hand_rotation);
        shown
    }
}

/// The arm `w` of the way from solution `a` to `b` with the hand part kept on its target:
/// swivel and hand rotation interpolated, the arm solved for them (the swivel moved only as
/// far as keeps the arm out of the torso and head: with the clearance off, elbows swung
/// through the chest between solutions, NGT BIJVOORBEELD's arm 32 mm deep at 60 fps), asking
/// again for the rotation the wrist reached until the point sits; and the interpolated hand
/// rotation it first asked for.
fn bridge(
    rig: &ArmRig,
    environment: &ArmEnvironment,
    request: &PointRequest,
    a: &ArmPose,
    b: &ArmPose,
    w: f32,
    ends: &mut Ends,
) -> (ArmPose, Quat) {
    let to = Ends::rotation(&mut ends.hand, a.hand_rotation, b.hand_rotation);
    let rotation = arc(a.hand_rotation, to, w);
    let mut arm_request = ArmRequest {
        wrist: request.target - rotation * request.hand_point,
        hand_rotation: Some(rotation),
        swivel: Some(a.swivel + ends.swivel(a.swivel, b.swivel) * w),
        use_clavicle: true,
    };
    let miss = |arm: &ArmPose| {
        (arm.wrist + arm.hand_rotation * request.hand_point).distance(request.target)
    };
    let mut arm = solve_arm(rig, environment, &arm_request);
    for _ in 0..BRIDGE_ROUNDS {
        if miss(&arm) < BRIDGE_TOLERANCE {
            break;
        }
        arm_request.hand_rotation = Some(arm.hand_rotation);
        arm_request.wrist = request.target - arm.hand_rotation * request.hand_point;
        arm = solve_arm(rig, environment, &arm_request);
    }
    arm.orientation_error = arm.hand_rotation.angle_between(request.hand_rotation);
    (arm, rotation)
}

/// `arm`, or where its hand intrudes into the keep-out zones by more than
/// [`SOLVED_WRIST_PUSH`], the arm with its hand moved out by that much (its wrist moved, its
/// rotation and swivel kept, as far as the solve reaches them), if that takes it further out.
/// The orientation error is against `request`'s rotation.
fn kept_out(
    rig: &ArmRig,
    environment: &ArmEnvironment,
    request: &PointRequest,
    arm: ArmPose,
    keep_out: &impl Fn(&ArmPose) -> Vec3,
) -> ArmPose {
    let push = keep_out(&arm);
    if push.length() <= SOLVED_WRIST_PUSH {
        return arm;
    }
    let mut moved = solve_arm(
        rig,
        environment,
        &ArmRequest {
            wrist: arm.wrist + push,
            hand_rotation: Some(arm.hand_rotation),
            swivel: Some(arm.swivel),
            use_clavicle: true,
        },
    );
    moved.orientation_error = moved.hand_rotation.angle_between(request.hand_rotation);
    if keep_out(&moved).length() < push.length() {
        moved
    } else {
        arm
    }
}

/// Rounds of "ask for the rotation the wrist reached" in a bridge; they converge
/// geometrically when the reached rotation is itself reachable.
const BRIDGE_ROUNDS: usize = 4;
/// A bridged hand point is placed once this close to its target (m): 0.01 mm.
const BRIDGE_TOLERANCE: f32 = 1e-5;
/// A bridge may place the hand part this much worse than the fresh solution (m): 1 mm.
const BRIDGE_SLACK: f32 = 1e-3;

/// `a` turned `w` of the way to `b`, joint by joint in the arm's own degrees of freedom (the
/// hand part may leave its target for the moment): the clavicle and the upper arm along their
/// shortest arcs, the elbow's flexion about the avatar's hinge and the forearm's twist as
/// scalars, the wrist's own rotation along its shortest arc. Slerping the forearm's world
/// rotation instead took the elbow off its hinge mid-way (3–45° of abduction the avatar's
/// limits forbid, NGT KLACHTEN). Positions follow from the rotations.
fn blend(rig: &ArmRig, a: &ArmPose, b: &ArmPose, w: f32, ends: &mut Ends) -> ArmPose {
    let lerp = |x: f32, y: f32| x + (y - x) * w;
    let along = |slot: &mut Option<Quat>, from: Quat, to: Quat| {
        arc(from, Ends::rotation(slot, from, to), w)
    };
    let clavicle_rotation = along(&mut ends.clavicle, a.clavicle_rotation, b.clavicle_rotation);
    let shoulder = rig.sternoclavicular + clavicle_rotation * (rig.shoulder - rig.sternoclavicular);
    let shoulder_rotation = along(&mut ends.shoulder, a.shoulder_rotation, b.shoulder_rotation);
    let elbow_flexion = lerp(a.elbow_flexion, b.elbow_flexion);
    let pronation = lerp(a.pronation, b.pronation);
    let flexed = shoulder_rotation * Quat::from_axis_angle(rig.rest.hinge_axis, elbow_flexion);
    let forearm_rotation = (flexed * rig.hand_rest.twist(pronation)).normalize();
    let wrist_local = |arm: &ArmPose| arm.forearm_rotation.conjugate() * arm.hand_rotation;
    let wrist_rotation = along(&mut ends.wrist, wrist_local(a), wrist_local(b));
    let elbow = shoulder + shoulder_rotation * rig.rest.upper_arm_axis * rig.lengths.upper_arm;
    ArmPose {
        clavicle_rotation,
        shoulder,
        elbow,
        wrist: elbow + flexed * rig.rest.forearm_axis * rig.lengths.forearm,
        shoulder_rotation,
        elbow_flexion,
        forearm_rotation,
        hand_rotation: (forearm_rotation * wrist_rotation).normalize(),
        pronation,
        wrist_flexion: lerp(a.wrist_flexion, b.wrist_flexion),
        wrist_deviation: lerp(a.wrist_deviation, b.wrist_deviation),
        swivel: a.swivel + ends.swivel(a.swivel, b.swivel) * w,
        shortfall: a.shortfall.max(b.shortfall),
        orientation_error: a.orientation_error.max(b.orientation_error),
        constraints_violated: a.constraints_violated || b.constraints_violated,
    }
}

fn wrap(angle: f32) -> f32 {
    (angle + PI).rem_euclid(TAU) - PI
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::default_avatar;
    use crate::synth::Side;
    use crate::synth::rig::{arm_environment, arm_rig};
    use glam::Vec3;

    /// Two solutions for one wrist target and hand rotation, elbow down and elbow out: the
    /// two ends of a branch change.
    fn two_branches(rig: &ArmRig, environment: &ArmEnvironment) -> (ArmPose, ArmPose) {
        let free = ArmEnvironment {
            torso: None,
            head: None,
            ..*environment
        };
        let request = |swivel: f32| ArmRequest {
            wrist: Vec3::new(-0.12, 1.3, 0.3),
            hand_rotation: Some(Quat::from_rotation_x(-1.2) * Quat::from_rotation_y(0.6)),
            swivel: Some(swivel),
            use_clavicle: true,
        };
        (
            solve_arm(rig, &free, &request(0.2)),
            solve_arm(rig, &free, &request(1.6)),
        )
    }

    #[test]
    fn a_blend_starts_and_ends_on_its_two_solutions() {
        let avatar = default_avatar();
        let rig = arm_rig(&avatar, Side::Right).unwrap();
        let (a, b) = two_branches(&rig, &arm_environment(&avatar));
        for (w, end) in [(0.0, &a), (1.0, &b)] {
            let arm = blend(&rig, &a, &b, w, &mut Ends::default());
            for (got, want) in [
                (arm.shoulder, end.shoulder),
                (arm.elbow, end.elbow),
                (arm.wrist, end.wrist),
            ] {
                assert!(got.distance(want) < 1e-4, "{got} vs {want} at w = {w}");
            }
            for (got, want) in [
                (arm.forearm_rotation, end.forearm_rotation),
                (arm.hand_rotation, end.hand_rotation),
            ] {
                assert!(got.angle_between(want) < 1e-3, "at w = {w}");
            }
        }
    }

    /// The elbow is a hinge with a twist: blended mid-way it stays within the avatar's elbow
    /// limits (no abduction). Slerping the forearm's world rotation put it 3–45° past them.
    #[test]
    fn a_blended_elbow_stays_a_hinge() {
        let avatar = default_avatar();
        let rig = arm_rig(&avatar, Side::Right).unwrap();
        let (a, b) = two_branches(&rig, &arm_environment(&avatar));
        let elbow = |arm: &ArmPose| arm.shoulder_rotation.conjugate() * arm.forearm_rotation;
        let limits = &rig.hand_rest.forearm;
        assert!(limits.excess(elbow(&a)) < 1e-3 && limits.excess(elbow(&b)) < 1e-3);
        assert!(a.elbow.distance(b.elbow) > 0.1, "two distinct branches");
        for step in 1..10 {
            let arm = blend(&rig, &a, &b, step as f32 / 10.0, &mut Ends::default());
            assert!(
                limits.excess(elbow(&arm)) < 1e-3,
                "{:.1}° past the elbow's limits at w = {}",
                limits.excess(elbow(&arm)).to_degrees(),
                step as f32 / 10.0
            );
        }
    }
}
