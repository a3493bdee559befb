//! The contact solve of one step: Newton iterations on the end-of-step contact force with
//! backtracking on the scaled residual and refreshes of the contact Jacobian.

#[cfg(doc)]
use super::predictor::ForceHistory;
use super::{MAX_REFRESHES, Prediction, Stepper};
use crate::contact::TimeContact;
use crate::dense::{Mat8, ND, add_mul, dot, invert};
use crate::error::{Result, TimeError, invalid};
use crate::simulation::ContactSample;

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

impl Stepper<'_> {
    /// Contact solve: the end-of-step force f of `f = F(Δu* + C_u f, Δv* + C_v f) − F₀` by
    /// Newton iterations from the prediction of [`ForceHistory::predict`] (the quadratic
    /// extrapolation of the last three forces, `3 f_n − 3 f_{n−1} + f_{n−2}`, error O(h³) on
    /// a smooth history; in a limit cycle the increment of the same phase one lag earlier,
    /// or its extrapolation from two lags back, with the Newton matrix that step ended
    /// with), each step
    /// backtracked on the scaled residual (FASTSIM's slope jumps between adhesion and slip
    /// can make a full step overshoot), the Newton matrix refreshed from the actual contact
    /// Jacobian when an iteration contracts by less than 4 and otherwise corrected by
    /// Broyden's update after every iteration (so it follows the state between refreshes), the
    /// iterations stopped when the error estimate of [`error_estimate`] is below tolerance.
    pub(super) fn solve_contacts(&mut self, pred: &Prediction, t: f64) -> Result<[f64; ND]> {
        let nd = self.nd;
        let mut g = self.history.predict();
        if let Some(m) = self.history.lagged_matrices() {
            self.newton = m.newton;
            self.jacobian = m.jacobian;
            self.stats.periodic_starts += 1;
        }
        let mut refreshes = 0;
        let mut jacobian_evaluations = 0;
        let mut it = self.iterate(pred, &g, t)?;
        let mut iterations = 1;
        let mut last_correction = None;
        loop {
            let mut step = [0.0; ND];
            for i in 0..nd {
                step[i] = dot(&self.newton[i][..nd], &it.residual[..nd]);
            }
            let correction = self.relative(&step);
            let estimate = error_estimate(correction, last_correction);
            last_correction = Some(correction);
            if estimate <= self.tolerance {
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
            let refresh = self.relative(&next.residual) > 0.25 * norm && refreshes < MAX_REFRESHES;
            if !refresh {
                self.broyden(&g_try, &g, &next.residual, &it.residual);
            }
            g = g_try;
            it = next;
            if refresh {
                // Only the contacts whose own residual kept above a quarter of the last
                // iteration's: the weakly coupled flange back need not follow a tread that
                // sticks (at least one contact qualifies, the one that set the test).
                for k in 0..self.contacts.len() {
                    let rk = self.relative_block(&it.residual, k);
                    if rk > 0.25 * norm {
                        self.refresh_jacobian(k, &it, t)?;
                        jacobian_evaluations += 1;
                    }
                }
                self.newton = self.newton_matrix(&self.jacobian.0, &self.jacobian.1)?;
                self.stats.jacobian_updates += 1;
                refreshes += 1;
            }
        }
        self.details = it.contacts;
        self.stats
            .count_law_evaluations(self.contacts.len() * iterations + jacobian_evaluations);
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
    pub(super) fn contact_forces(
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

    /// Broyden's update of the Newton matrix from the last step, g → `g_next` with
    /// residuals r → `r_next` (Broyden 1965; the "good" update of the inverse, Kelley,
    /// Iterative Methods for Linear and Nonlinear Equations, SIAM 1995, Sect. 7.3; Nocedal &
    /// Wright, Sect. 11.1). M ≈ −(∂R/∂g)⁻¹ = (I − JC)⁻¹ maps residuals to steps; the update
    /// is the smallest change of M, in the force-scaled inner product (w = s / scale²), that
    /// makes it reproduce the step just taken: `M⁺ y = −s` with s = g_next − g,
    /// y = r_next − r, `M⁺ = M − (s + M y)(wᵀM)/(wᵀM y)`. Skipped when wᵀM y is not
    /// clearly away from 0 (the update would be unbounded).
    fn broyden(&mut self, g_next: &[f64; ND], g: &[f64; ND], r_next: &[f64; ND], r: &[f64; ND]) {
        let nd = self.nd;
        let mut s = [0.0; ND];
        let mut y = [0.0; ND];
        let mut w = [0.0; ND];
        for i in 0..nd {
            s[i] = g_next[i] - g[i];
            y[i] = r_next[i] - r[i];
            w[i] = s[i] / (self.scale[i] * self.scale[i]);
        }
        broyden_update(&mut self.newton, &s, &y, &w, nd);
    }

    /// Largest entry of contact k's block of `r` relative to the force scale.
    fn relative_block(&self, r: &[f64; ND], k: usize) -> f64 {
        (4 * k..4 * k + 4)
            .map(|i| (r[i] / self.scale[i]).abs())
            .fold(0.0, f64::max)
    }

    /// Largest entry of `r` relative to the force scale.
    fn relative(&self, r: &[f64; ND]) -> f64 {
        (0..self.nd)
            .map(|i| (r[i] / self.scale[i]).abs())
            .fold(0.0, f64::max)
    }

    /// `(I − J_u C_u − J_v C_v)⁻¹`; an error if the step makes it singular.
    pub(super) fn newton_matrix(&self, ju: &Mat8, jv: &Mat8) -> Result<Mat8> {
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
}

/// The linearised law's Jacobian at the steady state: `∂F₃/∂Δu₃ = −k_H`,
/// `∂F_t/∂Δu₃ = ∂F_t/∂N · dN/dΔu₃ = −H k_H` and `∂F_t/∂Δv = K`.
pub(super) fn linearised_jacobian(contacts: &[TimeContact]) -> (Mat8, Mat8) {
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

impl Stepper<'_> {
    /// Contact k's block of the kept Jacobian refreshed at the iterate's state: the exact
    /// Hertz slope dN/dΔu₃ and the exact derivatives of the tangential law in the three
    /// relative velocities and in the load ([`TimeContact::tangential_jacobian`]: one
    /// evaluation with the Jacobian), i.e. the slope of the discrete FASTSIM force at the
    /// state. The other contact's block keeps the state of its last refresh (or the
    /// linearised law's). Where the solution sits on a kink of the creep curve (full-slip
    /// onset, or an element of FASTSIM's grid changing between adhesion and slip), the
    /// iterations alternate across it and the backtracking halves the overshoot.
    fn refresh_jacobian(&mut self, k: usize, it: &Iterate, t: f64) -> Result<()> {
        let c = &self.contacts[k];
        let (ju, jv) = &mut self.jacobian;
        let idx = [4 * k, 4 * k + 1, 4 * k + 3];
        let n_idx = 4 * k + 2;
        let (n, dn) = c.normal(it.du[n_idx]);
        ju[n_idx][n_idx] = -dn;
        let j = c
            .tangential_jacobian(n, &[it.dv[idx[0]], it.dv[idx[1]], it.dv[idx[2]]])
            .map_err(|cause| TimeError::Contact {
                contact: c.index,
                time_s: t,
                cause,
            })?;
        for r in 0..3 {
            for s in 0..3 {
                jv[idx[r]][idx[s]] = j[r][s];
            }
            ju[idx[r]][n_idx] = j[r][3] * dn;
        }
        Ok(())
    }
}

/// The secant update of [`Stepper::broyden`] on the leading n×n block of M:
/// `M ← M − (s + M y)(wᵀM)/(wᵀM y)`, unless `|wᵀM y| ≤ 1e-12 |wᵀs|` or it is not finite.
fn broyden_update(m: &mut Mat8, s: &[f64; ND], y: &[f64; ND], w: &[f64; ND], nd: usize) {
    let mut my = [0.0; ND];
    let mut wm = [0.0; ND];
    for i in 0..nd {
        my[i] = dot(&m[i][..nd], &y[..nd]);
    }
    for j in 0..nd {
        wm[j] = (0..nd).map(|i| w[i] * m[i][j]).sum();
    }
    let den = dot(&wm[..nd], &y[..nd]);
    if !den.is_finite() || den.abs() <= 1e-12 * dot(&w[..nd], &s[..nd]).abs() {
        return;
    }
    for i in 0..nd {
        let u = (s[i] + my[i]) / den;
        for j in 0..nd {
            m[i][j] -= u * wm[j];
        }
    }
}

/// The error of the iterate a Newton correction of relative size `correction` is applied to
/// gives: with the previous correction of the step, the observed contraction
/// θ = correction / previous bounds the error left after it by `θ/(1 − θ) · correction`
/// (Hairer & Wanner, Solving Ordinary Differential Equations II, 2nd ed., Sect. IV.8, the
/// simplified-Newton stopping test); never above the correction itself, which is the
/// estimate on a step's first iteration (no θ yet) and whenever θ ≥ 1/2.
fn error_estimate(correction: f64, previous: Option<f64>) -> f64 {
    match previous {
        Some(p) if correction < 0.5 * p => correction * correction / (p - correction),
        _ => correction,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn broyden_update_satisfies_the_secant_condition() {
        // A 5×5 M and a step: afterwards M y = −s up to round-off, and the change of M is of
        // rank one, along s + M y.
        let nd = 5;
        let mut m = [[0.0; ND]; ND];
        for i in 0..nd {
            for j in 0..nd {
                m[i][j] = ((i * 3 + j * 5) % 7) as f64 * 0.1 - 0.3;
            }
            m[i][i] += 2.0;
        }
        let s = [1.0, -2.0, 0.5, 3.0, -1.0, 0.0, 0.0, 0.0];
        let y = [0.3, 0.1, -0.7, 0.2, 0.9, 0.0, 0.0, 0.0];
        let w = s.map(|v| v / 4.0);
        let before = m;
        broyden_update(&mut m, &s, &y, &w, nd);
        for i in 0..nd {
            let my = dot(&m[i][..nd], &y[..nd]);
            assert!((my + s[i]).abs() < 1e-13, "row {i}: {my} vs {}", -s[i]);
        }
        // Rank one: every column changed along the same vector s + M y.
        let u: Vec<f64> = (0..nd)
            .map(|i| s[i] + dot(&before[i][..nd], &y[..nd]))
            .collect();
        for j in 0..nd {
            let d: Vec<f64> = (0..nd).map(|i| m[i][j] - before[i][j]).collect();
            let k = d[0] / u[0];
            for i in 0..nd {
                assert!((d[i] - k * u[i]).abs() < 1e-13, "column {j}");
            }
        }
        // A degenerate step (wᵀ M y = 0) leaves M alone.
        let mut m2 = before;
        broyden_update(&mut m2, &s, &[0.0; ND], &w, nd);
        assert_eq!(m2, before);
    }

    #[test]
    // The fall-back returns its argument unchanged: exact equality is the claim.
    #[allow(clippy::float_cmp)]
    fn error_estimate_is_the_contraction_bound_and_never_above_the_correction() {
        // θ = 0.1: the remaining error θ/(1 − θ) · c = c/9.
        assert!((error_estimate(1e-3, Some(1e-2)) - 1e-3 / 9.0).abs() < 1e-18);
        // No previous correction, or slow contraction: the correction itself.
        assert_eq!(error_estimate(1e-3, None), 1e-3);
        assert_eq!(error_estimate(6e-3, Some(1e-2)), 6e-3);
        assert_eq!(error_estimate(2e-2, Some(1e-2)), 2e-2);
    }
}
