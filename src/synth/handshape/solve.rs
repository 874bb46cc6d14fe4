//! Assemble a handshape's joint angles from the tables, and solve the thumb of pinch and
//! cee shapes against the hand's geometry.

use glam::{Quat, Vec3};

use super::contact::{ContactProblem, ThumbTarget};
use super::digits::bring_together;
use super::geometry::{HandGeometry, finger_positions, thumb_positions};
use super::spec::{HandshapeError, HandshapeSpec};
use super::tables::{
    BUNCHED_SPREAD_DEG, CEE_CURL_DEG, CEE_GAP, CLOSED_CMC_DEG, CLOSED_FINGER_DEG, FULL_FLEXION_DEG,
    PINCH_CURL_DEG, SPREAD_DEG, THUMB_ACROSS, THUMB_FULL_BEND_DEG, THUMB_OPPOSED, default_splay,
    default_thumb, opposing_fingers, selected_fingers, thumb_angles_deg, thumb_range,
};
use crate::avatar::JointLimits;
use crate::phonology::{BendCode, CeeOpening, FingerPart, Handshape};
use crate::synth::Side;
use crate::synth::side::MirrorFromRight;

/// A contact is solved when thumb tip and target differ by less than this (m): 0.05 mm,
/// twenty times inside the 1 mm the tests demand.
const CONTACT_TOLERANCE: f32 = 5e-5;
/// A thumb resting across the fingers is placed to 1 mm: it is not a contact the notation
/// names, and the target point is itself an estimate (`THUMB_ACROSS_CLEARANCE`).
const ACROSS_TOLERANCE: f32 = 1e-3;
/// Distance (m) from the finger joint centres to the centre of a thumb lying across them:
/// a finger's half-thickness (≈ 9 mm) plus the thumb's (≈ 10 mm), my estimate for an adult
/// hand of 0.19 m.
const THUMB_ACROSS_CLEARANCE: f32 = 0.019;
/// Distance (m) from the palm's joint centres to the centre of a thumb enclosed by the
/// fingers: the palm's half-thickness is behind the joint centres, so the thumb's own
/// half-thickness (≈ 10 mm) above them lays it on the palm.
const THUMB_ENCLOSED_CLEARANCE: f32 = 0.010;
/// Halvings that bring a CMC beyond its limits back inside: 2⁻¹² of the way, < 0.02°.
const CMC_BISECTIONS: usize = 12;

/// All joints straight (code 000).
const STRAIGHT: BendCode = BendCode::from_units([0, 0, 0]);

/// Angles of one finger (radians; flexion + toward the palm, spread + toward the thumb).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FingerAngles {
    /// Carpometacarpal flexion (palm cupping).
    pub cmc: f32,
    /// MCP flexion.
    pub mcp: f32,
    /// MCP abduction toward the thumb.
    pub spread: f32,
    /// PIP flexion.
    pub pip: f32,
    /// DIP flexion.
    pub dip: f32,
}

/// Angles of the thumb (radians).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ThumbAngles {
    /// CMC palmar abduction: the thumb leaves the plane of the palm.
    pub abduction: f32,
    /// CMC sweep toward the little finger (flexion/adduction in the palm plane).
    pub sweep: f32,
    /// MCP flexion.
    pub mcp: f32,
    /// IP flexion.
    pub ip: f32,
}

impl ThumbAngles {
    pub(super) fn from_array(v: [f32; 4]) -> Self {
        ThumbAngles {
            abduction: v[0],
            sweep: v[1],
            mcp: v[2],
            ip: v[3],
        }
    }

    pub(super) fn to_array(self) -> [f32; 4] {
        [self.abduction, self.sweep, self.mcp, self.ip]
    }

    /// Local joint rotations `[cmc, mcp, ip]`, right-hand frame.
    pub(super) fn local_rotations(&self) -> [Quat; 3] {
        [
            Quat::from_rotation_x(self.sweep) * Quat::from_rotation_y(self.abduction),
            Quat::from_rotation_y(self.mcp),
            Quat::from_rotation_y(self.ip),
        ]
    }
}

impl FingerAngles {
    /// Local joint rotations `[cmc, mcp, pip, dip]`, right-hand frame: flexion about +Z
    /// (takes −Y distal toward +X palmar), spread about −X (toward +Z radial). The MCP is a
    /// condyloid joint without active axial rotation, so flexion and spread make one swing
    /// (a rotation about an axis across the finger): applied one after the other they
    /// would turn a flexed, spread finger about its own axis (10° for the little finger of
    /// `pinchall`), which the avatar's limits refuse.
    pub(super) fn local_rotations(&self) -> [Quat; 4] {
        [
            Quat::from_rotation_z(self.cmc),
            Quat::from_scaled_axis(Vec3::Z * self.mcp - Vec3::X * self.spread),
            Quat::from_rotation_z(self.pip),
            Quat::from_rotation_z(self.dip),
        ]
    }
}

/// A posed hand.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandPose {
    /// The thumb.
    pub thumb: ThumbAngles,
    /// Index, middle, ring, little.
    pub fingers: [FingerAngles; 4],
    /// For pinch and cee shapes: how far the thumb tip ended from where it should be (m).
    pub contact_residual: Option<f32>,
}

impl HandPose {
    /// Local rotations of the 19 hand joints, in [`DIGIT_JOINTS`] order, for a hand on `side`.
    ///
    /// [`DIGIT_JOINTS`]: super::DIGIT_JOINTS
    pub fn joint_rotations(&self, side: Side) -> [Quat; 19] {
        let mut out = [Quat::IDENTITY; 19];
        out[..3].copy_from_slice(&self.thumb.local_rotations());
        for (i, f) in self.fingers.iter().enumerate() {
            out[3 + 4 * i..7 + 4 * i].copy_from_slice(&f.local_rotations());
        }
        out.map(|q| side.mirror_right_rotation(q))
    }

    /// Fingertip positions (thumb, index … little) relative to the wrist, in the rest frame
    /// of a hand on `side`.
    pub fn tips(&self, geometry: &HandGeometry, side: Side) -> [Vec3; 5] {
        let thumb = thumb_positions(&geometry.thumb, &self.thumb.local_rotations())[2];
        let mut tips = [side.mirror_right(thumb); 5];
        for (i, f) in self.fingers.iter().enumerate() {
            tips[i + 1] =
                side.mirror_right(finger_positions(&geometry.fingers[i], &f.local_rotations())[3]);
        }
        tips
    }
}

/// The thumb within the avatar's anatomical ranges: each angle within [`thumb_range`], and
/// the CMC's rotation inside the avatar's own CMC limits oriented on this hand's thumb
/// (`JointLimits::excess`: the elliptical cone of sweep and palmar abduction, and the axial
/// turn the two make together). A CMC outside is brought back along the way from rest,
/// both angles scaled alike (the rest is inside the limits).
pub(super) fn clamp_thumb(thumb: ThumbAngles, geometry: &HandGeometry) -> ThumbAngles {
    let range = thumb_range();
    let v = thumb.to_array();
    let mut thumb = ThumbAngles::from_array(std::array::from_fn(|k| {
        v[k].clamp(range[k][0], range[k][1])
    }));
    let name = "r_carpometacarpal_1";
    let mut limits = JointLimits::for_joint(name);
    let bone = (geometry.thumb.mcp - geometry.thumb.cmc).normalize_or(Vec3::Z);
    limits.orient(name, bone);
    let cmc = |k: f32| {
        let scaled = ThumbAngles {
            abduction: thumb.abduction * k,
            sweep: thumb.sweep * k,
            ..thumb
        };
        scaled.local_rotations()[0]
    };
    if limits.excess(cmc(1.0)) > 0.0 {
        let (mut inside, mut outside) = (0.0, 1.0);
        for _ in 0..CMC_BISECTIONS {
            let k = 0.5 * (inside + outside);
            if limits.excess(cmc(k)) > 0.0 {
                outside = k;
            } else {
                inside = k;
            }
        }
        thumb.abduction *= inside;
        thumb.sweep *= inside;
    }
    thumb
}

fn deg(v: f32) -> f32 {
    v.to_radians()
}

fn bend_angles(code: BendCode) -> [f32; 3] {
    std::array::from_fn(|k| deg(FULL_FLEXION_DEG[k] * code.fraction(k)))
}

/// Pose a hand for `spec` on a hand of `geometry`.
pub fn solve_handshape(
    spec: &HandshapeSpec,
    geometry: &HandGeometry,
) -> Result<HandPose, HandshapeError> {
    geometry.validate()?;
    if spec.base == Handshape::Nondominant {
        return Err(HandshapeError::NotAShape);
    }
    let thumb_code = spec.thumb.unwrap_or_else(|| default_thumb(spec.base));
    let splay = spec.splay.unwrap_or_else(|| default_splay(spec.base));
    if !(0.0..=2.0).contains(&splay) {
        return Err(HandshapeError::BadSplay(splay));
    }
    let thumb_contact = spec
        .contacts
        .iter()
        .flatten()
        .find_map(|c| c.thumb_to().map(|finger| (finger, c.part)));
    let opposing = pinch_partners(spec, thumb_contact.map(|(finger, _)| finger));
    let selected = spec.selected.unwrap_or_else(|| match opposing {
        // A pinch of other fingers than its own: the rest are as the base form has the
        // fingers beside the index (extended in the open forms, closed otherwise).
        Some(partners) if opposing != opposing_fingers(spec.base) => {
            if selected_fingers(spec.base)[1] {
                partners.map(|p| !p)
            } else {
                [false; 4]
            }
        }
        _ => selected_fingers(spec.base),
    });
    let mut fingers = [FingerAngles::default(); 4];
    for i in 0..4 {
        let f = &mut fingers[i];
        if selected[i] && opposing.is_none_or(|o| !o[i]) {
            // In a pinch or cee the main bend shapes the fingers that meet the thumb
            // (below); the others take only their own digit's bend.
            let main = if spec.exempted[i] || opposing.is_some() {
                None
            } else {
                spec.bend
            };
            let code = spec.digit_bends[i + 1].or(main).unwrap_or(STRAIGHT);
            [f.mcp, f.pip, f.dip] = bend_angles(code);
            f.spread = deg(SPREAD_DEG[i] * splay);
        } else if opposing.is_none_or(|o| !o[i]) {
            [f.mcp, f.pip, f.dip] = CLOSED_FINGER_DEG.map(deg);
            f.cmc = deg(CLOSED_CMC_DEG[i]);
        }
    }
    for contact in spec.contacts.iter().flatten() {
        if let Some((first, second)) = contact.fingers() {
            bring_together(geometry, &mut fingers, first, second, contact.part);
        }
    }
    for finger in &mut fingers {
        finger.spread = coupled_spread(finger.spread, finger.mcp);
    }
    let mut thumb = ThumbAngles::from_array(thumb_angles_deg(thumb_code).map(deg));
    if let Some(code) = spec.digit_bends[0] {
        let extra: [f32; 3] =
            std::array::from_fn(|k| deg(THUMB_FULL_BEND_DEG[k] * code.fraction(k)));
        thumb.sweep += extra[0];
        thumb.mcp += extra[1];
        thumb.ip += extra[2];
    }
    // A table row plus a notated thumb bend can pass the thumb's range (`bend1` on an
    // across thumb); the joints stop there.
    let mut thumb = clamp_thumb(thumb, geometry);
    let thumb_part = spec.thumb_part.unwrap_or(FingerPart::Tip);
    let mut contact_residual = None;
    let fixed = |target: ThumbTarget, tolerance: f32| ContactProblem {
        geometry,
        fingers: [false; 4],
        curl: [[0.0; 3]; 4],
        cupping: [0.0; 4],
        spread: [0.0; 4],
        gap: 0.0,
        target,
        thumb_part,
        tolerance,
    };
    if let Some(opposing) = opposing {
        let is_cee = spec.base.is_cee();
        // Three or four fingers bunch: the thumb meets the two that lead (the index and
        // middle tips in the pinchall/ceeall glyphs, the middle and ring of NGT D's pinch of
        // 3, 4, 5) and the others gather behind them.
        let bunched = opposing.iter().filter(|o| **o).count() >= 3;
        let (curl, gap) = if is_cee {
            let gap = match spec.cee_opening {
                Some(CeeOpening::Tight) => CEE_GAP[0],
                None => CEE_GAP[1],
                Some(CeeOpening::Slack) => CEE_GAP[2],
            };
            (CEE_CURL_DEG, gap)
        } else {
            (PINCH_CURL_DEG, 0.0)
        };
        let meets = if bunched {
            let mut leading = opposing;
            for i in (0..4).filter(|&i| opposing[i]).skip(2) {
                leading[i] = false;
            }
            leading
        } else {
            opposing
        };
        let target = match thumb_contact {
            Some((finger, part)) if part != FingerPart::Tip => ThumbTarget::Part(finger, part),
            _ => ThumbTarget::Tips,
        };
        // Each meeting finger curls as its bend says (the digit's own, else the main bend
        // unless it is exempted: `pinchall` bent is the flat O), else as pinches and cees
        // curl; the solve scales the curl until the thumb meets it.
        let curl: [[f32; 3]; 4] = std::array::from_fn(|i| {
            let main = if spec.exempted[i] { None } else { spec.bend };
            match spec.digit_bends[i + 1].or(main) {
                Some(code) => bend_angles(code),
                None => curl.map(deg),
            }
        });
        let contact = ContactProblem {
            geometry,
            fingers: meets,
            curl,
            cupping: [0.0; 4],
            // Bunched fingers gather toward the leading pair; a ring or little finger that
            // meets the thumb alone leans toward it as far (NGT HOE's ring finger).
            spread: std::array::from_fn(|i| {
                if bunched || (opposing[i] && i >= 2) {
                    deg(BUNCHED_SPREAD_DEG[i])
                } else {
                    0.0
                }
            }),
            gap,
            target,
            thumb_part,
            tolerance: CONTACT_TOLERANCE,
        };
        let preferred = ThumbAngles::from_array(thumb_angles_deg(THUMB_OPPOSED).map(deg));
        let (solved_thumb, scale, residual) = contact.solve(preferred);
        thumb = solved_thumb;
        for (i, finger) in fingers.iter_mut().enumerate() {
            if opposing[i] {
                *finger = contact.finger(i, scale);
            }
        }
        contact_residual = Some(residual);
    } else if let Some((finger, part)) = thumb_contact {
        // The thumb goes to a part of a finger posed already (NGT K: the thumb at the bent
        // middle finger's middle joint). The finger may curl a little more or less, as a
        // pinch's fingers do, where the thumb cannot reach it as posed (the solve keeps it
        // as near its notated bend as the contact allows).
        let posed = fingers[finger];
        let mut meets = [false; 4];
        meets[finger] = true;
        let mut curl = [[0.0; 3]; 4];
        curl[finger] = [posed.mcp, posed.pip, posed.dip];
        let mut spread = [0.0; 4];
        spread[finger] = posed.spread;
        let mut cupping = [0.0; 4];
        cupping[finger] = posed.cmc;
        let contact = ContactProblem {
            fingers: meets,
            curl,
            spread,
            cupping,
            ..fixed(ThumbTarget::Part(finger, part), CONTACT_TOLERANCE)
        };
        let preferred = ThumbAngles::from_array(thumb_angles_deg(THUMB_OPPOSED).map(deg));
        let (solved_thumb, scale, residual) = contact.solve(preferred);
        thumb = solved_thumb;
        fingers[finger] = contact.finger(finger, scale);
        contact_residual = Some(residual);
    } else if let Some((a, b)) = spec.thumb_between {
        // The thumb's tip pokes out between two fingers at their middle joints (the fig
        // hand: a fist, the thumb between index and middle).
        let target = thumb_between_target(geometry, &fingers, a, b);
        let (solved_thumb, _, residual) =
            fixed(ThumbTarget::Fixed(target), ACROSS_TOLERANCE).solve(thumb);
        thumb = solved_thumb;
        contact_residual = Some(residual);
    } else if spec.thumb_enclosed {
        let target = thumb_enclosed_target(geometry);
        thumb = fixed(ThumbTarget::Fixed(target), ACROSS_TOLERANCE)
            .solve(thumb)
            .0;
    } else if thumb_code == THUMB_ACROSS && spec.digit_bends[0].is_none() {
        let target = thumb_across_target(geometry, &fingers, &selected);
        thumb = fixed(ThumbTarget::Fixed(target), ACROSS_TOLERANCE)
            .solve(thumb)
            .0;
    }
    for finger in &mut fingers {
        finger.spread = coupled_spread(finger.spread, finger.mcp);
    }
    Ok(HandPose {
        thumb,
        fingers,
        contact_residual,
    })
}

/// The fingers that meet the thumb, for a pinch or cee base form: those the notation
/// names (`specialfingers`, `opposedfinger`, or the finger a thumb contact names, which
/// then is the partner), else the base form's own. `None` for every other form.
fn pinch_partners(spec: &HandshapeSpec, thumb_contact: Option<usize>) -> Option<[bool; 4]> {
    let own = opposing_fingers(spec.base)?;
    let partners = spec.opposing.unwrap_or(own);
    Some(match thumb_contact {
        Some(finger) if !partners[finger] => std::array::from_fn(|i| i == finger),
        _ => partners,
    })
}

/// MCP abduction shrinks as the MCP flexes (§3.4 hand couplings; the collateral ligaments
/// tighten in flexion): the spread is kept inside the avatar's elliptical MCP cone
/// (`JointLimits::for_joint`), so a bent finger of a spread hand is spread less, and not at
/// all at full flexion.
fn coupled_spread(spread: f32, mcp: f32) -> f32 {
    let limits = JointLimits::for_joint("r_metacarpophalangeal_2");
    let flexion = if mcp >= 0.0 {
        limits.flexion.max
    } else {
        -limits.flexion.min
    };
    let abduction = if spread >= 0.0 {
        limits.abduction.max
    } else {
        -limits.abduction.min
    };
    if flexion <= 0.0 || abduction <= 0.0 {
        return spread;
    }
    let room = (1.0 - (mcp / flexion).powi(2)).max(0.0).sqrt() * abduction;
    spread.clamp(-room, room)
}

/// Where the tip of a thumb laid across the hand rests: in front of the middle phalanges of
/// the first two closed fingers (fist, finger2, …) or, with every finger extended, in front
/// of the palm's centre; [`THUMB_ACROSS_CLEARANCE`] out from the joint centres.
fn thumb_across_target(
    geometry: &HandGeometry,
    fingers: &[FingerAngles; 4],
    selected: &[bool; 4],
) -> Vec3 {
    let closed: Vec<usize> = (0..4).filter(|i| !selected[*i]).take(2).collect();
    let palmar = Vec3::X * THUMB_ACROSS_CLEARANCE;
    if closed.is_empty() {
        let g = &geometry.fingers;
        let palm = (g[1].mcp + g[2].mcp + g[1].cmc + g[2].cmc) * 0.25;
        return palm + palmar;
    }
    let mut sum = Vec3::ZERO;
    for &i in &closed {
        let p = finger_positions(&geometry.fingers[i], &fingers[i].local_rotations());
        sum += (p[1] + p[2]) * 0.5;
    }
    sum / closed.len() as f32 + palmar
}

/// Where a thumb enclosed by the fingers (`thumbenclosed`, NGT E) lies: across the palm,
/// its tip on the palm side of the middle and ring knuckles, [`THUMB_ENCLOSED_CLEARANCE`] out
/// from the joint centres, so the fingers close over it. A thumb whose metacarpal is as long
/// as the H-Anim one's (8 cm) cannot fold its tip that near its own base; it stops as near
/// as its joints allow, further across the hand than a thumb merely across.
fn thumb_enclosed_target(geometry: &HandGeometry) -> Vec3 {
    let [_, middle, ring, _] = &geometry.fingers;
    middle.mcp.lerp(ring.mcp, 0.5) + Vec3::X * THUMB_ENCLOSED_CLEARANCE
}

/// Where the tip of a thumb between fingers `a` and `b` (0 = index) is: between their middle
/// joints as posed (in a fist, the front knuckles).
fn thumb_between_target(
    geometry: &HandGeometry,
    fingers: &[FingerAngles; 4],
    a: usize,
    b: usize,
) -> Vec3 {
    let pip = |i: usize| finger_positions(&geometry.fingers[i], &fingers[i].local_rotations())[1];
    pip(a).lerp(pip(b), 0.5)
}
