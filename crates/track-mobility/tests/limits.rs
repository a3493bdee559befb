//! Analytic limits, conservation laws and published-type checks of the assembled models.

mod common;

use num_complex::Complex64 as C;
use track_mobility::*;

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

fn rail_of(t: &Track) -> &SupportedRail {
    match t {
        Track::Supported(r) => r,
        Track::Rigid => unreachable!(),
    }
}

fn scaled_support(scale_pad: f64, scale_ballast: f64) -> Track {
    let mut c = match TrackConfig::default().resolved().unwrap() {
        TrackConfig::Continuous(c) => c,
        _ => unreachable!(),
    };
    let sc = |v: &mut Option<f64>, s: f64| *v = v.map(|x| x * s);
    sc(&mut c.pad.vertical_stiffness_n_per_m, scale_pad);
    sc(&mut c.pad.lateral_stiffness_n_per_m, scale_pad);
    sc(&mut c.pad.longitudinal_stiffness_n_per_m, scale_pad);
    sc(&mut c.pad.rotational_stiffness_nm_per_rad, scale_pad);
    sc(&mut c.ballast.vertical_stiffness_n_per_m, scale_ballast);
    sc(&mut c.ballast.lateral_stiffness_n_per_m, scale_ballast);
    sc(&mut c.ballast.longitudinal_stiffness_n_per_m, scale_ballast);
    TrackConfig::Continuous(c).build().unwrap()
}

/// Hetenyi's beam on an elastic foundation (Beams on Elastic Foundation, 1946, Sect. 3):
/// point deflection `w0 / P = 1 / (8 EI lambda^3)`, `lambda = (k / (4 EI))^(1/4)`, with the
/// dynamic foundation `k = s - m w^2` (complex; principal root, Re lambda > 0).
fn hetenyi(ei: C, s: C, m: f64, w: f64) -> C {
    let lambda = ((s - m * w * w) / (4.0 * ei)).powf(0.25);
    1.0 / (8.0 * ei * lambda * lambda * lambda)
}

#[test]
fn euler_bernoulli_limit_is_hetenyis_beam_on_foundation() {
    let track = TrackConfig::default().build().unwrap();
    let rail = rail_of(&track);
    let beam = rail.vertical_beam(BeamTheory::EulerBernoulli);
    for f in [10.0, 70.0, 82.0, 300.0, 1000.0, 6000.0] {
        let w = TWO_PI * f;
        let s = rail.support.stiffness_per_m(Direction::Vertical, w);
        let a = beam.receptance(s, w, 0.0).w_f;
        let h = hetenyi(beam.ei, s, beam.mass_per_m, w);
        // Same quantity by two closed forms: round-off only.
        assert!((a - h).norm() < 1e-10 * h.norm(), "{f} Hz: {a} vs {h}");
    }
    // And the Timoshenko beam tends to it when shear is made stiff and rotary inertia off:
    // the relative change is O(EI k^2 / kGA) = O(1e-9) for kGA x 1e8.
    let mut stiff = rail.vertical_beam(BeamTheory::Timoshenko);
    stiff.gak = stiff.gak.map(|g| g * 1e8);
    stiff.rotary_inertia = 0.0;
    for f in [50.0, 2000.0] {
        let w = TWO_PI * f;
        let s = rail.support.stiffness_per_m(Direction::Vertical, w);
        let a = stiff.receptance(s, w, 0.0).w_f;
        let h = hetenyi(stiff.ei, s, stiff.mass_per_m, w);
        assert!((a - h).norm() < 1e-7 * h.norm(), "{f} Hz: {a} vs {h}");
    }
}

#[test]
fn free_rail_limit_is_the_free_infinite_beam() {
    // Support scaled by 1e-12: s / (m w^2) <= 1e-9 above 10 Hz, so the change of the
    // receptance is below 1e-8 relative.
    let track = scaled_support(1e-12, 1e-12);
    let rail = rail_of(&track);
    let p = MobilityParams {
        vertical_theory: BeamTheory::EulerBernoulli,
        ..Default::default()
    };
    for f in [10.0, 200.0, 3000.0] {
        let w = TWO_PI * f;
        let y = rail_mobility(&track, w, &p).unwrap();
        let ei = rail.material.young() * rail.section.i_vertical_m4;
        let m = rail.mass_per_m();
        // Free infinite Euler-Bernoulli beam (Cremer & Heckl, Structure-Borne Sound, 1988):
        // Y = (1 - i) / (4 m c_B) with c_B = w / k_B, k_B = (m w^2 / EI)^(1/4); with a complex
        // EI the same expression with the decaying root.
        let kb = (C::new(m * w * w, 0.0) / ei).powf(0.25);
        let free = C::new(1.0, -1.0) * kb / (4.0 * m * w);
        assert!(
            (y[2][2] - free).norm() < 1e-8 * free.norm(),
            "{f} Hz: {} vs {free}",
            y[2][2]
        );
    }
}

#[test]
fn rigid_ballast_limit_is_the_rail_on_its_pads_alone() {
    let big = 1e6;
    let track = scaled_support(1.0, big);
    let resolved = match TrackConfig::default().resolved().unwrap() {
        TrackConfig::Continuous(c) => c,
        _ => unreachable!(),
    };
    let d = resolved.sleeper_spacing_m.unwrap();
    let kp = resolved.pad.vertical_stiffness_n_per_m.unwrap();
    let eta = resolved.pad.loss_factor.unwrap();
    let single = TrackConfig::Embedded(EmbeddedConfig {
        rail: resolved.rail.clone(),
        layer: LayerConfig {
            vertical_stiffness_n_per_m2: Some(kp / d),
            loss_factor: Some(eta),
            ..Default::default()
        },
    })
    .build()
    .unwrap();
    let ms = resolved.sleeper.mass_kg.unwrap() / d;
    let kb = resolved.ballast.vertical_stiffness_n_per_m.unwrap() * big / d;
    let p = MobilityParams::default();
    for f in [20.0, 500.0, 3000.0] {
        let w = TWO_PI * f;
        let a = rail_mobility(&track, w, &p).unwrap()[2][2];
        let b = rail_mobility(&single, w, &p).unwrap()[2][2];
        // s = s_p / (1 + s_p / (s_b - m_s w^2)): relative change of s is |s_p / (s_b - m_s w^2)|
        // and the receptance changes by at most that much (|d ln alpha / d ln s| <= 1 here).
        let est = (kp / d) * (1.0 + eta) / (kb - ms * w * w).abs();
        assert!(
            (a - b).norm() <= 2.0 * est * b.norm() + 1e-14,
            "{f} Hz: {a} vs {b} (est {est})"
        );
    }
    // And the rigid model is zero.
    let y = rail_mobility(&Track::Rigid, 1000.0, &p).unwrap();
    assert!(y.iter().flatten().all(|v| v.norm() == 0.0));
}

fn all_tracks() -> Vec<(String, Track)> {
    vec![
        (
            "continuous 60R2".into(),
            TrackConfig::default().build().unwrap(),
        ),
        (
            "continuous 60E1".into(),
            TrackConfig::Continuous(ContinuousConfig {
                rail: RailConfig {
                    section: Some("60E1".into()),
                    ..Default::default()
                },
                ..Default::default()
            })
            .build()
            .unwrap(),
        ),
        ("embedded 59R2".into(), {
            let cfg: TrackConfig =
                serde_json::from_str(r#"{"model": "embedded", "rail": {"section": "59R2"}}"#)
                    .unwrap();
            cfg.build().unwrap()
        }),
    ]
}

#[test]
fn mobility_is_passive_and_reciprocal_from_10_hz_to_10_khz() {
    for (name, track) in all_tracks() {
        for model in [LateralModel::OneBeam, LateralModel::TwoBeam] {
            let p = MobilityParams {
                lateral_model: model,
                ..Default::default()
            };
            for i in 0..=120 {
                let f = 10.0 * 1000f64.powf(i as f64 / 120.0);
                let y = rail_mobility(&track, TWO_PI * f, &p).unwrap();
                let scale = y.iter().flatten().map(|v| v.norm()).fold(0.0, f64::max);
                for r in 0..6 {
                    for c in 0..6 {
                        // Reciprocity: exact up to round-off of the congruence.
                        assert!(
                            (y[r][c] - y[c][r]).norm() <= 1e-12 * scale,
                            "{name} {f} Hz Y[{r}][{c}] not symmetric"
                        );
                    }
                }
                // Passivity: Re Y (the Hermitian part of a symmetric Y) is PSD.
                let re: Vec<Vec<f64>> = (0..6)
                    .map(|r| (0..6).map(|c| y[r][c].re).collect())
                    .collect();
                let ev = common::sym_eigenvalues(re);
                let min = ev.iter().cloned().fold(f64::MAX, f64::min);
                assert!(
                    min >= -1e-10 * scale,
                    "{name} {model:?} {f} Hz: eigenvalue {min} of Re Y (scale {scale})"
                );
            }
        }
    }
}

#[test]
fn transfer_receptances_are_reciprocal() {
    let track = TrackConfig::default().build().unwrap();
    let rail = rail_of(&track);
    let w = TWO_PI * 900.0;
    let s = rail.support.stiffness_per_m(Direction::Vertical, w);
    let beam = rail.vertical_beam(BeamTheory::Timoshenko);
    for x in [0.3, 2.0] {
        let a = beam.receptance(s, w, x);
        let b = beam.receptance(s, w, -x);
        // w at x due to M at 0 equals phi at 0 due to F at x, i.e. phi/F at -x.
        assert!((a.w_m - b.phi_f).norm() <= 1e-12 * a.w_m.norm());
        assert!((a.w_f - b.w_f).norm() <= 1e-12 * a.w_f.norm());
    }
    let sy = rail.support.stiffness_per_m(Direction::Lateral, w);
    let sr = rail.support.stiffness_per_m(Direction::Roll, w);
    for (n, r) in [
        (
            3,
            Box::new(|x: f64| rail.lateral_beam().receptance(sy, sr, w, x).unwrap())
                as Box<dyn Fn(f64) -> Vec<C>>,
        ),
        (
            6,
            Box::new(|x: f64| rail.two_beam().unwrap().receptance(sy, sr, w, x).unwrap()),
        ),
    ] {
        let (p, m) = (r(0.8), r(-0.8));
        let scale = p.iter().map(|v| v.norm()).fold(0.0, f64::max);
        for i in 0..n {
            for j in 0..n {
                assert!(
                    (p[i * n + j] - m[j * n + i]).norm() <= 1e-10 * scale,
                    "alpha_{i}{j}(x) != alpha_{j}{i}(-x)"
                );
            }
        }
    }
}

#[test]
fn double_layer_cut_on_frequencies_are_the_vertical_resonances() {
    // Light damping so the peaks are sharp: loss factors 0.005 (pad, ballast) and 0.001
    // (rail). The receptance of the infinite beam is singular where k = 0 is a root, i.e.
    // where s(w) = m w^2: the two-mass cut-ons; damping and the weak k-dependence move the
    // peak by O(eta) relative, so 1.5 % bounds it.
    let mut c = match TrackConfig::default().resolved().unwrap() {
        TrackConfig::Continuous(c) => c,
        _ => unreachable!(),
    };
    c.pad.loss_factor = Some(0.005);
    c.ballast.loss_factor = Some(0.005);
    c.rail.loss_factor = Some(0.001);
    let track = TrackConfig::Continuous(c).build().unwrap();
    let rail = rail_of(&track);
    let Support::DoubleLayer(layer) = rail.support else {
        unreachable!()
    };
    let cut = layer
        .cut_on_frequencies_hz(Direction::Vertical, rail.mass_per_m())
        .unwrap();
    let p = MobilityParams::default();
    let mag = |f: f64| {
        (rail_mobility(&track, TWO_PI * f, &p).unwrap()[2][2] / C::new(0.0, TWO_PI * f)).norm()
    };
    for fc in cut {
        // Highest receptance on +-10 % around the cut-on, 0.05 % steps.
        let (best, _) = (0..=400)
            .map(|i| fc * (0.9 + 0.2 * i as f64 / 400.0))
            .map(|f| (f, mag(f)))
            .fold(
                (0.0, 0.0),
                |acc, (f, m)| if m > acc.1 { (f, m) } else { acc },
            );
        assert!(
            (best / fc - 1.0).abs() < 0.015,
            "peak at {best} Hz, cut-on {fc} Hz"
        );
        // And it is a true local peak, not the edge of the window.
        assert!(best > fc * 0.91 && best < fc * 1.09);
    }
}

#[test]
fn head_loads_couple_as_the_geometry_says() {
    let track = TrackConfig::default().build().unwrap();
    let rail = rail_of(&track);
    let p = MobilityParams {
        lateral_model: LateralModel::OneBeam,
        ..Default::default()
    };
    let w = TWO_PI * 400.0;
    let y = rail_mobility(&track, w, &p).unwrap();
    // uy at the head = v_s + z_s theta: Y_uy,rx = z_s Y_rx,rx (theta from M_x only at 0).
    let zs = rail.section.shear_centre_below_head_m;
    let zc = rail.section.centroid_below_head_m;
    let a = rail
        .lateral_beam()
        .receptance(
            rail.support.stiffness_per_m(Direction::Lateral, w),
            rail.support.stiffness_per_m(Direction::Roll, w),
            w,
            0.0,
        )
        .unwrap();
    let iw = C::new(0.0, w);
    let expect_uy_rx = iw * (a[2] + zs * a[8]);
    assert!((y[1][3] - expect_uy_rx).norm() < 1e-12 * expect_uy_rx.norm());
    // ux at the head = u_c - z_c ry; a head force F_x loads M_y = -z_c F_x.
    let v = rail.vertical_beam(BeamTheory::Timoshenko).receptance(
        rail.support.stiffness_per_m(Direction::Vertical, w),
        w,
        0.0,
    );
    let expect_ux_ry = -zc * iw * v.phi_m;
    assert!((y[0][4] - expect_ux_ry).norm() < 1e-12 * expect_ux_ry.norm());
    // Vertical and lateral do not couple (symmetric section).
    assert!(y[2][1].norm() == 0.0 && y[2][3].norm() == 0.0);
}

#[test]
fn transfer_to_contacts_is_the_frames_congruence() {
    let track = TrackConfig::default().build().unwrap();
    let y = rail_mobility(&track, TWO_PI * 1200.0, &MobilityParams::default()).unwrap();
    let pts = [
        squeal_frames::ContactPoint::new([0.0, 0.0, 0.0], 0.0),
        squeal_frames::ContactPoint::new([0.0501, 0.0402, 0.0104], (-68.0f64).to_radians()),
    ];
    let blocks = at_contacts(&y, &pts);
    // Contact at 0 with theta = 0 sees rows/cols ux uy uz rz of Y.
    let dofs = [0, 1, 2, 5];
    for i in 0..4 {
        for j in 0..4 {
            assert!(
                (blocks[0][0][i][j] - y[dofs[i]][dofs[j]]).norm()
                    <= 1e-15 * y[dofs[i]][dofs[j]].norm().max(1e-30)
            );
        }
    }
    // Reciprocity between the contacts.
    for i in 0..4 {
        for j in 0..4 {
            assert!(
                (blocks[0][1][i][j] - blocks[1][0][j][i]).norm()
                    <= 1e-12 * blocks[1][1][2][2].norm()
            );
        }
    }
}
