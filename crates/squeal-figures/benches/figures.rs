//! Wall-clock cost of the figures at realistic sizes, each written as SVG and as PNG to a
//! scratch folder: the paper's study overview (450 cases), a noise-like spectrogram (the
//! worst case for the SVG: no equal-colour runs to merge) and one second of a 100 kHz
//! signal (the worst case for the PNG: a full-height stroke per pixel column).
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use squeal_figures::{
    Axis, Format, Heatmap, Line, Panel, Series, SquealDot, SquealDots, TimeSeries, heatmap,
    squeal_dots_over_mobility, time_series,
};
use std::path::Path;

/// A figure written to a base path in the given formats.
type Write<'a> = Box<dyn Fn(&Path, &[Format]) + 'a>;

#[allow(clippy::print_stderr)]
fn figures(c: &mut Criterion) {
    let dir = std::env::temp_dir().join(format!("squeal-figures-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let base = dir.join("fig");
    // The paper's study: 450 cases, ~3 unstable frequencies each, mobility at 2000 frequencies.
    let f: Vec<f64> = (0..2000).map(|i| 100.0 + 2.45 * f64::from(i)).collect();
    let yn: Vec<f64> = f
        .iter()
        .map(|f| 1e-4 / (1.0 + ((f - 1420.0) / 14.2).powi(2)).sqrt())
        .collect();
    let yt: Vec<f64> = f
        .iter()
        .map(|f| 3e-4 / (1.0 + ((f - 2480.0) / 24.8).powi(2)).sqrt())
        .collect();
    let mobility = [
        Series {
            label: "normal",
            x: &f,
            y: &yn,
            line: Line::Dashed,
        },
        Series {
            label: "tangential",
            x: &f,
            y: &yt,
            line: Line::Solid,
        },
    ];
    let dots: Vec<SquealDot> = (0..450)
        .flat_map(|c| {
            [1330.0, 1550.0, 2550.0].map(|hz| SquealDot {
                case: c,
                frequency_hz: hz + (c % 37) as f64,
            })
        })
        .collect();
    let fig4 = SquealDots {
        title: "Fig. 4",
        cases: 450,
        dots: &dots,
        mobility: &mobility,
        ..Default::default()
    };
    // A spectrogram of 200 frames x 512 bins (noise-like levels: few equal-colour runs).
    let t: Vec<f64> = (0..200).map(|i| 0.01 * f64::from(i)).collect();
    let fb: Vec<f64> = (0..512).map(|j| 10.0 * f64::from(j)).collect();
    let level: Vec<f64> = (0..200 * 512)
        .map(|k| 60.0 + 30.0 * ((k as f64) * 0.7).sin())
        .collect();
    let spec = Heatmap {
        title: "Spectrogram",
        time_s: &t,
        frequency_hz: &fb,
        level_db: &level,
        ..Default::default()
    };
    // One second at 100 kHz.
    let ts: Vec<f64> = (0..100_000).map(|i| f64::from(i) * 1e-5).collect();
    let v: Vec<f64> = ts.iter().map(|t| (9738.0 * t).sin()).collect();
    let sig = [Series {
        label: "v",
        x: &ts,
        y: &v,
        line: Line::Solid,
    }];
    let panels = [Panel {
        y: Axis::linear("v (m/s)"),
        series: &sig,
    }];
    let signal = TimeSeries {
        title: "Signal",
        panels: &panels,
        ..Default::default()
    };
    let cases: [(&str, Write); 3] = [
        (
            "squeal_dots_over_mobility (1350 dots, 2 x 2000 points)",
            Box::new(|b, fm| {
                squeal_dots_over_mobility(b, fm, &fig4).unwrap();
            }),
        ),
        (
            "heatmap (200 x 512 cells)",
            Box::new(|b, fm| {
                heatmap(b, fm, &spec).unwrap();
            }),
        ),
        (
            "time_series (100 000 samples)",
            Box::new(|b, fm| {
                time_series(b, fm, &signal).unwrap();
            }),
        ),
    ];
    let mut group = c.benchmark_group("figures");
    group.sample_size(10);
    for (name, write) in &cases {
        for format in [Format::Svg, Format::Png] {
            group.bench_function(format!("{name}, {}", format.extension()), |b| {
                b.iter(|| write(&base, &[format]));
            });
            let size =
                std::fs::metadata(base.with_extension(format.extension())).map_or(0, |m| m.len());
            // The file size belongs beside the time in the operator's report.
            eprintln!("{name}: {} file {} kB", format.extension(), size / 1000);
        }
    }
    group.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, figures);
criterion_main!(benches);
