//! Reading `sign_nonmanual`: tiers, neutral pauses, items and parallel groups.

use super::attributes::{Attributes, child_elements};
use super::diagnostic::{IssueKind, Report};
use super::read_posture::unexpected;
use crate::phonology::nonmanual::{ItemKind, Nonmanual, NonmanualItem, Tier, TierKind, TierStep};
use crate::sigml::tree::Element;

/// Reads `sign_nonmanual`.
pub(super) fn read_nonmanual(element: &Element, report: &mut Report) -> Nonmanual {
    super::read_posture::report_dropped(element, &[], report);
    let mut tiers = Vec::new();
    for child in child_elements(element, report) {
        match TierKind::parse(&child.name) {
            Some(kind) => tiers.push(read_tier(child, kind, report)),
            None => unexpected(child, "sign_nonmanual", report),
        }
    }
    Nonmanual { tiers }
}

fn read_tier(element: &Element, kind: TierKind, report: &mut Report) -> Tier {
    let mut a = Attributes::of(element);
    let pre_sync = a.keyword(report, "presynchronization");
    let post_sync = a.keyword(report, "postsynchronization");
    let fit_picture_to_manual = kind == TierKind::Mouthing && a.flag(report, "fitpicturetomanual");
    let unknown = a.finish(report);
    let mut steps = Vec::new();
    for child in child_elements(element, report) {
        if child.name == "neutral" {
            steps.push(TierStep::Neutral);
        } else if child.name == kind.par_element() {
            let items: Vec<NonmanualItem> = child_elements(child, report)
                .into_iter()
                .filter_map(|item| read_item(item, kind, report))
                .collect();
            steps.push(TierStep::Parallel(items));
        } else if let Some(item) = read_item(child, kind, report) {
            steps.push(TierStep::Item(item));
        }
    }
    Tier {
        kind,
        pre_sync,
        post_sync,
        fit_picture_to_manual,
        steps,
        unknown,
    }
}

fn read_item(element: &Element, tier: TierKind, report: &mut Report) -> Option<NonmanualItem> {
    let Some(kind) = ItemKind::parse(&element.name) else {
        unexpected(element, tier.as_str(), report);
        return None;
    };
    if kind.tier() != tier {
        report.warn(
            IssueKind::UnexpectedElement,
            element.position,
            format!(
                "<{}> belongs on {}, not {}; kept where it is",
                element.name,
                kind.tier(),
                tier
            ),
        );
    }
    for child in child_elements(element, report) {
        unexpected(child, &element.name, report);
    }
    let mut a = Attributes::of(element);
    let mut value = a.text(kind.value_attribute()).map(str::to_string);
    if kind == ItemKind::EyeGaze
        && value.is_none()
        && let Some(movement) = a.text("movement")
    {
        report.warn(
            IssueKind::NonstandardSpelling,
            element.position,
            "<eye_gaze movement=…> is spelled direction=… in gestural SiGML; written as direction="
                .into(),
        );
        value = Some(movement.to_string());
    }
    if value.is_none() {
        report.warn(
            IssueKind::Missing,
            element.position,
            format!(
                "<{}> has no {} attribute",
                element.name,
                kind.value_attribute()
            ),
        );
    }
    let timing = a.timing(report);
    let unknown = a.finish(report);
    Some(NonmanualItem {
        kind,
        value,
        timing,
        unknown,
    })
}
