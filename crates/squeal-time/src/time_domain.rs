//! The wheel/rail/contact system of one case integrated in time.
//!
//! # Equations (docs/design.md, "Frames, DOFs and signs")
//! Wheel: M mass-normalised modes, contact-frame shapes ψ_m (8 DOFs `x y z s` per contact),
//! `q̈_m + 2ζ_mω_m q̇_m + ω_m² q_m = ψ_m · (F − F₀)`: the steady forces F₀ are carried by
//! the steady (quasi-static) deflection, the modes carry the vibration. Rail: the fitted
//! state-space realisation ([`crate::rail_model`]) of the rail's rational model
//! ([`track_mobility::RailFit`]) at the rail reference point, driven by
//! `r = −Sᵀ(F − F₀)` (S: the stacked contact selectors; the rail feels −F). Contacts:
//! [`crate::ContactModel`] on the relative displacement and velocity
//! `Δu = u_wheel − S u_rail`, `Δv = v_wheel − S v_rail`.
//!
//! # Time stepping
//! Exact for the modes and rail states over each step, the contact forces of the step's end
//! from an implicit equation solved by Newton iterations: [`crate::stepper`] holds the
//! scheme, its phases and the start (the steady state with a small modal perturbation).
//!
//! # One case, one hand-off
//! Everything of a case comes from its [`CaseModel`]: the drawn input (creepages, speed,
//! names), the contact laws built there and their linearisations, the wheel's modes at the
//! contacts and the stacked selectors. The time domain adds what all cases of a scenario
//! share: the step and the rail's rational model.

use crate::contact::ContactModel;
use crate::error::{Result, TimeError, check_range, invalid};
use crate::rail_model::RailStepper;
use crate::simulation::{ModalWindow, Sample, Simulation};
use crate::stepper::{Recorder, Stepper};
use squeal_loop::scenario::Scenario;
use squeal_loop::{CaseModel, Study};
use std::sync::Arc;
use track_mobility::{RailFit, RailFitParams};

/// Tuning knobs of a simulation.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationParams {
    /// Simulated time, s (default 0.5).
    pub duration_s: f64,
    /// Time step, s; `None`: `1/(samples_per_period f_max)` with the scenario's
    /// `frequency_hz.max`.
    pub time_step_s: Option<f64>,
    /// Samples per period of the highest analysed frequency when the step is automatic
    /// (default 20).
    pub samples_per_period: f64,
    /// Contact law (default nonlinear).
    pub contact: ContactModel,
    /// Initial contact velocity of each mode, m/s (default 1e-4).
    pub perturbation_m_s: f64,
    /// Seed of the perturbation's signs.
    pub seed: u64,
    /// Convergence of the contact forces in a step, relative to the force scale (default
    /// 1e-6, i.e. 0.02 N on a 20 kN contact: its work on a 0.1 m/s sliding velocity is
    /// 1e-8 of a limit cycle's friction power; tighter values cost iterations where the
    /// solution sits on a kink of the creep curve, where Newton converges only linearly).
    pub tolerance: f64,
    /// Contact-law evaluations allowed per step (default 100).
    pub max_iterations: usize,
    /// Record every this many steps (default 1).
    pub record_every: usize,
    /// Length of the analysis window at the end, s; `None`: min(0.1 s, duration/4).
    pub analysis_window_s: Option<f64>,
    /// The rail's rational model.
    pub rail: RailFitParams,
}

impl Default for SimulationParams {
    fn default() -> Self {
        Self {
            duration_s: 0.5,
            time_step_s: None,
            samples_per_period: 20.0,
            contact: ContactModel::Nonlinear,
            perturbation_m_s: 1e-4,
            seed: 1,
            tolerance: 1e-6,
            max_iterations: 100,
            record_every: 1,
            analysis_window_s: None,
            rail: RailFitParams::default(),
        }
    }
}

/// A scenario ready for time-domain simulations: the time step and the rail model (shared
/// by all cases).
#[derive(Debug, Clone)]
pub struct TimeDomain {
    params: SimulationParams,
    time_step_s: f64,
    rail: Option<RailFit>,
}

impl TimeDomain {
    /// Checks the parameters, chooses the step and fits the rail (none for a rigid track).
    pub fn new(scenario: &Scenario, params: SimulationParams) -> Result<Self> {
        Self::with_fit(scenario, params, None)
    }

    /// [`new`](Self::new) for the cases of `study`: its rail fit is taken instead of fitting
    /// the rail again when it was made with the same settings (the study fits with the
    /// defaults, over the same band), which saves a tenth of a short simulation.
    pub fn for_study(study: &Study, params: SimulationParams) -> Result<Self> {
        Self::for_study_fit(study.scenario(), study.rail_fit(), params)
    }

    /// [`for_study`](Self::for_study) before the study's rail table exists: `fit` is the
    /// study's rail fit ([`Study::fit_rail`] of `scenario`), taken under the same condition.
    /// With [`Study::model_on_fit`], a case can be simulated while the table is built.
    pub fn for_study_fit(
        scenario: &Scenario,
        fit: Option<&RailFit>,
        params: SimulationParams,
    ) -> Result<Self> {
        let fit = fit.filter(|_| params.rail == RailFitParams::default());
        Self::with_fit(scenario, params, fit)
    }

    fn with_fit(
        scenario: &Scenario,
        params: SimulationParams,
        fit: Option<&RailFit>,
    ) -> Result<Self> {
        check_range("duration_s", params.duration_s, 0.0, false, 1e3, "s")?;
        check_range(
            "samples_per_period",
            params.samples_per_period,
            2.0,
            true,
            1e4,
            "",
        )?;
        check_range(
            "perturbation_m_s",
            params.perturbation_m_s,
            0.0,
            true,
            10.0,
            "m/s",
        )?;
        check_range("tolerance", params.tolerance, 1e-15, true, 1e-3, "")?;
        check_range(
            "max_iterations",
            params.max_iterations as f64,
            1.0,
            true,
            1e4,
            "",
        )?;
        check_range(
            "record_every",
            params.record_every as f64,
            1.0,
            true,
            1e9,
            "",
        )?;
        let f = scenario.file.frequency_hz;
        // An explicit step must give four samples per period of the highest frequency
        // analysed, so that every tone the loop can predict is resolved (Nyquist needs two).
        let h = match params.time_step_s {
            Some(h) => check_range("time_step_s", h, 0.0, false, (0.25 / f.max).min(1e-2), "s")?,
            None => 1.0 / (params.samples_per_period * f.max),
        };
        let steps = (params.duration_s / h).round();
        if steps > 1e9 {
            let (field, value) = match params.time_step_s {
                Some(h) => ("time_step_s", h),
                None => ("duration_s", params.duration_s),
            };
            return Err(invalid(
                field,
                squeal_loop::scenario::Compact(value),
                "at most 1e9 time steps of the duration",
            ));
        }
        if let Some(w) = params.analysis_window_s {
            check_range("analysis_window_s", w, 0.0, false, params.duration_s, "s")?;
        }
        if scenario.track_is_drawn() {
            // One rail is realised per time domain, and the cases of a drawn track each have
            // their own.
            return Err(TimeError::Unsupported {
                field: "track".into(),
                message: "a track key is a distribution; the time domain simulates one \
                          fixed track (give every track key a number)"
                    .into(),
            });
        }
        let rail = match fit {
            Some(fit) => Some(fit.clone()),
            None => RailFit::for_track(&scenario.track.build()?, f.min, f.max, &params.rail)?,
        };
        Ok(Self {
            params,
            time_step_s: h,
            rail,
        })
    }

    /// The time step, s.
    pub fn time_step_s(&self) -> f64 {
        self.time_step_s
    }

    /// Number of steps of a simulation.
    pub fn steps(&self) -> usize {
        (self.params.duration_s / self.time_step_s).round() as usize
    }

    /// The rail model (None: rigid track).
    pub fn rail(&self) -> Option<&RailFit> {
        self.rail.as_ref()
    }

    /// The parameters.
    pub fn params(&self) -> &SimulationParams {
        &self.params
    }

    /// Simulates one case (made by `squeal_loop::Study::model` from the scenario of this
    /// time domain); `progress(done, total)` is called every 1024 steps.
    pub fn simulate(
        &self,
        case: &CaseModel,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Simulation> {
        self.simulate_while(case, &mut |done, total| {
            progress(done, total);
            true
        })
    }

    /// [`simulate`](Self::simulate), stopping with [`TimeError::Stopped`] when `progress`
    /// returns `false` (it is called every 1024 steps and after the last).
    pub fn simulate_while(
        &self,
        case: &CaseModel,
        progress: &mut dyn FnMut(usize, usize) -> bool,
    ) -> Result<Simulation> {
        self.simulate_observed(case, progress, &mut |_| {})
    }

    /// [`simulate_while`](Self::simulate_while), handing `observe` what is recorded as it
    /// is recorded (with each call of `progress`): the new samples, and once the initial
    /// window is complete its modal velocities, so that the work they allow (the text of
    /// the time history, the linear phase's fits) can run beside the stepping. The chunks'
    /// samples, joined, are the simulation's `samples`; the window is its
    /// `initial_modal_window`.
    pub fn simulate_observed(
        &self,
        case: &CaseModel,
        progress: &mut dyn FnMut(usize, usize) -> bool,
        observe: &mut dyn FnMut(RecordedChunk),
    ) -> Result<Simulation> {
        let h = self.time_step_s;
        // The rail fit and the case's rail table both come from the scenario's track.
        if case.rigid_rail() != self.rail.is_none() {
            return Err(invalid(
                "track",
                if case.rigid_rail() {
                    "rigid case"
                } else {
                    "elastic case"
                },
                "a case made from the same scenario as the time domain",
            ));
        }
        if case.wheel().residual_flexibility().is_some() {
            return Err(TimeError::Unsupported {
                field: "wheel.modal_model.residual_flexibility_m_per_n".into(),
                message: "the time-domain model integrates modes only; a residual \
                          flexibility is not supported (remove it or add the modes above \
                          the band)"
                    .into(),
            });
        }
        let rail = self.rail.as_ref().map(|r| RailStepper::new(r, h));
        let mut stepper = Stepper::new(case, &self.params, h, rail)?;
        let steps = self.steps();
        let mut recorder = Recorder::new(&self.params, h, steps, case.wheel().modes().len());
        recorder.record(0, 0.0, &stepper);
        let mut handed = HandedOut::default();
        for n in 1..=steps {
            let t = n as f64 * h;
            stepper.step(t)?;
            recorder.record(n, t, &stepper);
            if n % 1024 == 0 {
                handed.hand_out(&recorder, observe);
                if !progress(n, steps) {
                    return Err(TimeError::Stopped { time_s: t });
                }
            }
        }
        handed.hand_out(&recorder, observe);
        if !progress(steps, steps) {
            return Err(TimeError::Stopped {
                time_s: steps as f64 * h,
            });
        }
        Ok(recorder.into_simulation(
            &stepper,
            case,
            self.rail.as_ref().map(|r| r.report().clone()),
        ))
    }
}

/// What a running simulation has recorded since its observer's last call
/// ([`TimeDomain::simulate_observed`]).
#[derive(Debug, Clone, Copy)]
pub struct RecordedChunk<'a> {
    /// The samples recorded since the last chunk, in time order.
    pub samples: &'a [Sample],
    /// The initial window's modal velocities, in the first chunk after its last step (once;
    /// None in every other chunk). Shared: an observer that keeps it (to fit the linear
    /// phase beside the stepping) clones the `Arc`, not the 7.6 MB of a 473-mode window;
    /// the simulation takes it back without a copy once the observer has let it go.
    pub initial_window: Option<&'a Arc<ModalWindow>>,
}

/// How much of the record the observer has been handed.
#[derive(Default)]
struct HandedOut {
    samples: usize,
    initial_window: bool,
}

impl HandedOut {
    /// Hands `observe` what `recorder` holds beyond what it was handed before.
    fn hand_out(&mut self, recorder: &Recorder, observe: &mut dyn FnMut(RecordedChunk)) {
        let window = if self.initial_window {
            None
        } else {
            recorder.initial_window()
        };
        self.initial_window |= window.is_some();
        let samples = &recorder.samples()[self.samples..];
        self.samples += samples.len();
        observe(RecordedChunk {
            samples,
            initial_window: window,
        });
    }
}

#[cfg(test)]
mod tests {
    use crate::simulation::{push_time_history_rows, time_history_header};
    use crate::{ReportParams, Sample, test_case0};

    #[test]
    fn an_observer_is_handed_the_whole_record_and_changes_nothing() {
        // Case 0 of the 18 m curve, 50 ms (5000 steps: four chunks of 1024 and the rest):
        // the chunks' samples joined are the simulation's, the initial window (20 ms) is
        // handed once, in the chunk after its last step, and equals the simulation's; the
        // simulation equals the unobserved one; the time history's text made chunk by chunk
        // is the whole file's; the report from the window's tones is the report.
        let mut samples: Vec<Sample> = Vec::new();
        let mut windows = Vec::new();
        let mut text = Vec::new();
        let sim = test_case0::simulate_observed(&mut |chunk| {
            if let Some(w) = chunk.initial_window {
                windows.push((samples.len() + chunk.samples.len(), w.clone()));
            }
            samples.extend_from_slice(chunk.samples);
            push_time_history_rows(&mut text, chunk.samples, 2);
        });
        let plain = test_case0::simulation();
        assert_eq!(sim.samples, plain.samples);
        assert_eq!(sim.initial_modal_window, plain.initial_modal_window);
        assert_eq!(sim.modal_window, plain.modal_window);
        assert_eq!(samples, sim.samples);
        assert_eq!(windows.len(), 1);
        let (handed_with, window) = &windows[0];
        assert_eq!(*handed_with, 2049, "with the chunk of steps 1025 … 2048");
        assert_eq!(**window, sim.initial_modal_window);
        let names: Vec<&str> = sim.contacts.iter().map(|c| c.name.as_str()).collect();
        let mut whole = Vec::new();
        sim.write_time_history_csv(&mut whole).unwrap();
        assert_eq!(
            [time_history_header(&names).into_bytes(), text].concat(),
            whole
        );
        let params = ReportParams::default();
        let tones = window.linear_tones(&sim.modes, params.band_hz[0], params.band_hz[1]);
        assert!(!tones.is_empty());
        assert_eq!(
            sim.report_with_tones(&[], &params, tones).unwrap(),
            sim.report_with_sound(&[], &params).unwrap()
        );
    }
}
