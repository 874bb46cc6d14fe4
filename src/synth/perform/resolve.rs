//! Tracks placed in space: each node knows the hand's reference at its start and end, so the
//! reference at any moment is one walk down the tree ([`Node::eval`]). Goals become wrist
//! targets here, with the handshape and rotation they will have on arrival.

use glam::{Quat, Vec3};

use super::course::Course;
use super::detour::{KeepOut, ShoulderReach, bulge};
use super::goal::{HandGoal, HandPart, PinnedPart, PlaceGoal};
use super::hand_point::HandChain;
use super::path::Path;
use super::reference::HandRef;
use super::shape::ShapeVector;
use super::timing::{HANDSHAPE_LEAD, REPEAT_FACTOR, RETURN_FACTOR, transition};
use super::track::{Bend, GoalNote, RepeatMode, RepeatPlan, Stroke, Track};
use crate::notation::Span;
use crate::synth::Side;

/// Below this (m) a return move between repetitions is not worth making (1 cm).
const NEGLIGIBLE_RETURN: f32 = 0.01;

/// A notated target moment, in the node's local time.
#[derive(Clone, Debug, PartialEq)]
pub struct LocalMark {
    /// Local time (s).
    pub time: f32,
    /// Where the hand part should be.
    pub position: Vec3,
    /// The hand part.
    pub part: HandPart,
    /// The wanted rotation, when the goal fixes one.
    pub rotation: Option<Quat>,
    /// Wanted distance from the site (m).
    pub wanted_distance: f32,
    /// Label.
    pub label: String,
    /// Whether the place is against the other hand.
    pub with_other_hand: bool,
    /// Symbols of the goal.
    pub span: Option<Span>,
}

/// A resolved track.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// Duration (s).
    pub duration: f32,
    /// Reference at the start.
    pub start: HandRef,
    /// Reference at the end.
    pub end: HandRef,
    kind: NodeKind,
}

#[derive(Clone, Debug, PartialEq)]
enum NodeKind {
    Stroke(Stroke),
    Seq(Vec<(f32, Node)>),
    Par(Vec<Node>),
    Toward {
        inner: Box<Node>,
        correction: Vec3,
        rotation_change: Quat,
        shape_end: ShapeVector,
        mark: Option<Box<LocalMark>>,
        /// The bow around the body of the wrist's way to `correction` (`super::detour`).
        detour: Vec3,
        bend: Bend,
    },
    /// The inner node bent by `bulge · sin²(πu)` so it passes the brushed place half-way.
    Brush {
        inner: Box<Node>,
        bulge: Vec3,
        mark: Box<LocalMark>,
    },
    /// A straight glide between two references (returns between repetitions, transitions),
    /// bowed by `detour · bulge(s)` around the body (`super::detour`).
    Glide {
        detour: Vec3,
    },
    /// The inner node played backwards.
    Reversed(Box<Node>),
    /// The inner node with its displacements scaled and its time stretched.
    Scaled {
        inner: Box<Node>,
        space: f32,
        time: f32,
    },
}

/// What resolution needs to know about the hand.
pub struct Resolver<'a> {
    /// The hand's joints, to find the notated part relative to the wrist.
    pub chain: &'a HandChain,
    /// The hand.
    pub side: Side,
    /// Where this hand's wrist keeps out of on its way between postures, when the avatar
    /// has a torso.
    pub keep_out: Option<KeepOut>,
    /// The ball round this hand's shoulder its wrist cannot enter.
    pub shoulder: ShoulderReach,
}

impl Resolver<'_> {
    /// The bow of a straight wrist move from `from` to `to` around the body, then round
    /// the shoulder's reach.
    fn detour(&self, from: Vec3, to: Vec3) -> Vec3 {
        let torso = self
            .keep_out
            .map_or(Vec3::ZERO, |keep_out| keep_out.detour(from, to));
        torso + self.shoulder.detour(from, to, torso)
    }

    /// Resolve `track` from the reference `start`.
    pub fn resolve(&self, track: &Track, start: HandRef) -> Node {
        match track {
            Track::Stroke(stroke) => {
                let mut node = Node {
                    duration: stroke.duration,
                    start,
                    end: start,
                    kind: NodeKind::Stroke(stroke.clone()),
                };
                node.end = node.eval(stroke.duration, self.side);
                node
            }
            Track::Seq(parts) => {
                let mut children = Vec::with_capacity(parts.len());
                let (mut time, mut at) = (0.0, start);
                for part in parts {
                    let child = self.resolve(part, at);
                    at = child.end;
                    children.push((time, child));
                    time += children.last().map_or(0.0, |(_, c)| c.duration);
                }
                Node {
                    duration: time,
                    start,
                    end: at,
                    kind: NodeKind::Seq(children),
                }
            }
            Track::Par(parts) => {
                let children: Vec<Node> = parts.iter().map(|p| self.resolve(p, start)).collect();
                let duration = children.iter().map(|c| c.duration).fold(0.0, f32::max);
                let mut node = Node {
                    duration,
                    start,
                    end: start,
                    kind: NodeKind::Par(children),
                };
                node.end = node.eval(duration, self.side);
                node
            }
            Track::Toward(inner, goal, note, bend) => self.toward(inner, goal, note, *bend, start),
            Track::Repeat(inner, plan) => self.repeat(inner, plan, start),
            Track::Brush(inner, place, note) => self.brush(inner, place, note, start),
        }
    }

    fn brush(&self, inner: &Track, place: &PlaceGoal, note: &GoalNote, start: HandRef) -> Node {
        let inner = self.resolve(inner, start);
        let half = 0.5 * inner.duration;
        let middle = inner.eval(half, self.side);
        let offset = self.chain.point(&place.part, &middle.shape);
        let wanted = place.target - middle.rotation * offset;
        let bulge = if wanted.is_finite() {
            wanted - middle.wrist
        } else {
            Vec3::ZERO
        };
        let mark = LocalMark {
            time: half,
            position: place.target,
            part: place.part,
            rotation: None,
            wanted_distance: place.wanted_distance,
            label: format!("{} (brushed)", place.label),
            with_other_hand: place.with_other_hand,
            span: note.span,
        };
        Node {
            duration: inner.duration,
            start,
            end: inner.end,
            kind: NodeKind::Brush {
                inner: Box::new(inner),
                bulge,
                mark: Box::new(mark),
            },
        }
    }

    fn toward(
        &self,
        inner: &Track,
        goal: &HandGoal,
        note: &GoalNote,
        bend: Bend,
        start: HandRef,
    ) -> Node {
        let inner = self.resolve(inner, start);
        let part = goal
            .place
            .as_ref()
            .map_or(inner.end.part.current(), |p| p.part);
        let rotation = goal.rotation.unwrap_or(inner.end.rotation).normalize();
        let shape = goal.shape.unwrap_or(inner.end.shape);
        let (wrist, mark) = match &goal.place {
            Some(place) => {
                let offset = self.chain.point(&place.part, &shape);
                let mark = LocalMark {
                    time: inner.duration,
                    position: place.target,
                    part: place.part,
                    rotation: goal.rotation,
                    wanted_distance: place.wanted_distance,
                    label: place.label.clone(),
                    with_other_hand: place.with_other_hand,
                    span: note.span,
                };
                (place.target - rotation * offset, Some(Box::new(mark)))
            }
            None => (inner.end.wrist, None),
        };
        let end = HandRef {
            wrist: if wrist.is_finite() {
                wrist
            } else {
                inner.end.wrist
            },
            rotation,
            shape,
            part: PinnedPart::at(part),
            swivel_offset: goal
                .swivel_offset
                .filter(|o| o.is_finite())
                .unwrap_or(inner.end.swivel_offset),
        };
        Node {
            duration: inner.duration,
            start,
            end,
            kind: NodeKind::Toward {
                detour: self.detour(start.wrist, end.wrist),
                correction: end.wrist - inner.end.wrist,
                rotation_change: (rotation * inner.end.rotation.conjugate()).normalize(),
                shape_end: shape,
                inner: Box::new(inner),
                mark,
                bend,
            },
        }
    }

    fn repeat(&self, body: &Track, plan: &RepeatPlan, start: HandRef) -> Node {
        let mut children: Vec<(f32, Node)> = Vec::new();
        let mut time = 0.0;
        let mut at = start;
        let mut push = |node: Node, time: &mut f32, at: &mut HandRef| {
            *at = node.end;
            let duration = node.duration;
            children.push((*time, node));
            *time += duration;
        };
        let first = self.resolve(body, start);
        let mut previous = first.clone();
        push(first, &mut time, &mut at);
        let performances = plan.performances.max(1);
        for k in 1..performances {
            let size = plan.size_step.powi(k as i32);
            let base = match &plan.mode {
                RepeatMode::Random(points) => {
                    start.wrist + points.get(k as usize - 1).copied().unwrap_or(Vec3::ZERO)
                }
                _ => start.wrist + plan.base_shift * k as f32,
            };
            match &plan.mode {
                RepeatMode::Reverse => {
                    // Back along the way it came; the next one goes forth again.
                    let node = if k % 2 == 1 {
                        Node {
                            duration: previous.duration * REPEAT_FACTOR,
                            start: previous.end,
                            end: previous.start,
                            kind: NodeKind::Scaled {
                                inner: Box::new(Node {
                                    duration: previous.duration,
                                    start: previous.end,
                                    end: previous.start,
                                    kind: NodeKind::Reversed(Box::new(previous.clone())),
                                }),
                                space: 1.0,
                                time: REPEAT_FACTOR,
                            },
                        }
                    } else {
                        self.again(body, at, size)
                    };
                    push(node, &mut time, &mut at);
                }
                RepeatMode::Continue => {
                    if plan.base_shift.length() > NEGLIGIBLE_RETURN {
                        let to = HandRef {
                            wrist: at.wrist + plan.base_shift,
                            ..at
                        };
                        push(self.glide(at, to), &mut time, &mut at);
                    }
                    let node = self.again(body, at, size);
                    previous = node.clone();
                    push(node, &mut time, &mut at);
                }
                RepeatMode::FromStart | RepeatMode::Random(_) => {
                    let to = HandRef {
                        wrist: base,
                        ..start
                    };
                    if at.wrist.distance(to.wrist) > NEGLIGIBLE_RETURN
                        || at.rotation.angle_between(to.rotation) > 0.05
                    {
                        push(self.glide(at, to), &mut time, &mut at);
                    }
                    let node = self.again(body, at, size);
                    previous = node.clone();
                    push(node, &mut time, &mut at);
                }
            }
        }
        Node {
            duration: time,
            start,
            end: at,
            kind: NodeKind::Seq(children),
        }
    }

    /// The body performed once more from `at`, `size` times as large and a little quicker.
    fn again(&self, body: &Track, at: HandRef, size: f32) -> Node {
        let inner = self.resolve(body, at);
        let mut node = Node {
            duration: inner.duration * REPEAT_FACTOR,
            start: at,
            end: at,
            kind: NodeKind::Scaled {
                inner: Box::new(inner),
                space: size,
                time: REPEAT_FACTOR,
            },
        };
        node.end = node.eval(node.duration, self.side);
        node
    }

    /// A straight glide from `from` to `to`, timed as a return move.
    pub fn glide(&self, from: HandRef, to: HandRef) -> Node {
        Node {
            duration: transition(from.wrist.distance(to.wrist)) * RETURN_FACTOR,
            start: from,
            end: to,
            kind: NodeKind::Glide {
                detour: self.detour(from.wrist, to.wrist),
            },
        }
    }

    /// A transition from `from` to `to` over `duration` (between signs, to and from rest).
    pub fn transition(&self, from: HandRef, to: HandRef, duration: f32) -> Node {
        Node {
            duration,
            start: from,
            end: to,
            kind: NodeKind::Glide {
                detour: self.detour(from.wrist, to.wrist),
            },
        }
    }
}

impl Node {
    /// Whether every sample of the node is its start: a hold, or a glide to where the hand
    /// already is (the idle hand of a one-handed sign is a chain of these). The feed-forward
    /// reads such a stretch once instead of differencing five samples of it.
    pub fn is_still(&self) -> bool {
        self.start == self.end
            && match &self.kind {
                NodeKind::Stroke(stroke) => {
                    matches!(stroke.path, Path::Still)
                        && stroke.wrist.is_none()
                        && stroke.finger_play.is_none()
                }
                NodeKind::Glide { detour } => detour == &Vec3::ZERO,
                _ => false,
            }
    }

    /// The reference at local time `t` (clamped to the node).
    pub fn eval(&self, t: f32, side: Side) -> HandRef {
        let t = if t.is_nan() {
            0.0
        } else {
            t.clamp(0.0, self.duration)
        };
        let u = if self.duration > 0.0 {
            t / self.duration
        } else {
            1.0
        };
        match &self.kind {
            NodeKind::Stroke(stroke) => {
                let s = stroke.course.progress(u);
                let mut out = self.start;
                out.wrist += stroke.path.displacement(s);
                if let Some(wrist) = &stroke.wrist {
                    out.rotation = (out.rotation * wrist.local_rotation(side, s)).normalize();
                }
                if let Some(play) = &stroke.finger_play {
                    let offset = play.offset(u);
                    out.shape = out.shape.plus_change(&ShapeVector([0.0; 24]), &offset);
                }
                out
            }
            NodeKind::Seq(children) => {
                let Some(index) = children.iter().rposition(|(begin, _)| *begin <= t) else {
                    return self.start;
                };
                let (begin, child) = &children[index];
                child.eval(t - begin, side)
            }
            NodeKind::Par(children) => {
                let mut out = self.start;
                let inverse = self.start.rotation.conjugate();
                let mut rotation = Quat::IDENTITY;
                for child in children {
                    let local = if self.duration > 0.0 {
                        t * child.duration / self.duration
                    } else {
                        0.0
                    };
                    let c = child.eval(local, side);
                    out.wrist += c.wrist - self.start.wrist;
                    rotation = (c.rotation * inverse) * rotation;
                    out.shape = out.shape.plus_change(&self.start.shape, &c.shape);
                    if c.part != self.start.part {
                        out.part = c.part;
                    }
                }
                out.rotation = (rotation * self.start.rotation).normalize();
                out
            }
            NodeKind::Toward {
                inner,
                correction,
                rotation_change,
                shape_end,
                detour,
                bend,
                ..
            } => {
                let mut out = inner.eval(t, side);
                let s = Course::MinJerk.progress(u);
                let shape_s = Course::MinJerk.progress(u / HANDSHAPE_LEAD);
                let along = match bend {
                    Bend::Along => s,
                    Bend::Lagging => s * s,
                };
                out.wrist += *correction * along + *detour * bulge(along);
                out.part = out.part.toward(self.end.part.to, s);
                out.swivel_offset += (self.end.swivel_offset - inner.end.swivel_offset) * s;
                out.rotation =
                    (Quat::IDENTITY.slerp(*rotation_change, s) * out.rotation).normalize();
                out.shape = out
                    .shape
                    .plus_change(&inner.end.shape, &inner.end.shape.lerp(shape_end, shape_s));
                out
            }
            NodeKind::Brush { inner, bulge, mark } => {
                let mut out = inner.eval(t, side);
                // sin²: full at the middle, and the bend starts and ends without a jolt.
                let weight = (u * std::f32::consts::PI).sin().powi(2);
                out.wrist += *bulge * weight;
                out.part = PinnedPart {
                    from: out.part.current(),
                    to: mark.part,
                    weight,
                };
                out
            }
            NodeKind::Glide { detour } => {
                let s = Course::MinJerk.progress(u);
                let shape_s = Course::MinJerk.progress(u / HANDSHAPE_LEAD);
                let mut out = self.start.toward(&self.end, s, shape_s);
                out.wrist += *detour * bulge(s);
                out
            }
            NodeKind::Reversed(inner) => inner.eval(
                inner.duration - t * inner.duration / self.duration.max(f32::MIN_POSITIVE),
                side,
            ),
            NodeKind::Scaled { inner, space, time } => {
                let mut out = inner.eval(t / time.max(f32::MIN_POSITIVE), side);
                out.wrist = self.start.wrist + (out.wrist - self.start.wrist) * *space;
                out
            }
        }
    }

    /// The notated target moments inside this node, at `offset` + local time × `scale`.
    pub fn marks(&self, offset: f32, scale: f32, out: &mut Vec<LocalMark>) {
        match &self.kind {
            NodeKind::Stroke(_) | NodeKind::Glide { .. } | NodeKind::Reversed(_) => {}
            NodeKind::Seq(children) => {
                for (begin, child) in children {
                    child.marks(offset + begin * scale, scale, out);
                }
            }
            NodeKind::Par(children) => {
                for child in children {
                    let stretch = if child.duration > 0.0 {
                        self.duration / child.duration
                    } else {
                        1.0
                    };
                    child.marks(offset, scale * stretch, out);
                }
            }
            NodeKind::Toward { inner, mark, .. } => {
                inner.marks(offset, scale, out);
                if let Some(mark) = mark {
                    let mut m = (**mark).clone();
                    m.time = offset + m.time * scale;
                    out.push(m);
                }
            }
            NodeKind::Scaled { inner, time, .. } => inner.marks(offset, scale * time, out),
            NodeKind::Brush { inner, mark, .. } => {
                inner.marks(offset, scale, out);
                let mut m = (**mark).clone();
                m.time = offset + m.time * scale;
                out.push(m);
            }
        }
    }
}
