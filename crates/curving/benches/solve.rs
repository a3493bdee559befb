//! One curving solve: the tram-like bogie (solid axles) with the derived tram wheel on 60R2
//! on a 300 m curve to the left at 5 m/s (continuation from straight track, about 30
//! Newton iterations), and the straight-track solve alone (the starting point's cost); each
//! with the default normal contact (Kik-Piotrowski) and with Hertz (`-hertz`).
#![allow(missing_docs)]

#[path = "../tests/common/mod.rs"]
mod common;

use common::{tram_bogie, tram_wheelset};
use criterion::{Criterion, criterion_group, criterion_main};
use curving::{Curve, CurvingParams, NormalContact, Operating, WheelsetKind, solve};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let ws = tram_wheelset();
    let bogie = tram_bogie(WheelsetKind::SolidAxle);
    let op = Operating {
        speed_m_s: 5.0,
        friction_coefficient: 0.3,
        lateral_offset_m: [0.0; 2],
    };
    let mut group = c.benchmark_group("curving");
    group.sample_size(10);
    for (name, curve) in [
        ("straight", Curve::straight()),
        (
            "R300",
            Curve {
                radius_m: -300.0,
                cant_m: 0.0,
                cant_base_m: 1.5,
            },
        ),
    ] {
        for (suffix, normal_contact) in [
            ("", CurvingParams::default().normal_contact),
            ("-hertz", NormalContact::Hertz),
        ] {
            let params = CurvingParams {
                normal_contact,
                ..CurvingParams::default()
            };
            group.bench_function(format!("{name}{suffix}"), |b| {
                b.iter(|| solve(black_box(&ws), &bogie, &curve, &op, &params).unwrap())
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
