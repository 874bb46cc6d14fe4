//! The 60-point neutral-space grid and the contact distances, both computed from the
//! avatar's own measurements so that one notation fits every avatar (Kennaway 2001).
//!
//! Heights: s, (s+e)/2, e, (e+w)/2 — the mean shoulder, elbow and wrist joint heights with
//! the arms hanging — named by the HamNoSys trunk level they face. Left–right: the midline,
//! in front of each shoulder (`at`), and one more half shoulder spacing out (`beside`).
//! Distance: the shoulders' depth plus a multiple of the forearm length.

use super::locations::{BodyLocation, Lateral};
use super::measurements::Measurements;
use super::skeleton::Skeleton;
use glam::Vec3;
use serde::Serialize;

/// The four neutral-space heights, named by the HamNoSys location at that height.
pub const HEIGHTS: [BodyLocation; 4] = [
    BodyLocation::Shoulders,
    BodyLocation::Chest,
    BodyLocation::Stomach,
    BodyLocation::BelowStomach,
];

/// Distance from the body of a neutral-space point (HamNoSys: `hamclose` = near, nothing =
/// neutral, `hamarmextended` = far).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Distance {
    /// Close to the body.
    Near,
    /// The default distance.
    Neutral,
    /// Arm extended.
    Far,
}

impl Distance {
    /// All three, near first.
    pub const ALL: [Distance; 3] = [Distance::Near, Distance::Neutral, Distance::Far];

    /// The word used in the JSON description.
    pub fn word(self) -> &'static str {
        match self {
            Distance::Near => "near",
            Distance::Neutral => "neutral",
            Distance::Far => "far",
        }
    }

    /// Forearm lengths in front of the shoulders' depth.
    fn forearms(self) -> f32 {
        match self {
            Distance::Near => NEAR_FOREARMS,
            Distance::Neutral => NEUTRAL_FOREARMS,
            Distance::Far => FAR_FOREARMS,
        }
    }
}

/// Neutral distance: one forearm length in front of the shoulders, where the hand is with the
/// upper arm hanging and the elbow bent at a right angle (Kennaway 2001's rest posture).
pub const NEUTRAL_FOREARMS: f32 = 1.0;
/// Near: 0.7 forearm lengths, which on the default body is 3 cm in front of the chest
/// surface — close, without contact.
pub const NEAR_FOREARMS: f32 = 0.7;
/// Far: 1.4 forearm lengths, two thirds of the arm's full length (upper arm + forearm =
/// 2.1 forearms) in depth; the farthest corner (below the stomach, beside, far) is then
/// just within reach once the clavicle protracts (≈ 5 cm, reference §3.3).
pub const FAR_FOREARMS: f32 = 1.4;
/// Lateral step between grid columns, in half shoulder spacings: `at` lies straight in front
/// of the shoulder joint, `beside` one more step out. (The incumbent player uses 0.8.)
pub const LATERAL_STEP_HALF_SHOULDERS: f32 = 1.0;

/// One grid point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridPoint {
    /// Height level.
    pub height: BodyLocation,
    /// Left–right position.
    pub lateral: Lateral,
    /// Distance from the body.
    pub distance: Distance,
    /// Position in the rest pose, world coordinates (m). The grid moves with
    /// `humanoid_root`.
    pub position: Vec3,
}

/// The resolved neutral-space grid of one avatar: 4 heights × 5 left–right × 3 distances.
#[derive(Clone, Debug, PartialEq)]
pub struct NeutralSpace {
    /// Shoulder, elbow and wrist heights (mean of both arms) that define the grid heights.
    pub shoulder_height: f32,
    /// Mean elbow height with the arms hanging.
    pub elbow_height: f32,
    /// Mean wrist height with the arms hanging.
    pub wrist_height: f32,
    points: Vec<GridPoint>,
}

impl NeutralSpace {
    /// The grid of a skeleton with these measurements.
    pub fn new(m: &Measurements, skeleton: &Skeleton) -> NeutralSpace {
        let mean = |joint: &str| {
            (skeleton.centre_of(&format!("l_{joint}")) + skeleton.centre_of(&format!("r_{joint}")))
                / 2.0
        };
        let shoulder = mean("shoulder");
        let (s, e, w) = (shoulder.y, mean("elbow").y, mean("radiocarpal").y);
        let heights = [s, (s + e) / 2.0, e, (e + w) / 2.0];
        let step = LATERAL_STEP_HALF_SHOULDERS * m.shoulder_width / 2.0;
        let mut points = Vec::with_capacity(60);
        for (level, y) in HEIGHTS.iter().zip(heights) {
            for (column, lateral) in Lateral::ALL.iter().enumerate() {
                // Columns run from the avatar's left (+X) to its right.
                let x = shoulder.x + (2.0 - column as f32) * step;
                for distance in Distance::ALL {
                    let z = shoulder.z + distance.forearms() * m.forearm;
                    points.push(GridPoint {
                        height: *level,
                        lateral: *lateral,
                        distance,
                        position: Vec3::new(x, y, z),
                    });
                }
            }
        }
        NeutralSpace {
            shoulder_height: s,
            elbow_height: e,
            wrist_height: w,
            points,
        }
    }

    /// All 60 points, by height (top first), then left to right, then near to far.
    pub fn points(&self) -> &[GridPoint] {
        &self.points
    }

    /// The point at this height, left–right position and distance; `None` if `height` is not
    /// one of the four grid heights.
    pub fn point(
        &self,
        height: BodyLocation,
        lateral: Lateral,
        distance: Distance,
    ) -> Option<&GridPoint> {
        self.points
            .iter()
            .find(|p| p.height == height && p.lateral == lateral && p.distance == distance)
    }
}

/// How far a hand stays from a site for each HamNoSys contact, from this avatar's hand.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ContactDistances {
    /// `hamtouch`: skin on skin.
    pub touch: f32,
    /// `hamclose`: near without touching.
    pub close: f32,
    /// No contact given: clearly off the body, the hand still "at" the site.
    pub unspecified: f32,
    /// Far from the site (`hamarmextended` after a body location).
    pub far: f32,
}

/// Sites lie on the skin, so touching is a zero gap (contact checks allow −3…+5 mm).
pub const TOUCH_GAP: f32 = 0.0;
/// "Close" is a finger's breadth (a quarter of the knuckle breadth, 19 mm on the default hand):
/// visibly apart, inside the 5–30 mm band the contact metric accepts.
pub const CLOSE_GAP_HAND_BREADTHS: f32 = 0.25;
/// No contact: half a hand length (97 mm on the default hand), room for the hand to turn
/// without touching.
pub const UNSPECIFIED_GAP_HAND_LENGTHS: f32 = 0.5;
/// Far: a whole hand length and a half from the site (29 cm), still clearly "at" that site.
pub const FAR_GAP_HAND_LENGTHS: f32 = 1.5;

impl ContactDistances {
    /// The distances for a hand with these measurements.
    pub fn new(m: &Measurements) -> ContactDistances {
        ContactDistances {
            touch: TOUCH_GAP,
            close: CLOSE_GAP_HAND_BREADTHS * m.hand_breadth,
            unspecified: UNSPECIFIED_GAP_HAND_LENGTHS * m.hand_length,
            far: FAR_GAP_HAND_LENGTHS * m.hand_length,
        }
    }
}
