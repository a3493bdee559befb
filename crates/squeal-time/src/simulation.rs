//! The wheel/rail/contact system of one case integrated in time.
//!
//! # Equations (docs/design.md, "Frames, DOFs and signs")
//! Wheel: M mass-normalised modes, contact-frame shapes ψ_m (8 DOFs `x y z s` per contact),
//! `q̈_m + 2ζ_mω_m q̇_m + ω_m² q_m = ψ_m · (F − F₀)`: the steady forces F₀ are carried by
//! the steady (quasi-static) deflection, the modes carry the vibration. Rail: the fitted
//! state-space model ([`crate::RailModel`]) at the rail reference point, driven by
//! `r = −Sᵀ(F − F₀)` (S: the stacked contact selectors; the rail feels −F). Contacts:
//! [`crate::ContactModel`] on the relative displacement and velocity
//! `Δu = u_wheel − S u_rail`, `Δv = v_wheel − S v_rail`.
//!
//! # Time stepping
//! Every mode and every rail state is advanced exactly over the step with the contact force
//! linear in time (first-order hold, [`crate::ModalStep`]); the end-of-step displacement and
//! velocity are then affine in the unknown end-of-step force f:
//! `Δu = Δu* + C_u f`, `Δv = Δv* + C_v f`, with `C_u = Σ_m b_{m,0} ψ_mψ_mᵀ + S U₀ Sᵀ` and
//! `C_v = Σ_m b_{m,1} ψ_mψ_mᵀ + S V₀ Sᵀ`. The implicit equation
//! `f = F(Δu* + C_u f, Δv* + C_v f) − F₀` is solved by Newton iterations
//! `f ← f + (I − JC)⁻¹ R(f)`, J starting as the linearised law's Jacobian at the steady
//! state (exact in one step for the linearised law) and refreshed from the actual law
//! (exact Hertz slope, forward differences of FASTSIM) when an iteration contracts by less
//! than 4 — e.g. a contact that sticks, whose creep stiffness is orders of magnitude above
//! the full-slip slope while the rail's direct feedthrough couples it to the force of the
//! same step — with backtracking on the scaled residual. Iterations start from the linear extrapolation of the last two forces
//! and stop when the correction is below `tolerance` of the force scale (N₀ for forces,
//! N₀ a for the spin moment). The scheme is the trapezoidal
//! rule for the coupling and exact for the modes: second order, time-symmetric (no
//! numerical damping or growth of first order), stable at any step for the modes; the step
//! only sets the accuracy of the coupling (tests: convergence of order 2).
//!
//! # Start
//! The steady state of the case (N₀, the FASTSIM force at the steady creepages, zero
//! vibration) is an exact equilibrium. The perturbation is an initial modal velocity
//! `q̇_m(0) = ±v_p / max|ψ_m,translation|` (sign from a PCG stream seeded with `seed`):
//! every mode that moves a contact starts with a contact velocity of v_p.

use crate::contact::{ContactModel, TimeContact};
use crate::error::{Result, TimeError, check_range, invalid};
use crate::history::{ContactSample, ModalWindow, Sample, Simulation, SolverStats, SteadyContact};
use crate::modal_step::ModalStep;
use crate::rail_model::{RailFitParams, RailModel, RailStepper};
use rand::{Rng, SeedableRng};
use squeal_loop::scenario::Scenario;
use squeal_loop::{CaseInput, CaseModel};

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
pub struct TimeDomain<'s> {
    scenario: &'s Scenario,
    params: SimulationParams,
    time_step_s: f64,
    rail: Option<RailModel>,
}

const NC: usize = 2;
/// Length of the window at the start whose levels are the reference of growth, s.
pub const INITIAL_WINDOW_S: f64 = 0.02;
/// An 8×8 matrix over the contact DOFs.
type Mat8 = [[f64; ND]; ND];
/// Residual, contact details, Δu and Δv at one iterate.
type Iterate = ([f64; ND], [ContactSample; 2], [f64; ND], [f64; ND]);
/// Relative step of the finite differences of the contact law.
const FD_STEP: f64 = 1e-6;
/// Jacobian refreshes allowed per step.
const MAX_REFRESHES: usize = 8;
const ND: usize = 4 * NC;

struct ModeState {
    step: ModalStep,
    psi: [f64; ND],
    phi0: [f64; 6],
    omega: f64,
    zeta: f64,
    x: [f64; 2],
    x_pred: [f64; 2],
}

impl<'s> TimeDomain<'s> {
    /// Checks the parameters, chooses the step and fits the rail (none for a rigid track).
    pub fn new(scenario: &'s Scenario, params: SimulationParams) -> Result<Self> {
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
        let h = match params.time_step_s {
            Some(h) => check_range("time_step_s", h, 0.0, false, 1e-2, "s")?,
            None => 1.0 / (params.samples_per_period * f.max),
        };
        let steps = (params.duration_s / h).round();
        if steps > 1e9 {
            return Err(invalid(
                "duration_s",
                params.duration_s,
                "at most 1e9 time steps",
            ));
        }
        if let Some(w) = params.analysis_window_s {
            check_range("analysis_window_s", w, 0.0, false, params.duration_s, "s")?;
        }
        let track = scenario.track.build()?;
        let rail = RailModel::for_track(&track, f.min, f.max, &params.rail)?;
        Ok(Self {
            scenario,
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
    pub fn rail(&self) -> Option<&RailModel> {
        self.rail.as_ref()
    }

    /// The parameters.
    pub fn params(&self) -> &SimulationParams {
        &self.params
    }

    /// Simulates one case (`case` made from `input` by `squeal_loop::Study::model`);
    /// `progress(done, total)` is called every 1024 steps.
    pub fn simulate(
        &self,
        case: &CaseModel,
        input: &CaseInput,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Simulation> {
        let p = &self.params;
        let h = self.time_step_s;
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
        let wheel = &self.scenario.wheel;
        // Contacts.
        let mut contacts = Vec::new();
        for a in case.active() {
            let c = &input.contacts[a.index];
            let law = contact_fastsim::ContactLaw::new(
                &c.geometry,
                input.material,
                c.normal_force_n,
                c.friction,
                c.fastsim,
            )
            .map_err(|cause| TimeError::Contact {
                contact: a.index,
                time_s: 0.0,
                cause,
            })?;
            contacts.push(TimeContact::new(
                law,
                &a.linearisation,
                c.creepage,
                a.index,
                input.speed_m_s,
                p.contact,
            ));
        }
        let nc = contacts.len();
        let nd = 4 * nc;
        let scale: Vec<f64> = contacts
            .iter()
            .flat_map(|c| {
                let a = c.semi_axis_a_m().unwrap_or(1e-3);
                [c.n0, c.n0, c.n0, c.n0 * a]
            })
            .collect();
        // Selectors, stacked (nd × 6).
        let mut sel = [[0.0; 6]; ND];
        for (k, a) in case.active().iter().enumerate() {
            for (r, row) in a.point.selector().iter().enumerate() {
                sel[4 * k + r] = *row;
            }
        }
        // Modes.
        let mut rng = rand_pcg::Pcg64::seed_from_u64(p.seed);
        let cmodes = case.wheel().modes();
        let mut modes: Vec<ModeState> = cmodes
            .iter()
            .zip(wheel.modes())
            .map(|(m, w)| {
                let transl = (0..nc)
                    .flat_map(|k| [4 * k, 4 * k + 1, 4 * k + 2])
                    .map(|i| m.shape[i].abs())
                    .fold(0.0, f64::max);
                let sign = if rng.next_u32() & 1 == 0 { 1.0 } else { -1.0 };
                let v0 = if transl > 0.0 {
                    sign * p.perturbation_m_s / transl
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
            .collect();
        let mut rail: Option<RailStepper> = self.rail.as_ref().map(|r| r.discretise(h));
        // Implicit matrices C_u, C_v.
        let mut cu = [[0.0; ND]; ND];
        let mut cv = [[0.0; ND]; ND];
        for m in &modes {
            for i in 0..nd {
                for j in 0..nd {
                    cu[i][j] += m.step.b[0] * m.psi[i] * m.psi[j];
                    cv[i][j] += m.step.b[1] * m.psi[i] * m.psi[j];
                }
            }
        }
        if let Some(r) = &rail {
            let su = congruence(&sel, &r.u0, nd);
            let sv = congruence(&sel, &r.v0, nd);
            for i in 0..nd {
                for j in 0..nd {
                    cu[i][j] += su[i][j];
                    cv[i][j] += sv[i][j];
                }
            }
        }
        // Newton matrix (I − J₀ C)⁻¹ with the linearised law's Jacobian; refreshed with the
        // actual Jacobian when the iterations contract slowly (e.g. a contact that sticks,
        // whose creep stiffness exceeds the full-slip slope by orders of magnitude).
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
        let singular = || {
            invalid(
                "time_step_s",
                h,
                "a step for which the contact equations are solvable (I − J C regular)",
            )
        };
        let mut newton = newton_matrix(&ju, &jv, &cu, &cv, nd).ok_or_else(singular)?;
        let f0: Vec<f64> = contacts
            .iter()
            .flat_map(|c| [c.force0[0], c.force0[1], -c.n0, c.force0[2]])
            .collect();
        // Contact forces for a relative state; returns the dynamic force vector and the
        // per-contact details.
        let evaluate =
            |du: &[f64; ND], dv: &[f64; ND], t: f64| -> Result<([f64; ND], [ContactSample; 2])> {
                let mut f = [0.0; ND];
                let mut out = [ContactSample::default(); 2];
                for (k, c) in contacts.iter().enumerate() {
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
            };
        let steps = self.steps();
        let window = p
            .analysis_window_s
            .unwrap_or((0.1f64).min(p.duration_s / 4.0));
        let window_start = steps.saturating_sub((window / h).round() as usize);
        let mut samples = Vec::with_capacity(steps / p.record_every + 1);
        let mut modal = ModalWindow {
            start_time_s: window_start as f64 * h,
            time_step_s: h,
            velocity: vec![Vec::with_capacity(steps - window_start + 1); modes.len()],
        };
        let mut stats = SolverStats::default();
        // Initial state: q = 0, q̇ = perturbation, rail at rest.
        let mut uw = [0.0; ND];
        let mut vw = [0.0; ND];
        for m in &modes {
            for i in 0..nd {
                vw[i] += m.psi[i] * m.x[1];
            }
        }
        let (mut f, details) = evaluate(&[0.0; ND], &vw, 0.0)?;
        let mut f_prev = f;
        let mut ur = [0.0; 6];
        let mut vr = [0.0; 6];
        let record = |t: f64,
                      modes: &[ModeState],
                      details: &[ContactSample; 2],
                      f: &[f64; ND],
                      du: &[f64; ND],
                      dv: &[f64; ND],
                      vw: &[f64; ND],
                      r: &[f64; 6],
                      vr: &[f64; 6]| {
            let mut s = Sample {
                time_s: t,
                contacts: *details,
                ..Sample::default()
            };
            for (k, c) in contacts.iter().enumerate() {
                s.contacts[k].wheel_velocity =
                    [vw[4 * k], vw[4 * k + 1], vw[4 * k + 2], vw[4 * k + 3]];
                for i in [0usize, 1, 3] {
                    s.friction_power_w += f[4 * k + i] * dv[4 * k + i];
                }
                s.hertz_energy_j += c.hertz_energy(du[4 * k + 2]);
            }
            for m in modes {
                let (q, qd) = (m.x[0], m.x[1]);
                s.damping_power_w += 2.0 * m.zeta * m.omega * qd * qd;
                s.wheel_energy_j += 0.5 * (qd * qd + m.omega * m.omega * q * q);
                for d in 0..6 {
                    s.point0_velocity[d] += m.phi0[d] * qd;
                }
            }
            s.rail_power_w = (0..6).map(|d| r[d] * vr[d]).sum();
            s
        };
        samples.push(record(
            0.0, &modes, &details, &f, &uw, &vw, &vw, &[0.0; 6], &vr,
        ));
        if window_start == 0 {
            for (m, v) in modes.iter().zip(modal.velocity.iter_mut()) {
                v.push(m.x[1]);
            }
        }
        // Modal velocities over the first INITIAL_WINDOW_S (starting levels).
        let initial_steps = ((INITIAL_WINDOW_S.min(p.duration_s) / h).round() as usize).max(1);
        let mut initial = ModalWindow {
            start_time_s: 0.0,
            time_step_s: h,
            velocity: modes.iter().map(|m| vec![m.x[1]]).collect(),
        };
        for n in 1..=steps {
            let t = n as f64 * h;
            // Predictors.
            uw = [0.0; ND];
            vw = [0.0; ND];
            for m in &mut modes {
                let pm: f64 = (0..nd).map(|i| m.psi[i] * f[i]).sum();
                m.x_pred = m.step.predict(m.x, pm);
                for i in 0..nd {
                    uw[i] += m.psi[i] * m.x_pred[0];
                    vw[i] += m.psi[i] * m.x_pred[1];
                }
            }
            let (ur_pred, vr_pred) = match &mut rail {
                Some(r) => r.predict(),
                None => ([0.0; 6], [0.0; 6]),
            };
            let mut du_pred = uw;
            let mut dv_pred = vw;
            for i in 0..nd {
                du_pred[i] -= (0..6).map(|d| sel[i][d] * ur_pred[d]).sum::<f64>();
                dv_pred[i] -= (0..6).map(|d| sel[i][d] * vr_pred[d]).sum::<f64>();
            }
            // Implicit solve.
            let mut g = [0.0; ND];
            for i in 0..nd {
                g[i] = 2.0 * f[i] - f_prev[i];
            }
            let mut iterations = 0;
            let mut refreshes = 0;
            let relative =
                |r: &[f64; ND]| (0..nd).map(|i| (r[i] / scale[i]).abs()).fold(0.0, f64::max);
            // Residual R(g) = F(g) − F₀ − g and the contact details at g.
            let residual = |g: &[f64; ND]| -> Result<Iterate> {
                let mut du = du_pred;
                let mut dv = dv_pred;
                for i in 0..nd {
                    for j in 0..nd {
                        du[i] += cu[i][j] * g[j];
                        dv[i] += cv[i][j] * g[j];
                    }
                }
                let (fe, d) = evaluate(&du, &dv, t)?;
                let mut r = [0.0; ND];
                for i in 0..nd {
                    r[i] = fe[i] - g[i];
                }
                Ok((r, d, du, dv))
            };
            let (mut res, mut details, _, _) = residual(&g)?;
            iterations += 1;
            loop {
                let mut step = [0.0; ND];
                for i in 0..nd {
                    step[i] = (0..nd).map(|j| newton[i][j] * res[j]).sum();
                }
                let correction = relative(&step);
                if correction <= p.tolerance {
                    for i in 0..nd {
                        g[i] += step[i];
                    }
                    break;
                }
                if iterations >= p.max_iterations {
                    return Err(TimeError::NoConvergence {
                        time_s: t,
                        iterations,
                        correction,
                        tolerance: p.tolerance,
                    });
                }
                // Backtracking on the scaled residual (FASTSIM's slope jumps between
                // adhesion and slip can make a full step overshoot).
                let norm = relative(&res);
                let mut alpha = 1.0;
                let (g_try, next) = loop {
                    let mut g_try = g;
                    for i in 0..nd {
                        g_try[i] += alpha * step[i];
                    }
                    let next = residual(&g_try)?;
                    iterations += 1;
                    if relative(&next.0) <= (1.0 - 1e-4 * alpha) * norm || alpha < 1.0 / 64.0 {
                        break (g_try, next);
                    }
                    alpha *= 0.5;
                };
                let slow = relative(&next.0) > 0.25 * norm;
                g = g_try;
                let (du_it, dv_it);
                (res, details, du_it, dv_it) = next;
                if slow && refreshes < MAX_REFRESHES {
                    let (ju, jv) = jacobian(&contacts, &du_it, &dv_it, &details, t)?;
                    newton = newton_matrix(&ju, &jv, &cu, &cv, nd).ok_or_else(singular)?;
                    stats.jacobian_updates += 1;
                    refreshes += 1;
                }
            }
            stats.iterations += iterations;
            stats.max_iterations = stats.max_iterations.max(iterations);
            for (k, d) in details[..nc].iter().enumerate() {
                if d.normal_n <= 0.0 {
                    stats.steps_without_contact[k] += 1;
                }
            }
            f_prev = f;
            f = g;
            // Commit.
            for m in &mut modes {
                let pm: f64 = (0..nd).map(|i| m.psi[i] * f[i]).sum();
                m.x = [
                    m.x_pred[0] + m.step.b[0] * pm,
                    m.x_pred[1] + m.step.b[1] * pm,
                ];
            }
            let mut r = [0.0; 6];
            for d in 0..6 {
                r[d] = -(0..nd).map(|i| sel[i][d] * f[i]).sum::<f64>();
            }
            if let Some(rs) = &mut rail {
                rs.commit(&r);
                for d in 0..6 {
                    ur[d] = ur_pred[d] + (0..6).map(|e| rs.u0[d][e] * r[e]).sum::<f64>();
                    vr[d] = vr_pred[d] + (0..6).map(|e| rs.v0[d][e] * r[e]).sum::<f64>();
                }
            }
            stats.steps += 1;
            if n >= window_start {
                for (m, v) in modes.iter().zip(modal.velocity.iter_mut()) {
                    v.push(m.x[1]);
                }
            }
            if n < initial_steps {
                for (m, v) in modes.iter().zip(initial.velocity.iter_mut()) {
                    v.push(m.x[1]);
                }
            }
            if n % p.record_every == 0 {
                let mut du = [0.0; ND];
                let mut dv = [0.0; ND];
                let mut vwc = [0.0; ND];
                for m in &modes {
                    for i in 0..nd {
                        du[i] += m.psi[i] * m.x[0];
                        vwc[i] += m.psi[i] * m.x[1];
                    }
                }
                for i in 0..nd {
                    dv[i] = vwc[i] - (0..6).map(|d| sel[i][d] * vr[d]).sum::<f64>();
                    du[i] -= (0..6).map(|d| sel[i][d] * ur[d]).sum::<f64>();
                }
                samples.push(record(t, &modes, &details, &f, &du, &dv, &vwc, &r, &vr));
            }
            if n % 1024 == 0 {
                progress(n, steps);
            }
        }
        progress(steps, steps);
        Ok(Simulation {
            time_step_s: h,
            record_every: p.record_every,
            contacts: contacts
                .iter()
                .map(|c| SteadyContact {
                    index: c.index,
                    name: input.contacts[c.index].name.clone(),
                    normal_force_n: c.n0,
                    tangential: c.force0,
                    creepage: c.creep0,
                    approach_m: c.delta0,
                    hertz_stiffness_n_per_m: c.k_hertz,
                })
                .collect(),
            samples,
            modes: wheel.modes().to_vec(),
            modal_window: modal,
            initial_window_s: initial_steps as f64 * h,
            initial_modal_window: initial,
            solver: stats,
            rail: self.rail.as_ref().map(|r| r.report().clone()),
        })
    }
}

/// `(I − J_u C_u − J_v C_v)⁻¹`.
fn newton_matrix(ju: &Mat8, jv: &Mat8, cu: &Mat8, cv: &Mat8, nd: usize) -> Option<Mat8> {
    let mut a = [[0.0; ND]; ND];
    for i in 0..nd {
        for j in 0..nd {
            let jc: f64 = (0..nd)
                .map(|l| ju[i][l] * cu[l][j] + jv[i][l] * cv[l][j])
                .sum();
            a[i][j] = f64::from(u8::from(i == j)) - jc;
        }
    }
    invert(&a, nd)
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

/// `S M Sᵀ` for the stacked selectors (first `nd` rows).
fn congruence(sel: &[[f64; 6]; ND], m: &[[f64; 6]; 6], nd: usize) -> Mat8 {
    let mut out = [[0.0; ND]; ND];
    for i in 0..nd {
        for j in 0..nd {
            out[i][j] = (0..6)
                .map(|a| sel[i][a] * (0..6).map(|b| m[a][b] * sel[j][b]).sum::<f64>())
                .sum();
        }
    }
    out
}

/// Inverse of the leading n×n block by Gauss–Jordan elimination with partial pivoting.
fn invert(a: &Mat8, n: usize) -> Option<Mat8> {
    let mut m = *a;
    let mut inv = [[0.0; ND]; ND];
    for (i, row) in inv.iter_mut().enumerate().take(n) {
        row[i] = 1.0;
    }
    for col in 0..n {
        let piv = (col..n).max_by(|&x, &y| m[x][col].abs().total_cmp(&m[y][col].abs()))?;
        if m[piv][col].abs() < 1e-300 || !m[piv][col].is_finite() {
            return None;
        }
        m.swap(col, piv);
        inv.swap(col, piv);
        let d = m[col][col];
        for j in 0..n {
            m[col][j] /= d;
            inv[col][j] /= d;
        }
        for r in 0..n {
            if r != col {
                let factor = m[r][col];
                if factor != 0.0 {
                    for j in 0..n {
                        m[r][j] -= factor * m[col][j];
                        inv[r][j] -= factor * inv[col][j];
                    }
                }
            }
        }
    }
    Some(inv)
}
