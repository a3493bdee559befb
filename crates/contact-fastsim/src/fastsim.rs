//! FASTSIM: Kalker's simplified theory of rolling contact.
//!
//! # Model (Kalker, Vehicle System Dynamics 11, 1982, 1–13)
//! The surface displacement difference is `u = L p` with one flexibility per creepage:
//! `L1 = 8a/(3 C11 G)`, `L2 = 8a/(3 C22 G)`, `L3 = π a √(a/b) / (4 C23 G)`; these make the
//! small-creepage forces equal Kalker's linear theory for ξ, η and the lateral force from φ.
//! In adhesion, steady rolling in +x, the traction grows from zero at the leading edge:
//!
//! ```text
//! ∂px/∂x = (ξ/L1 − φ y/L3),   ∂py/∂x = (η/L2 + φ x/L3)
//! ```
//!
//! and it is bounded by the traction bound g: parabolic `μ 2N/(π a b) (1 − x²/a² − y²/b²)`
//! (Kalker's choice, which gives FASTSIM its good force-creepage curve) or elliptic (Hertz
//! pressure) `μ 3N/(2π a b) √(1 − x²/a² − y²/b²)`. Where |p| would exceed g the traction is
//! scaled back onto the bound (local sliding, opposite to the slip direction).
//!
//! # Discretisation
//! `ny` strips of equal width in y, each cut into `nx` elements of equal length. Tractions are
//! carried at the element **centres** and the increments between centres are exact integrals
//! of the rigid slip, so that in the linear limit the midpoint sums reproduce the integral
//! exactly along x (no `(1 − 1/nx)` bias from a bound that vanishes at trailing points), and
//! the bound is never evaluated where it is zero. Remaining errors: midpoint rule across the
//! strips, `1/(2 ny²)` relative in the linear limit, and in full slip `1/(2 nx²)` along x plus
//! `≈ 0.07 ny^(−2.5)` across (both measured in this module's tests).
//!
//! Strips are independent; they are processed in lock-step groups of [`LANES`] so that the
//! serial recursion along x of one strip overlaps with the others' (speed only).
//!
//! # Variants
//! - [`FastsimVariant::Kalker`]: the three constant flexibilities above (1982; as the paper).
//! - [`FastsimVariant::Blended`]: CONTACT's default (Vollebregt, CONTACT user guide;
//!   docs/design.md): as creepage grows the three flexibilities blend towards the one
//!   combined value `L_c = (ξ² + η² + (φ f4/f3)²) / (ξ²/L1 + η²/L2 + (φ f4/f3)²/L3)`, `f3 = 8a/3`,
//!   `f4 = π a²/4`, with weight `w = min(1, f/3)`, `f = √((ξ² + η²)/(ξc² + ηc²))`,
//!   `ξc = μN/(G c² C11)`, `ηc = μN/(G c² C22)`. In full slip the force direction then
//!   follows the creepage direction as in the exact theory. (CONTACT v24's `simpflex` also
//!   puts φ in f, mixing units; docs/design.md keeps the dimensionally clean form used
//!   here.)

use crate::creepage::{Creepage, TangentialForce};
use crate::error::{Result, invalid};
use crate::kalker::CreepCoefficients;
use std::f64::consts::PI;

/// Number of strips marched in lock-step.
pub const LANES: usize = 8;

/// Shape of the traction bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TractionBound {
    /// Kalker's parabolic bound (default).
    #[default]
    Parabolic,
    /// The Hertzian (elliptic) pressure times μ.
    Elliptic,
}

/// Which flexibilities FASTSIM uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FastsimVariant {
    /// Kalker 1982: three constant flexibilities.
    Kalker,
    /// CONTACT's blend towards one flexibility at large creepage (default: closest to the
    /// exact theory in full slip).
    #[default]
    Blended,
}

/// Tuning knobs of FASTSIM.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FastsimParams {
    /// Elements per strip along x (>= 2).
    pub nx: usize,
    /// Strips across y (>= 2).
    pub ny: usize,
    /// Traction bound.
    pub bound: TractionBound,
    /// Flexibility variant.
    pub variant: FastsimVariant,
}

impl Default for FastsimParams {
    fn default() -> Self {
        Self {
            nx: 40,
            ny: 40,
            bound: TractionBound::Parabolic,
            variant: FastsimVariant::Blended,
        }
    }
}

impl FastsimParams {
    /// Largest grid accepted in each direction.
    pub const MAX_GRID: usize = 4096;

    /// Checks `2 <= nx, ny <= 4096`.
    pub fn validate(&self) -> Result<()> {
        for (field, n) in [("fastsim.nx", self.nx), ("fastsim.ny", self.ny)] {
            if !(2..=Self::MAX_GRID).contains(&n) {
                return Err(invalid(field, n as f64, "whole number in [2, 4096]"));
            }
        }
        Ok(())
    }
}

/// A contact patch ready for FASTSIM: everything but the creepages.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Patch {
    /// Semi-axis along the rolling direction, m.
    pub a_m: f64,
    /// Lateral semi-axis, m.
    pub b_m: f64,
    /// Combined shear modulus, Pa.
    pub shear_modulus_pa: f64,
    /// Kalker's coefficients for this a/b and ν.
    pub coefficients: CreepCoefficients,
    /// Normal load, N.
    pub normal_force_n: f64,
    /// Friction coefficient of the traction bound.
    pub mu: f64,
}

/// The flexibilities `[L1, L2, L3]` (m/Pa) FASTSIM uses for this patch and creepage.
pub fn flexibilities(patch: &Patch, creep: &Creepage, variant: FastsimVariant) -> [f64; 3] {
    let Patch {
        a_m: a,
        b_m: b,
        shear_modulus_pa: g,
        coefficients: c,
        ..
    } = *patch;
    let l = [
        8.0 * a / (3.0 * c.c11 * g),
        8.0 * a / (3.0 * c.c22 * g),
        PI * a * (a / b).sqrt() / (4.0 * c.c23 * g),
    ];
    if variant == FastsimVariant::Kalker {
        return l;
    }
    let (xi, eta) = (creep.x, creep.y);
    let phi = creep.spin_per_m * (PI * a * a / 4.0) / (8.0 * a / 3.0);
    let num = xi * xi + eta * eta + phi * phi;
    if num == 0.0 {
        return l;
    }
    let combined = num / (xi * xi / l[0] + eta * eta / l[1] + phi * phi / l[2]);
    let traction = patch.mu * patch.normal_force_n / (g * a * b);
    let (xi_c, eta_c) = (traction / c.c11, traction / c.c22);
    let f = ((xi * xi + eta * eta) / (xi_c * xi_c + eta_c * eta_c)).sqrt();
    let w = (f / 3.0).min(1.0);
    l.map(|lk| (1.0 - w) * lk + w * combined)
}

/// Tangential force and spin moment on the wheel for a patch and creepage.
///
/// Inputs are assumed valid (positive semi-axes, load, modulus and μ; finite creepages):
/// [`crate::ContactLaw`] checks them once.
pub fn fastsim(patch: &Patch, creep: &Creepage, params: &FastsimParams) -> TangentialForce {
    let [l1, l2, l3] = flexibilities(patch, creep, params.variant);
    let (a, b) = (patch.a_m, patch.b_m);
    let (kx, ky, ks) = (creep.x / l1, creep.y / l2, creep.spin_per_m / l3);
    let (nx, ny) = (params.nx, params.ny);
    let dy = 2.0 * b / ny as f64;
    let mu_n = patch.mu * patch.normal_force_n;
    let bound_scale = match params.bound {
        TractionBound::Parabolic => 2.0 * mu_n / (PI * a * a * a * b),
        TractionBound::Elliptic => 1.5 * mu_n / (PI * a * a * b),
    };
    let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
    for start in (0..ny).step_by(LANES) {
        let s = strips(start, ny, a, b, dy, nx);
        let sums = march(&s, kx, ky, ks, bound_scale, nx, params.bound);
        for l in 0..LANES {
            let area = dy * s.dx[l];
            fx += area * sums.px[l];
            fy += area * sums.py[l];
            mz += area * (sums.xpy[l] - s.y[l] * sums.px[l]);
        }
    }
    TangentialForce {
        x_n: fx,
        y_n: fy,
        spin_moment_nm: mz,
    }
}

/// Geometry of a group of strips; unused lanes (past the last strip) have zero length.
struct Strips {
    y: [f64; LANES],
    half_length: [f64; LANES],
    dx: [f64; LANES],
}

fn strips(start: usize, ny: usize, a: f64, b: f64, dy: f64, nx: usize) -> Strips {
    let mut s = Strips {
        y: [0.0; LANES],
        half_length: [0.0; LANES],
        dx: [0.0; LANES],
    };
    for l in 0..LANES {
        let j = start + l;
        if j < ny {
            let y = -b + (j as f64 + 0.5) * dy;
            let half = a * (1.0 - (y / b) * (y / b)).max(0.0).sqrt();
            s.y[l] = y;
            s.half_length[l] = half;
            s.dx[l] = 2.0 * half / nx as f64;
        }
    }
    s
}

struct Sums {
    px: [f64; LANES],
    py: [f64; LANES],
    xpy: [f64; LANES],
}

/// Marches the strips from the leading edge (x = +a(y)) to the trailing edge.
fn march(
    s: &Strips,
    kx: f64,
    ky: f64,
    ks: f64,
    bound_scale: f64,
    nx: usize,
    bound: TractionBound,
) -> Sums {
    // Per lane: px step (constant), py step at centre i: c0 − c1 (i − 1); bound coefficient.
    let mut step_x = [0.0; LANES];
    let mut c0 = [0.0; LANES];
    let mut c1 = [0.0; LANES];
    let mut gb = [0.0; LANES];
    let mut px = [0.0; LANES];
    let mut py = [0.0; LANES];
    for l in 0..LANES {
        let (dx, half, y) = (s.dx[l], s.half_length[l], s.y[l]);
        step_x[l] = (kx - ks * y) * dx;
        c0[l] = dx * (ky + ks * half);
        c1[l] = ks * dx * dx;
        gb[l] = match bound {
            TractionBound::Parabolic => bound_scale * dx * dx,
            TractionBound::Elliptic => bound_scale * dx,
        };
        // Virtual values one step before the first centre (half an element from the edge):
        // the first full step then lands on the exact traction at the first centre.
        px[l] = 0.5 * step_x[l];
        py[l] = 0.5 * c0[l] + 0.125 * c1[l];
    }
    let mut sums = Sums {
        px: [0.0; LANES],
        py: [0.0; LANES],
        xpy: [0.0; LANES],
    };
    let n = nx as f64;
    for i in 1..=nx {
        let fi = i as f64;
        // (a(y)² − x_c²) / dx² at centre i, the same for every strip.
        let t = (fi - 0.5) * (n - fi + 0.5);
        let shape = match bound {
            TractionBound::Parabolic => t,
            TractionBound::Elliptic => t.sqrt(),
        };
        for l in 0..LANES {
            let mut qx = px[l] - step_x[l];
            let mut qy = py[l] - (c0[l] - c1[l] * (fi - 1.0));
            let g = gb[l] * shape;
            let r2 = qx * qx + qy * qy;
            let scale = if r2 > g * g { g / r2.sqrt() } else { 1.0 };
            qx *= scale;
            qy *= scale;
            px[l] = qx;
            py[l] = qy;
            let xc = s.half_length[l] - (fi - 0.5) * s.dx[l];
            sums.px[l] += qx;
            sums.py[l] += qy;
            sums.xpy[l] += xc * qy;
        }
    }
    sums
}
