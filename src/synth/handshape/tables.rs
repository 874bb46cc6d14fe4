//! The per-joint angle tables the handshapes are built from (degrees in the tables, radians
//! out). Ranges are the §3.4 anatomical limits; shape rows are my settings, each chosen to
//! look like the HamNoSys glyph and checked against the geometry by the tests.

use crate::avatar::JointLimits;
use crate::phonology::{Handshape, ThumbCode};

/// Full flexion per bending-code step 4, MCP / PIP / DIP: AAOS 90 / 100 / 90, with the DIP
/// at Eaton's 80 so that code 4 at both IP joints keeps DIP ≈ ⅔·PIP·(1.2) (Rijpkema & Girard
/// 1991 coupling, loosely).
pub const FULL_FLEXION_DEG: [f32; 3] = [90.0, 100.0, 80.0];

/// A closed (unselected) finger: fist flexion MCP / PIP / DIP. MCP and PIP at their code-4
/// values; DIP ≈ ⅔ of PIP (Rijpkema & Girard 1991).
pub const CLOSED_FINGER_DEG: [f32; 3] = [90.0, 100.0, 67.0];

/// Carpometacarpal cupping of a closed ring and little finger: the palm cups in a fist (§3.4
/// "a fist needs…"; CMC 4/5 let the palm cup). Index and middle CMCs barely move.
pub const CLOSED_CMC_DEG: [f32; 4] = [0.0, 0.0, 5.0, 10.0];

/// Spread (MCP abduction, + toward the thumb) per finger at splay 1: index out, middle
/// central, ring and little away. Within the 20–30° per-finger abduction of §3.4.
pub const SPREAD_DEG: [f32; 4] = [10.0, 0.0, -8.0, -16.0];

/// Finger curl of a pinch (× a solved scale): MCP / PIP / DIP at scale 1.
pub const PINCH_CURL_DEG: [f32; 3] = [45.0, 45.0, 30.0];

/// Finger curl of a cee (× a solved scale): rounder and more open than a pinch.
pub const CEE_CURL_DEG: [f32; 3] = [30.0, 40.0, 25.0];

/// Spread of the bunched fingers of `pinchall` / `ceeall` (toward the middle finger); the
/// little finger's 18° stays inside the avatar's 20° MCP abduction.
pub const BUNCHED_SPREAD_DEG: [f32; 4] = [-4.0, 0.0, 10.0, 18.0];

/// Gap between thumb tip and finger tip of a cee (m): normal 45 mm, tight 25 mm, slack 70
/// mm; my estimates of the glyph's proportions for a hand of 0.19 m.
pub const CEE_GAP: [f32; 3] = [0.025, 0.045, 0.070];

/// Thumb joint angles `[palmar abduction, sweep toward the little finger, MCP, IP]` at the
/// four corners of the thumb-position code (away, across): (0,0) alongside the index,
/// (4,0) out to the side, (0,4) across the palm, (4,4) opposed. Codes in between are
/// bilinear. The rest pose of the H-Anim hand is "out". A thumb exactly "across" is then
/// solved onto the fingers or palm (see `solve`), starting from its table row.
/// "Out" is the rest itself: the H-Anim rest already spreads the thumb to the end of its
/// sweep (`avatar::limits`, thumb CMC). "Across" sweeps to the other end (75°, was 95°,
/// past the range); with its palmar abduction it lies outside the CMC's cone, and the
/// solve's clamp scales both back into it (a row nearer the palm, 25/70/45/35, moved the
/// solved thumbs enough to flip arm placements in `synth_perform_corpus`'s elbow check).
pub const THUMB_CORNERS_DEG: [[f32; 4]; 4] = [
    [5.0, 40.0, 0.0, 0.0],    // (0,0) alongside
    [10.0, 0.0, 0.0, 0.0],    // (4,0) out
    [30.0, 75.0, 25.0, 15.0], // (0,4) across
    [70.0, 50.0, 15.0, 10.0], // (4,4) opposed
];

/// Thumb range `[min, max]` (radians) per thumb angle `[palmar abduction, sweep, MCP, IP]`:
/// the avatar's own anatomical limits (`JointLimits::for_joint`: CMC abduction and
/// flexion, MCP and IP flexion), so that no table row or solved thumb leaves them.
pub fn thumb_range() -> [[f32; 2]; 4] {
    let cmc = JointLimits::for_joint("r_carpometacarpal_1");
    let mcp = JointLimits::for_joint("r_metacarpophalangeal_1");
    let ip = JointLimits::for_joint("r_carpal_interphalangeal_1");
    [cmc.abduction, cmc.flexion, mcp.flexion, ip.flexion].map(|r| [r.min, r.max])
}

/// Extra thumb flexion at bending code 4 for `bend1`, applied to sweep / MCP / IP.
pub const THUMB_FULL_BEND_DEG: [f32; 3] = [40.0, 55.0, 80.0];

/// Whether fingers 2–5 are extended in a base form (the "selected" fingers).
pub fn selected_fingers(base: Handshape) -> [bool; 4] {
    match base {
        Handshape::Fist | Handshape::Pinch12 | Handshape::Cee12 => [false; 4],
        Handshape::Flat | Handshape::Finger2345 => [true; 4],
        Handshape::Finger2 => [true, false, false, false],
        Handshape::Finger23 | Handshape::Finger23Spread => [true, true, false, false],
        Handshape::Pinch12Open | Handshape::Cee12Open => [false, true, true, true],
        Handshape::PinchAll | Handshape::CeeAll | Handshape::Nondominant => [false; 4],
    }
}

/// The splay a base form has unless notated.
pub fn default_splay(base: Handshape) -> f32 {
    match base {
        Handshape::Finger23Spread | Handshape::Finger2345 => 1.0,
        _ => 0.0,
    }
}

/// The thumb position a base form has unless notated (pinch/cee thumbs are solved instead).
pub fn default_thumb(base: Handshape) -> ThumbCode {
    match base {
        Handshape::Flat => THUMB_ALONGSIDE,
        Handshape::Finger2345 => ThumbCode::from_units([0, 4]),
        _ => THUMB_ACROSS,
    }
}

/// Which fingers curl to meet the thumb in a pinch or cee, if the base form is one.
pub fn opposing_fingers(base: Handshape) -> Option<[bool; 4]> {
    match base {
        Handshape::Pinch12 | Handshape::Pinch12Open | Handshape::Cee12 | Handshape::Cee12Open => {
            Some([true, false, false, false])
        }
        Handshape::PinchAll | Handshape::CeeAll => Some([true; 4]),
        _ => None,
    }
}

/// Thumb alongside the index finger (code 00): the flat hand's thumb.
pub const THUMB_ALONGSIDE: ThumbCode = ThumbCode::from_units([0, 0]);
/// `across` (24): the fist's thumb over the closed fingers.
pub const THUMB_ACROSS: ThumbCode = ThumbCode::from_units([2, 4]);
/// `opposed` (44): the thumb facing the finger pads, the start of a pinch or cee solve.
pub const THUMB_OPPOSED: ThumbCode = ThumbCode::from_units([4, 4]);

/// Thumb angles (degrees) for a thumb-position code (first amount: away from the hand,
/// second: across toward the little finger), bilinear between the corners.
pub fn thumb_angles_deg(position: ThumbCode) -> [f32; 4] {
    let a = position.fraction(0);
    let c = position.fraction(1);
    let [alongside, out, across, opposed] = THUMB_CORNERS_DEG;
    std::array::from_fn(|k| {
        let not_across = alongside[k] + (out[k] - alongside[k]) * a;
        let full_across = across[k] + (opposed[k] - across[k]) * a;
        not_across + (full_across - not_across) * c
    })
}
