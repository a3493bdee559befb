//! The record phase: what a simulation keeps of its steps.

use super::{INITIAL_WINDOW_S, Stepper};
use crate::dense::{ND, dot};
use crate::simulation::{ModalWindow, Sample, Simulation};
use crate::time_domain::SimulationParams;
use rayon::prelude::*;
use squeal_loop::CaseModel;
use std::sync::Arc;
use track_mobility::RailFitReport;

/// What a simulation keeps of its steps: samples every `record_every` steps, the modal
/// velocities of the analysis window at the end and of the initial window at the start.
pub(crate) struct Recorder {
    record_every: usize,
    window_start: usize,
    initial_steps: usize,
    samples: Vec<Sample>,
    modes: usize,
    /// The two windows' modal velocities step by step (`rows[k · modes + m]`): one
    /// contiguous append per step instead of one per mode into `modes` vectors; turned
    /// mode by mode at the end ([`by_mode`]).
    modal_rows: Vec<f64>,
    initial_rows: Vec<f64>,
    /// The initial window turned mode by mode once its last step is recorded: handed to an
    /// observer (shared, not copied) and put into the simulation without turning it again.
    initial_window: Option<Arc<ModalWindow>>,
    h: f64,
    modal_start_s: f64,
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
            modes,
            modal_rows: Vec::with_capacity((steps - window_start + 1) * modes),
            initial_rows: Vec::with_capacity(initial_steps * modes),
            initial_window: None,
            h,
            modal_start_s: window_start as f64 * h,
        }
    }

    /// Record: after step n (0: the start) at time t, the modal velocities of the two
    /// windows and, every `record_every` steps, a sample: contact forces and creepages,
    /// wheel velocities at the contacts and at point 0, and the power and energy terms of
    /// the balance (friction, modal damping, rail, wheel and Hertz energies).
    pub fn record(&mut self, n: usize, t: f64, s: &Stepper) {
        if n >= self.window_start {
            self.modal_rows.extend_from_slice(s.modes.velocities());
        }
        if n < self.initial_steps {
            self.initial_rows.extend_from_slice(s.modes.velocities());
            if n + 1 == self.initial_steps {
                let window = self.window(0.0, &self.initial_rows);
                self.initial_window = Some(Arc::new(window));
                self.initial_rows = Vec::new();
            }
        }
        if n.is_multiple_of(self.record_every) {
            self.samples.push(sample(t, s));
        }
    }

    /// The samples recorded so far (for an observer of the run, `TimeDomain::simulate_observed`).
    pub fn samples(&self) -> &[Sample] {
        &self.samples
    }

    /// The initial window's modal velocities once all its steps are recorded (None before).
    pub fn initial_window(&self) -> Option<&Arc<ModalWindow>> {
        self.initial_window.as_ref()
    }

    /// The modal velocities of step-major `rows` as a window from `start_time_s`.
    fn window(&self, start_time_s: f64, rows: &[f64]) -> ModalWindow {
        ModalWindow {
            start_time_s,
            time_step_s: self.h,
            velocity: by_mode(rows, self.modes),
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
        let modal_window = self.window(self.modal_start_s, &self.modal_rows);
        // Recorded whole by the last step (its steps are at most the run's): the observer's
        // copy, if it has let it go, else a copy of it.
        let initial_modal_window = match self.initial_window {
            Some(w) => Arc::unwrap_or_clone(w),
            None => self.window(0.0, &self.initial_rows),
        };
        Simulation {
            time_step_s: h,
            record_every: self.record_every,
            contacts: stepper.steady_contacts(case),
            samples: self.samples,
            modes: case.wheel_model().modes().to_vec(),
            modal_window,
            initial_window_s: self.initial_steps as f64 * h,
            initial_modal_window,
            solver: stepper.stats,
            rail,
        }
    }
}

/// Step-major rows of `modes` values each, mode by mode: `out[m][k] = rows[k · modes + m]`;
/// in blocks of 64 rows, so that each block's cache lines are read for every mode from cache,
/// and the modes in one contiguous group per thread, each thread reading its part of every
/// row (a copy: the same values on any number of threads). Each mode's vector is allocated
/// at its length (`vec![Vec::with_capacity(n); m]` would clone an empty vector, without the
/// capacity, and grow every one of them by reallocation).
fn by_mode(rows: &[f64], modes: usize) -> Vec<Vec<f64>> {
    let steps = rows.len() / modes.max(1);
    let mut out: Vec<Vec<f64>> = (0..modes).map(|_| Vec::with_capacity(steps)).collect();
    let group = modes.div_ceil(rayon::current_num_threads()).max(1);
    out.par_chunks_mut(group)
        .enumerate()
        .for_each(|(g, vectors)| {
            for block in rows.chunks(64 * modes) {
                for (i, v) in vectors.iter_mut().enumerate() {
                    v.extend(block[g * group + i..].iter().step_by(modes));
                }
            }
        });
    out
}

/// The sample of the stepper's committed state at time t.
fn sample(t: f64, st: &Stepper) -> Sample {
    let nd = st.nd;
    let c = &st.committed;
    let vw = c.vw;
    let mut du = [0.0; ND];
    let mut dv = [0.0; ND];
    for i in 0..nd {
        dv[i] = vw[i] - dot(&st.sel[i], &st.vr);
        du[i] = c.uw[i] - dot(&st.sel[i], &st.ur);
    }
    let mut s = Sample {
        time_s: t,
        contacts: st.details,
        point0_velocity: c.point0,
        damping_power_w: c.damping_power,
        wheel_energy_j: c.wheel_energy,
        ..Sample::default()
    };
    for (k, c) in st.contacts.iter().enumerate() {
        s.contacts[k].wheel_velocity = [vw[4 * k], vw[4 * k + 1], vw[4 * k + 2], vw[4 * k + 3]];
        for i in [0usize, 1, 3] {
            s.friction_power_w += st.f[4 * k + i] * dv[4 * k + i];
        }
        s.hertz_energy_j += c.hertz_energy(du[4 * k + 2]);
    }
    s.rail_power_w = dot(&st.r, &st.vr);
    s
}

#[cfg(test)]
mod tests {
    use super::by_mode;

    #[test]
    fn by_mode_turns_step_major_rows_mode_by_mode() {
        // 7 modes over 150 steps (more than two blocks of 64, the last one partial), in
        // pools of 1 and 3 threads (one group of 7 modes; groups of 3, 3 and 1): value
        // 1000 k + m at step k, mode m; and no modes at all.
        let (modes, steps) = (7, 150);
        let rows: Vec<f64> = (0..steps)
            .flat_map(|k| (0..modes).map(move |m| (1000 * k + m) as f64))
            .collect();
        for threads in [1, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let out = pool.install(|| by_mode(&rows, modes));
            assert_eq!(out.len(), modes);
            for (m, v) in out.iter().enumerate() {
                let want: Vec<f64> = (0..steps).map(|k| (1000 * k + m) as f64).collect();
                assert_eq!(*v, want, "mode {m}, {threads} threads");
                assert_eq!(v.capacity(), steps, "allocated once");
            }
            assert!(pool.install(|| by_mode(&[], 0)).is_empty());
        }
    }
}
