//! Scenario builders and signal analysis shared by the integration tests.
#![allow(dead_code)]

use serde_json::{Value, json};

// The scenario builders of the loop's tests, shared rather than copied.
#[path = "../../../squeal-loop/tests/common/mod.rs"]
mod builders;
#[allow(unused_imports, reason = "each test binary uses its own subset")]
pub use builders::{contact, flange_back, load, mode, tread};

/// A scenario with an inline wheel, the given track and contacts.
pub fn scenario(modes: Vec<Value>, contacts: Vec<Value>, f: [f64; 2], track: Value) -> Value {
    let mut s = builders::scenario(modes, contacts, f, json!({}));
    s["track"] = track;
    s
}

pub fn rigid() -> Value {
    json!({ "model": "rigid" })
}

/// Growth rate (1/s) and frequency (Hz) of a signal dominated by one exponentially growing
/// or decaying sinusoid, from its positive peaks in `[t0, t1]`: peak times and values
/// refined by a parabola through the three samples around each maximum; frequency from the
/// mean period, growth rate from a least-squares line through ln(peak).
pub fn growth_and_frequency(t: &[f64], x: &[f64], t0: f64, t1: f64) -> (f64, f64) {
    let mut peaks: Vec<(f64, f64)> = Vec::new();
    for i in 1..x.len() - 1 {
        if t[i] < t0 || t[i] > t1 {
            continue;
        }
        if x[i] > x[i - 1] && x[i] >= x[i + 1] && x[i] > 0.0 {
            let (a, b, c) = (x[i - 1], x[i], x[i + 1]);
            let d = 0.5 * (a - c) / (a - 2.0 * b + c);
            let h = t[i + 1] - t[i];
            peaks.push((t[i] + d * h, b - 0.25 * (a - c) * d));
        }
    }
    assert!(peaks.len() > 10, "too few peaks: {}", peaks.len());
    let n = peaks.len() as f64;
    let freq = (n - 1.0) / (peaks[peaks.len() - 1].0 - peaks[0].0);
    let (mt, ml) = (
        peaks.iter().map(|p| p.0).sum::<f64>() / n,
        peaks.iter().map(|p| p.1.ln()).sum::<f64>() / n,
    );
    let num: f64 = peaks.iter().map(|p| (p.0 - mt) * (p.1.ln() - ml)).sum();
    let den: f64 = peaks.iter().map(|p| (p.0 - mt).powi(2)).sum();
    (num / den, freq)
}

/// The closed-loop pole near `s0` (rad/s) of the loop with the given rail model (None:
/// rigid), by Newton iterations on λ(s) − 1 along the eigenvalue branch λ of G(s) that has
/// the largest real part at s0 (the crossing's; followed by continuity),
/// G(s) assembled from the analytic continuations of the wheel, rail and contact
/// mobilities: `Y^W(s) = Σ s ψψᵀ/(ω² + 2ζωs + s²)`, `S Y^R(s) Sᵀ`, `Y^C = s/k_H`.
pub fn closed_loop_pole(
    model: &squeal_loop::CaseModel,
    rail: Option<&squeal_time::RailFit>,
    s0: num_complex::Complex64,
) -> num_complex::Complex64 {
    use num_complex::Complex64 as C;
    let lambda = |s: C, near: Option<C>| -> C {
        let mut y = [[C::new(0.0, 0.0); 8]; 8];
        for m in model.wheel().modes() {
            let h = s
                / (m.omega_rad_s * m.omega_rad_s
                    + 2.0 * m.damping_ratio * m.omega_rad_s * s
                    + s * s);
            for i in 0..8 {
                for j in 0..8 {
                    y[i][j] += h * m.shape[i] * m.shape[j];
                }
            }
        }
        if let Some(r) = rail {
            let yr = r.mobility_at(s);
            let mut sel = [[0.0; 6]; 8];
            for (k, a) in model.active().iter().enumerate() {
                for (row, v) in a.point.selector().iter().enumerate() {
                    sel[4 * k + row] = *v;
                }
            }
            for i in 0..8 {
                for j in 0..8 {
                    for a in 0..6 {
                        for b in 0..6 {
                            y[i][j] += sel[i][a] * yr[a][b] * sel[j][b];
                        }
                    }
                }
            }
        }
        for (k, a) in model.active().iter().enumerate() {
            y[4 * k + 2][4 * k + 2] += s / a.linearisation.state.hertz.stiffness_n_per_m;
        }
        let g = squeal_loop::assemble(&y, model.linearised_laws()).unwrap();
        let n = 3 * g.contacts;
        let mut work = g.g;
        let mut lam = [C::new(0.0, 0.0); 6];
        assert!(squeal_loop::eigenvalues(&mut work, n, &mut lam));
        *match near {
            Some(v) => lam[..n]
                .iter()
                .min_by(|a, b| (*a - v).norm().total_cmp(&(*b - v).norm())),
            None => lam[..n].iter().max_by(|a, b| a.re.total_cmp(&b.re)),
        }
        .unwrap()
    };
    let mut s = s0;
    let mut branch = lambda(s, None);
    for _ in 0..60 {
        let l = lambda(s, Some(branch));
        let d = 1e-3;
        let df = (lambda(s + d, Some(l)) - lambda(s - d, Some(l))) / (2.0 * d);
        let step = (l - 1.0) / df;
        // Damped so that the branch can be followed (at most 2 % of |s| per step).
        let step = if step.norm() > 0.02 * s.norm() {
            step * (0.02 * s.norm() / step.norm())
        } else {
            step
        };
        branch = l;
        s -= step;
        if step.norm() < 1e-10 * s.norm() {
            return s;
        }
    }
    panic!("no closed-loop pole near {s0}");
}
