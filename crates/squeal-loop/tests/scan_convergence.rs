//! The adaptive frequency scan against brute force: a uniform 0.05 Hz grid over 100 Hz – 5 kHz
//! (about 100 000 evaluations, 40 samples per half-power band of the lightest fixture mode)
//! with plain nearest-neighbour locus matching finds the same crossings on cases of the
//! 18 m curve (FE wheel, continuous track), and a ζ = 1e-4 wheel (synthetic) loses none.

mod common;
use common::*;
use num_complex::Complex64 as C;
use squeal_loop::scenario::Scenario;
use squeal_loop::{CaseModel, MAX_N, Study, analyse, eigenvalues};
use std::path::Path;

/// Crossings of the real axis beyond +1 on a uniform grid, by sign changes of Im λ between
/// nearest-neighbour-matched samples, linearly interpolated.
fn brute_force(model: &CaseModel, f_min: f64, f_max: f64, step: f64) -> Vec<(f64, f64)> {
    let eig = |f: f64| -> Option<Vec<C>> {
        let m = model.open_loop(2.0 * std::f64::consts::PI * f).ok()??;
        let n = 3 * m.contacts;
        let mut g = m.g;
        let mut out = [C::new(0.0, 0.0); MAX_N];
        eigenvalues(&mut g, n, &mut out).then(|| out[..n].to_vec())
    };
    let mut found = Vec::new();
    let n = ((f_max - f_min) / step) as usize;
    let mut prev = eig(f_min).unwrap();
    for k in 1..=n {
        let f = f_min + k as f64 * step;
        let Some(next) = eig(f) else { continue };
        let mut used = vec![false; next.len()];
        for a in &prev {
            let (j, b) = next
                .iter()
                .enumerate()
                .filter(|(j, _)| !used[*j])
                .min_by(|x, y| (x.1 - a).norm().total_cmp(&(y.1 - a).norm()))
                .unwrap();
            used[j] = true;
            if (a.im > 0.0) != (b.im > 0.0) {
                let t = a.im / (a.im - b.im);
                let re = a.re + t * (b.re - a.re);
                if re > 1.0 {
                    found.push((f - step + t * step, re));
                }
            }
        }
        prev = next;
    }
    found
}

fn compare(model: &CaseModel, s: &Scenario, label: &str, step: f64) -> usize {
    let f = s.file.frequency_hz;
    let adaptive = analyse(model, f.min, f.max, &s.analysis).unwrap();
    let brute = brute_force(model, f.min, f.max, step);
    // Brute force resolves a crossing to its step; bisection to 0.01 Hz.
    let tol = step + 0.01;
    for (f, re) in &brute {
        assert!(
            adaptive
                .unstable
                .iter()
                .any(|u| (u.frequency_hz - f).abs() < tol),
            "{label}: brute force finds {f} Hz (Re λ {re}), the scan does not: {:?}",
            adaptive.unstable
        );
    }
    for u in &adaptive.unstable {
        assert!(
            brute.iter().any(|(f, _)| (u.frequency_hz - f).abs() < tol),
            "{label}: the scan finds {u:?}, brute force does not: {brute:?}"
        );
    }
    brute.len()
}

#[test]
fn fixture_cases_lose_no_crossing() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/curve18m");
    let s = Scenario::from_path(&dir.join("inner.json")).unwrap();
    let study = Study::new(&s).unwrap();
    let mut total = 0;
    for case in [0, 1, 2, 5] {
        let (input, _) = s.case(case).unwrap();
        total += compare(
            &study.model(&input).unwrap(),
            &s,
            &format!("inner case {case}"),
            0.05,
        );
    }
    assert!(total > 0, "the compared cases must squeal somewhere");
}

#[test]
fn lightly_damped_wheel_loses_no_crossing() {
    // Five modes with ζ = 1e-4 (half-power band 0.04 Hz at 400 Hz, narrower still where the
    // Hertz springs stiffen a mode) over 300 Hz – 2.6 kHz; the brute-force step is 0.005 Hz
    // (~460 000 evaluations), eight samples per band.
    let modes: Vec<_> = (0..5)
        .map(|k| {
            let f = 400.0 + 430.0 * k as f64;
            let a = 0.05 + 0.02 * (k % 3) as f64;
            mode(
                f,
                1e-4,
                [0.01 * k as f64, a, 0.5 * a, 3.0 * a, 0.1, 0.2 * a],
            )
        })
        .collect();
    let tread = tread(21.0);
    let flange = flange_back(3.0);
    let s = load(&scenario(
        modes,
        vec![tread, flange],
        [300.0, 2600.0],
        serde_json::json!({}),
    ));
    let study = Study::new(&s).unwrap();
    let (input, _) = s.nominal().unwrap();
    let n = compare(&study.model(&input).unwrap(), &s, "zeta 1e-4", 0.005);
    assert!(n >= 3, "expected several crossings, brute force found {n}");
}
