//! `squeal wheel-fe SECTION.json --out wheel.json`: the axisymmetric FE model of a wheel
//! cross-section, written as a `squeal-wheel-modal/2` model (version 1 when the
//! nominal contact point is not on the section boundary).

use crate::result_set::{MANIFEST_SCHEMA, ResultSet};
use crate::{fe_wheel, input, plots, progress, provenance, stdout};
use anyhow::{Context, Result};
use std::fmt::Write as _;
use std::path::PathBuf;
use wheel_fe::{Params, Progress, solve_section};

/// Arguments of `squeal wheel-fe`.
#[derive(clap::Args)]
pub struct Args {
    /// Cross-section file (`squeal-wheel-section/1`; `-` reads standard input). Its mesh
    /// may have at most 20 000 elements (`mesh.element_size_mm` is refused before meshing
    /// if finer).
    section: String,
    /// The modal model to write; the figures and `<stem>.manifest.json` go beside it. An
    /// existing file that no earlier run's manifest lists is refused unless --force.
    #[arg(long)]
    out: PathBuf,
    /// Overwrite `--out` even though no earlier run of wheel-fe wrote it.
    #[arg(long)]
    force: bool,
    /// Highest natural frequency kept, Hz (overrides the section file's), in (0, 1e6].
    #[arg(long)]
    max_hz: Option<f64>,
}

/// Runs the command.
pub fn run(args: &Args) -> Result<()> {
    let text = input::read_text(&args.section)?;
    let section = fe_wheel::read(&text, args.max_hz)?;
    let name = args
        .out
        .file_name()
        .and_then(|n| n.to_str())
        .with_context(|| format!("--out {}: not a file name", args.out.display()))?;
    let stem = args
        .out
        .file_stem()
        .and_then(|n| n.to_str())
        .unwrap_or(name);
    let origin = if args.section == "-" {
        "standard input"
    } else {
        &args.section
    };
    let mut set = ResultSet::beside(
        &args.out,
        args.force,
        serde_json::json!({
            "schema": MANIFEST_SCHEMA,
            "section": section.name,
            "section_file": origin,
            "section_sha256": squeal_loop::sha256_hex(text.as_bytes()),
            "version": provenance::VERSION,
        }),
    )?;
    let bar = progress::bar(0, "harmonics");
    let result = solve_section(&section, &Params::default(), &mut |p: &Progress| {
        bar.set_length(p.total as u64);
        bar.set_position(p.done as u64);
    })?;
    bar.finish_and_clear();
    let model = result.wheel_model()?;
    set.write_json(name, &model.to_json_value())?;
    let mut table = format!(
        "{:>9}  {:>3}  {:<16} {:>7}  {:>9}\n",
        "f (Hz)", "n", "family", "circles", "damping"
    );
    for m in result.modes.iter().filter(|m| !m.rigid_body) {
        let _ = writeln!(
            table,
            "{:>9.1}  {:>3}  {:<16} {:>7}  {:>9.2e}",
            m.frequency_hz,
            m.nodal_diameters,
            format!("{:?}", m.family).to_lowercase(),
            m.nodal_circles,
            m.damping_ratio
        );
    }
    // The mesh and the six lowest elastic modes that move in the section's plane (torsional
    // modes move only out of it), next to the model file.
    let in_plane = |m: &wheel_fe::FeMode| {
        let all = m.field.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        let plane = m
            .field
            .iter()
            .fold(0.0f64, |a, u| a.max(u[0].abs()).max(u[2].abs()));
        plane > 1e-3 * all
    };
    let shown: Vec<usize> = (0..result.modes.len())
        .filter(|&i| !result.modes[i].rigid_body && in_plane(&result.modes[i]))
        .take(6)
        .collect();
    let figures = plots::wheel_fe(&mut set, stem, &result, &shown)?;
    set.finish()?;
    stdout::emit(&table)?;
    stdout::note!(
        "{} modes written to {}; {} figure files beside it",
        model.modes().len(),
        args.out.display(),
        figures.len()
    );
    Ok(())
}
