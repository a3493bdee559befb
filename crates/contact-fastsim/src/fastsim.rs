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
use crate::dual::{Dual, Real};
use crate::error::{Result, invalid};
use crate::kalker::CreepCoefficients;
use std::f64::consts::PI;

/// Number of strips marched in lock-step. Each element's square root and division sit on
/// the serial recursion of its strip, so a group must hold enough independent strips to keep
/// the divider busy: 20 (five AVX2 registers, the default 40 strips in two groups) instead of
/// 8 cuts the force's time by 1.45× (docs/performance.md, issue 20 third session).
pub const LANES: usize = 20;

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
    flexibilities_of(patch, &creep.to_array(), variant)
}

/// [`flexibilities`] over any [`Real`] creepage `[ξ, η, φ]`.
#[inline(always)]
fn flexibilities_of<T: Real>(patch: &Patch, creep: &[T; 3], variant: FastsimVariant) -> [T; 3] {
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
        return l.map(T::constant);
    }
    let [xi, eta, spin] = *creep;
    let phi = spin * (PI * a * a / 4.0) / (8.0 * a / 3.0);
    let num = xi * xi + eta * eta + phi * phi;
    if num.value() == 0.0 {
        return l.map(T::constant);
    }
    let combined = num / (xi * xi / l[0] + eta * eta / l[1] + phi * phi / l[2]);
    let traction = patch.mu * patch.normal_force_n / (g * a * b);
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

/// [`fastsim`] over any [`Real`] creepage: `[Fx, Fy, Mz]` for `[ξ, η, φ]`. With
/// [`crate::dual::Dual`] the same operations carry `∂/∂(ξ, η, φ)` at fixed patch and μ through
/// the strip recursion, the saturation branch included (the gradient of the branch taken).
///
/// The grid runs in code compiled for the widest vector instructions the CPU has (pulp's
/// runtime dispatch: AVX2 on x86-64-v3, else the baseline SSE2), so the lock-step lanes fill
/// 4-wide registers where they exist. The operations and their order are the same in every
/// variant and none is fused (no FMA contraction in Rust), so the result is the same bit for
/// bit on any CPU (tested): determinism does not depend on the machine.
#[inline(always)]
pub(crate) fn fastsim_of<T: Real>(patch: &Patch, creep: &[T; 3], params: &FastsimParams) -> [T; 3] {
    pulp::Arch::new().dispatch(Lanes {
        patch,
        creep,
        params,
    })
}

/// [`fastsim_lanes`] as a pulp operation: `with_simd` is inlined into pulp's
/// target-feature function, so the whole march is compiled with its instructions.
struct Lanes<'a, T> {
    patch: &'a Patch,
    creep: &'a [T; 3],
    params: &'a FastsimParams,
}

impl<T: Real> pulp::WithSimd for Lanes<'_, T> {
    type Output = [T; 3];
    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) -> [T; 3] {
        fastsim_lanes(self.patch, self.creep, self.params)
    }
}

/// The grid for any instruction set (the body of [`fastsim_of`]).
#[inline(always)]
fn fastsim_lanes<T: Real>(patch: &Patch, creep: &[T; 3], params: &FastsimParams) -> [T; 3] {
    let [l1, l2, l3] = flexibilities_of(patch, creep, params.variant);
    let (a, b) = (patch.a_m, patch.b_m);
    let (kx, ky, ks) = (creep[0] / l1, creep[1] / l2, creep[2] / l3);
    let (nx, ny) = (params.nx, params.ny);
    let dy = 2.0 * b / ny as f64;
    let mu_n = patch.mu * patch.normal_force_n;
    let bound_scale = match params.bound {
        TractionBound::Parabolic => 2.0 * mu_n / (PI * a * a * a * b),
        TractionBound::Elliptic => 1.5 * mu_n / (PI * a * a * b),
    };
    let zero = T::constant(0.0);
    let (mut fx, mut fy, mut mz) = (zero, zero, zero);
    for start in (0..ny).step_by(LANES) {
        let s = strips(start, ny, a, b, dy, nx);
        let sums = march(&s, kx, ky, ks, bound_scale, nx, params.bound);
        for l in 0..LANES {
            let area = dy * s.dx[l];
            fx += sums.px[l] * area;
            fy += sums.py[l] * area;
            mz += (sums.xpy[l] - sums.px[l] * s.y[l]) * area;
        }
    }
    [fx, fy, mz]
}

/// Geometry of a group of strips; unused lanes (past the last strip) have zero length.
struct Strips {
    y: [f64; LANES],
    half_length: [f64; LANES],
    dx: [f64; LANES],
}

#[inline(always)]
fn strips(start: usize, ny: usize, a: f64, b: f64, dy: f64, nx: usize) -> Strips {
    // Branch-free over the lanes (a lane past the last strip gets a zero mask), so that the
    // square roots and divisions run in vector registers inside the dispatched march.
    let mut s = Strips {
        y: [0.0; LANES],
        half_length: [0.0; LANES],
        dx: [0.0; LANES],
    };
    for l in 0..LANES {
        let j = start + l;
        let on = f64::from(u8::from(j < ny));
        let y = -b + (j as f64 + 0.5) * dy;
        let half = a * (1.0 - (y / b) * (y / b)).max(0.0).sqrt();
        s.y[l] = on * y;
        s.half_length[l] = on * half;
        s.dx[l] = on * (2.0 * half / nx as f64);
    }
    s
}

struct Sums<T> {
    px: [T; LANES],
    py: [T; LANES],
    xpy: [T; LANES],
}

/// The derivatives the march carries alongside the tractions of a group of strips.
///
/// Given the tractions, the derivative recursion is linear: `dq = dp − d(step)` and, where
/// the element slides onto the bound (`q' = s q`, s = g/|q|, |q'| = g), the derivative of the
/// projection `dq' = s (dq − û (û·dq)) = s dq − (s/g²) q' (q'·dq)`; in stick s = 1 and the
/// second term vanishes. The march hands each element's tractions, s and `(s/g²) q'` (0 in
/// stick) to [`Self::element`], branch-free across the lanes.
pub(crate) trait MarchTangent<T>: Sized {
    /// The derivatives of the per-lane increments: the px step, and py's `c0 − c1 (i − 1)`.
    fn new(step_x: &[T; LANES], c0: &[T; LANES], c1: &[T; LANES]) -> Self;
    /// The next element of every lane (centres 1, 2, … in turn).
    fn element(&mut self, element: &Element);
    /// Lane l's sums `(Σ px, Σ py, Σ x py)` with their values.
    fn sums(&self, l: usize, values: [f64; 3]) -> [T; 3];
}

/// One element of every lane, after the bound.
pub(crate) struct Element {
    qx: [f64; LANES],
    qy: [f64; LANES],
    scale: [f64; LANES],
    /// `(s/g²) q'` where the element slides, 0 in stick.
    slide_x: [f64; LANES],
    slide_y: [f64; LANES],
    xc: [f64; LANES],
}

/// The force alone: no derivatives (every method compiles to nothing).
pub(crate) struct NoTangent;

impl MarchTangent<f64> for NoTangent {
    #[inline(always)]
    fn new(_: &[f64; LANES], _: &[f64; LANES], _: &[f64; LANES]) -> Self {
        Self
    }
    #[inline(always)]
    fn element(&mut self, _: &Element) {}
    #[inline(always)]
    fn sums(&self, _: usize, values: [f64; 3]) -> [f64; 3] {
        values
    }
}

/// Derivatives with respect to N inputs, one row of lanes per input.
pub(crate) struct LaneTangent<const N: usize> {
    step_x: [[f64; LANES]; N],
    /// The py step's derivative at the next centre, c0 − c1 (i − 1), by running differences.
    step_y: [[f64; LANES]; N],
    c1: [[f64; LANES]; N],
    px: [[f64; LANES]; N],
    py: [[f64; LANES]; N],
    sum_px: [[f64; LANES]; N],
    sum_py: [[f64; LANES]; N],
    sum_xpy: [[f64; LANES]; N],
}

impl<const N: usize> MarchTangent<Dual<N>> for LaneTangent<N> {
    #[inline(always)]
    fn new(step_x: &[Dual<N>; LANES], c0: &[Dual<N>; LANES], c1: &[Dual<N>; LANES]) -> Self {
        let rows = |x: &[Dual<N>; LANES]| -> [[f64; LANES]; N] {
            std::array::from_fn(|k| std::array::from_fn(|l| x[l].d[k]))
        };
        let (step_x, c0, c1) = (rows(step_x), rows(c0), rows(c1));
        // The virtual start values of `march`, differentiated.
        let px = step_x.map(|r| r.map(|v| v * 0.5));
        let py =
            std::array::from_fn(|k| std::array::from_fn(|l| c0[k][l] * 0.5 + c1[k][l] * 0.125));
        let zero = [[0.0; LANES]; N];
        Self {
            step_x,
            step_y: c0,
            c1,
            px,
            py,
            sum_px: zero,
            sum_py: zero,
            sum_xpy: zero,
        }
    }

    #[inline(always)]
    fn element(&mut self, e: &Element) {
        for k in 0..N {
            for l in 0..LANES {
                let dqx = self.px[k][l] - self.step_x[k][l];
                let dqy = self.py[k][l] - self.step_y[k][l];
                self.step_y[k][l] -= self.c1[k][l];
                let dot = e.qx[l] * dqx + e.qy[l] * dqy;
                let dx = e.scale[l] * dqx - e.slide_x[l] * dot;
                let dy = e.scale[l] * dqy - e.slide_y[l] * dot;
                self.px[k][l] = dx;
                self.py[k][l] = dy;
                self.sum_px[k][l] += dx;
                self.sum_py[k][l] += dy;
                self.sum_xpy[k][l] += e.xc[l] * dy;
            }
        }
    }

    #[inline(always)]
    fn sums(&self, l: usize, values: [f64; 3]) -> [Dual<N>; 3] {
        let [px, py, xpy] = values;
        [(px, &self.sum_px), (py, &self.sum_py), (xpy, &self.sum_xpy)].map(|(v, rows)| Dual {
            v,
            d: std::array::from_fn(|k| rows[k][l]),
        })
    }
}

/// Marches the strips from the leading edge (x = +a(y)) to the trailing edge.
#[inline(always)]
fn march<T: Real>(
    s: &Strips,
    kx: T,
    ky: T,
    ks: T,
    bound_scale: f64,
    nx: usize,
    bound: TractionBound,
) -> Sums<T> {
    let zero = T::constant(0.0);
    // Per lane: px step (constant), py step at centre i: c0 − c1 (i − 1); the bound
    // coefficient gb (g = gb · shape) as 1/gb² (0 in unused lanes): the saturation test and
    // factor by ρ = |q|²/gb², and the tangent's (s/g²) q', by products, not divisions.
    let mut step_t = [zero; LANES];
    let mut c0_t = [zero; LANES];
    let mut c1_t = [zero; LANES];
    let mut gb_inv2 = [0.0; LANES];
    for l in 0..LANES {
        let (dx, half, y) = (s.dx[l], s.half_length[l], s.y[l]);
        step_t[l] = (kx - ks * y) * dx;
        c0_t[l] = (ky + ks * half) * dx;
        c1_t[l] = ks * dx * dx;
        let gb = match bound {
            TractionBound::Parabolic => bound_scale * dx * dx,
            TractionBound::Elliptic => bound_scale * dx,
        };
        gb_inv2[l] = if gb > 0.0 { 1.0 / (gb * gb) } else { 0.0 };
    }
    let mut tangent = T::March::new(&step_t, &c0_t, &c1_t);
    let (step_x, c0, c1) = (step_t.map(T::value), c0_t.map(T::value), c1_t.map(T::value));
    // Virtual values one step before the first centre (half an element from the edge): the
    // first full step then lands on the exact traction at the first centre.
    let mut px: [f64; LANES] = std::array::from_fn(|l| 0.5 * step_x[l]);
    let mut py: [f64; LANES] = std::array::from_fn(|l| 0.5 * c0[l] + 0.125 * c1[l]);
    // The py step at the current centre, c0 − c1 (i − 1), by running differences.
    let mut step_y = c0;
    // Σ px, Σ py = S_n and T = Σ_i S_i (S_i = Σ_{k≤i} py_k): the moment's
    // Σ x_c py = a(y) S_n − dx Σ (i − ½) py = dx T − (a(y) + dx/2) S_n after the march
    // (x_c = a(y) − (i − ½) dx, Σ i py_i = (n + 1) S_n − T): an addition per element.
    let mut sums = Sums {
        px: [0.0; LANES],
        py: [0.0; LANES],
        xpy: [0.0; LANES],
    };
    let mut e = Element {
        qx: [0.0; LANES],
        qy: [0.0; LANES],
        scale: [1.0; LANES],
        slide_x: [0.0; LANES],
        slide_y: [0.0; LANES],
        xc: [0.0; LANES],
    };
    let n = nx as f64;
    for i in 1..=nx {
        let fi = i as f64;
        let w = fi - 0.5;
        // (a(y)² − x_c²) / dx² at centre i, the same for every strip.
        let t = w * (n - w);
        let (shape, shape_inv2) = match bound {
            TractionBound::Parabolic => (t, 1.0 / (t * t)),
            TractionBound::Elliptic => (t.sqrt(), 1.0 / t),
        };
        for l in 0..LANES {
            let mut qx = px[l] - step_x[l];
            let mut qy = py[l] - step_y[l];
            step_y[l] -= c1[l];
            // |q|² / g² = ρ / shape² with ρ = |q|²/gb² (0 in unused lanes).
            let r2 = qx * qx + qy * qy;
            let rho = r2 * gb_inv2[l];
            // g/|q|, below 1 where the element slides (+∞ in unused lanes: they stick), so
            // that the factor is one minimum.
            let root = shape / rho.sqrt();
            let sliding = root < 1.0;
            let scale = if sliding { root } else { 1.0 };
            qx *= scale;
            qy *= scale;
            px[l] = qx;
            py[l] = qy;
            sums.px[l] += qx;
            sums.py[l] += qy;
            sums.xpy[l] += sums.py[l];
            e.qx[l] = qx;
            e.qy[l] = qy;
            e.scale[l] = scale;
            // 1/g² as 1/gb² · 1/shape² (round-off apart): only the derivatives use it.
            let slide = if sliding {
                scale * (gb_inv2[l] * shape_inv2)
            } else {
                0.0
            };
            e.slide_x[l] = slide * qx;
            e.slide_y[l] = slide * qy;
            e.xc[l] = s.half_length[l] - w * s.dx[l];
        }
        tangent.element(&e);
    }
    for l in 0..LANES {
        sums.xpy[l] = s.dx[l] * sums.xpy[l] - (s.half_length[l] + 0.5 * s.dx[l]) * sums.py[l];
    }
    let mut out = Sums {
        px: [zero; LANES],
        py: [zero; LANES],
        xpy: [zero; LANES],
    };
    for l in 0..LANES {
        [out.px[l], out.py[l], out.xpy[l]] = tangent.sums(l, [sums.px[l], sums.py[l], sums.xpy[l]]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dual::Dual;
    use crate::kalker::creep_coefficients;

    #[test]
    // Bit-for-bit equality is the claim: the same operations in the same order.
    #[allow(clippy::float_cmp)]
    fn dispatched_grid_is_the_baseline_grid_bit_for_bit() {
        // The runtime-dispatched march (AVX2 where the CPU has it) against the same body
        // compiled for the baseline, over stick, partial slip and full slip, both bounds and
        // both variants, the force and its derivatives. On a CPU without AVX2 both run the
        // baseline code; the project's machine has it (docs/performance.md).
        let patch = Patch {
            a_m: 6.1e-3,
            b_m: 4.3e-3,
            shear_modulus_pa: 8.1e10,
            coefficients: creep_coefficients(6.1 / 4.3, 0.28).unwrap(),
            normal_force_n: 21e3,
            mu: 0.28,
        };
        for bound in [TractionBound::Parabolic, TractionBound::Elliptic] {
            for variant in [FastsimVariant::Kalker, FastsimVariant::Blended] {
                let params = FastsimParams {
                    nx: 37,
                    ny: 29,
                    bound,
                    variant,
                };
                for creep in [
                    [1e-5, -2e-5, 0.01],
                    [0.0048, -0.054, 0.15],
                    [-0.02, 0.1, 3.2],
                ] {
                    let plain = fastsim_of(&patch, &creep, &params);
                    assert_eq!(plain, fastsim_lanes(&patch, &creep, &params));
                    let dual = std::array::from_fn(|k| Dual::<3>::input(creep[k], k));
                    let got = fastsim_of(&patch, &dual, &params);
                    let want = fastsim_lanes(&patch, &dual, &params);
                    for r in 0..3 {
                        assert_eq!(got[r].v, want[r].v);
                        assert_eq!(got[r].d, want[r].d);
                        assert_eq!(got[r].v, plain[r]);
                    }
                }
            }
        }
    }
}
