//! Checks of the HNS non-manual part (`hamnosys_nonmanual` with its `hnm_*` elements).
//!
//! The element is kept verbatim whatever it contains; these checks only warn about what a
//! player will not understand, so a transcriber sees it. Tag inventories are those of UEA's
//! `hnsnonmanual.dtd` (see docs/sigml.md). CWASA accepts several tags joined by `|`, and the
//! long forms of the gestural tiers (`RB_both_eyebrows_raised`) start with the same code.

use super::model::SigmlDiagnostic;
use super::tree::Element;

/// Separator CWASA accepts between several tags in one `tag` attribute.
const TAG_SEPARATOR: char = '|';

/// Codes that may follow a two-letter tag in its long form (`RB_both_eyebrows_raised`).
const LONG_FORM_SEPARATOR: char = '_';

/// The non-manual elements of `hnsnonmanual.dtd`, with the attribute that carries their
/// content and the tag codes it allows (`None`: free text or an open inventory).
const ELEMENTS: &[(&str, &str, Option<&[&str]>)] = &[
    ("hnm_mouthpicture", "picture", None),
    ("hnm_mouthgesture", "tag", None),
    (
        "hnm_eyegaze",
        "tag",
        Some(&[
            "AD", "FR", "HD", "HI", "HC", "UP", "DN", "LE", "RI", "NO", "RO", "LU", "LD", "RU",
            "RD",
        ]),
    ),
    ("hnm_eyebrows", "tag", Some(&["RB", "RR", "RL", "FU"])),
    (
        "hnm_eyelids",
        "tag",
        Some(&[
            "WB", "WR", "WL", "SB", "SR", "SL", "CB", "CR", "CL", "TB", "TR", "TL", "BB",
        ]),
    ),
    ("hnm_nose", "tag", Some(&["WR", "TW", "WI"])),
    (
        "hnm_head",
        "tag",
        Some(&[
            "NO", "SH", "SR", "SL", "TR", "TL", "NF", "NB", "PF", "PB", "LI",
        ]),
    ),
    (
        "hnm_shoulder",
        "tag",
        Some(&["UL", "UR", "UB", "HL", "HR", "HB", "SL", "SR", "SB"]),
    ),
    (
        "hnm_body",
        "tag",
        Some(&["RL", "RR", "TL", "TR", "TF", "TB", "SI", "HE", "ST", "RD"]),
    ),
    ("hnm_extra", "tag", None),
];

/// Mouth gesture codes: a letter for the group and the highest number in it (D01–D09,
/// J01–J04, L01–L35, C01–C13, T01–T17 in `hnsnonmanual.dtd`).
const MOUTH_GESTURE_GROUPS: &[(char, u32)] = &[('D', 9), ('J', 4), ('L', 35), ('C', 13), ('T', 17)];

/// Warnings about a `hamnosys_nonmanual` element (nothing is changed or removed).
pub fn check(nonmanual: &Element) -> Vec<SigmlDiagnostic> {
    let mut warnings = Vec::new();
    for child in nonmanual.elements() {
        let Some(&(_, attribute, tags)) = ELEMENTS.iter().find(|(name, ..)| *name == child.name)
        else {
            warnings.push(SigmlDiagnostic::warning(
                child.position,
                format!(
                    "<{}> is not a non-manual element of HNS-SiGML (kept, but players ignore it)",
                    child.name
                ),
            ));
            continue;
        };
        let value = child.attribute(attribute).unwrap_or("").trim();
        if value.is_empty() {
            warnings.push(SigmlDiagnostic::warning(
                child.position,
                format!("<{}> has no {attribute}, so it has no effect", child.name),
            ));
            continue;
        }
        let known = |code: &str| match (child.name.as_str(), tags) {
            ("hnm_mouthgesture", _) => is_mouth_gesture(code),
            (_, Some(tags)) => tags.contains(&code),
            (_, None) => true,
        };
        for part in value.split(TAG_SEPARATOR) {
            let code = part.trim();
            let short = code.split(LONG_FORM_SEPARATOR).next().unwrap_or(code);
            if attribute == "tag" && !known(short) {
                warnings.push(SigmlDiagnostic::warning(
                    child.position,
                    format!("<{}> tag \"{code}\" is not a known code", child.name),
                ));
            }
        }
    }
    warnings
}

fn is_mouth_gesture(code: &str) -> bool {
    let mut chars = code.chars();
    let Some(group) = chars.next() else {
        return false;
    };
    let digits = chars.as_str();
    let Some(&(_, highest)) = MOUTH_GESTURE_GROUPS.iter().find(|(g, _)| *g == group) else {
        return false;
    };
    digits.len() == 2
        && digits
            .parse::<u32>()
            .is_ok_and(|number| (1..=highest).contains(&number))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sigml::tree;

    fn warnings_for(xml: &str) -> Vec<String> {
        let document = tree::read(xml).unwrap();
        check(&document.root)
            .into_iter()
            .map(|d| d.diagnostic.message)
            .collect()
    }

    #[test]
    fn known_elements_and_tags_pass() {
        let warnings = warnings_for(
            "<hamnosys_nonmanual><hnm_mouthpicture picture=\"vEkom\"/><hnm_eyebrows tag=\"RB\"/><hnm_head tag=\"NO|SH\"/><hnm_mouthgesture tag=\"L35\"/><hnm_eyegaze tag=\"AD\"/></hamnosys_nonmanual>",
        );
        assert!(warnings.is_empty(), "{warnings:?}");
    }

    #[test]
    fn missing_tag_unknown_tag_and_unknown_element_warn() {
        let warnings = warnings_for(
            "<hamnosys_nonmanual><hnm_eyebrows/><hnm_nose tag=\"XX\"/><hnm_mouthgesture tag=\"L36\"/><hnm_hair tag=\"A\"/></hamnosys_nonmanual>",
        );
        assert_eq!(warnings.len(), 4, "{warnings:?}");
        assert!(warnings[0].contains("no tag"));
        assert!(warnings[1].contains("\"XX\""));
        assert!(warnings[2].contains("\"L36\""));
        assert!(warnings[3].contains("<hnm_hair>"));
    }

    #[test]
    fn empty_nonmanual_is_fine() {
        assert!(warnings_for("<hamnosys_nonmanual/>").is_empty());
    }
}
