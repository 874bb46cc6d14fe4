//! The SiGML tree: the current sign as the `hns_sign` element its file gets, and its gestural
//! form (`hamgestural_sign`, what the synthesizer performs), as collapsible element trees with
//! every attribute visible. Selection is shared with the notation field: element i of
//! `hamnosys_manual` is symbol i, highlighted when selected there, and clicking it selects the
//! symbol.

use crate::sigml::{Element, Node};
use egui::{CollapsingHeader, Color32, RichText, Ui};
use std::ops::Range;

/// What the tree shows and which manual elements are highlighted.
pub struct TreeView<'a> {
    /// The `hns_sign` element.
    pub hns: &'a Element,
    /// The `hamgestural_sign` element.
    pub gestural: &'a Element,
    /// Manual elements to highlight (the notation field's selection, or its focused symbol).
    pub highlighted: Range<usize>,
    /// True when the highlight moved this frame, so the tree scrolls to it.
    pub highlight_moved: bool,
}

/// Draws both trees; returns the manual element clicked this frame.
pub fn show(ui: &mut Ui, view: &TreeView<'_>) -> Option<usize> {
    let mut clicked = None;
    egui::ScrollArea::vertical()
        .id_salt("sigml tree")
        .auto_shrink([false, false])
        .show(ui, |ui| {
            CollapsingHeader::new("HNS-SiGML")
                .default_open(true)
                .show(ui, |ui| {
                    element(ui, view.hns, "hns", None, view, &mut clicked)
                });
            CollapsingHeader::new("Gestural SiGML")
                .default_open(true)
                .show(ui, |ui| {
                    element(ui, view.gestural, "gestural", None, view, &mut clicked);
                });
        });
    clicked
}

/// One element: a leaf as a line, an element with children as a collapsible header.
/// `manual_index` is set for the children of `hamnosys_manual`.
fn element(
    ui: &mut Ui,
    element: &Element,
    path: &str,
    manual_index: Option<usize>,
    view: &TreeView<'_>,
    clicked: &mut Option<usize>,
) {
    let children = &element.children;
    let label = start_tag(element, children.is_empty());
    if children.is_empty() {
        let highlighted = manual_index.is_some_and(|i| view.highlighted.contains(&i));
        let response = ui.selectable_label(highlighted, RichText::new(label).monospace());
        if highlighted && view.highlight_moved {
            response.scroll_to_me(Some(egui::Align::Center));
        }
        if response.clicked() {
            *clicked = manual_index;
        }
        return;
    }
    let is_manual = element.name == "hamnosys_manual";
    CollapsingHeader::new(RichText::new(label).monospace())
        .id_salt(path)
        .default_open(true)
        .show(ui, |ui| {
            // Element positions inside hamnosys_manual are symbol positions; comments between
            // them do not count.
            let mut element_index = 0;
            for (index, child) in children.iter().enumerate() {
                let child_path = format!("{path}/{index}");
                match child {
                    Node::Element(child) => {
                        let manual_index = is_manual.then_some(element_index);
                        element_index += 1;
                        self::element(ui, child, &child_path, manual_index, view, clicked);
                    }
                    other => {
                        ui.label(
                            RichText::new(node_text(other))
                                .monospace()
                                .color(Color32::GRAY),
                        );
                    }
                }
            }
        });
}

/// `<name a="1" b="2">` (or `<name …/>` for a leaf).
fn start_tag(element: &Element, leaf: bool) -> String {
    let mut tag = format!("<{}", element.name);
    for attribute in &element.attributes {
        tag.push_str(&format!(" {}=\"{}\"", attribute.name, attribute.value));
    }
    tag.push_str(if leaf { "/>" } else { ">" });
    tag
}

/// Text, comments and processing instructions as they would be written.
fn node_text(node: &Node) -> String {
    match node {
        Node::Element(element) => start_tag(element, element.children.is_empty()),
        Node::Text { content, .. } => content.clone(),
        Node::Comment { content, .. } => format!("<!--{content}-->"),
        Node::ProcessingInstruction { content, .. } => format!("<?{content}?>"),
    }
}
