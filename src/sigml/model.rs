//! The SiGML document model: a document is an ordered list of items, most of them signs.
//!
//! Only `hns_sign` is interpreted here (its manual part becomes HamNoSys text). Everything else a
//! document can contain — `hamgestural_sign`, `<avatar>`, `<player_settings>`, legacy
//! `<sigmlsign>`, unknown units, comments — is kept as an element tree, so that reading and
//! writing a document never loses anything.

use super::tree::{Attribute, Element, Node, Position};
use crate::notation::{Diagnostic, Severity, Span, symbols};

/// The character that stands, in [`HnsSign::text`], for a `hamnosys_manual` element whose name
/// is not a HamNoSys symbol. It keeps every later symbol at its element position (spans are
/// element positions), and it is the Unicode character meant for "unknown".
pub const UNKNOWN_SYMBOL: char = '\u{FFFD}';

/// A diagnostic found while reading SiGML: the notation diagnostic (severity, symbol span,
/// message) plus where in the file it is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SigmlDiagnostic {
    /// Severity, symbol span (inside `hamnosys_manual`; empty at 0 when not about a symbol) and
    /// message.
    pub diagnostic: Diagnostic,
    /// The line:column of the element concerned.
    pub position: Position,
    /// True when the span says which symbols it is about; false for remarks about the sign or
    /// an element as a whole (then the span is empty at 0 and means nothing).
    pub at_symbols: bool,
}

impl SigmlDiagnostic {
    /// A warning about the element at `position`, not tied to a symbol.
    pub fn warning(position: Position, message: impl Into<String>) -> SigmlDiagnostic {
        SigmlDiagnostic {
            diagnostic: Diagnostic::warning(Span::default(), message),
            position,
            at_symbols: false,
        }
    }

    /// An error about the element at `position`, not tied to a symbol.
    pub fn error(position: Position, message: impl Into<String>) -> SigmlDiagnostic {
        SigmlDiagnostic {
            diagnostic: Diagnostic::error(Span::default(), message),
            position,
            at_symbols: false,
        }
    }

    /// A notation diagnostic about the symbols in its span, whose first symbol is at `position`.
    pub fn at_symbols(diagnostic: Diagnostic, position: Position) -> SigmlDiagnostic {
        SigmlDiagnostic {
            diagnostic,
            position,
            at_symbols: true,
        }
    }

    /// True for errors.
    pub fn is_error(&self) -> bool {
        self.diagnostic.severity == Severity::Error
    }
}

/// Which root element a document has; both are written back as they were read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Root {
    /// `<sigml>`, the DTD's root.
    Sigml,
    /// `<sigml_collection>`, used by the Kozha collections.
    Collection,
}

impl Root {
    /// The element name.
    pub fn element_name(self) -> &'static str {
        match self {
            Root::Sigml => "sigml",
            Root::Collection => "sigml_collection",
        }
    }
}

/// A whole SiGML document.
#[derive(Clone, Debug, PartialEq)]
pub struct SigmlDocument {
    /// The root element kind.
    pub root: Root,
    /// The root's attributes, verbatim (`base_uri`, Kozha's `language` and `count`, …).
    pub root_attributes: Vec<Attribute>,
    /// The DOCTYPE, if the file had one (legacy UEA files).
    pub doctype: Option<String>,
    /// The root's contents in document order.
    pub items: Vec<Item>,
    /// Remarks about the document that belong to no sign (text directly inside the root).
    pub diagnostics: Vec<SigmlDiagnostic>,
}

/// One child of the root.
#[derive(Clone, Debug, PartialEq)]
#[expect(
    clippy::large_enum_variant,
    reason = "signs are nearly every item; boxing them would add an allocation per sign"
)]
pub enum Item {
    /// A signing unit (numbered in file order).
    Sign(Sign),
    /// `<avatar>`, `<player_settings>`, a comment: kept and written back, not interpreted.
    Other(Node),
}

/// One signing unit of a document.
#[derive(Clone, Debug, PartialEq)]
pub struct Sign {
    /// What kind of unit it is, with its content.
    pub body: SignBody,
    /// Where its element starts (for text input: the line, column 1).
    pub position: Position,
    /// What reading it found, in document order.
    pub diagnostics: Vec<SigmlDiagnostic>,
}

/// The content of a signing unit.
#[derive(Clone, Debug, PartialEq)]
pub enum SignBody {
    /// An `hns_sign`, interpreted.
    Hns(HnsSign),
    /// A `hamgestural_sign`, kept as its element tree for the gestural reader.
    Gestural(Element),
    /// Any other unit (`sigmlsign`, `animdata_sign`, `signing_ref`, unknown elements): kept as is.
    Other(Element),
}

impl Sign {
    /// The sign's gloss (empty if it has none).
    pub fn gloss(&self) -> &str {
        match &self.body {
            SignBody::Hns(sign) => &sign.gloss,
            SignBody::Gestural(element) | SignBody::Other(element) => {
                element.attribute("gloss").unwrap_or("")
            }
        }
    }

    /// True when reading found an error in this sign.
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(SigmlDiagnostic::is_error)
    }
}

/// Timing attributes of a sign: effective duration = `duration × timescale / speed`
/// (SiGML DTD). Values that are not usable numbers are not here (they stay, verbatim, in
/// [`HnsSign::other_attributes`], with a warning).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timing {
    /// Duration in seconds.
    pub duration: Option<f64>,
    /// Speed factor (greater is faster).
    pub speed: Option<f64>,
    /// Time scale factor (greater is slower).
    pub timescale: Option<f64>,
}

/// An `hns_sign`: a gloss, attributes, the HamNoSys manual part and the non-manual part.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HnsSign {
    /// The `gloss` attribute (required by the DTD; empty in some real files).
    pub gloss: String,
    /// `gloss_language`, e.g. `de`.
    pub gloss_language: Option<String>,
    /// `sign_language`, e.g. `dgs`.
    pub sign_language: Option<String>,
    /// `duration`, `speed`, `timescale`.
    pub timing: Timing,
    /// Every other attribute of `hns_sign`, verbatim, in order.
    pub other_attributes: Vec<Attribute>,
    /// The `hamnosys_manual` content, one entry per element.
    pub manual: Vec<ManualSymbol>,
    /// The `hamnosys_nonmanual` element, kept completely (every `hnm_*` element and attribute,
    /// empty ones too); `None` if the sign has none.
    pub nonmanual: Option<Element>,
    /// Other children of `hns_sign` (not in the DTD), kept and written back after the manual.
    pub other_children: Vec<Node>,
}

/// One element of `hamnosys_manual`.
#[derive(Clone, Debug, PartialEq)]
pub struct ManualSymbol {
    /// The symbol, or the element that names none.
    pub kind: ManualKind,
    /// Where the element is in the file (for text input: the symbol's column in its line).
    pub position: Position,
}

/// What a `hamnosys_manual` element denotes.
#[derive(Clone, Debug, PartialEq)]
pub enum ManualKind {
    /// A HamNoSys symbol, as its character.
    Symbol(char),
    /// An element that is no HamNoSys symbol (a typo such as `hampinchopen`): kept verbatim so
    /// it is shown and written back.
    Unknown(Element),
}

impl HnsSign {
    /// A sign with this gloss and HamNoSys text and nothing else, as built from text input.
    pub fn from_text(gloss: impl Into<String>, text: &str) -> HnsSign {
        HnsSign {
            gloss: gloss.into(),
            manual: text
                .chars()
                .map(|c| ManualSymbol {
                    kind: ManualKind::Symbol(c),
                    position: Position::default(),
                })
                .collect(),
            ..HnsSign::default()
        }
    }

    /// The manual part as HamNoSys text: one character per element, [`UNKNOWN_SYMBOL`] for an
    /// element that names no symbol, so character index = element index.
    pub fn text(&self) -> String {
        self.manual
            .iter()
            .map(|symbol| match symbol.kind {
                ManualKind::Symbol(c) => c,
                ManualKind::Unknown(_) => UNKNOWN_SYMBOL,
            })
            .collect()
    }

    /// The element name of each manual entry as the canonical writer spells it (unknown
    /// elements by their own name; characters that are no symbol as `U+XXXX`), for messages
    /// that show the symbols around a position.
    pub fn symbol_names(&self) -> Vec<String> {
        self.manual
            .iter()
            .map(|symbol| match &symbol.kind {
                ManualKind::Symbol(c) => match symbols::by_char(*c) {
                    Some(known) => super::names::written_name(known).to_string(),
                    None => format!("U+{:04X}", *c as u32),
                },
                ManualKind::Unknown(element) => element.name.clone(),
            })
            .collect()
    }
}

impl SigmlDocument {
    /// An empty `<sigml>` document.
    pub fn new() -> SigmlDocument {
        SigmlDocument {
            root: Root::Sigml,
            root_attributes: Vec::new(),
            doctype: None,
            items: Vec::new(),
            diagnostics: Vec::new(),
        }
    }

    /// The signs, in file order (the order that numbers them from 0).
    pub fn signs(&self) -> impl Iterator<Item = &Sign> {
        self.items.iter().filter_map(|item| match item {
            Item::Sign(sign) => Some(sign),
            Item::Other(_) => None,
        })
    }
}

impl Default for SigmlDocument {
    fn default() -> SigmlDocument {
        SigmlDocument::new()
    }
}
