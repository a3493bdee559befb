//! At the solution every body is in equilibrium — recomputed here from the reported contact
//! forces, positions and angles (not from the solver's residuals) — and the solution has
//! the symmetries of the problem: straight track centred and symmetric, a curve to the left
//! the mirror image of the same curve to the right, the same numbers on every run.

mod common;

use common::{
    NORMAL_CONTACTS, curve, operating, params_with, rigid_tram_bogie, tram_bogie, tram_wheelset,
};
use curving::{
    AxleEquilibrium, Bogie, Curve, CurvingParams, Equilibrium, GRAVITY_M_S2, NormalContact,
    WheelsetKind, solve,
};
use profile_contact::Side;

const SPEED: f64 = 5.0;

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Sum of the contact forces on a wheelset (track frame) and of their moments about its
/// centre, and each wheel's torque about the axle.
fn contact_resultant(a: &AxleEquilibrium) -> ([f64; 3], [f64; 3], [f64; 2]) {
    let centre = [0.0, a.lateral_m - a.rail_offset_m, a.axle_z_m];
    let axle = [
        -a.yaw_rad.sin() * a.roll_rad.cos(),
        a.yaw_rad.cos() * a.roll_rad.cos(),
        a.roll_rad.sin(),
    ];
    let (mut f, mut m, mut t) = ([0.0; 3], [0.0; 3], [0.0; 2]);
    for (w, wheel) in a.wheels.iter().enumerate() {
        for c in &wheel.contacts {
            let th = c.contact.contact_angle_rad;
            // F = Fx e_x + Fy y_k - N z_k, y_k = (0, cos, sin), z_k = (0, -sin, cos).
            let fc = [
                c.creep_force_n[0],
                c.creep_force_n[1] * th.cos() + c.normal_force_n * th.sin(),
                c.creep_force_n[1] * th.sin() - c.normal_force_n * th.cos(),
            ];
            let r: Vec<f64> = (0..3)
                .map(|i| c.contact.position_m[i] - centre[i])
                .collect();
            let mc = cross([r[0], r[1], r[2]], fc);
            let spin = [0.0, -th.sin(), th.cos()].map(|v| v * c.spin_moment_nm);
            for i in 0..3 {
                f[i] += fc[i];
                m[i] += mc[i] + spin[i];
            }
            t[w] += (0..3).map(|i| axle[i] * (mc[i] + spin[i])).sum::<f64>();
        }
    }
    (f, m, t)
}

/// Checks every body's balance to the solver's tolerances (plus 1 % for the rounding of
/// the sums). The vehicle loads are written out here from their definitions: per axle of
/// mass m = W/g on a track plane canted by phi = asin(cant / base), vertical
/// `m (g cos phi + V^2 |k| sin phi)`, lateral `m (g sin phi sgn k - V^2 k cos phi)`, and
/// its roll moment at height h above the axles.
fn assert_balanced(eq: &Equilibrium, bogie: &Bogie, curve: &Curve) {
    let p = CurvingParams::default();
    let (tf, tm) = (1.01 * p.force_tolerance_n, 1.01 * p.moment_tolerance_nm);
    let w = bogie.axle_load_n;
    let k = if curve.radius_m.is_infinite() {
        0.0
    } else {
        1.0 / curve.radius_m
    };
    let phi = (curve.cant_m / curve.cant_base_m).asin();
    let m = w / GRAVITY_M_S2;
    let q = m * (GRAVITY_M_S2 * phi.cos() + SPEED * SPEED * k.abs() * phi.sin());
    let fc = m * (GRAVITY_M_S2 * phi.sin() * k.signum() - SPEED * SPEED * k * phi.cos());
    for a in &eq.axles {
        let (f, mo, t) = contact_resultant(a);
        assert!(
            (f[1] + a.primary_lateral_force_n).abs() <= tf,
            "lateral {f:?}"
        );
        assert!((f[2] + q).abs() <= tf, "vertical {f:?}");
        assert!((mo[0] + bogie.cg_height_m * fc).abs() <= tm, "roll {mo:?}");
        assert!((mo[2] + a.primary_yaw_moment_nm).abs() <= tm, "yaw {mo:?}");
        match bogie.wheelsets {
            WheelsetKind::SolidAxle => assert!((t[0] + t[1]).abs() <= tm, "axle {t:?}"),
            WheelsetKind::IndependentWheels => {
                assert!(t[0].abs() <= tm && t[1].abs() <= tm, "wheels {t:?}")
            }
        }
    }
    // The frame: the lateral load of both axles against the springs.
    assert!((eq.lateral_load_n - 2.0 * fc).abs() < 1e-9 * w);
    let springs: f64 = eq.axles.iter().map(|a| a.primary_lateral_force_n).sum();
    assert!((2.0 * fc - springs).abs() <= tf, "frame lateral");
    let x = [0.5, -0.5].map(|v| v * bogie.axle_spacing_m);
    let yaw: f64 = (0..2)
        .map(|i| eq.axles[i].primary_yaw_moment_nm + x[i] * eq.axles[i].primary_lateral_force_n)
        .sum();
    assert!(yaw.abs() <= tm, "frame yaw {yaw}");
}

/// With either normal contact (Hertz, the option, and Kik-Piotrowski, the default).
#[test]
fn every_body_balances_on_a_curve() {
    for normal_contact in NORMAL_CONTACTS {
        balances_on_a_curve(&params_with(normal_contact));
    }
}

fn balances_on_a_curve(params: &CurvingParams) {
    let ws = tram_wheelset();
    let bogie = tram_bogie(WheelsetKind::SolidAxle);
    let eq = solve(&ws, &bogie, &curve(-300.0), &operating(SPEED, 0.3), params).unwrap();
    assert_balanced(&eq, &bogie, &curve(-300.0));
    // With cant (70 mm: over-canted at 5 m/s, the lateral load points inwards) and a
    // lateral load 1.2 m above the axles, which transfers load between the wheels.
    let bogie = Bogie {
        cg_height_m: 1.2,
        ..bogie
    };
    let canted = Curve {
        cant_m: 0.07,
        ..curve(-300.0)
    };
    let eq = solve(&ws, &bogie, &canted, &operating(SPEED, 0.3), params).unwrap();
    assert_balanced(&eq, &bogie, &canted);
    assert!(
        eq.lateral_load_n < 0.0,
        "inwards on a curve to the left: towards -y"
    );
}

#[test]
fn straight_track_is_symmetric_without_lateral_creep() {
    let ws = tram_wheelset();
    let eq = solve(
        &ws,
        &tram_bogie(WheelsetKind::SolidAxle),
        &Curve::straight(),
        &operating(SPEED, 0.3),
        &CurvingParams::default(),
    )
    .unwrap();
    assert_balanced(
        &eq,
        &tram_bogie(WheelsetKind::SolidAxle),
        &Curve::straight(),
    );
    for a in &eq.axles {
        assert!(a.lateral_m.abs() < 1e-9 && a.yaw_rad.abs() < 1e-9 && a.roll_rad.abs() < 1e-9);
        let [l, r] = [Side::Left, Side::Right].map(|s| a.wheel(s));
        assert!((l.normal_load_n() - r.normal_load_n()).abs() < 1e-6 * l.normal_load_n());
        for c in l.contacts.iter().chain(&r.contacts) {
            assert!(
                c.contact.creepage.y.abs() < 1e-9,
                "{:?}",
                c.contact.creepage
            );
        }
    }
}

/// The curve to the left is the mirror image (y -> -y) of the curve to the right: wheels
/// swapped, lateral shifts, yaws, rolls, contact angles, lateral creepages, lateral forces
/// and spins negated, the rest equal; the angle of attack is the same. With either normal
/// contact (Kik-Piotrowski's stalled on the right-hand curve with 10 um differences in the
/// Jacobian, issue 19).
#[test]
fn a_left_curve_mirrors_a_right_curve() {
    for normal_contact in NORMAL_CONTACTS {
        mirrored_solutions_agree(&params_with(normal_contact));
    }
}

fn mirrored_solutions_agree(params: &CurvingParams) {
    let ws = tram_wheelset();
    let solve_for = |r: f64| {
        solve(
            &ws,
            &tram_bogie(WheelsetKind::SolidAxle),
            &curve(r),
            &operating(SPEED, 0.3),
            params,
        )
        .unwrap_or_else(|e| panic!("R = {r} m, {:?}: {e}", params.normal_contact))
    };
    let (right, left) = (solve_for(300.0), solve_for(-300.0));
    // The two Newton paths are mirror images up to rounding; the solutions agree within
    // what the force tolerance allows (20 N against a lateral stiffness of order 1e7 N/m).
    for (a, b) in right.axles.iter().zip(&left.axles) {
        assert!(
            (a.lateral_m + b.lateral_m).abs() < 1e-5,
            "{} {}",
            a.lateral_m,
            b.lateral_m
        );
        assert!((a.yaw_rad + b.yaw_rad).abs() < 1e-5);
        assert!((a.angle_of_attack_rad - b.angle_of_attack_rad).abs() < 1e-5);
        assert!((a.roll_rad + b.roll_rad).abs() < 1e-5);
        for (wa, wb) in [(0, 1), (1, 0)] {
            let (ca, cb) = (&a.wheels[wa].contacts, &b.wheels[wb].contacts);
            assert_eq!(ca.len(), cb.len());
            for (p, q) in ca.iter().zip(cb) {
                assert!((p.normal_force_n - q.normal_force_n).abs() < 100.0);
                assert!((p.contact.contact_angle_rad + q.contact.contact_angle_rad).abs() < 1e-3);
                assert!((p.creep_force_n[0] - q.creep_force_n[0]).abs() < 100.0);
                assert!((p.creep_force_n[1] + q.creep_force_n[1]).abs() < 100.0);
            }
        }
    }
}

#[test]
fn the_same_input_gives_the_same_numbers() {
    let ws = tram_wheelset();
    let run = || {
        solve(
            &ws,
            &tram_bogie(WheelsetKind::SolidAxle),
            &curve(-300.0),
            &operating(SPEED, 0.3),
            &CurvingParams::default(),
        )
        .unwrap()
    };
    assert_eq!(run(), run());
}

/// Shifting both rails by the same offset under both axles moves the whole solution by it
/// (straight track: translation invariance), contacts unchanged. Solved to 10 N / 10 N m:
/// the wheelset's lateral stiffness on straight track (gravitational and creep, of order
/// 1e6 N/m) then fixes its position to about 1e-5 m.
#[test]
fn a_rail_offset_under_both_axles_moves_the_bogie_with_it() {
    let ws = tram_wheelset();
    let bogie = tram_bogie(WheelsetKind::SolidAxle);
    let params = CurvingParams {
        force_tolerance_n: 10.0,
        moment_tolerance_nm: 10.0,
        ..CurvingParams::default()
    };
    let centred = solve(
        &ws,
        &bogie,
        &Curve::straight(),
        &operating(SPEED, 0.3),
        &params,
    )
    .unwrap();
    let op = curving::Operating {
        lateral_offset_m: [0.003; 2],
        ..operating(SPEED, 0.3)
    };
    let shifted = solve(&ws, &bogie, &Curve::straight(), &op, &params).unwrap();
    assert!(
        (shifted.frame_lateral_m - 0.003).abs() < 1e-5,
        "{} {:?}",
        shifted.frame_lateral_m,
        shifted
            .axles
            .iter()
            .map(|a| a.lateral_m)
            .collect::<Vec<_>>()
    );
    for (a, b) in centred.axles.iter().zip(&shifted.axles) {
        assert!((b.lateral_m - a.lateral_m - 0.003).abs() < 1e-5);
        for (wa, wb) in a.wheels.iter().zip(&b.wheels) {
            assert!((wa.normal_load_n() - wb.normal_load_n()).abs() < 100.0);
        }
    }
}

/// Every input out of its range is refused before any work, naming the field.
#[test]
fn inputs_out_of_range_name_their_field() {
    let ws = tram_wheelset();
    let bogie = tram_bogie(WheelsetKind::SolidAxle);
    let p = CurvingParams::default();
    let op = operating(SPEED, 0.3);
    let straight = Curve::straight();
    let cases: [(&str, Bogie, Curve, curving::Operating); 8] = [
        (
            "bogie.axle_spacing_m",
            Bogie {
                axle_spacing_m: 0.1,
                ..bogie
            },
            straight,
            op,
        ),
        (
            "bogie.axle_load_n",
            Bogie {
                axle_load_n: f64::NAN,
                ..bogie
            },
            straight,
            op,
        ),
        (
            "bogie.primary_yaw_stiffness_nm_per_rad",
            Bogie {
                primary_yaw_stiffness_nm_per_rad: -1.0,
                ..bogie
            },
            straight,
            op,
        ),
        (
            "bogie.cg_height_m",
            Bogie {
                cg_height_m: 5.0,
                ..bogie
            },
            straight,
            op,
        ),
        ("curve.radius_m", bogie, curve(2.0), op),
        (
            "curve.cant_m",
            bogie,
            Curve {
                cant_m: 0.05,
                ..straight
            },
            op,
        ),
        (
            "operating.friction_coefficient",
            bogie,
            straight,
            curving::Operating {
                friction_coefficient: 0.0,
                ..op
            },
        ),
        (
            "operating.lateral_offset_m[1]",
            bogie,
            straight,
            curving::Operating {
                lateral_offset_m: [0.0, 0.05],
                ..op
            },
        ),
    ];
    for (field, b, c, o) in cases {
        let e = solve(&ws, &b, &c, &o, &p).unwrap_err().to_string();
        assert!(e.contains(field), "{field}: {e}");
    }
}

/// Independently rotating wheels: each wheel's torque vanishes on its own (a rigid bogie at
/// R = 50 m, with either normal contact), and the two wheels of a wheelset turn at
/// different rates, the outer one faster.
#[test]
fn independent_wheels_balance_wheel_by_wheel() {
    let ws = tram_wheelset();
    let bogie = Bogie {
        wheelsets: WheelsetKind::IndependentWheels,
        ..rigid_tram_bogie()
    };
    for normal_contact in NORMAL_CONTACTS {
        let eq = solve(
            &ws,
            &bogie,
            &curve(-50.0),
            &operating(SPEED, 0.3),
            &params_with(normal_contact),
        )
        .unwrap();
        assert_balanced(&eq, &bogie, &curve(-50.0));
        for a in &eq.axles {
            let [left, right] = a.spin_rate_rad_s;
            assert!(
                right > left,
                "{normal_contact:?}: outer (right) wheel {right} against inner {left}"
            );
        }
    }
}

/// Independently rotating wheels on the default flexible primary (reached through a rigid
/// primary, docs/curving.md Solution): every body balances, each wheel on its own, at
/// R = 100 m with Hertz, at 18 m with Kik-Piotrowski and on straight track (centred), and
/// the reported spring loads are those of the bogie's own stiffnesses (not of the rigid
/// primary the solver started from).
#[test]
fn independent_wheels_balance_on_the_flexible_primary() {
    let ws = tram_wheelset();
    let bogie = tram_bogie(WheelsetKind::IndependentWheels);
    for (radius, normal_contact) in [
        (-100.0, NormalContact::Hertz),
        (-18.0, NormalContact::KIK_PIOTROWSKI),
        (f64::INFINITY, NormalContact::Hertz),
    ] {
        let params = params_with(normal_contact);
        let c = curve(radius);
        let eq = solve(&ws, &bogie, &c, &operating(SPEED, 0.3), &params).unwrap();
        assert_balanced(&eq, &bogie, &c);
        for (a, x) in eq
            .axles
            .iter()
            .zip([0.5, -0.5].map(|v| v * bogie.axle_spacing_m))
        {
            let (k, y_track) = (1.0 / radius, 0.5 * x * x / radius);
            let f = bogie.primary_lateral_stiffness_n_per_m
                * (eq.frame_lateral_m + x * eq.frame_yaw_rad - a.lateral_m - y_track);
            let m = bogie.primary_yaw_stiffness_nm_per_rad * (eq.frame_yaw_rad - a.yaw_rad - k * x);
            assert!((a.primary_lateral_force_n - f).abs() < 1e-6 * f.abs().max(1.0));
            assert!((a.primary_yaw_moment_nm - m).abs() < 1e-6 * m.abs().max(1.0));
            let [left, right] = a.spin_rate_rad_s;
            if radius.is_finite() {
                assert!(right > left, "R = {radius}: outer {right}, inner {left}");
            } else {
                // Straight: the rigid start is already the solution, centred and unyawed.
                assert!(a.lateral_m.abs() < 1e-9 && a.yaw_rad.abs() < 1e-9, "{a:?}");
            }
        }
    }
}
