//! A tabulated rail mobility for fast evaluation on adaptive frequency grids.
//!
//! Nodes in `u = ln f` are refined adaptively from a uniform start (`start_per_decade`)
//! until, on every interval, the interpolant (cubic Lagrange through the four nearest
//! nodes, in `u`) predicts the direct evaluation at the interval's midpoint to within
//! `build_tolerance`, every entry relative to its row and column scale
//! `sqrt(|Y_ii| |Y_jj|)` (its own magnitude on the diagonal). Midpoint errors of a cubic
//! bound the error elsewhere in the interval to within a small factor, so with the default
//! `build_tolerance = 3e-5` the documented (and tested, entry by entry) error anywhere in the
//! range is below `1e-4`; measured at 300 frequencies over 50-5000 Hz it is below 2.7e-5 for
//! every entry of the default track, 60E1 and a one-beam 60R2. (The max-entry norm used
//! before let the small entries inherit the tolerance of the largest, rx/rx: uz/uz erred by
//! up to 6.8e-4 and ux/ux by 1.3e-3 of themselves on 60E1.)
//!
//! Cost: each pass splits every interval whose midpoint fails; the direct values at the
//! midpoints of intervals that pass are kept for the next pass (same end nodes, same
//! midpoint, same value), so every midpoint is evaluated once: `2 n - 1` direct evaluations
//! for `n` nodes (783 for the 392 nodes of the default track over 100-5000 Hz; 847 for 424
//! nodes with the max-entry norm at 1e-5, and 1921 when every pass re-evaluated every
//! midpoint). The evaluations of a pass run in parallel (rayon) and
//! are inserted in node order: the table is the same, bit for bit, for any number of threads
//! (tested), and the same as a serial refinement.

use num_complex::Complex64 as C;
use rayon::prelude::*;
use squeal_frames::Mat6;

use crate::error::{TrackError, out_of_range};
use crate::mobility::{MobilityParams, rail_mobility};
use crate::track::Track;

/// Knobs of the table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableParams {
    /// Mobility models.
    pub mobility: MobilityParams,
    /// Error accepted at interval midpoints while refining, every entry relative to its row
    /// and column scale `sqrt(|Y_ii| |Y_jj|)`.
    pub build_tolerance: f64,
    /// Initial uniform node density, nodes per decade.
    pub start_per_decade: usize,
    /// Upper bound on the number of nodes.
    pub max_nodes: usize,
}

impl Default for TableParams {
    fn default() -> Self {
        TableParams {
            mobility: MobilityParams::default(),
            build_tolerance: 3e-5,
            start_per_decade: 40,
            max_nodes: 20_000,
        }
    }
}

/// Rail mobility tabulated over `[f_min, f_max]`.
#[derive(Debug, Clone, PartialEq)]
pub struct RailMobilityTable {
    u: Vec<f64>,
    y: Vec<Mat6<C>>,
    rigid: bool,
}

/// The largest entry error of `a` against `b`, each entry relative to its row and column
/// scale `sqrt(|b_ii| |b_jj|)`: its own magnitude on the diagonal, and off it the bound that
/// reciprocity and passivity put on the real parts (`|Re Y_ij| <= sqrt(Re Y_ii Re Y_jj)`),
/// in the entry's own units. Unlike the max-entry norm it does not let the small entries
/// (uz/uz is about 140 times smaller than rx/rx) inherit the large ones' tolerance. A zero
/// diagonal (not met on a supported track) falls back to the largest entry as the scale.
fn rel_err(a: &Mat6<C>, b: &Mat6<C>) -> f64 {
    let largest = b.iter().flatten().map(|v| v.norm()).fold(0.0, f64::max);
    let mut worst: f64 = 0.0;
    for i in 0..6 {
        for j in 0..6 {
            let diff = (a[i][j] - b[i][j]).norm();
            if diff == 0.0 {
                continue;
            }
            let s = (b[i][i].norm() * b[j][j].norm()).sqrt();
            let s = if s > 0.0 { s } else { largest };
            worst = worst.max(if s > 0.0 { diff / s } else { diff });
        }
    }
    worst
}

fn direct(track: &Track, u: f64, p: &MobilityParams) -> Result<Mat6<C>, TrackError> {
    rail_mobility(track, 2.0 * std::f64::consts::PI * u.exp(), p)
}

/// Direct values at the nodes `u` (ln Hz), evaluated in parallel and returned in the order of
/// `u`; on failure the error of the first failing node in that order. Each value is a pure
/// function of its node, so the result does not depend on the number of threads.
fn evaluate_all(track: &Track, u: &[f64], p: &MobilityParams) -> Result<Vec<Mat6<C>>, TrackError> {
    let all: Vec<Result<Mat6<C>, TrackError>> =
        u.par_iter().map(|&v| direct(track, v, p)).collect();
    all.into_iter().collect()
}

fn interpolate(u: &[f64], y: &[Mat6<C>], x: f64) -> Mat6<C> {
    let n = u.len();
    let i = u.partition_point(|&v| v <= x).clamp(1, n - 1) - 1; // u[i] <= x < u[i+1]
    let lo = i.saturating_sub(1).min(n.saturating_sub(4));
    let hi = (lo + 4).min(n);
    let mut out = [[C::new(0.0, 0.0); 6]; 6];
    for a in lo..hi {
        let mut w = 1.0;
        for b in lo..hi {
            if a != b {
                w *= (x - u[b]) / (u[a] - u[b]);
            }
        }
        for r in 0..6 {
            for c in 0..6 {
                out[r][c] += y[a][r][c] * w;
            }
        }
    }
    out
}

impl RailMobilityTable {
    /// Builds the table for `track` on `[f_min_hz, f_max_hz]`.
    pub fn new(
        track: &Track,
        f_min_hz: f64,
        f_max_hz: f64,
        params: &TableParams,
    ) -> Result<Self, TrackError> {
        if !(f_min_hz.is_finite() && f_min_hz > 0.0) {
            return Err(out_of_range(
                "f_min_hz",
                f_min_hz,
                "a finite frequency > 0 Hz",
            ));
        }
        if !(f_max_hz.is_finite() && f_max_hz > f_min_hz) {
            return Err(out_of_range(
                "f_max_hz",
                f_max_hz,
                &format!("a finite frequency > f_min_hz = {f_min_hz}"),
            ));
        }
        if !(params.build_tolerance > 0.0 && params.build_tolerance.is_finite()) {
            return Err(out_of_range(
                "build_tolerance",
                params.build_tolerance,
                "a finite number > 0",
            ));
        }
        if matches!(track, Track::Rigid) {
            return Ok(RailMobilityTable {
                u: vec![f_min_hz.ln(), f_max_hz.ln()],
                y: vec![],
                rigid: true,
            });
        }
        let (u0, u1) = (f_min_hz.ln(), f_max_hz.ln());
        let decades = (f_max_hz / f_min_hz).log10();
        let n0 = ((decades * params.start_per_decade.max(4) as f64).ceil() as usize).max(4);
        let mut u: Vec<f64> = (0..=n0)
            .map(|i| u0 + (u1 - u0) * i as f64 / n0 as f64)
            .collect();
        let mut y = evaluate_all(track, &u, &params.mobility)?;
        let mid = |u: &[f64], i: usize| 0.5 * (u[i] + u[i + 1]);
        // Direct values at the interval midpoints. An interval that is not split keeps its
        // end nodes, hence its midpoint and that value: each midpoint is evaluated once, and
        // only the halves of split intervals need new evaluations in the next pass.
        let all_mids: Vec<f64> = (0..u.len() - 1).map(|i| mid(&u, i)).collect();
        let mut mid_y = evaluate_all(track, &all_mids, &params.mobility)?;
        loop {
            let split: Vec<bool> = (0..mid_y.len())
                .map(|i| {
                    rel_err(&interpolate(&u, &y, mid(&u, i)), &mid_y[i]) > params.build_tolerance
                })
                .collect();
            let n_split = split.iter().filter(|&&s| s).count();
            if n_split == 0 {
                break;
            }
            if u.len() + n_split > params.max_nodes {
                return Err(out_of_range(
                    "max_nodes",
                    params.max_nodes as f64,
                    "a larger node budget (the table did not reach its tolerance)",
                ));
            }
            // The split intervals' midpoints become nodes (in order).
            let mut new_u = Vec::with_capacity(u.len() + n_split);
            let mut new_y = Vec::with_capacity(u.len() + n_split);
            for i in 0..mid_y.len() {
                new_u.push(u[i]);
                new_y.push(y[i]);
                if split[i] {
                    new_u.push(mid(&u, i));
                    new_y.push(mid_y[i]);
                }
            }
            new_u.push(u[u.len() - 1]);
            new_y.push(y[y.len() - 1]);
            // Midpoints of the halves of the split intervals, evaluated together.
            let halves: Vec<f64> = (0..mid_y.len())
                .filter(|&i| split[i])
                .flat_map(|i| {
                    let m = mid(&u, i);
                    [0.5 * (u[i] + m), 0.5 * (m + u[i + 1])]
                })
                .collect();
            let mut fresh_y = evaluate_all(track, &halves, &params.mobility)?.into_iter();
            let mut new_mid_y = Vec::with_capacity(new_u.len() - 1);
            for i in 0..mid_y.len() {
                if split[i] {
                    new_mid_y.extend(fresh_y.by_ref().take(2));
                } else {
                    new_mid_y.push(mid_y[i]);
                }
            }
            (u, y, mid_y) = (new_u, new_y, new_mid_y);
        }
        Ok(RailMobilityTable { u, y, rigid: false })
    }

    /// Interpolated 6x6 mobility at `omega` (rad/s), inside the table's range.
    pub fn eval(&self, omega: f64) -> Result<Mat6<C>, TrackError> {
        let x = (omega / (2.0 * std::f64::consts::PI)).ln();
        let (lo, hi) = (self.u[0], self.u[self.u.len() - 1]);
        // Accept round-off at the ends.
        let tol = 1e-12 * (hi - lo);
        if !(x >= lo - tol && x <= hi + tol) {
            return Err(out_of_range(
                "omega",
                omega,
                &format!(
                    "within the table's range {:.6} - {:.6} rad/s",
                    2.0 * std::f64::consts::PI * lo.exp(),
                    2.0 * std::f64::consts::PI * hi.exp()
                ),
            ));
        }
        if self.rigid {
            return Ok([[C::new(0.0, 0.0); 6]; 6]);
        }
        Ok(interpolate(&self.u, &self.y, x.clamp(lo, hi)))
    }

    /// Number of frequency nodes.
    pub fn len(&self) -> usize {
        self.u.len()
    }

    /// True for the rigid track's empty table.
    pub fn is_empty(&self) -> bool {
        self.y.is_empty()
    }
}
