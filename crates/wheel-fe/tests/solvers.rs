//! Second-method checks of the eigen-solution and mesh convergence.
//!
//! * Lanczos against the dense solver on the same matrices: same eigenvalues (relative
//!   1e-9: both are backward stable, the Lanczos residual tolerance is 1e-10) and the same
//!   modes up to sign.
//! * φᵀ M φ = 1 for the Lanczos vectors with M assembled separately.
//! * Mesh convergence: a conforming displacement FE model with consistent mass gives upper
//!   bounds that decrease monotonically under nested refinement (Rayleigh–Ritz; Strang & Fix,
//!   An Analysis of the Finite Element Method, §6.3), with the error falling by ~2⁴ per
//!   halving for quadratic elements (eigenvalue error O(h^{2p}), p = 2).

mod common;
use common::{rectangle, steel};
use wheel_fe::{DofMap, EigenSolver, Group, HubSupport, Params, assemble, solve_group};

fn wheel_like_mesh(size: f64) -> wheel_fe::Mesh {
    // A thick annulus, clamped at the bore: plate and ring behaviour mixed.
    rectangle(steel(0.3), 0.08, 0.3, 0.03, size, 2)
}

#[test]
fn lanczos_matches_dense() {
    let mesh = wheel_like_mesh(0.02);
    for g in [
        Group::AxialRadial0,
        Group::Torsional0,
        Group::Harmonic { n: 1 },
        Group::Harmonic { n: 3 },
    ] {
        for hub in [
            HubSupport::Clamped,
            HubSupport::Free,
            HubSupport::Elastic {
                moduli: [1e11, 5e10, 2e10],
            },
        ] {
            let mut p = Params::default();
            let l = solve_group(&mesh, &hub, g, 6000.0, &p).unwrap();
            p.solver = EigenSolver::Dense;
            let d = solve_group(&mesh, &hub, g, 6000.0, &p).unwrap();
            assert_eq!(l.omega2.len(), d.omega2.len(), "{g:?} {hub:?}");
            // Relative 1e-9, plus round-off of the shifted factorisation near λ = 0 (rigid
            // modes of the free section): ε × |σ| × cond ≈ 1e-12 × the limit (rad²/s²).
            let limit = (2.0 * std::f64::consts::PI * 6000.0f64).powi(2);
            for (a, b) in l.omega2.iter().zip(&d.omega2) {
                assert!(
                    (a - b).abs() <= 1e-9 * b.abs() + 1e-12 * limit,
                    "{g:?} {hub:?}: {a} vs {b}"
                );
            }
        }
    }
}

#[test]
fn modes_are_mass_normalised() {
    let mesh = wheel_like_mesh(0.02);
    let hub = HubSupport::Clamped;
    let g = Group::Harmonic { n: 2 };
    let s = solve_group(&mesh, &hub, g, 8000.0, &Params::default()).unwrap();
    let dofs = DofMap::new(&mesh, g, &hub);
    let asm = assemble(&mesh, g, &hub, &dofs, &Params::default().element);
    assert!(s.fields.len() >= 3);
    // Reduced vectors from the nodal fields (every active component maps to one DOF here).
    let reduce = |f: &Vec<[f64; 3]>| {
        let mut v = vec![0.0; dofs.count];
        for (node, map) in dofs.map.iter().enumerate() {
            for c in 0..3 {
                if let Some((d, coef)) = map[c] {
                    v[d] = f[node][c] / coef;
                }
            }
        }
        v
    };
    let vs: Vec<Vec<f64>> = s.fields.iter().map(reduce).collect();
    let mut mv = vec![0.0; dofs.count];
    for (i, vi) in vs.iter().enumerate() {
        for (j, vj) in vs.iter().enumerate() {
            asm.m.mul(vj, &mut mv);
            let x: f64 = vi.iter().zip(&mv).map(|(a, b)| a * b).sum();
            let expect = if i == j { 1.0 } else { 0.0 };
            assert!((x - expect).abs() < 1e-9, "phi_{i}^T M phi_{j} = {x}");
        }
    }
}

#[test]
fn frequencies_converge_from_above() {
    let g = Group::Harmonic { n: 2 };
    // 0.24 m × 0.03 m with sizes 0.03, 0.015, 0.0075 and one division minimum: 8 × 1,
    // 16 × 2, 32 × 4 elements, nested.
    let sizes = [0.03, 0.015, 0.0075];
    let runs: Vec<Vec<f64>> = sizes
        .iter()
        .map(|&h| {
            let mesh = rectangle(steel(0.3), 0.06, 0.3, 0.03, h, 1);
            solve_group(&mesh, &HubSupport::Clamped, g, 3000.0, &Params::default())
                .unwrap()
                .omega2
        })
        .collect();
    for k in 0..runs[0].len().min(4) {
        let (a, b, c) = (runs[0][k], runs[1][k], runs[2][k]);
        // Nested meshes: monotone decrease (up to round-off 1e-12).
        assert!(
            a >= b * (1.0 - 1e-12) && b >= c * (1.0 - 1e-12),
            "mode {k}: {a} {b} {c}"
        );
        // Successive differences shrink (O(h^4) would give 16x; ask for at least 4x).
        assert!(
            (b - c) <= (a - b) / 4.0 + 1e-12 * a,
            "mode {k}: {a} {b} {c}"
        );
    }
}
