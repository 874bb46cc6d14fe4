//! Diagnostics: what is wrong with a piece of notation, where, and what would have fitted.

use std::fmt;

/// A half-open range of symbol positions (character indices into the HamNoSys string; for signs
/// read from SiGML, element positions inside `hamnosys_manual`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Span {
    /// First symbol covered.
    pub start: usize,
    /// One past the last symbol covered; equal to `start` for a point between symbols.
    pub end: usize,
}

impl Span {
    /// The span from `start` up to (not including) `end`.
    pub fn new(start: usize, end: usize) -> Span {
        Span { start, end }
    }

    /// The span of the single symbol at `index`.
    pub fn at(index: usize) -> Span {
        Span::new(index, index + 1)
    }

    /// The smallest span covering both.
    pub fn to(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }

    /// Number of symbols covered.
    pub fn len(self) -> usize {
        self.end - self.start
    }

    /// True for a point between symbols.
    pub fn is_empty(self) -> bool {
        self.end == self.start
    }
}

/// How bad a diagnostic is: an error makes the sign unusable as written; a warning does not.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Severity {
    /// Accepted, but probably not what the transcriber meant (an alias, a meta symbol, …).
    Warning,
    /// The sign is not well-formed HamNoSys.
    Error,
}

impl Severity {
    /// `"error"` or `"warning"`, as the command line's JSON writes it.
    pub fn as_str(self) -> &'static str {
        match self {
            Severity::Warning => "warning",
            Severity::Error => "error",
        }
    }
}

/// One located message about a sign.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// The symbols it is about.
    pub span: Span,
    /// A sentence a transcriber understands.
    pub message: String,
    /// What would have been accepted at this point (symbol or construct names), if known.
    pub expected: Vec<String>,
}

impl Diagnostic {
    /// An error at `span`.
    pub fn error(span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Error,
            span,
            message: message.into(),
            expected: Vec::new(),
        }
    }

    /// A warning at `span`.
    pub fn warning(span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Warning,
            span,
            message: message.into(),
            expected: Vec::new(),
        }
    }

    /// The same diagnostic with the list of what was expected.
    pub fn expecting(
        mut self,
        expected: impl IntoIterator<Item = impl Into<String>>,
    ) -> Diagnostic {
        self.expected = expected.into_iter().map(Into::into).collect();
        self
    }

    /// The message and, in brackets, what else would have been accepted: only the
    /// alternatives the message does not already name (a short list is spelled out in the
    /// message itself, and saying it twice reads as noise).
    pub fn text(&self) -> String {
        let unnamed: Vec<&str> = self
            .expected
            .iter()
            .map(String::as_str)
            .filter(|what| !self.message.contains(what))
            .collect();
        if unnamed.is_empty() {
            self.message.clone()
        } else {
            format!("{} (expected {})", self.message, unnamed.join(", "))
        }
    }

    /// True for errors.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} at {}..{}: {}",
            self.severity.as_str(),
            self.span.start,
            self.span.end,
            self.text()
        )
    }
}
