//! `squeal schema`: the JSON Schema of the scenario format (or of `squeal creep`'s input).

use anyhow::Result;
use squeal_loop::scenario::{creep_schema, scenario_schema};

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
        Which::Scenario => scenario_schema(),
        Which::Creep => creep_schema(),
    };
    println!("{}", serde_json::to_string_pretty(&schema)?);
    Ok(())
}
