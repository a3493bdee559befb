//! One contact, JSON in, JSON out: the record of `squeal creep` (format
//! `squeal-creep-result/1`), shared with the Python package's `creep`.

use crate::provenance;
use anyhow::Result;
use contact_fastsim::{CreepCoefficients, Linearisation};
use serde::Serialize;
use squeal_loop::scenario::CreepInput;

/// One contact evaluated: the input, its normal load and the linearised contact law.
pub struct Creep {
    /// The input as read.
    pub spec: CreepInput,
    /// The normal load, N.
    pub normal_force_n: f64,
    /// Hertz, the FASTSIM force and the derivatives K and H at the steady state.
    pub linearisation: Linearisation,
    /// Kalker's linear creep coefficients of the contact.
    pub coefficients: CreepCoefficients,
    /// SHA-256 of the input text.
    pub input_sha256: String,
}

/// Reads a `squeal creep` input (JSON text) and evaluates the contact.
pub fn evaluate(text: &str) -> Result<Creep> {
    let spec = CreepInput::from_json(text)?;
    let problem = spec.resolve()?;
    let linearisation =
        problem
            .law
            .linearise(&problem.creepage, problem.normal_force_n, problem.speed_m_s)?;
    Ok(Creep {
        normal_force_n: problem.normal_force_n,
        coefficients: problem.law.coefficients(),
        linearisation,
        input_sha256: squeal_loop::sha256_hex(text.as_bytes()),
        spec,
    })
}

/// The result of `squeal creep` (format `squeal-creep-result/1`), typed so that the finite
/// check sees every number before it is written (a `serde_json::Value` would already hold a
/// NaN as `null`).
#[derive(Serialize)]
pub struct CreepResult<'a> {
    /// `squeal-creep-result/1`.
    pub schema: &'static str,
    /// The program version.
    pub version: &'static str,
    /// SHA-256 of the input text.
    pub input_sha256: String,
    /// The contact's name, if given.
    pub name: &'a Option<String>,
    /// Hertz semi-axes a (rolling direction) and b, m.
    pub semi_axes_m: [f64; 2],
    /// Normal approach, m.
    pub approach_m: f64,
    /// Normal contact stiffness, N/m.
    pub hertz_stiffness_n_per_m: f64,
    /// Peak Hertz pressure, Pa.
    pub peak_pressure_pa: f64,
    /// Kalker's creep coefficients.
    pub creep_coefficients: Coefficients,
    /// The friction coefficient at the steady sliding speed.
    pub mu_effective: f64,
    /// mu N, N.
    pub traction_bound_n: f64,
    /// The steady tangential force and spin moment on the wheel.
    pub force_on_wheel: ForceOnWheel,
    /// dF/dV (rows Fx, Fy, Mz; columns sliding velocity x, y, spin rate).
    pub k_matrix: [[f64; 3]; 3],
    /// dF/dF3 (Fx, Fy, Mz).
    pub h_vector: [f64; 3],
    /// Units of the derivative blocks.
    pub units: Units,
    /// The input as read.
    pub input: &'a CreepInput,
}

/// Kalker's four linear creep coefficients, dimensionless.
#[derive(Serialize)]
pub struct Coefficients {
    /// Longitudinal.
    pub c11: f64,
    /// Lateral.
    pub c22: f64,
    /// Lateral-spin coupling.
    pub c23: f64,
    /// Spin.
    pub c33: f64,
}

/// The steady tangential force and spin moment on the wheel.
#[derive(Serialize)]
pub struct ForceOnWheel {
    /// Longitudinal force, N.
    pub x_n: f64,
    /// Lateral force, N.
    pub y_n: f64,
    /// Spin moment, N m.
    pub spin_moment_nm: f64,
}

/// Units of the derivative blocks.
#[derive(Serialize)]
pub struct Units {
    /// Of `k_matrix`.
    pub k_matrix: &'static str,
    /// Of `h_vector`.
    pub h_vector: &'static str,
}

impl Creep {
    /// The record `squeal creep` prints.
    pub fn record(&self) -> CreepResult<'_> {
        let s = &self.linearisation.state;
        let c = &self.coefficients;
        CreepResult {
            schema: "squeal-creep-result/1",
            version: provenance::VERSION,
            input_sha256: self.input_sha256.clone(),
            name: &self.spec.name,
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
            k_matrix: self.linearisation.k,
            h_vector: self.linearisation.h,
            units: Units {
                k_matrix: "dF/dV: rows Fx [N], Fy [N], Mz [N m]; columns sliding velocity x [m/s], y [m/s], spin rate [rad/s]",
                h_vector: "dF/dF3 with F3 = -N: Fx, Fy [-], Mz [m]",
            },
            input: &self.spec,
        }
    }
}
