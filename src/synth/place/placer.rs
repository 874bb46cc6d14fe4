//! The [`Placer`]: one avatar's arms and hands, ready to resolve postures and solve arms.

use std::cell::RefCell;

use glam::{Quat, Vec3};

use super::config::{self, Mirror};
use super::hand_frames::{HandFrames, HandJoints};
use super::hand_point::{PointRequest, place_hand_point_from, wrist_friendly_offset};
use super::nudge::{Nudge, PairMoves};
use super::orient::{self, OrientationDefaults};
use super::parts::HandPart;
use super::placements::{Key, Recent};
use super::posture::write_arm;
use super::shapes::{ShapeCache, ShapeRequest, unperformed};
use super::state::{HandState, PlaceWarning, ResolvedPosture};
use crate::avatar::{Avatar, Pose};
use crate::metrics::Capsule;
use crate::phonology::{HandConfig, Handshape, Posture, SignFlags};
use crate::synth::WarningKind;
use crate::synth::arm::solve::REACH_TOLERANCE;
use crate::synth::arm::{ArmEnvironment, ArmPose, ArmRig};
use crate::synth::handshape::{HandGeometry, HandPose};
use crate::synth::head_zone::{HandAt, HeadZone};
use crate::synth::orientation::HandFrame;
use crate::synth::rig::{RigError, arm_environment, arm_rig, hand_geometry};
use crate::synth::side::Side;

/// One arm and hand of the avatar, as the kernels see it.
#[derive(Clone, Debug)]
pub(super) struct Limb {
    pub rig: ArmRig,
    pub geometry: HandGeometry,
    pub frame: HandFrame,
    pub joints: HandJoints,
    /// The forearm's radius at the wrist (m), for keeping the wrist out of the torso.
    pub wrist_radius: f32,
    /// The head as this hand keeps out of it.
    pub head: Option<HeadZone>,
}

/// Whether a posture starts a sign or is where one of its movements ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PostureKind {
    /// A sign's initial posture: taken as written when it notates a handshape and a location.
    Start,
    /// A target posture (`tgt_motion`): it notates only what changes.
    Target,
}

/// Resolves postures on one avatar for a signer with a given dominant hand, solves the arms
/// for them and writes them into poses. It caches solved handshapes (so a sign re-synthesized
/// on every keystroke pays nothing for shapes already seen) and remembers locations tagged
/// for co-reference (`def_locname`) until [`Placer::forget_names`].
#[derive(Clone, Debug)]
pub struct Placer {
    dominant: Side,
    limbs: [Limb; 2],
    pub(super) environment: ArmEnvironment,
    shapes: ShapeCache,
    /// Recent postures' arm placements (interior: postures are placed through `&self`).
    placements: RefCell<Recent<(f32, ArmPose)>>,
    /// Recent places' nudges for the hand's turn (`nudge.rs`), the same way.
    pub(super) nudges: RefCell<Recent<Option<Nudge>>>,
    /// Recent pairs' nudges (`nudge.rs`), by both hands' requests.
    pub(super) pair_nudges: RefCell<Recent<PairMoves, (Key, Key)>>,
    pub(super) names: Vec<(String, NamedPlace)>,
}

/// A tagged location: what each hand had there.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct NamedPlace {
    pub dominant: Spot,
    pub nondominant: Option<Spot>,
}

/// What one hand aims at: its part, the spot for it, and whether contact is notated.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Aim {
    pub part: HandPart,
    pub spot: Spot,
    pub contact: bool,
    /// Whether the spot may move out of the torso when the wrist would be inside it: a
    /// place near the body that is not a touch, and the first hand of a pair or a base
    /// (the other hand follows it, so the hands still meet). Not a hand on the other hand.
    pub movable: bool,
    /// Whether the notation places the hand against the other hand: on it, or the two in a
    /// constellation.
    pub with_other_hand: bool,
    /// Whether the notation asks the hand to be close to the body there: moving the spot
    /// out then misses that contact.
    pub body_contact: bool,
}

/// A resolved target without the hand: where and how far.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Spot {
    pub target: Vec3,
    pub approach: Vec3,
    pub distance: f32,
    pub label: String,
}

impl Placer {
    /// A placer for `avatar` with `dominant` as the signer's dominant hand.
    pub fn new(avatar: &Avatar, dominant: Side) -> Result<Placer, RigError> {
        let limb = |side: Side| -> Result<Limb, RigError> {
            let geometry = hand_geometry(avatar, side)?;
            Ok(Limb {
                rig: arm_rig(avatar, side)?,
                frame: HandFrame::at_rest(&geometry, side),
                geometry,
                joints: HandJoints::new(avatar, side)?,
                wrist_radius: crate::metrics::body::forearm_wrist_radius(avatar, side)
                    .unwrap_or(arm_rig(avatar, side)?.forearm_radius),
                head: HeadZone::new(avatar, side)?,
            })
        };
        Ok(Placer {
            dominant,
            limbs: [limb(Side::Left)?, limb(Side::Right)?],
            environment: arm_environment(avatar),
            shapes: ShapeCache::default(),
            placements: RefCell::default(),
            nudges: RefCell::default(),
            pair_nudges: RefCell::default(),
            names: Vec::new(),
        })
    }

    /// The signer's dominant hand.
    pub fn dominant_side(&self) -> Side {
        self.dominant
    }

    /// How many solved handshapes are cached.
    pub fn cached_shapes(&self) -> usize {
        self.shapes.count()
    }

    /// Forget the locations tagged for co-reference (at the start of a new utterance).
    pub fn forget_names(&mut self) {
        self.names.clear();
    }

    pub(super) fn limb(&self, side: Side) -> &Limb {
        match side {
            Side::Left => &self.limbs[0],
            Side::Right => &self.limbs[1],
        }
    }

    /// Whether the notation's directions and sides are mirrored (a left-dominant signer).
    pub(super) fn left_dominant(&self) -> bool {
        self.dominant == Side::Left
    }

    /// Resolve `posture`, the start of a sign with `flags`, `previous` being the posture
    /// before it in the same performance (for hold-over, and for what a sequence's next sign
    /// does not notate).
    pub fn resolve(
        &mut self,
        avatar: &Avatar,
        previous: Option<&ResolvedPosture>,
        posture: &Posture,
        flags: &SignFlags,
    ) -> ResolvedPosture {
        super::resolve::resolve(self, avatar, previous, posture, flags, PostureKind::Start)
    }

    /// Resolve `posture`, where a movement of a sign with `flags` ends (a `tgt_motion`'s),
    /// from `previous`, the posture the movement leaves: what the target does not notate
    /// (an orientation, the location) stays as it was there.
    pub fn resolve_target(
        &mut self,
        avatar: &Avatar,
        previous: Option<&ResolvedPosture>,
        posture: &Posture,
        flags: &SignFlags,
    ) -> ResolvedPosture {
        super::resolve::resolve(self, avatar, previous, posture, flags, PostureKind::Target)
    }

    /// Shape, turn and frame one hand for `config`: the handshape from the cache (`copy` is
    /// the other hand's pose, for the `nondominant` handshape), the wanted rotation with
    /// defaults for what the notation leaves out.
    pub(super) fn shape_hand(
        &mut self,
        side: Side,
        config: &HandConfig,
        copy: Option<&HandPose>,
        warnings: &mut Vec<PlaceWarning>,
    ) -> (HandPose, HandFrames, Quat) {
        let limb = self.limb(side).clone();
        let skipped = unperformed(config);
        if !skipped.is_empty() {
            warnings.push(PlaceWarning::hand(
                WarningKind::Unsupported,
                side,
                format!("the handshape is posed without `{}`", skipped.join("`, `")),
            ));
        }
        let pose = if config.handshape == Some(Handshape::Nondominant) {
            match copy {
                Some(pose) => *pose,
                None => {
                    warnings.push(PlaceWarning::hand(
                        WarningKind::Location,
                        side,
                        "the handshape copies the other hand's, but the other hand has none here; a flat hand is used",
                    ));
                    self.solve_shape(side, &HandConfig::default(), &limb.geometry, warnings)
                }
            }
        } else {
            self.solve_shape(side, config, &limb.geometry, warnings)
        };
        let frames = limb.joints.frames(&pose, side);
        let rotation = orient::wanted_rotation(
            &limb.frame,
            config,
            OrientationDefaults::for_side(side),
            side,
            warnings,
        );
        (pose, frames, rotation)
    }

    fn solve_shape(
        &mut self,
        side: Side,
        config: &HandConfig,
        geometry: &HandGeometry,
        warnings: &mut Vec<PlaceWarning>,
    ) -> HandPose {
        let request = ShapeRequest::from_config(config).or_else(|e| {
            warnings.push(PlaceWarning::hand(
                WarningKind::Unsupported,
                side,
                format!("{e}; a flat hand is used"),
            ));
            ShapeRequest::from_config(&HandConfig::default())
        });
        let solved = request.and_then(|r| self.shapes.pose(side, &r, geometry));
        match solved {
            Ok(pose) => {
                if let Some(gap) = pose
                    .contact_residual
                    .filter(|g| *g > SHAPE_CONTACT_TOLERANCE)
                {
                    warnings.push(PlaceWarning::hand(
                        WarningKind::ContactMissed,
                        side,
                        format!(
                            "the handshape's thumb stops {:.0} mm from where it touches the fingers: this hand's joints go no further",
                            gap * 1e3
                        ),
                    ));
                }
                pose
            }
            Err(e) => {
                warnings.push(PlaceWarning::hand(
                    WarningKind::Unsupported,
                    side,
                    format!("the handshape cannot be posed on this hand: {e}"),
                ));
                HandPose {
                    thumb: Default::default(),
                    fingers: Default::default(),
                    contact_residual: None,
                }
            }
        }
    }

    /// Solve the arm so that `state`'s hand part is on `state.target`, turned as wanted.
    pub fn solve_arm(&self, state: &HandState) -> ArmPose {
        self.solve_arm_at(state, state.target, None)
    }

    /// Solve the arm for `state`'s hand part at `target` (a point on a movement path),
    /// starting from `warm` (the previous frame's arm) when given: the wrist's reached
    /// rotation changes little between neighbouring targets, so the placement then converges
    /// in one or two IK solves. The hand goes as close as it can; compare
    /// [`HandState::hand_point`] under the returned rotation with `target` to see the miss.
    pub fn solve_arm_at(&self, state: &HandState, target: Vec3, warm: Option<&ArmPose>) -> ArmPose {
        let limb = self.limb(state.side);
        let request = PointRequest {
            hand_point: state.hand_point,
            target,
            hand_rotation: state.rotation,
            swivel_offset: state.swivel_offset,
        };
        place_hand_point_from(&limb.rig, &self.environment, &request, warm)
    }

    /// Write both hands' arms (as solved at resolve time) and handshapes into `pose`; the
    /// hands that do not take part are left as they are in `pose`.
    pub fn write_pose(
        &self,
        avatar: &Avatar,
        resolved: &ResolvedPosture,
        pose: &mut Pose,
    ) -> Vec<PlaceWarning> {
        let mut warnings = Vec::new();
        for state in resolved.hands() {
            if let Err(e) = write_arm(avatar, state.side, &state.arm, &state.hand, pose) {
                warnings.push(PlaceWarning::hand(
                    WarningKind::Unsupported,
                    state.side,
                    e.to_string(),
                ));
            }
        }
        warnings
    }

    /// Complete a hand: its part, target and solved arm, with the warnings a miss gives.
    pub(super) fn finish_hand(
        &self,
        side: Side,
        config: HandConfig,
        shaped: (HandPose, HandFrames, Quat),
        aim: Aim,
        warnings: &mut Vec<PlaceWarning>,
    ) -> HandState {
        let (hand, frames, rotation) = shaped;
        let Aim {
            part,
            mut spot,
            contact,
            movable,
            body_contact,
            with_other_hand,
        } = aim;
        let solve = |target: Vec3| self.solve_placed(side, part.point, target, rotation);
        let (mut swivel_offset, mut arm) = solve(spot.target);
        if movable {
            // Out of the shoulder's dead zone first (the arm then points another way), then
            // out of the torso.
            if let Some((forward, placed)) =
                self.reach_forward(side, part.point, rotation, spot.target)
            {
                spot.target += forward;
                (swivel_offset, arm) = placed;
                report_move(
                    warnings,
                    (move_kind_for_reach(body_contact), body_contact),
                    (side, &spot.label),
                    forward.length(),
                    "forward: turned as notated, the hand cannot reach it so near the shoulder",
                );
            }
            // Out of the torso, then out of the head, each move reported.
            let keep_outs: [(ClearPush, &str); 2] = [
                (
                    |placer, side, arm, place| placer.wrist_push(side, arm.wrist, place),
                    "out from the body: turned as notated, the wrist would be inside the torso",
                ),
                (
                    Placer::head_push,
                    "out from the head: turned as notated, the hand would be inside the head or neck",
                ),
            ];
            for (push_of, reason) in keep_outs {
                let start = spot.target;
                for _ in 0..CLEAR_ROUNDS {
                    let push = push_of(self, side, &arm, spot.target);
                    if push == Vec3::ZERO {
                        break;
                    }
                    spot.target += push;
                    (swivel_offset, arm) = solve(spot.target);
                }
                report_move(
                    warnings,
                    (move_kind(body_contact), body_contact),
                    (side, &spot.label),
                    spot.target.distance(start),
                    reason,
                );
            }
        }
        if movable
            && arm.constraints_violated
            && let Some((forward, placed)) =
                self.clear_forward(side, part.point, rotation, spot.target)
        {
            spot.target += forward;
            (swivel_offset, arm) = placed;
            report_move(
                warnings,
                (move_kind(body_contact), body_contact),
                (side, &spot.label),
                forward.length(),
                "forward: there, no elbow position keeps the arm clear of the body within the shoulder's limits",
            );
        }
        if movable
            && !(body_contact || contact)
            && let Some((by, placed)) = self.turn_nudge(side, part.point, rotation, spot.target)
        {
            spot.target += by;
            (swivel_offset, arm) = placed;
        }
        let label = format!("{}; {}", spot.label, part.name);
        let state = HandState {
            side,
            config,
            hand,
            rotation,
            hand_joint: part.joint,
            hand_offset: part.offset,
            hand_point: part.point,
            target: spot.target,
            approach: spot.approach,
            wanted_distance: spot.distance,
            label,
            swivel_offset,
            arm,
            frames,
            with_other_hand,
        };
        report_misses(&state, contact, warnings);
        state
    }
}

/// Report that the `side` hand's place `label` is moved by `distance` (m) and `how`, as a
/// warning of `kind` (the notation asking for the hand close to the body or not), when the
/// move is more than [`move_report`] allows.
fn report_move(
    warnings: &mut Vec<PlaceWarning>,
    (kind, body_contact): (WarningKind, bool),
    (side, label): (Side, &str),
    distance: f32,
    how: &str,
) {
    if distance > move_report(body_contact) {
        warnings.push(PlaceWarning::hand(
            kind,
            side,
            format!(
                "{label} ({}) is moved {:.0} mm {how}",
                side_word(side),
                distance * 1e3
            ),
        ));
    }
}

/// A place moved out of the torso by more than this is reported (m): where the notation asks
/// for the hand close to the body, 5 mm, the edge of the touch band (`avatars-animation.md`
/// §5 item 5); elsewhere 10 mm, the location pass mark (item 4). Smaller moves are within
/// what the location means, and reporting them would bury the ones that matter.
pub(super) fn move_report(body_contact: bool) -> f32 {
    if body_contact { 0.005 } else { 0.01 }
}

/// How a reported move out of the torso is classed: a missed contact where the notation asks
/// for the hand close to the body, else the penetration it avoids.
pub(super) fn move_kind(body_contact: bool) -> WarningKind {
    if body_contact {
        WarningKind::ContactMissed
    } else {
        WarningKind::Penetration
    }
}

/// How a reported move out of the shoulder's dead zone is classed: a missed contact where
/// the notation asks for the hand close to the body, else the target the arm could not reach.
pub(super) fn move_kind_for_reach(body_contact: bool) -> WarningKind {
    if body_contact {
        WarningKind::ContactMissed
    } else {
        WarningKind::Unreachable
    }
}

/// How far beyond the bent arm's shortest reach a moved wrist is put (m): 15 mm, so that the
/// clavicle's help and the swivel search need not bring the elbow to its flexion limit.
const DEAD_ZONE_MARGIN: f32 = 0.015;

/// A handshape's thumb contact (a pinch, a digit contact) further from its target than this
/// (m) is reported: 2 mm, twice the touch accuracy the tests demand of contacts, so a thumb
/// that the hand's ranges stop short (NGT K's thumb at the bent middle finger, 2.8 mm on the
/// default hand) is said, and a solved one (< 0.05 mm) never is.
const SHAPE_CONTACT_TOLERANCE: f32 = 2e-3;

/// Steps of moving an unreachable place near the shoulder further forward (m): 2 cm, ten at
/// most (20 cm, about a forearm's half length: beyond that the hand is no longer at the
/// notated place).
const FORWARD_STEP: f32 = 0.02;
const FORWARD_STEPS: usize = 10;

/// Steps of [`FORWARD_STEP`] a place may move forward so that an elbow keeps the arm clear
/// ([`Placer::clear_forward`]): five, 10 cm, the depth of a hand held in front of the body
/// instead of against it.
const CLEAR_FORWARD_STEPS: usize = 5;

/// Rounds of moving a spot out of the torso ([`Placer::wrist_push`]): the wrist moves with
/// the target when the rotation is reached, so one round suffices; a second absorbs a
/// changed held rotation.
const CLEAR_ROUNDS: usize = 2;

impl Placer {
    /// The elbow's swivel offset and the arm for `hand_point` at `target`, turned by
    /// `rotation` (a posture's solve, from no previous frame).
    pub(super) fn solve_placed(
        &self,
        side: Side,
        hand_point: Vec3,
        target: Vec3,
        rotation: Quat,
    ) -> (f32, ArmPose) {
        let limb = self.limb(side);
        let key = Key::new(side, hand_point, target, rotation);
        self.placements.borrow_mut().get_or_insert_with(key, || {
            let swivel_offset =
                wrist_friendly_offset(&limb.rig, &self.environment, hand_point, target, rotation);
            let request = PointRequest {
                hand_point,
                target,
                hand_rotation: rotation,
                swivel_offset,
            };
            let arm = place_hand_point_from(&limb.rig, &self.environment, &request, None);
            (swivel_offset, arm)
        })
    }

    /// How many arm placements are kept for the next performance.
    pub fn cached_placements(&self) -> usize {
        self.placements.borrow().count()
    }

    /// `state` with its target moved by `by` and its arm solved there.
    pub(super) fn moved(&self, state: &HandState, by: Vec3) -> HandState {
        let target = state.target + by;
        let (swivel_offset, arm) =
            self.solve_placed(state.side, state.hand_point, target, state.rotation);
        HandState {
            target,
            swivel_offset,
            arm,
            ..state.clone()
        }
    }

    /// Where in front of `target` the `side` hand reaches it turned by `rotation` with
    /// `hand_point` (wrist-relative) there, when it cannot at `target` itself for being too
    /// near the shoulder: the move and the placement there; `None` when the place is
    /// reachable as notated, or not near the shoulder, or nowhere in front places the hand
    /// (it then stays as notated and its miss is reported).
    fn reach_forward(
        &self,
        side: Side,
        hand_point: Vec3,
        rotation: Quat,
        target: Vec3,
    ) -> Option<(Vec3, (f32, ArmPose))> {
        let solve = |target: Vec3| self.solve_placed(side, hand_point, target, rotation);
        let misses = |arm: &ArmPose, target: Vec3| {
            (arm.wrist + arm.hand_rotation * hand_point).distance(target) > REACH_TOLERANCE
        };
        let rig = &self.limb(side).rig;
        let wrist = target - rotation * hand_point;
        let mut forward = self.reach_push(side, wrist);
        let mut placed = solve(target + forward);
        // Beside the dead zone the hand's turn can still make the place unreachable (a wrist
        // over the shoulder with the fingers up needs the forearm to point down): further
        // forward in steps until that places the hand.
        let near = wrist.distance(rig.shoulder) < rig.lengths.total() * 0.5;
        if misses(&placed.1, target + forward) {
            if !near {
                return None;
            }
            let step = rig.body.forward * FORWARD_STEP;
            for _ in 0..FORWARD_STEPS {
                forward += step;
                placed = solve(target + forward);
                if !misses(&placed.1, target + forward) {
                    break;
                }
            }
        }
        (forward != Vec3::ZERO && !misses(&placed.1, target + forward)).then_some((forward, placed))
    }

    /// Where in front of `target` some elbow keeps the `side` arm clear of the torso and head
    /// within the shoulder's limits, when none does at `target` (the move and the placement
    /// there); `None` when nowhere within [`CLEAR_FORWARD_STEPS`] steps does. A hand reaching
    /// across to the other side of the body close in front of it has its forearm along the
    /// chest: NGT SLEPEN's left hand meets the right at the right side of the stomach, and its
    /// forearm was 148 mm inside the torso.
    fn clear_forward(
        &self,
        side: Side,
        hand_point: Vec3,
        rotation: Quat,
        target: Vec3,
    ) -> Option<(Vec3, (f32, ArmPose))> {
        let step = self.limb(side).rig.body.forward * FORWARD_STEP;
        (1..=CLEAR_FORWARD_STEPS).find_map(|k| {
            let forward = step * k as f32;
            let placed = self.solve_placed(side, hand_point, target + forward, rotation);
            (!placed.1.constraints_violated).then_some((forward, placed))
        })
    }

    /// How far the wrist of the `side` hand, wanted at `wrist`, must move forward to be
    /// reachable (zero when it is): no elbow bends far enough to bring the wrist nearer the
    /// shoulder than the arm's shortest reach, and the nearest point it does reach lies on
    /// the far side of the shoulder from the trunk — a wrist wanted just over the shoulder
    /// top raised the whole arm over the head (NGT BELEEFD). In front of the shoulder, as a
    /// signer holds a hand there, the hand stays where a viewer sees the location.
    pub(super) fn reach_push(&self, side: Side, wrist: Vec3) -> Vec3 {
        let rig = &self.limb(side).rig;
        let shortest = rig.rest.min_reach(rig.lengths) + DEAD_ZONE_MARGIN;
        let from_shoulder = wrist - rig.shoulder;
        let gap = shortest * shortest - from_shoulder.length_squared();
        // Outside the dead zone (or a wrist that is not finite): nothing to move.
        if gap.is_nan() || gap <= 0.0 {
            return Vec3::ZERO;
        }
        // The smallest d ≥ 0 with |from_shoulder + forward·d| = shortest.
        let along = from_shoulder.dot(rig.body.forward);
        let d = -along + (along * along + gap).sqrt();
        rig.body.forward * d
    }

    /// How far and which way the wrist of the `side` hand at `wrist`, its part wanted at
    /// `place`, must move to keep the IK's clearance from the torso proxy (zero when it does):
    /// out on the side of the place, along the proxy's normal there. The wrist's own side of
    /// the axis would be wrong when the hand's turn puts it behind the axis: NGT VAREN's
    /// fingertips meet at the chest with the fingers forward, the wrists 19 cm back, and the
    /// hands were pushed out through the back.
    pub(super) fn wrist_push(&self, side: Side, wrist: Vec3, place: Vec3) -> Vec3 {
        let limb = self.limb(side);
        let Some(torso) = self.environment.torso else {
            return Vec3::ZERO;
        };
        let zone = Capsule::new(
            torso.a,
            torso.b,
            torso.radius + limb.wrist_radius + self.environment.clearance,
        );
        let out = zone
            .outward(place)
            .or_else(|| zone.outward(wrist))
            .unwrap_or(limb.rig.body.forward);
        zone.exit_along(wrist, out)
    }

    /// How deep the `side` arm runs into the body (m): its forearm (by its radius, elbow to
    /// wrist) into the torso or its hand into the head, the deeper. What a place's nudge
    /// must not deepen (`nudge.rs`).
    pub(super) fn body_depth(&self, side: Side, arm: &ArmPose) -> f32 {
        let limb = self.limb(side);
        let forearm = self.environment.torso.map_or(0.0, |torso| {
            (limb.rig.forearm_radius - torso.segment_distance(arm.elbow, arm.wrist)).max(0.0)
        });
        let hand = limb
            .head
            .as_ref()
            .map_or(0.0, |zone| zone.depth(&HandAt::of(arm)));
        forearm.max(hand)
    }

    /// How far `place`, where `arm` puts the hand on `side`, must move to take the hand (its
    /// palm's capsule) out of the head's solids: out on the side of the place, along the
    /// normal there of the solid nearest it (zero when the hand is out). A place close to
    /// the neck or the face with the hand turned into it (NGT SCHITTEREND's left hand at the
    /// neck, KAST's fists under the chin) put the palm 30–46 mm into the neck. The normal at
    /// the hand would be wrong when the wrist is deep in the jaw: it pointed down and back.
    fn head_push(&self, side: Side, arm: &ArmPose, place: Vec3) -> Vec3 {
        let Some(zone) = &self.limb(side).head else {
            return Vec3::ZERO;
        };
        zone.push_out(&HandAt::of(arm), zone.outward_at(place), 0.0)
    }
}

/// How far a place must move (m, world) to take the solved arm's hand out of one keep-out
/// zone; zero when it is out.
type ClearPush = fn(&Placer, Side, &ArmPose, Vec3) -> Vec3;

/// A hand turned further than this from the notated rotation is reported (radians): 22.5°,
/// half of HamNoSys's 45° orientation step (`avatars-animation.md` §5 item 6), where the hand
/// starts to read as the neighbouring notated value. Smaller misses stay measurable on the
/// [`HandState`] (`arm.hand_rotation` against `rotation`) and in the metrics.
pub const ORIENTATION_REPORT: f32 = 22.5_f32.to_radians();

/// The miss reports of a hand moved after it was placed (`before`, now `after`: a pair
/// moved out of the torso or nudged) made for where it ends, in place of those it had. A
/// reach miss reads as a contact not made or as out of reach, which the state does not
/// keep: the reading all of whose reports are there is the one the hand was placed with.
pub(super) fn report_moved(
    before: &HandState,
    after: &HandState,
    warnings: &mut Vec<PlaceWarning>,
) {
    if before.target == after.target {
        return;
    }
    let reports = |state: &HandState, contact: bool| {
        let mut out = Vec::new();
        report_misses(state, contact, &mut out);
        out
    };
    let contact = [true, false]
        .into_iter()
        .find(|&contact| {
            reports(before, contact)
                .iter()
                .all(|w| warnings.contains(w))
        })
        .unwrap_or(false);
    for old in reports(before, contact) {
        if let Some(at) = warnings.iter().position(|w| *w == old) {
            warnings.remove(at);
        }
    }
    warnings.extend(reports(after, contact));
}

/// Warnings for a hand that did not get where or how it should.
fn report_misses(state: &HandState, contact: bool, warnings: &mut Vec<PlaceWarning>) {
    let miss = state.reached_point().distance(state.target);
    if miss > REACH_TOLERANCE {
        let (kind, what) = if contact {
            (WarningKind::ContactMissed, "contact is not made")
        } else {
            (WarningKind::Unreachable, "out of reach")
        };
        warnings.push(PlaceWarning::hand(
            kind,
            state.side,
            format!(
                "{} ({}): {what}, the hand stops {:.0} mm short",
                state.label,
                side_word(state.side),
                miss * 1e3
            ),
        ));
    }
    let turn = state.arm.hand_rotation.angle_between(state.rotation);
    if turn > ORIENTATION_REPORT {
        warnings.push(PlaceWarning::hand(
            WarningKind::OrientationMissed,
            state.side,
            format!(
                "{} ({}): the wrist cannot turn the hand as notated; it is {:.0}° off",
                state.label,
                side_word(state.side),
                turn.to_degrees()
            ),
        ));
    }
    if state.arm.constraints_violated {
        warnings.push(PlaceWarning::hand(
            WarningKind::Penetration,
            state.side,
            format!(
                "{} ({}): no elbow position keeps the arm clear of the body within the shoulder's limits",
                state.label,
                side_word(state.side)
            ),
        ));
    }
}

/// "left hand" / "right hand".
pub(super) fn side_word(side: Side) -> &'static str {
    match side {
        Side::Left => "left hand",
        Side::Right => "right hand",
    }
}

/// The symmetry with nothing mirrored.
pub(super) const NO_MIRROR: Mirror = Mirror {
    lr: false,
    ud: false,
    oi: false,
};

/// The configuration of the non-dominant role when `flags` say how it relates.
pub(super) fn other_config(
    posture: &Posture,
    flags: &SignFlags,
    left_dominant: bool,
) -> HandConfig {
    if flags.both_hands {
        config::nondominant_config(posture, left_dominant, config::symmetry(flags))
    } else {
        config::nondominant_config(
            &Posture {
                hands: posture
                    .hands
                    .iter()
                    .filter(|s| matches!(s, crate::phonology::hand::HandConfigStep::Split { .. }))
                    .cloned()
                    .collect(),
                ..Posture::default()
            },
            left_dominant,
            NO_MIRROR,
        )
    }
}
