//! The time-domain system with the linearised contact law against the closed-loop poles of
//! the same loop computed in the frequency domain: `squeal_loop::closed_loop_poles` (modal
//! wheel, Hertz springs, rigid rail; same K, H, k_H), and, for an elastic rail, the root of
//! det(I − G(s)) with the fitted rail's analytic continuation.
//!
//! Error budget of the 2 % tolerance (the brief's): the scheme is the trapezoidal rule for
//! the coupling and exact for the modes, so the contact's negative damping and stiffness
//! carry a relative phase error ≈ (ωh)²/12 = 7e-4 at 1.4 kHz with h = 1/(20 × 5 kHz); the
//! growth rate is a difference of that term and the modal damping, which amplifies it by
//! ratio/|ratio − 1| ≤ 3 here, i.e. ≤ 0.2 %; the peak fit of a pure exponential sinusoid
//! sampled 70 times a period is accurate to (ωh)⁴ ≈ 1e-5. 2 % leaves a factor 10.

mod common;
use common::*;
use num_complex::Complex64 as C;
use squeal_loop::Study;
use squeal_time::{ContactModel, Simulation, SimulationParams, TimeDomain};
use std::f64::consts::PI;

fn linear(duration_s: f64) -> SimulationParams {
    SimulationParams {
        duration_s,
        contact: ContactModel::Linearised,
        ..SimulationParams::default()
    }
}

fn series(sim: &Simulation, f: impl Fn(&squeal_time::Sample) -> f64) -> (Vec<f64>, Vec<f64>) {
    (
        sim.samples.iter().map(|s| s.time_s).collect(),
        sim.samples.iter().map(f).collect(),
    )
}

fn assert_close(what: &str, measured: f64, expected: f64, tolerance: f64) {
    assert!(
        (measured / expected - 1.0).abs() < tolerance,
        "{what}: measured {measured}, expected {expected}"
    );
}

#[test]
fn single_mode_grows_and_decays_at_the_closed_loop_rate() {
    for ratio in [1.5, 0.7] {
        let c = contact("tread", [0.0; 3], 0.0, 20.0, [0.0, -0.05, 0.0], 0.05);
        let probe = load(&scenario(
            vec![mode(1420.0, 2e-3, [0.0, 1.0, 0.0, 0.0, 0.0, 0.0])],
            vec![c.clone()],
            [100.0, 5000.0],
            rigid(),
        ));
        let (input, _) = probe.nominal().unwrap();
        let study = Study::new(&probe).unwrap();
        let k = study.model(&input).unwrap().active()[0].linearisation.k[1][1];
        // K_yy φ²/(2ζω) = ratio (docs/design.md single-DOF check); a small normal component adds
        // the Hertz spring and H to the loop.
        let phi = (ratio * 2.0 * 2e-3 * 2.0 * PI * 1420.0 / k).sqrt();
        let s = load(&scenario(
            vec![mode(1420.0, 2e-3, [0.0, phi, 0.02, 0.0, 0.0, 0.0])],
            vec![c],
            [100.0, 5000.0],
            rigid(),
        ));
        let (input, _) = s.nominal().unwrap();
        let study = Study::new(&s).unwrap();
        let model = study.model(&input).unwrap();
        let poles = squeal_loop::closed_loop_poles(&model).unwrap();
        assert_eq!(poles.len(), 1);
        let td = TimeDomain::new(&s, linear(0.3)).unwrap();
        let sim = td.simulate(&model, &mut |_, _| {}).unwrap();
        let (t, x) = series(&sim, |s| s.contacts[0].wheel_velocity[1]);
        let (sigma, f) = growth_and_frequency(&t, &x, 0.01, 0.3);
        assert_close("growth rate", sigma, poles[0].growth_rate_per_s, 0.02);
        assert_close("frequency", f, poles[0].frequency_hz, 0.02);
        assert_eq!(sigma > 0.0, ratio > 1.0);
    }
}

/// A wheel of three modes (the paper's 1270/1420/2480 Hz, illustrative shapes) with the
/// tread and flange-back contacts of Table 1.
fn three_mode_wheel(damping: [f64; 3]) -> Vec<serde_json::Value> {
    vec![
        mode(1270.0, damping[0], [0.006, 0.075, 0.024, 0.27, 0.03, 0.09]),
        mode(1420.0, damping[1], [0.0, 0.045, 0.015, 0.15, 0.0, 0.0]),
        mode(2480.0, damping[2], [0.0, 0.015, 0.045, 0.06, 0.0, 0.0]),
    ]
}

/// [`three_mode_wheel`] with the tread and flange-back contacts on a rigid rail, over
/// 100–5000 Hz.
fn three_modes_two_contacts_on_a_rigid_rail(damping: [f64; 3]) -> squeal_loop::scenario::Scenario {
    load(&scenario(
        three_mode_wheel(damping),
        vec![tread(21.0), flange_back(3.0)],
        [100.0, 5000.0],
        rigid(),
    ))
}

#[test]
fn two_contacts_three_modes_follow_the_dominant_closed_loop_pole() {
    // One growing and two decaying poles; then three decaying ones. The dominant pole must
    // lead the next by e^4 over the measuring window (asserted).
    for (damping, duration, window) in [
        ([1.5e-3, 4e-3, 3e-3], 0.3, 0.25),
        ([5e-3, 5e-3, 5e-3], 0.6, 0.4),
    ] {
        let s = three_modes_two_contacts_on_a_rigid_rail(damping);
        let (input, _) = s.nominal().unwrap();
        let study = Study::new(&s).unwrap();
        let model = study.model(&input).unwrap();
        let mut poles = squeal_loop::closed_loop_poles(&model).unwrap();
        poles.sort_by(|a, b| b.growth_rate_per_s.total_cmp(&a.growth_rate_per_s));
        let (p, next) = (poles[0], poles[1]);
        assert!(
            (p.growth_rate_per_s - next.growth_rate_per_s) * window > 4.0,
            "{poles:?}"
        );
        let td = TimeDomain::new(&s, linear(duration)).unwrap();
        let sim = td.simulate(&model, &mut |_, _| {}).unwrap();
        let (t, x) = series(&sim, |s| s.contacts[0].wheel_velocity[1]);
        let (sigma, f) = growth_and_frequency(&t, &x, duration - window, duration);
        assert_close("growth rate", sigma, p.growth_rate_per_s, 0.02);
        assert_close("frequency", f, p.frequency_hz, 0.02);
    }
}

#[test]
fn elastic_rail_follows_the_closed_loop_pole_of_the_fitted_rail() {
    // The continuous tram track (defaults): the pole is the root of det(I − G(s)) with the
    // rail model's analytic continuation, found by Newton from the open-loop crossing.
    let c = contact("tread", [0.0; 3], 0.0, 20.0, [0.0, -0.05, 0.0], 0.05);
    let wheel = vec![mode(1420.0, 2e-3, [0.0, 0.1, 0.02, 0.0, 0.0, 0.0])];
    // The pole finder itself, on the rigid track, against squeal-loop's eigen-solution
    // (agreement to the Newton tolerance, 1e-10 relative, times the conditioning).
    let r = load(&scenario(
        wheel.clone(),
        vec![c.clone()],
        [100.0, 5000.0],
        rigid(),
    ));
    let (ri, _) = r.nominal().unwrap();
    let rs = Study::new(&r).unwrap();
    let rm = rs.model(&ri).unwrap();
    let p = squeal_loop::closed_loop_poles(&rm).unwrap()[0];
    let q = closed_loop_pole(&rm, None, C::new(0.0, 2.0 * PI * p.frequency_hz));
    assert!(
        (q - C::new(p.growth_rate_per_s, 2.0 * PI * p.frequency_hz)).norm() < 1e-6 * q.norm(),
        "{q} vs {p:?}"
    );
    let s = load(&scenario(
        wheel,
        vec![c],
        [100.0, 5000.0],
        serde_json::json!({ "model": "continuous" }),
    ));
    let (input, _) = s.nominal().unwrap();
    let study = Study::new(&s).unwrap();
    let model = study.model(&input).unwrap();
    let td = TimeDomain::new(&s, linear(0.3)).unwrap();
    let a = squeal_loop::analyse(&model, 100.0, 5000.0, &s.analysis).unwrap();
    let start = C::new(0.0, 2.0 * PI * a.unstable[0].frequency_hz);
    let pole = closed_loop_pole(&model, td.rail(), start);
    let sim = td.simulate(&model, &mut |_, _| {}).unwrap();
    let (t, x) = series(&sim, |s| s.contacts[0].wheel_velocity[1]);
    let (sigma, f) = growth_and_frequency(&t, &x, 0.15, 0.3);
    assert_close("growth rate", sigma, pole.re, 0.02);
    assert_close("frequency", f, pole.im / (2.0 * PI), 0.02);
}

#[test]
fn linear_phase_fit_finds_the_growing_closed_loop_poles() {
    // The matrix pencil of the first 20 ms against the closed-loop poles: the growing pole
    // of the first wheel (and no other tone), none for the second (all poles decay).
    // Tolerances: the scheme's error on the growth rate (≤ 0.2 %, above) and on the
    // frequency ((ωh)²/24 ≈ 3e-4 of the pole's damped frequency), times 2.5.
    for damping in [[1.5e-3, 4e-3, 3e-3], [5e-3, 5e-3, 5e-3]] {
        let s = three_modes_two_contacts_on_a_rigid_rail(damping);
        let (input, _) = s.nominal().unwrap();
        let study = Study::new(&s).unwrap();
        let model = study.model(&input).unwrap();
        let growing: Vec<_> = squeal_loop::closed_loop_poles(&model)
            .unwrap()
            .into_iter()
            .filter(|p| p.growth_rate_per_s > 0.0)
            .collect();
        let td = TimeDomain::new(&s, linear(0.03)).unwrap();
        let sim = td.simulate(&model, &mut |_, _| {}).unwrap();
        let tones = sim.linear_tones(100.0, 5000.0);
        assert_eq!(tones.len(), growing.len(), "{tones:?} vs {growing:?}");
        for (t, p) in tones.iter().zip(&growing) {
            assert_close(
                "growth rate",
                t.growth_rate_per_s,
                p.growth_rate_per_s,
                5e-3,
            );
            assert_close("frequency", t.frequency_hz, p.frequency_hz, 1e-3);
        }
    }
}

#[test]
fn crossing_poles_on_the_continuous_track_match_the_linear_time_history() {
    // The production path (`squeal_loop::analyse`: Newton on λ(s) = 1 with the rail's
    // rational fit, the poles `squeal sweep` reports) against the linearised time domain
    // (`squeal simulate --linear`) on the same case: the built-in 18 m curve (inner wheel,
    // all 473 FE modes, tread and flange-back contacts, continuous track), case 234, the one
    // of the 450 whose most unstable pole leads the next crossing's the most (about 210
    // against 22 1/s, at 3.8 kHz). The growth rate and frequency are measured here from the
    // peaks of the tread's lateral wheel velocity over 0.04–0.1 s, where the leading pole is
    // ahead of the next crossing's by e^4 (asserted) and of every decaying mode's start by
    // e^8. The start is 1e-9 m/s per mode, so that the growth by e^21 stays within the
    // contact solve's absolute tolerance (1e-6 of N₀; the law is linear, the amplitude
    // arbitrary). h = 5 µs: the scheme's frequency error (ωh)²/24 ≈ 6e-4 at 3.8 kHz.
    // Tolerances (the brief's): 0.5 % in frequency, 2 % in growth rate.
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/curve18m/inner.json");
    let text = std::fs::read_to_string(&path).unwrap();
    let s = squeal_loop::scenario::Scenario::from_json(&text, path.parent().unwrap()).unwrap();
    let (input, _) = s.case(234).unwrap();
    let study = Study::new(&s).unwrap();
    let model = study.model(&input).unwrap();
    let f = s.file.frequency_hz;
    let a = squeal_loop::analyse(&model, f.min, f.max, &s.analysis).unwrap();
    let mut poles: Vec<_> = a.unstable.iter().map(|u| u.pole.unwrap()).collect();
    poles.sort_by(|a, b| b.growth_rate_per_s.total_cmp(&a.growth_rate_per_s));
    let (t0, t1) = (0.04, 0.1);
    let p = poles[0];
    assert!(
        (p.growth_rate_per_s - poles[1].growth_rate_per_s) * (t1 - t0) > 4.0
            && p.growth_rate_per_s * t0 > 8.0,
        "{poles:?}"
    );
    let params = SimulationParams {
        time_step_s: Some(5e-6),
        perturbation_m_s: 1e-9,
        ..linear(t1)
    };
    let td = TimeDomain::new(&s, params).unwrap();
    let sim = td.simulate(&model, &mut |_, _| {}).unwrap();
    let (t, x) = series(&sim, |s| s.contacts[0].wheel_velocity[1]);
    let (sigma, freq) = growth_and_frequency(&t, &x, t0, t1);
    assert_close("growth rate", sigma, p.growth_rate_per_s, 0.02);
    assert_close("frequency", freq, p.frequency_hz, 0.005);
}
