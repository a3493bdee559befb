//! `squeal wheel-fe SECTION.json --out wheel.json`: the axisymmetric FE model of a wheel
//! cross-section, written as a `squeal-wheel-modal/2` model (version 1 when the
//! nominal contact point is not on the section boundary).

use crate::{input, plots, progress};
use anyhow::{Context, Result};
use std::path::PathBuf;
use wheel_fe::{Params, Progress, Section, solve_section};

/// Arguments of `squeal wheel-fe`.
#[derive(clap::Args)]
pub struct Args {
    /// Cross-section file (`squeal-wheel-section/1`; `-` reads standard input).
    section: String,
    /// The modal model to write.
    #[arg(long)]
    out: PathBuf,
    /// Highest natural frequency kept, Hz (overrides the section file's).
    #[arg(long)]
    max_hz: Option<f64>,
}

/// Runs the command.
pub fn run(args: &Args) -> Result<()> {
    let text = input::read_text(&args.section)?;
    let mut section = Section::from_json_str(&text)?;
    if let Some(f) = args.max_hz {
        if !(f.is_finite() && f > 0.0 && f <= 1e6) {
            anyhow::bail!("--max-hz: {f} is outside the allowed range (0, 1e6] Hz");
        }
        section.max_hz = f;
    }
    let bar = progress::bar(0, "harmonics");
    let result = solve_section(&section, &Params::default(), &mut |p: &Progress| {
        bar.set_length(p.total as u64);
        bar.set_position(p.done as u64);
    })?;
    bar.finish_and_clear();
    let model = result.wheel_model()?;
    if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    model
        .write_to_path(&args.out)
        .with_context(|| format!("writing {}", args.out.display()))?;
    println!(
        "{:>9}  {:>3}  {:<16} {:>7}  {:>9}",
        "f (Hz)", "n", "family", "circles", "damping"
    );
    for m in result.modes.iter().filter(|m| !m.rigid_body) {
        println!(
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
    let figures = plots::wheel_fe(&args.out, &result, &shown)?;
    eprintln!(
        "{} modes written to {}; {} figure files beside it",
        model.modes().len(),
        args.out.display(),
        figures.len()
    );
    Ok(())
}
