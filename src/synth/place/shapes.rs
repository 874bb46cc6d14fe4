//! Solved handshapes, cached per hand and request: the editor re-synthesizes a sign on every
//! keystroke, and a shape already seen costs one lookup instead of a thumb solve. A
//! "between" shape (`second_handshape`) is the two shapes' joint angles half-way.

use std::collections::HashMap;

use crate::phonology::{
    BendCode, CeeOpening, Digits, FingerPart, HandConfig, Handshape, ThumbCode,
};
use crate::synth::handshape::spec::fingers_between;
use crate::synth::handshape::{
    DigitContact, FingerAngles, HandGeometry, HandPose, HandshapeError, HandshapeSpec, ThumbAngles,
    solve_handshape,
};
use crate::synth::side::Side;

/// The shape a hand takes when its configuration gives none: the flat hand, HamNoSys's
/// unmarked shape (my choice; a gestural file without `handshape` is rare and reported).
pub const DEFAULT_HANDSHAPE: Handshape = Handshape::Flat;

/// One handshape request: the spec, and the second spec of a "between" shape.
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeRequest {
    /// The first (or only) shape.
    pub first: HandshapeSpec,
    /// The shape it lies half-way to.
    pub second: Option<HandshapeSpec>,
}

impl ShapeRequest {
    /// The request of a configuration; `None` handshape → [`DEFAULT_HANDSHAPE`].
    pub fn from_config(config: &HandConfig) -> Result<ShapeRequest, HandshapeError> {
        let mut first = config.clone();
        if first.handshape.is_none() {
            first.handshape = Some(DEFAULT_HANDSHAPE);
        }
        let first_spec = HandshapeSpec::from_config(&first)?;
        let second = match config.second_handshape {
            None => None,
            Some(shape) => {
                let second = HandConfig {
                    handshape: Some(shape),
                    main_bend: config.second_main_bend.or(config.main_bend),
                    thumb_pos: config.second_thumb_pos,
                    cee_opening: config.second_cee_opening,
                    ..first.clone()
                };
                Some(HandshapeSpec::from_config(&second)?)
            }
        };
        Ok(ShapeRequest {
            first: first_spec,
            second,
        })
    }
}

/// A handshape spec as a hash key (the splay compared by its bits).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
struct SpecKey {
    base: Handshape,
    thumb: Option<ThumbCode>,
    bend: Option<BendCode>,
    digit_bends: [Option<BendCode>; 5],
    selected: Option<[bool; 4]>,
    splay: Option<u32>,
    cee_opening: Option<CeeOpening>,
    opposing: Option<[bool; 4]>,
    exempted: [bool; 4],
    contacts: [Option<DigitContact>; 2],
    thumb_enclosed: bool,
    thumb_part: Option<FingerPart>,
    thumb_between: Option<(usize, usize)>,
}

impl SpecKey {
    fn of(spec: &HandshapeSpec) -> SpecKey {
        SpecKey {
            base: spec.base,
            thumb: spec.thumb,
            bend: spec.bend,
            digit_bends: spec.digit_bends,
            selected: spec.selected,
            splay: spec.splay.map(f32::to_bits),
            cee_opening: spec.cee_opening,
            opposing: spec.opposing,
            exempted: spec.exempted,
            contacts: spec.contacts,
            thumb_enclosed: spec.thumb_enclosed,
            thumb_part: spec.thumb_part,
            thumb_between: spec.thumb_between,
        }
    }
}

type ShapeKey = (Side, SpecKey, Option<SpecKey>);

/// The `handconfig` attributes the handshape solver does not perform yet, by their SiGML
/// names: reported, never dropped silently. A finger opposed to the thumb is performed on a
/// pinch or cee of one finger (it names the thumb's partner), a digit contact when it names
/// two different digits, the thumb's touching part when it touches something, an enclosed
/// thumb or a thumb between two fingers on any shape but a pinch or cee.
pub fn unperformed(config: &HandConfig) -> Vec<&'static str> {
    let one_finger_pinch = matches!(
        config.handshape,
        Some(Handshape::Pinch12 | Handshape::Pinch12Open | Handshape::Cee12 | Handshape::Cee12Open)
    );
    let pinch = config.handshape.is_some_and(|h| {
        h.is_cee()
            || matches!(
                h,
                Handshape::Pinch12 | Handshape::Pinch12Open | Handshape::PinchAll
            )
    });
    let unreadable = |pair: &Option<Digits>, part| {
        pair.as_ref()
            .is_some_and(|p| DigitContact::of(p, part).is_none())
    };
    let thumb_touches = [&config.contact_pair, &config.second_contact_pair]
        .into_iter()
        .flatten()
        .any(|p| p.0.contains(&1));
    let mut out = Vec::new();
    let mut check = |present: bool, name: &'static str| {
        if present {
            out.push(name);
        }
    };
    check(
        unreadable(&config.contact_pair, config.contact_kind),
        "contactpair",
    );
    check(
        unreadable(&config.second_contact_pair, config.second_contact_kind),
        "second_contactpair",
    );
    check(
        config
            .thumb_between
            .as_ref()
            .is_some_and(|b| pinch || fingers_between(b, [false; 4]).is_none()),
        "thumbbetween",
    );
    // A pinch's thumb meets its fingers; it cannot also lie under them.
    check(config.thumb_enclosed && pinch, "thumbenclosed");
    // The part of the thumb that touches, with nothing for it to touch.
    check(
        config.thumb_contact.is_some() && !pinch && !thumb_touches,
        "thumbcontact",
    );
    check(
        config.opposed_finger.is_some() && !one_finger_pinch,
        "opposedfinger",
    );
    out
}

/// Solved shapes by hand and request.
#[derive(Clone, Debug, Default)]
pub struct ShapeCache {
    entries: HashMap<ShapeKey, HandPose>,
}

/// Most entries kept: the NGT lexicon's 2,203 signs use 416 distinct (hand, shape)
/// requests; past this many the cache starts afresh rather than grow without bound.
const CACHE_CAPACITY: usize = 4096;

impl ShapeCache {
    /// The pose for `request` on `side`'s hand, solved once.
    pub fn pose(
        &mut self,
        side: Side,
        request: &ShapeRequest,
        geometry: &HandGeometry,
    ) -> Result<HandPose, HandshapeError> {
        let key = (
            side,
            SpecKey::of(&request.first),
            request.second.as_ref().map(SpecKey::of),
        );
        if let Some(pose) = self.entries.get(&key) {
            return Ok(*pose);
        }
        let first = solve_handshape(&request.first, geometry)?;
        let pose = match &request.second {
            None => first,
            Some(second) => halfway(&first, &solve_handshape(second, geometry)?),
        };
        if self.entries.len() >= CACHE_CAPACITY {
            self.entries.clear();
        }
        self.entries.insert(key, pose);
        Ok(pose)
    }

    /// Number of cached shapes.
    pub fn count(&self) -> usize {
        self.entries.len()
    }
}

fn halfway(a: &HandPose, b: &HandPose) -> HandPose {
    let mid = |x: f32, y: f32| 0.5 * (x + y);
    let finger = |f: &FingerAngles, g: &FingerAngles| FingerAngles {
        cmc: mid(f.cmc, g.cmc),
        mcp: mid(f.mcp, g.mcp),
        spread: mid(f.spread, g.spread),
        pip: mid(f.pip, g.pip),
        dip: mid(f.dip, g.dip),
    };
    HandPose {
        thumb: ThumbAngles {
            abduction: mid(a.thumb.abduction, b.thumb.abduction),
            sweep: mid(a.thumb.sweep, b.thumb.sweep),
            mcp: mid(a.thumb.mcp, b.thumb.mcp),
            ip: mid(a.thumb.ip, b.thumb.ip),
        },
        fingers: std::array::from_fn(|i| finger(&a.fingers[i], &b.fingers[i])),
        contact_residual: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::phonology::ThumbBetween;

    #[test]
    fn only_what_the_solver_cannot_pose_is_reported() {
        let performed = HandConfig {
            handshape: Some(Handshape::Pinch12Open),
            special_fingers: Some(Digits(vec![4])),
            opposed_finger: Some(Digits(vec![4])),
            contact_pair: Some(Digits(vec![1, 2])),
            contact_kind: Some(FingerPart::Nail),
            exempted_digits: Some(Digits(vec![3])),
            thumb_contact: Some(FingerPart::Pad),
            ..HandConfig::default()
        };
        assert!(unperformed(&performed).is_empty());
        let not = HandConfig {
            handshape: Some(Handshape::Flat),
            opposed_finger: Some(Digits(vec![2])),
            second_contact_pair: Some(Digits(vec![3, 3])),
            thumb_contact: Some(FingerPart::Pad),
            ..HandConfig::default()
        };
        assert_eq!(
            unperformed(&not),
            ["second_contactpair", "thumbcontact", "opposedfinger"]
        );
        let enclosed_pinch = HandConfig {
            handshape: Some(Handshape::PinchAll),
            thumb_enclosed: true,
            thumb_between: Some(ThumbBetween::Unspecified),
            ..HandConfig::default()
        };
        assert_eq!(
            unperformed(&enclosed_pinch),
            ["thumbbetween", "thumbenclosed"]
        );
        let fig = HandConfig {
            handshape: Some(Handshape::Fist),
            thumb_between: Some(ThumbBetween::Fingers(Digits(vec![2, 3]))),
            ..HandConfig::default()
        };
        assert!(unperformed(&fig).is_empty());
    }

    #[test]
    fn a_shape_is_solved_once_and_between_lies_half_way() {
        let geometry = HandGeometry::hanim_default();
        let mut cache = ShapeCache::default();
        let fist = HandConfig {
            handshape: Some(Handshape::Fist),
            ..HandConfig::default()
        };
        let request = ShapeRequest::from_config(&fist).unwrap();
        let a = cache.pose(Side::Right, &request, &geometry).unwrap();
        let b = cache.pose(Side::Right, &request, &geometry).unwrap();
        assert_eq!(a, b);
        assert_eq!(cache.count(), 1);
        let between = HandConfig {
            second_handshape: Some(Handshape::Flat),
            ..fist
        };
        let request = ShapeRequest::from_config(&between).unwrap();
        let mid = cache.pose(Side::Right, &request, &geometry).unwrap();
        assert_eq!(cache.count(), 2);
        // Fist index MCP 90°, flat 0° → 45°.
        assert!((mid.fingers[0].mcp.to_degrees() - 45.0).abs() < 0.5);
    }
}
