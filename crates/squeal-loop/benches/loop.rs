//! The squeal loop's costs: the bare 6x6 complex eigenvalue solve (faer and the fixed-size
//! path), one (case, frequency) evaluation, the frequency scan of one case over
//! 100 Hz – 5 kHz, and the 450-case Monte Carlo (`squeal sweep`), on two scenarios:
//!
//! * `rigid60`: `fixtures/rigid60/scenario.json`, the 18 m curve inner-wheel contacts with the
//!   wheel cut to its 60 lowest modes on a rigid rail (issue 15's scenario, and the one the
//!   NumPy peer in `benches/peer` computes);
//! * `continuous`: the 18 m curve inner wheel (`fixtures/curve18m/inner.json`, continuous
//!   track) with its wheel truncated to 60 modes (rigid transfer) and whole (473 modes, FE
//!   field shapes).
//!
//! The lanes solver (`eig_lanes`, [`LANES`] matrices at once: the scan's coarse grid) is
//! timed on the same 200 matrices as the one-at-a-time solver and faer; the wheel's modal
//! sum alone (60 modes, two contacts: its share of G(ω)); the closed-loop pole Newton on its
//! own over the nominal rigid60 case's crossings.
//!
//! The eigensolver before issue 15 is measured by running this bench at commit fa95b3e
//! (`docs/performance.md`), not kept here.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use num_complex::Complex64 as C;
use squeal_loop::scenario::Scenario;
use squeal_loop::{
    LANES, MAX_N, SmallMat, Study, analyse, eigenvalues, eigenvalues_lanes, pole_of_crossing,
};
use std::hint::black_box;
use std::path::Path;

fn root() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn continuous(max_modes: Option<usize>) -> Scenario {
    let dir = root().join("fixtures/curve18m");
    let text = std::fs::read_to_string(dir.join("inner.json")).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    if let Some(n) = max_modes {
        let wheel: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("wheel.json")).unwrap())
                .unwrap();
        // The first n modes as a version 1 model (rigid transfer): the section field
        // refers to every mode of the whole model.
        let mut w = wheel.clone();
        w["modes"].as_array_mut().unwrap().truncate(n);
        w.as_object_mut().unwrap().remove("section_field");
        w["schema"] = "squeal-wheel-modal/1".into();
        v["wheel"]["modal_model"] = w;
    }
    Scenario::from_json(&v.to_string(), &dir).unwrap()
}

fn rigid60() -> Scenario {
    let dir = root().join("fixtures/rigid60");
    let text = std::fs::read_to_string(dir.join("scenario.json")).unwrap();
    Scenario::from_json(&text, &dir).unwrap()
}

fn eig(g: &SmallMat) -> [C; MAX_N] {
    let mut m = *g;
    let mut out = [C::new(0.0, 0.0); MAX_N];
    assert!(eigenvalues(&mut m, 6, &mut out));
    out
}

fn bench(c: &mut Criterion) {
    let r60 = rigid60();
    let r60_study = Study::new(&r60).unwrap();
    let (r60_input, _) = r60.nominal().unwrap();
    let r60_model = r60_study.model(&r60_input).unwrap();
    let w = 2.0 * std::f64::consts::PI * 1420.0;
    let g = r60_model.open_loop(w).unwrap().unwrap().g;
    c.bench_function(
        "eigenvalues 6x6 (G at 1420 Hz), faer Mat::eigenvalues",
        |b| {
            b.iter(|| {
                faer::Mat::<C>::from_fn(6, 6, |i, j| black_box(g)[i][j])
                    .eigenvalues()
                    .unwrap()
            })
        },
    );
    c.bench_function(
        "eigenvalues 6x6 (G at 1420 Hz), fixed-size (eig_small)",
        |b| b.iter(|| eig(&black_box(g))),
    );
    // The loop matrices of a whole scan: 200 frequencies log-spaced over 100 Hz – 5 kHz.
    let gs: Vec<SmallMat> = (0..200)
        .map(|i| {
            let f = 100.0 * 50f64.powf(i as f64 / 199.0);
            let w = 2.0 * std::f64::consts::PI * f;
            r60_model.open_loop(w).unwrap().unwrap().g
        })
        .collect();
    c.bench_function("eigenvalues 6x6, 200 G(w) over 100 Hz - 5 kHz, faer", |b| {
        b.iter(|| {
            for g in &gs {
                black_box(
                    faer::Mat::<C>::from_fn(6, 6, |i, j| g[i][j])
                        .eigenvalues()
                        .unwrap(),
                );
            }
        })
    });
    c.bench_function(
        "eigenvalues 6x6, 200 G(w) over 100 Hz - 5 kHz, fixed-size (eig_small)",
        |b| {
            b.iter(|| {
                for g in &gs {
                    black_box(eig(g));
                }
            })
        },
    );
    c.bench_function(
        &format!("eigenvalues 6x6, 200 G(w) over 100 Hz - 5 kHz, {LANES} at a time (eig_lanes)"),
        |b| {
            b.iter(|| {
                for group in gs.chunks(LANES) {
                    let mut out = [[C::new(0.0, 0.0); MAX_N]; LANES];
                    let mut ok = [false; LANES];
                    eigenvalues_lanes(black_box(group), 6, &mut out, &mut ok);
                    assert!(ok[..group.len()].iter().all(|&k| k));
                    black_box(out);
                }
            })
        },
    );
    c.bench_function("wheel modal sum, rigid60 (60 modes, two contacts)", |b| {
        let mut y = [[C::new(0.0, 0.0); 8]; 8];
        b.iter(|| {
            r60_model.wheel().mobility(black_box(w), &mut y).unwrap();
            black_box(&y);
        })
    });
    c.bench_function("G(w), rigid60 (60 modes, rigid rail)", |b| {
        b.iter(|| r60_model.open_loop(black_box(w)).unwrap())
    });
    // G alone, formed in place as the scan forms it (issue 15's fourth pass): against the
    // line above, the cost of B, E and their copies.
    c.bench_function("G(w) in place (open_loop_g), rigid60", |b| {
        let mut g = [[C::new(0.0, 0.0); MAX_N]; MAX_N];
        b.iter(|| {
            r60_model.open_loop_g(black_box(w), &mut g).unwrap();
            black_box(&g);
        })
    });
    c.bench_function("one (case, frequency): G(w) + eigenvalues, rigid60", |b| {
        b.iter(|| eig(&r60_model.open_loop(black_box(w)).unwrap().unwrap().g))
    });
    // The Newton poles alone (issue 15's last target: λ' from the eigenvectors instead of
    // two more eigensolves per iteration), over the nominal case's crossings.
    let crossings = analyse(&r60_model, 100.0, 5000.0, &r60.analysis)
        .unwrap()
        .unstable;
    c.bench_function(
        "closed-loop poles of the nominal case's crossings, rigid60",
        |b| {
            b.iter(|| {
                for u in &crossings {
                    black_box(pole_of_crossing(&r60_model, u.frequency_hz, u.re_lambda).unwrap());
                }
            })
        },
    );
    let s60 = continuous(Some(60));
    let study = Study::new(&s60).unwrap();
    let (input, _) = s60.nominal().unwrap();
    let model = study.model(&input).unwrap();
    c.bench_function("G(w), 60 modes, continuous track", |b| {
        b.iter(|| model.open_loop(black_box(w)).unwrap())
    });
    c.bench_function("one (case, frequency): G(w) + eigenvalues, 60 modes", |b| {
        b.iter(|| eig(&model.open_loop(black_box(w)).unwrap().unwrap().g))
    });
    let mut group = c.benchmark_group("case");
    group.sample_size(10);
    group.bench_function("one case, 100 Hz - 5 kHz, rigid60", |b| {
        b.iter(|| {
            let m = r60_study.model(&r60_input).unwrap();
            analyse(&m, 100.0, 5000.0, &r60.analysis).unwrap()
        })
    });
    group.bench_function("one case, 100 Hz - 5 kHz, 60 modes", |b| {
        b.iter(|| {
            let m = study.model(&input).unwrap();
            analyse(&m, 100.0, 5000.0, &s60.analysis).unwrap()
        })
    });
    let full = continuous(None);
    let full_study = Study::new(&full).unwrap();
    let (full_input, _) = full.nominal().unwrap();
    group.bench_function("one case, 100 Hz - 5 kHz, all fixture modes", |b| {
        b.iter(|| {
            let m = full_study.model(&full_input).unwrap();
            analyse(&m, 100.0, 5000.0, &full.analysis).unwrap()
        })
    });
    group.bench_function("450-case sweep, rigid60, 2 threads", |b| {
        b.iter(|| r60_study.run(450, Some(2), &|| {}).unwrap())
    });
    group.bench_function("450-case sweep, 60 modes, 2 threads", |b| {
        b.iter(|| study.run(450, Some(2), &|| {}).unwrap())
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
