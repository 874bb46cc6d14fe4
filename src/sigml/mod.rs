//! SiGML, the XML exchange format of HamNoSys tools: a generic element tree ([`tree`]) that
//! reads any SiGML tolerantly and writes it canonically.

pub mod tree;

pub use tree::{Attribute, Document, Element, Node, Position, XmlError};
