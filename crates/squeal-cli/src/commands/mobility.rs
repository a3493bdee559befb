//! `squeal mobility [SCENARIO] --out DIR`: wheel, rail, contact and total mobilities of the
//! nominal case (every distribution at its mean) against frequency.

use crate::{mobility, plots, progress, scenario_source, stdout};
use anyhow::Result;
use num_complex::Complex64 as C;
use serde::Serialize;
use squeal_frames::POINT_DOF_NAMES;
use squeal_loop::{Provenance, Study};
use std::fmt::Write as _;

/// Arguments of `squeal mobility`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    input: scenario_source::Input,
    /// Frequencies on the logarithmic grid over the scenario's range (each wheel mode's
    /// half-power band is added on top), 2 to 100 000.
    #[arg(long, default_value_t = 400)]
    points: i64,
}

/// Runs the command.
pub fn run(args: &Args) -> Result<()> {
    let (source, mut set) = args.input.open(None, None)?;
    let scenario = &source.scenario;
    let points = crate::flags::whole("--points", args.points, &mobility::POINTS)?;
    let study = Study::new(scenario)?;
    let band = scenario.file.frequency_hz;
    let grid = squeal_loop::frequency_grid(band.min, band.max, points, scenario.wheel.modes());
    let bar = progress::bar(grid.len() as u64, "frequencies");
    let m = mobility::nominal(scenario, &study, &grid, &|| bar.inc(1))?;
    bar.finish_and_clear();
    let names = &m.dofs;
    let dofs = names.len();
    let zero = [[C::new(0.0, 0.0); 6]; 6];
    let mut text = String::from("frequency_hz,part,row,col,re,im\n");
    for (k, &f) in grid.iter().enumerate() {
        for (part, y) in [
            ("wheel", &m.wheel[k]),
            ("rail", &m.rail[k]),
            ("contact", &m.contact[k]),
            ("total", &m.total[k]),
        ] {
            for i in 0..dofs {
                for j in 0..dofs {
                    let _ = writeln!(
                        text,
                        "{f},{part},{},{},{},{}",
                        names[i], names[j], y[i][j].re, y[i][j].im
                    );
                }
            }
        }
        let rr = m.rail_ref.as_ref().map_or(&zero, |r| &r[k]);
        for (part, y) in [("wheel_ref", &m.wheel_ref[k]), ("rail_ref", rr)] {
            for i in 0..6 {
                for j in 0..6 {
                    let _ = writeln!(
                        text,
                        "{f},{part},{},{},{},{}",
                        POINT_DOF_NAMES[i], POINT_DOF_NAMES[j], y[i][j].re, y[i][j].im
                    );
                }
            }
        }
    }
    set.write_csv("mobility.csv", &text)?;
    // Provenance beside the CSV (a comment line would break CSV readers).
    let meta = MobilityRecord {
        provenance: source.provenance("squeal-mobility/1"),
        case: "nominal (every distribution at its mean)",
        file: "mobility.csv",
        columns: "frequency_hz,part,row,col,re,im",
        parts: Parts {
            wheel: "wheel mobility at the contacts, contact frames",
            rail: "rail mobility at the contacts, contact frames",
            contact: "Hertz springs i w / k_H on the normal DOFs",
            total: "wheel + rail + contact (Eq. 3.1)",
            wheel_ref: "wheel at point 0, wheel frame",
            rail_ref: "rail at its reference point, same axes",
        },
        units: "m/(N s) between forces and velocities, 1/(N s) between a force and a rotation rate or a moment and a velocity, rad/(N m s) between moments and rotation rates",
        dofs: names,
        frequencies: grid.len(),
    };
    set.write_json("mobility.json", &meta)?;
    plots::mobility(
        &mut set,
        &grid,
        names,
        &m.wheel,
        &m.rail,
        m.rail_ref.as_deref(),
    )?;
    set.finish()?;
    stdout::note!(
        "{} frequencies, {dofs} contact DOFs; written {} and figures",
        grid.len(),
        args.input.out.join("mobility.csv").display()
    );
    Ok(())
}

/// `mobility.json` (format `squeal-mobility/1`): what `mobility.csv` holds, with the run's
/// provenance.
#[derive(Serialize)]
struct MobilityRecord<'a> {
    #[serde(flatten)]
    provenance: Provenance,
    case: &'static str,
    file: &'static str,
    columns: &'static str,
    parts: Parts,
    units: &'static str,
    dofs: &'a [&'a str],
    frequencies: usize,
}

/// What each `part` of `mobility.csv` is.
#[derive(Serialize)]
struct Parts {
    wheel: &'static str,
    rail: &'static str,
    contact: &'static str,
    total: &'static str,
    wheel_ref: &'static str,
    rail_ref: &'static str,
}
