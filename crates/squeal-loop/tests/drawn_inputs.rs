//! Model unknowns as distributions: a drawn track (each case its own rail table) and drawn
//! wheel damping factors, deterministic across thread counts and case counts; the case's
//! table within its stated error; fixed values unchanged; errors naming the path and range.

mod common;
use common::*;
use num_complex::Complex64 as C;
use serde_json::{Value, json};
use squeal_loop::scenario::Scenario;
use squeal_loop::{CaseRecord, Study, drawn_track_table};
use std::path::Path;
use track_mobility::{RailMobilityTable, TrackConfig, rail_mobility};

/// [`uncertain`] with μs drawn, a continuous track with drawn pad and rail keys and
/// a drawn damping factor on the 2480 Hz mode.
fn drawn() -> Value {
    let mut s = uncertain();
    s["contacts"][0]["friction"]["mu_static"] = json!({ "U": [0.25, 0.4] });
    s["track"] = json!({ "model": "continuous",
        "rail": { "loss_factor": { "U": [0.01, 0.03] } },
        "pad": { "vertical_stiffness_n_per_m": { "LN": [19.67, 0.4] }, "loss_factor": { "U": [0.15, 0.35] } } });
    s["wheel"]["damping_multipliers"] = json!([{ "mode_hz": 2480, "factor": { "U": [0.5, 5] } }]);
    s
}

/// A case's draws and its (frequency, Re λ) of every possible squeal frequency.
type CaseResult = (Vec<(String, f64)>, Vec<(f64, f64)>);

fn results(records: &[CaseRecord]) -> Vec<CaseResult> {
    records
        .iter()
        .map(|r| {
            let a = r.outcome.as_ref().unwrap();
            let u = a.unstable.iter().map(|u| (u.frequency_hz, u.re_lambda));
            (r.drawn.clone(), u.collect())
        })
        .collect()
}

#[test]
fn drawn_track_and_damping_do_not_depend_on_threads_or_on_how_many_cases_run() {
    let s = load(&drawn());
    assert!(s.track_is_drawn() && s.damping_is_drawn());
    let study = Study::new(&s).unwrap();
    let one = results(&study.run(6, Some(1), &|| {}).unwrap());
    let two = results(&study.run(6, Some(2), &|| {}).unwrap());
    assert_eq!(one, two);
    let few = results(&study.run(3, Some(2), &|| {}).unwrap());
    assert_eq!(few[..], one[..3]);
    // Every drawn key is recorded, after the contacts, and differs between cases.
    let paths: Vec<&str> = one[0].0.iter().map(|d| d.0.as_str()).collect();
    let tail = [
        "track.rail.loss_factor",
        "track.pad.vertical_stiffness_n_per_m",
        "track.pad.loss_factor",
        "wheel.damping_multipliers[0].factor",
    ];
    assert_eq!(paths[paths.len() - 4..], tail);
    assert!(paths.contains(&"contacts[0].friction.mu_static"));
    assert_ne!(one[0].0, one[1].0);
}

#[test]
fn the_contact_draws_do_not_change_when_track_and_damping_are_drawn() {
    // The new keys draw after the contacts: the contact draws of a case are those of the
    // same scenario with the track and the damping fixed.
    let mut fixed = drawn();
    fixed["track"] = json!({ "model": "continuous" });
    fixed["wheel"]["damping_multipliers"] = json!([{ "mode_hz": 2480, "factor": 2 }]);
    let (a, b) = (load(&drawn()), load(&fixed));
    for i in 0..4 {
        let da = a.case(i).unwrap().1;
        let db = b.case(i).unwrap().1;
        assert_eq!(da[..db.len()], db[..]);
        assert_eq!(da.len(), db.len() + 4);
    }
}

#[test]
// A mode that is not edited keeps its damping ratio bit for bit.
#[allow(clippy::float_cmp)]
fn a_drawn_damping_factor_scales_the_chosen_mode_in_that_case_only() {
    let s = load(&drawn());
    for i in 0..3 {
        let (input, drawn) = s.case(i).unwrap();
        let factor = drawn.last().unwrap().1;
        let wheel = input.wheel.as_ref().unwrap();
        let ratio = wheel.modes()[2].damping_ratio / s.wheel.modes()[2].damping_ratio;
        assert!((ratio - factor).abs() < 1e-12 * factor, "{ratio} {factor}");
        assert_eq!(
            wheel.modes()[1].damping_ratio,
            s.wheel.modes()[1].damping_ratio
        );
    }
}

#[test]
fn a_drawn_track_has_no_rational_fit_so_its_crossings_have_no_poles() {
    // The shared fit is the nominal track's; using it for a case's own track would give that
    // case's crossings the poles of another rail. The same cases on the fixed track do have
    // them (each crossing that Newton reaches).
    let mut fixed = drawn();
    fixed["track"] = json!({ "model": "continuous" });
    let poles = |v: &Value| {
        let s = load(v);
        let study = Study::new(&s).unwrap();
        let records = study.run(6, Some(2), &|| {}).unwrap();
        let (mut with, mut all) = (0, 0);
        for r in &records {
            for u in &r.outcome.as_ref().unwrap().unstable {
                all += 1;
                with += usize::from(u.pole.is_some());
            }
        }
        (study.rail_fit().is_some(), with, all)
    };
    let (fit, with, all) = poles(&drawn());
    assert!(!fit && all > 0 && with == 0, "{fit} {with} of {all}");
    let (fit, with, all) = poles(&fixed);
    assert!(fit && all > 0 && with > 0, "{fit} {with} of {all}");
}

/// Largest error of `table` against the direct evaluation at 1000 frequencies in its range,
/// each entry relative to its row and column scale (the table's own norm).
fn worst_error(track: &TrackConfig, table: &RailMobilityTable, f: [f64; 2]) -> f64 {
    let t = track.build().unwrap();
    let p = drawn_track_table();
    let mut u: f64 = 0.137;
    let mut worst: f64 = 0.0;
    for _ in 0..1000 {
        u = (u + 0.618_033_988_749_895) % 1.0;
        let w = 2.0 * std::f64::consts::PI * f[0] * (f[1] / f[0]).powf(u);
        let (a, b) = (
            table.eval(w).unwrap(),
            rail_mobility(&t, w, &p.mobility).unwrap(),
        );
        for i in 0..6 {
            for j in 0..6 {
                let s = (b[i][i].norm() * b[j][j].norm()).sqrt();
                let d: C = a[i][j] - b[i][j];
                worst = worst.max(d.norm() / s);
            }
        }
    }
    worst
}

#[test]
fn a_cases_rail_table_is_its_drawn_track_within_1e_minus_3() {
    // Documented at `drawn_track_table`: midpoint tolerance 1e-3, measured 7.4e-4 on the
    // default track. Two drawn tracks of the scenario, and the nominal one.
    let s = load(&drawn());
    let f = [0.95 * 100.0, 1.05 * 5000.0];
    for i in [0, 1] {
        let (input, drawn) = s.case(i).unwrap();
        let draw = |k: &str| drawn.iter().find(|d| d.0 == k).unwrap().1;
        let track: TrackConfig = serde_json::from_value(json!({ "model": "continuous",
            "rail": { "loss_factor": draw("track.rail.loss_factor") },
            "pad": { "vertical_stiffness_n_per_m": draw("track.pad.vertical_stiffness_n_per_m"),
                     "loss_factor": draw("track.pad.loss_factor") } }))
        .unwrap();
        let e = worst_error(&track, input.rail.as_ref().unwrap(), f);
        assert!(e < 1e-3, "case {i}: {e}");
    }
}

#[test]
fn a_fixed_track_and_fixed_factors_draw_nothing_new_and_share_the_table() {
    let mut fixed = drawn();
    fixed["track"] = json!({ "model": "continuous", "pad": { "loss_factor": 0.2 } });
    fixed["wheel"]["damping_multipliers"] = json!([{ "mode_hz": 2480, "factor": 2 }]);
    let s = load(&fixed);
    assert!(!s.track_is_drawn() && !s.damping_is_drawn());
    let (input, drawn) = s.case(0).unwrap();
    assert!(input.rail.is_none() && input.wheel.is_none());
    assert!(
        drawn
            .iter()
            .all(|d| !d.0.starts_with("track") && !d.0.starts_with("wheel"))
    );
    // The fixed factor is applied once, to the scenario's wheel.
    assert!((s.wheel.modes()[2].damping_ratio - 2e-3).abs() < 1e-15);
}

fn error_of(v: &Value) -> String {
    Scenario::from_json(&v.to_string(), Path::new("."))
        .unwrap_err()
        .to_string()
}

#[test]
fn drawn_keys_out_of_range_are_named_with_their_range() {
    let cases: Vec<(Value, &str)> = vec![
        (
            json!({ "model": "continuous", "pad": { "loss_factor": { "U": [-0.1, 0.3] } } }),
            "track.pad.loss_factor.U[0]: -0.1 is outside the allowed range [0, inf)",
        ),
        (
            json!({ "model": "continuous", "pad": { "vertical_stiffness_n_per_m": { "N": [1e8, 5e7] } } }),
            "track.pad.vertical_stiffness_n_per_m.N: draws reach",
        ),
        (
            json!({ "model": "embedded", "layer": { "vertical_stiffness_n_per_m2": { "U": [0, 1e8] } } }),
            "track.layer.vertical_stiffness_n_per_m2.U[0]: 0 is outside the allowed range (0, inf) N/m2",
        ),
        (
            json!({ "model": "continuous", "rail": { "poisson": { "U": [0.2, 0.6] } } }),
            "track.rail.poisson.U[1]: 0.6 is outside the allowed range (-1, 0.5)",
        ),
        (
            json!({ "model": "continuous", "rail": { "young_pa": -2.1e11 } }),
            "track.rail.young_pa: -2.1e11 is outside the allowed range (0, inf) Pa",
        ),
    ];
    for (track, want) in cases {
        let mut s = drawn();
        s["track"] = track;
        let e = error_of(&s);
        assert!(e.contains(want), "expected `{want}` in: {e}");
    }
    let mut s = drawn();
    s["wheel"]["damping_multipliers"][0]["factor"] = json!({ "U": [0, 2] });
    let e = error_of(&s);
    let want = "wheel.damping_multipliers[0].factor.U[0]: 0 is outside the allowed range (0, 1000]";
    assert!(e.contains(want), "expected `{want}` in: {e}");
    // A drawn factor whose mean has no mode near it is refused when the file is read.
    s["wheel"]["damping_multipliers"][0] = json!({ "mode_hz": 9000, "factor": { "U": [1, 2] } });
    assert!(error_of(&s).contains("wheel.damping_multipliers[0]"));
}
