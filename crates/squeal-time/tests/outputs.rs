//! The outputs: A weighting against the standard's table, the sound chain against a
//! time-domain evaluation, crossing growth, spectrogram, CSV writers and parameter checks.

mod common;
use common::*;
use squeal_loop::scenario::Scenario;
use squeal_loop::{Study, UnstableFrequency};
use squeal_time::*;
use std::f64::consts::PI;

#[test]
fn a_weighting_matches_iec_61672_table() {
    let table: serde_json::Value =
        serde_json::from_str(include_str!("data/a_weighting_iec61672.json")).unwrap();
    for v in table["values"].as_array().unwrap() {
        let n = v["n"].as_f64().unwrap();
        let f = 1000.0 * 10f64.powf(n / 10.0);
        let a = a_weighting_db(f);
        // The table is rounded to 0.1 dB: the formula must be within 0.05 dB (plus 1e-9).
        assert!(
            (a - v["a_db"].as_f64().unwrap()).abs() <= 0.05 + 1e-9,
            "{f} Hz: {a}"
        );
    }
}

/// One 1420 Hz mode with point-0 shape `shape` on one tread contact, rigid track.
fn single_mode(shape: [f64; 6]) -> Scenario {
    let c = contact("tread", [0.0; 3], 0.0, 20.0, [0.0, -0.05, 0.0], 0.05);
    load(&scenario(
        vec![mode(1420.0, 2e-3, shape)],
        vec![c],
        [100.0, 5000.0],
        rigid(),
    ))
}

/// The single-mode case of docs/design.md at twice the threshold, nonlinear, 0.8 s: a limit
/// cycle at 1420 Hz.
fn limit_cycle() -> (Scenario, Simulation) {
    let probe = single_mode([0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
    let (input, _) = probe.nominal().unwrap();
    let k = Study::new(&probe).unwrap().model(&input).unwrap().active()[0]
        .linearisation
        .k[1][1];
    let phi = (2.0 * 2.0 * 2e-3 * 2.0 * PI * 1420.0 / k).sqrt();
    let s = single_mode([0.0, phi, 0.02, 0.0, 0.0, 0.0]);
    let (input, _) = s.nominal().unwrap();
    let study = Study::new(&s).unwrap();
    let model = study.model(&input).unwrap();
    let sim = TimeDomain::new(
        &s,
        SimulationParams {
            duration_s: 0.8,
            ..Default::default()
        },
    )
    .unwrap()
    .simulate(&model, &mut |_, _| {})
    .unwrap();
    (s, sim)
}

#[test]
fn limit_cycle_outputs() {
    let (_, sim) = limit_cycle();
    // Sound: the spectral chain against the time domain. The mode (n = 0, axial family,
    // shape (0, φ, 0.02, ..) at point 0) radiates W = ρc [σ_ax S_ax ε φ² + σ_rad S_rad
    // 0.02²] ⟨q̇²⟩ at its tone; ⟨q̇²⟩ from the time series of the window. The harmonics
    // (3 %, from the stick–slip) see σ within 0.2 % of the fundamental's (ka > 8):
    // 0.5 % covers it and the Hann window's weighting of a steady signal.
    let p = RadiationParams::default();
    let snd = sim.sound(&p).unwrap();
    let q: &Vec<f64> = &sim.modal_window.velocity[0];
    let ms = q.iter().map(|v| v * v).sum::<f64>() / q.len() as f64;
    let tone = sim.dominant_tone(100.0, 5000.0).unwrap();
    let ka = 2.0 * PI * tone.frequency_hz * p.wheel_radius_m / p.speed_of_sound_m_s;
    let s_ax = 2.0 * PI * (p.wheel_radius_m.powi(2) - p.hub_radius_m.powi(2));
    let s_rad = 2.0 * PI * p.wheel_radius_m * p.tyre_width_m;
    let eps = axial_profile_factor(p.hub_radius_m / p.wheel_radius_m);
    let phi = sim.modes[0].shape[1];
    let w_ax = 1.2 * 343.0 * axial_radiation_efficiency(ka) * s_ax * eps * phi * phi * ms;
    let w_rad = 1.2 * 343.0 * radial_radiation_efficiency(ka) * s_rad * 0.02f64.powi(2) * ms;
    assert!(
        (snd.power_w / (w_ax + w_rad) - 1.0).abs() < 5e-3,
        "{} vs {}",
        snd.power_w,
        w_ax + w_rad
    );
    // Pressure: p² = ρc/(4π) (W_ax G_ax + W_rad G_rad) at 7.5 m over the ground.
    let (g_ax, g_rad) = p.path_factors();
    let p2 = 1.2 * 343.0 / (4.0 * PI) * (w_ax * g_ax + w_rad * g_rad);
    let spl = 10.0 * (p2 / 4e-10).log10();
    assert!((snd.spl_db - spl).abs() < 0.03, "{} vs {spl}", snd.spl_db);
    // dB(A): a tone at 1420 Hz is weighted by A(1420 Hz) ≈ +0.8 dB.
    assert!((snd.spl_dba - snd.spl_db - a_weighting_db(tone.frequency_hz)).abs() < 0.1);
    assert_eq!(snd.modes[0].index, 0);

    // Crossing growth: the predicted crossing grew by orders of magnitude; a made-up
    // crossing where the wheel has no mode did not.
    let crossings = [
        UnstableFrequency {
            frequency_hz: 1420.0,
            re_lambda: 2.0,
            sense: 1,
            mode: None,
            pole: None,
        },
        UnstableFrequency {
            frequency_hz: 3900.0,
            re_lambda: 2.0,
            sense: 1,
            mode: None,
            pole: None,
        },
    ];
    let g = sim.crossing_growth(&crossings, &GrowthParams::default());
    assert!(g[0].grew && g[0].growth_db > 40.0, "{g:?}");
    assert!(!g[1].grew, "{g:?}");
    // A crossing 5 % above the limit cycle's frequency (outside its ±3 % band) that names
    // the squealing mode grew through the mode measure, and only through it.
    let mode = squeal_loop::ModeParticipation {
        index: 0,
        frequency_hz: 1420.0,
        share: 1.0,
    };
    let shifted = [
        UnstableFrequency {
            frequency_hz: 1491.0,
            re_lambda: 2.0,
            sense: 1,
            mode: Some(mode),
            pole: None,
        },
        UnstableFrequency {
            frequency_hz: 1491.0,
            re_lambda: 2.0,
            sense: 1,
            mode: None,
            pole: None,
        },
    ];
    let g = sim.crossing_growth(&shifted, &GrowthParams::default());
    assert!(
        g[0].grew && g[0].mode_growth_db.unwrap() > 40.0 && g[0].relative_db < -30.0,
        "{g:?}"
    );
    assert!(!g[1].grew && g[1].mode_index.is_none(), "{g:?}");

    // Spectrogram: late segments peak at the tone.
    let sg = sim.spectrogram(&SpectrogramParams::default());
    let last = sg.axial_db.last().unwrap();
    let k = (0..last.len())
        .max_by(|&a, &b| last[a].total_cmp(&last[b]))
        .unwrap();
    let df = sg.frequency_hz[1] - sg.frequency_hz[0];
    assert!(
        (sg.frequency_hz[k] - tone.frequency_hz).abs() <= df,
        "{}",
        sg.frequency_hz[k]
    );

    // CSV: a header and one row per sample, same number of columns.
    let mut buf = Vec::new();
    sim.write_time_history_csv(&mut buf).unwrap();
    let text = String::from_utf8(buf).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header.len(), 1 + 11 + 11);
    assert_eq!(header[1], "tread.normal_n");
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), sim.samples.len());
    assert!(rows.iter().all(|r| r.split(',').count() == header.len()));
    let (a, r) = sim.spectra(0.7, 0.8);
    let mut buf = Vec::new();
    write_spectra_csv(&mut buf, &a, &r, 5000.0).unwrap();
    assert!(
        String::from_utf8(buf)
            .unwrap()
            .starts_with("frequency_hz,axial_ms_m2_s2")
    );
    let mut buf = Vec::new();
    sg.write_csv(&mut buf).unwrap();
    assert_eq!(
        String::from_utf8(buf).unwrap().lines().count(),
        1 + sg.time_s.len() * sg.frequency_hz.len()
    );
}

#[test]
fn parameters_out_of_range_name_the_field() {
    let c = contact("tread", [0.0; 3], 0.0, 20.0, [0.0, -0.05, 0.0], 0.05);
    let s = load(&scenario(
        vec![mode(1420.0, 2e-3, [0.0, 0.05, 0.0, 0.0, 0.0, 0.0])],
        vec![c],
        [100.0, 5000.0],
        rigid(),
    ));
    for (params, field) in [
        (
            SimulationParams {
                duration_s: -1.0,
                ..Default::default()
            },
            "duration_s",
        ),
        (
            SimulationParams {
                time_step_s: Some(0.0),
                ..Default::default()
            },
            "time_step_s",
        ),
        (
            SimulationParams {
                tolerance: f64::NAN,
                ..Default::default()
            },
            "tolerance",
        ),
        (
            SimulationParams {
                analysis_window_s: Some(2.0),
                ..Default::default()
            },
            "analysis_window_s",
        ),
    ] {
        let e = TimeDomain::new(&s, params).unwrap_err().to_string();
        assert!(e.starts_with(field), "{e}");
    }
    let sim = limit_cycle_short(&s);
    let e = sim
        .sound(&RadiationParams {
            hub_radius_m: 0.5,
            ..Default::default()
        })
        .unwrap_err()
        .to_string();
    assert!(e.contains("radiation.hub_radius_m"), "{e}");
}

fn limit_cycle_short(s: &Scenario) -> Simulation {
    let (input, _) = s.nominal().unwrap();
    let study = Study::new(s).unwrap();
    let model = study.model(&input).unwrap();
    TimeDomain::new(
        s,
        SimulationParams {
            duration_s: 0.01,
            ..Default::default()
        },
    )
    .unwrap()
    .simulate(&model, &mut |_, _| {})
    .unwrap()
}

#[test]
fn case_report_collects_the_outputs() {
    let (_, sim) = limit_cycle();
    let crossings = [UnstableFrequency {
        frequency_hz: 1420.0,
        re_lambda: 2.0,
        sense: 1,
        mode: None,
        pole: None,
    }];
    let r = sim.report(&crossings, &ReportParams::default()).unwrap();
    let tone = r.dominant_tone.unwrap();
    assert!(tone.limit_cycle && r.crossings[0].grew);
    assert!(r.energy_relative_residual.abs() < 0.01, "{:?}", r.energy);
    let snd = sim.sound(&RadiationParams::default()).unwrap();
    assert!((r.sound.spl_dba - snd.spl_dba).abs() < 1e-12);
    assert_eq!(r.sound.top_modes.len(), 1);
    // Serialisable for the command line's JSON (no NaN or infinity).
    let v = serde_json::to_value(&r).unwrap();
    assert!(v["dominant_tone"]["frequency_hz"].as_f64().is_some());
    let mut buf = Vec::new();
    snd.write_csv(&mut buf, 5000.0).unwrap();
    assert!(
        String::from_utf8(buf)
            .unwrap()
            .starts_with("frequency_hz,axial_power_w")
    );
}

/// `simulate_while` reports as `simulate` does (every 1024 steps and after the last), stops
/// at the first report its callback refuses, and otherwise gives `simulate`'s result.
#[test]
fn a_simulation_stops_when_its_progress_says_so() {
    let s = single_mode([0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
    let (input, _) = s.nominal().unwrap();
    let study = Study::new(&s).unwrap();
    let model = study.model(&input).unwrap();
    let td = TimeDomain::new(
        &s,
        SimulationParams {
            duration_s: 0.05,
            ..Default::default()
        },
    )
    .unwrap();
    let steps = td.steps();
    assert!(steps > 3 * 1024, "{steps}");
    let mut calls = Vec::new();
    let e = td
        .simulate_while(&model, &mut |done, total| {
            calls.push((done, total));
            done < 2048
        })
        .unwrap_err();
    assert_eq!(calls, vec![(1024, steps), (2048, steps)]);
    match e {
        TimeError::Stopped { time_s } => {
            assert!(
                (time_s - 2048.0 * td.time_step_s()).abs() <= 1e-12,
                "{time_s}"
            );
        }
        other => panic!("{other}"),
    }
    let mut calls = Vec::new();
    let full = td
        .simulate_while(&model, &mut |done, total| {
            calls.push((done, total));
            true
        })
        .unwrap();
    let expected: Vec<(usize, usize)> = (1..=steps / 1024)
        .map(|k| (1024 * k, steps))
        .chain([(steps, steps)])
        .collect();
    assert_eq!(calls, expected);
    assert!(full.samples == td.simulate(&model, &mut |_, _| {}).unwrap().samples);
}
