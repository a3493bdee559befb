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

use crate::creepage::{Creepage, TangentialForce};
use crate::error::{Result, positive};
use crate::fastsim::{FastsimParams, Patch, fastsim};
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

    fn patch(&self, hertz: &HertzContact, mu: f64) -> Patch {
        Patch {
            a_m: hertz.semi_axis_a_m,
            b_m: hertz.semi_axis_b_m,
            shear_modulus_pa: self.material.shear_modulus_pa,
            coefficients: self.coefficients,
            normal_force_n: hertz.normal_force_n,
            mu,
        }
    }

    /// Force and spin moment on the wheel at creepage `creep` and load `normal_force_n`.
    pub fn evaluate(&self, creep: &Creepage, normal_force_n: f64) -> Result<ContactState> {
        creep.validate()?;
        let hertz = self.shape.at_load(normal_force_n)?;
        let mu = self.friction.coefficient(creep, hertz.semi_axis_a_m);
        let force = fastsim(&self.patch(&hertz, mu), creep, &self.params);
        Ok(ContactState { hertz, mu, force })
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
