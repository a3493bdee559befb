//! The program version that every result file records (the rest of the record is
//! [`squeal_loop::Provenance`], filled in by `scenario_source::Source::provenance`).

/// The program version (from the workspace manifest).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
