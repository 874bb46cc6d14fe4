//! A generic XML element tree: what a SiGML file is before anyone interprets it.
//!
//! The SiGML reader builds its sign model on top of this tree, the gestural reader walks the
//! `hamgestural_sign` subtrees of it, and the editor's SiGML tree view shows it as is.
//!
//! # What is kept
//!
//! * Elements with their name and attributes exactly as written (order kept, values with
//!   entities resolved), and the line:column where each element starts.
//! * Comments, processing instructions and non-whitespace text, as [`Node`]s in document order,
//!   so that a read/write round trip loses nothing a person wrote. SiGML itself carries all its
//!   data in elements and attributes; a comment is a transcriber's note and text inside a SiGML
//!   element is a mistake worth showing, so neither is dropped.
//! * The DOCTYPE (legacy UEA files carry one) and comments before and after the root.
//!
//! Whitespace-only text between elements is formatting and is not kept: the canonical writer
//! re-indents. CDATA sections become ordinary text (same content, written escaped). The XML
//! declaration is not kept: the writer always writes `<?xml version="1.0" encoding="UTF-8"?>`,
//! because it always writes UTF-8.
//!
//! # Reading
//!
//! [`read`] is tolerant of what real SiGML files do (whitespace and comments anywhere, an XML
//! declaration or none, a DOCTYPE or none, a byte-order mark) and strict about what makes a file
//! not XML: a malformed document gives one [`XmlError`] with the line and column of the problem
//! and a message saying what is wrong. It never panics.
//!
//! # Writing
//!
//! [`write`] produces the canonical form: UTF-8, XML declaration, one element per line indented
//! by two spaces, attributes in their original order, `<name/>` for empty elements, and `&`,
//! `<`, `>` and `"` escaped (plus tab, line feed and carriage return inside attribute values,
//! which XML would otherwise turn into spaces on the next read). An element that contains
//! non-whitespace text is written on one line with its children inline, so that its text is not
//! changed by indentation.

mod read;
mod write;

pub use read::read;
pub use write::{write, write_element};

use std::fmt;

/// The deepest element nesting accepted. Real SiGML nests about ten levels (a `split_motion`
/// of `par_motion`s of `seq_motion`s inside `sign_manual` inside `hamgestural_sign` inside
/// `sigml`); 256 leaves ample room while keeping the recursive writer and the recursive drop of
/// a tree far inside a thread's default 2 MiB stack, whatever a malicious file contains.
pub const MAX_DEPTH: usize = 256;

/// Where something starts in the source text: 1-based line and column (column counted in
/// characters, not bytes, so it matches what an editor shows).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Position {
    /// Line number, from 1.
    pub line: usize,
    /// Column number in characters, from 1.
    pub column: usize,
}

impl fmt::Display for Position {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.line, self.column)
    }
}

/// One attribute, as written in the file (name verbatim, value with entities resolved).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Attribute {
    /// The attribute name, e.g. `gloss`.
    pub name: String,
    /// The attribute value, unescaped.
    pub value: String,
}

/// One XML element with everything inside it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Element {
    /// The element name, verbatim (SiGML names are case-sensitive: `hamUpperarm`).
    pub name: String,
    /// Attributes in the order they were written.
    pub attributes: Vec<Attribute>,
    /// Child nodes in document order.
    pub children: Vec<Node>,
    /// Where the element's `<` is in the source; the default (0:0) for elements built in code.
    pub position: Position,
}

/// A child of an element: another element, or something a person wrote between elements.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Node {
    /// A child element.
    Element(Element),
    /// Character data that is not only whitespace (unescaped; CDATA included).
    Text {
        /// The text, exactly as it reads after unescaping.
        content: String,
        /// Where it starts.
        position: Position,
    },
    /// A comment, without the `<!--` `-->` delimiters.
    Comment {
        /// The comment text.
        content: String,
        /// Where it starts.
        position: Position,
    },
    /// A processing instruction, without `<?` `?>` (e.g. `xml-stylesheet href="…"`).
    ProcessingInstruction {
        /// Target and content as written.
        content: String,
        /// Where it starts.
        position: Position,
    },
}

/// A whole XML document.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Document {
    /// The DOCTYPE declaration's content (after `<!DOCTYPE `), if the file had one.
    pub doctype: Option<String>,
    /// Comments and processing instructions before the root element.
    pub before_root: Vec<Node>,
    /// The root element (`sigml`, `sigml_collection`, …).
    pub root: Element,
    /// Comments and processing instructions after the root element.
    pub after_root: Vec<Node>,
}

/// Why a document is not well-formed XML, and where.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("line {}, column {}: {message}", position.line, position.column)]
pub struct XmlError {
    /// Where the problem is.
    pub position: Position,
    /// What is wrong, in words.
    pub message: String,
}

impl Element {
    /// An element with no attributes and no children, as built in code.
    pub fn new(name: impl Into<String>) -> Element {
        Element {
            name: name.into(),
            attributes: Vec::new(),
            children: Vec::new(),
            position: Position::default(),
        }
    }

    /// The same element with one more attribute (builder style, for writers).
    pub fn with_attribute(mut self, name: impl Into<String>, value: impl Into<String>) -> Element {
        self.attributes.push(Attribute {
            name: name.into(),
            value: value.into(),
        });
        self
    }

    /// The same element with one more child element (builder style, for writers).
    pub fn with_child(mut self, child: Element) -> Element {
        self.children.push(Node::Element(child));
        self
    }

    /// The value of the attribute called `name`, if present.
    pub fn attribute(&self, name: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|attribute| attribute.name == name)
            .map(|attribute| attribute.value.as_str())
    }

    /// The child elements, in order, skipping text and comments.
    pub fn elements(&self) -> impl Iterator<Item = &Element> {
        self.children.iter().filter_map(|node| match node {
            Node::Element(element) => Some(element),
            _ => None,
        })
    }

    /// The first child element called `name`.
    pub fn element(&self, name: &str) -> Option<&Element> {
        self.elements().find(|element| element.name == name)
    }

    /// True when the element has no children at all (it is written as `<name/>`).
    pub fn is_empty(&self) -> bool {
        self.children.is_empty()
    }
}
