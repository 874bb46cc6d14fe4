//! Where on a posed digit its notated parts lie (tip, pad, nail, middle joint, base, side),
//! and fingers crossed or held together: what a digit contact (`contactpair` +
//! `contactkind`) asks of the hand. Positions are in the right hand's rest frame, like
//! [`super::geometry`]: −Y distal, +X palmar, +Z radial.

use glam::{Quat, Vec3};

use super::geometry::{FingerGeometry, HandGeometry, ThumbGeometry};
use super::solve::{FingerAngles, ThumbAngles};
use super::tables::FULL_FLEXION_DEG;
use crate::phonology::FingerPart;

/// Half a finger's thickness (m): the skin lies this far from the bone's line, palmar and
/// dorsal. 8 mm, my estimate for an adult hand of 0.19 m (an index is ≈ 16 mm thick).
const FINGER_HALF_THICKNESS: f32 = 0.008;
/// Half the thumb's thickness (m), for its pad and nail: 9 mm.
const THUMB_HALF_THICKNESS: f32 = 0.009;
/// Where along the distal phalanx (from its joint to the tip) the pad and the nail are.
const PAD_ALONG: f32 = 0.6;
/// How far past each other the tips of crossed fingers end, across the hand (m): enough
/// that the crossing reads, not so much that the fingers splay apart again.
const CROSS_OVERLAP: f32 = 0.004;
/// Of the sideways travel that crosses two fingers, the share of the finger that crosses
/// over (the other leans toward it a little).
const CROSS_SHARE: f32 = 0.6;

/// A finger's joint positions `[mcp, pip, dip, tip]` and the world rotations of its four
/// segments `[metacarpal, proximal, middle, distal]` for its angles.
fn finger_chain(g: &FingerGeometry, angles: &FingerAngles) -> ([Vec3; 4], [Quat; 4]) {
    let local = angles.local_rotations();
    let r0 = local[0];
    let r1 = r0 * local[1];
    let r2 = r1 * local[2];
    let r3 = r2 * local[3];
    let mcp = g.cmc + r0 * (g.mcp - g.cmc);
    let pip = mcp + r1 * (g.pip - g.mcp);
    let dip = pip + r2 * (g.dip - g.pip);
    let tip = dip + r3 * (g.tip - g.dip);
    ([mcp, pip, dip, tip], [r0, r1, r2, r3])
}

/// The point of `part` on finger `finger` (0 = index) of a hand posed with `angles`: the
/// skin over the joint or phalanx it names. The middle joint and the side are taken on the
/// radial side, where a thumb coming across touches them (NGT K: the thumb between index
/// and middle finger, at the middle finger's middle joint); the base on the palm side of
/// the knuckle, where a thumb laid across reaches it.
pub fn finger_part_point(
    geometry: &HandGeometry,
    finger: usize,
    angles: &FingerAngles,
    part: FingerPart,
) -> Vec3 {
    let ([mcp, pip, dip, tip], [r0, r1, r2, r3]) = finger_chain(&geometry.fingers[finger], angles);
    let palmar = |r: Quat| r * Vec3::X;
    let radial = |r: Quat| r * Vec3::Z;
    let pad = dip.lerp(tip, PAD_ALONG);
    let skin = FINGER_HALF_THICKNESS;
    match part {
        FingerPart::Tip => tip,
        FingerPart::Pad => pad + palmar(r3) * skin,
        FingerPart::Nail => pad - palmar(r3) * skin,
        FingerPart::MidJoint => pip + radial(r1.slerp(r2, 0.5)) * skin,
        FingerPart::Base => mcp + palmar(r0) * skin,
        FingerPart::Side => pip.lerp(dip, 0.5) + radial(r2) * skin,
    }
}

/// The point of `part` on the thumb posed with `angles`; the pad faces where the thumb
/// flexes to (its IP joint turns about its local Y).
pub fn thumb_part_point(geometry: &HandGeometry, angles: &ThumbAngles, part: FingerPart) -> Vec3 {
    let g: &ThumbGeometry = &geometry.thumb;
    let local = angles.local_rotations();
    let r0 = local[0];
    let r1 = r0 * local[1];
    let r2 = r1 * local[2];
    let mcp = g.cmc + r0 * (g.mcp - g.cmc);
    let ip = mcp + r1 * (g.ip - g.mcp);
    let tip = ip + r2 * (g.tip - g.ip);
    let pad_normal =
        (r2 * Vec3::Y.cross((g.tip - g.ip).normalize_or(Vec3::Z))).normalize_or(Vec3::X);
    let pad = ip.lerp(tip, PAD_ALONG);
    match part {
        FingerPart::Tip => tip,
        FingerPart::Pad => pad + pad_normal * THUMB_HALF_THICKNESS,
        FingerPart::Nail => pad - pad_normal * THUMB_HALF_THICKNESS,
        FingerPart::MidJoint => ip + pad_normal * THUMB_HALF_THICKNESS,
        FingerPart::Base => mcp + pad_normal * THUMB_HALF_THICKNESS,
        FingerPart::Side => ip.lerp(tip, 0.5),
    }
}

/// Bring fingers `first` and `second` (0 = index) together as a contact between them says:
/// with `nail` the first crosses over the back of the second (NGT R: the index over the
/// middle finger), with `pad` over its palmar side; with any other part they lie side by
/// side, touching. Each finger turns at its knuckle only (spread, and for a crossing the
/// lower finger a little more flexion so the other passes over it, up to its full flexion);
/// the avatar's cone limits the spread afterwards like every finger's.
pub fn bring_together(
    geometry: &HandGeometry,
    fingers: &mut [FingerAngles; 4],
    first: usize,
    second: usize,
    part: FingerPart,
) {
    let tip_of = |i: usize, f: &FingerAngles| finger_chain(&geometry.fingers[i], f).0;
    let [mcp_a, .., tip_a] = tip_of(first, &fingers[first]);
    let [mcp_b, .., tip_b] = tip_of(second, &fingers[second]);
    let apart = tip_a.z - tip_b.z;
    if apart.abs() < 1e-6 {
        return;
    }
    let toward = -apart.signum();
    let crossing = matches!(part, FingerPart::Nail | FingerPart::Pad);
    let travel = if crossing {
        apart.abs() + CROSS_OVERLAP
    } else {
        (apart.abs() - 2.0 * FINGER_HALF_THICKNESS).max(0.0)
    };
    let share = if crossing { CROSS_SHARE } else { 0.5 };
    let turn = |distance: f32, length: f32| (distance / length.max(1e-3)).clamp(-1.0, 1.0).asin();
    fingers[first].spread += toward * turn(share * travel, tip_a.distance(mcp_a));
    fingers[second].spread -= toward * turn((1.0 - share) * travel, tip_b.distance(mcp_b));
    if crossing {
        // The finger underneath (palmar of the other) bends a finger's thickness further.
        let under = if part == FingerPart::Nail {
            second
        } else {
            first
        };
        let length = if under == first {
            tip_a.distance(mcp_a)
        } else {
            tip_b.distance(mcp_b)
        };
        let full = FULL_FLEXION_DEG[0].to_radians();
        fingers[under].mcp =
            (fingers[under].mcp + turn(2.0 * FINGER_HALF_THICKNESS, length)).min(full);
    }
}
