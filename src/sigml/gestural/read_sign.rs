//! Reading `hamgestural_sign`, `sign_manual` and `hamgestural_segment`.

use super::attributes::{Attributes, child_elements};
use super::diagnostic::{GesturalDiagnostic, IssueKind, Report};
use super::read_motion::{is_motion_element, read_motion};
use super::read_nonmanual::read_nonmanual;
use super::read_posture::{is_posture_element, read_posture_element, unexpected};
use crate::phonology::nonmanual::Nonmanual;
use crate::phonology::posture::Posture;
use crate::phonology::sign::{Manual, SignFlags, SignSpec};
use crate::sigml::tree::Element;

/// Reads one `hamgestural_sign` element into the sign model, with every remark found.
/// Whatever can be understood is kept; an error means part of the sign was ignored.
pub fn read_sign(element: &Element) -> (SignSpec, Vec<GesturalDiagnostic>) {
    let mut report = Report::default();
    let sign = read_sign_element(element, &mut report);
    (sign, report.diagnostics)
}

/// A `hamgestural_segment`: several gestural signs sharing one non-manual part.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GesturalSegment {
    /// The signs, in order.
    pub signs: Vec<SignSpec>,
    /// The shared non-manual tiers.
    pub nonmanual: Option<Nonmanual>,
}

/// Reads one `hamgestural_segment` element.
pub fn read_segment(element: &Element) -> (GesturalSegment, Vec<GesturalDiagnostic>) {
    let mut report = Report::default();
    super::read_posture::report_dropped(element, &[], &mut report);
    let mut segment = GesturalSegment::default();
    for child in child_elements(element, &mut report) {
        match child.name.as_str() {
            "hamgestural_sign" => segment.signs.push(read_sign_element(child, &mut report)),
            "sign_nonmanual" if segment.nonmanual.is_none() => {
                segment.nonmanual = Some(read_nonmanual(child, &mut report))
            }
            _ => unexpected(child, "hamgestural_segment", &mut report),
        }
    }
    (segment, report.diagnostics)
}

fn read_sign_element(element: &Element, report: &mut Report) -> SignSpec {
    let mut a = Attributes::of(element);
    let gloss = a.text("gloss");
    if gloss.is_none() {
        report.warn(
            IssueKind::Missing,
            element.position,
            "<hamgestural_sign> has no gloss".into(),
        );
    }
    let mut sign = SignSpec {
        gloss: gloss.unwrap_or_default().to_string(),
        gloss_language: a.text("gloss_language").map(str::to_string),
        sign_language: a.text("sign_language").map(str::to_string),
        timing: a.timing(report),
        manual: None,
        nonmanual: None,
        unknown: Default::default(),
    };
    sign.unknown = a.finish(report);
    for child in child_elements(element, report) {
        match child.name.as_str() {
            "sign_manual" if sign.manual.is_none() => {
                sign.manual = Some(read_manual(child, report))
            }
            "sign_nonmanual" if sign.nonmanual.is_none() => {
                sign.nonmanual = Some(read_nonmanual(child, report))
            }
            _ => unexpected(child, "hamgestural_sign", report),
        }
    }
    if sign.manual.is_none() && sign.nonmanual.is_none() {
        report.warn(
            IssueKind::Missing,
            element.position,
            "<hamgestural_sign> has neither <sign_manual> nor <sign_nonmanual>".into(),
        );
    }
    sign
}

/// Where in a `sign_manual` the reader is: the DTD's order is non-manual configurations,
/// posture, motions.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Phase {
    NonmanualConfigs,
    Posture,
    Motions,
}

fn read_manual(element: &Element, report: &mut Report) -> Manual {
    let mut a = Attributes::of(element);
    let flags = SignFlags {
        both_hands: a.flag(report, "both_hands"),
        lr_symm: a.flag(report, "lr_symm"),
        ud_symm: a.flag(report, "ud_symm"),
        oi_symm: a.flag(report, "oi_symm"),
        out_of_phase: a.flag(report, "outofphase"),
        nondominant: a.flag(report, "nondominant"),
        holdover: a.flag(report, "holdover"),
        realspace: a.flag(report, "realspace"),
    };
    let mut manual = Manual {
        flags,
        unknown: a.finish(report),
        ..Manual::default()
    };
    let children = child_elements(element, report);
    if children.iter().any(|child| child.name == "sign_manual") {
        for child in children {
            if child.name == "sign_manual" {
                manual.parts.push(read_manual(child, report));
            } else {
                unexpected(child, "a sign_manual made of sign_manual parts", report);
            }
        }
        return manual;
    }
    let mut phase = Phase::NonmanualConfigs;
    for child in children {
        let name = child.name.as_str();
        let wanted = if name == "nonmanualconfig" {
            Phase::NonmanualConfigs
        } else if is_posture_element(name) {
            Phase::Posture
        } else if is_motion_element(name) {
            Phase::Motions
        } else {
            unexpected(child, "sign_manual", report);
            continue;
        };
        if wanted < phase {
            report.warn(
                IssueKind::UnexpectedElement,
                child.position,
                format!(
                    "<{name}> is out of the DTD's order (non-manual configurations, posture, motions); read as if in order"
                ),
            );
        } else {
            phase = wanted;
        }
        match wanted {
            Phase::NonmanualConfigs => {
                let mut posture = Posture::default();
                super::read_posture::report_dropped(child, &[], report);
                for part in child_elements(child, report) {
                    if is_posture_element(&part.name) {
                        read_posture_element(part, &mut posture, report);
                    } else {
                        unexpected(part, "nonmanualconfig", report);
                    }
                }
                manual.nonmanual_configs.push(posture);
            }
            Phase::Posture => read_posture_element(child, &mut manual.posture, report),
            Phase::Motions => {
                if let Some(motion) = read_motion(child, report) {
                    manual.motions.push(motion);
                }
            }
        }
    }
    manual
}
