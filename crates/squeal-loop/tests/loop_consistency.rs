//! The open-loop criterion against independent views of the same system:
//! - two contacts with N0_2 → 0 give the one-contact result (and an unloaded contact drops out);
//! - the closed-loop state-space poles of a modal wheel on a rigid rail with Hertz springs
//!   and the same K, H: every unstable pole of small growth rate has an open-loop crossing
//!   within 1 % in frequency, and the crossings' senses add up to the number of unstable
//!   poles (generalised Nyquist: a crossing without a pole is one of a pair of opposite
//!   senses, a locus that crosses twice).

mod common;
use common::*;
use rand::{RngExt, SeedableRng};
use serde_json::json;
use squeal_loop::{CaseAnalysis, Study, analyse};

/// The analysis of the nominal case and, independently, the poles of its state-space closed
/// loop (rigid rail).
fn run(s: &squeal_loop::scenario::Scenario) -> (CaseAnalysis, Vec<squeal_loop::ClosedLoopPole>) {
    let (input, _) = s.nominal().unwrap();
    let study = Study::new(s).unwrap();
    let f = s.file.frequency_hz;
    let model = study.model(&input).unwrap();
    let poles = squeal_loop::closed_loop_poles(&model).unwrap();
    (analyse(&model, f.min, f.max, &s.analysis).unwrap(), poles)
}

fn wheel() -> Vec<serde_json::Value> {
    vec![
        mode(1270.0, 1e-3, [0.02, 0.25, 0.08, 0.9, 0.1, 0.3]),
        mode(1420.0, 1e-3, [0.0, 0.15, 0.05, 0.5, 0.0, 0.0]),
        mode(2480.0, 1e-3, [0.0, 0.05, 0.15, 0.2, 0.0, 0.0]),
    ]
}

#[test]
fn vanishing_second_contact_gives_the_one_contact_result() {
    let tread = tread(21.0);
    let (one, _) = run(&load(&scenario(
        wheel(),
        vec![tread.clone()],
        [100.0, 5000.0],
        json!({}),
    )));
    assert!(
        !one.unstable.is_empty(),
        "the test needs a squealing tread contact"
    );
    // A dropped contact gives exactly the one-contact analysis.
    let (dropped, _) = run(&load(&scenario(
        wheel(),
        vec![tread.clone(), flange_back(0.0)],
        [100.0, 5000.0],
        json!({}),
    )));
    assert_eq!(dropped.unstable, one.unstable);
    // Loads falling to zero (threshold off): the Hertz spring softens as N^(1/3) and the
    // second contact's hold on the wheel with it, so the distance to the one-contact
    // crossings must fall by 1000^(1/3) = 10 for every factor 1000 in load — which also
    // bounds the limit's distance to a few per cent of the last step's (about 0.02 Hz).
    let mut distances = Vec::new();
    for n_kn in [1e-6, 1e-9, 1e-12] {
        let (two, _) = run(&load(&scenario(
            wheel(),
            vec![tread.clone(), flange_back(n_kn)],
            [100.0, 5000.0],
            json!({ "min_normal_force_n": 0.0 }),
        )));
        assert_eq!(
            two.unstable.len(),
            one.unstable.len(),
            "{:?} vs {:?}",
            two.unstable,
            one.unstable
        );
        let distance = two
            .unstable
            .iter()
            .zip(&one.unstable)
            .map(|(a, b)| (a.frequency_hz - b.frequency_hz).abs())
            .fold(0.0, f64::max);
        distances.push(distance);
    }
    for w in distances.windows(2) {
        let ratio = w[0] / w[1];
        assert!(
            (ratio - 10.0).abs() < 0.5,
            "distances {distances:?} Hz do not fall as N^(1/3)"
        );
    }
}

/// Random wheels (3–6 modes, ζ from 1e-4 to 1e-2, times `damping_scale`) with two contacts
/// of Table-1-like geometry and creepage on a rigid rail.
struct Trial {
    modes: Vec<(f64, f64, [f64; 6])>,
    tread_kn: f64,
    flange_kn: f64,
}

fn trials(n: usize) -> Vec<Trial> {
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(11);
    (0..n)
        .map(|trial| Trial {
            modes: (0..3 + trial % 4)
                .map(|_| {
                    let f = 300.0 + 4000.0 * rng.random::<f64>();
                    let zeta = 10f64.powf(-4.0 + 2.0 * rng.random::<f64>());
                    let sh: [f64; 6] = std::array::from_fn(|i| {
                        (rng.random::<f64>() - 0.5) * if i < 3 { 0.6 } else { 2.0 }
                    });
                    (f, zeta, sh)
                })
                .collect(),
            tread_kn: 15.0 + 10.0 * rng.random::<f64>(),
            flange_kn: 6.0 * rng.random::<f64>(),
        })
        .collect()
}

impl Trial {
    fn scenario(&self, damping_scale: f64) -> squeal_loop::scenario::Scenario {
        let modes = self
            .modes
            .iter()
            .map(|&(f, z, sh)| mode(f, (z * damping_scale).min(0.5), sh))
            .collect();
        let tread = tread(self.tread_kn);
        let flange = flange_back(self.flange_kn);
        load(&scenario(
            modes,
            vec![tread, flange],
            [50.0, 8000.0],
            json!({}),
        ))
    }
}

fn max_growth(s: &squeal_loop::scenario::Scenario) -> Option<squeal_loop::ClosedLoopPole> {
    let (input, _) = s.nominal().unwrap();
    let study = Study::new(s).unwrap();
    let poles = squeal_loop::closed_loop_poles(&study.model(&input).unwrap()).unwrap();
    poles
        .into_iter()
        .max_by(|a, b| a.growth_rate_per_s.total_cmp(&b.growth_rate_per_s))
}

/// At every closed-loop pole s_p the open loop, continued to complex frequency, has an
/// eigenvalue exactly 1: det(I − G(s_p)) = 0. This ties the two formulations together
/// (same K, H, k_H; Y^W(s) = Σ s ψψᵀ/(ω_m² + 2ζω_m s + s²), Y^C = s/k_H).
#[test]
fn the_open_loop_has_eigenvalue_one_at_every_closed_loop_pole() {
    for s in trials(20).iter().map(|t| t.scenario(1.0)) {
        let (input, _) = s.nominal().unwrap();
        let study = Study::new(&s).unwrap();
        let model = study.model(&input).unwrap();
        let poles = squeal_loop::closed_loop_poles(&model).unwrap();
        for p in poles.iter().filter(|p| p.frequency_hz > 1.0) {
            let sp = num_complex::Complex64::new(
                p.growth_rate_per_s,
                2.0 * std::f64::consts::PI * p.frequency_hz,
            );
            let mut y = [[num_complex::Complex64::new(0.0, 0.0); 8]; 8];
            for m in model.wheel().modes() {
                let h = sp
                    / (m.omega_rad_s * m.omega_rad_s
                        + 2.0 * m.damping_ratio * m.omega_rad_s * sp
                        + sp * sp);
                for i in 0..8 {
                    for j in 0..8 {
                        y[i][j] += h * m.shape[i] * m.shape[j];
                    }
                }
            }
            for (k, a) in model.active().iter().enumerate() {
                y[4 * k + 2][4 * k + 2] += sp / a.linearisation.state.hertz.stiffness_n_per_m;
            }
            let g = squeal_loop::assemble(&y, model.linearised_laws()).unwrap();
            let n = 3 * g.contacts;
            let mut work = g.g;
            let mut lam = [num_complex::Complex64::new(0.0, 0.0); 6];
            assert!(squeal_loop::eigenvalues(&mut work, n, &mut lam));
            let nearest = lam[..n]
                .iter()
                .map(|l| (l - 1.0).norm())
                .fold(f64::INFINITY, f64::min);
            // The pole from the 2M×2M eigensolve is accurate to about ε‖A‖/|s| ≈ 1e-11
            // relative; near a light resonance |dλ/ds| reaches ~25 s, so λ may miss 1 by a
            // few 1e-6: 1e-4 leaves a margin of 40.
            assert!(
                nearest < 1e-4,
                "pole {p:?}: nearest eigenvalue to 1 at distance {nearest}"
            );
        }
    }
}

#[test]
fn open_loop_crossings_match_closed_loop_poles() {
    let mut near_neutral = 0;
    for (trial, t) in trials(150).iter().enumerate() {
        let s = t.scenario(1.0);
        let (a, poles) = run(&s);
        let unstable: Vec<_> = poles.iter().filter(|p| p.growth_rate_per_s > 0.0).collect();
        // Generalised Nyquist: the senses add up to the number of unstable poles.
        let net: i32 = a.unstable.iter().map(|u| i32::from(u.sense)).sum();
        assert_eq!(
            net,
            unstable.len() as i32,
            "trial {trial}: crossings {:?}, unstable poles {unstable:?}",
            a.unstable
        );
        if unstable.is_empty() || near_neutral >= 25 {
            continue;
        }
        // Raise all modal damping until the most unstable pole is just unstable
        // (σ < 1e-5 ω): near a pole s_p = σ + iω_p the crossing lies where
        // Im[λ'(s_p)(iω − s_p)] = 0, |ω − ω_p| ≈ σ |tan arg λ'|, so the criterion is exact as
        // σ → 0 (at σ of 1e-3 ω offsets of ~30σ are seen where a locus passes +1 nearly
        // tangentially).
        let (mut lo, mut hi) = (0.0f64, 4.0f64); // log10 of the damping scale
        if max_growth(&t.scenario(10f64.powf(hi))).is_some_and(|p| p.growth_rate_per_s > 0.0) {
            continue; // unstable however damped (friction-driven pole away from the modes)
        }
        let mut pole = None;
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            let p = max_growth(&t.scenario(10f64.powf(mid))).unwrap();
            if p.growth_rate_per_s > 0.0 {
                lo = mid;
                pole = Some(p);
                if p.growth_rate_per_s < 1e-5 * 2.0 * std::f64::consts::PI * p.frequency_hz {
                    break;
                }
            } else {
                hi = mid;
            }
        }
        let Some(p) = pole else { continue };
        let (a, _) = run(&t.scenario(10f64.powf(lo)));
        near_neutral += 1;
        let near = a
            .unstable
            .iter()
            .any(|u| (u.frequency_hz / p.frequency_hz - 1.0).abs() < 0.01);
        assert!(
            near,
            "trial {trial}: near-neutral pole {p:?} has no crossing within 1 %: {:?}",
            a.unstable
        );
    }
    assert!(
        near_neutral >= 10,
        "too few near-neutral unstable poles to test: {near_neutral}"
    );
}

/// The Newton pole of every crossing (the open loop continued to complex s, λ(s) = 1) is a
/// pole of the state-space closed loop, an independent formulation: the same s to 1e-6 of
/// |s| (the state-space eigensolve itself is accurate to some 1e-9 of |s| here: ε‖A‖ with
/// ‖A‖ ≈ ω², times the conditioning of the unbalanced first-order form).
#[test]
fn newton_poles_of_the_crossings_are_state_space_poles() {
    let mut matched = 0;
    for (trial, t) in trials(60).iter().enumerate() {
        let (a, poles) = run(&t.scenario(1.0));
        for u in &a.unstable {
            let p = u.pole.expect("a rigid rail gives every crossing its pole");
            let s = num_complex::Complex64::new(p.growth_rate_per_s, p.frequency_hz);
            let nearest = poles
                .iter()
                .min_by(|x, y| {
                    let d = |q: &squeal_loop::ClosedLoopPole| {
                        (num_complex::Complex64::new(q.growth_rate_per_s, q.frequency_hz) - s)
                            .norm()
                    };
                    d(x).total_cmp(&d(y))
                })
                .unwrap();
            let sp = 2.0 * std::f64::consts::PI * nearest.frequency_hz;
            let ds = num_complex::Complex64::new(
                p.growth_rate_per_s - nearest.growth_rate_per_s,
                2.0 * std::f64::consts::PI * (p.frequency_hz - nearest.frequency_hz),
            );
            assert!(
                ds.norm() <= 1e-6 * sp,
                "trial {trial}, crossing {u:?}: Newton {p:?}, state space {nearest:?}"
            );
            matched += 1;
        }
    }
    assert!(matched >= 20, "only {matched} crossings tested");
}
