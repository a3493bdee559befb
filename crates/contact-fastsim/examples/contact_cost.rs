//! Runs one contact evaluation path a given number of times, for instruction counts:
//! `valgrind --tool=callgrind target/release/examples/contact_cost PATH COUNT` with PATH
//! `plain` (force), `jacobian` (force + exact Jacobian) or `differences` (force + 4 perturbed
//! forces, what forward differences cost); a run with COUNT 0 gives the start-up to subtract.
//! The state is the paper's tread contact of `benches/contact.rs` (docs/performance.md).

use contact_fastsim::*;
use std::hint::black_box;

fn main() -> Result<()> {
    let mut args = std::env::args().skip(1);
    let path = args.next().unwrap_or_else(|| "plain".to_owned());
    let count: usize = args.next().and_then(|c| c.parse().ok()).unwrap_or(1000);
    let material = ContactMaterial::same(&ElasticMaterial::STEEL)?;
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
    let law = ContactLaw::new(&geometry, material, 21e3, friction, FastsimParams::default())?;
    let creep = Creepage {
        x: 0.0048,
        y: -0.054,
        spin_per_m: 0.15,
    };
    let mut sum = 0.0;
    for _ in 0..count {
        sum += match path.as_str() {
            "jacobian" => law.evaluate_with_jacobian(black_box(&creep), 21e3)?.jacobian[1][1],
            "differences" => differences(&law, black_box(&creep), 21e3)?,
            _ => law.evaluate(black_box(&creep), 21e3)?.force.y_n,
        };
    }
    black_box(sum);
    Ok(())
}

/// The force and four one-sided perturbations (ξ, η, φ, N).
fn differences(law: &ContactLaw<FallingFriction>, creep: &Creepage, n: f64) -> Result<f64> {
    let mut s = law.evaluate(creep, n)?.force.y_n;
    for k in 0..3 {
        let mut g = creep.to_array();
        g[k] += 1e-7;
        s += law.evaluate(&Creepage::from_array(g), n)?.force.y_n;
    }
    Ok(s + law.evaluate(creep, n * (1.0 + 1e-7))?.force.y_n)
}
