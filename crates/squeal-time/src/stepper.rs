//! The time stepping of one case, in four named phases per step: [`Stepper::predict`],
//! [`Stepper::solve_contacts`] (Newton with backtracking), [`Stepper::commit`] and
//! [`Recorder::record`].
//!
//! # Scheme
//! Every mode and every rail state is advanced exactly over the step with the contact force
//! linear in time (first-order hold, [`crate::ModalStep`]); the end-of-step displacement and
//! velocity are then affine in the unknown end-of-step force f:
//! `Δu = Δu* + C_u f`, `Δv = Δv* + C_v f`, with `C_u = Σ_m b_{m,0} ψ_mψ_mᵀ + S U₀ Sᵀ` and
//! `C_v = Σ_m b_{m,1} ψ_mψ_mᵀ + S V₀ Sᵀ` (Δu*, Δv*: the prediction, the motion without the
//! step's force). The implicit equation `f = F(Δu* + C_u f, Δv* + C_v f) − F₀` is solved by
//! Newton iterations `f ← f + (I − JC)⁻¹ R(f)`, J starting as the linearised law's Jacobian
//! at the steady state (exact in one step for the linearised law) and refreshed from the
//! actual law (exact Hertz slope, forward differences of FASTSIM) when an iteration
//! contracts by less than 4 — e.g. a contact that sticks, whose creep stiffness is orders of
//! magnitude above the full-slip slope while the rail's direct feedthrough couples it to the
//! force of the same step — with backtracking on the scaled residual (Nocedal & Wright,
//! Numerical Optimization, 2nd ed., Sect. 3.1, sufficient decrease with halving). Iterations
//! start from the linear extrapolation of the last two forces and stop when the correction
//! is below `tolerance` of the force scale (N₀ for forces, N₀ a for the spin moment). The
//! scheme is the trapezoidal rule for the coupling and exact for the modes: second order,
//! time-symmetric (no numerical damping or growth of first order), stable at any step for
//! the modes; the step only sets the accuracy of the coupling (tests: convergence of
//! order 2).
//!
//! # Start
//! The steady state of the case (N₀, the FASTSIM force at the steady creepages, zero
//! vibration) is an exact equilibrium. The perturbation is an initial modal velocity
//! `q̇_m(0) = ±v_p / max|ψ_m,translation|` (sign from a PCG stream seeded with `seed`):
//! every mode that moves a contact starts with a contact velocity of v_p.

use crate::contact::TimeContact;
use crate::dense::{Mat8, ND, add_mul, dot, invert};
use crate::error::{Result, TimeError, invalid};
use crate::modal_step::ModalStep;
use crate::rail_model::{RailFitReport, RailStepper};
use crate::simulation::{
    ContactSample, ModalWindow, Sample, Simulation, SolverStats, SteadyContact,
};
use crate::time_domain::SimulationParams;
use rand::{Rng, SeedableRng};
use squeal_loop::{CaseModel, StackedSelectors};

/// Length of the window at the start whose levels are the reference of growth, s.
pub const INITIAL_WINDOW_S: f64 = 0.02;
/// Relative step of the finite differences of the contact law.
const FD_STEP: f64 = 1e-6;
/// Jacobian refreshes allowed per step.
const MAX_REFRESHES: usize = 8;

/// One wheel mode: its exact step over h, its shapes and its state (q, q̇).
struct ModeState {
    step: ModalStep,
    /// Contact-frame shape ψ_m.
    psi: [f64; ND],
    /// Point-0 shape φ_m.
    phi0: [f64; 6],
    omega: f64,
    zeta: f64,
    x: [f64; 2],
    x_pred: [f64; 2],
}

/// The motion at the end of a step without the step's contact force.
struct Prediction {
    /// Δu*, Δv*: wheel minus rail at the contacts.
    du: [f64; ND],
    dv: [f64; ND],
    /// The rail's displacement and velocity at its reference point.
    ur: [f64; 6],
    vr: [f64; 6],
}

/// The contact solve at one trial force g.
struct Iterate {
    /// R(g) = F(Δu, Δv) − F₀ − g.
    residual: [f64; ND],
    /// The contacts' forces and creepages at g.
    contacts: [ContactSample; 2],
    /// Δu, Δv at g.
    du: [f64; ND],
    dv: [f64; ND],
}

/// The integrator's state between steps.
pub(crate) struct Stepper<'c> {
    contacts: Vec<TimeContact<'c>>,
    /// Stacked contact selectors S.
    sel: &'c StackedSelectors,
    /// Contact DOFs, 4 per active contact.
    nd: usize,
    modes: Vec<ModeState>,
    rail: Option<RailStepper>,
    /// The end-of-step response to the end-of-step force: `Δu = Δu* + C_u f`,
    /// `Δv = Δv* + C_v f`.
    cu: Mat8,
    cv: Mat8,
    /// `(I − J_u C_u − J_v C_v)⁻¹`, kept between steps.
    newton: Mat8,
    /// Steady forces F₀ in loop DOFs (F₃ = −N₀).
    f0: Vec<f64>,
    /// Force scale of each DOF (N₀; N₀ a for the spin moment).
    scale: Vec<f64>,
    h: f64,
    tolerance: f64,
    max_iterations: usize,
    /// Dynamic contact force F − F₀ at the last two step ends.
    f: [f64; ND],
    f_prev: [f64; ND],
    /// The contacts at the last contact evaluation of the step.
    details: [ContactSample; 2],
    /// Rail displacement and velocity at the reference point, and the force on it.
    ur: [f64; 6],
    vr: [f64; 6],
    r: [f64; 6],
    stats: SolverStats,
}

impl<'c> Stepper<'c> {
    /// The case at its start: steady contacts, perturbed modes, rail at rest; the implicit
    /// matrices for step `h` and the Newton matrix of the linearised law.
    pub fn new(
        case: &'c CaseModel,
        params: &SimulationParams,
        h: f64,
        rail: Option<RailStepper>,
    ) -> Result<Self> {
        let input = case.input();
        let contacts: Vec<TimeContact> = case
            .active()
            .iter()
            .map(|a| {
                TimeContact::new(
                    &a.law,
                    &a.linearisation,
                    input.contacts[a.index].creepage,
                    a.index,
                    input.speed_m_s,
                    params.contact,
                )
            })
            .collect();
        let nd = 4 * contacts.len();
        let scale = contacts
            .iter()
            .flat_map(|c| {
                let a = c.semi_axis_a_m().unwrap_or(1e-3);
                [c.n0, c.n0, c.n0, c.n0 * a]
            })
            .collect();
        let f0 = contacts
            .iter()
            .flat_map(|c| [c.force0[0], c.force0[1], -c.n0, c.force0[2]])
            .collect();
        let modes = perturbed_modes(case, params, h);
        let (cu, cv) = implicit_matrices(&modes, case.selectors(), rail.as_ref(), nd);
        let (ju, jv) = linearised_jacobian(&contacts);
        let mut s = Self {
            contacts,
            sel: case.selectors(),
            nd,
            modes,
            rail,
            cu,
            cv,
            newton: [[0.0; ND]; ND],
            f0,
            scale,
            h,
            tolerance: params.tolerance,
            max_iterations: params.max_iterations,
            f: [0.0; ND],
            f_prev: [0.0; ND],
            details: [ContactSample::default(); 2],
            ur: [0.0; 6],
            vr: [0.0; 6],
            r: [0.0; 6],
            stats: SolverStats::default(),
        };
        s.newton = s.newton_matrix(&ju, &jv)?;
        // The force of the start: zero displacement, the perturbed modal velocities.
        let mut vw = [0.0; ND];
        for m in &s.modes {
            for i in 0..nd {
                vw[i] += m.psi[i] * m.x[1];
            }
        }
        (s.f, s.details) = s.contact_forces(&[0.0; ND], &vw, 0.0)?;
        s.f_prev = s.f;
        Ok(s)
    }

    /// Predict: each mode and the rail advanced exactly over the step with the force held
    /// at its start value for the end-of-step part, i.e. the motion without the step's
    /// force; the relative displacement and velocity at the contacts from it.
    fn predict(&mut self) -> Prediction {
        let nd = self.nd;
        let mut uw = [0.0; ND];
        let mut vw = [0.0; ND];
        for m in &mut self.modes {
            let pm = dot(&m.psi[..nd], &self.f[..nd]);
            m.x_pred = m.step.predict(m.x, pm);
            for i in 0..nd {
                uw[i] += m.psi[i] * m.x_pred[0];
                vw[i] += m.psi[i] * m.x_pred[1];
            }
        }
        let (ur, vr) = match &mut self.rail {
            Some(r) => r.predict(),
            None => ([0.0; 6], [0.0; 6]),
        };
        let mut du = uw;
        let mut dv = vw;
        for i in 0..nd {
            du[i] -= dot(&self.sel[i], &ur);
            dv[i] -= dot(&self.sel[i], &vr);
        }
        Prediction { du, dv, ur, vr }
    }

    /// Contact solve: the end-of-step force f of `f = F(Δu* + C_u f, Δv* + C_v f) − F₀` by
    /// Newton iterations from the linear extrapolation of the last two forces, each step
    /// backtracked on the scaled residual (FASTSIM's slope jumps between adhesion and slip
    /// can make a full step overshoot), the Newton matrix refreshed from the actual contact
    /// Jacobian when an iteration contracts by less than 4.
    fn solve_contacts(&mut self, pred: &Prediction, t: f64) -> Result<[f64; ND]> {
        let nd = self.nd;
        let mut g = [0.0; ND];
        for i in 0..nd {
            g[i] = 2.0 * self.f[i] - self.f_prev[i];
        }
        let mut refreshes = 0;
        let mut it = self.iterate(pred, &g, t)?;
        let mut iterations = 1;
        loop {
            let mut step = [0.0; ND];
            for i in 0..nd {
                step[i] = dot(&self.newton[i][..nd], &it.residual[..nd]);
            }
            let correction = self.relative(&step);
            if correction <= self.tolerance {
                for i in 0..nd {
                    g[i] += step[i];
                }
                break;
            }
            if iterations >= self.max_iterations {
                return Err(TimeError::NoConvergence {
                    time_s: t,
                    iterations,
                    correction,
                    tolerance: self.tolerance,
                });
            }
            let norm = self.relative(&it.residual);
            let (g_try, next) = self.backtrack(pred, &g, &step, norm, t, &mut iterations)?;
            let slow = self.relative(&next.residual) > 0.25 * norm;
            g = g_try;
            it = next;
            if slow && refreshes < MAX_REFRESHES {
                let (ju, jv) = jacobian(&self.contacts, &it.du, &it.dv, &it.contacts, t)?;
                self.newton = self.newton_matrix(&ju, &jv)?;
                self.stats.jacobian_updates += 1;
                refreshes += 1;
            }
        }
        self.details = it.contacts;
        self.stats.iterations += iterations;
        self.stats.max_iterations = self.stats.max_iterations.max(iterations);
        for (k, d) in self.details[..self.contacts.len()].iter().enumerate() {
            if d.normal_n <= 0.0 {
                self.stats.steps_without_contact[k] += 1;
            }
        }
        Ok(g)
    }

    /// Backtracking along the Newton step: halves it until the scaled residual decreases
    /// sufficiently (Armijo factor 1e-4) or the step is below 1/64.
    fn backtrack(
        &self,
        pred: &Prediction,
        g: &[f64; ND],
        step: &[f64; ND],
        norm: f64,
        t: f64,
        iterations: &mut usize,
    ) -> Result<([f64; ND], Iterate)> {
        let mut alpha = 1.0;
        loop {
            let mut g_try = *g;
            for i in 0..self.nd {
                g_try[i] += alpha * step[i];
            }
            let next = self.iterate(pred, &g_try, t)?;
            *iterations += 1;
            if self.relative(&next.residual) <= (1.0 - 1e-4 * alpha) * norm || alpha < 1.0 / 64.0 {
                return Ok((g_try, next));
            }
            alpha *= 0.5;
        }
    }

    /// The contact state and residual at the trial end-of-step force g.
    fn iterate(&self, pred: &Prediction, g: &[f64; ND], t: f64) -> Result<Iterate> {
        let mut du = pred.du;
        let mut dv = pred.dv;
        add_mul(&mut du, &self.cu, g, self.nd);
        add_mul(&mut dv, &self.cv, g, self.nd);
        let (fe, contacts) = self.contact_forces(&du, &dv, t)?;
        let mut residual = [0.0; ND];
        for i in 0..self.nd {
            residual[i] = fe[i] - g[i];
        }
        Ok(Iterate {
            residual,
            contacts,
            du,
            dv,
        })
    }

    /// The dynamic contact forces F − F₀ for a relative state, and each contact's details.
    fn contact_forces(
        &self,
        du: &[f64; ND],
        dv: &[f64; ND],
        t: f64,
    ) -> Result<([f64; ND], [ContactSample; 2])> {
        let f0 = &self.f0;
        let mut f = [0.0; ND];
        let mut out = [ContactSample::default(); 2];
        for (k, c) in self.contacts.iter().enumerate() {
            let (n, _) = c.normal(du[4 * k + 2]);
            let cf = c
                .tangential(n, &[dv[4 * k], dv[4 * k + 1], dv[4 * k + 3]])
                .map_err(|cause| TimeError::Contact {
                    contact: c.index,
                    time_s: t,
                    cause,
                })?;
            f[4 * k] = cf.tangential[0] - f0[4 * k];
            f[4 * k + 1] = cf.tangential[1] - f0[4 * k + 1];
            f[4 * k + 2] = -n - f0[4 * k + 2];
            f[4 * k + 3] = cf.tangential[2] - f0[4 * k + 3];
            out[k].normal_n = cf.normal_n;
            out[k].tangential = cf.tangential;
            out[k].creepage = cf.creepage;
        }
        Ok((f, out))
    }

    /// Largest entry of `r` relative to the force scale.
    fn relative(&self, r: &[f64; ND]) -> f64 {
        (0..self.nd)
            .map(|i| (r[i] / self.scale[i]).abs())
            .fold(0.0, f64::max)
    }

    /// `(I − J_u C_u − J_v C_v)⁻¹`; an error if the step makes it singular.
    fn newton_matrix(&self, ju: &Mat8, jv: &Mat8) -> Result<Mat8> {
        let nd = self.nd;
        let mut a = [[0.0; ND]; ND];
        for i in 0..nd {
            for j in 0..nd {
                let jc: f64 = (0..nd)
                    .map(|l| ju[i][l] * self.cu[l][j] + jv[i][l] * self.cv[l][j])
                    .sum();
                a[i][j] = f64::from(u8::from(i == j)) - jc;
            }
        }
        invert(&a, nd).ok_or_else(|| {
            invalid(
                "time_step_s",
                self.h,
                "a step for which the contact equations are solvable (I − J C regular)",
            )
        })
    }

    /// Commit: the solved force f becomes the step's end force; modes and rail take their
    /// end-of-step state, `x = x* + b f`, with the force on the rail `r = −Sᵀ f`.
    fn commit(&mut self, g: [f64; ND], pred: &Prediction) {
        let nd = self.nd;
        self.f_prev = self.f;
        self.f = g;
        for m in &mut self.modes {
            let pm = dot(&m.psi[..nd], &self.f[..nd]);
            m.x = [
                m.x_pred[0] + m.step.b[0] * pm,
                m.x_pred[1] + m.step.b[1] * pm,
            ];
        }
        for d in 0..6 {
            self.r[d] = -(0..nd).map(|i| self.sel[i][d] * self.f[i]).sum::<f64>();
        }
        if let Some(rs) = &mut self.rail {
            rs.commit(&self.r);
            for d in 0..6 {
                self.ur[d] = pred.ur[d] + dot(&rs.u0[d], &self.r);
                self.vr[d] = pred.vr[d] + dot(&rs.v0[d], &self.r);
            }
        }
        self.stats.steps += 1;
    }

    /// One step of length h ending at time t.
    pub fn step(&mut self, t: f64) -> Result<()> {
        let pred = self.predict();
        let f = self.solve_contacts(&pred, t)?;
        self.commit(f, &pred);
        Ok(())
    }

    /// The active contacts' steady states, named from the case.
    fn steady_contacts(&self, case: &CaseModel) -> Vec<SteadyContact> {
        self.contacts
            .iter()
            .map(|c| SteadyContact {
                index: c.index,
                name: case.input().contacts[c.index].name.clone(),
                normal_force_n: c.n0,
                tangential: c.force0,
                creepage: c.creep0,
                approach_m: c.delta0,
                hertz_stiffness_n_per_m: c.k_hertz,
            })
            .collect()
    }
}

/// The wheel's modes at rest with the start's perturbation: `q̇_m(0) = ±v_p / max|ψ_m|` over
/// the translations at the contacts, signs from a PCG stream seeded with `seed`.
fn perturbed_modes(case: &CaseModel, params: &SimulationParams, h: f64) -> Vec<ModeState> {
    let nc = case.active().len();
    let mut rng = rand_pcg::Pcg64::seed_from_u64(params.seed);
    case.wheel()
        .modes()
        .iter()
        .zip(case.wheel_model().modes())
        .map(|(m, w)| {
            let transl = (0..nc)
                .flat_map(|k| [4 * k, 4 * k + 1, 4 * k + 2])
                .map(|i| m.shape[i].abs())
                .fold(0.0, f64::max);
            let sign = if rng.next_u32() & 1 == 0 { 1.0 } else { -1.0 };
            let v0 = if transl > 0.0 {
                sign * params.perturbation_m_s / transl
            } else {
                0.0
            };
            ModeState {
                step: ModalStep::new(m.omega_rad_s, m.damping_ratio, h),
                psi: m.shape,
                phi0: w.shape,
                omega: m.omega_rad_s,
                zeta: m.damping_ratio,
                x: [0.0, v0],
                x_pred: [0.0; 2],
            }
        })
        .collect()
}

/// `C_u = Σ_m b_{m,0} ψ_mψ_mᵀ + S U₀ Sᵀ`, `C_v = Σ_m b_{m,1} ψ_mψ_mᵀ + S V₀ Sᵀ`.
fn implicit_matrices(
    modes: &[ModeState],
    sel: &StackedSelectors,
    rail: Option<&RailStepper>,
    nd: usize,
) -> (Mat8, Mat8) {
    let mut cu = [[0.0; ND]; ND];
    let mut cv = [[0.0; ND]; ND];
    for m in modes {
        for i in 0..nd {
            for j in 0..nd {
                cu[i][j] += m.step.b[0] * m.psi[i] * m.psi[j];
                cv[i][j] += m.step.b[1] * m.psi[i] * m.psi[j];
            }
        }
    }
    if let Some(r) = rail {
        let su = squeal_frames::congruence(sel, &r.u0, sel);
        let sv = squeal_frames::congruence(sel, &r.v0, sel);
        for i in 0..nd {
            for j in 0..nd {
                cu[i][j] += su[i][j];
                cv[i][j] += sv[i][j];
            }
        }
    }
    (cu, cv)
}

/// The linearised law's Jacobian at the steady state: `∂F₃/∂Δu₃ = −k_H`,
/// `∂F_t/∂Δu₃ = ∂F_t/∂N · dN/dΔu₃ = −H k_H` and `∂F_t/∂Δv = K`.
fn linearised_jacobian(contacts: &[TimeContact]) -> (Mat8, Mat8) {
    let mut ju = [[0.0; ND]; ND];
    let mut jv = [[0.0; ND]; ND];
    for (k, c) in contacts.iter().enumerate() {
        let (kk, dn) = c.jacobian();
        let t = [4 * k, 4 * k + 1, 4 * k + 3];
        let n = 4 * k + 2;
        ju[n][n] = -c.k_hertz;
        for r in 0..3 {
            ju[t[r]][n] = dn[r] * c.k_hertz;
            for s in 0..3 {
                jv[t[r]][t[s]] = kk[r][s];
            }
        }
    }
    (ju, jv)
}

/// The contact forces' Jacobian at the current state: the exact Hertz slope dN/dΔu₃ and
/// forward differences of the tangential law in the three relative velocities and in the
/// load, steps `FD_STEP` of the creepage (x, y: of |γ_xy|; spin: of max(|γ_sp|, |γ_xy|/a))
/// and of N₀: the local slope. Where the solution sits on a kink of the creep curve
/// (full-slip onset, or an element of FASTSIM's grid changing between adhesion and slip),
/// the iterations alternate across it and the backtracking halves the overshoot.
fn jacobian(
    contacts: &[TimeContact],
    du: &[f64; ND],
    dv: &[f64; ND],
    state: &[ContactSample; 2],
    t: f64,
) -> Result<(Mat8, Mat8)> {
    let mut ju = [[0.0; ND]; ND];
    let mut jv = [[0.0; ND]; ND];
    for (k, c) in contacts.iter().enumerate() {
        let err = |cause| TimeError::Contact {
            contact: c.index,
            time_s: t,
            cause,
        };
        let idx = [4 * k, 4 * k + 1, 4 * k + 3];
        let n_idx = 4 * k + 2;
        let (n, dn) = c.normal(du[n_idx]);
        ju[n_idx][n_idx] = -dn;
        let v = [dv[idx[0]], dv[idx[1]], dv[idx[2]]];
        let f = state[k].tangential;
        let g = state[k].creepage;
        let gxy = g[0].hypot(g[1]).max(1e-6);
        let a = c.semi_axis_a_m().map_err(err)?;
        let scales = [gxy, gxy, g[2].abs().max(gxy / a)];
        for j in 0..3 {
            let step = FD_STEP * c.speed() * scales[j];
            let mut w = v;
            w[j] += step;
            let fj = c.tangential(n, &w).map_err(err)?.tangential;
            for r in 0..3 {
                jv[idx[r]][idx[j]] = (fj[r] - f[r]) / step;
            }
        }
        if n > 0.0 {
            let dn_step = FD_STEP * c.n0;
            let fn_ = c.tangential(n + dn_step, &v).map_err(err)?.tangential;
            for r in 0..3 {
                ju[idx[r]][n_idx] = (fn_[r] - f[r]) / dn_step * dn;
            }
        }
    }
    Ok((ju, jv))
}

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
        let initial_steps =
            ((INITIAL_WINDOW_S.min(params.duration_s) / h).round() as usize).max(1);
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
        if n % self.record_every == 0 {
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
