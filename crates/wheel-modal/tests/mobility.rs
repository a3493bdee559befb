//! Mobility synthesis at point 0 and at the contact points: analytic single-mode values,
//! a direct dynamic-stiffness solve of a physical system, reciprocity, passivity, rigid
//! transfer identities and the fast contact evaluation against the slow path.

// Exact float equalities in this file are intended: they compare values that are equal by
// construction (one multiplication, a copy, or the same sum in the same order).
#![allow(clippy::float_cmp)]

use std::f64::consts::PI;

use faer::linalg::solvers::Solve;
use faer::{Mat, Side};
use num_complex::Complex64;
use proptest::prelude::*;
use squeal_frames::{CONTACT_DOFS, ContactPoint, Mat6, congruence};
use wheel_modal::{
    ContactMatrix, ContactModes, Family, Member, Mode, PointMobility, WheelModalError, WheelModel,
};

const EPS: f64 = f64::EPSILON;

fn mode(frequency_hz: f64, damping_ratio: f64, shape: [f64; 6]) -> Mode {
    Mode {
        frequency_hz,
        damping_ratio,
        family: Family::Other,
        nodal_diameters: 0,
        member: None,
        shape,
    }
}

fn zero8() -> ContactMatrix {
    [[Complex64::new(0.0, 0.0); 8]; 8]
}

/// The modal factor written out independently of the crate: `i w / (w_m^2 - w^2 + 2 i z w_m w)`.
fn h(omega: f64, m: &Mode) -> Complex64 {
    let wm = 2.0 * PI * m.frequency_hz;
    Complex64::new(0.0, omega)
        / Complex64::new(wm * wm - omega * omega, 2.0 * m.damping_ratio * wm * omega)
}

// ---------------------------------------------------------------- single mode, analytic

#[test]
fn single_mode_peak_bandwidth_and_asymptotes() {
    // One lateral mode: phi_y = 0.2 m/sqrt(kg) (modal mass 25 kg), 1420 Hz, zeta = 1e-3.
    let (f, zeta, phi) = (1420.0, 1e-3, 0.2);
    let model = WheelModel::new(
        "1 mode",
        "test",
        vec![mode(f, zeta, [0.0, phi, 0.0, 0.0, 0.0, 0.0])],
    )
    .unwrap();
    let pm = PointMobility::new(&model);
    let wn = 2.0 * PI * f;
    let yy = |w: f64| pm.at(w).unwrap()[1][1];

    // At w_n: Y = i w_n phi^2 / (2 i zeta w_n^2) = phi^2 / (2 zeta w_n), real. The
    // denominator's real part is w_n^2 - w_n^2 = 0 exactly, so only a few roundings remain.
    let peak = phi * phi / (2.0 * zeta * wn);
    let y = yy(wn);
    assert!((y.re - peak).abs() < 8.0 * EPS * peak, "{y} vs {peak}");
    assert!(y.im.abs() < 8.0 * EPS * peak);

    // |Y|^2 = phi^4 / ((w_n^2/w - w)^2 + (2 zeta w_n)^2): the peak is at w_n and the
    // half-power points solve w_n^2/w - w = -+ 2 zeta w_n exactly, at
    // w = w_n (sqrt(1 + zeta^2) -+ zeta), so their distance is exactly 2 zeta w_n.
    for w in [
        wn * ((1.0 + zeta * zeta).sqrt() - zeta),
        wn * ((1.0 + zeta * zeta).sqrt() + zeta),
    ] {
        let ratio = yy(w).norm_sqr() / (peak * peak);
        // The subtraction w_n^2/w - w loses digits in proportion to 1/(2 zeta) = 500.
        assert!((ratio - 0.5).abs() < 1e-11, "half-power ratio {ratio}");
    }
    for w in [wn * 0.999, wn * 1.001] {
        assert!(yy(w).norm() < peak);
    }

    // Low frequency: stiffness-like, Y ~ i w phi^2 / w_n^2 with a relative error of
    // about (w/w_n)^2 + 2 zeta w/w_n = 2e-7 at w = 1e-4 w_n.
    let w = 1e-4 * wn;
    let low = Complex64::new(0.0, w * phi * phi / (wn * wn));
    assert!((yy(w) - low).norm() < 1e-6 * low.norm());
    // High frequency: mass-like, Y ~ phi^2 / (i w) = -i phi^2 / w, same relative error.
    let w = 1e4 * wn;
    let high = Complex64::new(0.0, -phi * phi / w);
    assert!((yy(w) - high).norm() < 1e-6 * high.norm());

    // Only the lateral entry is excited.
    let y0 = pm.at(wn).unwrap();
    for i in 0..6 {
        for j in 0..6 {
            if (i, j) != (1, 1) {
                assert_eq!(y0[i][j], Complex64::new(0.0, 0.0));
            }
        }
    }
    // Negative frequency gives the complex conjugate.
    assert_eq!(pm.at(-0.7 * wn).unwrap()[1][1], yy(0.7 * wn).conj());
}

// ------------------------------------------------- second method: direct solve of M, K, C

/// A 6-DOF body on springs at point 0: diagonal mass (kg and kg m^2), stiffness K = A A^T +
/// k0 I, Rayleigh damping C = alpha M + beta K (classically damped, so the modal sum with
/// zeta_m = alpha / (2 w_m) + beta w_m / 2 is exact).
struct Physical {
    m: [f64; 6],
    k: [[f64; 6]; 6],
    alpha: f64,
    beta: f64,
}

impl Physical {
    fn new(a: &[f64]) -> Self {
        let m = [120.0, 90.0, 150.0, 2.0, 3.5, 1.2];
        let mut k = [[0.0; 6]; 6];
        for i in 0..6 {
            for j in 0..6 {
                k[i][j] = 2e8 * (0..6).map(|l| a[6 * i + l] * a[6 * j + l]).sum::<f64>();
            }
            k[i][i] += 5e7;
        }
        Self {
            m,
            k,
            alpha: 8.0,
            beta: 2e-7,
        }
    }

    /// Modes from faer's symmetric eigensolver on M^-1/2 K M^-1/2, mass-normalised.
    fn modes(&self) -> Vec<Mode> {
        let a = Mat::<f64>::from_fn(6, 6, |i, j| self.k[i][j] / (self.m[i] * self.m[j]).sqrt());
        let evd = a.self_adjoint_eigen(Side::Lower).unwrap();
        let s = evd.S().column_vector();
        let u = evd.U();
        (0..6)
            .map(|c| {
                let wm = s[c].sqrt();
                let zeta = self.alpha / (2.0 * wm) + self.beta * wm / 2.0;
                mode(
                    wm / (2.0 * PI),
                    zeta,
                    std::array::from_fn(|i| u[(i, c)] / self.m[i].sqrt()),
                )
            })
            .collect()
    }

    /// `i w (K - w^2 M + i w C)^-1` by LU.
    fn mobility(&self, w: f64) -> Mat6<Complex64> {
        let d = Mat::<Complex64>::from_fn(6, 6, |i, j| {
            let mij = if i == j { self.m[i] } else { 0.0 };
            let c = self.alpha * mij + self.beta * self.k[i][j];
            Complex64::new(self.k[i][j] - w * w * mij, w * c)
        });
        let mut x = Mat::<Complex64>::identity(6, 6);
        d.partial_piv_lu().solve_in_place(x.as_mut());
        std::array::from_fn(|i| std::array::from_fn(|j| Complex64::new(0.0, w) * x[(i, j)]))
    }
}

fn max_abs(y: &Mat6<Complex64>) -> f64 {
    y.iter().flatten().map(|v| v.norm()).fold(0.0, f64::max)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn modal_sum_equals_direct_solve_of_the_physical_system(
        a in prop::collection::vec(-1.0f64..1.0, 36),
        f_rel in 0.2f64..2.0,
        at_resonance in any::<bool>(),
        which in 0usize..6,
    ) {
        let sys = Physical::new(&a);
        let modes = sys.modes();
        let w = if at_resonance { 2.0 * PI * modes[which].frequency_hz } else { f_rel * 2.0 * PI * modes[3].frequency_hz };
        let model = WheelModel::new("physical", "test", modes).unwrap();
        let y = PointMobility::new(&model).at(w).unwrap();
        let direct = sys.mobility(w);
        // Both are backward stable; their difference is of order eps times the condition
        // of the dynamic stiffness, <= 1/(2 zeta_min) ~ 1e3 at a resonance, times the
        // spread of the eigenvalues (< 1e3 here): 1e-9 of the largest entry covers it with
        // a margin, and any error of formula (sign, factor 2, i w) is of order 1.
        let scale = max_abs(&direct);
        for i in 0..6 { for j in 0..6 {
            prop_assert!((y[i][j] - direct[i][j]).norm() < 1e-9 * scale, "({i},{j}): {} vs {}", y[i][j], direct[i][j]);
        }}
    }
}

#[test]
fn residual_flexibility_stands_for_the_truncated_modes() {
    let a: Vec<f64> = (0..36)
        .map(|i| ((i * 37 % 17) as f64 / 8.0) - 1.0)
        .collect();
    let sys = Physical::new(&a);
    let mut modes = sys.modes();
    // Drop the two highest modes and keep them as residual flexibility sum phi phi^T / w^2.
    let dropped = modes.split_off(4);
    let c: Mat6<f64> = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            dropped
                .iter()
                .map(|m| m.shape[i] * m.shape[j] / (2.0 * PI * m.frequency_hz).powi(2))
                .sum()
        })
    });
    let truncated = WheelModel::new("kept", "test", modes).unwrap();
    let with_residual = truncated.clone().with_residual_flexibility(c).unwrap();
    let w_d = 2.0 * PI * dropped[0].frequency_hz;
    let w = 0.1 * w_d;
    let direct = sys.mobility(w);
    let y_trunc = PointMobility::new(&truncated).at(w).unwrap();
    let y_res = PointMobility::new(&with_residual).at(w).unwrap();
    // Each dropped term is i w phi phi^T / w_d^2 / (1 - r^2 + 2 i zeta r), r = w / w_d <= 0.1,
    // so the residual term misses it by a relative r^2 + 2 zeta r (+ higher order) < 0.011 +
    // 2 zeta_d r; allow 1.2 x that bound of the residual term's size.
    let zeta_max = dropped.iter().map(|m| m.damping_ratio).fold(0.0, f64::max);
    let bound = 1.2
        * (0.01 + 2.0 * zeta_max * 0.1)
        * w
        * c.iter().flatten().map(|v| v.abs()).fold(0.0, f64::max);
    let mut err_trunc: f64 = 0.0;
    for i in 0..6 {
        for j in 0..6 {
            let e = (y_res[i][j] - direct[i][j]).norm();
            assert!(
                e < bound + 1e-9 * max_abs(&direct),
                "({i},{j}): {e} > {bound}"
            );
            err_trunc = err_trunc.max((y_trunc[i][j] - direct[i][j]).norm());
        }
    }
    // Without the residual the error is the whole quasi-static term: far larger.
    assert!(err_trunc > 20.0 * bound, "{err_trunc} vs {bound}");
    // And i w C is exactly what is added.
    for i in 0..6 {
        for j in 0..6 {
            let added = y_res[i][j] - y_trunc[i][j];
            assert!(
                (added - Complex64::new(0.0, w * c[i][j])).norm()
                    < 4.0 * EPS * y_res[i][j].norm().max(w * c[i][j].abs())
            );
        }
    }
}

// ------------------------------------------------------------- random models (proptest)

/// A random model: 1-79 entries (so that the evaluation sees several blocks of 32 poles), each either an n = 0 mode or a (cos, sin) pair; some with
/// a random positive semidefinite residual flexibility.
fn random_model() -> impl Strategy<Value = WheelModel> {
    let entry = (
        10.0f64..6000.0,
        1e-4f64..0.3,
        prop::array::uniform6(-1.0f64..1.0),
        prop::array::uniform6(-1.0f64..1.0),
        any::<bool>(),
        1u32..8,
    );
    (
        prop::collection::vec(entry, 1..80),
        prop::option::of(prop::collection::vec(-1.0f64..1.0, 36)),
    )
        .prop_map(|(entries, residual)| {
            let mut modes = Vec::new();
            for (f, z, s1, s2, pair, n) in entries {
                if pair {
                    for (member, shape) in [(Member::Cos, s1), (Member::Sin, s2)] {
                        modes.push(Mode {
                            frequency_hz: f,
                            damping_ratio: z,
                            family: Family::Axial,
                            nodal_diameters: n,
                            member: Some(member),
                            shape,
                        });
                    }
                } else {
                    modes.push(mode(f, z, s1));
                }
            }
            let model = WheelModel::new("random", "proptest", modes).unwrap();
            match residual {
                None => model,
                Some(b) => {
                    let c = std::array::from_fn(|i| {
                        std::array::from_fn(|j| {
                            1e-9 * (0..6).map(|l| b[6 * i + l] * b[6 * j + l]).sum::<f64>()
                        })
                    });
                    model.with_residual_flexibility(c).unwrap()
                }
            }
        })
}

fn random_contact() -> impl Strategy<Value = ContactPoint> {
    (prop::array::uniform3(-0.06f64..0.06), -1.4f64..1.4).prop_map(|(p, t)| ContactPoint::new(p, t))
}

/// Smallest eigenvalue of the real part of the top-left n x n block (faer).
fn min_eig_re(y: &ContactMatrix, n: usize) -> f64 {
    let re = Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (y[i][j].re + y[j][i].re));
    re.self_adjoint_eigenvalues(Side::Lower).unwrap()[0]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn point_mobility_is_reciprocal_and_passive(model in random_model(), f in 1.0f64..8000.0) {
        let w = 2.0 * PI * f;
        let y = PointMobility::new(&model).at(w).unwrap();
        let mut y8 = zero8();
        for i in 0..6 { for j in 0..6 { y8[i][j] = y[i][j]; } }
        // Re Y = sum_m Re(h_m) phi phi^T with Re h_m >= 0: positive semidefinite. Summing
        // M rank-one terms in floating point errs by at most about (M + few) eps times the
        // sum of their norms, which is the trace of Re Y; faer's eigenvalues add a few eps
        // x ||Re Y|| <= trace. Hence the bound (M + 16) x 4 eps x trace.
        let trace: f64 = (0..6).map(|i| y[i][i].re).sum();
        let tol = (model.modes().len() as f64 + 16.0) * 4.0 * EPS * trace;
        for i in 0..6 {
            prop_assert!(y[i][i].re >= -tol, "Re Y_{i}{i} = {}", y[i][i].re);
            for j in 0..6 { prop_assert_eq!(y[i][j], y[j][i]); }
        }
        prop_assert!(min_eig_re(&y8, 6) >= -tol, "min eig {}", min_eig_re(&y8, 6));
    }

    #[test]
    fn contact_mobility_equals_slow_path_and_is_passive(
        model in random_model(),
        c1 in random_contact(),
        c2 in random_contact(),
        two in any::<bool>(),
        f in 1.0f64..8000.0,
    ) {
        let w = 2.0 * PI * f;
        let contacts: Vec<ContactPoint> = if two { vec![c1, c2] } else { vec![c1] };
        let cm = ContactModes::new(&model, &contacts).unwrap();
        let mut fast = zero8();
        cm.mobility(w, &mut fast).unwrap();

        // Slow path: 6x6 at point 0, then S_k Y_0 S_l^T by squeal-frames.
        let y0 = PointMobility::new(&model).at(w).unwrap();
        let sel: Vec<_> = contacts.iter().map(ContactPoint::selector).collect();
        // Error scale of entry (i, j): sum over terms of |h| (|S_i| |phi|)(|S_j| |phi|) and
        // the same for w C; both paths add O(modes + 12) roundings of that size.
        let abs_row = |k: usize, i: usize, v: &[f64; 6]| -> f64 { (0..6).map(|a| sel[k][i][a].abs() * v[a].abs()).sum() };
        let n = 4 * contacts.len();
        for k in 0..contacts.len() { for l in 0..contacts.len() {
            let block = congruence(&sel[k], &y0, &sel[l]);
            for i in 0..4 { for j in 0..4 {
                let mut scale: f64 = model.modes().iter().map(|m| h(w, m).norm() * abs_row(k, i, &m.shape) * abs_row(l, j, &m.shape)).sum();
                if let Some(c) = model.residual_flexibility() {
                    scale += w * (0..6).map(|a| sel[k][i][a].abs() * (0..6).map(|b| c[a][b].abs() * sel[l][j][b].abs()).sum::<f64>()).sum::<f64>();
                }
                let tol = (4.0 * model.modes().len() as f64 + 64.0) * EPS * scale;
                let got = fast[4 * k + i][4 * l + j];
                prop_assert!((got - block[i][j]).norm() <= tol, "contacts ({k},{l}) entry ({i},{j}): {} vs {}", got, block[i][j]);
            }}
        }}
        // Outside the 4 nc block: zero.
        for i in 0..8 { for j in 0..8 {
            if i >= n || j >= n { prop_assert_eq!(fast[i][j], Complex64::new(0.0, 0.0)); }
            prop_assert_eq!(fast[i][j], fast[j][i]);
        }}
        // Passivity: Re of every driving point >= 0 and Re Y positive semidefinite.
        let trace: f64 = (0..n).map(|i| fast[i][i].re).sum();
        // As for the point mobility, plus the transfer's rounding (S has entries <= 1).
        let tol = (model.modes().len() as f64 + 16.0) * 8.0 * EPS * trace;
        for i in 0..n { prop_assert!(fast[i][i].re >= -tol); }
        prop_assert!(min_eig_re(&fast, n) >= -tol, "min eig {} (trace {trace})", min_eig_re(&fast, n));
    }

    #[test]
    fn two_contact_matrix_has_the_one_contact_matrices_on_its_diagonal(
        model in random_model(), c1 in random_contact(), c2 in random_contact(), f in 1.0f64..8000.0,
    ) {
        let w = 2.0 * PI * f;
        let eval = |c: &[ContactPoint]| { let mut y = zero8(); ContactModes::new(&model, c).unwrap().mobility(w, &mut y).unwrap(); y };
        let both = eval(&[c1, c2]);
        let one = eval(&[c1]);
        let two = eval(&[c2]);
        // Same products summed in the same order: equal to the last rounding.
        for i in 0..4 { for j in 0..4 {
            prop_assert!((both[i][j] - one[i][j]).norm() <= 4.0 * EPS * one[i][j].norm().max(1e-300));
            prop_assert!((both[4 + i][4 + j] - two[i][j]).norm() <= 4.0 * EPS * two[i][j].norm().max(1e-300));
        }}
    }

    /// The Laplace form on the imaginary axis is the frequency-domain mobility (to the
    /// rounding of the two evaluations), and off the axis it is the modal sum over every
    /// mode (no pole sharing), s ψψᵀ/(s² + 2ζω_m s + ω_m²) [+ s C].
    #[test]
    fn mobility_at_complex_frequency_continues_the_mobility(
        model in random_model(), c1 in random_contact(), c2 in random_contact(), two in any::<bool>(),
        f in 1.0f64..8000.0, growth in -0.05f64..0.05,
    ) {
        let w = 2.0 * PI * f;
        let contacts: Vec<ContactPoint> = if two { vec![c1, c2] } else { vec![c1] };
        let cm = ContactModes::new(&model, &contacts).unwrap();
        let n = 4 * contacts.len();
        let mut on_axis = zero8();
        cm.mobility(w, &mut on_axis).unwrap();
        let mut laplace = zero8();
        cm.mobility_at(Complex64::new(0.0, w), &mut laplace).unwrap();
        let s = Complex64::new(growth * w, w);
        let mut off_axis = zero8();
        cm.mobility_at(s, &mut off_axis).unwrap();
        let residual = cm.residual_flexibility();
        for i in 0..n { for j in 0..n {
            let scale: f64 = cm.modes().iter().map(|m| {
                let hs = s / (s * s + 2.0 * m.damping_ratio * m.omega_rad_s * s + m.omega_rad_s * m.omega_rad_s);
                let hw = Complex64::new(0.0, w) / (m.omega_rad_s * m.omega_rad_s - w * w + Complex64::new(0.0, 2.0 * m.damping_ratio * m.omega_rad_s * w));
                (hs.norm() + hw.norm()) * (m.shape[i] * m.shape[j]).abs()
            }).sum::<f64>() + residual.map_or(0.0, |c| s.norm() * c[i][j].abs());
            let tol = (8.0 * model.modes().len() as f64 + 64.0) * EPS * scale;
            prop_assert!((laplace[i][j] - on_axis[i][j]).norm() <= tol, "({i},{j}) at s = i w: {} vs {}", laplace[i][j], on_axis[i][j]);
            let direct: Complex64 = cm.modes().iter().map(|m| {
                s * m.shape[i] * m.shape[j] / (s * s + 2.0 * m.damping_ratio * m.omega_rad_s * s + m.omega_rad_s * m.omega_rad_s)
            }).sum::<Complex64>() + residual.map_or(Complex64::new(0.0, 0.0), |c| s * c[i][j]);
            prop_assert!((off_axis[i][j] - direct).norm() <= tol, "({i},{j}) at s = {s}: {} vs {direct}", off_axis[i][j]);
        }}
    }

    #[test]
    fn grid_evaluation_equals_pointwise(model in random_model(), c1 in random_contact(), fs in prop::collection::vec(1.0f64..8000.0, 1..8)) {
        let ws: Vec<f64> = fs.iter().map(|f| 2.0 * PI * f).collect();
        let cm = ContactModes::new(&model, &[c1]).unwrap();
        let pm = PointMobility::new(&model);
        let grid = cm.on_grid(&ws).unwrap();
        let grid0 = pm.on_grid(&ws).unwrap();
        for (k, &w) in ws.iter().enumerate() {
            let mut y = zero8();
            cm.mobility(w, &mut y).unwrap();
            prop_assert_eq!(grid[k], y);
            prop_assert_eq!(grid0[k], pm.at(w).unwrap());
        }
    }
}

// ------------------------------------------------------------------ transfer identities

#[test]
fn zero_offset_and_angle_is_the_point_mobility_restricted_to_the_contact_dofs() {
    let model = WheelModel::new(
        "two modes",
        "test",
        vec![
            mode(900.0, 0.01, [0.1, -0.3, 0.2, 1.0, -2.0, 0.5]),
            mode(2100.0, 0.002, [0.05, 0.2, -0.1, 0.3, 0.7, -1.1]),
        ],
    )
    .unwrap();
    let w = 2.0 * PI * 1000.0;
    let y0 = PointMobility::new(&model).at(w).unwrap();
    let mut y = zero8();
    ContactModes::new(&model, &[ContactPoint::new([0.0; 3], 0.0)])
        .unwrap()
        .mobility(w, &mut y)
        .unwrap();
    for (i, &a) in CONTACT_DOFS.iter().enumerate() {
        for (j, &b) in CONTACT_DOFS.iter().enumerate() {
            // Identity selector: the same two terms, summed in the same order.
            assert!((y[i][j] - y0[a][b]).norm() <= 2.0 * EPS * y0[a][b].norm());
        }
    }
}

#[test]
fn a_pure_rotation_transfers_as_omega_cross_r_in_the_contact_axes() {
    // A mode whose point-0 shape is a pure rotation w; at r the translation is w x r, and the
    // contact DOFs are its components on x_k, y_k, z_k plus the rotation about z_k.
    let wv = [0.7, -1.3, 2.1];
    let model = WheelModel::new(
        "rotation",
        "test",
        vec![mode(1500.0, 0.01, [0.0, 0.0, 0.0, wv[0], wv[1], wv[2]])],
    )
    .unwrap();
    let r = [0.0501, 0.0402, 0.0104];
    let t = (-68.0f64).to_radians();
    let cm = ContactModes::new(&model, &[ContactPoint::new(r, t)]).unwrap();
    let v = [
        wv[1] * r[2] - wv[2] * r[1],
        wv[2] * r[0] - wv[0] * r[2],
        wv[0] * r[1] - wv[1] * r[0],
    ];
    let (st, ct) = t.sin_cos();
    let expect = [
        v[0],
        ct * v[1] + st * v[2],
        -st * v[1] + ct * v[2],
        -st * wv[1] + ct * wv[2],
    ];
    let psi = cm.modes()[0].shape;
    for k in 0..4 {
        assert!((psi[k] - expect[k]).abs() < 1e-15, "{psi:?} vs {expect:?}");
    }
    assert!(psi[4..].iter().all(|&x| x == 0.0));
    // And the mobility is h psi psi^T.
    let w = 2.0 * PI * 1400.0;
    let mut y = zero8();
    cm.mobility(w, &mut y).unwrap();
    let hm = h(w, &model.modes()[0]);
    for i in 0..4 {
        for j in 0..4 {
            let e = hm * (expect[i] * expect[j]);
            assert!(
                (y[i][j] - e).norm()
                    <= 1e-14 * hm.norm() * expect[i].abs().max(1e-3) * expect[j].abs().max(1e-3)
            );
        }
    }
}

#[test]
fn modal_form_and_poles_of_degenerate_pairs() {
    let pair = |member, shape| Mode {
        frequency_hz: 1420.0,
        damping_ratio: 0.002,
        family: Family::Axial,
        nodal_diameters: 2,
        member: Some(member),
        shape,
    };
    let model = WheelModel::new(
        "pair + 1",
        "test",
        vec![
            pair(Member::Cos, [0.0, 0.3, 0.1, 1.0, 0.0, 0.0]),
            pair(Member::Sin, [0.2, 0.0, 0.0, 0.0, -0.8, 0.4]),
            mode(530.0, 0.01, [0.1; 6]),
        ],
    )
    .unwrap();
    let cm = ContactModes::new(
        &model,
        &[
            ContactPoint::new([0.0, -0.004, 0.0], 0.05),
            ContactPoint::new([0.05, 0.04, 0.01], -1.2),
        ],
    )
    .unwrap();
    assert_eq!(
        (cm.contacts(), cm.dofs(), cm.poles(), cm.modes().len()),
        (2, 8, 2, 3)
    );
    // The modal form reproduces the mobility: sum_m h_m psi psi^T.
    let w = 2.0 * PI * 1500.0;
    let mut y = zero8();
    cm.mobility(w, &mut y).unwrap();
    for i in 0..8 {
        for j in 0..8 {
            let mut sum = Complex64::new(0.0, 0.0);
            let mut scale = 0.0;
            for (m, cs) in model.modes().iter().zip(cm.modes()) {
                assert!((cs.omega_rad_s - 2.0 * PI * m.frequency_hz).abs() <= EPS * cs.omega_rad_s);
                assert_eq!(cs.damping_ratio, m.damping_ratio);
                sum += h(w, m) * (cs.shape[i] * cs.shape[j]);
                scale += h(w, m).norm() * (cs.shape[i] * cs.shape[j]).abs();
            }
            assert!((y[i][j] - sum).norm() <= 16.0 * EPS * scale);
        }
    }
}

// -------------------------------------------------------------------------- errors

#[test]
fn evaluation_errors() {
    let undamped = WheelModel::new(
        "undamped",
        "test",
        vec![mode(1000.0, 0.02, [0.1; 6]), mode(1270.0, 0.0, [0.1; 6])],
    )
    .unwrap();
    let pm = PointMobility::new(&undamped);
    let cm = ContactModes::new(&undamped, &[ContactPoint::new([0.0; 3], 0.0)]).unwrap();
    let w = 2.0 * PI * 1270.0;
    let mut y = zero8();
    for err in [pm.at(w).unwrap_err(), cm.mobility(w, &mut y).unwrap_err()] {
        match err {
            WheelModalError::UndampedResonance {
                mode, frequency_hz, ..
            } => {
                assert_eq!((mode, frequency_hz), (1, 1270.0));
            }
            other => panic!("{other}"),
        }
    }
    // Next to the pole the mobility is large but finite.
    assert!(pm.at(w * (1.0 + 1e-9)).unwrap()[0][0].is_finite());
    for bad in [f64::NAN, f64::INFINITY, 2e9] {
        assert!(matches!(
            pm.at(bad),
            Err(WheelModalError::Argument {
                field: "omega_rad_s",
                ..
            })
        ));
        assert!(matches!(
            cm.mobility(bad, &mut y),
            Err(WheelModalError::Argument {
                field: "omega_rad_s",
                ..
            })
        ));
    }
    let p = ContactPoint::new([0.0; 3], 0.0);
    assert!(matches!(
        ContactModes::new(&undamped, &[]),
        Err(WheelModalError::ContactCount { count: 0 })
    ));
    assert!(matches!(
        ContactModes::new(&undamped, &[p, p, p]),
        Err(WheelModalError::ContactCount { count: 3 })
    ));
    let e = ContactModes::new(
        &undamped,
        &[p, ContactPoint::new([0.0, f64::NAN, 0.0], 0.0)],
    )
    .unwrap_err();
    assert!(
        matches!(
            e,
            WheelModalError::ContactField {
                contact: 1,
                field: "position_m[1]",
                ..
            }
        ),
        "{e}"
    );
    // Table 1's flange-back position in mm passed as m.
    let mm = ContactPoint::new([50.1, 40.2, 10.4], 0.0);
    let e = ContactModes::new(&undamped, &[p, mm]).unwrap_err();
    assert!(
        matches!(
            e,
            WheelModalError::ContactField {
                contact: 1,
                field: "position_m[0]",
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("< 1 m"), "{e}");
    let e =
        ContactModes::new(&undamped, &[ContactPoint::new([0.0; 3], f64::INFINITY)]).unwrap_err();
    assert!(
        matches!(
            e,
            WheelModalError::ContactField {
                contact: 0,
                field: "angle_rad",
                ..
            }
        ),
        "{e}"
    );
}
