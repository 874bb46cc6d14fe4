//! HamNoSys 4 notation: the symbol table ([`symbols`]), the values symbols stand for
//! ([`values`]) and their grammar classes ([`tokens`]), ASCII name entry ([`names`]),
//! diagnostics, the typed sign AST with symbol spans ([`ast`]), its parser ([`parse`]) and
//! its printer ([`print`]).
//!
//! Positions are symbol indices (one HamNoSys character is one symbol), so a span means the
//! same thing in the PUA text, in a name list and in a SiGML `hamnosys_manual` element list.

pub mod ast;
pub mod diagnostic;
pub mod names;
pub mod parse;
pub mod print;
pub mod symbols;
pub mod tokens;
pub mod values;

pub use diagnostic::{Diagnostic, Severity, Span};
pub use parse::{Parsed, parse};
pub use print::{print, print_sign, print_signs};
pub use symbols::{Category, NameMatch, Symbol};
