//! One FASTSIM call (40x40) and one full linearisation (Hertz + K + H) on the paper's tread
//! contact (Table 1 mid-range values); and the time domain's choice for its Newton matrix:
//! the force alone, the force with its exact Jacobian, and the force with four perturbed
//! forces (what forward differences in ξ, η, φ and N cost).
#![allow(missing_docs)]

#[path = "../tests/common/mod.rs"]
mod common;

use common::{TREAD_LOAD_N, force_and_four_differences, tread};
use contact_fastsim::*;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let (law, creep) = tread();
    let n = TREAD_LOAD_N;
    let hz = law.hertz(n).unwrap();
    let patch = Patch {
        a_m: hz.semi_axis_a_m,
        b_m: hz.semi_axis_b_m,
        shear_modulus_pa: ElasticMaterial::STEEL.shear_modulus(),
        coefficients: law.coefficients(),
        normal_force_n: n,
        mu: 0.25,
    };
    for variant in [FastsimVariant::Kalker, FastsimVariant::Blended] {
        let p = FastsimParams {
            variant,
            ..FastsimParams::default()
        };
        c.bench_function(&format!("fastsim 40x40 {variant:?}"), |b| {
            b.iter(|| fastsim(black_box(&patch), black_box(&creep), &p))
        });
    }
    c.bench_function("evaluate (force), 40x40 blended", |b| {
        b.iter(|| law.evaluate(black_box(&creep), black_box(n)).unwrap())
    });
    c.bench_function("evaluate_with_jacobian (force + 3x4), 40x40 blended", |b| {
        b.iter(|| {
            law.evaluate_with_jacobian(black_box(&creep), black_box(n))
                .unwrap()
        })
    });
    c.bench_function("force + 4 perturbed forces, 40x40 blended", |b| {
        b.iter(|| force_and_four_differences(&law, black_box(&creep), black_box(n)).unwrap())
    });
    c.bench_function("linearise (Hertz + K + H), 40x40 blended", |b| {
        b.iter(|| {
            law.linearise(black_box(&creep), black_box(n), 2.75)
                .unwrap()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
