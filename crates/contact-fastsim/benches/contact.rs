//! One FASTSIM call (40x40) and one full linearisation (Hertz + K + H) on the paper's tread
//! contact (Table 1 mid-range values); and the time domain's choice for its Newton matrix:
//! the force alone, the force with its exact Jacobian, and the force with four perturbed
//! forces (what forward differences in ξ, η, φ and N cost).
#![allow(missing_docs)]

use contact_fastsim::*;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn tread() -> (ContactLaw<FallingFriction>, Creepage) {
    let material = ContactMaterial::same(&ElasticMaterial::STEEL).unwrap();
    let geometry = ContactGeometry::Radii(PrincipalRadii {
        wheel_rolling_m: 0.34,
        wheel_transverse_m: None,
        rail_transverse_m: Some(0.3),
        rail_rolling_m: None,
    });
    let friction = FallingFriction {
        mu_static: 0.3,
        lambda: 0.8,
        kappa: 0.05,
    };
    let law = ContactLaw::new(
        &geometry,
        material,
        21e3,
        friction,
        FastsimParams::default(),
    )
    .unwrap();
    (
        law,
        Creepage {
            x: 0.0048,
            y: -0.054,
            spin_per_m: 0.15,
        },
    )
}

fn bench(c: &mut Criterion) {
    let (law, creep) = tread();
    let hz = law.hertz(21e3).unwrap();
    let patch = Patch {
        a_m: hz.semi_axis_a_m,
        b_m: hz.semi_axis_b_m,
        shear_modulus_pa: ElasticMaterial::STEEL.shear_modulus(),
        coefficients: law.coefficients(),
        normal_force_n: 21e3,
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
    let n = 21e3;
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
        b.iter(|| {
            let mut f = law.evaluate(black_box(&creep), n).unwrap().force.y_n;
            for k in 0..3 {
                let mut g = creep.to_array();
                g[k] += 1e-7;
                f += law.evaluate(&Creepage::from_array(g), n).unwrap().force.y_n;
            }
            f + law.evaluate(&creep, n * (1.0 + 1e-7)).unwrap().force.y_n
        })
    });
    c.bench_function("linearise (Hertz + K + H), 40x40 blended", |b| {
        b.iter(|| {
            law.linearise(black_box(&creep), black_box(21e3), 2.75)
                .unwrap()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
