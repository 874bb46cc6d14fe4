//! What a search asks for: free text, notation, filters — built by the panel or parsed from
//! the command line's single QUERY string.

use super::entry::Status;
use super::error::LexiconError;
use crate::notation::{Category, names, symbols};

/// A search. An entry is found when it matches the free text **or** contains the notation
/// sequence typed with it (when either is given; otherwise every entry is a candidate), **and**
/// satisfies every criterion in `filters`, **and** has the status asked for.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Query {
    /// Matched, case- and accent-insensitively, against glosses (exact, prefix, substring),
    /// tags and notes.
    pub text: String,
    /// HamNoSys typed into the search box: entries whose notation contains this sequence match
    /// too.
    pub notation: String,
    /// Notation criteria every result must satisfy (built with the palette).
    pub filters: Vec<NotationCriterion>,
    /// Only entries with this status.
    pub status: Option<Status>,
}

/// A condition on an entry's HamNoSys.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NotationCriterion {
    /// The notation contains this symbol sequence, contiguously.
    Contains(String),
    /// The notation uses this symbol (a handshape, location or movement symbol; see [`Role`]).
    Uses(char),
}

/// The part of a sign a palette symbol describes, for "signs that use this handshape /
/// location / movement": the HamNoSys symbol categories each role covers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// The 12 base handshapes.
    Handshape,
    /// Sites on the head, body, arm and hand.
    Location,
    /// Straight, circular and other movements.
    Movement,
}

impl Role {
    /// The symbol categories that fill this role.
    pub fn categories(self) -> &'static [Category] {
        match self {
            Role::Handshape => &[Category::Handshape],
            Role::Location => &[
                Category::LocationHead,
                Category::LocationBody,
                Category::LocationArm,
                Category::LocationHand,
            ],
            Role::Movement => &[
                Category::MovementStraight,
                Category::MovementCircle,
                Category::MovementOther,
            ],
        }
    }

    /// The role's name in query syntax (`handshape:`, `location:`, `movement:`).
    pub fn as_str(self) -> &'static str {
        match self {
            Role::Handshape => "handshape",
            Role::Location => "location",
            Role::Movement => "movement",
        }
    }
}

impl NotationCriterion {
    /// "Uses `symbol` as a `role`": refused when the symbol is not of that kind (a location
    /// symbol asked for as a handshape is a mistake worth saying, not an empty result).
    pub fn uses(role: Role, symbol: char) -> Result<NotationCriterion, LexiconError> {
        match symbols::by_char(symbol) {
            Some(found) if role.categories().contains(&found.category) => {
                Ok(NotationCriterion::Uses(symbol))
            }
            Some(found) => Err(LexiconError::Invalid(format!(
                "`{}` is a {} symbol, not a {}",
                found.name,
                found.category.as_str(),
                role.as_str()
            ))),
            None => Err(LexiconError::Invalid(format!(
                "U+{:04X} is not a HamNoSys symbol",
                symbol as u32
            ))),
        }
    }

    /// [`NotationCriterion::uses`] with the symbol given by its SiGML name (`hamflathand`, or
    /// `flathand`).
    pub fn uses_named(role: Role, name: &str) -> Result<NotationCriterion, LexiconError> {
        let read = names::from_names(name);
        let mut chars = read.text.chars();
        match (
            chars.next(),
            chars.next(),
            read.diagnostics.iter().any(|d| d.is_error()),
        ) {
            (Some(symbol), None, false) => NotationCriterion::uses(role, symbol),
            _ => Err(LexiconError::Invalid(format!(
                "`{name}` is not one HamNoSys symbol name"
            ))),
        }
    }
}

impl Query {
    /// A query matching `text` in glosses, tags and notes.
    pub fn text(text: impl Into<String>) -> Query {
        Query {
            text: text.into(),
            ..Query::default()
        }
    }

    /// Reads the command line's QUERY: free text, in which HamNoSys characters form the
    /// notation sequence, and these words form filters:
    /// `handshape:NAME`, `location:NAME`, `movement:NAME` (one symbol of that kind),
    /// `notation:NAME,NAME,…` (a symbol sequence), `status:draft|checked|published`.
    pub fn parse(input: &str) -> Result<Query, LexiconError> {
        let mut query = Query::default();
        let mut words: Vec<String> = Vec::new();
        for word in input.split_whitespace() {
            if let Some((key, value)) = word.split_once(':') {
                let role = match key {
                    "handshape" => Some(Role::Handshape),
                    "location" => Some(Role::Location),
                    "movement" => Some(Role::Movement),
                    _ => None,
                };
                if let Some(role) = role {
                    query
                        .filters
                        .push(NotationCriterion::uses_named(role, value)?);
                    continue;
                }
                match key {
                    "notation" => {
                        let read = names::from_names(value);
                        if let Some(error) = read.diagnostics.iter().find(|d| d.is_error()) {
                            return Err(LexiconError::Invalid(format!(
                                "in `{word}`: {}",
                                error.message
                            )));
                        }
                        query.filters.push(NotationCriterion::Contains(read.text));
                        continue;
                    }
                    "status" => {
                        query.status = Some(value.parse().map_err(LexiconError::Invalid)?);
                        continue;
                    }
                    _ => {}
                }
            }
            let (notation, text): (String, String) = word.chars().partition(|&c| is_pua_symbol(c));
            query.notation.push_str(&notation);
            if !text.is_empty() {
                words.push(text);
            }
        }
        query.text = words.join(" ");
        Ok(query)
    }
}

/// A HamNoSys symbol in the private-use area (ASCII punctuation that HamNoSys also uses is
/// treated as text in a search box).
fn is_pua_symbol(c: char) -> bool {
    ('\u{E000}'..='\u{F8FF}').contains(&c) && symbols::is_hamnosys_char(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn free_text_and_notation_are_separated() {
        let query = Query::parse("huis \u{E001}\u{E020}").unwrap();
        assert_eq!(query.text, "huis");
        assert_eq!(query.notation, "\u{E001}\u{E020}");
        assert!(query.filters.is_empty());
    }

    #[test]
    fn filter_words_become_criteria() {
        let query = Query::parse("handshape:flathand location:hamchest status:draft a b").unwrap();
        assert_eq!(
            query.filters,
            vec![
                NotationCriterion::Uses('\u{E001}'),
                NotationCriterion::Uses('\u{E052}')
            ]
        );
        assert_eq!(query.status, Some(Status::Draft));
        assert_eq!(query.text, "a b");
    }

    #[test]
    fn a_symbol_of_the_wrong_kind_is_refused_with_its_kind() {
        let error = Query::parse("handshape:hamchest").unwrap_err();
        assert!(error.to_string().contains("location-body"), "{error}");
        assert!(Query::parse("movement:hamflathnd").is_err());
    }
}
