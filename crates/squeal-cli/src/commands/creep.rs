//! `squeal creep [FILE]`: one contact, JSON in, JSON (or a table) out.

use crate::{finite, input, provenance, stdout};
use anyhow::Result;
use contact_fastsim::Linearisation;
use serde_json::json;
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
    let out = result_json(
        &spec,
        &lin,
        &problem.law.coefficients(),
        squeal_loop::sha256_hex(text.as_bytes()),
    );
    match args.format {
        Format::Json => {
            finite::check_json(&out).map_err(anyhow::Error::msg)?;
            stdout::emit(&(serde_json::to_string_pretty(&out)? + "\n"))
        }
        Format::Table => stdout::emit(&table(&spec, &lin, problem.normal_force_n)),
    }
}

fn result_json(
    spec: &CreepInput,
    lin: &Linearisation,
    c: &contact_fastsim::CreepCoefficients,
    input_sha256: String,
) -> serde_json::Value {
    let s = &lin.state;
    json!({
        "schema": "squeal-creep-result/1",
        "version": provenance::VERSION,
        "input_sha256": input_sha256,
        "name": spec.name,
        "semi_axes_m": [s.hertz.semi_axis_a_m, s.hertz.semi_axis_b_m],
        "approach_m": s.hertz.approach_m,
        "hertz_stiffness_n_per_m": s.hertz.stiffness_n_per_m,
        "peak_pressure_pa": s.hertz.peak_pressure_pa,
        "creep_coefficients": { "c11": c.c11, "c22": c.c22, "c23": c.c23, "c33": c.c33 },
        "mu_effective": s.mu,
        "traction_bound_n": s.mu * s.hertz.normal_force_n,
        "force_on_wheel": { "x_n": s.force.x_n, "y_n": s.force.y_n, "spin_moment_nm": s.force.spin_moment_nm },
        "k_matrix": lin.k,
        "h_vector": lin.h,
        "units": {
            "k_matrix": "dF/dV: rows Fx [N], Fy [N], Mz [N m]; columns sliding velocity x [m/s], y [m/s], spin rate [rad/s]",
            "h_vector": "dF/dF3 with F3 = -N: Fx, Fy [-], Mz [m]",
        },
        "input": spec,
    })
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
