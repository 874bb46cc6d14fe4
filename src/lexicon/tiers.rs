//! The SQL of one rank tier of a search: which rows it reads first (its *driver*), and the
//! conditions picking the tier's entries out of them. Every tier is read in gloss order
//! (folded gloss, then row number), so a page is the first rows of each tier in turn.
//!
//! Drivers: the `entry` table (by its `gloss_fold` index when the tier is a gloss range), the
//! tag postings (`entry_tag`, keyed by tag then folded gloss) for "a tag is the text", and the
//! symbol postings (`entry_symbol`, keyed by symbol then folded gloss) for a listing narrowed by
//! handshape/location/movement filters, driven by the filter symbol fewest entries use. A
//! posting driver hands out rows already in gloss order, so the first page of a tier matching
//! tens of thousands of entries is read without sorting them (schema migration 2).

use super::fold::fold;
use super::query::{NotationCriterion, Query};
use super::search::MatchKind;
use rusqlite::types::Value;

/// The trigram tokenizer indexes sequences of this many characters; shorter needles cannot
/// use the full-text index (SQLite FTS5 documentation, "The Trigram Tokenizer").
const TRIGRAM: usize = 3;

/// SQL with positional parameters collected as it is written.
#[derive(Clone, Default)]
pub(super) struct Sql {
    pub(super) values: Vec<Value>,
}

impl Sql {
    /// A placeholder bound to `value`.
    pub(super) fn bind(&mut self, value: impl Into<Value>) -> String {
        self.values.push(value.into());
        format!("?{}", self.values.len())
    }
}

/// Which rows a tier reads first.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Driver {
    /// The entry table itself.
    Entries,
    /// The tag postings of one tag.
    Tag,
    /// The symbol postings of one symbol.
    Symbol(char),
}

/// One tier's query: `FROM {from} WHERE {condition}`, read in gloss order.
pub(super) struct TierSql {
    /// Why its entries were found.
    pub(super) kind: MatchKind,
    /// The FROM clause: the driver, joined to the entry row as `e`.
    pub(super) from: String,
    /// The WHERE condition (never empty).
    pub(super) condition: String,
    /// The ORDER BY keys (gloss order, taken from the driver).
    pub(super) order: &'static str,
    /// The bound values of `from` and `condition`.
    pub(super) sql: Sql,
}

/// What the tiers of a query share: the folded text, the typed notation, the filters.
pub(super) struct Plan<'q> {
    text: String,
    query: &'q Query,
    /// The filter symbol whose postings drive a listing, when there are symbol filters.
    listing_driver: Option<char>,
}

impl<'q> Plan<'q> {
    /// The plan for `query`; `rarest` is the symbol filter with the fewest entries (chosen by
    /// the caller, which can count postings).
    pub(super) fn new(query: &'q Query, rarest: Option<char>) -> Plan<'q> {
        Plan {
            text: fold(query.text.trim()),
            query,
            listing_driver: rarest,
        }
    }

    /// The symbols the query's filters require (candidates for driving a listing).
    pub(super) fn filter_symbols(query: &Query) -> Vec<char> {
        query
            .filters
            .iter()
            .filter_map(|filter| match filter {
                NotationCriterion::Uses(symbol) => Some(*symbol),
                NotationCriterion::Contains(_) => None,
            })
            .collect()
    }

    /// The rank tiers the query's matches fall in, best first (see `search`).
    pub(super) fn tiers(&self) -> Vec<MatchKind> {
        use MatchKind::*;
        match (self.text.is_empty(), self.query.notation.is_empty()) {
            (false, true) => vec![GlossExact, GlossPrefix, GlossSubstring, Tag, Notes],
            (false, false) => vec![
                GlossExact,
                GlossPrefix,
                GlossSubstring,
                Tag,
                Notes,
                Notation,
            ],
            (true, false) => vec![NotationExact, NotationPrefix, Notation],
            (true, true) => vec![Listed],
        }
    }

    /// The SQL of one tier.
    pub(super) fn tier(&self, kind: MatchKind) -> TierSql {
        let mut sql = Sql::default();
        let text = self.text.as_str();
        let notation = self.query.notation.as_str();
        let mut driver = Driver::Entries;
        let mut conditions: Vec<String> = Vec::new();
        match kind {
            MatchKind::GlossExact => {
                conditions.push(format!("e.gloss_fold = {}", sql.bind(text.to_owned())));
            }
            MatchKind::GlossPrefix => conditions.push(gloss_prefix(&mut sql, text)),
            MatchKind::GlossSubstring => {
                let length = sql.bind(text.chars().count() as i64);
                let needle = sql.bind(text.to_owned());
                conditions.push(format!("substr(e.gloss_fold, 1, {length}) <> {needle}"));
                conditions.push(gloss_contains(&mut sql, text));
            }
            MatchKind::Tag => {
                driver = Driver::Tag;
                let needle = sql.bind(text.to_owned());
                conditions.push(format!(
                    "d.tag_fold = {needle} AND instr(d.gloss_fold, {needle}) = 0"
                ));
            }
            MatchKind::Notes => {
                conditions.push(text_match(&mut sql, text));
                let needle = sql.bind(text.to_owned());
                conditions.push(format!(
                    "instr(e.gloss_fold, {needle}) = 0 AND NOT EXISTS (SELECT 1 FROM entry_tag x \
                     WHERE x.tag_fold = {needle} AND x.gloss_fold = e.gloss_fold AND x.entry = e.num)"
                ));
            }
            MatchKind::Notation if !text.is_empty() => {
                let text_condition = text_match(&mut sql, text);
                conditions.push(format!("NOT ({text_condition})"));
                conditions.push(sequence_match(&mut sql, notation));
            }
            MatchKind::NotationExact | MatchKind::NotationPrefix | MatchKind::Notation => {
                conditions.push(sequence_match(&mut sql, notation));
                let sequence = sql.bind(notation.to_owned());
                let mut prefix = || {
                    let length = sql.bind(notation.chars().count() as i64);
                    format!("substr(e.hamnosys, 1, {length}) = {sequence}")
                };
                conditions.push(match kind {
                    MatchKind::NotationExact => format!("e.hamnosys = {sequence}"),
                    MatchKind::NotationPrefix => {
                        format!("e.hamnosys <> {sequence} AND {}", prefix())
                    }
                    _ => format!("NOT ({})", prefix()),
                });
            }
            MatchKind::Listed => {
                if let Some(symbol) = self.listing_driver {
                    driver = Driver::Symbol(symbol);
                }
            }
        }
        let (gloss_key, num_key) = match driver {
            Driver::Entries => ("e.gloss_fold", "e.num"),
            Driver::Tag | Driver::Symbol(_) => ("d.gloss_fold", "d.entry"),
        };
        let from = match driver {
            Driver::Entries => "entry e".to_owned(),
            // CROSS JOIN keeps the posting as the outer loop: its rows come in gloss order.
            Driver::Tag => "entry_tag d CROSS JOIN entry e ON e.num = d.entry".to_owned(),
            Driver::Symbol(symbol) => {
                let code = sql.bind(i64::from(u32::from(symbol)));
                conditions.push(format!("d.symbol = {code}"));
                "entry_symbol d CROSS JOIN entry e ON e.num = d.entry".to_owned()
            }
        };
        for filter in &self.query.filters {
            match filter {
                NotationCriterion::Uses(symbol) if driver == Driver::Symbol(*symbol) => {}
                NotationCriterion::Uses(symbol) => {
                    let code = sql.bind(i64::from(u32::from(*symbol)));
                    conditions.push(format!(
                        "EXISTS (SELECT 1 FROM entry_symbol x WHERE x.symbol = {code} \
                         AND x.gloss_fold = {gloss_key} AND x.entry = {num_key})"
                    ));
                }
                NotationCriterion::Contains(sequence) => {
                    conditions.push(sequence_match(&mut sql, sequence));
                }
            }
        }
        if let Some(status) = self.query.status {
            let placeholder = sql.bind(status.as_str().to_owned());
            conditions.push(format!("e.status = {placeholder}"));
        }
        if conditions.is_empty() {
            conditions.push("1".to_owned());
        }
        TierSql {
            kind,
            from,
            condition: conditions.join(" AND "),
            order: match driver {
                Driver::Entries => "e.gloss_fold, e.num",
                Driver::Tag | Driver::Symbol(_) => "d.gloss_fold, d.entry",
            },
            sql,
        }
    }
}

/// An FTS5 query matching `needle` as a substring of the given columns.
fn fts_phrase(columns: &str, needle: &str) -> String {
    format!("{{{columns}}} : \"{}\"", needle.replace('"', "\"\""))
}

/// Folded glosses that start with `text` and are not `text` (a range of the `gloss_fold`
/// index).
fn gloss_prefix(sql: &mut Sql, text: &str) -> String {
    let needle = sql.bind(text.to_owned());
    match prefix_successor(text) {
        Some(after) => {
            let after = sql.bind(after);
            format!("e.gloss_fold > {needle} AND e.gloss_fold < {after}")
        }
        None => {
            let length = sql.bind(text.chars().count() as i64);
            format!("e.gloss_fold > {needle} AND substr(e.gloss_fold, 1, {length}) = {needle}")
        }
    }
}

/// The least string greater than every string starting with `prefix` (in SQLite's binary
/// order, which for UTF-8 is code point order): `prefix` with its last character raised by
/// one. `None` when no such string exists (the prefix ends in the last code point).
fn prefix_successor(prefix: &str) -> Option<String> {
    let mut chars: Vec<char> = prefix.chars().collect();
    while let Some(last) = chars.pop() {
        let raised = (u32::from(last) + 1..=u32::from(char::MAX)).find_map(char::from_u32);
        if let Some(raised) = raised {
            chars.push(raised);
            return Some(chars.into_iter().collect());
        }
    }
    None
}

/// Entries whose folded gloss contains `text` (the gloss column of the trigram index for
/// three characters or more, then confirmed on the row).
fn gloss_contains(sql: &mut Sql, text: &str) -> String {
    let needle = sql.bind(text.to_owned());
    if text.chars().count() >= TRIGRAM {
        let phrase = sql.bind(fts_phrase("gloss", text));
        format!(
            "e.num IN (SELECT rowid FROM entry_text WHERE entry_text MATCH {phrase}) \
             AND instr(e.gloss_fold, {needle}) > 0"
        )
    } else {
        format!("instr(e.gloss_fold, {needle}) > 0")
    }
}

/// Entries whose folded gloss, tags or notes contain the folded `text`.
fn text_match(sql: &mut Sql, text: &str) -> String {
    if text.chars().count() >= TRIGRAM {
        let phrase = sql.bind(fts_phrase("gloss tags notes", text));
        format!("e.num IN (SELECT rowid FROM entry_text WHERE entry_text MATCH {phrase})")
    } else {
        // Too short for the trigram index: glosses and tag prefixes only (a one- or
        // two-letter fragment of running notes text would match nearly everything).
        let needle = sql.bind(text.to_owned());
        let upper = sql.bind(format!("{text}{}", char::MAX));
        format!(
            "(instr(e.gloss_fold, {needle}) > 0 OR e.num IN (SELECT entry FROM entry_tag \
             WHERE tag_fold >= {needle} AND tag_fold < {upper}))"
        )
    }
}

/// Entries whose notation contains `sequence`.
fn sequence_match(sql: &mut Sql, sequence: &str) -> String {
    if sequence.chars().count() >= TRIGRAM {
        let phrase = sql.bind(fts_phrase("hamnosys", sequence));
        format!("e.num IN (SELECT rowid FROM entry_text WHERE entry_text MATCH {phrase})")
    } else {
        let first = sequence.chars().next().expect("sequence is not empty");
        let code = sql.bind(i64::from(u32::from(first)));
        let needle = sql.bind(sequence.to_owned());
        format!(
            "(e.num IN (SELECT entry FROM entry_symbol WHERE symbol = {code}) \
             AND instr(e.hamnosys, {needle}) > 0)"
        )
    }
}
