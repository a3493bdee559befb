//! What every result file records: program version and a hash of the input (the typed
//! record is [`squeal_loop::Provenance`], filled in by `scenario_source::Source::provenance`).

/// The program version (from the workspace manifest).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

pub use squeal_loop::sha256_hex;
