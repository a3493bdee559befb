//! The tabulated mobility against direct evaluation.

use track_mobility::*;

#[test]
fn table_interpolates_within_1e_minus_4() {
    let track = TrackConfig::default().build().unwrap();
    let p = TableParams::default();
    let table = RailMobilityTable::new(&track, 50.0, 5000.0, &p).unwrap();
    // Deterministic pseudo-random frequencies (golden-ratio sequence in log f), none on nodes.
    let mut u = 0.137;
    let mut worst: f64 = 0.0;
    for _ in 0..300 {
        u = (u + 0.618_033_988_749_895) % 1.0;
        let f = 50.0 * 100f64.powf(u);
        let w = 2.0 * std::f64::consts::PI * f;
        let a = table.eval(w).unwrap();
        let b = rail_mobility(&track, w, &p.mobility).unwrap();
        let num = a
            .iter()
            .flatten()
            .zip(b.iter().flatten())
            .map(|(x, y)| (x - y).norm())
            .fold(0.0, f64::max);
        let den = b.iter().flatten().map(|y| y.norm()).fold(0.0, f64::max);
        worst = worst.max(num / den);
    }
    // Documented bound (module docs): midpoint tolerance 3e-5, error anywhere < 1e-4.
    assert!(
        worst < 1e-4,
        "worst relative error {worst} with {} nodes",
        table.len()
    );
    // Outside the range: an error, not an extrapolation.
    assert!(table.eval(2.0 * std::f64::consts::PI * 6000.0).is_err());
    // Rigid track: zeros.
    let rigid = RailMobilityTable::new(&Track::Rigid, 50.0, 5000.0, &p).unwrap();
    assert!(
        rigid
            .eval(1000.0)
            .unwrap()
            .iter()
            .flatten()
            .all(|v| v.norm() == 0.0)
    );
}

#[test]
fn table_does_not_depend_on_the_thread_count() {
    // The refinement evaluates each pass in parallel and inserts in node order: the nodes
    // and values must be the same bits whatever the number of threads (no tolerance: any
    // dependence on completion order would show as a different table).
    let track = TrackConfig::default().build().unwrap();
    let build = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| RailMobilityTable::new(&track, 100.0, 5000.0, &TableParams::default()))
            .unwrap()
    };
    let serial = build(1);
    assert!(serial.len() > 100, "{} nodes", serial.len());
    assert_eq!(serial, build(3));
}

#[test]
fn every_entry_is_within_1e_minus_4_of_its_row_and_column_scale() {
    // Each entry's error against direct evaluation, relative to sqrt(|Y_ii| |Y_jj|): its own
    // magnitude on the diagonal, the scale its units and reciprocity give it off the diagonal
    // (|Y_ij| <= sqrt(Y_ii Y_jj) for the real parts of a passive mobility). The max-entry
    // measure let uz/uz (about 140 times smaller than rx/rx) err by 7e-4 near 550 Hz.
    let mut failures = vec![];
    for (name, cfg) in [
        ("default 60R2", r#"{ "model": "continuous" }"#),
        (
            "60E1",
            r#"{ "model": "continuous", "rail": { "section": "60E1" } }"#,
        ),
        (
            "60R2 by its numbers (one beam)",
            r#"{ "model": "continuous", "rail": { "torsion_constant_m4": 1.69e-6 } }"#,
        ),
    ] {
        let track = serde_json::from_str::<TrackConfig>(cfg)
            .unwrap()
            .build()
            .unwrap();
        let p = TableParams::default();
        let table = RailMobilityTable::new(&track, 50.0, 5000.0, &p).unwrap();
        let mut worst = [[0.0f64; 6]; 6];
        let mut u = 0.137;
        for _ in 0..300 {
            u = (u + 0.618_033_988_749_895) % 1.0;
            let w = 2.0 * std::f64::consts::PI * 50.0 * 100f64.powf(u);
            let a = table.eval(w).unwrap();
            let b = rail_mobility(&track, w, &p.mobility).unwrap();
            for i in 0..6 {
                for j in 0..6 {
                    let s = (b[i][i].norm() * b[j][j].norm()).sqrt();
                    worst[i][j] = worst[i][j].max((a[i][j] - b[i][j]).norm() / s);
                }
            }
        }
        let all: Vec<String> = worst
            .iter()
            .map(|r| {
                r.iter()
                    .map(|e| format!("{e:.1e}"))
                    .collect::<Vec<_>>()
                    .join(" ")
            })
            .collect();
        // Documented bound (module docs): midpoint tolerance 3e-5, error anywhere < 1e-4.
        if worst.iter().flatten().any(|e| *e >= 1e-4) {
            failures.push(format!(
                "{name} ({} nodes):\n{}",
                table.len(),
                all.join("\n")
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
