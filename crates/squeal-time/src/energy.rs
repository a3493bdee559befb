//! The energy balance of the vibration over an interval.
//!
//! From the equations of motion (see [`crate::TimeDomain`]),
//! `d/dt (E_wheel + V_Hertz) = P_friction − P_damping − P_rail`, with
//! `E_wheel = Σ ½(q̇² + ω²q²)`, `V_Hertz = Σ ∫(N − N₀)dδ`, `P_friction = (F_t − F_t0)·Δv_t`,
//! `P_damping = Σ 2ζωq̇²` and `P_rail = −(F − F₀)·v_rail` (the normal force does no net work
//! beyond the Hertz potential). Over a limit-cycle period the stored energies return to
//! their values and the power fed in by friction equals the power dissipated by the modal
//! damping and carried into the rail. The integrals are trapezoidal sums over the recorded
//! samples (error O(Δt²) of the integrand's curvature).

use crate::simulation::Simulation;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Energies over `[start_s, end_s]`, J.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct EnergyBalance {
    /// Start, s.
    pub start_s: f64,
    /// End, s.
    pub end_s: f64,
    /// Work of the dynamic tangential forces on the sliding motion, J.
    pub friction_j: f64,
    /// Energy dissipated by the modal damping, J.
    pub damping_j: f64,
    /// Energy delivered to the rail, J.
    pub rail_j: f64,
    /// Change of the wheel's vibration energy, J.
    pub wheel_change_j: f64,
    /// Change of the Hertz springs' energy, J.
    pub hertz_change_j: f64,
    /// `friction − damping − rail − changes`, J.
    pub residual_j: f64,
}

impl EnergyBalance {
    /// The residual relative to the friction work.
    pub fn relative_residual(&self) -> f64 {
        self.residual_j / self.friction_j.abs().max(f64::MIN_POSITIVE)
    }
}

impl Simulation {
    /// The energy balance between the samples nearest `t0` and `t1`.
    pub fn energy_balance(&self, t0: f64, t1: f64) -> EnergyBalance {
        let dt = self.sample_interval_s();
        let i0 = ((t0 / dt).round() as usize).min(self.samples.len() - 1);
        let i1 = ((t1 / dt).round() as usize).clamp(i0, self.samples.len() - 1);
        let s = &self.samples[i0..=i1];
        let integral = |f: &dyn Fn(&crate::Sample) -> f64| -> f64 {
            s.windows(2).map(|w| 0.5 * dt * (f(&w[0]) + f(&w[1]))).sum()
        };
        let friction_j = integral(&|x| x.friction_power_w);
        let damping_j = integral(&|x| x.damping_power_w);
        let rail_j = integral(&|x| x.rail_power_w);
        let (a, b) = (&s[0], &s[s.len() - 1]);
        let wheel_change_j = b.wheel_energy_j - a.wheel_energy_j;
        let hertz_change_j = b.hertz_energy_j - a.hertz_energy_j;
        EnergyBalance {
            start_s: a.time_s,
            end_s: b.time_s,
            friction_j,
            damping_j,
            rail_j,
            wheel_change_j,
            hertz_change_j,
            residual_j: friction_j - damping_j - rail_j - wheel_change_j - hertz_change_j,
        }
    }
}
