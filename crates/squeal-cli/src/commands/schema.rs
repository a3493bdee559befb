//! `squeal schema`: the JSON Schema of the scenario format (or of `squeal creep`'s input).

use crate::stdout;
use anyhow::Result;
use squeal_loop::scenario::{CreepInput, ScenarioFile};

/// Arguments of `squeal schema`.
#[derive(clap::Args)]
pub struct Args {
    /// Which format: `scenario` (default) or `creep`.
    #[arg(default_value = "scenario")]
    format: Which,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum Which {
    Scenario,
    Creep,
}

/// Prints the schema.
pub fn run(args: &Args) -> Result<()> {
    let schema = match args.format {
        Which::Scenario => schemars::schema_for!(ScenarioFile),
        Which::Creep => schemars::schema_for!(CreepInput),
    };
    stdout::emit(&(serde_json::to_string_pretty(&schema)? + "\n"))
}
