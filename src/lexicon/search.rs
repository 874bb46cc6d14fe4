//! Search as you type: ranked, paged results for a [`Query`].
//!
//! Ranking (lower first; ties by folded gloss, then age): the folded gloss **equals** the
//! folded text, then **starts with** it, then **contains** it, then a **tag** equals it, then
//! the text is in a tag or the **notes**; entries found only by the typed notation come after
//! all text matches. With no text, notation matches rank the notation **equal** to the sequence,
//! then **starting** with it, then containing it.
//!
//! How it is fast: glosses are stored folded (`gloss_fold`, indexed); texts and notation of
//! three or more characters are looked up in an FTS5 trigram index (`entry_text`) holding the
//! folded gloss, tags, notes and the raw HamNoSys; one- and two-character texts scan the
//! folded-gloss index (a covering index, so no entry row is read) and the tag index; single
//! symbols and pairs use the symbol posting table (`entry_symbol`), which also holds the
//! symbols a gestural sign's attributes name, so handshape/location/movement filters find
//! gestural signs too (a symbol *sequence* needs HamNoSys text). A page is filled one rank
//! tier at a time, each with its own `LIMIT`/`OFFSET` in gloss order (the exact and prefix
//! tiers by a `gloss_fold` range), so a page of 50 never ranks every match of a broad search;
//! the total is counted only up to [`TOTAL_COUNT_CAP`].

use super::entry::{EntryId, Status, Timestamp};
use super::error::LexiconError;
use super::fold::fold;
use super::query::{NotationCriterion, Query};
use super::store::Lexicon;
use rusqlite::params_from_iter;
use rusqlite::types::Value;

/// The trigram tokenizer indexes sequences of this many characters; shorter needles cannot
/// use the full-text index (SQLite FTS5 documentation, "The Trigram Tokenizer").
const TRIGRAM: usize = 3;

/// Matches are counted up to this many; past it [`SearchResults::total`] says "at least this
/// many". A result list shows "1–50 of 1,000+" as well as an exact figure would, and counting
/// every one of tens of thousands of matches of a one-letter search costs more than the page
/// (issue 7: a page within 10 ms on a 100,000-entry lexicon).
pub const TOTAL_COUNT_CAP: usize = 1_000;

/// Which part of a page of results is wanted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Page {
    /// Results to skip.
    pub offset: usize,
    /// Results wanted at most.
    pub limit: usize,
}

impl Page {
    /// The first `limit` results.
    pub fn first(limit: usize) -> Page {
        Page { offset: 0, limit }
    }
}

/// Why an entry was found, in rank order (the discriminant is the SQL rank).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum MatchKind {
    /// The gloss is the text.
    GlossExact,
    /// The gloss starts with the text.
    GlossPrefix,
    /// The gloss contains the text.
    GlossSubstring,
    /// A tag is the text.
    Tag,
    /// A tag or the notes contain the text.
    Notes,
    /// The notation is the sequence.
    NotationExact,
    /// The notation starts with the sequence.
    NotationPrefix,
    /// The notation contains the sequence.
    Notation,
    /// No text or sequence was asked for: every entry passing the filters.
    Listed,
}

impl MatchKind {
    /// The value the SQL rank expression gives entries of this kind.
    fn rank(self) -> i64 {
        self as i64
    }
}

/// What a result list shows of an entry (the full entry is one [`Lexicon::get`] away).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EntrySummary {
    /// Stable id.
    pub id: EntryId,
    /// Gloss.
    pub gloss: String,
    /// HamNoSys text (empty for gestural-only signs).
    pub hamnosys: String,
    /// Review status.
    pub status: Status,
    /// Number of diagnostics (errors and warnings).
    pub diagnostics: usize,
    /// Number of those that are errors.
    pub errors: usize,
    /// Current version.
    pub version: i64,
    /// Last change.
    pub modified: Timestamp,
}

/// One result.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Hit {
    /// The entry found.
    pub entry: EntrySummary,
    /// Why it was found.
    pub matched: MatchKind,
}

/// One page of results.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SearchResults {
    /// How many entries match in all (for "1–50 of 1,234"), counted up to
    /// [`TOTAL_COUNT_CAP`]: when more match, this is the cap and `total_is_exact` is false.
    pub total: usize,
    /// Whether `total` is the exact number of matches (false: at least `total` match).
    pub total_is_exact: bool,
    /// The page asked for, best first.
    pub hits: Vec<Hit>,
}

/// SQL with positional parameters collected as it is written.
#[derive(Default)]
struct Sql {
    values: Vec<Value>,
}

impl Sql {
    /// A placeholder bound to `value`.
    fn bind(&mut self, value: impl Into<Value>) -> String {
        self.values.push(value.into());
        format!("?{}", self.values.len())
    }
}

/// An FTS5 query matching `needle` as a substring of the given columns.
fn fts_phrase(columns: &str, needle: &str) -> String {
    format!("{{{columns}}} : \"{}\"", needle.replace('"', "\"\""))
}

impl Lexicon {
    /// One page of the entries matching `query`, best first.
    pub fn search(&self, query: &Query, page: Page) -> Result<SearchResults, LexiconError> {
        let mut sql = Sql::default();
        let text = fold(query.text.trim());
        let notation = query.notation.as_str();
        let text_condition = (!text.is_empty()).then(|| text_match(&mut sql, &text));
        let notation_condition = (!notation.is_empty()).then(|| sequence_match(&mut sql, notation));
        let mut conditions: Vec<String> = Vec::new();
        match (&text_condition, &notation_condition) {
            (Some(t), Some(n)) => conditions.push(format!("(({t}) OR ({n}))")),
            (Some(t), None) => conditions.push(t.clone()),
            (None, Some(n)) => conditions.push(n.clone()),
            (None, None) => {}
        }
        for filter in &query.filters {
            conditions.push(match filter {
                NotationCriterion::Contains(sequence) => sequence_match(&mut sql, sequence),
                NotationCriterion::Uses(symbol) => uses_symbol(&mut sql, *symbol),
            });
        }
        if let Some(status) = query.status {
            let placeholder = sql.bind(status.as_str().to_string());
            conditions.push(format!("e.status = {placeholder}"));
        }
        let where_clause = if conditions.is_empty() {
            String::new()
        } else {
            format!("WHERE {}", conditions.join(" AND "))
        };
        let counted = self.count_matching(&where_clause, &sql.values)?;
        let rank = rank_expression(&mut sql, &text, text_condition.as_deref(), notation);
        let tiers = rank_tiers(text_condition.is_some(), notation);
        let mut hits = Vec::with_capacity(page.limit.min(counted));
        let mut skip = page.offset;
        for tier in tiers {
            let wanted = page.limit - hits.len();
            if wanted == 0 {
                break;
            }
            let mut tier_sql = Sql {
                values: sql.values.clone(),
            };
            let condition = tier_condition(&mut tier_sql, &rank, &text, tier);
            let tier_where = match (where_clause.is_empty(), condition.is_empty()) {
                (_, true) => where_clause.clone(),
                (true, false) => format!("WHERE {condition}"),
                (false, false) => format!("{where_clause} AND {condition}"),
            };
            let tier_values = tier_sql.values.clone();
            let found = self.tier_page(&mut tier_sql, &tier_where, tier, skip, wanted)?;
            if found.is_empty() && skip > 0 {
                // The whole tier lies before the page: skip past it without ranking it.
                skip -= self.count_up_to(&tier_where, &tier_values, skip)?;
            } else {
                skip = 0;
            }
            hits.extend(found);
        }
        let total = if counted > TOTAL_COUNT_CAP {
            TOTAL_COUNT_CAP
        } else {
            counted
        };
        let total_is_exact = counted <= TOTAL_COUNT_CAP;
        Ok(SearchResults {
            total,
            total_is_exact,
            hits,
        })
    }

    /// Every entry, in gloss order, one page at a time.
    pub fn list(&self, page: Page) -> Result<SearchResults, LexiconError> {
        self.search(&Query::default(), page)
    }

    /// How many entries match, counting no further than one past [`TOTAL_COUNT_CAP`].
    fn count_matching(&self, where_clause: &str, values: &[Value]) -> Result<usize, LexiconError> {
        self.count_up_to(where_clause, values, TOTAL_COUNT_CAP + 1)
    }

    /// How many entries satisfy `where_clause`, stopping at `cap`.
    fn count_up_to(
        &self,
        where_clause: &str,
        values: &[Value],
        cap: usize,
    ) -> Result<usize, LexiconError> {
        let statement_text =
            format!("SELECT count(*) FROM (SELECT 1 FROM entry e {where_clause} LIMIT {cap})");
        self.connection
            .prepare_cached(&statement_text)
            .and_then(|mut statement| {
                statement.query_row(params_from_iter(values.iter()), |row| row.get::<_, i64>(0))
            })
            .map(|n| n as usize)
            .map_err(|error| self.sql_error(error))
    }

    /// Up to `limit` entries of one rank tier, after skipping `offset` of them, in gloss order.
    fn tier_page(
        &self,
        sql: &mut Sql,
        where_clause: &str,
        tier: MatchKind,
        offset: usize,
        limit: usize,
    ) -> Result<Vec<Hit>, LexiconError> {
        let limit = sql.bind(limit as i64);
        let offset = sql.bind(offset as i64);
        let statement_text = format!(
            "SELECT e.id, e.gloss, e.hamnosys, e.status, json_array_length(e.diagnostics), \
             e.error_count, e.version, e.modified \
             FROM entry e {where_clause} ORDER BY e.gloss_fold, e.num LIMIT {limit} OFFSET {offset}"
        );
        let mut statement = self
            .connection
            .prepare_cached(&statement_text)
            .map_err(|error| self.sql_error(error))?;
        statement
            .query_map(params_from_iter(sql.values.iter()), |row| {
                let status: String = row.get(3)?;
                Ok(Hit {
                    entry: EntrySummary {
                        id: EntryId::from_parts_unchecked(row.get(0)?),
                        gloss: row.get(1)?,
                        hamnosys: row.get(2)?,
                        status: status.parse().unwrap_or_default(),
                        diagnostics: row.get::<_, i64>(4)? as usize,
                        errors: row.get::<_, i64>(5)? as usize,
                        version: row.get(6)?,
                        modified: Timestamp(row.get(7)?),
                    },
                    matched: tier,
                })
            })
            .and_then(|rows| rows.collect::<rusqlite::Result<Vec<Hit>>>())
            .map_err(|error| self.sql_error(error))
    }
}

/// The rank tiers a query's matches fall in, best first (see the module documentation).
fn rank_tiers(has_text: bool, notation: &str) -> Vec<MatchKind> {
    use MatchKind::*;
    match (has_text, notation.is_empty()) {
        (true, true) => vec![GlossExact, GlossPrefix, GlossSubstring, Tag, Notes],
        (true, false) => vec![
            GlossExact,
            GlossPrefix,
            GlossSubstring,
            Tag,
            Notes,
            Notation,
        ],
        (false, false) => vec![NotationExact, NotationPrefix, Notation],
        (false, true) => vec![Listed],
    }
}

/// The condition picking the entries of one tier out of all matches: the rank expression, plus
/// for the gloss tiers an equivalent condition the `gloss_fold` index can answer, so that the
/// tier is found by an index lookup rather than by ranking every match.
fn tier_condition(sql: &mut Sql, rank: &str, text: &str, tier: MatchKind) -> String {
    if rank.is_empty() {
        return String::new();
    }
    let mut condition = format!("({rank}) = {}", sql.bind(tier.rank()));
    match tier {
        MatchKind::GlossExact => {
            let needle = sql.bind(text.to_string());
            condition.push_str(&format!(" AND e.gloss_fold = {needle}"));
        }
        MatchKind::GlossPrefix => {
            let needle = sql.bind(text.to_string());
            condition.push_str(&format!(" AND e.gloss_fold >= {needle}"));
            if let Some(after) = prefix_successor(text) {
                let after = sql.bind(after);
                condition.push_str(&format!(" AND e.gloss_fold < {after}"));
            }
        }
        _ => {}
    }
    condition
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

/// Entries whose folded gloss, tags or notes contain the folded `text`.
fn text_match(sql: &mut Sql, text: &str) -> String {
    if text.chars().count() >= TRIGRAM {
        let phrase = sql.bind(fts_phrase("gloss tags notes", text));
        format!("e.num IN (SELECT rowid FROM entry_text WHERE entry_text MATCH {phrase})")
    } else {
        // Too short for the trigram index: glosses and tag prefixes only (a one- or
        // two-letter fragment of running notes text would match nearly everything).
        let needle = sql.bind(text.to_string());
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
        let posting = uses_symbol(sql, first);
        let needle = sql.bind(sequence.to_string());
        format!("({posting} AND instr(e.hamnosys, {needle}) > 0)")
    }
}

/// Entries whose notation uses `symbol`.
fn uses_symbol(sql: &mut Sql, symbol: char) -> String {
    let code = sql.bind(i64::from(u32::from(symbol)));
    format!("e.num IN (SELECT entry FROM entry_symbol WHERE symbol = {code})")
}

/// The rank of a matching row (see the module documentation); empty when every row ranks
/// the same.
fn rank_expression(
    sql: &mut Sql,
    text: &str,
    text_condition: Option<&str>,
    notation: &str,
) -> String {
    if let Some(text_condition) = text_condition {
        let needle = sql.bind(text.to_string());
        let length = sql.bind(text.chars().count() as i64);
        let notation_only = if notation.is_empty() {
            String::new()
        } else {
            format!("WHEN NOT ({text_condition}) THEN 7 ")
        };
        return format!(
            "CASE {notation_only}WHEN e.gloss_fold = {needle} THEN 0 \
             WHEN substr(e.gloss_fold, 1, {length}) = {needle} THEN 1 \
             WHEN instr(e.gloss_fold, {needle}) > 0 THEN 2 \
             WHEN EXISTS (SELECT 1 FROM entry_tag t WHERE t.entry = e.num AND t.tag_fold = {needle}) THEN 3 \
             ELSE 4 END"
        );
    }
    if !notation.is_empty() {
        let sequence = sql.bind(notation.to_string());
        let length = sql.bind(notation.chars().count() as i64);
        return format!(
            "CASE WHEN e.hamnosys = {sequence} THEN 5 \
             WHEN substr(e.hamnosys, 1, {length}) = {sequence} THEN 6 ELSE 7 END"
        );
    }
    String::new()
}
