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
//! - [`FastsimVariant::Blended`]: CONTACT's default (Vollebregt, CONTACT user guide; DESIGN.md):
//!   as creepage grows the three flexibilities blend towards the one combined value
//!   `L_c = (ξ² + η² + (φ f4/f3)²) / (ξ²/L1 + η²/L2 + (φ f4/f3)²/L3)`, `f3 = 8a/3`,
//!   `f4 = π a²/4`, with weight `w = min(1, f/3)`, `f = √((ξ² + η²)/(ξc² + ηc²))`,
//!   `ξc = μN/(G c² C11)`, `ηc = μN/(G c² C22)`. In full slip the force direction then
//!   follows the creepage direction as in the exact theory. (CONTACT v24's `simpflex` also
//!   puts φ in f, mixing units; DESIGN.md keeps the dimensionally clean form used here.)

use crate::creepage::{Creepage, TangentialForce};
use crate::dual::Real;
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
///
/// Outside this crate `T` is `f64`; inside, the load-dependent fields also carry their
/// derivatives (forward-mode differentiation, [`crate::ContactLaw::evaluate_with_jacobian`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Patch<T = f64> {
    /// Semi-axis along the rolling direction, m.
    pub a_m: T,
    /// Lateral semi-axis, m.
    pub b_m: T,
    /// Combined shear modulus, Pa.
    pub shear_modulus_pa: f64,
    /// Kalker's coefficients for this a/b and ν.
    pub coefficients: CreepCoefficients,
    /// Normal load, N.
    pub normal_force_n: T,
    /// Friction coefficient of the traction bound.
    pub mu: T,
}

/// The flexibilities `[L1, L2, L3]` (m/Pa) FASTSIM uses for this patch and creepage.
pub fn flexibilities(patch: &Patch, creep: &Creepage, variant: FastsimVariant) -> [f64; 3] {
    flexibilities_of(patch, &creep.to_array(), variant)
}

/// [`flexibilities`] over any [`Real`]; `creep` is `[ξ, η, φ]`.
fn flexibilities_of<T: Real>(patch: &Patch<T>, creep: &[T; 3], variant: FastsimVariant) -> [T; 3] {
    let Patch {
        a_m: a,
        b_m: b,
        shear_modulus_pa: g,
        coefficients: c,
        ..
    } = *patch;
    let l = [
        a * 8.0 / (3.0 * c.c11 * g),
        a * 8.0 / (3.0 * c.c22 * g),
        a * PI * (a / b).sqrt() / (4.0 * c.c23 * g),
    ];
    if variant == FastsimVariant::Kalker {
        return l;
    }
    let [xi, eta, spin] = *creep;
    let phi = spin * (a * PI * a / 4.0) / (a * 8.0 / 3.0);
    let num = xi * xi + eta * eta + phi * phi;
    if num.value() == 0.0 {
        return l;
    }
    let combined = num / (xi * xi / l[0] + eta * eta / l[1] + phi * phi / l[2]);
    let traction = patch.mu * patch.normal_force_n / (a * g * b);
    let (xi_c, eta_c) = (traction / c.c11, traction / c.c22);
    let f = ((xi * xi + eta * eta) / (xi_c * xi_c + eta_c * eta_c)).sqrt();
    let w = f / 3.0;
    let w = if w.value() > 1.0 { T::constant(1.0) } else { w };
    l.map(|lk| (T::constant(1.0) - w) * lk + w * combined)
}

/// Tangential force and spin moment on the wheel for a patch and creepage.
///
/// Inputs are assumed valid (positive semi-axes, load, modulus and μ; finite creepages):
/// [`crate::ContactLaw`] checks them once.
pub fn fastsim(patch: &Patch, creep: &Creepage, params: &FastsimParams) -> TangentialForce {
    let [x_n, y_n, spin_moment_nm] = fastsim_of(patch, &creep.to_array(), params);
    TangentialForce {
        x_n,
        y_n,
        spin_moment_nm,
    }
}

/// [`fastsim`] over any [`Real`]: `[Fx, Fy, Mz]` for `[ξ, η, φ]`. With [`crate::dual::Dual`]
/// the same operations carry the derivatives through the strip recursion, the saturation
/// branch included (the gradient of the branch taken).
pub(crate) fn fastsim_of<T: Real>(
    patch: &Patch<T>,
    creep: &[T; 3],
    params: &FastsimParams,
) -> [T; 3] {
    let [l1, l2, l3] = flexibilities_of(patch, creep, params.variant);
    let (a, b) = (patch.a_m, patch.b_m);
    let (kx, ky, ks) = (creep[0] / l1, creep[1] / l2, creep[2] / l3);
    let (nx, ny) = (params.nx, params.ny);
    let dy = b * 2.0 / ny as f64;
    let mu_n = patch.mu * patch.normal_force_n;
    let bound_scale = match params.bound {
        TractionBound::Parabolic => mu_n * 2.0 / (a * PI * a * a * b),
        TractionBound::Elliptic => mu_n * 1.5 / (a * PI * a * b),
    };
    let zero = T::constant(0.0);
    let (mut fx, mut fy, mut mz) = (zero, zero, zero);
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
    [fx, fy, mz]
}

/// Geometry of a group of strips; unused lanes (past the last strip) have zero length.
struct Strips<T> {
    y: [T; LANES],
    half_length: [T; LANES],
    dx: [T; LANES],
}

fn strips<T: Real>(start: usize, ny: usize, a: T, b: T, dy: T, nx: usize) -> Strips<T> {
    let zero = T::constant(0.0);
    let mut s = Strips {
        y: [zero; LANES],
        half_length: [zero; LANES],
        dx: [zero; LANES],
    };
    for l in 0..LANES {
        let j = start + l;
        if j < ny {
            let y = dy * (j as f64 + 0.5) - b;
            let t = T::constant(1.0) - (y / b) * (y / b);
            let t = if t.value() < 0.0 { zero } else { t };
            let half = a * t.sqrt();
            s.y[l] = y;
            s.half_length[l] = half;
            s.dx[l] = half * 2.0 / nx as f64;
        }
    }
    s
}

struct Sums<T> {
    px: [T; LANES],
    py: [T; LANES],
    xpy: [T; LANES],
}

/// Marches the strips from the leading edge (x = +a(y)) to the trailing edge.
#[inline(always)]
fn march<T: Real>(
    s: &Strips<T>,
    kx: T,
    ky: T,
    ks: T,
    bound_scale: T,
    nx: usize,
    bound: TractionBound,
) -> Sums<T> {
    let zero = T::constant(0.0);
    // Per lane: px step (constant), py step at centre i: c0 − c1 (i − 1); bound coefficient.
    let mut step_x = [zero; LANES];
    let mut c0 = [zero; LANES];
    let mut c1 = [zero; LANES];
    let mut gb = [zero; LANES];
    let mut px = [zero; LANES];
    let mut py = [zero; LANES];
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
        px[l] = step_x[l] * 0.5;
        py[l] = c0[l] * 0.5 + c1[l] * 0.125;
    }
    let mut sums = Sums {
        px: [zero; LANES],
        py: [zero; LANES],
        xpy: [zero; LANES],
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
            let gv = g.value();
            let scale = if r2.value() > gv * gv {
                g / r2.sqrt()
            } else {
                T::constant(1.0)
            };
            qx *= scale;
            qy *= scale;
            px[l] = qx;
            py[l] = qy;
            let xc = s.half_length[l] - s.dx[l] * (fi - 0.5);
            sums.px[l] += qx;
            sums.py[l] += qy;
            sums.xpy[l] += xc * qy;
        }
    }
    sums
}
