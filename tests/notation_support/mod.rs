//! Helpers shared by the notation tests: write signs as symbol names, parse them, and check
//! that accepted signs print back unchanged.

#![allow(dead_code)]

use signloom::notation::{Parsed, ast::Sign, names, parse, print};

/// The PUA text of a comma-separated name list (the `ham` prefix may be left out).
pub fn ham(list: &str) -> String {
    let converted = names::from_names(list);
    assert!(
        !converted.diagnostics.iter().any(|d| d.is_error()),
        "{list}: {:?}",
        converted.diagnostics
    );
    converted.text
}

/// Parses a name list that must be accepted, and checks the round trip.
pub fn accepted(list: &str) -> Parsed {
    let text = ham(list);
    let parsed = parse(&text);
    assert!(parsed.is_ok(), "{list}: {:#?}", parsed.diagnostics);
    assert_eq!(print(&parsed), text, "{list} does not print back");
    parsed
}

/// The only sign of an accepted name list.
pub fn sign(list: &str) -> Sign {
    let parsed = accepted(list);
    assert_eq!(parsed.signs.len(), 1, "{list}");
    parsed.signs.into_iter().next().unwrap()
}

/// Parses a name list that must be rejected.
pub fn rejected(list: &str) -> Parsed {
    let parsed = parse(&ham(list));
    assert!(!parsed.is_ok(), "{list} was accepted");
    parsed
}
