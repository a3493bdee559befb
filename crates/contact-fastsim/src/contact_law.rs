//! One contact's force law and its linearisation about a steady state (paper Eq. 3.7–3.8).
//!
//! # Model
//! The tangential force on the wheel is one function `F_t(γ, N)`: Hertz gives the patch at
//! load N, the friction law gives μ for the creepage, FASTSIM gives the force. The squeal loop
//! needs its linearisation about the steady state (docs/design.md, "The loop", step 5):
//!
//! ```text
//! dF_t = K dV^s_t + H dF_3,    K = (1/V0) ∂F_t/∂γ  (3×3),   H = ∂F_t/∂F_3 = −∂F_t/∂N  (3)
//! ```
//!
//! since the dynamic creepage is V^s/V0 (spin: Ω^s_z/V0) and F_3 = −N is the normal force on
//! the wheel along z_k (which points into the rail). With F_t = μ N this is the paper's
//! `K = (N0/V0) ∂μ/∂γ` and `H = μ + N0 ∂μ/∂f3`, the signs fixed by the frames of
//! docs/design.md.
//! H contains the change of force with load through the patch size and, via
//! `γ_tot = √(γx² + γy² + (a γsp)²)`, through the falling friction law.
//!
//! # Numerical differentiation
//! Both K and H come from central differences of the same force function, so their signs
//! cannot drift apart. Step for creepage j: `h_j = 1e-4 · max(|γ_j|, γ_c,j)` with the
//! saturation scales `γ_c = μN / (G c² C11)`, `μN / (G c² C22)`, `μN / (G c³ C23)` (c² = ab);
//! for the load `h_N = 1e-4 N`. Truncation error is O(h²) relative to the scale of the creep
//! curve (≤ 1e-8 relative); round-off is O(ε/1e-4) ≈ 1e-12 relative; the discrete FASTSIM
//! grid makes F piecewise smooth with slope jumps of order 1/(nx ny) relative, which a
//! central difference averages. In full slip the oracle is exact (tests).
//!
//! # Exact Jacobian
//! [`ContactLaw::evaluate_with_jacobian`] gives the force and `∂(Fx, Fy, Mz)/∂(ξ, η, φ, N)`
//! of the same discrete function in one FASTSIM pass. FASTSIM runs once over forward-mode
//! dual numbers ([`crate::dual`]) seeded in ξ, η, φ, with patch and μ held fixed: this gives
//! `F` and `F_j = ∂F/∂γ_j|μ,N`, the saturation branch and the blended flexibilities included.
//! The rest follows exactly from a scaling property of the discrete algorithm:
//!
//! - For the fixed Hertz shape, a, b ∝ s = (N/N₀)^(1/3) (Johnson sect. 4.2). Kalker's
//!   coefficients depend on a/b only, so they do not change. The flexibilities scale as s,
//!   and the element lengths and strip positions do too. Then
//!   `F = G s² Ψ(ξ, η, φ s, m)` (and `Mz = G s³ Ψ_z(…)`) with the bound's scale
//!   `m = μ N / (G s²)`. The bound coefficient is ∝ μN/(a³b)·dx² or μN/(a²b)·dx, both
//!   ∝ m; the blend's saturation creepages are ∝ m and its spin term ∝ φ s.
//! - Ψ is positively homogeneous of degree 1: scaling every creepage and m by λ > 0 scales
//!   every stick increment and every bound by λ. The test `|q| > g` and the projection
//!   `q g/|q|` commute with that scaling, and the blend weights depend on ratios only. By
//!   Euler's theorem on homogeneous functions, `m ∂F/∂m = D := F − Σ_j γ_j F_j`.
//!
//! Hence, with `∂μ/∂γ_j` and `∂μ/∂a` from the friction law
//! ([`FrictionLaw::coefficient_gradient`]; μ depends on N through a when there is spin):
//!
//! ```text
//! ∂F/∂γ_j = F_j + (D/μ) ∂μ/∂γ_j
//! N ∂F/∂N = e F + (φ/3) F_φ + D (1/3 + (a/(3μ)) ∂μ/∂a),   e = 2/3 for Fx, Fy;  1 for Mz
//! ```
//!
//! D is ∂F/∂ln μ: zero in stick, F in full slip. These are identities of the discrete
//! algorithm, not approximations, so the result is the exact derivative of what
//! [`ContactLaw::evaluate`] computes, up to round-off. Where an element of the grid switches
//! between stick and slip, it is the derivative of the branch taken: F is continuous there,
//! and its slope jumps by O(1/(nx ny)). The time-domain contact solve needs this for its
//! Newton matrix. `linearise` keeps the central differences, so the frequency-domain results
//! do not change.

use crate::creepage::{Creepage, TangentialForce};
use crate::dual::{Dual, Real};
use crate::error::{Result, positive};
use crate::fastsim::{FastsimParams, Patch, fastsim_of};
use crate::friction::FrictionLaw;
use crate::hertz::{ContactGeometry, HertzContact, HertzShape};
use crate::kalker::{CreepCoefficients, creep_coefficients};
use crate::material::ContactMaterial;

/// Relative step of the central differences.
const RELATIVE_STEP: f64 = 1e-4;

/// The contact law of one contact point: geometry, material, friction and FASTSIM settings.
#[derive(Debug, Clone)]
pub struct ContactLaw<F> {
    shape: HertzShape,
    material: ContactMaterial,
    coefficients: CreepCoefficients,
    friction: F,
    params: FastsimParams,
}

/// Hertz, friction and force at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactState {
    /// The Hertz solution at the load.
    pub hertz: HertzContact,
    /// The friction coefficient bounding the traction.
    pub mu: f64,
    /// Force and spin moment on the wheel.
    pub force: TangentialForce,
}

/// The linearised contact law about a steady state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linearisation {
    /// The steady state.
    pub state: ContactState,
    /// `K = (1/V0) ∂F_t/∂γ`: rows Fx, Fy, Mz; columns sliding velocity x, y and spin rate.
    /// Units: N s/m (x, y rows and columns), N s (force from spin rate and moment from
    /// velocity), N m s (moment from spin rate).
    pub k: [[f64; 3]; 3],
    /// `H = ∂F_t/∂F_3 = −∂F_t/∂N`: dimensionless for Fx, Fy; m for Mz.
    pub h: [f64; 3],
}

/// Force, spin moment and their exact derivatives at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactJacobian {
    /// Hertz, μ and force, bit-identical to [`ContactLaw::evaluate`] at the same arguments.
    pub state: ContactState,
    /// `∂(Fx, Fy, Mz)/∂(ξ, η, φ, N)`: rows Fx, Fy, Mz; columns ξ, η (N, N m per unit
    /// creepage), φ (N m, N m² per 1/m) and N (dimensionless, m).
    pub jacobian: [[f64; 4]; 3],
}

impl ContactJacobian {
    /// `∂F_t/∂γ`, rows Fx, Fy, Mz; columns ξ, η, φ.
    pub fn d_creepage(&self) -> [[f64; 3]; 3] {
        self.jacobian.map(|row| [row[0], row[1], row[2]])
    }

    /// `∂F_t/∂N`, for Fx, Fy, Mz.
    pub fn d_normal_force(&self) -> [f64; 3] {
        self.jacobian.map(|row| row[3])
    }

    /// The loop's `K = (1/V0) ∂F_t/∂γ` and `H = −∂F_t/∂N` at this state, for rolling speed
    /// `speed_m_s` > 0 (the exact counterpart of [`ContactLaw::linearise`]).
    pub fn linearisation(&self, speed_m_s: f64) -> Result<Linearisation> {
        positive("speed_m_s", speed_m_s, "(0, inf) m/s")?;
        Ok(Linearisation {
            state: self.state,
            k: self.d_creepage().map(|row| row.map(|v| v / speed_m_s)),
            h: self.d_normal_force().map(|v| -v),
        })
    }
}

impl<F: FrictionLaw> ContactLaw<F> {
    /// Builds the law. `nominal_normal_force_n` is the load at which given semi-axes hold
    /// (unused for radii).
    pub fn new(
        geometry: &ContactGeometry,
        material: ContactMaterial,
        nominal_normal_force_n: f64,
        friction: F,
        params: FastsimParams,
    ) -> Result<Self> {
        friction.validate()?;
        params.validate()?;
        let shape = HertzShape::from_geometry(geometry, &material, nominal_normal_force_n)?;
        let h = shape.at_load(1.0)?;
        let coefficients = creep_coefficients(h.semi_axis_a_m / h.semi_axis_b_m, material.poisson)?;
        Ok(Self {
            shape,
            material,
            coefficients,
            friction,
            params,
        })
    }

    /// Kalker's coefficients of this contact (a/b does not change with load).
    pub fn coefficients(&self) -> CreepCoefficients {
        self.coefficients
    }

    /// The Hertz solution at load `normal_force_n`.
    pub fn hertz(&self, normal_force_n: f64) -> Result<HertzContact> {
        self.shape.at_load(normal_force_n)
    }

    /// FASTSIM on the patch at `hertz` with friction coefficient `mu`.
    fn force<T: Real>(&self, hertz: &HertzContact, mu: f64, creep: &[T; 3]) -> [T; 3] {
        let patch = Patch {
            a_m: hertz.semi_axis_a_m,
            b_m: hertz.semi_axis_b_m,
            shear_modulus_pa: self.material.shear_modulus_pa,
            coefficients: self.coefficients,
            normal_force_n: hertz.normal_force_n,
            mu,
        };
        fastsim_of(&patch, creep, &self.params)
    }

    /// Force and spin moment on the wheel at creepage `creep` and load `normal_force_n`.
    pub fn evaluate(&self, creep: &Creepage, normal_force_n: f64) -> Result<ContactState> {
        creep.validate()?;
        let hertz = self.shape.at_load(normal_force_n)?;
        let mu = self.friction.coefficient(creep, hertz.semi_axis_a_m);
        let [x_n, y_n, spin_moment_nm] = self.force(&hertz, mu, &creep.to_array());
        let force = TangentialForce {
            x_n,
            y_n,
            spin_moment_nm,
        };
        Ok(ContactState { hertz, mu, force })
    }

    /// [`Self::evaluate`] plus the exact `∂(Fx, Fy, Mz)/∂(ξ, η, φ, N)` of the same discrete
    /// FASTSIM, in one pass over the grid (module docs: the cost is measured in
    /// docs/performance.md).
    pub fn evaluate_with_jacobian(
        &self,
        creep: &Creepage,
        normal_force_n: f64,
    ) -> Result<ContactJacobian> {
        creep.validate()?;
        let hertz = self.shape.at_load(normal_force_n)?;
        let (n, a) = (hertz.normal_force_n, hertz.semi_axis_a_m);
        let (mu, dmu) = self.friction.coefficient_gradient(creep, a);
        let gamma = creep.to_array();
        let f = self.force(
            &hertz,
            mu,
            &std::array::from_fn(|k| Dual::<3>::input(gamma[k], k)),
        );
        // The identities of the module docs: D = ∂F/∂ln μ by Euler's theorem.
        let load_exponent = [2.0 / 3.0, 2.0 / 3.0, 1.0];
        let mu_load = 1.0 / 3.0 + a * dmu[3] / (3.0 * mu);
        let jacobian = std::array::from_fn(|r| {
            let (fr, dr) = (f[r].v, f[r].d);
            let d = fr - (0..3).map(|j| gamma[j] * dr[j]).sum::<f64>();
            let mut row = [0.0; 4];
            for j in 0..3 {
                row[j] = dr[j] + d / mu * dmu[j];
            }
            row[3] = (load_exponent[r] * fr + gamma[2] * dr[2] / 3.0 + d * mu_load) / n;
            row
        });
        let force = TangentialForce {
            x_n: f[0].v,
            y_n: f[1].v,
            spin_moment_nm: f[2].v,
        };
        Ok(ContactJacobian {
            state: ContactState { hertz, mu, force },
            jacobian,
        })
    }

    /// K and H about the steady state (creepage, load, rolling speed `speed_m_s` > 0).
    pub fn linearise(
        &self,
        creep: &Creepage,
        normal_force_n: f64,
        speed_m_s: f64,
    ) -> Result<Linearisation> {
        positive("speed_m_s", speed_m_s, "(0, inf) m/s")?;
        let state = self.evaluate(creep, normal_force_n)?;
        let hz = state.hertz;
        let traction = state.mu * normal_force_n / self.material.shear_modulus_pa;
        let c2 = hz.semi_axis_a_m * hz.semi_axis_b_m;
        let c = self.coefficients;
        let scales = [
            traction / (c2 * c.c11),
            traction / (c2 * c.c22),
            traction / (c2 * c2.sqrt() * c.c23),
        ];
        let gamma = creep.to_array();
        let mut k = [[0.0; 3]; 3];
        for j in 0..3 {
            let h = RELATIVE_STEP * gamma[j].abs().max(scales[j]);
            let (mut up, mut down) = (gamma, gamma);
            up[j] += h;
            down[j] -= h;
            let fu = self
                .evaluate(&Creepage::from_array(up), normal_force_n)?
                .force
                .to_array();
            let fd = self
                .evaluate(&Creepage::from_array(down), normal_force_n)?
                .force
                .to_array();
            for i in 0..3 {
                k[i][j] = (fu[i] - fd[i]) / (2.0 * h * speed_m_s);
            }
        }
        let hn = RELATIVE_STEP * normal_force_n;
        let fu = self.evaluate(creep, normal_force_n + hn)?.force.to_array();
        let fd = self.evaluate(creep, normal_force_n - hn)?.force.to_array();
        let h = std::array::from_fn(|i| -(fu[i] - fd[i]) / (2.0 * hn));
        Ok(Linearisation { state, k, h })
    }
}
