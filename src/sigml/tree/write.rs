//! The canonical writer: [`Document`] → UTF-8 text with declaration, two-space indentation
//! and escaping.

use super::{Document, Element, Node};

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sigml::tree::{Position, read};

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
