//! One hand's references over the whole performance: resolved nodes laid end to end, each
//! stretched to its phase (both hands share phase boundaries, so a two-handed sign's hands
//! start and end each movement together).

use super::reference::HandRef;
use super::resolve::Node;
use crate::synth::Side;

/// One node placed in time.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    /// When it starts (s).
    pub start: f32,
    /// How long it lasts in the performance (s); the node is stretched to fit.
    pub length: f32,
    /// What the hand does.
    pub node: Node,
}

/// One hand's timeline.
#[derive(Clone, Debug, PartialEq)]
pub struct HandTimeline {
    /// Which hand.
    pub side: Side,
    /// The reference before the first segment.
    pub rest: HandRef,
    /// Segments in time order, end to end.
    pub segments: Vec<Segment>,
}

impl HandTimeline {
    /// A timeline at rest.
    pub fn new(side: Side, rest: HandRef) -> HandTimeline {
        HandTimeline {
            side,
            rest,
            segments: Vec::new(),
        }
    }

    /// The reference throughout `from..=to` when the hand holds still over all of it: in
    /// the rest before the first segment or in still segments (`Node::is_still`) that all
    /// hold the same reference; `None` otherwise.
    pub fn still_over(&self, from: f32, to: f32) -> Option<HandRef> {
        let first = self.segments.partition_point(|s| s.start <= from);
        let last = self.segments.partition_point(|s| s.start <= to);
        let mut held = (first == 0).then_some(self.rest);
        for segment in &self.segments[first.saturating_sub(1)..last] {
            let node = &segment.node;
            if !node.is_still() || held.is_some_and(|reference| reference != node.start) {
                return None;
            }
            held = Some(node.start);
        }
        held
    }

    /// When the last segment ends (s).
    pub fn end_time(&self) -> f32 {
        self.segments.last().map_or(0.0, |s| s.start + s.length)
    }

    /// The reference at the end of the timeline.
    pub fn current(&self) -> HandRef {
        self.segments.last().map_or(self.rest, |s| s.node.end)
    }

    /// Append `node`, stretched to `length`.
    pub fn push(&mut self, node: Node, length: f32) {
        let start = self.end_time();
        self.segments.push(Segment {
            start,
            length: length.max(0.0),
            node,
        });
    }

    /// The reference at time `t` (s).
    pub fn eval(&self, t: f32) -> HandRef {
        let index = self.segments.partition_point(|s| s.start <= t);
        if index == 0 {
            return self.rest;
        }
        let segment = &self.segments[index - 1];
        let local = if segment.length > 0.0 {
            (t - segment.start) / segment.length * segment.node.duration
        } else {
            segment.node.duration
        };
        segment.node.eval(local, self.side)
    }
}
