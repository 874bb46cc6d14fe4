//! The tolerant reader: quick-xml events → [`Document`], with line:column positions and
//! located errors.

use super::{Attribute, Document, Element, MAX_DEPTH, Node, Position, XmlError};
use quick_xml::XmlVersion;
use quick_xml::escape::resolve_predefined_entity;
use quick_xml::events::{BytesStart, Event};
use quick_xml::reader::Reader;
use std::cell::Cell;

/// Reads an XML document. See the module documentation for what is kept and what is an error.
pub fn read(source: &str) -> Result<Document, XmlError> {
    TreeReader::new(source).read()
}

/// Byte offsets → line:column, for the positions the reader records.
struct LineIndex<'a> {
    source: &'a str,
    line_starts: Vec<usize>,
    /// The last offset asked for and its position. The reader asks in increasing order, so the
    /// column of the next offset on the same line is counted from here, not from the line start:
    /// files without line breaks (the Algerian lexicon is one line) stay linear to read.
    last: Cell<(usize, Position)>,
}

impl<'a> LineIndex<'a> {
    fn new(source: &'a str) -> LineIndex<'a> {
        let mut line_starts = vec![0];
        line_starts.extend(source.match_indices('\n').map(|(i, _)| i + 1));
        LineIndex {
            source,
            line_starts,
            last: Cell::new((0, Position { line: 1, column: 1 })),
        }
    }

    fn position(&self, offset: usize) -> Position {
        let mut offset = offset.min(self.source.len());
        while !self.source.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = self.line_starts.partition_point(|&start| start <= offset);
        let line_start = self.line_starts[line - 1];
        let (last_offset, last_position) = self.last.get();
        let (from, column_there) = if last_position.line == line && last_offset <= offset {
            (last_offset, last_position.column)
        } else {
            (line_start, 1)
        };
        let column = column_there + self.source[from..offset].chars().count();
        let position = Position { line, column };
        self.last.set((offset, position));
        position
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
    fn positions_on_one_long_line_and_after_going_back() {
        let source = format!("<a>{}</a>", "<bé/>".repeat(1000));
        let document = read(&source).unwrap();
        let last = document.root.elements().last().unwrap();
        assert_eq!(
            last.position,
            Position {
                line: 1,
                column: 4 + 5 * 999
            }
        );
        let index = LineIndex::new("ab\ncdé\nf");
        assert_eq!(index.position(8), Position { line: 3, column: 1 });
        assert_eq!(index.position(9), Position { line: 3, column: 2 });
        assert_eq!(index.position(5), Position { line: 2, column: 3 });
        assert_eq!(index.position(0), Position { line: 1, column: 1 });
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
}
