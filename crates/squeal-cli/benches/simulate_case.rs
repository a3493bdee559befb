//! One case of `squeal simulate` with its files, without figures: case 0 of the built-in
//! 18 m curve (inner wheel, all 473 modes, two contacts, continuous track, 0.5 s, h = 10 µs),
//! simulated, reported and written into a result set, the sequential way (`run_case`, then
//! `write_case`: the Python package's) and with the work that does not need the end of the
//! history beside the stepping (`simulate_and_write_case`: the command's). Wall clock: the
//! second needs a second core.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use squeal_cli::scenario_source;
use squeal_cli::simulate::{self, Options};

fn bench(c: &mut Criterion) {
    let source = scenario_source::load(None, None, None).unwrap();
    let setup = simulate::setup(&source, &Options::default()).unwrap();
    let dir = std::env::temp_dir().join(format!("squeal-bench-case-{}", std::process::id()));
    let mut g = c.benchmark_group("squeal simulate case 0");
    g.sample_size(10);
    g.bench_function("run_case then write_case", |b| {
        b.iter(|| {
            let mut set = source.results(&dir, true).unwrap();
            let run = simulate::run_case(&source, &setup, Some(0), &mut |_, _| true).unwrap();
            simulate::write_case(&mut set, &setup.report_params, &run, false).unwrap();
            set.finish().unwrap();
        })
    });
    g.bench_function("simulate_and_write_case (beside the stepping)", |b| {
        b.iter(|| {
            let mut set = source.results(&dir, true).unwrap();
            simulate::simulate_and_write_case(
                &mut set,
                &source,
                &setup,
                Some(0),
                false,
                &mut |_, _| true,
            )
            .unwrap();
            set.finish().unwrap();
        })
    });
    g.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, bench);
criterion_main!(benches);
