//! What the gestural reader reports, located by the element's line:column.

use crate::notation::Severity;
use crate::sigml::model::SigmlDiagnostic;
use crate::sigml::tree::Position;
use std::fmt;

/// The kinds of remark the reader makes, so that a lexicon's problems can be counted by kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum IssueKind {
    /// An attribute the DTD does not define for this element (kept and written back).
    UnknownAttribute,
    /// A known attribute whose value cannot be read (kept verbatim and written back).
    InvalidValue,
    /// A spelling real files use for something the DTD spells differently (`no_motion`,
    /// `eye_gaze movement=`); read as the DTD form and written in it.
    NonstandardSpelling,
    /// An element that has no meaning at this place (reported, not interpreted).
    UnexpectedElement,
    /// A required attribute or child is missing.
    Missing,
    /// Text inside a gestural element (SiGML carries no text there).
    UnexpectedText,
}

impl IssueKind {
    /// A short name for summaries (`unknown-attribute`, …).
    pub fn as_str(self) -> &'static str {
        match self {
            IssueKind::UnknownAttribute => "unknown-attribute",
            IssueKind::InvalidValue => "invalid-value",
            IssueKind::NonstandardSpelling => "nonstandard-spelling",
            IssueKind::UnexpectedElement => "unexpected-element",
            IssueKind::Missing => "missing",
            IssueKind::UnexpectedText => "unexpected-text",
        }
    }
}

impl fmt::Display for IssueKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One remark about a gestural sign.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GesturalDiagnostic {
    /// Warning (the sign is still complete) or error (part of it could not be understood).
    pub severity: Severity,
    /// What kind of problem.
    pub kind: IssueKind,
    /// Where the element concerned starts.
    pub position: Position,
    /// A sentence naming the element and attribute.
    pub message: String,
}

impl GesturalDiagnostic {
    /// True for errors.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }

    /// The same remark as a SiGML diagnostic (for `signloom check`).
    pub fn to_sigml(&self) -> SigmlDiagnostic {
        match self.severity {
            Severity::Warning => SigmlDiagnostic::warning(self.position, self.message.clone()),
            Severity::Error => SigmlDiagnostic::error(self.position, self.message.clone()),
        }
    }
}

impl fmt::Display for GesturalDiagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} at {}: {}",
            self.severity.as_str(),
            self.position,
            self.message
        )
    }
}

/// Collects remarks while one sign is read.
#[derive(Debug, Default)]
pub(super) struct Report {
    pub(super) diagnostics: Vec<GesturalDiagnostic>,
}

impl Report {
    pub(super) fn warn(&mut self, kind: IssueKind, position: Position, message: String) {
        self.diagnostics.push(GesturalDiagnostic {
            severity: Severity::Warning,
            kind,
            position,
            message,
        });
    }

    pub(super) fn error(&mut self, kind: IssueKind, position: Position, message: String) {
        self.diagnostics.push(GesturalDiagnostic {
            severity: Severity::Error,
            kind,
            position,
            message,
        });
    }
}
