//! The record phase: what a simulation keeps of its steps.

use super::{INITIAL_WINDOW_S, Stepper};
use crate::dense::{ND, dot};
use crate::simulation::{ModalWindow, Sample, Simulation};
use crate::time_domain::SimulationParams;
use squeal_loop::CaseModel;
use track_mobility::RailFitReport;

/// What a simulation keeps of its steps: samples every `record_every` steps, the modal
/// velocities of the analysis window at the end and of the initial window at the start.
pub(crate) struct Recorder {
    record_every: usize,
    window_start: usize,
    initial_steps: usize,
    samples: Vec<Sample>,
    modal: ModalWindow,
    initial: ModalWindow,
}

impl Recorder {
    /// For `steps` steps of length h.
    pub fn new(params: &SimulationParams, h: f64, steps: usize, modes: usize) -> Self {
        let window = params
            .analysis_window_s
            .unwrap_or((0.1f64).min(params.duration_s / 4.0));
        let window_start = steps.saturating_sub((window / h).round() as usize);
        let initial_steps = ((INITIAL_WINDOW_S.min(params.duration_s) / h).round() as usize).max(1);
        Self {
            record_every: params.record_every,
            window_start,
            initial_steps,
            samples: Vec::with_capacity(steps / params.record_every + 1),
            modal: ModalWindow {
                start_time_s: window_start as f64 * h,
                time_step_s: h,
                velocity: vec![Vec::with_capacity(steps - window_start + 1); modes],
            },
            initial: ModalWindow {
                start_time_s: 0.0,
                time_step_s: h,
                velocity: vec![Vec::new(); modes],
            },
        }
    }

    /// Record: after step n (0: the start) at time t, the modal velocities of the two
    /// windows and, every `record_every` steps, a sample: contact forces and creepages,
    /// wheel velocities at the contacts and at point 0, and the power and energy terms of
    /// the balance (friction, modal damping, rail, wheel and Hertz energies).
    pub fn record(&mut self, n: usize, t: f64, s: &Stepper) {
        if n >= self.window_start {
            for (m, v) in s.modes.iter().zip(self.modal.velocity.iter_mut()) {
                v.push(m.x[1]);
            }
        }
        if n < self.initial_steps {
            for (m, v) in s.modes.iter().zip(self.initial.velocity.iter_mut()) {
                v.push(m.x[1]);
            }
        }
        if n.is_multiple_of(self.record_every) {
            self.samples.push(sample(t, s));
        }
    }

    /// The simulation of `case` recorded from `stepper`, with the rail model's report.
    pub fn into_simulation(
        self,
        stepper: &Stepper,
        case: &CaseModel,
        rail: Option<RailFitReport>,
    ) -> Simulation {
        let h = stepper.h;
        Simulation {
            time_step_s: h,
            record_every: self.record_every,
            contacts: stepper.steady_contacts(case),
            samples: self.samples,
            modes: case.wheel_model().modes().to_vec(),
            modal_window: self.modal,
            initial_window_s: self.initial_steps as f64 * h,
            initial_modal_window: self.initial,
            solver: stepper.stats,
            rail,
        }
    }
}

/// The sample of the stepper's committed state at time t.
fn sample(t: f64, st: &Stepper) -> Sample {
    let nd = st.nd;
    let mut du = [0.0; ND];
    let mut dv = [0.0; ND];
    let mut vw = [0.0; ND];
    for m in &st.modes {
        for i in 0..nd {
            du[i] += m.psi[i] * m.x[0];
            vw[i] += m.psi[i] * m.x[1];
        }
    }
    for i in 0..nd {
        dv[i] = vw[i] - dot(&st.sel[i], &st.vr);
        du[i] -= dot(&st.sel[i], &st.ur);
    }
    let mut s = Sample {
        time_s: t,
        contacts: st.details,
        ..Sample::default()
    };
    for (k, c) in st.contacts.iter().enumerate() {
        s.contacts[k].wheel_velocity = [vw[4 * k], vw[4 * k + 1], vw[4 * k + 2], vw[4 * k + 3]];
        for i in [0usize, 1, 3] {
            s.friction_power_w += st.f[4 * k + i] * dv[4 * k + i];
        }
        s.hertz_energy_j += c.hertz_energy(du[4 * k + 2]);
    }
    for m in &st.modes {
        let (q, qd) = (m.x[0], m.x[1]);
        s.damping_power_w += 2.0 * m.zeta * m.omega * qd * qd;
        s.wheel_energy_j += 0.5 * (qd * qd + m.omega * m.omega * q * q);
        for d in 0..6 {
            s.point0_velocity[d] += m.phi0[d] * qd;
        }
    }
    s.rail_power_w = dot(&st.r, &st.vr);
    s
}
