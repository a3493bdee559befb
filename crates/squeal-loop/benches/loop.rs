//! The squeal loop's costs: the bare 6x6 complex eigenvalue solve (faer and the fixed-size
//! path), one (case, frequency) evaluation, the frequency scan of one case over
//! 100 Hz – 5 kHz, and the 450-case Monte Carlo (`squeal sweep`), on the 18 m curve inner
//! wheel (fixtures/curve18m/inner.json) with its wheel truncated to 60 modes (the issue's
//! size) and with all of it.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use num_complex::Complex64 as C;
use squeal_loop::scenario::Scenario;
use squeal_loop::{MAX_N, Study, analyse, eigenvalues};
use std::hint::black_box;
use std::path::Path;

fn fixture(max_modes: Option<usize>) -> Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/curve18m");
    let text = std::fs::read_to_string(dir.join("inner.json")).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    if let Some(n) = max_modes {
        let wheel: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("wheel.json")).unwrap())
                .unwrap();
        let mut w = wheel.clone();
        let modes = w["modes"].as_array_mut().unwrap();
        modes.truncate(n);
        v["wheel"]["modal_model"] = w;
    }
    Scenario::from_json(&v.to_string(), &dir).unwrap()
}

fn bench(c: &mut Criterion) {
    let s60 = fixture(Some(60));
    let study = Study::new(&s60).unwrap();
    let (input, _) = s60.nominal().unwrap();
    let model = study.model(&input).unwrap();
    let w = 2.0 * std::f64::consts::PI * 1420.0;
    let g = model.open_loop(w).unwrap().unwrap().g;
    c.bench_function("eigenvalues 6x6, faer Mat::eigenvalues", |b| {
        b.iter(|| {
            faer::Mat::<C>::from_fn(6, 6, |i, j| g[i][j])
                .eigenvalues()
                .unwrap()
        })
    });
    c.bench_function("eigenvalues 6x6, fixed-size (eig_small)", |b| {
        b.iter(|| {
            let mut m = black_box(g);
            let mut out = [C::new(0.0, 0.0); MAX_N];
            eigenvalues(&mut m, 6, &mut out);
            out
        })
    });
    c.bench_function("G(w), 60 modes, continuous track", |b| {
        b.iter(|| model.open_loop(black_box(w)).unwrap())
    });
    c.bench_function("one (case, frequency): G(w) + eigenvalues, 60 modes", |b| {
        b.iter(|| {
            let mut m = model.open_loop(black_box(w)).unwrap().unwrap().g;
            let mut out = [C::new(0.0, 0.0); MAX_N];
            eigenvalues(&mut m, 6, &mut out);
            out
        })
    });
    let mut group = c.benchmark_group("case");
    group.sample_size(10);
    group.bench_function("one case, 100 Hz - 5 kHz, 60 modes", |b| {
        b.iter(|| {
            let m = study.model(&input).unwrap();
            analyse(&m, 100.0, 5000.0, &s60.analysis).unwrap()
        })
    });
    let full = fixture(None);
    let full_study = Study::new(&full).unwrap();
    let (full_input, _) = full.nominal().unwrap();
    group.bench_function("one case, 100 Hz - 5 kHz, all fixture modes", |b| {
        b.iter(|| {
            let m = full_study.model(&full_input).unwrap();
            analyse(&m, 100.0, 5000.0, &full.analysis).unwrap()
        })
    });
    group.bench_function("450-case sweep, 60 modes, 2 threads", |b| {
        b.iter(|| study.run(450, Some(2), &|| {}).unwrap())
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
