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

use quick_xml::XmlVersion;
use quick_xml::escape::resolve_predefined_entity;
use quick_xml::events::{BytesStart, Event};
use quick_xml::reader::Reader;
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

/// Reads an XML document. See the module documentation for what is kept and what is an error.
pub fn read(source: &str) -> Result<Document, XmlError> {
    TreeReader::new(source).read()
}

/// Writes a document in the canonical form described in the module documentation.
pub fn write(document: &Document) -> String {
    let mut out = String::with_capacity(1024);
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    if let Some(doctype) = &document.doctype {
        out.push_str("<!DOCTYPE ");
        out.push_str(doctype.trim());
        out.push_str(">\n");
    }
    for node in &document.before_root {
        write_node(node, 0, &mut out);
        out.push('\n');
    }
    write_element(&document.root, 0, &mut out);
    out.push('\n');
    for node in &document.after_root {
        write_node(node, 0, &mut out);
        out.push('\n');
    }
    out
}

/// Writes one element (and its subtree) at indentation `depth`, without a trailing newline.
/// Exposed so that callers can render a fragment (the editor's tree view, error messages).
pub fn write_element(element: &Element, depth: usize, out: &mut String) {
    indent(depth, out);
    write_element_inline(element, depth, out);
}

const INDENT: &str = "  ";

fn indent(depth: usize, out: &mut String) {
    for _ in 0..depth {
        out.push_str(INDENT);
    }
}

fn write_element_inline(element: &Element, depth: usize, out: &mut String) {
    out.push('<');
    out.push_str(&element.name);
    for attribute in &element.attributes {
        out.push(' ');
        out.push_str(&attribute.name);
        out.push_str("=\"");
        escape_attribute(&attribute.value, out);
        out.push('"');
    }
    if element.children.is_empty() {
        out.push_str("/>");
        return;
    }
    out.push('>');
    let has_text = element
        .children
        .iter()
        .any(|node| matches!(node, Node::Text { .. }));
    if has_text {
        for node in &element.children {
            match node {
                Node::Element(child) => write_element_inline(child, depth + 1, out),
                other => write_node_inline(other, out),
            }
        }
    } else {
        for node in &element.children {
            out.push('\n');
            write_node(node, depth + 1, out);
        }
        out.push('\n');
        indent(depth, out);
    }
    out.push_str("</");
    out.push_str(&element.name);
    out.push('>');
}

fn write_node(node: &Node, depth: usize, out: &mut String) {
    match node {
        Node::Element(element) => write_element(element, depth, out),
        other => {
            indent(depth, out);
            write_node_inline(other, out);
        }
    }
}

fn write_node_inline(node: &Node, out: &mut String) {
    match node {
        Node::Element(element) => write_element_inline(element, 0, out),
        Node::Text { content, .. } => escape_text(content, out),
        Node::Comment { content, .. } => {
            out.push_str("<!--");
            out.push_str(&well_formed_comment(content));
            out.push_str("-->");
        }
        Node::ProcessingInstruction { content, .. } => {
            out.push_str("<?");
            out.push_str(content);
            out.push_str("?>");
        }
    }
}

/// XML forbids `--` inside a comment and a comment ending in `-`; the reader tolerates both
/// (browsers and CWASA are not consistent about them), so the writer separates such hyphens
/// with a space to keep its output well-formed. Comments carry no sign data.
fn well_formed_comment(content: &str) -> String {
    let mut fixed = content.replace("--", "- -");
    while fixed.contains("--") {
        fixed = fixed.replace("--", "- -");
    }
    if fixed.ends_with('-') {
        fixed.push(' ');
    }
    fixed
}

fn escape_text(text: &str, out: &mut String) {
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '\r' => out.push_str("&#13;"),
            c => out.push(c),
        }
    }
}

fn escape_attribute(value: &str, out: &mut String) {
    for c in value.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c => out.push(c),
        }
    }
}

/// Byte offsets → line:column, for the positions the reader records.
struct LineIndex<'a> {
    source: &'a str,
    line_starts: Vec<usize>,
}

impl<'a> LineIndex<'a> {
    fn new(source: &'a str) -> LineIndex<'a> {
        let mut line_starts = vec![0];
        line_starts.extend(source.match_indices('\n').map(|(i, _)| i + 1));
        LineIndex {
            source,
            line_starts,
        }
    }

    fn position(&self, offset: usize) -> Position {
        let mut offset = offset.min(self.source.len());
        while !self.source.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = self.line_starts.partition_point(|&start| start <= offset);
        let line_start = self.line_starts[line - 1];
        let column = self.source[line_start..offset].chars().count() + 1;
        Position { line, column }
    }
}

/// An element being read: everything but its children is known.
struct Open {
    element: Element,
}

struct TreeReader<'a> {
    reader: Reader<&'a [u8]>,
    lines: LineIndex<'a>,
    /// Length of a byte-order mark skipped at the start (offsets are relative to after it).
    bom: usize,
}

impl<'a> TreeReader<'a> {
    fn new(source: &'a str) -> TreeReader<'a> {
        let body = source.strip_prefix('\u{FEFF}').unwrap_or(source);
        let mut reader = Reader::from_str(body);
        let config = reader.config_mut();
        // Whitespace is dropped by this module, not by quick-xml, so every event's start offset
        // is exact. End names are matched here, to name both elements in the message.
        config.trim_text(false);
        config.check_end_names = false;
        config.allow_unmatched_ends = true;
        config.expand_empty_elements = false;
        TreeReader {
            reader,
            lines: LineIndex::new(source),
            bom: source.len() - body.len(),
        }
    }

    fn position_at(&self, offset: u64) -> Position {
        let offset = usize::try_from(offset).unwrap_or(usize::MAX);
        self.lines.position(offset.saturating_add(self.bom))
    }

    fn error(&self, offset: u64, message: impl Into<String>) -> XmlError {
        XmlError {
            position: self.position_at(offset),
            message: message.into(),
        }
    }

    fn read(mut self) -> Result<Document, XmlError> {
        let mut doctype = None;
        let mut before_root = Vec::new();
        let mut after_root = Vec::new();
        let mut root: Option<Element> = None;
        let mut stack: Vec<Open> = Vec::new();
        loop {
            let start = self.reader.buffer_position();
            let position = self.position_at(start);
            let event = match self.reader.read_event() {
                Ok(event) => event,
                Err(error) => {
                    let at = self.reader.error_position();
                    return Err(self.error(at, describe_quick_xml_error(&error)));
                }
            };
            match event {
                Event::Start(tag) | Event::Empty(tag) if root.is_some() && stack.is_empty() => {
                    return Err(self.error(
                        start,
                        format!(
                            "a second root element <{}>: an XML document has exactly one",
                            tag.name().into_inner()
                        ),
                    ));
                }
                Event::Start(tag) => {
                    if stack.len() >= MAX_DEPTH {
                        return Err(self.error(
                            start,
                            format!("elements are nested more than {MAX_DEPTH} levels deep"),
                        ));
                    }
                    let element = self.element(&tag, start, position)?;
                    stack.push(Open { element });
                }
                Event::Empty(tag) => {
                    let element = self.element(&tag, start, position)?;
                    match stack.last_mut() {
                        Some(parent) => parent.element.children.push(Node::Element(element)),
                        None => root = Some(element),
                    }
                }
                Event::End(end) => {
                    let name = end.name().into_inner().trim_end();
                    let Some(open) = stack.pop() else {
                        return Err(self.error(
                            start,
                            format!("</{name}> closes an element that was never opened"),
                        ));
                    };
                    if open.element.name != name {
                        return Err(self.error(
                            start,
                            format!(
                                "</{name}> does not match <{}> opened at {}",
                                open.element.name, open.element.position
                            ),
                        ));
                    }
                    match stack.last_mut() {
                        Some(parent) => parent.element.children.push(Node::Element(open.element)),
                        None => root = Some(open.element),
                    }
                }
                Event::Text(text) => {
                    let content = text.xml10_content();
                    if !content.trim().is_empty() {
                        self.push_text(&mut stack, root.is_some(), &content, start, position)?;
                    }
                }
                Event::CData(data) => {
                    let content = data.xml10_content();
                    self.push_text(&mut stack, root.is_some(), &content, start, position)?;
                }
                Event::GeneralRef(reference) => {
                    let resolved = match reference.resolve_char_ref() {
                        Ok(Some(c)) => c.to_string(),
                        Ok(None) => {
                            let name = reference.xml10_content();
                            match resolve_predefined_entity(&name) {
                                Some(value) => value.to_string(),
                                None => {
                                    return Err(self.error(
                                        start,
                                        format!(
                                            "&{name}; is not an entity XML knows (only &amp; &lt; &gt; &quot; &apos; and character references like &#233;)"
                                        ),
                                    ));
                                }
                            }
                        }
                        Err(_) => {
                            return Err(self.error(
                                start,
                                format!(
                                    "&{}; is not a valid character reference",
                                    reference.xml10_content()
                                ),
                            ));
                        }
                    };
                    self.push_text(&mut stack, root.is_some(), &resolved, start, position)?;
                }
                Event::Comment(comment) => {
                    let node = Node::Comment {
                        content: comment.xml10_content().into_owned(),
                        position,
                    };
                    push_misc(
                        &mut stack,
                        root.is_some(),
                        node,
                        &mut before_root,
                        &mut after_root,
                    );
                }
                Event::PI(instruction) => {
                    let node = Node::ProcessingInstruction {
                        content: instruction.into_inner().into_owned(),
                        position,
                    };
                    push_misc(
                        &mut stack,
                        root.is_some(),
                        node,
                        &mut before_root,
                        &mut after_root,
                    );
                }
                Event::DocType(text) => {
                    if root.is_some() || !stack.is_empty() {
                        return Err(
                            self.error(start, "a DOCTYPE may only appear before the root element")
                        );
                    }
                    doctype = Some(text.xml10_content().trim().to_string());
                }
                Event::Decl(_) => {
                    if start != 0 {
                        return Err(self.error(
                            start,
                            "the XML declaration <?xml …?> must be the very first thing in the file",
                        ));
                    }
                }
                Event::Eof => break,
            }
        }
        if let Some(open) = stack.last() {
            let end = self.reader.buffer_position();
            return Err(self.error(
                end,
                format!(
                    "the file ends before <{}> (opened at {}) is closed",
                    open.element.name, open.element.position
                ),
            ));
        }
        match root {
            Some(root) => Ok(Document {
                doctype,
                before_root,
                root,
                after_root,
            }),
            None => Err(self.error(0, "the file contains no XML element")),
        }
    }

    fn element(
        &self,
        tag: &BytesStart<'_>,
        start: u64,
        position: Position,
    ) -> Result<Element, XmlError> {
        let name = tag.name().into_inner().to_string();
        let mut attributes = Vec::new();
        for attribute in tag.attributes() {
            let attribute = attribute.map_err(|error| {
                self.error(
                    start,
                    format!(
                        "in the attributes of <{name}>: {}",
                        describe_attr_error(&error)
                    ),
                )
            })?;
            let value = attribute
                .normalized_value(XmlVersion::Implicit1_0)
                .map_err(|error| {
                    self.error(
                        start,
                        format!(
                            "in attribute {} of <{name}>: {}",
                            attribute.key.into_inner(),
                            describe_quick_xml_error(&error)
                        ),
                    )
                })?;
            attributes.push(Attribute {
                name: attribute.key.into_inner().to_string(),
                value: value.into_owned(),
            });
        }
        Ok(Element {
            name,
            attributes,
            children: Vec::new(),
            position,
        })
    }

    /// Adds character data to the open element, merging it with text just before it (an
    /// entity reference splits one run of text into several events).
    fn push_text(
        &self,
        stack: &mut [Open],
        after_root: bool,
        content: &str,
        start: u64,
        position: Position,
    ) -> Result<(), XmlError> {
        let Some(open) = stack.last_mut() else {
            let place = if after_root { "after" } else { "before" };
            let shown: String = content.trim().chars().take(20).collect();
            return Err(self.error(
                start,
                format!("text \"{shown}\" {place} the root element; XML allows only markup there"),
            ));
        };
        if let Some(Node::Text {
            content: previous, ..
        }) = open.element.children.last_mut()
        {
            previous.push_str(content);
        } else {
            open.element.children.push(Node::Text {
                content: content.to_string(),
                position,
            });
        }
        Ok(())
    }
}

fn push_misc(
    stack: &mut [Open],
    root_seen: bool,
    node: Node,
    before_root: &mut Vec<Node>,
    after_root: &mut Vec<Node>,
) {
    match stack.last_mut() {
        Some(open) => open.element.children.push(node),
        None if root_seen => after_root.push(node),
        None => before_root.push(node),
    }
}

fn describe_quick_xml_error(error: &quick_xml::Error) -> String {
    use quick_xml::errors::SyntaxError;
    match error {
        quick_xml::Error::Syntax(SyntaxError::UnclosedTag) => {
            "a tag is not closed with `>`".to_string()
        }
        quick_xml::Error::Syntax(SyntaxError::UnclosedComment) => {
            "a comment is not closed with `-->`".to_string()
        }
        quick_xml::Error::Syntax(
            SyntaxError::UnclosedDoubleQuotedAttributeValue
            | SyntaxError::UnclosedSingleQuotedAttributeValue,
        ) => "an attribute value is missing its closing quote".to_string(),
        quick_xml::Error::InvalidAttr(error) => describe_attr_error(error),
        other => other.to_string(),
    }
}

fn describe_attr_error(error: &quick_xml::events::attributes::AttrError) -> String {
    use quick_xml::events::attributes::AttrError;
    match error {
        AttrError::ExpectedEq(_) => "an attribute name must be followed by `=`".to_string(),
        AttrError::ExpectedValue(_) => "an attribute has no value".to_string(),
        AttrError::UnquotedValue(_) => "an attribute value must be in quotes".to_string(),
        AttrError::ExpectedQuote(..) => {
            "an attribute value is missing its closing quote".to_string()
        }
        AttrError::Duplicated(..) => "the same attribute is given twice".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error_of(source: &str) -> XmlError {
        read(source).expect_err("should be malformed")
    }

    #[test]
    fn reads_elements_attributes_and_positions() {
        let document = read(
            "<?xml version=\"1.0\"?>\n<sigml>\n  <hns_sign gloss=\"a&amp;b\" x='1'>\n    <hamflathand/>\n  </hns_sign>\n</sigml>\n",
        )
        .unwrap();
        let sign = document.root.element("hns_sign").unwrap();
        assert_eq!(sign.position, Position { line: 3, column: 3 });
        assert_eq!(sign.attribute("gloss"), Some("a&b"));
        let names: Vec<&str> = sign.attributes.iter().map(|a| a.name.as_str()).collect();
        assert_eq!(names, ["gloss", "x"]);
        let hand = sign.elements().next().unwrap();
        assert_eq!(hand.name, "hamflathand");
        assert_eq!(hand.position, Position { line: 4, column: 5 });
    }

    #[test]
    fn comments_doctype_and_whitespace_anywhere() {
        let source = "\u{FEFF}<!-- before -->\n<!DOCTYPE sigml SYSTEM \"sigml100.dtd\">\n<sigml><!--in-->\n\t<a/>  <!-- x --> </sigml>\n<!-- after -->";
        let document = read(source).unwrap();
        assert_eq!(
            document.doctype.as_deref(),
            Some("sigml SYSTEM \"sigml100.dtd\"")
        );
        assert_eq!(document.before_root.len(), 1);
        assert_eq!(document.after_root.len(), 1);
        assert_eq!(document.root.children.len(), 3);
        assert_eq!(document.root.elements().count(), 1);
    }

    #[test]
    fn positions_count_characters_not_bytes() {
        let document = read("<a b=\"ääää\"><c/></a>").unwrap();
        let c = document.root.elements().next().unwrap();
        assert_eq!(
            c.position,
            Position {
                line: 1,
                column: 13
            }
        );
    }

    #[test]
    fn mismatched_end_tag_names_both_elements() {
        let error = error_of("<sigml>\n  <hns_sign>\n  </hamnosys_manual>\n</sigml>");
        assert_eq!(error.position, Position { line: 3, column: 3 });
        assert!(error.message.contains("</hamnosys_manual>"), "{error}");
        assert!(
            error.message.contains("<hns_sign> opened at 2:3"),
            "{error}"
        );
    }

    #[test]
    fn unclosed_element_at_end_of_file() {
        let error = error_of("<sigml>\n  <hns_sign gloss=\"x\">\n");
        assert!(
            error.message.contains("<hns_sign> (opened at 2:3)"),
            "{error}"
        );
        assert_eq!(error.position.line, 3);
    }

    #[test]
    fn unclosed_tag_and_quote_are_located() {
        let error = error_of("<sigml>\n  <hns_sign gloss=\"x>\n</sigml>");
        assert_eq!(error.position.line, 2, "{error}");
        let error = error_of("<sigml>\n<a\n");
        assert_eq!(error.position, Position { line: 2, column: 1 }, "{error}");
    }

    #[test]
    fn duplicate_attribute_and_unknown_entity_are_errors() {
        let error = error_of("<a>\n <b x=\"1\" x=\"2\"/></a>");
        assert_eq!(error.position, Position { line: 2, column: 2 });
        assert!(error.message.contains("twice"), "{error}");
        let error = error_of("<a>&nbsp;</a>");
        assert!(error.message.contains("&nbsp;"), "{error}");
    }

    #[test]
    fn structural_errors() {
        assert!(error_of("").message.contains("no XML element"));
        assert!(error_of("<a/><b/>").message.contains("second root"));
        assert!(error_of("</a>").message.contains("never opened"));
        assert!(error_of("hello <a/>").message.contains("before the root"));
    }

    #[test]
    fn excessive_nesting_is_an_error_not_a_stack_overflow() {
        let source = "<a>".repeat(MAX_DEPTH + 1);
        assert!(error_of(&source).message.contains("nested"));
    }

    #[test]
    fn text_and_entities_are_kept_and_merged() {
        let document = read("<a>x &lt; y &#233;<![CDATA[<z>]]></a>").unwrap();
        assert_eq!(
            document.root.children,
            vec![Node::Text {
                content: "x < y é<z>".to_string(),
                position: Position { line: 1, column: 4 }
            }]
        );
    }

    #[test]
    fn canonical_writer_indents_escapes_and_round_trips() {
        let source = "<sigml><!-- note --><hns_sign gloss=\"a&quot;&lt;b\" note=\"x&#10;y\"><hamnosys_manual><hamfist/></hamnosys_manual></hns_sign><t>a<b/>c</t></sigml>";
        let document = read(source).unwrap();
        let written = write(&document);
        assert_eq!(
            written,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<sigml>\n  <!-- note -->\n  <hns_sign gloss=\"a&quot;&lt;b\" note=\"x&#10;y\">\n    <hamnosys_manual>\n      <hamfist/>\n    </hamnosys_manual>\n  </hns_sign>\n  <t>a<b/>c</t>\n</sigml>\n"
        );
        let reread = read(&written).unwrap();
        assert_eq!(strip_positions(reread.root), strip_positions(document.root));
    }

    #[test]
    fn writer_keeps_comments_well_formed() {
        let document = read("<a><!-- x -- y ---></a>").unwrap();
        let written = write(&document);
        assert!(written.contains("<!-- x - - y - -->"), "{written}");
        assert!(read(&written).is_ok());
    }

    /// Positions differ after rewriting; everything else must not.
    fn strip_positions(mut element: Element) -> Element {
        element.position = Position::default();
        element.children = element
            .children
            .into_iter()
            .map(|node| match node {
                Node::Element(child) => Node::Element(strip_positions(child)),
                Node::Text { content, .. } => Node::Text {
                    content,
                    position: Position::default(),
                },
                Node::Comment { content, .. } => Node::Comment {
                    content,
                    position: Position::default(),
                },
                Node::ProcessingInstruction { content, .. } => Node::ProcessingInstruction {
                    content,
                    position: Position::default(),
                },
            })
            .collect();
        element
    }
}
