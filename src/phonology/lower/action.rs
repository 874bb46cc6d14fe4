//! Lowering actions: elementary movements with their modifiers, targets, groups, splits,
//! non-manual articulators and repetitions into the motion tree.

use super::Remarks;
use super::hand::{direction, extended_config, palm_config, shape_config};
use super::location::{lower_location, lower_location2};
use crate::notation::ast::{self, ActionKind, PathShape, RepetitionKind as AstRepetition};
use crate::notation::values;
use crate::phonology::direction::{EllipseDirection, PlaneDirection};
use crate::phonology::hand::{Digits, HandConfig, HandConfigStep};
use crate::phonology::motion::{
    CircularMotion, CrossKind, DirectedMotion, Motion, MotionKind, Repetition, RepetitionKind,
    Size, SizeChange, WristMove, Zigzag, ZigzagStyle,
};
use crate::phonology::posture::Posture;

/// One action with its repetition.
pub(super) fn lower_action(action: &ast::Action, remarks: &mut Remarks) -> Motion {
    let mut motion = match &action.kind {
        ActionKind::Motion(motion) => elementary(motion, remarks),
        ActionKind::Simultaneous(group) => group_motion(group, MotionKind::Parallel, remarks),
        ActionKind::Sequential(group) => group_motion(group, MotionKind::Sequence, remarks),
        ActionKind::Fusion(group) => {
            let mut motion = group_motion(group, MotionKind::Sequence, remarks);
            motion.common.fused = true;
            motion
        }
        ActionKind::NonManual(unit) => nonmanual_motion(unit, remarks),
        ActionKind::Split(split) => {
            let dominant = side_motion(&split.dominant, remarks);
            let nondominant = side_motion(&split.nondominant, remarks);
            Motion::plain(MotionKind::Split(Box::new((dominant, nondominant))))
        }
    };
    if let Some(target) = &action.target {
        motion = with_target(motion, target, remarks);
    }
    match &action.repetition {
        None => motion,
        Some(repetition) => repeat(motion, repetition),
    }
}

/// A movement to a target location → `tgt_motion` around it (a replacement is already a
/// target posture: the location joins that posture).
fn with_target(mut motion: Motion, target: &ast::Target, remarks: &mut Remarks) -> Motion {
    if let Some(large) = target.large {
        set_large(&mut motion, large, remarks);
    }
    let location = lower_location2(&target.location, remarks);
    if let MotionKind::Target(Some(inner), posture) = &mut motion.kind
        && matches!(inner.kind, MotionKind::ChangePosture)
        && posture.location.is_none()
    {
        posture.location = Some(location);
        return motion;
    }
    Motion::plain(MotionKind::Target(
        Some(Box::new(motion)),
        Posture {
            location: Some(location),
            ..Posture::default()
        },
    ))
}

/// `[ site action ]`: the articulator is named by a `handconfig` with `bodypart` (the site's
/// SiGML name without `ham`) and the action nested in `nonman_motion`.
pub(super) fn nonmanual_motion(unit: &ast::NonManual, remarks: &mut Remarks) -> Motion {
    let body_part = match &unit.articulator {
        ast::Site::Body(level) => level.site.value.sigml_name(),
        ast::Site::Arm(level) => level.site.value.sigml_name(),
    };
    let articulator = HandConfig {
        body_part: Some(body_part.trim_start_matches("ham").to_string()),
        ..HandConfig::default()
    };
    let inner = lower_action(&unit.action, remarks);
    Motion::plain(MotionKind::NonManual(articulator, Box::new(inner)))
}

/// A bracketed group; a group of one is that action itself (gestural composites hold two or
/// more motions).
fn group_motion(
    group: &ast::Group,
    make: fn(Vec<Motion>) -> MotionKind,
    remarks: &mut Remarks,
) -> Motion {
    let mut motions: Vec<Motion> = group
        .actions
        .iter()
        .map(|action| lower_action(action, remarks))
        .collect();
    if motions.len() == 1 {
        return motions.remove(0);
    }
    Motion::plain(make(motions))
}

/// One hand's side of a split: one motion, or a sequence.
fn side_motion(actions: &[ast::Action], remarks: &mut Remarks) -> Motion {
    let mut motions: Vec<Motion> = actions
        .iter()
        .map(|action| lower_action(action, remarks))
        .collect();
    match motions.len() {
        0 => Motion::plain(MotionKind::NoMotion),
        1 => motions.remove(0),
        _ => Motion::plain(MotionKind::Sequence(motions)),
    }
}

/// `hamlargemod` after a target: a large movement to it.
fn set_large(motion: &mut Motion, span: crate::notation::Span, remarks: &mut Remarks) {
    match &mut motion.kind {
        MotionKind::Directed(directed) if directed.size.is_none() => {
            directed.size = Some(Size::Big)
        }
        MotionKind::Circular(circular) if circular.size.is_none() => {
            circular.size = Some(Size::Big)
        }
        _ => remarks.cannot(
            span,
            "a large movement to the target needs a straight or circular movement without its own size",
        ),
    }
}

fn size(value: Option<ast::Leaf<values::Size>>) -> Option<Size> {
    value.map(|leaf| match leaf.value {
        values::Size::Small => Size::Small,
        values::Size::Large => Size::Big,
    })
}

fn size_change(spec: &Option<ast::SizeChangeSpec>) -> (Option<SizeChange>, Option<Size>) {
    match spec {
        None => (None, None),
        Some(spec) => (Some(change(spec.change.value)), size(spec.size)),
    }
}

fn change(value: values::SizeChange) -> SizeChange {
    match value {
        values::SizeChange::Increasing => SizeChange::Increasing,
        values::SizeChange::Decreasing => SizeChange::Decreasing,
    }
}

fn ellipse(value: values::EllipseDirection) -> EllipseDirection {
    match value {
        values::EllipseDirection::Horizontal => EllipseDirection::Horizontal,
        values::EllipseDirection::UpRight => EllipseDirection::UpRight,
        values::EllipseDirection::Vertical => EllipseDirection::Vertical,
        values::EllipseDirection::UpLeft => EllipseDirection::UpLeft,
    }
}

/// A clock position or arc symbol's direction as one of the 8 plane directions.
fn plane(
    value: ast::Leaf<values::Direction>,
    what: &str,
    remarks: &mut Remarks,
) -> Option<PlaneDirection> {
    let letters = value.value.letters();
    let found = PlaneDirection::parse(&letters);
    if found.is_none() {
        remarks.cannot(
            value.span,
            format!("'{letters}' is not one of the 8 {what} directions of gestural SiGML"),
        );
    }
    found
}

/// An elementary movement with its manner, brushing and co-reference tag.
fn elementary(motion: &ast::Motion, remarks: &mut Remarks) -> Motion {
    let kind = match &motion.kind {
        ast::MotionKind::NoMotion(_) => MotionKind::NoMotion,
        ast::MotionKind::Straight(straight) => {
            let mut directed = DirectedMotion {
                direction: Some(direction(straight.direction.value)),
                second_direction: straight
                    .between
                    .as_ref()
                    .map(|between| direction(between.second.value)),
                size: size(straight.size),
                ..DirectedMotion::default()
            };
            match &straight.path {
                None => {}
                Some(PathShape::Arc {
                    arcs,
                    size: arc_size,
                }) => {
                    directed.curve = arcs.first().and_then(|arc| plane(*arc, "curve", remarks));
                    directed.curve_size = size(*arc_size);
                    for extra in arcs.iter().skip(1) {
                        remarks.cannot(
                            extra.span,
                            "gestural SiGML gives a movement one curve; the second arc is dropped",
                        );
                    }
                }
                Some(PathShape::Zigzag {
                    style,
                    size: zigzag_size,
                    ellipse: plane_of_waves,
                    size_change: waves_change,
                }) => {
                    let (change, change_size) = size_change(waves_change);
                    directed.zigzag = Zigzag {
                        style: Some(match style.value {
                            values::ZigzagStyle::Wavy => ZigzagStyle::Wavy,
                            values::ZigzagStyle::Zigzag => ZigzagStyle::Zigzag,
                        }),
                        size: size(*zigzag_size),
                        change,
                        change_size,
                    };
                    directed.ellipse_direction = plane_of_waves.map(|e| ellipse(e.value));
                }
            }
            directed.brushing = brushing(motion, remarks);
            directed.define_name = tag(motion);
            MotionKind::Directed(directed)
        }
        ast::MotionKind::Circle(circle) => {
            let (size_change, size_change_size) = size_change(&circle.size_change);
            let mut circular = CircularMotion {
                axis: Some(direction(circle.axis.value)),
                second_axis: circle
                    .between
                    .as_ref()
                    .map(|between| direction(between.second.value)),
                size: size(circle.size),
                size_change,
                size_change_size,
                ..CircularMotion::default()
            };
            if let Some(revolutions) = &circle.revolutions {
                circular.start = revolutions
                    .start
                    .and_then(|start| plane(start, "clock", remarks));
                circular.end = revolutions.end.and_then(|end| plane(end, "clock", remarks));
                circular.clock_plus = !revolutions.full.is_empty();
                circular.second_clock_plus = revolutions.full.len() > 1;
            }
            if let Some(spec) = &circle.ellipse {
                circular.ellipse_direction = Some(ellipse(spec.direction.value));
                circular.ellipse_size = size(spec.size);
            }
            circular.brushing = brushing(motion, remarks);
            circular.define_name = tag(motion);
            MotionKind::Circular(circular)
        }
        ast::MotionKind::Cross {
            motion: cross,
            size: cross_size,
        } => {
            if let Some(cross_size) = cross_size {
                remarks.cannot(
                    cross_size.span,
                    "crossmotion has no size in gestural SiGML; the size is dropped",
                );
            }
            MotionKind::Cross(Some(match cross.value {
                values::CrossMotion::Plus => CrossKind::Plus,
                values::CrossMotion::X => CrossKind::X,
            }))
        }
        ast::MotionKind::Wrist {
            motion: wrist,
            size: wrist_size,
        } => MotionKind::Wrist {
            motion: Some(match wrist.value {
                values::WristMotion::Nodding => WristMove::Nodding,
                values::WristMotion::Swinging => WristMove::Swinging,
                values::WristMotion::Twisting => WristMove::Twisting,
                values::WristMotion::StirClockwise => WristMove::StirClockwise,
                values::WristMotion::StirCounterClockwise => WristMove::StirCounterClockwise,
            }),
            size: size(*wrist_size),
        },
        ast::MotionKind::Replacement(replacement) => replacement_target(replacement, remarks),
        ast::MotionKind::FingerPlay { digits, .. } => MotionKind::FingerPlay(
            (!digits.is_empty()).then(|| Digits(digits.iter().map(|d| d.value.number()).collect())),
        ),
    };
    if !matches!(kind, MotionKind::Directed(_) | MotionKind::Circular(_)) {
        if let Some(brush) = &motion.brushing {
            remarks.cannot(
                brush.span,
                "only straight and circular movements take a brushing contact in gestural SiGML; it is dropped",
            );
        }
        if let Some(mark) = &motion.tag {
            remarks.cannot(
                mark.span,
                "only straight and circular movements can tag their end location in gestural SiGML; the tag is dropped",
            );
        }
    }
    let mut lowered = Motion::plain(kind);
    for manner in &motion.manner {
        let flags = &mut lowered.common.manner;
        match manner.value {
            values::Manner::Fast => flags.fast = true,
            values::Manner::Slow => flags.slow = true,
            values::Manner::Tense => flags.tense = true,
            values::Manner::Rest => flags.rest = true,
            values::Manner::Halt => flags.halt = true,
        }
    }
    if let Some(large) = motion.manner_large {
        remarks.cannot(
            large,
            "gestural SiGML has no 'large' manner; the hamlargemod after the manner is dropped",
        );
    }
    lowered
}

fn brushing(
    motion: &ast::Motion,
    remarks: &mut Remarks,
) -> Option<Box<crate::phonology::location::Location>> {
    motion
        .brushing
        .as_ref()
        .map(|brush| Box::new(lower_location(&brush.location, remarks)))
}

fn tag(motion: &ast::Motion) -> Option<String> {
    motion
        .tag
        .as_ref()
        .map(|mark| mark.digit.value.number().to_string())
}

/// `hamreplace`: `tgt_motion` with `changeposture` and the new shape and/or orientation as
/// the target posture (shape in one `handconfig`, orientation in the next).
fn replacement_target(replacement: &ast::Replacement, remarks: &mut Remarks) -> MotionKind {
    if let Some(change) = replacement.size_change {
        remarks.cannot(
            change.span,
            "gestural SiGML has no size change for a change of handshape; it is dropped",
        );
    }
    let mut posture = Posture::default();
    if let Some(shape) = &replacement.shape {
        posture
            .hands
            .push(HandConfigStep::Shared(Box::new(shape_config(
                shape, remarks,
            ))));
    }
    match &replacement.orientation {
        None => {}
        Some(ast::ReplacementOrientation::Both(change)) => posture
            .hands
            .push(HandConfigStep::Shared(Box::new(orientation_change(change)))),
        Some(ast::ReplacementOrientation::Split(split)) => {
            posture.hands.push(HandConfigStep::Split {
                dominant: Box::new(orientation_change(&split.dominant)),
                nondominant: Box::new(
                    split
                        .nondominant
                        .as_ref()
                        .map(orientation_change)
                        .unwrap_or_default(),
                ),
            })
        }
    }
    MotionKind::Target(
        Some(Box::new(Motion::plain(MotionKind::ChangePosture))),
        posture,
    )
}

fn orientation_change(change: &ast::OrientationChange) -> HandConfig {
    let mut config = change
        .extended
        .as_ref()
        .map(extended_config)
        .unwrap_or_default();
    if let Some(palm) = &change.palm {
        config.overlay(&palm_config(palm));
    }
    config
}

/// Repeat symbols → `rpt_motion` (§3.5: fromstart, fromstart_several, continue,
/// continue_several, reverse); a base shift → `repetition_baseshift`; random repetitions →
/// `manyrandom` in an ellipse; alternation → `alternating`/`second_alternating`.
fn repeat(motion: Motion, repetition: &ast::Repetition) -> Motion {
    let mut lowered = Repetition::default();
    let Some(kind) = &repetition.kind else {
        // Alternation alone: the hands alternate during the motion itself.
        let mut motion = motion;
        motion.common.alternating = !repetition.alternating.is_empty();
        motion.common.second_alternating = repetition.alternating.len() > 1;
        return motion;
    };
    match kind {
        AstRepetition::Simple { first, second, etc } => {
            lowered.kind = Some(repeat_kind(first.value));
            lowered.second_kind = second.map(|second| repeat_kind(second.value));
            lowered.approx = etc.is_some();
        }
        AstRepetition::BaseShift {
            repeat,
            shift,
            size: shift_size,
            size_change: shift_change,
            ..
        } => {
            lowered.kind = Some(repeat_kind(repeat.value));
            lowered.base_shift = Some(direction(shift.value));
            lowered.base_shift_size = size(*shift_size);
            let (change, change_size) = size_change(shift_change);
            lowered.base_shift_change = change;
            lowered.base_shift_change_size = change_size;
        }
        AstRepetition::Random { ellipse: plane, .. } => {
            lowered.kind = Some(RepetitionKind::ManyRandom);
            lowered.approx = true;
            lowered.ellipse_direction = Some(ellipse(plane.value));
        }
    }
    let (change, change_size) = size_change(&repetition.size_change);
    lowered.size_change = change;
    lowered.size_change_size = change_size;
    let mut repeated = Motion::plain(MotionKind::Repeat(Box::new(motion), lowered));
    repeated.common.alternating = !repetition.alternating.is_empty();
    repeated.common.second_alternating = repetition.alternating.len() > 1;
    repeated
}

fn repeat_kind(value: values::Repeat) -> RepetitionKind {
    match value {
        values::Repeat::FromStart => RepetitionKind::FromStart,
        values::Repeat::FromStartSeveral => RepetitionKind::FromStartSeveral,
        values::Repeat::Continue => RepetitionKind::Continue,
        values::Repeat::ContinueSeveral => RepetitionKind::ContinueSeveral,
        values::Repeat::Reverse => RepetitionKind::Reverse,
    }
}
