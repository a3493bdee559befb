//! `squeal creep [FILE]`: one contact, JSON in, JSON (or a table) out.

use crate::{creep, input, stdout};
use anyhow::Result;
use contact_fastsim::Linearisation;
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
    let creep = creep::evaluate(&input::read_text(&args.file)?)?;
    let out = creep.record();
    match args.format {
        Format::Json => stdout::emit_json(&out),
        Format::Table => {
            // The table shows the record's numbers: refused alike when one is not finite.
            stdout::check_finite(&out)?;
            stdout::emit(&table(
                &creep.spec,
                &creep.linearisation,
                creep.normal_force_n,
            ))
        }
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
    fn with_record(check: impl FnOnce(creep::CreepResult<'_>)) {
        let text = include_str!("../../../../fixtures/creep/tread.json");
        let mut c = creep::evaluate(text).unwrap();
        c.input_sha256 = String::new();
        check(c.record());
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
