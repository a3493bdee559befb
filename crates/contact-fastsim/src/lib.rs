//! Wheel/rail contact mechanics for the squeal loop.
//!
//! # Model
//! One contact point at a time, in its contact frame (x rolling direction, y lateral, z the
//! normal from the wheel into the rail; docs/design.md):
//!
//! 1. **Hertz** ([`hertz`]): the contact ellipse (semi-axes a along x, b), approach δ, peak
//!    pressure and the linearised normal stiffness `k_H = 3N/(2δ)` from the principal radii of
//!    both bodies or from given semi-axes; exact solution with complete elliptic integrals
//!    (Johnson, Contact Mechanics, 1985, sect. 4.2).
//! 2. **Kalker's coefficients** ([`creep_coefficients`]): C11, C22, C23, C33 for any a/b and ν
//!    (Kalker 1990, Table E.3; interpolated as CONTACT's `linrol`; asymptotes outside).
//! 3. **FASTSIM** ([`fastsim`]): the tangential force and spin moment on the wheel,
//!    `F = (Fx, Fy, Mz)`, for creepages (ξ, η, φ) with a parabolic or elliptic traction bound
//!    (Kalker 1982), with Kalker's three flexibilities or CONTACT's blended variant.
//!    Small creepage: `Fx = −G ab C11 ξ`, `Fy = −G ab C22 η − G (ab)^1.5 C23 φ`.
//! 4. **Friction** ([`FrictionLaw`]): constant, or the paper's falling law (Eq. 3.6)
//!    `μ = μ_s (1 − λ e^(−κ/γ_tot))`, as the coefficient of the traction bound.
//! 5. **Linearised contact law** ([`ContactLaw::linearise`]): `dF_t = K dV^s + H dF_3` with
//!    `K = (1/V0) ∂F_t/∂γ` and `H = −∂F_t/∂N` (paper Eq. 3.7–3.8), by central differences of
//!    the same force function.
//! 6. **Exact Jacobian** ([`ContactLaw::evaluate_with_jacobian`]): the force and
//!    `∂(Fx, Fy, Mz)/∂(ξ, η, φ, N)` of the same discrete FASTSIM in one pass, by forward-mode
//!    differentiation of the strip recursion, the saturation included. The μ and N columns
//!    follow from the Hertz scaling a, b ∝ N^(1/3) and Euler's theorem. It costs about 3.6
//!    force evaluations; this is what the time-domain contact solve should use.
//!
//! Units are SI throughout: N, m, Pa, m/s; spin creepage in 1/m; moments in N m.
//! Forces are those the rail exerts on the wheel.
//!
//! # Example
//! ```
//! use contact_fastsim::*;
//!
//! let material = ContactMaterial::same(&ElasticMaterial::STEEL)?;
//! let geometry = ContactGeometry::Radii(PrincipalRadii {
//!     wheel_rolling_m: 0.34,
//!     wheel_transverse_m: None,
//!     rail_transverse_m: Some(0.3),
//!     rail_rolling_m: None,
//! });
//! let friction = FallingFriction { mu_static: 0.3, lambda: 0.8, kappa: 0.05 };
//! let law = ContactLaw::new(&geometry, material, 21e3, friction, FastsimParams::default())?;
//! let creep = Creepage { x: 0.0048, y: -0.054, spin_per_m: 0.15 };
//! let lin = law.linearise(&creep, 21e3, 2.75)?;
//! // Large lateral creepage: the tread is in full slip, the lateral force pushes the wheel
//! // back against the slip and is close to the friction limit mu N.
//! let f = lin.state.force;
//! assert!(f.y_n > 0.0 && f.y_n < lin.state.mu * 21e3);
//! // A falling friction law makes the lateral creep-force slope negative: the squeal source.
//! assert!(lin.k[1][1] > 0.0);
//! // The same slope exactly, with the force, in one FASTSIM pass (K = ∂F/∂γ / V0).
//! let jac = law.evaluate_with_jacobian(&creep, 21e3)?;
//! assert_eq!(jac.state, lin.state);
//! let k_exact = jac.linearisation(2.75)?.k[1][1];
//! assert!((k_exact - lin.k[1][1]).abs() < 1e-6 * lin.k[1][1]);
//! # Ok::<(), ContactError>(())
//! ```

mod contact_law;
mod creepage;
mod dual;
mod elliptic;
mod error;
mod fastsim;
mod friction;
mod hertz;
mod kalker;
mod material;

pub use contact_law::{ContactJacobian, ContactLaw, ContactState, Linearisation};
pub use creepage::{Creepage, TangentialForce};
pub use elliptic::complete_elliptic;
pub use error::{ContactError, Result};
pub use fastsim::{
    FastsimParams, FastsimVariant, LANES, Patch, TractionBound, fastsim, flexibilities,
};
pub use friction::{ConstantFriction, FallingFriction, FrictionLaw, FrictionModel};
pub use hertz::{ContactGeometry, HertzContact, HertzShape, PrincipalRadii, hertz};
pub use kalker::{CreepCoefficients, creep_coefficients};
pub use material::{ContactMaterial, ElasticMaterial};
