//! Lowering: the HamNoSys sign tree ([`crate::notation::ast::Sign`]) → [`SignSpec`].
//!
//! The mapping follows UEA's HamNoSys → gestural SiGML converter as summarised in
//! `hamnosys-spec.md` §3.5; `docs/phonology.md` lists every place where it deliberately differs.
//! The output is shaped like the converter's: the initial posture is written as one
//! `handconfig` for the shape, one for the extended-finger direction and one for the palm;
//! a replacement becomes `tgt_motion` with `changeposture`; a target location becomes
//! `tgt_motion` around the movement.
//!
//! A construct the grammar accepts but gestural SiGML cannot express is reported as a
//! warning on its symbols, and the rest of the sign is still lowered.

mod action;
mod hand;
mod location;
mod spans;

pub use spans::{SignSpans, sign_spans};

use super::sign::{Manual, SignFlags, SignSpec};
use crate::notation::Diagnostic;
use crate::notation::ast::{Sign, SymmetryAxis};
use crate::notation::values::SymmetryKind;
use crate::notation::{Parsed, Span};

/// Collects the lowering's remarks.
#[derive(Debug, Default)]
pub(crate) struct Remarks {
    diagnostics: Vec<Diagnostic>,
}

impl Remarks {
    /// Notes that the symbols at `span` have no gestural equivalent (`why` says what is lost).
    pub(crate) fn cannot(&mut self, span: Span, why: impl Into<String>) {
        self.diagnostics.push(Diagnostic::warning(span, why));
    }
}

/// Lowers one sign. The gloss is left empty (HamNoSys carries none).
pub fn lower(sign: &Sign) -> (SignSpec, Vec<Diagnostic>) {
    let mut remarks = Remarks::default();
    let manual = lower_manual(sign, &mut remarks);
    let spec = SignSpec {
        manual: Some(manual),
        ..SignSpec::default()
    };
    (spec, remarks.diagnostics)
}

/// Lowers everything a parse produced under one gloss: one sign gives its manual part; a
/// compound (signs joined by `hamplus`) gives a `sign_manual` made of one part per sign. The
/// parse's own diagnostics are not repeated.
pub fn lower_parsed(gloss: &str, parsed: &Parsed) -> (SignSpec, Vec<Diagnostic>) {
    let mut remarks = Remarks::default();
    let mut manuals: Vec<Manual> = parsed
        .signs
        .iter()
        .map(|sign| lower_manual(sign, &mut remarks))
        .collect();
    let manual = match manuals.len() {
        0 => None,
        1 => manuals.pop(),
        _ => Some(Manual {
            parts: manuals,
            ..Manual::default()
        }),
    };
    let spec = SignSpec {
        gloss: gloss.to_string(),
        manual,
        ..SignSpec::default()
    };
    (spec, remarks.diagnostics)
}

/// [`lower_parsed`], plus where each lowered sign's parts are in the notation: one
/// [`SignSpans`] per sign of the parse (a compound's parts in order), for tools that locate
/// problems found downstream (the synthesis) on the symbols.
pub fn lower_parsed_located(
    gloss: &str,
    parsed: &Parsed,
) -> (SignSpec, Vec<Diagnostic>, Vec<SignSpans>) {
    let (spec, diagnostics) = lower_parsed(gloss, parsed);
    let spans = parsed.signs.iter().map(sign_spans).collect();
    (spec, diagnostics, spans)
}

fn lower_manual(sign: &Sign, remarks: &mut Remarks) -> Manual {
    let mut manual = Manual {
        flags: sign_flags(sign),
        ..Manual::default()
    };
    manual.posture = hand::initial_posture(&sign.config.posture, remarks);
    for unit in &sign.config.nonmanual {
        manual.motions.push(action::nonmanual_motion(unit, remarks));
    }
    manual.motions.extend(
        sign.actions
            .iter()
            .map(|act| action::lower_action(act, remarks)),
    );
    manual
}

/// Symmetry operators and sign prefixes → `sign_manual` flags (§3.5: symmpar → both_hands;
/// symmlr → both_hands lr_symm; then fingerstraightmod → oi_symm, largemod → ud_symm,
/// alternatingmotion → outofphase, nonipsi → realspace).
fn sign_flags(sign: &Sign) -> SignFlags {
    let mut flags = SignFlags {
        nondominant: sign.nondominant.is_some(),
        holdover: sign.hold_over.is_some(),
        both_hands: sign.is_two_handed(),
        ..SignFlags::default()
    };
    if let Some(symmetry) = &sign.symmetry {
        flags.lr_symm = symmetry.operator.value == SymmetryKind::LeftRight;
        for axis in &symmetry.axes {
            match axis.value {
                SymmetryAxis::OutIn => flags.oi_symm = true,
                SymmetryAxis::UpDown => flags.ud_symm = true,
            }
        }
        flags.out_of_phase = symmetry.alternating.is_some();
        flags.realspace = symmetry.non_ipsi.is_some();
    }
    flags
}
