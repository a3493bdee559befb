//! The time stepping of one case, in four named phases per step: [`Stepper::predict`],
//! [`Stepper::solve_contacts`] (Newton with backtracking, `contact_solve.rs`),
//! [`Stepper::commit`] and [`Recorder::record`] (`record.rs`).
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
//! actual law (exact Hertz slope, FASTSIM's exact derivatives) when an iteration
//! contracts by less than 4, for the contacts whose own residual did (the other keeps its
//! block of the last refresh) — e.g. a contact that sticks, whose creep stiffness is orders of
//! magnitude above the full-slip slope while the rail's direct feedthrough couples it to the
//! force of the same step — and otherwise corrected after every iteration by Broyden's
//! secant update (the matrix then follows the state between refreshes: 11 % fewer
//! evaluations on case 0 of the built-in 18 m curve), with backtracking on the scaled
//! residual (Nocedal & Wright, Numerical Optimization, 2nd ed., Sect. 3.1, sufficient decrease
//! with halving). Iterations start from the quadratic extrapolation of the last three forces
//! (`3 f_n − 3 f_{n−1} + f_{n−2}`, error O(h³) where the force is smooth) or, in a limit
//! cycle, from the periodic prediction `f_n + [f(t_{n+1} − T) − f(t_n − T)]` (or its
//! linear extrapolation from two lags back) with the Newton matrix of the step at the same
//! phase one lag T earlier, whichever predicted the last steps best (`predictor.rs`: on
//! case 0 of the built-in 18 m curve 8.1 → 4.2 evaluations per step, Jacobian refreshes
//! 25 370 → 1 118), and stop when the
//! estimated error of the accepted force is below `tolerance` of the force scale (N₀ for
//! forces, N₀ a for the spin moment): the Newton correction c, or, from the second
//! iteration of a step on, `θ/(1 − θ) c` with the observed contraction θ = c / c_previous
//! when θ < ½ (Hairer & Wanner's simplified-Newton test; never looser than c itself, the
//! test before issue 20). The correction is computed from the last iterate's residual, so a step
//! costs at least one evaluation of each contact's law, plus one for each iteration, each
//! backtracking trial and each refreshed contact (an evaluation with the Jacobian), counted in
//! [`SolverStats`] as `law_evaluations` (per contact). The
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

mod contact_solve;
mod mode_bank;
mod predictor;
mod record;

pub(crate) use record::Recorder;

use crate::contact::TimeContact;
use crate::dense::{Mat8, ND, dot};
use crate::error::Result;
use crate::modal_step::ModalStep;
use crate::rail_model::RailStepper;
use crate::simulation::{ContactSample, SolverStats, SteadyContact};
use crate::time_domain::SimulationParams;
use contact_solve::linearised_jacobian;
use mode_bank::ModeBank;
use predictor::{ForceHistory, Matrices};
use rand::{Rng, SeedableRng};
use squeal_loop::{CaseModel, StackedSelectors};

/// Length of the window at the start whose levels are the reference of growth, s.
pub const INITIAL_WINDOW_S: f64 = 0.02;
/// Jacobian refreshes allowed per step.
const MAX_REFRESHES: usize = 8;

/// One wheel mode: its exact step over h, its shapes and its start state (q, q̇); stepped
/// as a row of a [`ModeBank`].
struct ModeState {
    step: ModalStep,
    /// Contact-frame shape ψ_m.
    psi: [f64; ND],
    /// Point-0 shape φ_m.
    phi0: [f64; 6],
    omega: f64,
    zeta: f64,
    x: [f64; 2],
}

/// Sums over the modes of the committed state, for the record phase: Σ ψ_m q_m, Σ ψ_m q̇_m,
/// the point-0 velocity Σ φ_m q̇_m, the modal damping power and the wheel's energy.
#[derive(Debug, Clone, Copy, Default)]
struct ModalSums {
    uw: [f64; ND],
    vw: [f64; ND],
    point0: [f64; 6],
    damping_power: f64,
    wheel_energy: f64,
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

/// The integrator's state between steps.
pub(crate) struct Stepper<'c> {
    contacts: Vec<TimeContact<'c>>,
    /// Stacked contact selectors S.
    sel: &'c StackedSelectors,
    /// Contact DOFs, 4 per active contact.
    nd: usize,
    modes: ModeBank,
    /// The record phase's sums over the committed state of the modes.
    committed: ModalSums,
    /// Σ ψ_m x*_m of the next step's prediction (displacement, velocity).
    predicted: [[f64; ND]; 2],
    rail: Option<RailStepper>,
    /// The end-of-step response to the end-of-step force: `Δu = Δu* + C_u f`,
    /// `Δv = Δv* + C_v f`.
    cu: Mat8,
    cv: Mat8,
    /// `(I − J_u C_u − J_v C_v)⁻¹`, kept between steps.
    newton: Mat8,
    /// (J_u, J_v) of the last refresh, contact by contact (the linearised law's at first).
    jacobian: (Mat8, Mat8),
    /// Steady forces F₀ in loop DOFs (F₃ = −N₀).
    f0: Vec<f64>,
    /// Force scale of each DOF (N₀; N₀ a for the spin moment).
    scale: Vec<f64>,
    h: f64,
    tolerance: f64,
    max_iterations: usize,
    /// Dynamic contact force F − F₀ at the last step end.
    f: [f64; ND],
    /// The accepted forces and matrices of the last steps, for the next step's start.
    history: ForceHistory,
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
        let scale: Vec<f64> = contacts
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
        let modes = ModeBank::new(&perturbed_modes(case, params, h));
        let (cu, cv) = implicit_matrices(&modes, case.selectors(), rail.as_ref(), nd);
        let jacobian = linearised_jacobian(&contacts);
        let history = ForceHistory::new(nd, &scale);
        let mut s = Self {
            contacts,
            sel: case.selectors(),
            nd,
            modes,
            committed: ModalSums::default(),
            predicted: [[0.0; ND]; 2],
            rail,
            cu,
            cv,
            newton: [[0.0; ND]; ND],
            jacobian,
            f0,
            scale,
            h,
            tolerance: params.tolerance,
            max_iterations: params.max_iterations,
            f: [0.0; ND],
            history,
            details: [ContactSample::default(); 2],
            ur: [0.0; 6],
            vr: [0.0; 6],
            r: [0.0; 6],
            stats: SolverStats::default(),
        };
        s.newton = s.newton_matrix(&s.jacobian.0, &s.jacobian.1)?;
        // The force of the start: zero displacement, the perturbed modal velocities.
        let vw = s.modes.contact_velocity(nd);
        (s.f, s.details) = s.contact_forces(&[0.0; ND], &vw, 0.0)?;
        s.history.start(s.f);
        s.modal_pass(false);
        Ok(s)
    }

    /// Predict: each mode and the rail advanced exactly over the step with the force held
    /// at its start value for the end-of-step part, i.e. the motion without the step's
    /// force; the relative displacement and velocity at the contacts from it.
    /// The modes' part was formed by the last [`Self::modal_pass`].
    fn predict(&mut self) -> Prediction {
        let nd = self.nd;
        let [uw, vw] = self.predicted;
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

    /// Commit: the solved force f becomes the step's end force; modes and rail take their
    /// end-of-step state, `x = x* + b f`, with the force on the rail `r = −Sᵀ f`.
    fn commit(&mut self, g: [f64; ND], pred: &Prediction) {
        let nd = self.nd;
        self.f = g;
        self.history.push(g);
        self.history.keep_matrices(Matrices {
            newton: self.newton,
            jacobian: self.jacobian,
        });
        self.modal_pass(true);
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

    /// The one pass over the modes per step ([`ModeBank::pass`]): the modal force of the last
    /// step end force f, with `commit` the end-of-step state, the record phase's sums over it
    /// and the next step's prediction.
    fn modal_pass(&mut self, commit: bool) {
        (self.committed, self.predicted) = self.modes.pass(&self.f, self.nd, commit);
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
            }
        })
        .collect()
}

/// `C_u = Σ_m b_{m,0} ψ_mψ_mᵀ + S U₀ Sᵀ`, `C_v = Σ_m b_{m,1} ψ_mψ_mᵀ + S V₀ Sᵀ`, the modes'
/// part from the bank's response.
fn implicit_matrices(
    modes: &ModeBank,
    sel: &StackedSelectors,
    rail: Option<&RailStepper>,
    nd: usize,
) -> (Mat8, Mat8) {
    let mut cu = [[0.0; ND]; ND];
    let mut cv = [[0.0; ND]; ND];
    let [mu, mv] = modes.response();
    for i in 0..nd {
        cu[i][..nd].copy_from_slice(&mu[i][..nd]);
        cv[i][..nd].copy_from_slice(&mv[i][..nd]);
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
