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
//! tier at a time, each with its own `LIMIT`/`OFFSET` in gloss order, and each read through
//! its own driver (`tiers`): the exact and prefix tiers by a `gloss_fold` range, the tag tier
//! and a filtered listing by their postings, which are keyed in gloss order, so a page of 50
//! never ranks or sorts every match of a broad search. Tiers are counted one by one until
//! [`TOTAL_COUNT_CAP`]; a page skips the tiers it knows are empty or wholly before it.

use super::entry::{EntryId, Status, Timestamp};
use super::error::LexiconError;
use super::query::Query;
use super::store::Lexicon;
use super::tiers::{Plan, TierSql};
use rusqlite::params_from_iter;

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

/// Why an entry was found, best first.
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

/// How far the postings of a filter symbol are counted to choose the one that drives a
/// listing: a tenth of a 100,000-entry lexicon, where counting costs a fraction of a
/// millisecond; symbols used more often than this drive equally badly.
const DRIVER_COUNT_CAP: usize = 10_000;

impl Lexicon {
    /// One page of the entries matching `query`, best first.
    pub fn search(&self, query: &Query, page: Page) -> Result<SearchResults, LexiconError> {
        let rarest = self.rarest_symbol(&Plan::filter_symbols(query))?;
        let plan = Plan::new(query, rarest);
        let tiers: Vec<TierSql> = plan
            .tiers()
            .into_iter()
            .map(|kind| plan.tier(kind))
            .collect();
        // Count tier by tier up to the cap; `known[i]` is tier i's exact size when it was
        // counted below what was left of the cap.
        let mut left = TOTAL_COUNT_CAP + 1;
        let mut counted = 0;
        let mut known: Vec<Option<usize>> = Vec::with_capacity(tiers.len());
        for tier in &tiers {
            if left == 0 {
                known.push(None);
                continue;
            }
            let n = self.count_up_to(tier, left)?;
            known.push((n < left).then_some(n));
            counted += n;
            left -= n;
        }
        let mut hits = Vec::with_capacity(page.limit.min(counted));
        let mut skip = page.offset;
        for (tier, size) in tiers.iter().zip(known) {
            let wanted = page.limit - hits.len();
            if wanted == 0 {
                break;
            }
            if let Some(size) = size
                && skip >= size
            {
                skip -= size;
                continue;
            }
            let found = self.tier_page(tier, skip, wanted)?;
            if found.is_empty() && skip > 0 {
                // The whole tier lies before the page: skip past it.
                skip -= self.count_up_to(tier, skip)?;
            } else {
                skip = 0;
            }
            hits.extend(found);
        }
        Ok(SearchResults {
            total: counted.min(TOTAL_COUNT_CAP),
            total_is_exact: counted <= TOTAL_COUNT_CAP,
            hits,
        })
    }

    /// Every entry, in gloss order, one page at a time.
    pub fn list(&self, page: Page) -> Result<SearchResults, LexiconError> {
        self.search(&Query::default(), page)
    }

    /// Of the filter symbols, the one fewest entries use (counted up to [`DRIVER_COUNT_CAP`]).
    fn rarest_symbol(&self, symbols: &[char]) -> Result<Option<char>, LexiconError> {
        let mut rarest: Option<(usize, char)> = None;
        for &symbol in symbols {
            let n = self
                .connection
                .prepare_cached(
                    "SELECT count(*) FROM (SELECT 1 FROM entry_symbol WHERE symbol = ?1 LIMIT ?2)",
                )
                .and_then(|mut statement| {
                    statement.query_row(
                        (i64::from(u32::from(symbol)), DRIVER_COUNT_CAP as i64),
                        |row| row.get::<_, i64>(0),
                    )
                })
                .map_err(|error| self.sql_error(error))? as usize;
            if rarest.is_none_or(|(fewest, _)| n < fewest) {
                rarest = Some((n, symbol));
            }
        }
        Ok(rarest.map(|(_, symbol)| symbol))
    }

    /// How many entries the tier holds, stopping at `cap`.
    fn count_up_to(&self, tier: &TierSql, cap: usize) -> Result<usize, LexiconError> {
        let statement_text = format!(
            "SELECT count(*) FROM (SELECT 1 FROM {} WHERE {} LIMIT {cap})",
            tier.from, tier.condition
        );
        self.connection
            .prepare_cached(&statement_text)
            .and_then(|mut statement| {
                statement.query_row(params_from_iter(tier.sql.values.iter()), |row| {
                    row.get::<_, i64>(0)
                })
            })
            .map(|n| n as usize)
            .map_err(|error| self.sql_error(error))
    }

    /// Up to `limit` entries of one rank tier, after skipping `offset` of them, in gloss order.
    fn tier_page(
        &self,
        tier: &TierSql,
        offset: usize,
        limit: usize,
    ) -> Result<Vec<Hit>, LexiconError> {
        let mut sql = tier.sql.clone();
        let limit = sql.bind(limit as i64);
        let offset = sql.bind(offset as i64);
        let statement_text = format!(
            "SELECT e.id, e.gloss, e.hamnosys, e.status, json_array_length(e.diagnostics), \
             e.error_count, e.version, e.modified \
             FROM {} WHERE {} ORDER BY {} LIMIT {limit} OFFSET {offset}",
            tier.from, tier.condition, tier.order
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
                    matched: tier.kind,
                })
            })
            .and_then(|rows| rows.collect::<rusqlite::Result<Vec<Hit>>>())
            .map_err(|error| self.sql_error(error))
    }
}
