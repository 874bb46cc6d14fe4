//! Solved handshapes, cached per hand and request: the editor re-synthesizes a sign on every
//! keystroke, and a shape already seen costs one lookup instead of a thumb solve. A
//! "between" shape (`second_handshape`) is the two shapes' joint angles half-way.

use crate::phonology::{HandConfig, Handshape};
use crate::synth::handshape::{
    FingerAngles, HandGeometry, HandPose, HandshapeError, HandshapeSpec, ThumbAngles,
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

/// Solved shapes by hand and request.
#[derive(Clone, Debug, Default)]
pub struct ShapeCache {
    entries: Vec<(Side, ShapeRequest, HandPose)>,
}

/// Most entries kept: a lexicon session touches a few dozen shapes; past this the oldest
/// go (a linear scan of 256 small entries is still far cheaper than one thumb solve).
const CACHE_CAPACITY: usize = 256;

impl ShapeCache {
    /// The pose for `request` on `side`'s hand, solved once.
    pub fn pose(
        &mut self,
        side: Side,
        request: &ShapeRequest,
        geometry: &HandGeometry,
    ) -> Result<HandPose, HandshapeError> {
        if let Some((_, _, pose)) = self
            .entries
            .iter()
            .find(|(s, r, _)| *s == side && r == request)
        {
            return Ok(*pose);
        }
        let first = solve_handshape(&request.first, geometry)?;
        let pose = match &request.second {
            None => first,
            Some(second) => halfway(&first, &solve_handshape(second, geometry)?),
        };
        if self.entries.len() == CACHE_CAPACITY {
            self.entries.remove(0);
        }
        self.entries.push((side, request.clone(), pose));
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
