//! What a simulation records: time histories at the contacts, the wheel's velocity at point
//! 0, the power and energy terms, and the modal velocities of the analysis window; CSV
//! writers for them.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::io::Write;
use track_mobility::RailFitReport;
use wheel_modal::Mode;

/// One contact at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct ContactSample {
    /// Normal load N (≥ 0 with the nonlinear law), N.
    pub normal_n: f64,
    /// Force and spin moment on the wheel (F_x, F_y, M_z), N and N m.
    pub tangential: [f64; 3],
    /// Instantaneous creepages (γ_x, γ_y, γ_sp in 1/m).
    pub creepage: [f64; 3],
    /// Dynamic wheel velocity at the contact, contact frame (x, y, z in m/s; spin in rad/s).
    pub wheel_velocity: [f64; 4],
}

/// The state of the simulation at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Sample {
    /// Time, s.
    pub time_s: f64,
    /// The contacts (entries past the number of active contacts are zero).
    pub contacts: [ContactSample; 2],
    /// Dynamic wheel velocity at point 0, wheel frame `ux uy uz rx ry rz` (m/s, rad/s): uy
    /// is the axial, uz the radial velocity at the nominal contact point.
    pub point0_velocity: [f64; 6],
    /// Power put into the vibration by the tangential contact forces,
    /// `(F_t − F_t0)·Δv_t` (W).
    pub friction_power_w: f64,
    /// Power dissipated by the modal damping, `Σ 2ζω q̇²` (W).
    pub damping_power_w: f64,
    /// Power delivered to the rail, `−(F − F0)·v_rail` (W).
    pub rail_power_w: f64,
    /// Wheel vibration energy `Σ ½(q̇² + ω²q²)` (J).
    pub wheel_energy_j: f64,
    /// Energy stored in the Hertz springs relative to the steady state (J).
    pub hertz_energy_j: f64,
}

/// Steady state of one contact.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct SteadyContact {
    /// Scenario index.
    pub index: usize,
    /// Scenario name.
    pub name: String,
    /// N0, N.
    pub normal_force_n: f64,
    /// Steady (F_x, F_y, M_z) on the wheel.
    pub tangential: [f64; 3],
    /// Steady creepages.
    pub creepage: [f64; 3],
    /// Hertz approach at N0, m.
    pub approach_m: f64,
    /// Hertz stiffness 3N0/(2δ0), N/m.
    pub hertz_stiffness_n_per_m: f64,
}

/// Modal velocities over the analysis window (the end of the simulation).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModalWindow {
    /// Time of the first sample, s.
    pub start_time_s: f64,
    /// Sample spacing, s.
    pub time_step_s: f64,
    /// `velocity[m][k]`: q̇ of mode m at sample k, √kg m/s (mass-normalised modal velocity).
    pub velocity: Vec<Vec<f64>>,
}

/// How the implicit contact solve went.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
pub struct SolverStats {
    /// Time steps taken.
    pub steps: usize,
    /// Contact-law evaluations (per contact) in all.
    pub iterations: usize,
    /// Most iterations in one step.
    pub max_iterations: usize,
    /// Times the Newton matrix was rebuilt from the actual contact Jacobian.
    pub jacobian_updates: usize,
    /// Steps with contact k unloaded (N = 0).
    pub steps_without_contact: [usize; 2],
    /// Contact-law evaluations of the steps, summed over the contacts (force alone or with
    /// its Jacobian; the start's force not counted).
    #[serde(default)]
    pub law_evaluations: usize,
    /// Mean contact-law evaluations per step (summed over the contacts).
    #[serde(default)]
    pub law_evaluations_per_step_mean: f64,
    /// Most contact-law evaluations in one step (summed over the contacts).
    #[serde(default)]
    pub law_evaluations_per_step_max: usize,
    /// Steps whose contact solve started from the periodic prediction (the force increment
    /// and Newton matrix of the same phase one lag earlier, in a limit cycle) instead of the
    /// quadratic extrapolation.
    #[serde(default)]
    pub periodic_starts: usize,
}

impl SolverStats {
    /// Counts the contact-law evaluations of one more step (`steps` is counted on commit).
    pub(crate) fn count_law_evaluations(&mut self, evaluations: usize) {
        self.law_evaluations += evaluations;
        self.law_evaluations_per_step_max = self.law_evaluations_per_step_max.max(evaluations);
        self.law_evaluations_per_step_mean = self.law_evaluations as f64 / (self.steps + 1) as f64;
    }
}

/// The result of one simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// Time step, s.
    pub time_step_s: f64,
    /// One sample every this many steps.
    pub record_every: usize,
    /// The active contacts' steady states.
    pub contacts: Vec<SteadyContact>,
    /// Recorded samples, from t = 0.
    pub samples: Vec<Sample>,
    /// The wheel modes (model order), with their point-0 shapes.
    pub modes: Vec<Mode>,
    /// Modal velocities over the analysis window.
    pub modal_window: ModalWindow,
    /// Length of the initial window (the start of the simulation), s.
    pub initial_window_s: f64,
    /// Modal velocities over the initial window.
    pub initial_modal_window: ModalWindow,
    /// Solver statistics.
    pub solver: SolverStats,
    /// The rail model's report (None: rigid rail).
    pub rail: Option<RailFitReport>,
}

impl Simulation {
    /// Sample spacing, s.
    pub fn sample_interval_s(&self) -> f64 {
        self.time_step_s * self.record_every as f64
    }

    /// Writes the time histories as CSV: `time_s`, per contact `name` the columns
    /// `name.normal_n, name.fx_n, name.fy_n, name.mz_nm, name.creep_x, name.creep_y,
    /// name.creep_spin_per_m, name.wheel_vx_m_s, name.wheel_vy_m_s, name.wheel_vz_m_s,
    /// name.wheel_spin_rad_s`, then `point0_ux_m_s … point0_rz_rad_s`, `friction_power_w,
    /// damping_power_w, rail_power_w, wheel_energy_j, hertz_energy_j`.
    pub fn write_time_history_csv(&self, w: &mut impl Write) -> std::io::Result<()> {
        let names: Vec<&str> = self.contacts.iter().map(|c| c.name.as_str()).collect();
        w.write_all(time_history_header(&names).as_bytes())?;
        // In blocks of rows into a reused buffer.
        let mut text = Vec::new();
        for block in self.samples.chunks(1024) {
            text.clear();
            push_time_history_rows(&mut text, block, names.len());
            w.write_all(&text)?;
        }
        Ok(())
    }
}

/// The header line of `time_history.csv` (with its newline) for the active contacts named
/// `contacts` ([`Simulation::write_time_history_csv`] lists the columns).
pub fn time_history_header(contacts: &[&str]) -> String {
    let mut header = vec!["time_s".to_owned()];
    for name in contacts {
        for col in [
            "normal_n",
            "fx_n",
            "fy_n",
            "mz_nm",
            "creep_x",
            "creep_y",
            "creep_spin_per_m",
            "wheel_vx_m_s",
            "wheel_vy_m_s",
            "wheel_vz_m_s",
            "wheel_spin_rad_s",
        ] {
            header.push(format!("{name}.{col}"));
        }
    }
    for col in [
        "point0_ux_m_s",
        "point0_uy_m_s",
        "point0_uz_m_s",
        "point0_rx_rad_s",
        "point0_ry_rad_s",
        "point0_rz_rad_s",
        "friction_power_w",
        "damping_power_w",
        "rail_power_w",
        "wheel_energy_j",
        "hertz_energy_j",
    ] {
        header.push(col.to_owned());
    }
    header.join(",") + "\n"
}

/// Appends the rows of `time_history.csv` for `samples` (of `contacts` active contacts) to
/// `text`, each value as `{:e}` writes it (`float_text`: the same text without
/// `core::fmt`). Rows may be made in chunks as a simulation records them
/// ([`crate::TimeDomain::simulate_observed`]): the text does not depend on the chunks.
pub fn push_time_history_rows(text: &mut Vec<u8>, samples: &[Sample], contacts: usize) {
    for s in samples {
        crate::float_text::push_lower_exp(text, s.time_s);
        let mut push = |v: f64| {
            text.push(b',');
            crate::float_text::push_lower_exp(text, v);
        };
        for c in &s.contacts[..contacts] {
            push(c.normal_n);
            c.tangential.into_iter().for_each(&mut push);
            c.creepage.into_iter().for_each(&mut push);
            c.wheel_velocity.into_iter().for_each(&mut push);
        }
        s.point0_velocity.into_iter().for_each(&mut push);
        [
            s.friction_power_w,
            s.damping_power_w,
            s.rail_power_w,
            s.wheel_energy_j,
            s.hertz_energy_j,
        ]
        .into_iter()
        .for_each(&mut push);
        text.push(b'\n');
    }
}
