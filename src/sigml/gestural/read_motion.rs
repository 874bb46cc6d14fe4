//! Reading the motion tree: leaf motions, composites, targets and repetitions.

use super::attributes::{Attributes, child_elements};
use super::diagnostic::{IssueKind, Report};
use super::read_posture::{
    is_location_element, is_posture_element, read_handconfig, read_location, read_posture_element,
    unexpected,
};
use crate::phonology::motion::{
    CircularMotion, DirectedMotion, Manner, Motion, MotionCommon, MotionKind, Repetition, Zigzag,
};
use crate::phonology::posture::Posture;
use crate::sigml::tree::Element;

/// Element names that are motions (including the NGT lexicon's `no_motion` spelling).
pub(super) fn is_motion_element(name: &str) -> bool {
    matches!(
        name,
        "directedmotion"
            | "circularmotion"
            | "wristmotion"
            | "fingerplay"
            | "crossmotion"
            | "changeposture"
            | "nomotion"
            | "no_motion"
            | "par_motion"
            | "seq_motion"
            | "split_motion"
            | "tgt_motion"
            | "rpt_motion"
            | "nonman_motion"
    )
}

/// Reads one motion element; `None` (with an error) when it cannot be given a meaning.
pub(super) fn read_motion(element: &Element, report: &mut Report) -> Option<Motion> {
    let mut a = Attributes::of(element);
    let common_timing = a.timing(report);
    let manner = Manner {
        fast: a.flag(report, "fast"),
        slow: a.flag(report, "slow"),
        tense: a.flag(report, "tense"),
        rest: a.flag(report, "rest"),
        halt: a.flag(report, "halt"),
    };
    let mut common = MotionCommon {
        timing: common_timing,
        manner,
        bouncing: a.flag(report, "bouncing"),
        fused: a.flag(report, "fused"),
        alternating: a.flag(report, "alternating"),
        second_alternating: a.flag(report, "second_alternating"),
        abs_motion: a.flag(report, "abs_motion"),
        unknown: Default::default(),
    };
    let kind = match element.name.as_str() {
        "directedmotion" => {
            let motion = DirectedMotion {
                direction: a.direction(report, "direction"),
                size: a.keyword(report, "size"),
                second_direction: a.direction(report, "second_direction"),
                second_size: a.keyword(report, "second_size"),
                curve: a.keyword(report, "curve"),
                curve_size: a.keyword(report, "curve_size"),
                zigzag: read_zigzag(&mut a, report),
                ellipse_direction: a.keyword(report, "ellipse_direction"),
                define_name: a.text("def_locname").map(str::to_string),
                brushing: read_brushing(element, report),
            };
            require(element, "direction", motion.direction.is_some(), report);
            MotionKind::Directed(motion)
        }
        "circularmotion" => {
            let motion = CircularMotion {
                axis: a.direction(report, "axis"),
                second_axis: a.direction(report, "second_axis"),
                size: a.keyword(report, "size"),
                start: a.keyword(report, "start"),
                end: a.keyword(report, "end"),
                clock_plus: a.flag(report, "clockplus"),
                second_clock_plus: a.flag(report, "second_clockplus"),
                ellipse_direction: a.keyword(report, "ellipse_direction"),
                ellipse_size: a.keyword(report, "ellipse_size"),
                zigzag: read_zigzag(&mut a, report),
                size_change: a.keyword(report, "incrdecr"),
                size_change_size: a.keyword(report, "incrdecr_size"),
                define_name: a.text("def_locname").map(str::to_string),
                brushing: read_brushing(element, report),
            };
            require(element, "axis", motion.axis.is_some(), report);
            MotionKind::Circular(motion)
        }
        "wristmotion" => {
            let motion = a.keyword(report, "motion");
            require(element, "motion", motion.is_some(), report);
            no_children(element, report);
            MotionKind::Wrist {
                motion,
                size: a.keyword(report, "size"),
            }
        }
        "fingerplay" => {
            no_children(element, report);
            MotionKind::FingerPlay(a.digits(report, "digits"))
        }
        "crossmotion" => {
            no_children(element, report);
            MotionKind::Cross(a.keyword(report, "cross"))
        }
        "changeposture" => {
            no_children(element, report);
            MotionKind::ChangePosture
        }
        "nomotion" => {
            no_children(element, report);
            MotionKind::NoMotion
        }
        "no_motion" => {
            report.warn(
                IssueKind::NonstandardSpelling,
                element.position,
                "<no_motion> is spelled <nomotion> in gestural SiGML; read and written as <nomotion>"
                    .into(),
            );
            no_children(element, report);
            MotionKind::NoMotion
        }
        "par_motion" => MotionKind::Parallel(read_motion_list(element, 2, report)),
        "seq_motion" => MotionKind::Sequence(read_motion_list(element, 2, report)),
        "split_motion" => {
            let motions = read_motion_list(element, 2, report);
            match <[Motion; 2]>::try_from(motions) {
                Ok([dominant, nondominant]) => MotionKind::Split(Box::new((dominant, nondominant))),
                Err(found) => {
                    report.error(
                        IssueKind::Missing,
                        element.position,
                        format!(
                            "<split_motion> needs exactly two motions (dominant, non-dominant), found {}",
                            found.len()
                        ),
                    );
                    return None;
                }
            }
        }
        "tgt_motion" => read_target(element, report)?,
        "rpt_motion" => {
            let repetition = Repetition {
                kind: a.keyword(report, "repetition"),
                second_kind: a.keyword(report, "second_repetition"),
                size_change: a.keyword(report, "repetition_incrdecr"),
                size_change_size: a.keyword(report, "repetition_incrdecr_size"),
                base_shift: a.direction(report, "repetition_baseshift"),
                base_shift_size: a.keyword(report, "baseshift_size"),
                base_shift_change: a.keyword(report, "baseshift_incrdecr"),
                base_shift_change_size: a.keyword(report, "baseshift_incrdecr_size"),
                approx: a.flag(report, "approx_repetition"),
                ellipse_direction: a.keyword(report, "ellipse_direction"),
            };
            let inner = single_motion(element, report)?;
            MotionKind::Repeat(Box::new(inner), repetition)
        }
        "nonman_motion" => {
            let mut articulator = None;
            let mut motion = None;
            for child in child_elements(element, report) {
                if child.name == "handconfig" && articulator.is_none() && motion.is_none() {
                    articulator = Some(read_handconfig(child, report));
                } else if is_motion_element(&child.name) && motion.is_none() {
                    motion = read_motion(child, report);
                } else {
                    unexpected(child, "nonman_motion", report);
                }
            }
            let Some(motion) = motion else {
                report.error(
                    IssueKind::Missing,
                    element.position,
                    "<nonman_motion> needs a motion".into(),
                );
                return None;
            };
            MotionKind::NonManual(articulator.unwrap_or_default(), Box::new(motion))
        }
        _ => {
            unexpected(element, "a sign's motions", report);
            return None;
        }
    };
    common.unknown = a.finish(report);
    Some(Motion { kind, common })
}

fn read_zigzag(a: &mut Attributes<'_>, report: &mut Report) -> Zigzag {
    Zigzag {
        style: a.keyword(report, "zigzag_style"),
        size: a.keyword(report, "zigzag_size"),
        change: a.keyword(report, "zigzag_incrdecr"),
        change_size: a.keyword(report, "zigzag_incrdecr_size"),
    }
}

/// The optional brushing location child of a directed or circular motion.
fn read_brushing(
    element: &Element,
    report: &mut Report,
) -> Option<Box<crate::phonology::location::Location>> {
    let mut brushing = None;
    for child in child_elements(element, report) {
        if is_location_element(&child.name) && brushing.is_none() {
            brushing = read_location(child, report).map(Box::new);
        } else {
            unexpected(child, &element.name, report);
        }
    }
    brushing
}

fn no_children(element: &Element, report: &mut Report) {
    for child in child_elements(element, report) {
        unexpected(child, &element.name, report);
    }
}

/// Reports a missing required attribute (unless a rejected value for it was kept).
fn require(element: &Element, name: &str, present: bool, report: &mut Report) {
    if !present && element.attribute(name).is_none() {
        report.error(
            IssueKind::Missing,
            element.position,
            format!("<{}> needs a {name} attribute", element.name),
        );
    }
}

fn read_motion_list(element: &Element, minimum: usize, report: &mut Report) -> Vec<Motion> {
    let motions: Vec<Motion> = child_elements(element, report)
        .into_iter()
        .filter_map(|child| {
            if is_motion_element(&child.name) {
                read_motion(child, report)
            } else {
                unexpected(child, &element.name, report);
                None
            }
        })
        .collect();
    if motions.len() < minimum {
        report.warn(
            IssueKind::Missing,
            element.position,
            format!(
                "<{}> normally holds at least {minimum} motions, found {}",
                element.name,
                motions.len()
            ),
        );
    }
    motions
}

fn single_motion(element: &Element, report: &mut Report) -> Option<Motion> {
    let mut motions = read_motion_list(element, 1, report);
    if motions.len() > 1 {
        report.error(
            IssueKind::UnexpectedElement,
            element.position,
            format!(
                "<{}> holds one motion; {} extra ignored",
                element.name,
                motions.len() - 1
            ),
        );
    }
    if motions.is_empty() {
        return None;
    }
    Some(motions.swap_remove(0))
}

/// `tgt_motion`: one motion, then the target posture.
fn read_target(element: &Element, report: &mut Report) -> Option<MotionKind> {
    let mut motion = None;
    let mut posture = Posture::default();
    for child in child_elements(element, report) {
        if motion.is_none() && posture.is_empty() && is_motion_element(&child.name) {
            motion = Some(Box::new(read_motion(child, report)?));
        } else if is_posture_element(&child.name) {
            read_posture_element(child, &mut posture, report);
        } else {
            unexpected(child, "tgt_motion", report);
        }
    }
    if motion.is_none() {
        report.warn(
            IssueKind::Missing,
            element.position,
            "<tgt_motion> has no motion before its target posture; the hands move straight to it"
                .into(),
        );
    }
    if posture.is_empty() {
        report.warn(
            IssueKind::Missing,
            element.position,
            "<tgt_motion> has no target posture".into(),
        );
    }
    Some(MotionKind::Target(motion, posture))
}
