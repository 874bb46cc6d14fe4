//! HNS-SiGML → gestural: an `hns_sign`'s HamNoSys is parsed and lowered
//! ([`crate::phonology::lower_parsed`]); its `hamnosys_nonmanual` part becomes the gestural
//! tiers (each `hnm_*` element is one item on its tier, `|`-joined tags are items performed
//! together).

use crate::notation;
use crate::phonology::motion::Timing;
use crate::phonology::nonmanual::{ItemKind, Nonmanual, NonmanualItem, Tier, TierKind, TierStep};
use crate::phonology::{SignSpec, lower_parsed};
use crate::sigml::model::{HnsSign, SigmlDiagnostic};
use crate::sigml::tree::{Element, Position};

/// Why an `hns_sign` could not be converted.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("its HamNoSys does not parse, so it has no gestural form ({errors} error(s))")]
pub struct NotConvertible {
    /// How many parse errors the manual part has.
    pub errors: usize,
}

/// Converts one `hns_sign` (found at `position`) to the gestural sign model, with what the
/// lowering could not express, located on the symbols' elements.
pub fn from_hns(
    sign: &HnsSign,
    position: Position,
) -> Result<(SignSpec, Vec<SigmlDiagnostic>), NotConvertible> {
    let text = sign.text();
    let parsed = notation::parse(&text);
    if !parsed.is_ok() {
        return Err(NotConvertible {
            errors: parsed.diagnostics.iter().filter(|d| d.is_error()).count(),
        });
    }
    let (mut spec, remarks) = lower_parsed(&sign.gloss, &parsed);
    spec.gloss_language = sign.gloss_language.clone();
    spec.sign_language = sign.sign_language.clone();
    spec.timing = Timing {
        duration: sign.timing.duration,
        speed: sign.timing.speed,
        timescale: sign.timing.timescale,
    };
    let mut diagnostics: Vec<SigmlDiagnostic> = remarks
        .into_iter()
        .map(|remark| {
            let at = sign
                .manual
                .get(remark.span.start)
                .map_or(position, |symbol| symbol.position);
            SigmlDiagnostic::at_symbols(remark, at)
        })
        .collect();
    if let Some(element) = &sign.nonmanual {
        let nonmanual = nonmanual_tiers(element, &mut diagnostics);
        if !nonmanual.tiers.is_empty() {
            spec.nonmanual = Some(nonmanual);
        }
    }
    Ok((spec, diagnostics))
}

/// The gestural item kind of an `hnm_*` element and the attribute holding its value.
fn item_kind(name: &str) -> Option<(ItemKind, &'static str)> {
    Some(match name {
        "hnm_mouthpicture" => (ItemKind::MouthPicture, "picture"),
        "hnm_mouthgesture" => (ItemKind::MouthGesture, "tag"),
        "hnm_eyegaze" => (ItemKind::EyeGaze, "tag"),
        "hnm_eyebrows" => (ItemKind::EyeBrows, "tag"),
        "hnm_eyelids" => (ItemKind::EyeLids, "tag"),
        "hnm_nose" => (ItemKind::Nose, "tag"),
        "hnm_head" => (ItemKind::HeadMovement, "tag"),
        "hnm_shoulder" => (ItemKind::ShoulderMovement, "tag"),
        "hnm_body" => (ItemKind::BodyMovement, "tag"),
        "hnm_extra" => (ItemKind::ExtraMovement, "tag"),
        _ => return None,
    })
}

/// `hamnosys_nonmanual` → tiers in the DTD's order.
fn nonmanual_tiers(element: &Element, diagnostics: &mut Vec<SigmlDiagnostic>) -> Nonmanual {
    let mut tiers: Vec<Tier> = Vec::new();
    for child in element.elements() {
        let Some((kind, attribute)) = item_kind(&child.name) else {
            diagnostics.push(SigmlDiagnostic::warning(
                child.position,
                format!(
                    "<{}> has no gestural equivalent; it is not converted",
                    child.name
                ),
            ));
            continue;
        };
        let Some(value) = child.attribute(attribute).filter(|v| !v.trim().is_empty()) else {
            diagnostics.push(SigmlDiagnostic::warning(
                child.position,
                format!("<{}> has no {attribute}; nothing to convert", child.name),
            ));
            continue;
        };
        let items: Vec<NonmanualItem> = if kind == ItemKind::MouthPicture {
            vec![item(kind, value)]
        } else {
            value
                .split('|')
                .map(str::trim)
                .filter(|tag| !tag.is_empty())
                .map(|tag| item(kind, tag))
                .collect()
        };
        let step = if items.len() == 1 {
            TierStep::Item(items.into_iter().next().expect("one item"))
        } else {
            TierStep::Parallel(items)
        };
        let tier_kind = kind.tier();
        match tiers.iter_mut().find(|tier| tier.kind == tier_kind) {
            Some(tier) => tier.steps.push(step),
            None => tiers.push(Tier {
                kind: tier_kind,
                pre_sync: None,
                post_sync: None,
                fit_picture_to_manual: false,
                steps: vec![step],
                unknown: Default::default(),
            }),
        }
    }
    tiers.sort_by_key(|tier| TierKind::ALL.iter().position(|kind| *kind == tier.kind));
    Nonmanual { tiers }
}

fn item(kind: ItemKind, value: &str) -> NonmanualItem {
    NonmanualItem {
        kind,
        value: Some(value.to_string()),
        timing: Timing::default(),
        unknown: Default::default(),
    }
}
