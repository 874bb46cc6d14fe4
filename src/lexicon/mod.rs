//! Lexicons: where transcribers keep their signs. One SQLite file per lexicon (WAL mode,
//! versioned schema), entries with full revision history, search as you type (gloss, tags,
//! notes, notation), optimistic concurrency between editors, an autosave slot, and import and
//! export of HamNoSys text and SiGML.
//!
//! Files: `entry` (the data model), `store` (opening safely, reading), `write` (changes with
//! revisions), `history`, `autosave`, `query` + `search` + `tiers`, `fold` (case/accent folding), `gestural` (symbols of gestural signs),
//! `schema` (migrations), `rows` (row mapping), `import`, `export`, `starter` (first run),
//! `error`.

mod autosave;
mod entry;
mod error;
mod export;
mod fold;
mod gestural;
mod history;
pub mod import;
mod query;
mod rows;
mod schema;
mod search;
mod starter;
mod store;
mod tiers;
mod write;

pub use autosave::Autosaved;
pub use entry::{Entry, EntryData, EntryId, Source, Status, StoredDiagnostic, Timestamp};
pub use error::LexiconError;
pub use export::{Selection, document_of, export_files};
pub use fold::fold;
pub use history::{Action, Revision};
pub use query::{NotationCriterion, Query, Role};
pub use schema::LATEST_VERSION;
pub use search::{EntrySummary, Hit, MatchKind, Page, SearchResults, TOTAL_COUNT_CAP};
pub use starter::{FirstRun, STARTER_SIGML, default_lexicon_path, open_or_install_starter};
pub use store::Lexicon;
