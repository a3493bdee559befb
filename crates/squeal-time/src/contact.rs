//! One contact in the time domain: Hertz normal force and FASTSIM tangential force on the
//! instantaneous approach and creepages, or their linearisation.
//!
//! # Model (docs/design.md: forces on the wheel, sliding velocity = wheel − rail, F₃ = −N)
//! With the relative normal displacement Δu₃ (wheel minus rail along z_k, positive into the
//! rail) and the relative velocities Δv = (Δv_x, Δv_y, Δω_z) at the contact:
//!
//! ```text
//! δ = δ₀ + Δu₃,   N = N₀ (δ/δ₀)^{3/2} for δ > 0, N = 0 otherwise   (Hertz: N ∝ δ^{3/2})
//! γ = γ₀ + Δv / V₀   (spin: Δω_z / V₀, 1/m)
//! (F_x, F_y, M_z) = FASTSIM(γ, N) with the friction law on γ         (0 when N = 0)
//! ```
//!
//! δ₀ is the Hertz approach at N₀, so that k_H = dN/dδ = 3N₀/(2δ₀) at the steady state (the
//! loop's Hertz spring), and the steady state (Δu = 0, Δv = 0) reproduces the steady forces
//! of the frequency-domain model exactly (same function, same arguments). The contact
//! ellipse follows N through the same Hertz shape (a, b ∝ N^{1/3}); loss of contact gives a
//! zero force, never a negative one.
//!
//! The linearised law is the loop's: `N = N₀ + k_H Δu₃` and
//! `F_t = F_t0 + K Δv + H (F₃ − F₃₀) = F_t0 + K Δv − H (N − N₀)` (K, H from
//! `contact_fastsim::ContactLaw::linearise` through `squeal-loop`), no clipping.

use contact_fastsim::{ContactError, Creepage, FrictionModel, Linearisation};

/// Which contact law the simulation uses (`contact_law` of the result files).
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Default,
    serde::Serialize,
    serde::Deserialize,
    schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum ContactModel {
    /// Hertz and FASTSIM with the friction law on the instantaneous state (default).
    #[default]
    Nonlinear,
    /// The loop's linearisation (K, H, k_H) about the steady state: for checks against the
    /// closed-loop poles.
    Linearised,
}

/// The force of one contact for a given relative state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactForce {
    /// Normal load N ≥ 0 (nonlinear law), N.
    pub normal_n: f64,
    /// Force and spin moment on the wheel (F_x, F_y, M_z), N and N m.
    pub tangential: [f64; 3],
    /// Instantaneous creepages (γ_x, γ_y, γ_sp in 1/m).
    pub creepage: [f64; 3],
}

/// A contact ready for the time domain: the case's law (built once in
/// `squeal_loop::CaseModel`) and its linearisation.
#[derive(Debug, Clone)]
pub(crate) struct TimeContact<'a> {
    law: &'a contact_fastsim::ContactLaw<FrictionModel>,
    model: ContactModel,
    pub index: usize,
    pub n0: f64,
    pub delta0: f64,
    pub k_hertz: f64,
    pub force0: [f64; 3],
    pub creep0: [f64; 3],
    k: [[f64; 3]; 3],
    h: [f64; 3],
    speed: f64,
}

impl<'a> TimeContact<'a> {
    pub fn new(
        law: &'a contact_fastsim::ContactLaw<FrictionModel>,
        linearisation: &Linearisation,
        creep0: Creepage,
        index: usize,
        speed_m_s: f64,
        model: ContactModel,
    ) -> Self {
        let hz = linearisation.state.hertz;
        Self {
            law,
            model,
            index,
            n0: hz.normal_force_n,
            delta0: hz.approach_m,
            k_hertz: hz.stiffness_n_per_m,
            force0: linearisation.state.force.to_array(),
            creep0: creep0.to_array(),
            k: linearisation.k,
            h: linearisation.h,
            speed: speed_m_s,
        }
    }

    /// The semi-axis a at N₀, m (scale of the spin moment).
    pub fn semi_axis_a_m(&self) -> Result<f64, ContactError> {
        Ok(self.law.hertz(self.n0)?.semi_axis_a_m)
    }

    /// The Hertz spring's potential relative to the steady state,
    /// `V(δ) = ∫_{δ₀}^{δ} (N(s) − N₀) ds` (J).
    pub fn hertz_energy(&self, du_n: f64) -> f64 {
        match self.model {
            ContactModel::Linearised => 0.5 * self.k_hertz * du_n * du_n,
            ContactModel::Nonlinear => {
                let g = |d: f64| 0.4 * self.n0 * self.delta0 * (d.max(0.0) / self.delta0).powf(2.5);
                g(self.delta0 + du_n) - g(self.delta0) - self.n0 * du_n
            }
        }
    }

    /// The normal load for the relative normal displacement `du_n` (m) and its derivative
    /// dN/dΔu₃.
    pub fn normal(&self, du_n: f64) -> (f64, f64) {
        match self.model {
            ContactModel::Linearised => (self.n0 + self.k_hertz * du_n, self.k_hertz),
            ContactModel::Nonlinear => {
                let r = (self.delta0 + du_n) / self.delta0;
                if r > 0.0 {
                    let s = r.sqrt();
                    (self.n0 * r * s, self.k_hertz * s)
                } else {
                    (0.0, 0.0)
                }
            }
        }
    }

    /// The force at normal load `n` and relative velocities `dv` (m/s, m/s, rad/s).
    pub fn tangential(&self, n: f64, dv: &[f64; 3]) -> Result<ContactForce, ContactError> {
        let creepage: [f64; 3] = std::array::from_fn(|i| self.creep0[i] + dv[i] / self.speed);
        let tangential = match self.model {
            ContactModel::Linearised => std::array::from_fn(|i| {
                self.force0[i] + (0..3).map(|j| self.k[i][j] * dv[j]).sum::<f64>()
                    - self.h[i] * (n - self.n0)
            }),
            ContactModel::Nonlinear => {
                if n > 0.0 {
                    self.law
                        .evaluate(&Creepage::from_array(creepage), n)?
                        .force
                        .to_array()
                } else {
                    [0.0; 3]
                }
            }
        };
        Ok(ContactForce {
            normal_n: n,
            tangential,
            creepage,
        })
    }

    /// The exact derivatives `∂(F_x, F_y, M_z)/∂(Δv_x, Δv_y, Δω_z, N)` of [`Self::tangential`]
    /// at the same arguments: the nonlinear law's from `ContactLaw::evaluate_with_jacobian`
    /// (one pass over FASTSIM's grid; ∂γ/∂Δv = 1/V₀), zero when unloaded; the linearised
    /// law's K and −H.
    pub fn tangential_jacobian(
        &self,
        n: f64,
        dv: &[f64; 3],
    ) -> Result<[[f64; 4]; 3], ContactError> {
        Ok(match self.model {
            ContactModel::Linearised => {
                std::array::from_fn(|r| [self.k[r][0], self.k[r][1], self.k[r][2], -self.h[r]])
            }
            ContactModel::Nonlinear if n > 0.0 => {
                let creepage = std::array::from_fn(|i| self.creep0[i] + dv[i] / self.speed);
                let j = self
                    .law
                    .evaluate_with_jacobian(&Creepage::from_array(creepage), n)?
                    .jacobian;
                j.map(|row| {
                    let v = self.speed;
                    [row[0] / v, row[1] / v, row[2] / v, row[3]]
                })
            }
            ContactModel::Nonlinear => [[0.0; 4]; 3],
        })
    }

    /// ∂F_t/∂Δv (= K) and ∂F_t/∂N (= −H) of the linearised law, for the Newton matrix.
    pub fn jacobian(&self) -> ([[f64; 3]; 3], [f64; 3]) {
        (self.k, self.h.map(|v| -v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use contact_fastsim::*;

    fn tread_law() -> ContactLaw<FrictionModel> {
        let material = ContactMaterial::same(&ElasticMaterial::STEEL).unwrap();
        let geometry = ContactGeometry::Radii(PrincipalRadii {
            wheel_rolling_m: 0.34,
            wheel_transverse_m: None,
            rail_transverse_m: Some(0.3),
            rail_rolling_m: None,
        });
        let friction = FrictionModel::Falling(FallingFriction {
            mu_static: 0.3,
            lambda: 0.8,
            kappa: 0.05,
        });
        ContactLaw::new(
            &geometry,
            material,
            21e3,
            friction,
            FastsimParams::default(),
        )
        .unwrap()
    }

    fn contact(law: &ContactLaw<FrictionModel>, model: ContactModel) -> TimeContact<'_> {
        let creep = Creepage {
            x: 0.0048,
            y: -0.054,
            spin_per_m: 0.15,
        };
        let lin = law.linearise(&creep, 21e3, 2.5).unwrap();
        TimeContact::new(law, &lin, creep, 0, 2.5, model)
    }

    #[test]
    // Exact equality is the point: the same function at the same arguments.
    #[allow(clippy::float_cmp)]
    fn steady_state_reproduces_the_linearisation_point() {
        for model in [ContactModel::Nonlinear, ContactModel::Linearised] {
            let law = tread_law();
            let c = contact(&law, model);
            let (n, k) = c.normal(0.0);
            assert_eq!(n, c.n0);
            assert_eq!(k, c.k_hertz);
            let f = c.tangential(n, &[0.0; 3]).unwrap();
            assert_eq!(f.tangential, c.force0);
            assert_eq!(f.creepage, c.creep0);
        }
    }

    #[test]
    fn hertz_law_and_its_energy() {
        let law = tread_law();
        let c = contact(&law, ContactModel::Nonlinear);
        // N ∝ δ^{3/2}: doubling the approach multiplies the load by 2^{3/2}.
        let (n2, _) = c.normal(c.delta0);
        assert!((n2 / c.n0 - 2f64.powf(1.5)).abs() < 1e-12);
        // Separated: no force, never a negative one.
        assert_eq!(c.normal(-1.01 * c.delta0), (0.0, 0.0));
        // dV/dΔu = N − N₀ (central difference, error O(h²) relative ~1e-10).
        for du in [-0.5 * c.delta0, 0.3 * c.delta0, -1.5 * c.delta0] {
            let h = 1e-5 * c.delta0;
            let dv = (c.hertz_energy(du + h) - c.hertz_energy(du - h)) / (2.0 * h);
            let (n, _) = c.normal(du);
            assert!(
                (dv - (n - c.n0)).abs() < 1e-6 * c.n0,
                "{dv} vs {}",
                n - c.n0
            );
        }
    }

    #[test]
    fn linearised_law_is_the_tangent_of_the_nonlinear_one() {
        let law = tread_law();
        let nl = contact(&law, ContactModel::Nonlinear);
        let li = contact(&law, ContactModel::Linearised);
        // A small state: the two laws agree to second order. Steps 1e-4 of the creep
        // velocity V0 γ and of δ₀: the quadratic remainder is ~1e-8 of μN relative.
        let dv = [2.5 * 0.054 * 1e-4, -2.5 * 0.054 * 1e-4, 2.5 * 0.15 * 1e-4];
        let du = 1e-4 * nl.delta0;
        let (n_nl, _) = nl.normal(du);
        let (n_li, _) = li.normal(du);
        assert!((n_nl - n_li).abs() < 1e-7 * nl.n0);
        let f_nl = nl.tangential(n_nl, &dv).unwrap().tangential;
        let f_li = li.tangential(n_li, &dv).unwrap().tangential;
        let a = nl.semi_axis_a_m().unwrap();
        for i in 0..3 {
            let scale = if i == 2 { 0.3 * nl.n0 * a } else { 0.3 * nl.n0 };
            let change = (f_li[i] - nl.force0[i]).abs();
            assert!(
                (f_nl[i] - f_li[i]).abs() < 1e-3 * change + 1e-7 * scale,
                "component {i}: {} vs {} (change {change})",
                f_nl[i],
                f_li[i]
            );
        }
    }

    #[test]
    fn tangential_jacobian_is_the_slope_of_the_force() {
        // Central differences of `tangential` in Δv (steps 1e-6 of the creep velocity
        // V₀|γ_y|) and in N (1e-6 N₀), off the steady state. One FASTSIM element switching
        // between stick and slip inside a step changes the slope by ~1/1600 of it (40×40
        // grid), so 1e-3 of each column's scale (μN per creepage, μN per load) separates
        // the exact slope from a wrong chain rule (a factor V₀ = 2.5) or a swapped column.
        let law = tread_law();
        for model in [ContactModel::Nonlinear, ContactModel::Linearised] {
            let c = contact(&law, model);
            let a = c.semi_axis_a_m().unwrap();
            let (n, dv) = (1.1 * c.n0, [0.01, -0.02, 0.05]);
            let j = c.tangential_jacobian(n, &dv).unwrap();
            let v = c.speed;
            let gxy = 0.054;
            let x_scale = [v * gxy, v * gxy, v * gxy / a, c.n0];
            let row_scale = [1.0, 1.0, a];
            for col in 0..4 {
                let at = |sign: f64| {
                    let mut w = dv;
                    let mut m = n;
                    if col < 3 {
                        w[col] += sign * 1e-6 * x_scale[col];
                    } else {
                        m += sign * 1e-6 * x_scale[col];
                    }
                    c.tangential(m, &w).unwrap().tangential
                };
                let (fp, fm) = (at(1.0), at(-1.0));
                for r in 0..3 {
                    let fd = (fp[r] - fm[r]) / (2e-6 * x_scale[col]);
                    let tol = 1e-3 * 0.3 * n * row_scale[r] / x_scale[col];
                    assert!(
                        (j[r][col] - fd).abs() <= tol,
                        "{model:?} ∂F{r}/∂x{col}: exact {} vs differences {fd}",
                        j[r][col]
                    );
                }
            }
        }
    }
}
