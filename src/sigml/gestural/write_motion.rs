//! Writing the motion tree.

use super::attributes::AttributeWriter;
use super::write_posture::{handconfig_element, location_element, posture_elements};
use crate::phonology::motion::{Motion, MotionCommon, MotionKind, Zigzag};
use crate::sigml::tree::{Element, Node};

/// One motion element with its children.
pub(super) fn motion_element(motion: &Motion) -> Element {
    let mut w = AttributeWriter::new();
    let mut children: Vec<Element> = Vec::new();
    let name = match &motion.kind {
        MotionKind::Directed(directed) => {
            w.opt("direction", &directed.direction);
            w.opt("size", &directed.size);
            w.opt("second_direction", &directed.second_direction);
            w.opt("second_size", &directed.second_size);
            w.opt("curve", &directed.curve);
            w.opt("curve_size", &directed.curve_size);
            zigzag(&mut w, &directed.zigzag);
            w.opt("ellipse_direction", &directed.ellipse_direction);
            w.opt("def_locname", &directed.define_name);
            children.extend(directed.brushing.as_deref().map(location_element));
            "directedmotion"
        }
        MotionKind::Circular(circular) => {
            w.opt("axis", &circular.axis);
            w.opt("second_axis", &circular.second_axis);
            w.opt("size", &circular.size);
            w.opt("start", &circular.start);
            w.opt("end", &circular.end);
            w.flag("clockplus", circular.clock_plus);
            w.flag("second_clockplus", circular.second_clock_plus);
            w.opt("ellipse_direction", &circular.ellipse_direction);
            w.opt("ellipse_size", &circular.ellipse_size);
            zigzag(&mut w, &circular.zigzag);
            w.opt("incrdecr", &circular.size_change);
            w.opt("incrdecr_size", &circular.size_change_size);
            w.opt("def_locname", &circular.define_name);
            children.extend(circular.brushing.as_deref().map(location_element));
            "circularmotion"
        }
        MotionKind::Wrist { motion, size } => {
            w.opt("motion", motion);
            w.opt("size", size);
            "wristmotion"
        }
        MotionKind::FingerPlay(digits) => {
            w.opt("digits", digits);
            "fingerplay"
        }
        MotionKind::Cross(cross) => {
            w.opt("cross", cross);
            "crossmotion"
        }
        MotionKind::ChangePosture => "changeposture",
        MotionKind::NoMotion => "nomotion",
        MotionKind::Parallel(motions) => {
            children.extend(motions.iter().map(motion_element));
            "par_motion"
        }
        MotionKind::Sequence(motions) => {
            children.extend(motions.iter().map(motion_element));
            "seq_motion"
        }
        MotionKind::Split(pair) => {
            children.push(motion_element(&pair.0));
            children.push(motion_element(&pair.1));
            "split_motion"
        }
        MotionKind::Target(inner, posture) => {
            children.extend(inner.as_deref().map(motion_element));
            children.extend(posture_elements(posture));
            "tgt_motion"
        }
        MotionKind::Repeat(inner, repetition) => {
            w.opt("repetition", &repetition.kind);
            w.opt("second_repetition", &repetition.second_kind);
            w.opt("repetition_incrdecr", &repetition.size_change);
            w.opt("repetition_incrdecr_size", &repetition.size_change_size);
            w.opt("repetition_baseshift", &repetition.base_shift);
            w.opt("baseshift_size", &repetition.base_shift_size);
            w.opt("baseshift_incrdecr", &repetition.base_shift_change);
            w.opt(
                "baseshift_incrdecr_size",
                &repetition.base_shift_change_size,
            );
            w.flag("approx_repetition", repetition.approx);
            w.opt("ellipse_direction", &repetition.ellipse_direction);
            children.push(motion_element(inner));
            "rpt_motion"
        }
        MotionKind::NonManual(articulator, inner) => {
            children.push(handconfig_element(articulator));
            children.push(motion_element(inner));
            "nonman_motion"
        }
    };
    common(&mut w, &motion.common);
    let mut element = w.finish(name, &motion.common.unknown);
    element.children = children.into_iter().map(Node::Element).collect();
    element
}

fn zigzag(w: &mut AttributeWriter, zigzag: &Zigzag) {
    w.opt("zigzag_style", &zigzag.style);
    w.opt("zigzag_size", &zigzag.size);
    w.opt("zigzag_incrdecr", &zigzag.change);
    w.opt("zigzag_incrdecr_size", &zigzag.change_size);
}

fn common(w: &mut AttributeWriter, common: &MotionCommon) {
    w.flag("fast", common.manner.fast);
    w.flag("slow", common.manner.slow);
    w.flag("tense", common.manner.tense);
    w.flag("rest", common.manner.rest);
    w.flag("halt", common.manner.halt);
    w.flag("bouncing", common.bouncing);
    w.flag("fused", common.fused);
    w.flag("alternating", common.alternating);
    w.flag("second_alternating", common.second_alternating);
    w.flag("abs_motion", common.abs_motion);
    w.timing(&common.timing);
}
