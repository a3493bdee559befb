//! Axisymmetric finite elements with circumferential harmonic n for railway wheel
//! cross-sections (steel or resilient: steel tyre, rubber layer, wheel centre), giving a
//! `squeal-wheel-modal/2` model: shapes at the nominal contact point and the modes' field on
//! the section boundary near it ([`WheelFeResult::section_field`]).
//!
//! # Model
//! The wheel is a solid of revolution about z. Its displacement is expanded in Fourier
//! harmonics n of the angle θ; for each n the section (r, z) carries
//! `u_r = U_r cos nθ, u_θ = U_θ sin nθ, u_z = U_z cos nθ` (n = 0: no θ dependence, with the
//! (U_r, U_z) and U_θ motions decoupled). Each harmonic is an independent 2-D problem
//!
//! ```text
//! (K_n − ω² M_n) U = 0,   K_n = c_n ∫ Bₙᵀ D Bₙ r dr dz,   M_n = c_n ∫ ρ Nᵀ N r dr dz,
//! c_n = π (n ≥ 1), 2π (n = 0),
//! ```
//!
//! so a mode with Uᵀ M_n U = 1 is mass-normalised in 3-D (∫ρ u·u dV = 1). The section is
//! meshed with 9-node quadrilaterals ([`mesh_blocks`]); Bₙ is the strain–displacement
//! matrix of the harmonic (see `axisymmetric.rs`); the eigenproblem is solved densely
//! (`eigen.rs`). Sources: Wilson, AIAA J. 3 (1965) 2269; Zienkiewicz, Taylor & Zhu, The
//! Finite Element Method: Its Basis and Fundamentals, 7th ed., §9.3; the wheel FE models
//! of Thompson, Railway Noise and Vibration (2009), ch. 5, and of the paper (Sect. 2), whose
//! rubber properties were tuned to measured modes.
//!
//! # Assumptions
//! Linear elasticity, small motion, isotropic materials, perfectly bonded regions, a wheel
//! that is exactly axisymmetric (the rubber of a real resilient wheel is often discrete
//! blocks: it is smeared into a ring here), no rotation effects (gyroscopic and
//! centrifugal stiffening are negligible at tram speeds), hub clamped, free or on a
//! Winkler foundation.
//!
//! # Example
//! A free steel ring of mean radius 0.3 m and 10 mm × 10 mm section: its n = 2 in-plane
//! bending mode against the thin-ring formula `ω² = EI n²(n² − 1)² / (ρ A R⁴ (n² + 1))`
//! (Soedel, Vibrations of Shells and Plates, 3rd ed., §5.4; Blevins, Formulas for Natural
//! Frequency and Mode Shape, Table 9-2).
//! ```
//! use wheel_fe::{mesh_blocks, solve_group, Block, Group, HubSupport, Material, MeshParams, Params, Region};
//! let steel = Material::new(2.1e11, 0.3, 7850.0).unwrap();
//! let (r0, t) = (0.3, 0.01);
//! let block = Block { region: 0, corners: [[r0 - t / 2.0, 0.0], [r0 + t / 2.0, 0.0], [r0 + t / 2.0, t], [r0 - t / 2.0, t]] };
//! let region = Region { name: "ring".into(), material: steel };
//! let mesh = mesh_blocks(&[block], &[region], &MeshParams { element_size: t, min_divisions: 2 }).unwrap();
//! let modes = solve_group(&mesh, &HubSupport::Free, Group::Harmonic { n: 2 }, 2000.0, &Params::default()).unwrap();
//! let ei_over_rho_a = 2.1e11 * t * t / 12.0 / 7850.0;
//! let w2 = ei_over_rho_a * 4.0 * 9.0 / (r0.powi(4) * 5.0);
//! // the two lowest n = 2 modes are the out-of-plane and the in-plane bending mode
//! let w_fe = modes.omega2[1].sqrt();
//! assert!((w_fe / w2.sqrt() - 1.0).abs() < 0.005); // thin ring, t/R = 1/30: error ~ (t/R)² ~ 1e-3
//! // both come out mass-normalised in 3-D: φᵀ M φ = 1, so U ~ 1/sqrt(ring mass)
//! assert_eq!(modes.fields.len(), 2);
//! ```

mod analysis;
mod assembly;
mod axisymmetric;
mod boundary_field;
mod damping;
mod eigen;
mod error;
mod material;
mod mesh;
mod parametric;
mod point;
mod quad9;
mod section;

pub use analysis::{
    FeMode, GroupModes, Params, Progress, WheelFeResult, solve_group, solve_section,
    solve_section_groups,
};
pub use assembly::{Assembled, Coo, DofMap, Group, HubSupport, assemble};
pub use axisymmetric::ElementParams;
pub use boundary_field::FIELD_WINDOW_M;
pub use damping::{DampingRule, MeasuredDamping, ModeForDamping};
pub use eigen::{EigenSolver, LanczosParams};
pub use error::{Result, WheelFeError};
pub use material::{Material, MaterialSpec};
pub use mesh::{Block, Element, Mesh, MeshParams, Region, mesh_blocks};
pub use parametric::{REGION_NAMES, ResilientWheelDims};
pub use point::{PointField, PointLocation};
pub use quad9::ShapeAt;
pub use section::{
    ContactPointSpec, GeometrySpec, HubSpec, MeshSpec, RegionSpec, SECTION_SCHEMA, Section,
    SectionFile, SolveSpec,
};
pub use wheel_modal::Family;
