//! The exact Jacobian of `ContactLaw::evaluate_with_jacobian` against independent references:
//! central differences of `ContactLaw::evaluate` over stick, partial slip, the saturation
//! edge and full slip (both variants, both bounds, constant and falling friction, two
//! ellipses); closed forms in full slip and in the linear (stick) limit; and the
//! frequency-domain linearisation K, H at steady states.

mod common;

use contact_fastsim::*;

/// The constant friction, equal to the falling law's static value.
const MU: f64 = common::FALLING.mu_static;

fn frictions() -> [FrictionModel; 2] {
    [
        FrictionModel::Constant(ConstantFriction { mu: MU }),
        FrictionModel::Falling(common::FALLING),
    ]
}

fn geometries() -> [ContactGeometry; 2] {
    [
        // The paper's tread contact (a < b).
        common::tread_geometry(),
        // A long flange-like ellipse (a > b).
        ContactGeometry::SemiAxes {
            a_m: 8e-3,
            b_m: 3e-3,
        },
    ]
}

fn law(
    geometry: &ContactGeometry,
    friction: FrictionModel,
    variant: FastsimVariant,
    bound: TractionBound,
    n: f64,
) -> ContactLaw<FrictionModel> {
    let material = ContactMaterial::same(&ElasticMaterial::STEEL).unwrap();
    let params = FastsimParams {
        variant,
        bound,
        ..FastsimParams::default()
    };
    ContactLaw::new(geometry, material, n, friction, params).unwrap()
}

/// Every combination of the tests: both ellipses, frictions, variants and bounds, named.
fn every_law(n: f64) -> Vec<(ContactLaw<FrictionModel>, String)> {
    let mut laws = Vec::new();
    for geometry in geometries() {
        for friction in frictions() {
            for variant in [FastsimVariant::Kalker, FastsimVariant::Blended] {
                for bound in [TractionBound::Parabolic, TractionBound::Elliptic] {
                    let what = format!("{geometry:?} {friction:?} {variant:?} {bound:?}");
                    laws.push((law(&geometry, friction, variant, bound, n), what));
                }
            }
        }
    }
    laws
}

/// Column scales: the saturation creepages `μN/(G c² C11)`, `μN/(G c² C22)`,
/// `μN/(G c³ C23)` (c² = ab) and the load N; row scales μN, μN, μN a.
fn scales(law: &ContactLaw<FrictionModel>, n: f64) -> ([f64; 4], [f64; 3]) {
    let h = law.hertz(n).unwrap();
    let c2 = h.semi_axis_a_m * h.semi_axis_b_m;
    let t = MU * n / ElasticMaterial::STEEL.shear_modulus();
    let c = law.coefficients();
    (
        [
            t / (c2 * c.c11),
            t / (c2 * c.c22),
            t / (c2 * c2.sqrt() * c.c23),
            n,
        ],
        [MU * n, MU * n, MU * n * h.semi_axis_a_m],
    )
}

fn force(law: &ContactLaw<FrictionModel>, x: [f64; 4]) -> [f64; 3] {
    let creep = Creepage::from_array([x[0], x[1], x[2]]);
    law.evaluate(&creep, x[3]).unwrap().force.to_array()
}

fn jacobian(law: &ContactLaw<FrictionModel>, x: [f64; 4]) -> [[f64; 4]; 3] {
    let creep = Creepage::from_array([x[0], x[1], x[2]]);
    law.evaluate_with_jacobian(&creep, x[3]).unwrap().jacobian
}

/// Compares the Jacobian at `x` with central differences of steps `steps`; returns the number
/// of entries and how many needed the step-variation term of the tolerance.
fn check_against_differences(
    law: &ContactLaw<FrictionModel>,
    x: [f64; 4],
    steps: [f64; 4],
    base_tolerance: f64,
    what: &str,
) -> (usize, usize) {
    let (cols, rows) = scales(law, x[3]);
    let j = jacobian(law, x);
    let (mut entries, mut kinked) = (0, 0);
    for c in 0..4 {
        let h = steps[c];
        let (mut up, mut down) = (x, x);
        up[c] += h;
        down[c] -= h;
        let (fu, fd) = (force(law, up), force(law, down));
        let (ju, jd) = (jacobian(law, up), jacobian(law, down));
        for r in 0..3 {
            let fd_slope = (fu[r] - fd[r]) / (2.0 * h);
            // F is continuous and piecewise smooth (an element switching between stick and
            // slip is a slope jump), so the central difference is exactly the mean of the
            // true slope over [x − h, x + h]: it differs from the slope at x by at most the
            // slope's variation over the step, estimated by the Jacobian at both ends (a
            // wrong Jacobian that is smooth over the step cannot hide behind this term).
            // Besides: round-off of F (a sum of nx·ny = 1600 terms, ≲ 40 ε relative) over
            // the step h ≥ 1e-5 of the column scale gives ≤ 1e-9 of the entry's scale, and
            // the O(h²) truncation ≈ (h/scale)²/6 ≈ 2e-11; `base_tolerance` covers both.
            let variation = (ju[r][c] - j[r][c]).abs().max((jd[r][c] - j[r][c]).abs());
            let base = base_tolerance * rows[r] / cols[c];
            let err = (fd_slope - j[r][c]).abs();
            assert!(
                err <= base + variation,
                "{what}: x {x:?}, d F{r}/d x{c}: exact {} vs differences {fd_slope} \
                 (error {err:e}, base {base:e}, variation {variation:e})",
                j[r][c]
            );
            entries += 1;
            if err > base {
                kinked += 1;
            }
        }
    }
    (entries, kinked)
}

#[test]
fn jacobian_matches_central_differences_over_the_creep_curve() {
    let n = 2e4;
    // Directions in units of the saturation creepages, and multiples from stick (0.02) over
    // partial slip to just below and above the saturation of the universal curve at u = 3
    // (and of the blend weight at f = 3), and deep full slip.
    let directions = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.3, -1.0, 0.5],
        [1.0, 0.6, -0.4],
        [-0.2, 0.1, 1.0],
    ];
    let multiples = [0.02, 0.4, 1.0, 2.9, 3.1, 8.0];
    let (mut entries, mut kinked) = (0, 0);
    for (law, what) in every_law(n) {
        let (cols, _) = scales(&law, n);
        for d in directions {
            for u in multiples {
                let x = [
                    u * d[0] * cols[0],
                    u * d[1] * cols[1],
                    u * d[2] * cols[2],
                    n,
                ];
                let steps: [f64; 4] = std::array::from_fn(|c| 1e-5 * x[c].abs().max(cols[c]));
                let (e, k) = check_against_differences(&law, x, steps, 1e-8, &what);
                entries += e;
                kinked += k;
            }
        }
    }
    // The variation term is for the rare step that straddles an element's stick/slip switch
    // (some 1600 elements switching over ~3 saturation scales: a step of 2e-5 of the scale
    // meets one with probability ~1e-2). Far more would mean the Jacobian itself is noisy.
    assert!(
        kinked * 20 < entries,
        "{kinked} of {entries} entries needed the variation term"
    );
}

#[test]
fn state_is_the_plain_evaluation_bit_for_bit() {
    let n = 2e4;
    for friction in frictions() {
        let law = law(
            &geometries()[0],
            friction,
            FastsimVariant::Blended,
            TractionBound::Parabolic,
            n,
        );
        let creep = common::TREAD_CREEP;
        let plain = law.evaluate(&creep, n).unwrap();
        let with = law.evaluate_with_jacobian(&creep, n).unwrap();
        assert_eq!(plain, with.state);
    }
}

#[test]
fn full_slip_jacobian_is_the_closed_form() {
    // Blended variant deep in full slip without spin: every element slides on the bound
    // opposite to the creepage, F = −μ N_d ŝ with N_d ∝ N the discrete bound integral, so
    // ∂F/∂γ = −(|F|/|γ|)(I − ŝŝᵀ) − (|F|/μ) ŝ ∂μ/∂γᵀ and ∂F/∂N = F/N (μ does not depend on N
    // without spin); only round-off (~1e-13 relative) separates the two.
    let n = 2e4;
    let gamma = [0.02f64, -0.05];
    let g = gamma[0].hypot(gamma[1]);
    let s = [gamma[0] / g, gamma[1] / g];
    for friction in frictions() {
        for bound in [TractionBound::Parabolic, TractionBound::Elliptic] {
            let law = law(
                &geometries()[0],
                friction,
                FastsimVariant::Blended,
                bound,
                n,
            );
            let creep = Creepage {
                x: gamma[0],
                y: gamma[1],
                spin_per_m: 0.0,
            };
            let r = law.evaluate_with_jacobian(&creep, n).unwrap();
            let f = r.state.force.to_array();
            let mag = f[0].hypot(f[1]);
            let mu = r.state.mu;
            let dmu = common::friction_slope(&friction, gamma);
            for i in 0..2 {
                for j in 0..2 {
                    let delta = if i == j { 1.0 } else { 0.0 };
                    let exact = -(mag / g) * (delta - s[i] * s[j]) - (mag / mu) * s[i] * dmu[j];
                    let got = r.jacobian[i][j];
                    assert!(
                        (got - exact).abs() < 1e-11 * mag / g,
                        "{friction:?} {bound:?} dF{i}/dγ{j}: {got} vs {exact}"
                    );
                }
                let got = r.jacobian[i][3];
                assert!(
                    (got - f[i] / n).abs() < 1e-12 * mu,
                    "{friction:?} {bound:?} dF{i}/dN: {got} vs {}",
                    f[i] / n
                );
            }
        }
    }
}

#[test]
fn stick_jacobian_is_linear_in_creepage_and_scales_with_the_patch() {
    // Kalker's variant with constant friction far below saturation: every element sticks, F
    // is linear in γ, so ∂F/∂γ_j = F/γ_j for a single creepage; and F scales with the patch
    // as Kalker's linear theory, G c² C11 ξ ∝ N^(2/3) and G c³ C23 φ ∝ N (a, b ∝ N^(1/3), the
    // discrete grid scales with the patch), so ∂F/∂N = (2/3) F/N and F/N. Round-off only.
    let n = 2e4;
    let law = law(
        &geometries()[0],
        frictions()[0],
        FastsimVariant::Kalker,
        TractionBound::Parabolic,
        n,
    );
    let (cols, _) = scales(&law, n);
    let xi = 1e-3 * cols[0];
    let r = law
        .evaluate_with_jacobian(&Creepage::from_array([xi, 0.0, 0.0]), n)
        .unwrap();
    let fx = r.state.force.x_n;
    assert!((r.jacobian[0][0] - fx / xi).abs() < 1e-12 * (fx / xi).abs());
    assert!((r.jacobian[0][3] - 2.0 / 3.0 * fx / n).abs() < 1e-12 * (fx / n).abs());
    let phi = 1e-3 * cols[2];
    let r = law
        .evaluate_with_jacobian(&Creepage::from_array([0.0, 0.0, phi]), n)
        .unwrap();
    let fy = r.state.force.y_n;
    assert!((r.jacobian[1][2] - fy / phi).abs() < 1e-12 * (fy / phi).abs());
    assert!((r.jacobian[1][3] - fy / n).abs() < 1e-12 * (fy / n).abs());
}

#[test]
fn exact_linearisation_agrees_with_the_frequency_domain_one() {
    // `linearise` differences with steps 1e-4 of the saturation scales (and of N): its error
    // is O(h²) ≲ 1e-8 relative where F is smooth, and where a step straddles an element's
    // stick/slip switch it is the mean slope over the step, within the Jacobian's variation
    // over that step (estimated at both ends, as in the test above).
    let (n, v0) = (2e4, 2.75);
    let states = [
        // The paper's tread state (full slip laterally, with spin).
        common::TREAD_CREEP.to_array(),
        // Partial slip.
        [4e-4, -1e-3, 0.3],
    ];
    for (law, what) in every_law(n) {
        let (cols, rows) = scales(&law, n);
        for state in states {
            let creep = Creepage::from_array(state);
            let lin = law.linearise(&creep, n, v0).unwrap();
            let exact = law
                .evaluate_with_jacobian(&creep, n)
                .unwrap()
                .linearisation(v0)
                .unwrap();
            assert_eq!(exact.state, lin.state);
            let x = [state[0], state[1], state[2], n];
            for c in 0..4 {
                // The steps `linearise` takes.
                let h = 1e-4 * if c < 3 { x[c].abs().max(cols[c]) } else { n };
                let (mut up, mut down) = (x, x);
                up[c] += h;
                down[c] -= h;
                let (ju, jd, j) = (jacobian(&law, up), jacobian(&law, down), jacobian(&law, x));
                for r in 0..3 {
                    let (fd, ex) = if c < 3 {
                        (lin.k[r][c], exact.k[r][c])
                    } else {
                        (lin.h[r], exact.h[r])
                    };
                    let unit = if c < 3 { v0 } else { -1.0 };
                    let variation =
                        (ju[r][c] - j[r][c]).abs().max((jd[r][c] - j[r][c]).abs()) / unit.abs();
                    let base = 1e-7 * rows[r] / cols[c] / unit.abs();
                    assert!(
                        (fd - ex).abs() <= base + variation,
                        "{what} {state:?} entry \
                         ({r}, {c}): linearise {fd} vs exact {ex}"
                    );
                }
            }
        }
    }
}
