//! Arm, hand and digit sites: points on the arm capsules, the palm box and the phalanx
//! capsules, on the four anatomical surfaces of each.
//!
//! Surfaces in the rest pose (arms hanging, palms towards the thighs, thumbs forward): the
//! forearm and hand face their palms medially, so palmar = medial, dorsal = lateral,
//! radial = forward, ulnar = backward. The upper arm and elbow keep the anatomical
//! position's names (palmar = anterior, radial = lateral).

use super::SiteBuilder;
use super::surface;
use crate::avatar::geometry::{BodyGeometry, Shape, digit_chain};
use crate::avatar::locations::{ArmLocation, DigitPart, HandLocation, Surface};
use crate::avatar::measurements::Measurements;
use crate::avatar::skeleton::{Side, Skeleton};
use glam::Vec3;

/// Where along a segment (fraction from its proximal end) the mid-segment sites lie.
const MID_SEGMENT: f32 = 0.5;
/// Nail and pad sit over the middle of the nail bed, 60 % of the way along the distal phalanx.
const NAIL_ALONG_DISTAL: f32 = 0.6;
/// The thumb side of the hand: the radial edge along the index metacarpal, this fraction of
/// the palm's half-length towards the knuckles (the proximal half is the ball of the thumb).
const THUMBSIDE_DISTAL_SHIFT: f32 = 0.6;

pub(super) fn derive(
    out: &mut SiteBuilder<'_>,
    _m: &Measurements,
    skeleton: &Skeleton,
    geometry: &BodyGeometry,
) {
    for side in Side::BOTH {
        arm(out, skeleton, geometry, side);
        hand(out, skeleton, geometry, side);
        for digit in 1..=5 {
            digit_sites(out, skeleton, geometry, side, digit);
        }
    }
}

fn shape(geometry: &BodyGeometry, name: &str) -> Shape {
    let part = geometry
        .part(name)
        .unwrap_or_else(|| panic!("the procedural body has a `{name}`"));
    geometry.rest_shape(part)
}

/// Rest direction of each surface of the forearm and hand.
fn hand_surface(side: Side, surface: Surface) -> Vec3 {
    match surface {
        Surface::Palmar => -side.lateral(),
        Surface::Dorsal => side.lateral(),
        Surface::Radial => Vec3::Z,
        Surface::Ulnar => Vec3::NEG_Z,
    }
}

/// Rest direction of each surface of the upper arm and elbow.
fn upper_arm_surface(side: Side, surface: Surface) -> Vec3 {
    match surface {
        Surface::Palmar => Vec3::Z,
        Surface::Dorsal => Vec3::NEG_Z,
        Surface::Radial => side.lateral(),
        Surface::Ulnar => -side.lateral(),
    }
}

fn arm(out: &mut SiteBuilder<'_>, _skeleton: &Skeleton, geometry: &BodyGeometry, side: Side) {
    let p = side.prefix();
    let upper = shape(geometry, &format!("{p}upperarm"));
    let fore = shape(geometry, &format!("{p}forearm"));
    for surface in Surface::ALL.iter().copied() {
        let (point, normal) =
            surface::capsule_side(&upper, MID_SEGMENT, upper_arm_surface(side, surface));
        out.push_on(
            ArmLocation::UpperArm.site_name(side, surface),
            &format!("{p}shoulder"),
            point,
            normal,
        );
        // The point of the elbow (olecranon) is on the ulna and turns with the forearm; the
        // crease and epicondyles belong to the upper arm.
        let (point, normal) = surface::capsule_side(&upper, 1.0, upper_arm_surface(side, surface));
        let parent = if surface == Surface::Dorsal {
            "elbow"
        } else {
            "shoulder"
        };
        out.push_on(
            ArmLocation::Elbow.site_name(side, surface),
            &format!("{p}{parent}"),
            point,
            normal,
        );
        let (point, normal) =
            surface::capsule_side(&fore, MID_SEGMENT, hand_surface(side, surface));
        out.push_on(
            ArmLocation::LowerArm.site_name(side, surface),
            &format!("{p}elbow"),
            point,
            normal,
        );
    }
    let (point, normal) =
        surface::capsule_side(&upper, 1.0, upper_arm_surface(side, Surface::Palmar));
    out.push_on(
        ArmLocation::ElbowInside.site_name(side, Surface::Palmar),
        &format!("{p}shoulder"),
        point,
        normal,
    );
}

fn hand(out: &mut SiteBuilder<'_>, _skeleton: &Skeleton, geometry: &BodyGeometry, side: Side) {
    let p = side.prefix();
    let fore = shape(geometry, &format!("{p}forearm"));
    let palm = shape(geometry, &format!("{p}palm"));
    let Shape::Box { half_extents, .. } = palm else {
        unreachable!("the palm is a box")
    };
    let wrist_parent = format!("{p}elbow");
    let hand_parent = format!("{p}radiocarpal");
    let (point, normal) = surface::capsule_side(&fore, 1.0, hand_surface(side, Surface::Dorsal));
    out.push_on(
        HandLocation::WristBack.site_name(side),
        &wrist_parent,
        point,
        normal,
    );
    let (point, normal) = surface::capsule_side(&fore, 1.0, hand_surface(side, Surface::Palmar));
    out.push_on(
        HandLocation::WristPulse.site_name(side),
        &wrist_parent,
        point,
        normal,
    );
    let faces = [
        (HandLocation::Palm, Surface::Palmar),
        (HandLocation::HandBack, Surface::Dorsal),
        (HandLocation::ThumbSide, Surface::Radial),
        (HandLocation::PinkySide, Surface::Ulnar),
    ];
    for (location, surface) in faces {
        let shift = if location == HandLocation::ThumbSide {
            Vec3::new(0.0, -THUMBSIDE_DISTAL_SHIFT * half_extents.y, 0.0)
        } else {
            Vec3::ZERO
        };
        let (point, normal) = surface::box_face(&palm, hand_surface(side, surface), shift);
        out.push_on(location.site_name(side), &hand_parent, point, normal);
    }
    // The ball of the thumb is the thenar capsule's palm side; it moves with the thumb's
    // metacarpal (opposition).
    let thenar = shape(geometry, &format!("{p}digit1_metacarpal"));
    let (point, normal) =
        surface::capsule_side(&thenar, MID_SEGMENT, hand_surface(side, Surface::Palmar));
    out.push_on(
        HandLocation::ThumbBall.site_name(side),
        &format!("{p}carpometacarpal_1"),
        point,
        normal,
    );
}

/// Surface directions of one digit segment in the rest pose, made perpendicular to its axis.
struct DigitFrame {
    palmar: Vec3,
    radial: Vec3,
}

impl DigitFrame {
    fn new(side: Side, digit: u8, axis: Vec3, index_base_direction: Vec3) -> DigitFrame {
        let palm = -side.lateral();
        // The thumb's pad faces across the palm (medially and back towards the fingers).
        let palmar_hint = if digit == 1 {
            (palm - Vec3::Z).normalize()
        } else {
            palm
        };
        let palmar = (palmar_hint - axis * axis.dot(palmar_hint)).normalize_or(palm);
        let mut radial = axis.cross(palmar).normalize_or(Vec3::Z);
        // Fingers: radial is towards the thumb (+Z at rest). Thumb: radial faces away from
        // the index finger.
        let wrong_way = if digit == 1 {
            radial.dot(index_base_direction) > 0.0
        } else {
            radial.z < 0.0
        };
        if wrong_way {
            radial = -radial;
        }
        DigitFrame { palmar, radial }
    }

    fn direction(&self, surface: Surface) -> Vec3 {
        match surface {
            Surface::Palmar => self.palmar,
            Surface::Dorsal => -self.palmar,
            Surface::Radial => self.radial,
            Surface::Ulnar => -self.radial,
        }
    }
}

fn digit_sites(
    out: &mut SiteBuilder<'_>,
    skeleton: &Skeleton,
    geometry: &BodyGeometry,
    side: Side,
    digit: u8,
) {
    let p = side.prefix();
    let chain: Vec<String> = digit_chain(digit)
        .iter()
        .map(|j| format!("{p}{j}_{digit}"))
        .collect();
    let segment_names: &[&str] = if digit == 1 {
        &["proximal", "distal"]
    } else {
        &["proximal", "middle", "distal"]
    };
    let segment = |name: &str| shape(geometry, &format!("{p}digit{digit}_{name}"));
    let proximal = segment("proximal");
    let distal = segment(segment_names[segment_names.len() - 1]);
    // The segment that carries the `side` sites: the middle phalanx, or the thumb's proximal.
    let side_segment = segment(segment_names[segment_names.len() - 2]);
    let index_base = skeleton.centre_of(&format!("{p}metacarpophalangeal_2"));
    let palm = shape(geometry, &format!("{p}palm"));
    let frame_of = |shape: &Shape| {
        let Shape::Capsule { a, b, .. } = *shape else {
            unreachable!("phalanges are capsules")
        };
        DigitFrame::new(
            side,
            digit,
            (b - a).normalize_or(Vec3::NEG_Y),
            index_base - a,
        )
    };

    // Tip, nail and pad on the distal phalanx (parent: its joint, the DIP or thumb IP).
    let last_joint = chain.last().expect("digit chains have joints");
    let tip_name = format!("{p}carpal_distal_phalanx_{digit}_tip");
    let tip = skeleton
        .end_sites()
        .iter()
        .find(|s| s.name == tip_name)
        .map(|s| skeleton.end_site_rest_position(s))
        .expect("every digit has a tip");
    let distal_frame = frame_of(&distal);
    let Shape::Capsule { a: distal_a, .. } = distal else {
        unreachable!("phalanges are capsules")
    };
    let tip_axis = (tip - distal_a).normalize_or(Vec3::NEG_Y);
    out.push_on(
        DigitPart::Tip.site_name(side, digit, None),
        last_joint,
        tip,
        tip_axis,
    );
    for (part, surface) in [
        (DigitPart::Nail, Surface::Dorsal),
        (DigitPart::Pad, Surface::Palmar),
    ] {
        let (point, normal) =
            surface::capsule_side(&distal, NAIL_ALONG_DISTAL, distal_frame.direction(surface));
        out.push_on(part.site_name(side, digit, None), last_joint, point, normal);
    }

    // Mid joint and base: the knuckle at the start of the segment after the joint, carried
    // by the bone proximal to it (whose head forms the knuckle).
    let midjoint_segment = segment(segment_names[1]);
    let joints_for = [
        (DigitPart::Base, &proximal, chain[0].as_str()),
        (DigitPart::MidJoint, &midjoint_segment, chain[1].as_str()),
    ];
    for (part, seg, parent) in joints_for {
        let frame = frame_of(seg);
        for surface in part.surfaces().iter().copied() {
            let (point, normal) = surface::capsule_side(seg, 0.0, frame.direction(surface));
            let point = surface::out_of_box(&palm, point, normal);
            out.push_on(
                part.site_name(side, digit, Some(surface)),
                parent,
                point,
                normal,
            );
        }
    }

    let side_parent = &chain[chain.len() - 2];
    let frame = frame_of(&side_segment);
    for surface in DigitPart::Side.surfaces().iter().copied() {
        let (point, normal) =
            surface::capsule_side(&side_segment, MID_SEGMENT, frame.direction(surface));
        out.push_on(
            DigitPart::Side.site_name(side, digit, Some(surface)),
            side_parent,
            point,
            normal,
        );
    }
}
