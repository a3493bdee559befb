//! The nonlinear contact laws: growth and saturation into a limit cycle, decay of a stable
//! case, the energy balance over limit-cycle periods, and convergence in the time step.

mod common;
use common::*;
use squeal_loop::Study;
use squeal_loop::scenario::Scenario;
use squeal_time::{Simulation, SimulationParams, TimeDomain};
use std::f64::consts::PI;

/// One lateral mode at 1420 Hz, ζ = 2e-3, on a tread contact in full lateral slip, with the
/// loop gain K_yy φ²/(2ζω) = `ratio` (the single-DOF case of docs/design.md).
fn single_mode(ratio: f64, track: serde_json::Value) -> Scenario {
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
    let phi = (ratio * 2.0 * 2e-3 * 2.0 * PI * 1420.0 / k).sqrt();
    load(&scenario(
        vec![mode(1420.0, 2e-3, [0.0, phi, 0.02, 0.0, 0.0, 0.0])],
        vec![c],
        [100.0, 5000.0],
        track,
    ))
}

fn run(s: &Scenario, params: SimulationParams) -> Simulation {
    let (input, _) = s.nominal().unwrap();
    let study = Study::new(s).unwrap();
    let model = study.model(&input).unwrap();
    TimeDomain::new(s, params)
        .unwrap()
        .simulate(&model, &mut |_, _| {})
        .unwrap()
}

fn rms(sim: &Simulation, t0: f64, t1: f64, f: impl Fn(&squeal_time::Sample) -> f64) -> f64 {
    let v: Vec<f64> = sim
        .samples
        .iter()
        .filter(|s| s.time_s >= t0 && s.time_s <= t1)
        .map(f)
        .collect();
    (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
}

#[test]
fn unstable_case_grows_and_saturates_into_a_limit_cycle() {
    let sim = run(
        &single_mode(2.0, rigid()),
        SimulationParams {
            duration_s: 0.8,
            ..Default::default()
        },
    );
    let lateral = |s: &squeal_time::Sample| s.contacts[0].wheel_velocity[1];
    let start = rms(&sim, 0.0, 0.01, lateral);
    let (a, b) = (rms(&sim, 0.6, 0.7, lateral), rms(&sim, 0.7, 0.8, lateral));
    // Grown by orders of magnitude from the 1e-4 m/s perturbation, then steady: two
    // consecutive 0.1 s windows (142 periods each) within 1 %.
    assert!(b > 300.0 * start, "{start} -> {b}");
    assert!((b / a - 1.0).abs() < 0.01, "{a} vs {b}");
    let tone = sim.dominant_tone(100.0, 5000.0).unwrap();
    assert!(tone.limit_cycle, "{tone:?}");
    assert!((tone.frequency_hz / 1420.0 - 1.0).abs() < 0.01, "{tone:?}");
    // The mechanism: the lateral creepage, −0.05 at rest, swings to the adhesion limit
    // (γ_y → 0) and back in every period of the limit cycle; it never reverses far
    // (the friction law's falling branch ends there).
    let creep: Vec<f64> = sim
        .samples
        .iter()
        .filter(|s| s.time_s > 0.7)
        .map(|s| s.contacts[0].creepage[1])
        .collect();
    let max = creep.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(
        max > -0.05 * 0.05 && max < 0.05 * 0.05,
        "max creepage {max}"
    );
}

#[test]
fn stable_case_decays() {
    let sim = run(
        &single_mode(0.7, rigid()),
        SimulationParams {
            duration_s: 0.3,
            ..Default::default()
        },
    );
    let lateral = |s: &squeal_time::Sample| s.contacts[0].wheel_velocity[1];
    let (a, b) = (rms(&sim, 0.0, 0.02, lateral), rms(&sim, 0.28, 0.3, lateral));
    // Closed-loop rate about ζω(0.7 − 1) = −5.4 1/s: e^{−1.5} ≈ 0.22 after 0.29 s.
    assert!(b < 0.3 * a && b > 0.15 * a, "{a} -> {b}");
}

/// The energy balance over `periods` periods of the dominant tone at the end.
fn balance(sim: &Simulation, periods: f64) -> squeal_time::EnergyBalance {
    let tone = sim.dominant_tone(100.0, 5000.0).unwrap();
    let end = sim.end_time_s();
    sim.energy_balance(end - periods / tone.frequency_hz, end)
}

#[test]
fn friction_power_balances_damping_and_rail_over_limit_cycle_periods() {
    // Error budget: the powers oscillate at 2f and are sampled 35 times per oscillation; the
    // trapezoidal sums and the scheme's own energy error are O((ωh)²/12) ≈ 1e-3 of the
    // oscillating part; 1 % leaves a factor 10. The stored energies return to within the
    // same error over whole periods.
    let rigid_sim = run(
        &single_mode(2.0, rigid()),
        SimulationParams {
            duration_s: 0.8,
            ..Default::default()
        },
    );
    let e = balance(&rigid_sim, 20.0);
    assert!(e.relative_residual().abs() < 0.01, "{e:?}");
    assert!((e.damping_j / e.friction_j - 1.0).abs() < 0.01, "{e:?}");
    assert!(e.rail_j.abs() < f64::MIN_POSITIVE, "rigid rail: {e:?}");
    let elastic = run(
        &single_mode(4.0, serde_json::json!({ "model": "continuous" })),
        SimulationParams {
            duration_s: 0.5,
            ..Default::default()
        },
    );
    let e = balance(&elastic, 20.0);
    assert!(e.relative_residual().abs() < 0.01, "{e:?}");
    assert!(
        ((e.damping_j + e.rail_j) / e.friction_j - 1.0).abs() < 0.01,
        "{e:?}"
    );
    // The rail takes a real share, so its term is tested.
    assert!(e.rail_j > 0.05 * e.friction_j, "{e:?}");
}

#[test]
fn converges_at_second_order_in_the_time_step() {
    // Three modes, two contacts, nonlinear laws, while the vibration grows (a smooth
    // trajectory): point-0 velocity at common times for h, h/2, h/4. For a second-order
    // scheme the successive differences fall by 4 (observed order log₂ of their ratio).
    let wheel = vec![
        mode(1270.0, 1.5e-3, [0.006, 0.075, 0.024, 0.27, 0.03, 0.09]),
        mode(1420.0, 4e-3, [0.0, 0.045, 0.015, 0.15, 0.0, 0.0]),
        mode(2480.0, 3e-3, [0.0, 0.015, 0.045, 0.06, 0.0, 0.0]),
    ];
    let contacts = vec![tread(21.0), flange_back(3.0)];
    let s = load(&scenario(wheel, contacts, [100.0, 5000.0], rigid()));
    let h0 = 4e-5;
    let sims: Vec<Simulation> = [1usize, 2, 4]
        .iter()
        .map(|&d| {
            run(
                &s,
                SimulationParams {
                    duration_s: 0.1,
                    time_step_s: Some(h0 / d as f64),
                    record_every: d,
                    perturbation_m_s: 1e-2,
                    ..Default::default()
                },
            )
        })
        .collect();
    let diff = |a: &Simulation, b: &Simulation| -> f64 {
        a.samples
            .iter()
            .zip(&b.samples)
            .map(|(x, y)| {
                assert!((x.time_s - y.time_s).abs() < 1e-12);
                (0..6)
                    .map(|d| (x.point0_velocity[d] - y.point0_velocity[d]).abs())
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max)
    };
    let (e1, e2) = (diff(&sims[0], &sims[1]), diff(&sims[1], &sims[2]));
    let order = (e1 / e2).log2();
    assert!(
        (order - 2.0).abs() < 0.3,
        "differences {e1:e}, {e2:e}: order {order}"
    );
    // The finest solution's error (Richardson: e2/3) after 130 periods is mostly phase
    // drift, ω t (ωh_c)²/12 with h_c = 1e-5 s: a few per cent of the amplitude.
    let peak = sims[2]
        .samples
        .iter()
        .map(|x| x.point0_velocity[1].abs())
        .fold(0.0, f64::max);
    assert!(e2 / 3.0 < 0.05 * peak, "{e2} vs {peak}");
}

#[test]
fn default_tolerance_history_is_the_converged_discrete_solution() {
    // A strongly unstable single mode (loop gain 20, growth ≈ 340 1/s) that saturates into
    // stick–slip within 0.05 s, so that the Newton matrix is refreshed from the actual law.
    // The same scheme solved to 1e-12 is its discrete solution, whatever Jacobian the Newton
    // iterations use; at the default tolerance (1e-6 of N₀ per step) the force history stays
    // within 1e-4 N₀ of it over the 5000 steps.
    let s = single_mode(20.0, rigid());
    let params = |tolerance| SimulationParams {
        duration_s: 0.05,
        tolerance,
        max_iterations: 1000,
        ..Default::default()
    };
    let loose = run(&s, params(1e-6));
    let tight = run(&s, params(1e-12));
    assert!(loose.solver.jacobian_updates > 0, "{:?}", loose.solver);
    // The limit cycle is predicted periodically (stepper/predictor.rs) for part of it.
    assert!(loose.solver.periodic_starts > 0, "{:?}", loose.solver);
    let n0 = loose.contacts[0].normal_force_n;
    let mut worst: f64 = 0.0;
    for (a, b) in loose.samples.iter().zip(&tight.samples) {
        let (ca, cb) = (&a.contacts[0], &b.contacts[0]);
        worst = worst.max((ca.normal_n - cb.normal_n).abs());
        for i in 0..2 {
            worst = worst.max((ca.tangential[i] - cb.tangential[i]).abs());
        }
    }
    // Measured: 5.3e-5 N₀ with the periodic predictions of issue 20's sixth pass (2 749 of
    // the 5 000 steps started from one), 7.1e-5 N₀ with the quadratic one alone (the solve
    // of 220522c); 2.3e-6 N₀ with the solve before the Broyden update and the contraction
    // stopping test of issue 20; 2.7e-5 N₀ with the former finite-difference Jacobian and
    // linear predictor, and with the exact Jacobian and the linear predictor.
    assert!(worst <= 1e-4 * n0, "{} N0, {:?}", worst / n0, loose.solver);
}
