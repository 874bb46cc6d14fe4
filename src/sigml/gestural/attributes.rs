//! Reading an element's attributes one by one, so that whatever is left over is kept (and
//! reported) rather than dropped, and writing them back in a fixed order.

use super::diagnostic::{IssueKind, Report};
use crate::phonology::UnknownAttributes;
use crate::phonology::direction::Direction;
use crate::phonology::hand::Digits;
use crate::phonology::keyword::Keyword;
use crate::phonology::motion::Timing;
use crate::sigml::tree::{Attribute, Element, Node};

/// The attributes of one element, with a mark for each one already interpreted.
pub(super) struct Attributes<'a> {
    element: &'a Element,
    taken: Vec<bool>,
    /// Values a known attribute had but that could not be read: kept verbatim.
    rejected: UnknownAttributes,
}

impl<'a> Attributes<'a> {
    pub(super) fn of(element: &'a Element) -> Attributes<'a> {
        Attributes {
            element,
            taken: vec![false; element.attributes.len()],
            rejected: UnknownAttributes::default(),
        }
    }

    /// The raw value of `name`, marking it interpreted.
    pub(super) fn text(&mut self, name: &str) -> Option<&'a str> {
        let index = self
            .element
            .attributes
            .iter()
            .position(|attribute| attribute.name == name)?;
        self.taken[index] = true;
        Some(self.element.attributes[index].value.as_str())
    }

    /// The value of `name` read by `parse`; a value `parse` rejects is kept verbatim with an
    /// `InvalidValue` warning saying why.
    pub(super) fn value<T, E: std::fmt::Display>(
        &mut self,
        report: &mut Report,
        name: &str,
        parse: impl FnOnce(&str) -> Result<T, E>,
    ) -> Option<T> {
        let text = self.text(name)?;
        match parse(text) {
            Ok(value) => Some(value),
            Err(why) => {
                report.warn(
                    IssueKind::InvalidValue,
                    self.element.position,
                    format!(
                        "<{}> {name}=\"{text}\": {why}; kept as written",
                        self.element.name
                    ),
                );
                self.rejected.push(name, text);
                None
            }
        }
    }

    /// A keyword attribute read with the vocabulary's `parse`.
    pub(super) fn keyword<T: Keyword>(&mut self, report: &mut Report, name: &str) -> Option<T> {
        self.value(report, name, |text| {
            T::parse(text).ok_or_else(|| {
                let accepted: Vec<&str> = T::ALL.iter().map(|value| value.as_str()).collect();
                format!("expected one of {}", accepted.join(", "))
            })
        })
    }

    /// A `true|false` flag; absent means false.
    pub(super) fn flag(&mut self, report: &mut Report, name: &str) -> bool {
        self.value(report, name, |text| match text {
            "true" => Ok(true),
            "false" => Ok(false),
            _ => Err("expected true or false"),
        })
        .unwrap_or(false)
    }

    /// A direction (`u`, `dl`, `uol`, …).
    pub(super) fn direction(&mut self, report: &mut Report, name: &str) -> Option<Direction> {
        self.value(report, name, Direction::parse)
    }

    /// A digit list (`2`, `345`).
    pub(super) fn digits(&mut self, report: &mut Report, name: &str) -> Option<Digits> {
        self.value(report, name, Digits::parse)
    }

    /// A finite number.
    pub(super) fn number(&mut self, report: &mut Report, name: &str) -> Option<f64> {
        self.value(report, name, |text| match text.trim().parse::<f64>() {
            Ok(number) if number.is_finite() => Ok(number),
            _ => Err("expected a number"),
        })
    }

    /// `duration`, `speed`, `timescale`.
    pub(super) fn timing(&mut self, report: &mut Report) -> Timing {
        Timing {
            duration: self.number(report, "duration"),
            speed: self.number(report, "speed"),
            timescale: self.number(report, "timescale"),
        }
    }

    /// Everything not interpreted, each with an `UnknownAttribute` warning, followed by the
    /// rejected values; this is what the writer appends after the known attributes.
    pub(super) fn finish(self, report: &mut Report) -> UnknownAttributes {
        let mut kept = UnknownAttributes::default();
        for (attribute, taken) in self.element.attributes.iter().zip(&self.taken) {
            if !taken {
                report.warn(
                    IssueKind::UnknownAttribute,
                    self.element.position,
                    format!(
                        "<{}> has no attribute '{}' in gestural SiGML; kept as written",
                        self.element.name, attribute.name
                    ),
                );
                kept.push(attribute.name.clone(), attribute.value.clone());
            }
        }
        kept.0.extend(self.rejected.0);
        kept
    }
}

/// Reports text and ignores comments among an element's children; returns the child elements.
pub(super) fn child_elements<'a>(element: &'a Element, report: &mut Report) -> Vec<&'a Element> {
    let mut elements = Vec::with_capacity(element.children.len());
    for node in &element.children {
        match node {
            Node::Element(child) => elements.push(child),
            Node::Text { content, position } => report.warn(
                IssueKind::UnexpectedText,
                *position,
                format!(
                    "text \"{}\" inside <{}> is not part of gestural SiGML; ignored",
                    content.trim(),
                    element.name
                ),
            ),
            Node::Comment { .. } | Node::ProcessingInstruction { .. } => {}
        }
    }
    elements
}

/// Builds an element's attribute list in a fixed order.
pub(super) struct AttributeWriter {
    attributes: Vec<Attribute>,
}

impl AttributeWriter {
    pub(super) fn new() -> AttributeWriter {
        AttributeWriter {
            attributes: Vec::new(),
        }
    }

    pub(super) fn put(&mut self, name: &str, value: impl Into<String>) {
        self.attributes.push(Attribute {
            name: name.to_string(),
            value: value.into(),
        });
    }

    pub(super) fn opt<T: ToString>(&mut self, name: &str, value: &Option<T>) {
        if let Some(value) = value {
            self.put(name, value.to_string());
        }
    }

    pub(super) fn flag(&mut self, name: &str, value: bool) {
        if value {
            self.put(name, "true");
        }
    }

    pub(super) fn timing(&mut self, timing: &Timing) {
        self.opt("duration", &timing.duration);
        self.opt("speed", &timing.speed);
        self.opt("timescale", &timing.timescale);
    }

    /// Appends the kept unknown attributes and builds the element.
    pub(super) fn finish(mut self, name: &str, unknown: &UnknownAttributes) -> Element {
        for (attribute, value) in unknown.iter() {
            self.put(attribute, value);
        }
        let mut element = Element::new(name);
        element.attributes = self.attributes;
        element
    }
}
