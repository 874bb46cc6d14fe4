//! The performer's output: an avatar's poses over time at a fixed frame rate, the time span of
//! each sign, the moments the notation asks a hand to be somewhere (for metrics and the
//! editor's overlays), and the synthesis warnings. The editor's preview, `signloom animate`,
//! `signloom render` and the metrics all read this one type.

use glam::{Quat, Vec3};

use super::side::Side;
use crate::avatar::{JointId, Pose};
use crate::notation::Span;

/// One sign's part of an animation.
#[derive(Clone, Debug, PartialEq)]
pub struct SignTiming {
    /// Position of the sign in the performed input (0-based, as the command line numbers signs).
    pub index: usize,
    /// The sign's gloss (may be empty).
    pub gloss: String,
    /// When the sign's first movement toward its initial posture starts (s).
    pub start: f32,
    /// When the sign's last movement ends (s); the transition to the next sign follows.
    pub end: f32,
}

/// A moment at which the notation asks a hand part to be at a place: the reference the
/// metrics measure location error and contact against, and what the preview marks.
#[derive(Clone, Debug, PartialEq)]
pub struct TargetMark {
    /// The sign the target belongs to.
    pub sign: usize,
    /// Which hand.
    pub side: Side,
    /// When the hand part should be there (s).
    pub time: f32,
    /// Where, in world coordinates (m).
    pub position: Vec3,
    /// The notated hand part (fingertip, palm, …) that should be there: a point fixed in
    /// this joint's frame…
    pub hand_joint: JointId,
    /// …at this offset from the joint's centre, in the joint's rest-aligned frame (m).
    pub hand_offset: Vec3,
    /// The hand's wanted world rotation (from rest) at that moment, when the notation fixes
    /// it: the reference for palm and finger-direction errors.
    pub hand_rotation: Option<Quat>,
    /// Distance from the site the notation asks for (m): 0 for touch, the avatar's contact
    /// distance for close, and so on; for a place in neutral space, its gap in front of the
    /// trunk at that height (never 0, which would read as a touch).
    pub wanted_distance: f32,
    /// What the target is, for a label ("nose, touch", "neutral space, chest level").
    pub label: String,
    /// Whether the notation places the hand against the other hand there (on it, or the two
    /// in a constellation): only there may the hands' palms meet.
    pub with_other_hand: bool,
}

/// What kind of problem the synthesis met.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WarningKind {
    /// A target is out of the arm's reach; the hand went as close as it could.
    Unreachable,
    /// The notated orientation cannot be reached within the wrist's limits.
    OrientationMissed,
    /// Orientation values contradict each other (e.g. palm along the fingers).
    ConflictingOrientation,
    /// A touch or close location was not met within tolerance.
    ContactMissed,
    /// A limb passes through the body or the other hand.
    Penetration,
    /// A joint had to leave its limits or was held at them.
    JointLimit,
    /// The notation says something the synthesis does not perform (named in the message).
    Unsupported,
    /// A location the avatar cannot resolve (a site it lacks, a meaningless combination).
    Location,
}

impl WarningKind {
    /// Short lower-case name, as `signloom animate --format summary` writes it.
    pub fn as_str(self) -> &'static str {
        match self {
            WarningKind::Unreachable => "unreachable",
            WarningKind::OrientationMissed => "orientation-missed",
            WarningKind::ConflictingOrientation => "conflicting-orientation",
            WarningKind::ContactMissed => "contact-missed",
            WarningKind::Penetration => "penetration",
            WarningKind::JointLimit => "joint-limit",
            WarningKind::Unsupported => "unsupported",
            WarningKind::Location => "location",
        }
    }
}

/// A problem met while synthesizing, located in time and, when the sign came from HamNoSys,
/// on the notation — never silent.
#[derive(Clone, Debug, PartialEq)]
pub struct SynthWarning {
    /// The sign it concerns.
    pub sign: usize,
    /// The symbols it concerns, when known.
    pub span: Option<Span>,
    /// When it happens (s), when it has a moment (the editor jumps there on a click).
    pub time: Option<f32>,
    /// What kind of problem.
    pub kind: WarningKind,
    /// What happened, in the transcriber's terms.
    pub message: String,
}

/// Poses at a fixed frame rate: frame `i` is the pose at `i / fps` seconds.
#[derive(Clone, Debug)]
pub struct Animation {
    fps: f32,
    frames: Vec<Pose>,
    /// Each performed sign's time span, in order.
    pub signs: Vec<SignTiming>,
    /// The notated target moments, in time order.
    pub targets: Vec<TargetMark>,
    /// Everything the synthesis could not do exactly as notated.
    pub warnings: Vec<SynthWarning>,
}

impl Animation {
    /// An animation of `frames` at `fps` frames per second. `frames` must not be empty and
    /// `fps` must be positive: a performance always has at least its rest pose.
    pub fn new(fps: f32, frames: Vec<Pose>) -> Animation {
        assert!(fps > 0.0 && fps.is_finite(), "frame rate must be positive");
        assert!(!frames.is_empty(), "an animation has at least one frame");
        Animation {
            fps,
            frames,
            signs: Vec::new(),
            targets: Vec::new(),
            warnings: Vec::new(),
        }
    }

    /// Frames per second.
    pub fn fps(&self) -> f32 {
        self.fps
    }

    /// The poses, one per frame.
    pub fn frames(&self) -> &[Pose] {
        &self.frames
    }

    /// The time of frame `index` (s).
    pub fn frame_time(&self, index: usize) -> f32 {
        index as f32 / self.fps
    }

    /// Time of the last frame (s): the animation covers `0 ..= duration()`.
    pub fn duration(&self) -> f32 {
        self.frame_time(self.frames.len() - 1)
    }

    /// The frame nearest to time `t`, clamped to the animation.
    pub fn nearest_frame(&self, t: f32) -> usize {
        let index = (t * self.fps).round();
        if index.is_nan() || index <= 0.0 {
            0
        } else {
            (index as usize).min(self.frames.len() - 1)
        }
    }

    /// The sign being performed at `t`: the last one that has started.
    pub fn sign_at(&self, t: f32) -> Option<&SignTiming> {
        self.signs.iter().rev().find(|sign| sign.start <= t)
    }

    /// The pose at time `t` (s), clamped to the animation: rotations interpolated along the
    /// shortest arc between the two neighbouring frames, the root position linearly.
    pub fn sample(&self, t: f32) -> Pose {
        let mut pose = self.frames[0].clone();
        self.sample_into(t, &mut pose);
        pose
    }

    /// [`Animation::sample`] into an existing pose of the same skeleton, without allocating.
    pub fn sample_into(&self, t: f32, pose: &mut Pose) {
        let position = (t * self.fps).clamp(0.0, (self.frames.len() - 1) as f32);
        let position = if position.is_nan() { 0.0 } else { position };
        let before = position.floor() as usize;
        let after = (before + 1).min(self.frames.len() - 1);
        let fraction = position - before as f32;
        let (a, b) = (&self.frames[before], &self.frames[after]);
        pose.root_position = a.root_position.lerp(b.root_position, fraction);
        pose.blend_from(a, b, fraction);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::{Avatar, default_avatar};

    fn two_frame_animation() -> (Avatar, Animation) {
        let avatar = default_avatar();
        let rest = Pose::rest(&avatar.skeleton);
        let mut turned = rest.clone();
        let elbow = avatar.skeleton.joint("r_elbow").unwrap();
        turned.set_rotation(elbow, Quat::from_rotation_x(1.0));
        (avatar, Animation::new(10.0, vec![rest, turned]))
    }

    #[test]
    fn sampling_between_frames_interpolates_the_rotation_angle() {
        let (avatar, animation) = two_frame_animation();
        let elbow = avatar.skeleton.joint("r_elbow").unwrap();
        let halfway = animation.sample(0.05).rotation(elbow);
        assert!((halfway.angle_between(Quat::IDENTITY) - 0.5).abs() < 1e-4);
        assert!((animation.duration() - 0.1).abs() < 1e-6);
    }

    #[test]
    fn sampling_outside_the_animation_clamps_to_its_ends() {
        let (avatar, animation) = two_frame_animation();
        let elbow = avatar.skeleton.joint("r_elbow").unwrap();
        assert_eq!(animation.sample(-3.0).rotation(elbow), Quat::IDENTITY);
        let end = animation.sample(7.0).rotation(elbow);
        assert!((end.angle_between(Quat::IDENTITY) - 1.0).abs() < 1e-4);
        assert_eq!(animation.sample(f32::NAN).rotation(elbow), Quat::IDENTITY);
        assert_eq!(animation.nearest_frame(f32::NAN), 0);
        assert_eq!(animation.nearest_frame(0.07), 1);
    }

    #[test]
    fn the_sign_at_a_time_is_the_last_one_started() {
        let (_, mut animation) = two_frame_animation();
        for (index, start) in [0.0, 0.04].into_iter().enumerate() {
            animation.signs.push(SignTiming {
                index,
                gloss: format!("sign{index}"),
                start,
                end: start + 0.03,
            });
        }
        assert_eq!(animation.sign_at(0.01).unwrap().index, 0);
        assert_eq!(animation.sign_at(0.09).unwrap().index, 1);
    }
}
