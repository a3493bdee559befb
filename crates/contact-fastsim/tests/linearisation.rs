//! K and H against exact full-slip derivatives.
//!
//! In full slip without spin every element slides, the traction lies on the bound opposite
//! to the creepage direction, and `F = −μ N_d ŝ` with `ŝ = γ/|γ|` and N_d the discrete
//! integral of the bound (N to 3.6e-4 at 40x40; see fastsim_reference.rs). Then
//! `∂F/∂γ = −(μ N/|γ|)(I − ŝŝᵀ) − N ŝ ∂μ/∂γᵀ` and `∂F/∂N = −μ ŝ − N ŝ ∂μ/∂N` (∂μ/∂N = 0 without
//! spin).

mod common;

use contact_fastsim::*;

fn law(friction: FrictionModel) -> ContactLaw<FrictionModel> {
    let material = ContactMaterial::same(&ElasticMaterial::STEEL).unwrap();
    ContactLaw::new(
        &common::tread_geometry(),
        material,
        2e4,
        friction,
        FastsimParams::default(),
    )
    .unwrap()
}

/// Largest element difference relative to the largest element of the reference.
fn rel_diff(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

#[test]
fn k_and_h_match_the_exact_full_slip_derivatives() {
    let (n, v0) = (2e4, 2.5);
    let gamma = [0.02f64, -0.05];
    let g = gamma[0].hypot(gamma[1]);
    let s = [gamma[0] / g, gamma[1] / g];
    let laws = [
        FrictionModel::Constant(ConstantFriction { mu: 0.3 }),
        FrictionModel::Falling(common::FALLING),
    ];
    for friction in laws {
        let law = law(friction);
        let creep = Creepage {
            x: gamma[0],
            y: gamma[1],
            spin_per_m: 0.0,
        };
        let lin = law.linearise(&creep, n, v0).unwrap();
        let mu = lin.state.mu;
        let dmu = common::friction_slope(&friction, gamma);
        let mut exact = [0.0; 4];
        for i in 0..2 {
            for j in 0..2 {
                let delta = if i == j { 1.0 } else { 0.0 };
                exact[2 * i + j] = (-(mu * n / g) * (delta - s[i] * s[j]) - n * s[i] * dmu[j]) / v0;
            }
        }
        let got = [lin.k[0][0], lin.k[0][1], lin.k[1][0], lin.k[1][1]];
        // Tolerance: the discrete bound integral (3.6e-4) and O(h²) differencing (1e-8).
        assert!(rel_diff(&got, &exact) < 5e-4, "{got:?} vs {exact:?}");
        let h_exact = [mu * s[0], mu * s[1]];
        assert!(
            rel_diff(&lin.h[..2], &h_exact) < 5e-4,
            "{:?} vs {h_exact:?}",
            lin.h
        );
    }
}

#[test]
fn falling_friction_gives_negative_creep_slope_along_the_slip() {
    let law = law(FrictionModel::Falling(common::FALLING));
    let lin = law
        .linearise(
            &Creepage {
                x: 0.0,
                y: -0.05,
                spin_per_m: 0.0,
            },
            2e4,
            2.5,
        )
        .unwrap();
    // Force on the wheel is +y for slip −y; more slip means less force: dFy/dγy > 0 in
    // these signs (F = −μ N ŝ with μ falling as |γ| rises).
    assert!(lin.k[1][1] > 0.0);
}

#[test]
fn k_is_the_linear_theory_in_the_small_creepage_limit() {
    // Far below saturation F = −G ab [C11 ξ, C22 η + c C23 φ, ...]: K = ∂F/∂γ / V0.
    let law = law(FrictionModel::Constant(ConstantFriction { mu: 0.3 }));
    let (n, v0) = (2e4, 3.0);
    let lin = law.linearise(&Creepage::default(), n, v0).unwrap();
    let h = lin.state.hertz;
    let gab = ElasticMaterial::STEEL.shear_modulus() * h.semi_axis_a_m * h.semi_axis_b_m;
    let c = law.coefficients();
    let cc = (h.semi_axis_a_m * h.semi_axis_b_m).sqrt();
    // Strip midpoint error 1/(2 ny²) = 3.1e-4 at 40 strips.
    assert!((lin.k[0][0] / (-gab * c.c11 / v0) - 1.0).abs() < 4e-4);
    assert!((lin.k[1][1] / (-gab * c.c22 / v0) - 1.0).abs() < 4e-4);
    assert!((lin.k[1][2] / (-gab * cc * c.c23 / v0) - 1.0).abs() < 4e-4);
    // No steady force, so no load sensitivity.
    assert!(lin.h.iter().all(|v| v.abs() < 1e-9));
}

#[test]
fn bad_input_is_rejected_with_the_field_named() {
    let law = law(FrictionModel::Constant(ConstantFriction { mu: 0.3 }));
    let c = Creepage::default();
    for (n, v, field) in [
        (-1.0, 2.0, "normal_force_n"),
        (f64::NAN, 2.0, "normal_force_n"),
        (1e4, 0.0, "speed_m_s"),
    ] {
        let e = law.linearise(&c, n, v).unwrap_err();
        assert!(e.to_string().contains(field), "{e}");
    }
    let e = law
        .linearise(
            &Creepage {
                x: f64::INFINITY,
                ..c
            },
            1e4,
            2.0,
        )
        .unwrap_err();
    assert!(e.to_string().contains("creepage.x"));
    let material = ContactMaterial::same(&ElasticMaterial::STEEL).unwrap();
    let g = ContactGeometry::SemiAxes {
        a_m: 0.0,
        b_m: 4e-3,
    };
    let e = ContactLaw::new(
        &g,
        material,
        1e4,
        ConstantFriction { mu: 0.3 },
        FastsimParams::default(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("semi_axes_mm[0]"));
    let p = FastsimParams {
        nx: 1,
        ..FastsimParams::default()
    };
    let g = ContactGeometry::SemiAxes {
        a_m: 5e-3,
        b_m: 4e-3,
    };
    let e = ContactLaw::new(&g, material, 1e4, ConstantFriction { mu: 0.3 }, p).unwrap_err();
    assert!(e.to_string().contains("fastsim.nx"));
}
