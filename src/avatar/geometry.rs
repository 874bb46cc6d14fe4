//! The procedural body: analytic primitives (capsules, ellipsoids, boxes) sized from the
//! measurements and attached to joints. They are what the renderer draws and what contact
//! and collision checks use; body sites are points on their surfaces.

use super::measurements::Measurements;
use super::skeleton::{JointId, Side, Skeleton};
use crate::numeric::convex_minimum;
use glam::Vec3;

/// One analytic solid, in its joint's rest frame (axes = world axes in the rest pose).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// A capsule whose radius varies linearly from `a` to `b` (a rounded cone).
    Capsule {
        /// Start of the axis.
        a: Vec3,
        /// End of the axis.
        b: Vec3,
        /// Radius at `a`.
        radius_a: f32,
        /// Radius at `b`.
        radius_b: f32,
    },
    /// An axis-aligned ellipsoid.
    Ellipsoid {
        /// Centre.
        centre: Vec3,
        /// Semi-axes along x, y, z.
        radii: Vec3,
    },
    /// An axis-aligned box (the palm: its faces are the palm, back and edges of the hand).
    Box {
        /// Centre.
        centre: Vec3,
        /// Half extents along x, y, z.
        half_extents: Vec3,
    },
}

impl Shape {
    /// Signed distance from `point` (same frame) to the surface: negative inside. Exact for
    /// capsules of constant radius and boxes; for tapered capsules and ellipsoids a close
    /// approximation (exact on the surface, within a few per cent nearby).
    pub fn signed_distance(&self, point: Vec3) -> f32 {
        match *self {
            Shape::Capsule {
                a,
                b,
                radius_a,
                radius_b,
            } => {
                let axis = b - a;
                let t = ((point - a).dot(axis) / axis.length_squared().max(f32::EPSILON))
                    .clamp(0.0, 1.0);
                let radius = radius_a + (radius_b - radius_a) * t;
                (point - (a + axis * t)).length() - radius
            }
            Shape::Ellipsoid { centre, radii } => {
                let p = point - centre;
                let k0 = (p / radii).length();
                let k1 = (p / (radii * radii)).length();
                if k1 <= f32::EPSILON {
                    -radii.min_element()
                } else {
                    k0 * (k0 - 1.0) / k1
                }
            }
            Shape::Box {
                centre,
                half_extents,
            } => {
                let q = (point - centre).abs() - half_extents;
                q.max(Vec3::ZERO).length() + q.max_element().min(0.0)
            }
        }
    }
}

/// Ternary-search steps of [`Shape::capsule_penetration`] along the capsule's axis: (2/3)⁴⁰
/// of it, below a micrometre on a hand.
const AXIS_SEARCH_STEPS: usize = 40;

impl Shape {
    /// A sphere around the solid (centre, radius): what is farther than its radius from the
    /// centre is outside.
    pub fn bounding_sphere(&self) -> (Vec3, f32) {
        match *self {
            Shape::Capsule {
                a,
                b,
                radius_a,
                radius_b,
            } => (a.lerp(b, 0.5), a.distance(b) / 2.0 + radius_a.max(radius_b)),
            Shape::Ellipsoid { centre, radii } => (centre, radii.max_element()),
            Shape::Box {
                centre,
                half_extents,
            } => (centre, half_extents.length()),
        }
    }

    /// Where along the segment `a`–`b` (same frame) the solid is nearest or deepest: the
    /// parameter `s` in `[0, 1]` and the signed distance there. The signed distance of a
    /// convex solid is convex along a line, so a ternary search finds it.
    pub fn deepest_on_segment(&self, a: Vec3, b: Vec3) -> (f32, f32) {
        convex_minimum(|s| self.signed_distance(a.lerp(b, s)), AXIS_SEARCH_STEPS)
    }

    /// How deep the capsule of axis `a`–`b` (same frame) and `radius` reaches into the solid
    /// (m; 0 when apart or touching): its radius less the least signed distance along the
    /// axis ([`Shape::deepest_on_segment`]); a capsule clear of the solid's bounding sphere
    /// is answered without a search. Near an ellipsoid's skin the depth is as close as
    /// [`Shape::signed_distance`]; deep inside an elongated one it is overstated (its
    /// approximation gives the longest semi-axis at the centre).
    pub fn capsule_penetration(&self, a: Vec3, b: Vec3, radius: f32) -> f32 {
        if !self.may_reach(a, b, radius) {
            return 0.0;
        }
        (radius - self.deepest_on_segment(a, b).1).max(0.0)
    }

    /// Whether the capsule of axis `a`–`b` and `radius` comes within the solid's bounding
    /// sphere (false: it is certainly clear of the solid).
    pub fn may_reach(&self, a: Vec3, b: Vec3, radius: f32) -> bool {
        let (centre, bound) = self.bounding_sphere();
        let axis = b - a;
        let s = ((centre - a).dot(axis) / axis.length_squared().max(f32::EPSILON)).clamp(0.0, 1.0);
        (a + axis * s).distance(centre) - bound < radius
    }

    /// The outward direction of the solid's distance at `point` (its surface normal there,
    /// for a point on or near a capsule or an ellipsoid; from the centre, for a box); up when
    /// it cannot be told (on a capsule's axis, at an ellipsoid's centre).
    pub fn outward(&self, point: Vec3) -> Vec3 {
        let away = match *self {
            Shape::Capsule { a, b, .. } => {
                let axis = b - a;
                let t = ((point - a).dot(axis) / axis.length_squared().max(f32::EPSILON))
                    .clamp(0.0, 1.0);
                point - (a + axis * t)
            }
            Shape::Ellipsoid { centre, radii } => (point - centre) / (radii * radii),
            Shape::Box { centre, .. } => point - centre,
        };
        away.normalize_or(Vec3::Y)
    }
}

/// A named primitive attached to a joint.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyPart {
    /// What the part is (`head`, `l_forearm`, `r_digit2_distal`).
    pub name: String,
    /// The joint that carries it.
    pub joint: JointId,
    /// The solid, in the joint's frame.
    pub shape: Shape,
}

/// Every primitive of one avatar's body.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyGeometry {
    parts: Vec<BodyPart>,
    /// Rest world position of each part's joint, to convert between rest world and local.
    joint_centres: Vec<Vec3>,
}

// Proportions of the default body, as fractions of the measurement named in each constant.
// They are adult anthropometric means checked against the H-Anim default landmarks.

/// Upper-arm radius: 45 mm on the default arm (reference §5 item 9).
pub const UPPER_ARM_RADIUS_PER_LENGTH: f32 = 0.045 / 0.30335;
/// Forearm radius below the elbow: 40 mm on the default arm.
pub const FOREARM_RADIUS_ELBOW_PER_LENGTH: f32 = 0.040 / 0.2696;
/// Forearm radius at the wrist: half the wrist's depth, 25 mm on the default arm.
pub const FOREARM_RADIUS_WRIST_PER_LENGTH: f32 = 0.025 / 0.2696;
/// Finger radius: 9.5 mm (a 19 mm index finger) on the default 76 mm knuckle breadth.
pub const FINGER_RADIUS_PER_BREADTH: f32 = 0.0095 / 0.07604;
/// Thumb radius: 11 mm on the default hand.
pub const THUMB_RADIUS_PER_BREADTH: f32 = 0.011 / 0.07604;
/// The thenar eminence is about twice as thick as the thumb at its base (default 22 mm).
pub const THENAR_RADIUS_PER_THUMB_RADIUS: f32 = 2.0;
/// Palm thickness (back to palm skin): 30 mm on the default hand.
pub const PALM_THICKNESS_PER_BREADTH: f32 = 0.030 / 0.07604;
/// Neck radius: 55 mm (the neck's front at the default Adam's apple) per default head width.
pub const NECK_RADIUS_PER_HEAD_WIDTH: f32 = 0.055 / 0.155;
/// Torso half-width at the chest, as a fraction of half the shoulder-joint spacing: the
/// default chest is 0.33 m wide.
pub const CHEST_HALF_WIDTH_PER_HALF_SHOULDER: f32 = 0.165 / 0.1968;
/// Abdomen and pelvis half-widths per half shoulder spacing (0.29 m and 0.34 m wide).
pub const ABDOMEN_HALF_WIDTH_PER_HALF_SHOULDER: f32 = 0.145 / 0.1968;
/// Pelvis half-width per half shoulder spacing.
pub const PELVIS_HALF_WIDTH_PER_HALF_SHOULDER: f32 = 0.17 / 0.1968;
/// Abdomen depth per chest depth (0.21 m on the default 0.24 m chest).
pub const ABDOMEN_DEPTH_PER_TORSO_DEPTH: f32 = 0.21 / 0.24;
/// Pelvis depth per chest depth.
pub const PELVIS_DEPTH_PER_TORSO_DEPTH: f32 = 0.22 / 0.24;

impl BodyGeometry {
    /// The primitives of a body with these measurements on this skeleton.
    pub fn build(m: &Measurements, skeleton: &Skeleton) -> BodyGeometry {
        let mut builder = Builder {
            skeleton,
            parts: Vec::new(),
        };
        builder.head(m);
        builder.trunk(m);
        for side in Side::BOTH {
            builder.arm(m, side);
            builder.hand(m, side);
        }
        BodyGeometry {
            joint_centres: skeleton.joints().iter().map(|j| j.rest_centre).collect(),
            parts: builder.parts,
        }
    }

    /// All parts.
    pub fn parts(&self) -> &[BodyPart] {
        &self.parts
    }

    /// The part called `name`.
    pub fn part(&self, name: &str) -> Option<&BodyPart> {
        self.parts.iter().find(|p| p.name == name)
    }

    /// A part's shape moved into rest world coordinates (for site derivation and display of
    /// the rest pose).
    pub fn rest_shape(&self, part: &BodyPart) -> Shape {
        let origin = self.joint_centres[part.joint.0];
        match part.shape {
            Shape::Capsule {
                a,
                b,
                radius_a,
                radius_b,
            } => Shape::Capsule {
                a: a + origin,
                b: b + origin,
                radius_a,
                radius_b,
            },
            Shape::Ellipsoid { centre, radii } => Shape::Ellipsoid {
                centre: centre + origin,
                radii,
            },
            Shape::Box {
                centre,
                half_extents,
            } => Shape::Box {
                centre: centre + origin,
                half_extents,
            },
        }
    }

    /// Signed distance from a rest-pose world point to the nearest body surface, and the
    /// part it is nearest to.
    pub fn rest_distance(&self, point: Vec3) -> (f32, &BodyPart) {
        self.rest_nearest(point, |_| true)
            .expect("a body has parts")
    }

    /// [`BodyGeometry::rest_distance`] among the parts `keep` accepts; `None` when it
    /// accepts none.
    pub fn rest_nearest(
        &self,
        point: Vec3,
        keep: impl Fn(&BodyPart) -> bool,
    ) -> Option<(f32, &BodyPart)> {
        self.parts
            .iter()
            .filter(|part| keep(part))
            .map(|part| (self.rest_shape(part).signed_distance(point), part))
            .min_by(|a, b| a.0.total_cmp(&b.0))
    }
}

struct Builder<'s> {
    skeleton: &'s Skeleton,
    parts: Vec<BodyPart>,
}

impl Builder<'_> {
    fn add(&mut self, name: impl Into<String>, joint: &str, world_shape: Shape) {
        let id = self
            .skeleton
            .joint(joint)
            .unwrap_or_else(|| panic!("`{joint}` is an H-Anim LOA-2 joint"));
        let origin = self.skeleton.get(id).rest_centre;
        let shape = match world_shape {
            Shape::Capsule {
                a,
                b,
                radius_a,
                radius_b,
            } => Shape::Capsule {
                a: a - origin,
                b: b - origin,
                radius_a,
                radius_b,
            },
            Shape::Ellipsoid { centre, radii } => Shape::Ellipsoid {
                centre: centre - origin,
                radii,
            },
            Shape::Box {
                centre,
                half_extents,
            } => Shape::Box {
                centre: centre - origin,
                half_extents,
            },
        };
        self.parts.push(BodyPart {
            name: name.into(),
            joint: id,
            shape,
        });
    }

    fn c(&self, name: &str) -> Vec3 {
        self.skeleton.centre_of(name)
    }

    /// Head parts are placed relative to the skull base, scaled per axis by the head
    /// measurements from positions fitted to the default humanoid's head landmarks
    /// (skull tip, sellion, tragion, supramenton, gonion).
    fn head(&mut self, m: &Measurements) {
        let d = Measurements::HANIM_DEFAULT;
        let scale = Vec3::new(
            m.head_width / d.head_width,
            m.head_height / d.head_height,
            m.head_depth / d.head_depth,
        );
        let base = self.c("skullbase");
        let at = |offset: [f32; 3]| base + Vec3::from(offset) * scale;
        let radii = |r: [f32; 3]| Vec3::from(r) * scale;
        self.add(
            "cranium",
            "skullbase",
            Shape::Ellipsoid {
                centre: at([0.0006, 0.0245, -0.0251]),
                radii: radii([0.0775, 0.105, 0.0985]),
            },
        );
        self.add(
            "jaw",
            "skullbase",
            Shape::Ellipsoid {
                centre: at([0.0006, -0.041, 0.0064]),
                radii: radii([0.058, 0.062, 0.062]),
            },
        );
        self.add(
            "nose",
            "skullbase",
            Shape::Ellipsoid {
                centre: at([0.0006, -0.0209, 0.0744]),
                radii: radii([0.016, 0.028, 0.018]),
            },
        );
        for side in Side::BOTH {
            self.add(
                format!("{}ear", side.prefix()),
                "skullbase",
                Shape::Ellipsoid {
                    centre: at([0.0006 + side.sign() * 0.0745, 0.012, 0.0]),
                    radii: radii([0.009, 0.031, 0.017]),
                },
            );
        }
        let neck_radius = m.head_width * NECK_RADIUS_PER_HEAD_WIDTH;
        let neck_bottom = self.c("vt1") + Vec3::new(0.0, 0.0, 0.035 * scale.z);
        let neck_top = base + Vec3::new(0.0, -0.02 * scale.y, -0.02 * scale.z);
        self.add(
            "neck",
            "vc4",
            Shape::Capsule {
                a: neck_bottom,
                b: neck_top,
                radius_a: neck_radius,
                radius_b: neck_radius,
            },
        );
    }

    /// Chest, abdomen and pelvis ellipsoids around the spine, sized by shoulder width and
    /// torso depth; their centres sit in front of the spine as the default humanoid's
    /// thelion/navel/spine landmarks require.
    fn trunk(&mut self, m: &Measurements) {
        let d = Measurements::HANIM_DEFAULT;
        let half_shoulder = m.shoulder_width / 2.0;
        let depth = m.torso_depth / 2.0;
        let vertical = self.c("skullbase").y / 1.6209;
        let depth_scale = m.torso_depth / d.torso_depth;
        let mid_x = (self.c("l_shoulder").x + self.c("r_shoulder").x) / 2.0;
        let spine_z = self.c("vt6").z;
        let front_of_spine = |z: f32| spine_z + z * depth_scale;
        self.add(
            "chest",
            "vt6",
            Shape::Ellipsoid {
                centre: Vec3::new(mid_x, 1.335 * vertical, front_of_spine(0.08)),
                radii: Vec3::new(
                    half_shoulder * CHEST_HALF_WIDTH_PER_HALF_SHOULDER,
                    0.16 * vertical,
                    depth,
                ),
            },
        );
        self.add(
            "abdomen",
            "vl1",
            Shape::Ellipsoid {
                centre: Vec3::new(mid_x, 1.14 * vertical, front_of_spine(0.075)),
                radii: Vec3::new(
                    half_shoulder * ABDOMEN_HALF_WIDTH_PER_HALF_SHOULDER,
                    0.17 * vertical,
                    depth * ABDOMEN_DEPTH_PER_TORSO_DEPTH,
                ),
            },
        );
        self.add(
            "pelvis",
            "humanoid_root",
            Shape::Ellipsoid {
                centre: Vec3::new(mid_x, 0.94 * vertical, front_of_spine(0.07)),
                radii: Vec3::new(
                    half_shoulder * PELVIS_HALF_WIDTH_PER_HALF_SHOULDER,
                    0.13 * vertical,
                    depth * PELVIS_DEPTH_PER_TORSO_DEPTH,
                ),
            },
        );
    }

    fn arm(&mut self, m: &Measurements, side: Side) {
        let p = side.prefix();
        let shoulder = self.c(&format!("{p}shoulder"));
        let elbow = self.c(&format!("{p}elbow"));
        let wrist = self.c(&format!("{p}radiocarpal"));
        let upper_radius = m.upper_arm * UPPER_ARM_RADIUS_PER_LENGTH;
        self.add(
            format!("{p}upperarm"),
            &format!("{p}shoulder"),
            Shape::Capsule {
                a: shoulder,
                b: elbow,
                radius_a: upper_radius,
                radius_b: upper_radius,
            },
        );
        self.add(
            format!("{p}forearm"),
            &format!("{p}elbow"),
            Shape::Capsule {
                a: elbow,
                b: wrist,
                radius_a: m.forearm * FOREARM_RADIUS_ELBOW_PER_LENGTH,
                radius_b: m.forearm * FOREARM_RADIUS_WRIST_PER_LENGTH,
            },
        );
    }

    /// Palm box from the wrist to the knuckles, and one capsule per phalanx (the distal one
    /// ends a radius short of the tip, so its surface passes through the fingertip site).
    fn hand(&mut self, m: &Measurements, side: Side) {
        let p = side.prefix();
        let wrist = self.c(&format!("{p}radiocarpal"));
        let knuckles: Vec<Vec3> = (2..=5)
            .map(|n| self.c(&format!("{p}metacarpophalangeal_{n}")))
            .collect();
        let knuckle_y = knuckles.iter().map(|k| k.y).sum::<f32>() / 4.0;
        let finger_radius = m.hand_breadth * FINGER_RADIUS_PER_BREADTH;
        let z_max = knuckles.iter().map(|k| k.z).fold(f32::MIN, f32::max) + finger_radius;
        let z_min = knuckles.iter().map(|k| k.z).fold(f32::MAX, f32::min) - finger_radius;
        let x = knuckles.iter().map(|k| k.x).sum::<f32>() / 4.0;
        self.add(
            format!("{p}palm"),
            &format!("{p}radiocarpal"),
            Shape::Box {
                centre: Vec3::new(x, (wrist.y + knuckle_y) / 2.0, (z_max + z_min) / 2.0),
                half_extents: Vec3::new(
                    m.hand_breadth * PALM_THICKNESS_PER_BREADTH / 2.0,
                    (wrist.y - knuckle_y).abs() / 2.0,
                    (z_max - z_min) / 2.0,
                ),
            },
        );
        for digit in 1..=5u8 {
            let radius = if digit == 1 {
                m.hand_breadth * THUMB_RADIUS_PER_BREADTH
            } else {
                finger_radius
            };
            let chain = digit_chain(digit);
            let names: Vec<String> = chain.iter().map(|j| format!("{p}{j}_{digit}")).collect();
            let tip_name = format!("{p}carpal_distal_phalanx_{digit}_tip");
            let tip = self
                .skeleton
                .end_sites()
                .iter()
                .find(|s| s.name == tip_name)
                .map(|s| self.skeleton.end_site_rest_position(s))
                .expect("every digit has a tip");
            // Phalanges start at the MCP (index 1 in the chain).
            let mut points: Vec<Vec3> = names[1..].iter().map(|n| self.c(n)).collect();
            let last = *points.last().expect("digit chains have joints");
            points.push(tip - (tip - last).normalize_or_zero() * radius);
            if digit == 1 {
                // The thumb's metacarpal is the ball of the thumb (thenar), a thicker capsule.
                self.add(
                    format!("{p}digit1_metacarpal"),
                    &names[0],
                    Shape::Capsule {
                        a: self.c(&names[0]),
                        b: points[0],
                        radius_a: radius * THENAR_RADIUS_PER_THUMB_RADIUS,
                        radius_b: radius,
                    },
                );
            }
            let phalanges: &[&str] = if digit == 1 {
                &["proximal", "distal"]
            } else {
                &["proximal", "middle", "distal"]
            };
            for (segment, pair) in points.windows(2).enumerate() {
                self.add(
                    format!("{p}digit{digit}_{}", phalanges[segment]),
                    &names[segment + 1],
                    Shape::Capsule {
                        a: pair[0],
                        b: pair[1],
                        radius_a: radius,
                        radius_b: radius,
                    },
                );
            }
        }
    }
}

/// H-Anim joint-name stems of one digit's chain, base first (without side prefix and digit
/// suffix).
pub fn digit_chain(digit: u8) -> &'static [&'static str] {
    if digit == 1 {
        &[
            "carpometacarpal",
            "metacarpophalangeal",
            "carpal_interphalangeal",
        ]
    } else {
        &[
            "carpometacarpal",
            "metacarpophalangeal",
            "carpal_proximal_interphalangeal",
            "carpal_distal_interphalangeal",
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_capsule_reaches_into_a_solid_by_its_radius_less_its_axis_distance() {
        // An ellipsoid flattened to 50 mm in y; a capsule across its top, axis 60 mm up.
        let ellipsoid = Shape::Ellipsoid {
            centre: Vec3::ZERO,
            radii: Vec3::new(0.1, 0.05, 0.1),
        };
        let across = |y: f32| (Vec3::new(-0.2, y, 0.0), Vec3::new(0.2, y, 0.0));
        let (a, b) = across(0.06);
        assert!((ellipsoid.capsule_penetration(a, b, 0.02) - 0.01).abs() < 1e-5);
        assert_eq!(ellipsoid.capsule_penetration(a, b, 0.009), 0.0);
        // Its deepest point need not be an end: a capsule 20 mm under the top.
        let (a, b) = across(0.03);
        let through = ellipsoid.capsule_penetration(a, b, 0.01);
        assert!((through - 0.03).abs() < 1e-4, "{through}");
        // Far away (clear of the bounding sphere) and touching: nothing.
        let (a, b) = across(0.5);
        assert_eq!(ellipsoid.capsule_penetration(a, b, 0.1), 0.0);
        // A capsule solid: exact, as the segment distance gives it.
        let neck = Shape::Capsule {
            a: Vec3::ZERO,
            b: Vec3::Y * 0.1,
            radius_a: 0.05,
            radius_b: 0.05,
        };
        let (a, b) = (Vec3::new(0.06, -0.1, 0.0), Vec3::new(0.06, 0.2, 0.0));
        assert!((neck.capsule_penetration(a, b, 0.015) - 0.005).abs() < 1e-5);
    }
}
