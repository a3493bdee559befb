//! The single-DOF check of docs/design.md: one lateral wheel mode, rigid rail, one contact at
//! θ = 0, pure lateral creepage in full slip. Then G(ω_n) = K_yy φ²/(2ζω_n) is real, and the
//! wheel squeals at ω_n exactly when it exceeds one.

mod common;
use common::*;
use serde_json::json;
use squeal_loop::{Study, analyse};

/// K_yy of the contact, from the contact crate (the analytic formula's input).
fn k_yy(s: &squeal_loop::scenario::Scenario) -> f64 {
    let (input, _) = s.nominal().unwrap();
    let study = Study::new(s).unwrap();
    let model = study.model(&input).unwrap();
    model.active()[0].linearisation.k[1][1]
}

#[test]
fn squeals_at_the_natural_frequency_exactly_above_the_threshold() {
    for (f_n, zeta) in [
        (530.0, 1e-3),
        (1420.0, 2e-3),
        (2480.0, 5e-4),
        (3600.0, 1e-4),
    ] {
        let c = contact("tread", [0.0; 3], 0.0, 20.0, [0.0, -0.05, 0.0], 0.05);
        let probe = load(&scenario(
            vec![mode(f_n, zeta, [0.0, 1.0, 0.0, 0.0, 0.0, 0.0])],
            vec![c.clone()],
            [100.0, 5000.0],
            json!({}),
        ));
        let k = k_yy(&probe);
        assert!(
            k > 0.0,
            "falling friction gives a positive lateral slope, got {k}"
        );
        let w_n = 2.0 * std::f64::consts::PI * f_n;
        for ratio in [1.1, 0.9] {
            // φ² chosen so that K_yy φ²/(2ζω_n) = ratio.
            let phi = (ratio * 2.0 * zeta * w_n / k).sqrt();
            let s = load(&scenario(
                vec![mode(f_n, zeta, [0.0, phi, 0.0, 0.0, 0.0, 0.0])],
                vec![c.clone()],
                [100.0, 5000.0],
                json!({}),
            ));
            let (input, _) = s.nominal().unwrap();
            let study = Study::new(&s).unwrap();
            let model = study.model(&input).unwrap();
            let a = analyse(&model, 100.0, 5000.0, &s.analysis).unwrap();
            let poles = squeal_loop::closed_loop_poles(&model).unwrap();
            if ratio > 1.0 {
                assert_eq!(a.unstable.len(), 1, "f_n {f_n}: {:?}", a.unstable);
                let u = a.unstable[0];
                assert!(
                    (u.frequency_hz - f_n).abs() < 0.1,
                    "f_n {f_n}: squeal at {}",
                    u.frequency_hz
                );
                assert!(
                    (u.re_lambda - ratio).abs() < 1e-3 * ratio,
                    "Re λ {} vs {ratio}",
                    u.re_lambda
                );
                assert_eq!(u.sense, 1);
                assert_eq!(u.mode.unwrap().index, 0);
                // The closed loop agrees: one unstable pole at ω_n with growth rate
                // σ = ζ ω_n (ratio − 1) (the contact's negative damping K φ² minus 2ζω_n, halved).
                let unstable: Vec<_> = poles.iter().filter(|p| p.growth_rate_per_s > 0.0).collect();
                assert_eq!(unstable.len(), 1);
                let sigma = zeta * w_n * (ratio - 1.0);
                assert!(
                    (unstable[0].growth_rate_per_s / sigma - 1.0).abs() < 1e-6,
                    "{} vs {sigma}",
                    unstable[0].growth_rate_per_s
                );
            } else {
                assert!(
                    a.unstable.is_empty(),
                    "f_n {f_n} at 0.9 x threshold: {:?}",
                    a.unstable
                );
                assert!(poles.iter().all(|p| p.growth_rate_per_s < 0.0));
            }
        }
    }
}
