//! Writing whole gestural signs, segments and documents.

use super::attributes::AttributeWriter;
use super::read_sign::GesturalSegment;
use super::write_motion::motion_element;
use super::write_posture::posture_elements;
use crate::phonology::UnknownAttributes;
use crate::phonology::nonmanual::{Nonmanual, NonmanualItem, TierStep};
use crate::phonology::sign::{Manual, SignSpec};
use crate::sigml::tree::{self, Document, Element};

/// The `hamgestural_sign` element of a sign, in canonical form: `sign_manual` before
/// `sign_nonmanual`, known attributes in DTD order followed by kept unknown ones.
pub fn write_sign(sign: &SignSpec) -> Element {
    let mut w = AttributeWriter::new();
    w.put("gloss", sign.gloss.clone());
    w.opt("gloss_language", &sign.gloss_language);
    w.opt("sign_language", &sign.sign_language);
    w.timing(&sign.timing);
    let mut element = w.finish("hamgestural_sign", &sign.unknown);
    if let Some(manual) = &sign.manual {
        element = element.with_child(manual_element(manual));
    }
    if let Some(nonmanual) = &sign.nonmanual {
        element = element.with_child(nonmanual_element(nonmanual));
    }
    element
}

/// The `hamgestural_segment` element of a segment.
pub fn write_segment(segment: &GesturalSegment) -> Element {
    let mut element = Element::new("hamgestural_segment");
    for sign in &segment.signs {
        element = element.with_child(write_sign(sign));
    }
    if let Some(nonmanual) = &segment.nonmanual {
        element = element.with_child(nonmanual_element(nonmanual));
    }
    element
}

/// A complete `<sigml>` document holding `signs`, as text.
pub fn write_document<'a>(signs: impl IntoIterator<Item = &'a SignSpec>) -> String {
    let mut root = Element::new("sigml");
    for sign in signs {
        root = root.with_child(write_sign(sign));
    }
    tree::write(&Document {
        doctype: None,
        before_root: Vec::new(),
        root,
        after_root: Vec::new(),
    })
}

fn manual_element(manual: &Manual) -> Element {
    let mut w = AttributeWriter::new();
    let flags = &manual.flags;
    w.flag("both_hands", flags.both_hands);
    w.flag("lr_symm", flags.lr_symm);
    w.flag("ud_symm", flags.ud_symm);
    w.flag("oi_symm", flags.oi_symm);
    w.flag("outofphase", flags.out_of_phase);
    w.flag("nondominant", flags.nondominant);
    w.flag("holdover", flags.holdover);
    w.flag("realspace", flags.realspace);
    let mut element = w.finish("sign_manual", &manual.unknown);
    for part in &manual.parts {
        element = element.with_child(manual_element(part));
    }
    for config in &manual.nonmanual_configs {
        let mut wrapper = Element::new("nonmanualconfig");
        for child in posture_elements(config) {
            wrapper = wrapper.with_child(child);
        }
        element = element.with_child(wrapper);
    }
    for child in posture_elements(&manual.posture) {
        element = element.with_child(child);
    }
    for motion in &manual.motions {
        element = element.with_child(motion_element(motion));
    }
    element
}

fn nonmanual_element(nonmanual: &Nonmanual) -> Element {
    let mut element = Element::new("sign_nonmanual");
    // Tiers are written in the order held: the DTD's order for anything lowered from HamNoSys,
    // the file's order for a sign read from SiGML (the NGT lexicon puts mouthing first).
    {
        for tier in &nonmanual.tiers {
            let kind = tier.kind;
            let mut w = AttributeWriter::new();
            w.opt("presynchronization", &tier.pre_sync);
            w.opt("postsynchronization", &tier.post_sync);
            w.flag("fitpicturetomanual", tier.fit_picture_to_manual);
            let mut tier_element = w.finish(kind.as_str(), &tier.unknown);
            for step in &tier.steps {
                tier_element = tier_element.with_child(match step {
                    TierStep::Neutral => Element::new("neutral"),
                    TierStep::Item(item) => item_element(item),
                    TierStep::Parallel(items) => {
                        let mut group = Element::new(kind.par_element());
                        for item in items {
                            group = group.with_child(item_element(item));
                        }
                        group
                    }
                });
            }
            element = element.with_child(tier_element);
        }
    }
    element
}

fn item_element(item: &NonmanualItem) -> Element {
    let mut w = AttributeWriter::new();
    w.opt(item.kind.value_attribute(), &item.value);
    w.timing(&item.timing);
    let unknown: &UnknownAttributes = &item.unknown;
    w.finish(item.kind.as_str(), unknown)
}
