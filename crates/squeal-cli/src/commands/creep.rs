//! `squeal creep [FILE]`: one contact, JSON in, JSON (or a table) out.

use crate::{input, provenance, stdout};
use anyhow::Result;
use contact_fastsim::Linearisation;
use serde::Serialize;
use squeal_loop::scenario::CreepInput;

/// Arguments of `squeal creep`.
#[derive(clap::Args)]
pub struct Args {
    /// Contact description (JSON); `-` reads standard input.
    #[arg(default_value = "-")]
    file: String,
    /// `json` (default) or `table` (for people).
    #[arg(long, value_enum, default_value_t = Format::Json)]
    format: Format,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum Format {
    Json,
    Table,
}

/// Runs the command.
pub fn run(args: &Args) -> Result<()> {
    let text = input::read_text(&args.file)?;
    let spec = CreepInput::from_json(&text)?;
    let problem = spec.resolve()?;
    let lin =
        problem
            .law
            .linearise(&problem.creepage, problem.normal_force_n, problem.speed_m_s)?;
    let out = result_record(
        &spec,
        &lin,
        &problem.law.coefficients(),
        squeal_loop::sha256_hex(text.as_bytes()),
    );
    match args.format {
        Format::Json => stdout::emit_json(&out),
        Format::Table => {
            // The table shows the record's numbers: refused alike when one is not finite.
            stdout::check_finite(&out)?;
            stdout::emit(&table(&spec, &lin, problem.normal_force_n))
        }
    }
}

/// The result of `squeal creep` (format `squeal-creep-result/1`), typed so that the finite
/// check sees every number before it is written (a `serde_json::Value` would already hold a
/// NaN as `null`).
#[derive(Serialize)]
struct CreepResult<'a> {
    schema: &'static str,
    version: &'static str,
    input_sha256: String,
    name: &'a Option<String>,
    semi_axes_m: [f64; 2],
    approach_m: f64,
    hertz_stiffness_n_per_m: f64,
    peak_pressure_pa: f64,
    creep_coefficients: Coefficients,
    mu_effective: f64,
    traction_bound_n: f64,
    force_on_wheel: ForceOnWheel,
    k_matrix: [[f64; 3]; 3],
    h_vector: [f64; 3],
    units: Units,
    input: &'a CreepInput,
}

/// Kalker's four linear creep coefficients, dimensionless.
#[derive(Serialize)]
struct Coefficients {
    c11: f64,
    c22: f64,
    c23: f64,
    c33: f64,
}

/// The steady tangential force and spin moment on the wheel.
#[derive(Serialize)]
struct ForceOnWheel {
    x_n: f64,
    y_n: f64,
    spin_moment_nm: f64,
}

/// Units of the derivative blocks.
#[derive(Serialize)]
struct Units {
    k_matrix: &'static str,
    h_vector: &'static str,
}

fn result_record<'a>(
    spec: &'a CreepInput,
    lin: &Linearisation,
    c: &contact_fastsim::CreepCoefficients,
    input_sha256: String,
) -> CreepResult<'a> {
    let s = &lin.state;
    CreepResult {
        schema: "squeal-creep-result/1",
        version: provenance::VERSION,
        input_sha256,
        name: &spec.name,
        semi_axes_m: [s.hertz.semi_axis_a_m, s.hertz.semi_axis_b_m],
        approach_m: s.hertz.approach_m,
        hertz_stiffness_n_per_m: s.hertz.stiffness_n_per_m,
        peak_pressure_pa: s.hertz.peak_pressure_pa,
        creep_coefficients: Coefficients {
            c11: c.c11,
            c22: c.c22,
            c23: c.c23,
            c33: c.c33,
        },
        mu_effective: s.mu,
        traction_bound_n: s.mu * s.hertz.normal_force_n,
        force_on_wheel: ForceOnWheel {
            x_n: s.force.x_n,
            y_n: s.force.y_n,
            spin_moment_nm: s.force.spin_moment_nm,
        },
        k_matrix: lin.k,
        h_vector: lin.h,
        units: Units {
            k_matrix: "dF/dV: rows Fx [N], Fy [N], Mz [N m]; columns sliding velocity x [m/s], y [m/s], spin rate [rad/s]",
            h_vector: "dF/dF3 with F3 = -N: Fx, Fy [-], Mz [m]",
        },
        input: spec,
    }
}

fn table(spec: &CreepInput, lin: &Linearisation, n: f64) -> String {
    let s = &lin.state;
    let mut t = String::new();
    let mut line = |k: &str, v: String| t.push_str(&format!("{k:<34}{v}\n"));
    if let Some(name) = &spec.name {
        line("contact", name.clone());
    }
    line("normal load", format!("{:.1} N", n));
    line(
        "semi-axes a x b",
        format!(
            "{:.3} x {:.3} mm",
            s.hertz.semi_axis_a_m * 1e3,
            s.hertz.semi_axis_b_m * 1e3
        ),
    );
    line("approach", format!("{:.2} um", s.hertz.approach_m * 1e6));
    line(
        "Hertz stiffness k_H",
        format!("{:.4e} N/m", s.hertz.stiffness_n_per_m),
    );
    line(
        "peak pressure",
        format!("{:.0} MPa", s.hertz.peak_pressure_pa * 1e-6),
    );
    line("friction coefficient", format!("{:.4}", s.mu));
    line(
        "force on wheel Fx, Fy",
        format!("{:.1} N, {:.1} N", s.force.x_n, s.force.y_n),
    );
    line(
        "spin moment Mz",
        format!("{:.4} N m", s.force.spin_moment_nm),
    );
    line(
        "|F| / (mu N)",
        format!("{:.4}", s.force.x_n.hypot(s.force.y_n) / (s.mu * n)),
    );
    t.push_str("\nK = dF/dV (rows Fx, Fy, Mz; columns Vx, Vy, spin rate)\n");
    for row in &lin.k {
        t.push_str(&format!(
            "  {:>13.5e} {:>13.5e} {:>13.5e}\n",
            row[0], row[1], row[2]
        ));
    }
    t.push_str("H = dF/dF3 (Fx, Fy [-], Mz [m])\n");
    t.push_str(&format!(
        "  {:>13.5e} {:>13.5e} {:>13.5e}\n",
        lin.h[0], lin.h[1], lin.h[2]
    ));
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The record of the tread fixture, as `squeal creep` makes it.
    fn with_record(check: impl FnOnce(CreepResult<'_>)) {
        let text = include_str!("../../../../fixtures/creep/tread.json");
        let spec = CreepInput::from_json(text).unwrap();
        let p = spec.resolve().unwrap();
        let lin = p
            .law
            .linearise(&p.creepage, p.normal_force_n, p.speed_m_s)
            .unwrap();
        check(result_record(
            &spec,
            &lin,
            &p.law.coefficients(),
            String::new(),
        ));
    }

    #[test]
    fn a_finite_record_is_written() {
        with_record(|r| assert!(stdout::check_finite(&r).is_ok()));
    }

    #[test]
    fn a_record_with_a_nan_is_refused_naming_the_field() {
        with_record(|mut r| {
            r.force_on_wheel.y_n = f64::NAN;
            let e = stdout::check_finite(&r).unwrap_err().to_string();
            assert!(
                e.starts_with("standard output: force_on_wheel.y_n: NaN"),
                "{e}"
            );
            // As a `serde_json::Value` the NaN is already `null`: nothing left to refuse.
            let v = serde_json::to_value(&r).unwrap();
            assert!(v["force_on_wheel"]["y_n"].is_null());
            assert!(stdout::check_finite(&v).is_ok());
        });
        with_record(|mut r| {
            r.approach_m = f64::INFINITY;
            let e = stdout::check_finite(&r).unwrap_err().to_string();
            assert!(e.starts_with("standard output: approach_m: inf"), "{e}");
        });
    }
}
