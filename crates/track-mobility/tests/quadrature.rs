//! Closed forms and residue sums against numerical wavenumber integration of the same
//! equations (docs/design.md, "Validation ladder", rung 3).

mod common;

use common::quadrature;
use num_complex::Complex64 as C;
use track_mobility::{BeamTheory, Direction, MobilityParams, Track, TrackConfig};

fn default_rail() -> track_mobility::SupportedRail {
    match TrackConfig::default().build().unwrap() {
        Track::Supported(r) => r,
        Track::Rigid => unreachable!(),
    }
}

fn rel(a: C, b: C, scale: f64) -> f64 {
    (a - b).norm() / scale
}

#[test]
fn vertical_closed_form_matches_quadrature_point_and_transfer() {
    let rail = default_rail();
    let beam = rail.vertical_beam(BeamTheory::Timoshenko);
    let (ei, gak) = (beam.ei, beam.gak.unwrap());
    for f_hz in [30.0, 300.0, 1500.0, 4000.0] {
        let w = 2.0 * std::f64::consts::PI * f_hz;
        let s = rail.support.stiffness_per_m(Direction::Vertical, w);
        // D(k) written from the equations of motion (not from the crate):
        // -kGA (w'' - phi') - rho A w^2 w + s w = F,  -EI phi'' - kGA (w' - phi) - rho I w^2 phi = M.
        let d = |k: C| {
            vec![
                gak * k * k - beam.mass_per_m * w * w + s,
                C::new(0.0, -1.0) * k * gak,
                C::new(0.0, 1.0) * k * gak,
                ei * k * k + gak - beam.rotary_inertia * w * w,
            ]
        };
        for x in [0.0, 0.7] {
            let closed = beam.receptance(s, w, x);
            let scale_w = closed.w_f.norm();
            let scale_p = closed.phi_m.norm();
            // Quadrature tolerance 1e-10 of the result; truncation error < 1e-8 (see
            // common::quadrature).
            let q = quadrature(&d, 2, x, 3.0e3, 1e-10 * scale_w.min(scale_p));
            assert!(
                rel(q[0], closed.w_f, scale_w) < 1e-6,
                "{f_hz} Hz x={x}: w/F {} vs {}",
                q[0],
                closed.w_f
            );
            assert!(
                rel(q[3], closed.phi_m, scale_p) < 1e-6,
                "{f_hz} Hz x={x}: phi/M {} vs {}",
                q[3],
                closed.phi_m
            );
            let scale_c = (scale_w * scale_p).sqrt();
            assert!(
                rel(q[1], closed.w_m, scale_c) < 1e-6,
                "{f_hz} Hz x={x}: w/M {} vs {}",
                q[1],
                closed.w_m
            );
            assert!(
                rel(q[2], closed.phi_f, scale_c) < 1e-6,
                "{f_hz} Hz x={x}: phi/F {} vs {}",
                q[2],
                closed.phi_f
            );
        }
    }
}

fn check_residues(
    name: &str,
    n: usize,
    d: &dyn Fn(C) -> Vec<C>,
    res: &dyn Fn(f64) -> Vec<C>,
    kmax: f64,
) {
    for x in [0.0, 0.45] {
        let r = res(x);
        let scale = r.iter().map(|v| v.norm()).fold(0.0, f64::max);
        let q = quadrature(d, n, x, kmax, 1e-10 * scale);
        for i in 0..n * n {
            // Relative to the largest entry: odd entries vanish at x = 0.
            assert!(
                rel(q[i], r[i], scale) < 1e-6,
                "{name} x={x} entry {i}: {} vs {}",
                q[i],
                r[i]
            );
        }
    }
}

#[test]
fn lateral_torsion_residues_match_quadrature() {
    let rail = default_rail();
    let beam = rail.lateral_beam();
    for f_hz in [40.0, 700.0, 2500.0] {
        let w = 2.0 * std::f64::consts::PI * f_hz;
        let sy = rail.support.stiffness_per_m(Direction::Lateral, w);
        let sr = rail.support.stiffness_per_m(Direction::Roll, w);
        // Entries odd in k decay like 1/k^3, even ones like 1/k^2 (v, psi) or 1/k^4 (theta).
        check_residues(
            &format!("one beam {f_hz} Hz"),
            3,
            &|k| beam.stiffness_matrix(sy, sr, w, k),
            &|x| beam.receptance(sy, sr, w, x).unwrap(),
            3.0e3,
        );
    }
}

#[test]
fn lateral_dynamic_stiffness_is_the_documented_one() {
    // The crate's D(k) against the matrix written here from the module's equations.
    let rail = default_rail();
    let b = rail.lateral_beam();
    let w = 2.0 * std::f64::consts::PI * 800.0;
    let (sy, sr) = (C::new(3e7, 4e6), C::new(1e5, 2e4));
    let k = C::new(2.3, -0.4);
    let (e, a) = (b.centroid_above_sc_m, b.support_below_sc_m);
    let i = C::new(0.0, 1.0);
    let mine = [
        b.gak * k * k - b.mass_per_m * w * w + sy,
        -i * k * b.gak,
        C::new(-b.mass_per_m * e * w * w, 0.0) - a * sy,
        i * k * b.gak,
        b.ei * k * k + b.gak - b.rotary_inertia * w * w,
        C::new(0.0, 0.0),
        C::new(-b.mass_per_m * e * w * w, 0.0) - a * sy,
        C::new(0.0, 0.0),
        b.e_gamma * k.powi(4) + b.gj * k * k - (b.polar_inertia + b.mass_per_m * e * e) * w * w
            + a * a * sy
            + sr,
    ];
    let got = b.stiffness_matrix(sy, sr, w, k);
    for (g, m) in got.iter().zip(mine) {
        assert!((g - m).norm() <= 1e-12 * m.norm().max(1.0), "{g} vs {m}");
    }
}

#[test]
fn web_model_residues_match_quadrature() {
    let rail = default_rail();
    let tb = rail.two_beam().expect("built-in section has parts");
    for f_hz in [60.0, 1800.0, 4500.0] {
        let w = 2.0 * std::f64::consts::PI * f_hz;
        let sy = rail.support.stiffness_per_m(Direction::Lateral, w);
        let sr = rail.support.stiffness_per_m(Direction::Roll, w);
        check_residues(
            &format!("two beams {f_hz} Hz"),
            6,
            &|k| tb.stiffness_matrix(sy, sr, w, k),
            &|x| tb.receptance(sy, sr, w, x).unwrap(),
            3.0e3,
        );
    }
}

#[test]
fn rod_closed_form_matches_quadrature() {
    let rail = default_rail();
    let ea = rail.material.young() * rail.section.area_m2;
    for f_hz in [20.0, 2000.0] {
        let w = 2.0 * std::f64::consts::PI * f_hz;
        let s = rail.support.stiffness_per_m(Direction::Longitudinal, w);
        let d = |k: C| vec![ea * k * k - rail.mass_per_m() * w * w + s];
        for x in [0.0, 1.3] {
            let closed = track_mobility::rod_receptance(ea, rail.mass_per_m(), s, w, x);
            // Truncation error < 1e-8 relative (see common::quadrature).
            let q = quadrature(&d, 1, x, 3.0e3, 1e-10 * closed.norm());
            assert!(
                rel(q[0], closed, closed.norm()) < 1e-6,
                "{f_hz} Hz x={x}: {} vs {}",
                q[0],
                closed
            );
        }
    }
    let _ = MobilityParams::default();
}
