//! The head's yaw `psi + z_s theta'` of the one-beam model (`LateralBeam::head_receptance`)
//! against a second method: finite differences along the rail of the wavenumber solution of
//! the fields (`LateralBeam::receptance`, itself checked against quadrature in
//! `quadrature.rs`), `z_s theta' = (u_head - v)'` being the derivative along the rail of the
//! head's lateral displacement relative to the shear centre's; and, at `x = 0`, against
//! wavenumber quadrature of `C(k) D(k)^-1 C(-k)^T` with `C` written here.

mod common;

use common::quadrature;
use num_complex::Complex64 as C;
use track_mobility::{Direction, SupportedRail, Track, TrackConfig};

fn rail(section: &str) -> SupportedRail {
    let cfg: TrackConfig = serde_json::from_value(serde_json::json!({
        "model": "continuous", "rail": { "section": section }
    }))
    .unwrap();
    match cfg.build().unwrap() {
        Track::Supported(r) => r,
        Track::Rigid => unreachable!(),
    }
}

/// Weights `w_m` with `f^(order)(x0) ~ sum_m w_m f(x_m)`: derivatives at `x0` of the
/// Lagrange interpolant through `nodes`.
fn derivative_weights(nodes: &[f64], x0: f64, order: usize) -> Vec<f64> {
    nodes
        .iter()
        .enumerate()
        .map(|(a, &xa)| {
            // Coefficients of L_a(x0 + t) in powers of t.
            let mut c = vec![1.0];
            for (b, &xb) in nodes.iter().enumerate() {
                if a != b {
                    let (lin, den) = (x0 - xb, xa - xb);
                    let mut next = vec![0.0; c.len() + 1];
                    for (p, cp) in c.iter().enumerate() {
                        next[p] += cp * lin / den;
                        next[p + 1] += cp / den;
                    }
                    c = next;
                }
            }
            c[order] * (1..=order).map(|v| v as f64).product::<f64>()
        })
        .collect()
}

const V: usize = 0;
const PSI: usize = 1;
const THETA: usize = 2;

/// `d^order/dx^order` of field receptance entry `(i, j)` at `x` by finite differences of the
/// residue solution; at `x = 0` the mean of the two one-sided limits (the principal value
/// the crate takes), the left one from the parity `g(-x) = p_i p_j g(x)`.
fn derivative(g: &dyn Fn(f64) -> Vec<C>, i: usize, j: usize, x: f64, order: usize) -> C {
    // h: truncation (|k| h)^(7 - order) with |k| < 50 1/m, round-off 1e-16 / h^order.
    let h = 5e-4;
    let parity = [1.0, -1.0, 1.0];
    if order == 0 {
        return g(x)[i * 3 + j];
    }
    if x == 0.0 {
        let nodes: Vec<f64> = (1..=7).map(|m| m as f64 * h).collect();
        let w = derivative_weights(&nodes, 0.0, order);
        let right: C = nodes
            .iter()
            .zip(&w)
            .map(|(&t, wm)| g(t)[i * 3 + j] * wm)
            .sum();
        let left_sign = parity[i] * parity[j] * if order.is_multiple_of(2) { 1.0 } else { -1.0 };
        right * (1.0 + left_sign) * 0.5
    } else {
        let nodes: Vec<f64> = (-3..=3).map(|m| x + m as f64 * h).collect();
        let w = derivative_weights(&nodes, x, order);
        nodes
            .iter()
            .zip(&w)
            .map(|(&t, wm)| g(t)[i * 3 + j] * wm)
            .sum()
    }
}

/// The head receptance in `(v, rz_head, theta)` built from the fields: the yaw output is
/// `psi + z theta'`, the yaw moment loads `psi` and, as the bimoment `z`, `theta'` (its
/// response is `-d/dx` of the torque's, by virtual work: torques `+-1/(2h)` at `+-h`).
fn head_by_differences(g: &dyn Fn(f64) -> Vec<C>, z: f64, x: f64) -> Vec<C> {
    let d = |i, j, m| derivative(g, i, j, x, m);
    let mut h = vec![C::new(0.0, 0.0); 9];
    for i in [V, THETA] {
        for j in [V, THETA] {
            h[i * 3 + j] = d(i, j, 0);
        }
        h[PSI * 3 + i] = d(PSI, i, 0) + z * d(THETA, i, 1);
        h[i * 3 + PSI] = d(i, PSI, 0) - z * d(i, THETA, 1);
    }
    h[PSI * 3 + PSI] =
        d(PSI, PSI, 0) - z * d(PSI, THETA, 1) + z * d(THETA, PSI, 1) - z * z * d(THETA, THETA, 2);
    h
}

/// Entry errors relative to the row and column scales `sqrt(|H_ii(0)| |H_jj(0)|)` (units of
/// metres and radians do not mix, and entries odd in x vanish at 0).
fn worst(a: &[C], b: &[C], point: &[C]) -> (f64, usize) {
    (0..9)
        .map(|e| {
            let (i, j) = (e / 3, e % 3);
            let s = (point[i * 4].norm() * point[j * 4].norm()).sqrt();
            ((a[e] - b[e]).norm() / s, e)
        })
        .fold((0.0, 0), |m, v| if v.0 > m.0 { v } else { m })
}

#[test]
fn head_yaw_is_psi_plus_zs_theta_prime_by_finite_differences() {
    for section in ["60R2", "UIC60"] {
        let rail = rail(section);
        let beam = rail.lateral_beam();
        let z = rail.section.shear_centre_below_head_m;
        for f_hz in [100.0, 700.0, 2500.0] {
            let w = 2.0 * std::f64::consts::PI * f_hz;
            let sy = rail.support.stiffness_per_m(Direction::Lateral, w);
            let sr = rail.support.stiffness_per_m(Direction::Roll, w);
            let g = |x: f64| beam.receptance(sy, sr, w, x).unwrap();
            let point = beam.head_receptance(sy, sr, w, 0.0).unwrap();
            for x in [0.0, 0.45] {
                let crate_h = beam.head_receptance(sy, sr, w, x).unwrap();
                let fd = head_by_differences(&g, z, x);
                let (err, e) = worst(&crate_h, &fd, &point);
                // Finite differences: truncation < 1e-8, round-off < 1e-9 (see `derivative`).
                assert!(
                    err < 1e-6,
                    "{section} {f_hz} Hz x={x} entry {e}: {} vs {} (rel. {err:.2e})",
                    crate_h[e],
                    fd[e]
                );
            }
            // The warping term matters: without it the point yaw is several times smaller.
            let psi_only = g(0.0)[PSI * 3 + PSI];
            assert!(
                point[4].norm() > 1.5 * psi_only.norm(),
                "{section} {f_hz} Hz"
            );
        }
    }
}

#[test]
fn head_yaw_point_receptance_matches_quadrature() {
    let rail = rail("UIC60");
    let beam = rail.lateral_beam();
    let z = rail.section.shear_centre_below_head_m;
    for f_hz in [300.0, 1500.0] {
        let w = 2.0 * std::f64::consts::PI * f_hz;
        let sy = rail.support.stiffness_per_m(Direction::Lateral, w);
        let sr = rail.support.stiffness_per_m(Direction::Roll, w);
        // C(k) D^-1 C(-k)^T with C = I - i k z E_(psi, theta): written as the congruence of
        // the inverse, D^-1 -> C D^-1 C(-k)^T, so that quadrature's own inverse is applied
        // to C(-k)^-T D C(k)^-1, and C^-1 = I + i k z E_(psi, theta).
        let d = |k: C| {
            let dk = beam.stiffness_matrix(sy, sr, w, k);
            let iz = C::new(0.0, 1.0) * k * z;
            // M = C(-k)^-T D C(k)^-1: C(k)^-1 adds iz * column psi to column theta, and
            // C(-k)^-T adds -iz * row psi to row theta.
            let mut m = dk.clone();
            for r in 0..3 {
                m[r * 3 + THETA] += iz * dk[r * 3 + PSI];
            }
            let row_psi: Vec<C> = (0..3).map(|c| m[PSI * 3 + c]).collect();
            for c in 0..3 {
                m[THETA * 3 + c] -= iz * row_psi[c];
            }
            m
        };
        let crate_h = beam.head_receptance(sy, sr, w, 0.0).unwrap();
        let q = quadrature(
            &d,
            3,
            0.0,
            3.0e3,
            1e-10 * crate_h[8].norm().min(crate_h[4].norm()),
        );
        let (err, e) = worst(&crate_h, &q, &crate_h);
        assert!(
            err < 1e-6,
            "{f_hz} Hz entry {e}: {} vs {}",
            crate_h[e],
            q[e]
        );
    }
}

#[test]
fn zero_warping_constant_is_reported_not_summed() {
    // Without warping stiffness the point yaw receptance is infinite (module docs): the
    // residue sum would silently drop the delta; the model names the field instead.
    let cfg: TrackConfig = serde_json::from_value(serde_json::json!({
        "model": "continuous", "rail": { "section": "UIC60", "warping_constant_m6": 0.0 }
    }))
    .unwrap();
    let track = cfg.build().unwrap();
    let w = 2.0 * std::f64::consts::PI * 500.0;
    match track_mobility::rail_mobility(&track, w, &Default::default()) {
        Err(track_mobility::TrackError::OutOfRange { field, .. }) => {
            assert_eq!(field, "rail.warping_constant_m6")
        }
        other => panic!("{other:?}"),
    }
}
