//! Head and trunk sites: points on the head ellipsoids, neck capsule and torso ellipsoids at
//! heights and lateral offsets fixed by the measurements.

use super::SiteBuilder;
use super::surface::{self, SurfacePoint};
use crate::avatar::geometry::{BodyGeometry, Shape, UPPER_ARM_RADIUS_PER_LENGTH};
use crate::avatar::locations::{BodyLocation, Lateral};
use crate::avatar::measurements::Measurements;
use crate::avatar::skeleton::{Side, Skeleton};
use glam::Vec3;

/// Feature heights below the top of the head, as fractions of head height, measured on the
/// H-Anim default head landmarks (top 1.7504, eyebrows 1.655, eyeball centres 1.633,
/// infraorbitale 1.617, mouth 1.560, supramenton 1.541).
const FOREHEAD_DEPTH: f32 = 0.26;
const EYEBROWS_DEPTH: f32 = 0.415;
const EYES_DEPTH: f32 = 0.51;
const CHEEK_DEPTH: f32 = 0.67;
const LIPS_DEPTH: f32 = 0.83;
const CHIN_DEPTH: f32 = 0.93;
/// Eyelids and lips: the upper/lower part sits this fraction of head height above/below the
/// feature's centre line (≈ 8 mm on the default head).
const UPPER_LOWER_SPLIT: f32 = 0.035;
/// Teeth lie this fraction of head height behind the lip surface (≈ 10 mm: lip thickness).
const LIP_THICKNESS: f32 = 0.045;
/// The tongue, shown between the lips, sits half a lip thickness behind the lip surface.
const TONGUE_BEHIND_LIPS: f32 = LIP_THICKNESS / 2.0;
/// The neck site's height, as a fraction of the way from the shoulder joints up to the chin:
/// the Adam's apple (≈ 1.52 m on the default body, below the chin by a quarter of the
/// chin–shoulder drop).
const NECK_HEIGHT_FRACTION: f32 = 0.8;
/// Trunk `at` positions lie half-way between the midline and the shoulder joint (on the
/// default body 98 mm from the midline: the nipple line, thelion x ≈ 83–92 mm).
const TRUNK_AT_FRACTION_OF_HALF_SHOULDER: f32 = 0.5;
/// `beside` positions are this many hand breadths further out than the `at` position on the
/// head: next to the feature, clear of it, still in front of the face.
const HEAD_BESIDE_HAND_BREADTHS: f32 = 1.0;
/// Beside the trunk: outside the hanging upper arm by half a hand breadth, so a hand
/// centred there clears the arm.
const TRUNK_BESIDE_MARGIN_HAND_BREADTHS: f32 = 0.5;

struct Context<'a> {
    m: &'a Measurements,
    skeleton: &'a Skeleton,
    geometry: &'a BodyGeometry,
    top: f32,
    mid_x: f32,
}

impl Context<'_> {
    fn shape(&self, name: &str) -> Shape {
        let part = self
            .geometry
            .part(name)
            .unwrap_or_else(|| panic!("the procedural body has a `{name}`"));
        self.geometry.rest_shape(part)
    }

    fn head_y(&self, depth: f32) -> f32 {
        self.top - depth * self.m.head_height
    }

    /// The surfaces that make up the face, nose included (the bridge of the nose lies between
    /// the eyes).
    fn head_shapes(&self) -> [Shape; 3] {
        [self.shape("cranium"), self.shape("jaw"), self.shape("nose")]
    }

    fn face(&self, x: f32, y: f32) -> SurfacePoint {
        let shapes = self.head_shapes();
        surface::outermost_at(&shapes, x, y, true)
            .map(|(p, _)| p)
            .unwrap_or_else(|| {
                surface::ellipsoid_ray(&shapes[0], Vec3::new(x - self.mid_x, 0.0, 1.0))
            })
    }

    fn half_head(&self) -> f32 {
        self.m.head_width / 2.0
    }
}

pub(super) fn derive(
    out: &mut SiteBuilder<'_>,
    m: &Measurements,
    skeleton: &Skeleton,
    geometry: &BodyGeometry,
) {
    let top = skeleton
        .end_sites()
        .iter()
        .find(|s| s.name == "skull_tip")
        .map(|s| skeleton.end_site_rest_position(s).y)
        .unwrap_or(m.height);
    let mid_x = (skeleton.centre_of("l_shoulder").x + skeleton.centre_of("r_shoulder").x) / 2.0;
    let ctx = Context {
        m,
        skeleton,
        geometry,
        top,
        mid_x,
    };
    head(out, &ctx);
    neck(out, &ctx);
    trunk(out, &ctx);
}

/// Adds a centred feature: its centre, `at` sites at ±`at_x` (from the midline) and
/// `beside` sites a hand breadth further out in the centre's frontal plane.
fn add_centred(
    out: &mut SiteBuilder<'_>,
    ctx: &Context<'_>,
    location: BodyLocation,
    parent: &str,
    at: impl Fn(f32) -> SurfacePoint,
    at_x: f32,
) {
    let (centre, normal) = at(ctx.mid_x);
    out.push_on(location.site_name(Lateral::Centre), parent, centre, normal);
    for side in Side::BOTH {
        let (point, n) = at(ctx.mid_x + side.sign() * at_x);
        out.push_on(
            location.site_name(Lateral::on(side, false)),
            parent,
            point,
            n,
        );
        let beside_x = at_x + HEAD_BESIDE_HAND_BREADTHS * ctx.m.hand_breadth;
        let beside = Vec3::new(ctx.mid_x + side.sign() * beside_x, centre.y, centre.z);
        out.push_on(
            location.site_name(Lateral::on(side, true)),
            parent,
            beside,
            normal,
        );
    }
}

fn head(out: &mut SiteBuilder<'_>, ctx: &Context<'_>) {
    let hw = ctx.half_head();
    let cranium = ctx.shape("cranium");
    let jaw = ctx.shape("jaw");
    let nose = ctx.shape("nose");
    let face_at = |y: f32| move |x: f32| ctx.face(x, y);

    // Top of the head: rays from the cranium's centre, straight up and tilted 35° sideways.
    let tilt = 35f32.to_radians();
    let ray_top = |x: f32| {
        let dx = x - ctx.mid_x;
        let direction = if dx.abs() < 1e-6 {
            Vec3::Y
        } else {
            Vec3::new(dx.signum() * tilt.sin(), tilt.cos(), 0.0)
        };
        surface::ellipsoid_ray(&cranium, direction)
    };
    add_centred(
        out,
        ctx,
        BodyLocation::HeadTop,
        "skullbase",
        ray_top,
        0.5 * hw,
    );

    // The head in general: its upper front; `at` = the temples.
    let ray_head = |x: f32| {
        let dx = x - ctx.mid_x;
        if dx.abs() < 1e-6 {
            surface::ellipsoid_ray(&cranium, Vec3::new(0.0, 0.5, 1.0))
        } else {
            surface::ellipsoid_ray(&cranium, Vec3::new(dx.signum() * 0.8, 0.3, 0.5))
        }
    };
    add_centred(
        out,
        ctx,
        BodyLocation::Head,
        "skullbase",
        ray_head,
        0.8 * hw,
    );
    let (back, back_normal) = surface::ellipsoid_ray(&cranium, Vec3::new(0.0, 0.1, -1.0));
    out.push_on(
        BodyLocation::Head.back_site_name(),
        "skullbase",
        back,
        back_normal,
    );

    let eyes_y = ctx.head_y(EYES_DEPTH);
    let split = UPPER_LOWER_SPLIT * ctx.m.head_height;
    add_centred(
        out,
        ctx,
        BodyLocation::Forehead,
        "skullbase",
        face_at(ctx.head_y(FOREHEAD_DEPTH)),
        0.5 * hw,
    );
    add_centred(
        out,
        ctx,
        BodyLocation::Eyebrows,
        "skullbase",
        face_at(ctx.head_y(EYEBROWS_DEPTH)),
        0.45 * hw,
    );
    add_centred(
        out,
        ctx,
        BodyLocation::Eyes,
        "skullbase",
        face_at(eyes_y),
        0.4 * hw,
    );
    add_centred(
        out,
        ctx,
        BodyLocation::UpperEyelid,
        "skullbase",
        face_at(eyes_y + split),
        0.4 * hw,
    );
    add_centred(
        out,
        ctx,
        BodyLocation::LowerEyelid,
        "skullbase",
        face_at(eyes_y - split),
        0.4 * hw,
    );

    // Nose: the tip of the nose ellipsoid; its sides; the nostrils underneath.
    let Shape::Ellipsoid {
        radii: nose_radii, ..
    } = nose
    else {
        unreachable!("the nose is an ellipsoid")
    };
    let nose_ray = |dir_at: Vec3, dir_side: Vec3| {
        move |x: f32| {
            let dx = x - ctx.mid_x;
            if dx.abs() < 1e-6 {
                surface::ellipsoid_ray(&nose, dir_at)
            } else {
                surface::ellipsoid_ray(&nose, dir_side * Vec3::new(dx.signum(), 1.0, 1.0))
            }
        }
    };
    add_centred(
        out,
        ctx,
        BodyLocation::Nose,
        "skullbase",
        nose_ray(Vec3::Z, Vec3::new(0.8, 0.0, 0.6)),
        nose_radii.x * 0.8,
    );
    add_centred(
        out,
        ctx,
        BodyLocation::Nostrils,
        "skullbase",
        nose_ray(Vec3::new(0.0, -0.8, 0.6), Vec3::new(0.5, -0.7, 0.5)),
        nose_radii.x * 0.5,
    );

    // Mouth.
    let lips_y = ctx.head_y(LIPS_DEPTH);
    let thickness = LIP_THICKNESS * ctx.m.head_height;
    let inside = |y: f32, depth: f32| {
        move |x: f32| {
            let (p, n) = ctx.face(x, y);
            (p - n * depth, n)
        }
    };
    add_centred(
        out,
        ctx,
        BodyLocation::Lips,
        "skullbase",
        face_at(lips_y),
        0.3 * hw,
    );
    add_centred(
        out,
        ctx,
        BodyLocation::UpperLip,
        "skullbase",
        face_at(lips_y + split),
        0.3 * hw,
    );
    add_centred(
        out,
        ctx,
        BodyLocation::LowerLip,
        "skullbase",
        face_at(lips_y - split),
        0.3 * hw,
    );
    add_centred(
        out,
        ctx,
        BodyLocation::Teeth,
        "skullbase",
        inside(lips_y, thickness),
        0.25 * hw,
    );
    add_centred(
        out,
        ctx,
        BodyLocation::UpperTeeth,
        "skullbase",
        inside(lips_y + split, thickness),
        0.25 * hw,
    );
    add_centred(
        out,
        ctx,
        BodyLocation::LowerTeeth,
        "skullbase",
        inside(lips_y - split, thickness),
        0.25 * hw,
    );
    add_centred(
        out,
        ctx,
        BodyLocation::Tongue,
        "skullbase",
        inside(lips_y, TONGUE_BEHIND_LIPS * ctx.m.head_height),
        0.2 * hw,
    );
    add_centred(
        out,
        ctx,
        BodyLocation::Chin,
        "skullbase",
        face_at(ctx.head_y(CHIN_DEPTH)),
        0.3 * hw,
    );
    let under = |x: f32| {
        let dx = x - ctx.mid_x;
        let lateral = if dx.abs() < 1e-6 {
            0.0
        } else {
            dx.signum() * 0.35
        };
        surface::ellipsoid_ray(&jaw, Vec3::new(lateral, -0.85, 0.5))
    };
    add_centred(
        out,
        ctx,
        BodyLocation::UnderChin,
        "skullbase",
        under,
        0.3 * hw,
    );

    // Sided features: one site on each side, and one beside it.
    let margin = 0.5 * ctx.m.hand_breadth;
    for side in Side::BOTH {
        let ear = ctx.shape(&format!("{}ear", side.prefix()));
        let sided = [
            (
                BodyLocation::Ear,
                surface::ellipsoid_ray(&ear, side.lateral()),
            ),
            (
                BodyLocation::Earlobe,
                surface::ellipsoid_ray(&ear, side.lateral() * 0.5 + Vec3::new(0.0, -0.85, 0.15)),
            ),
            (
                BodyLocation::Cheek,
                ctx.face(ctx.mid_x + side.sign() * 0.6 * hw, ctx.head_y(CHEEK_DEPTH)),
            ),
        ];
        for (location, (point, normal)) in sided {
            out.push_on(
                location.site_name(Lateral::on(side, false)),
                "skullbase",
                point,
                normal,
            );
            let beside = point + side.lateral() * margin;
            out.push_on(
                location.site_name(Lateral::on(side, true)),
                "skullbase",
                beside,
                side.lateral(),
            );
        }
    }
}

fn neck(out: &mut SiteBuilder<'_>, ctx: &Context<'_>) {
    let neck = ctx.shape("neck");
    let chin_y = ctx.head_y(CHIN_DEPTH);
    let shoulder_y =
        (ctx.skeleton.centre_of("l_shoulder").y + ctx.skeleton.centre_of("r_shoulder").y) / 2.0;
    let neck_y = shoulder_y + NECK_HEIGHT_FRACTION * (chin_y - shoulder_y);
    let s = surface::capsule_fraction_at_height(&neck, neck_y);
    let around = |x: f32| {
        let dx = x - ctx.mid_x;
        let lateral = if dx.abs() < 1e-6 { 0.0 } else { dx.signum() };
        // `at` sites sit 50° round from the front.
        let angle = 50f32.to_radians();
        let dir = if lateral == 0.0 {
            Vec3::Z
        } else {
            Vec3::new(lateral * angle.sin(), 0.0, angle.cos())
        };
        surface::capsule_side(&neck, s, dir)
    };
    let Shape::Capsule { radius_a, .. } = neck else {
        unreachable!("the neck is a capsule")
    };
    add_centred(
        out,
        ctx,
        BodyLocation::Neck,
        "vc4",
        around,
        radius_a * 50f32.to_radians().sin(),
    );
    let (back, normal) = surface::capsule_side(&neck, s, Vec3::NEG_Z);
    out.push_on(BodyLocation::Neck.back_site_name(), "vc4", back, normal);
}

fn trunk(out: &mut SiteBuilder<'_>, ctx: &Context<'_>) {
    let sk = ctx.skeleton;
    let mean_y = |joint: &str| {
        (sk.centre_of(&format!("l_{joint}")).y + sk.centre_of(&format!("r_{joint}")).y) / 2.0
    };
    let (s, e, w) = (mean_y("shoulder"), mean_y("elbow"), mean_y("radiocarpal"));
    let torso = [
        ctx.shape("chest"),
        ctx.shape("abdomen"),
        ctx.shape("pelvis"),
    ];
    let parents = ["vt6", "vl1", "humanoid_root"];
    let half_shoulder = ctx.m.shoulder_width / 2.0;
    let at_x = TRUNK_AT_FRACTION_OF_HALF_SHOULDER * half_shoulder;
    let upper_arm_radius = ctx.m.upper_arm * UPPER_ARM_RADIUS_PER_LENGTH;
    let beside_x =
        half_shoulder + upper_arm_radius + TRUNK_BESIDE_MARGIN_HAND_BREADTHS * ctx.m.hand_breadth;
    let on_torso = |x: f32, y: f32, front: bool| -> (SurfacePoint, &'static str) {
        match surface::outermost_at(&torso, x, y, front) {
            Some((p, i)) => (p, parents[i]),
            None => (
                (
                    Vec3::new(x, y, if front { 0.1 } else { -0.1 }),
                    if front { Vec3::Z } else { Vec3::NEG_Z },
                ),
                "vt6",
            ),
        }
    };
    // The HamNoSys trunk heights are the neutral-space heights (Kennaway 2001): shoulders s,
    // chest (s+e)/2, stomach e, below the stomach (e+w)/2.
    let levels = [
        (BodyLocation::Shoulders, s),
        (BodyLocation::Chest, (s + e) / 2.0),
        (BodyLocation::Stomach, e),
        (BodyLocation::BelowStomach, (e + w) / 2.0),
    ];
    for (location, y) in levels {
        let ((centre, normal), parent) = on_torso(ctx.mid_x, y, true);
        out.push_on(location.site_name(Lateral::Centre), parent, centre, normal);
        for side in Side::BOTH {
            let ((p, n), at_parent) = on_torso(ctx.mid_x + side.sign() * at_x, y, true);
            out.push_on(
                location.site_name(Lateral::on(side, false)),
                at_parent,
                p,
                n,
            );
            let beside = Vec3::new(ctx.mid_x + side.sign() * beside_x, y, centre.z);
            out.push_on(
                location.site_name(Lateral::on(side, true)),
                parent,
                beside,
                normal,
            );
        }
        let ((back, back_normal), back_parent) = on_torso(ctx.mid_x, y, false);
        out.push_on(location.back_site_name(), back_parent, back, back_normal);
    }

    // Top of the shoulders: on each upper arm's rounded top (carried by the scapula so that
    // it does not swing with the arm); the centre is the top of the chest below the neck.
    let top_y = s + upper_arm_radius;
    let neck = ctx.shape("neck");
    let neck_front = surface::capsule_side(
        &neck,
        surface::capsule_fraction_at_height(&neck, top_y),
        Vec3::Z,
    );
    let ((torso_front, torso_normal), torso_parent) = on_torso(ctx.mid_x, top_y, true);
    let ((centre, normal), parent) = if neck_front.0.z > torso_front.z {
        (neck_front, "vc4")
    } else {
        ((torso_front, torso_normal), torso_parent)
    };
    out.push_on(
        BodyLocation::ShoulderTop.site_name(Lateral::Centre),
        parent,
        centre,
        normal,
    );
    for side in Side::BOTH {
        let shoulder = sk.centre_of(&format!("{}shoulder", side.prefix()));
        let top = shoulder + Vec3::Y * upper_arm_radius;
        let scapula = format!("{}acromioclavicular", side.prefix());
        out.push_on(
            BodyLocation::ShoulderTop.site_name(Lateral::on(side, false)),
            &scapula,
            top,
            Vec3::Y,
        );
        let beside = top
            + side.lateral()
                * (upper_arm_radius + TRUNK_BESIDE_MARGIN_HAND_BREADTHS * ctx.m.hand_breadth);
        out.push_on(
            BodyLocation::ShoulderTop.site_name(Lateral::on(side, true)),
            &scapula,
            beside,
            Vec3::Y,
        );
    }
}
