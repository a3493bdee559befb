//! Shared by the integration tests, `benches/contact.rs` and `examples/contact_cost.rs` (the
//! last two include this file by path): the paper's tread contact and the closed form of the
//! falling friction law's slope.

// Every target compiles its own copy of this module and uses a part of it.
#![allow(dead_code)]

use contact_fastsim::*;

/// The paper's tread contact (Table 1 mid-range values): wheel rolling radius 0.34 m, rail
/// head transverse radius 0.3 m, the other two flat (a < b).
pub fn tread_geometry() -> ContactGeometry {
    ContactGeometry::Radii(PrincipalRadii {
        wheel_rolling_m: 0.34,
        wheel_transverse_m: None,
        rail_transverse_m: Some(0.3),
        rail_rolling_m: None,
    })
}

/// The paper's falling friction (Eq. 3.6, Table 1 mid-range values).
pub const FALLING: FallingFriction = FallingFriction {
    mu_static: 0.3,
    lambda: 0.8,
    kappa: 0.05,
};

/// The tread contact's nominal load, N.
pub const TREAD_LOAD_N: f64 = 21e3;

/// The tread contact's steady creepage (full slip laterally, with spin).
pub const TREAD_CREEP: Creepage = Creepage {
    x: 0.0048,
    y: -0.054,
    spin_per_m: 0.15,
};

/// The tread contact law (steel, falling friction, default FASTSIM parameters) and its steady
/// creepage.
pub fn tread() -> (ContactLaw<FallingFriction>, Creepage) {
    let material = ContactMaterial::same(&ElasticMaterial::STEEL).unwrap();
    let law = ContactLaw::new(
        &tread_geometry(),
        material,
        TREAD_LOAD_N,
        FALLING,
        FastsimParams::default(),
    )
    .unwrap();
    (law, TREAD_CREEP)
}

/// What forward differences of the force in ξ, η, φ and N cost: the force and four one-sided
/// perturbations (steps 1e-7, relative in N); the sum of their `Fy`, so nothing is optimised
/// away.
pub fn force_and_four_differences(
    law: &ContactLaw<FallingFriction>,
    creep: &Creepage,
    n: f64,
) -> Result<f64> {
    let mut s = law.evaluate(creep, n)?.force.y_n;
    for k in 0..3 {
        let mut g = creep.to_array();
        g[k] += 1e-7;
        s += law.evaluate(&Creepage::from_array(g), n)?.force.y_n;
    }
    Ok(s + law.evaluate(creep, n * (1.0 + 1e-7))?.force.y_n)
}

/// `∂μ/∂γ_j = −μ_s λ e^(−κ/g) (κ/g²) ŝ_j` of the falling law (zero for constant friction) at a
/// creepage `γ = (γx, γy)` without spin, `g = |γ|`, `ŝ = γ/g`.
pub fn friction_slope(friction: &FrictionModel, gamma: [f64; 2]) -> [f64; 2] {
    let g = gamma[0].hypot(gamma[1]);
    match friction {
        FrictionModel::Falling(f) => {
            let d = -f.mu_static * f.lambda * (-f.kappa / g).exp() * f.kappa / (g * g);
            [d * gamma[0] / g, d * gamma[1] / g]
        }
        FrictionModel::Constant(_) => [0.0, 0.0],
    }
}
