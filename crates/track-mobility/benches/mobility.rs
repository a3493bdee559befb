//! Cost of the 6x6 rail mobility at one frequency: direct evaluation and via the table;
//! cost of building the table, of the rail's rational fit (the time domain's start-up) and
//! of a built-in section (table look-up, and the computation from the outline that the
//! table replaces).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use track_mobility::compute_builtin;
use track_mobility::*;

fn bench(c: &mut Criterion) {
    c.bench_function("RailSection::builtin 60R2 (generated table)", |b| {
        b.iter(|| RailSection::builtin(black_box("60R2")).unwrap())
    });
    c.bench_function("compute_builtin 60R2 (from the outline)", |b| {
        b.iter(|| compute_builtin(black_box("60R2")).unwrap())
    });
    let track = TrackConfig::default().build().unwrap();
    let w = 2.0 * std::f64::consts::PI * 1550.0;
    let two = MobilityParams::default();
    let one = MobilityParams {
        lateral_model: LateralModel::OneBeam,
        ..Default::default()
    };
    c.bench_function("rail_mobility direct, two-beam web model", |b| {
        b.iter(|| rail_mobility(black_box(&track), black_box(w), &two).unwrap())
    });
    c.bench_function("rail_mobility direct, one-beam lateral", |b| {
        b.iter(|| rail_mobility(black_box(&track), black_box(w), &one).unwrap())
    });
    c.bench_function("RailFit::for_track 100-5000 Hz", |b| {
        b.iter(|| {
            RailFit::for_track(black_box(&track), 100.0, 5000.0, &RailFitParams::default()).unwrap()
        })
    });
    let table = RailMobilityTable::new(&track, 100.0, 5000.0, &TableParams::default()).unwrap();
    c.bench_function("RailMobilityTable::eval", |b| {
        b.iter(|| table.eval(black_box(w)).unwrap())
    });
    c.bench_function("RailMobilityTable::new 100-5000 Hz", |b| {
        b.iter(|| {
            RailMobilityTable::new(black_box(&track), 100.0, 5000.0, &TableParams::default())
                .unwrap()
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
