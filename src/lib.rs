//! signloom: a desktop editor for sign-language transcribers.
//!
//! The library is one pipeline of pure functions between plain values (see
//! `docs/architecture.md`): HamNoSys text → [`notation`] AST → [`phonology`] sign model →
//! [`synth`] animation on an [`avatar`], with [`sigml`] as the exchange format,
//! [`lexicon`] as the store, and [`render`], [`export`] and [`metrics`] as consumers.
//! The editor ([`app`]) re-runs the pipeline on every edit.

pub mod app;
pub mod avatar;
pub mod export;
pub mod lexicon;
pub mod metrics;
pub mod notation;
pub mod numeric;
pub mod phonology;
pub mod render;
pub mod sigml;
pub mod synth;
