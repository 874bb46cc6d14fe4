//! SiGML, the XML exchange format of HamNoSys tools, and the plain-text sign list.
//!
//! * [`tree`]: a generic XML element tree (tolerant reader with line:column errors, canonical
//!   writer); what the editor's tree view shows.
//! * [`model`]: a document as an ordered list of signs; [`read`](mod@read) builds it from SiGML
//!   (interpreting `hns_sign`, keeping `hamgestural_sign` and everything else as trees),
//!   [`write`](mod@write) writes it canonically, with symbol names as CWASA accepts them
//!   ([`names`]).
//! * [`diagnose`](mod@diagnose): a sign's reading and parsing diagnostics, merged.
//! * [`input`]: one file's signs, SiGML or text list, told apart by name and content.
//! * [`text`]: the `gloss<TAB>hamnosys` line format, read into the same model.
//!
//! Symbol positions are element positions inside `hamnosys_manual`, so notation spans and
//! SiGML positions agree. See docs/sigml.md for the choices made.

pub mod diagnose;
pub mod gestural;
pub mod input;
pub mod model;
pub mod names;
pub mod nonmanual;
pub mod read;
pub mod text;
pub mod tree;
pub mod write;

pub use diagnose::{Diagnosed, diagnose};
pub use model::{
    HnsSign, Item, ManualKind, ManualSymbol, Root, SigmlDiagnostic, SigmlDocument, Sign, SignBody,
    Timing, UNKNOWN_SYMBOL,
};
pub use read::{SigmlError, from_tree, read};
pub use tree::{Attribute, Document, Element, Node, Position, XmlError};
pub use write::{document_of, write};
