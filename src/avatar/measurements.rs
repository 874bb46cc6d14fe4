//! Body measurements: the numbers a user edits to make an avatar of any proportions. Joint
//! centres, body geometry, sites and the neutral-space grid are all derived from them.

use serde::{Deserialize, Serialize};

/// The measurements of one signer, in metres. Lengths are between joint centres unless the
/// field says otherwise, so that they can be read off a skeleton or a motion-capture rig.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Measurements {
    /// Standing height, floor to the top of the head.
    pub height: f32,
    /// Distance between the two shoulder joint centres, left to right (not the skin breadth).
    pub shoulder_width: f32,
    /// Chest depth, front to back at nipple height (skin to skin).
    pub torso_depth: f32,
    /// Shoulder joint centre to elbow joint centre.
    pub upper_arm: f32,
    /// Elbow joint centre to wrist (radiocarpal) joint centre.
    pub forearm: f32,
    /// Wrist joint centre to the tip of the middle finger, hand flat.
    pub hand_length: f32,
    /// Index to little finger knuckle (metacarpophalangeal joint centres).
    pub hand_breadth: f32,
    /// Maximum head breadth, ear to ear above the ears (skin).
    pub head_width: f32,
    /// Top of the head to the bottom of the chin (vertex to menton).
    pub head_height: f32,
    /// Forehead to back of the head (glabella to opisthocranion).
    pub head_depth: f32,
}

/// One measurement's name, a short description, and its plausible range.
#[derive(Clone, Copy, Debug)]
pub struct MeasurementSpec {
    /// Field name in avatar files.
    pub name: &'static str,
    /// Smallest accepted value (m).
    pub min: f32,
    /// Largest accepted value (m).
    pub max: f32,
}

/// Plausible ranges, wide enough for small children to very tall adults; a value outside
/// is a typo (or a unit mistake, e.g. centimetres), not a body.
pub const RANGES: [MeasurementSpec; 10] = [
    spec("height", 0.8, 2.5),
    spec("shoulder_width", 0.15, 0.6),
    spec("torso_depth", 0.1, 0.5),
    spec("upper_arm", 0.1, 0.5),
    spec("forearm", 0.08, 0.45),
    spec("hand_length", 0.08, 0.3),
    spec("hand_breadth", 0.03, 0.14),
    spec("head_width", 0.08, 0.25),
    spec("head_height", 0.12, 0.35),
    spec("head_depth", 0.1, 0.3),
];

const fn spec(name: &'static str, min: f32, max: f32) -> MeasurementSpec {
    MeasurementSpec { name, min, max }
}

impl Measurements {
    /// The H-Anim 2.0 default humanoid, measured on its own joint centres (mean of left and
    /// right): the reference that per-segment scaling starts from. The head and torso values,
    /// which joint centres do not fix, are adult-male anthropometric means that agree with the
    /// default humanoid's head and chest landmarks (tragion, sellion, thelion).
    pub const HANIM_DEFAULT: Measurements = Measurements {
        height: 1.7504,
        shoulder_width: 0.3936,
        torso_depth: 0.24,
        upper_arm: 0.30335,
        forearm: 0.2696,
        hand_length: 0.19366,
        hand_breadth: 0.07604,
        head_width: 0.155,
        head_height: 0.23,
        head_depth: 0.197,
    };

    /// Each measurement by name, in file order.
    pub fn fields(&self) -> [(&'static str, f32); 10] {
        [
            ("height", self.height),
            ("shoulder_width", self.shoulder_width),
            ("torso_depth", self.torso_depth),
            ("upper_arm", self.upper_arm),
            ("forearm", self.forearm),
            ("hand_length", self.hand_length),
            ("hand_breadth", self.hand_breadth),
            ("head_width", self.head_width),
            ("head_height", self.head_height),
            ("head_depth", self.head_depth),
        ]
    }

    /// Checks every value against [`RANGES`]. On failure returns the field name and a message
    /// saying what is wrong, for the file loader to locate.
    pub fn validate(&self) -> Result<(), (&'static str, String)> {
        for ((name, value), range) in self.fields().into_iter().zip(RANGES) {
            debug_assert_eq!(name, range.name);
            if !value.is_finite() {
                return Err((name, format!("{name} must be a finite number of metres")));
            }
            if value < range.min || value > range.max {
                return Err((
                    name,
                    format!(
                        "{name} = {value} m is outside the plausible range {}–{} m (values are metres)",
                        range.min, range.max
                    ),
                ));
            }
        }
        let vertical_trunk = self.height - self.head_height;
        if vertical_trunk < self.upper_arm + self.forearm {
            return Err((
                "height",
                format!(
                    "height {} m leaves only {vertical_trunk:.3} m below the head, less than the arm ({} m)",
                    self.height,
                    self.upper_arm + self.forearm
                ),
            ));
        }
        Ok(())
    }
}

impl Default for Measurements {
    fn default() -> Self {
        Self::HANIM_DEFAULT
    }
}
