//! The axisymmetric converter against rigid-body fields and against a numerical curl of the
//! full 3-D displacement field built from the harmonic definitions.

use proptest::prelude::*;
use squeal_frames::rigid_transfer;
use wheel_modal::{
    AxisymmetricMode, AxisymmetricPoint, Family, Member, Mode, WheelModalError,
    modes_from_axisymmetric,
};

const R: f64 = 0.34;

fn fe(n: u32, amplitude: [f64; 3], d_dr: [f64; 3], d_dz: [f64; 3]) -> AxisymmetricMode {
    AxisymmetricMode {
        frequency_hz: 1000.0,
        damping_ratio: 1e-3,
        nodal_diameters: n,
        family: Family::Other,
        amplitude,
        d_dr,
        d_dz,
    }
}

/// Point-0 shape of the rigid motion (v, w) of the wheel, given at the origin of the
/// section (axle, r = 0, z = 0), in wheel-frame components: `T(r0) [v; w]` with r0 the
/// position of point 0 relative to that origin, `r0 = R z + z0 s y`.
fn rigid_shape(v: [f64; 3], w: [f64; 3], z0: f64, s: f64) -> [f64; 6] {
    let t = rigid_transfer([0.0, z0 * s, R]);
    let q = [v[0], v[1], v[2], w[0], w[1], w[2]];
    std::array::from_fn(|i| (0..6).map(|j| t[i][j] * q[j]).sum())
}

fn assert_shape(got: &Mode, expect: [f64; 6], what: &str) {
    for k in 0..6 {
        // Both sides are a handful of products of O(1) numbers: round-off only.
        assert!(
            (got.shape[k] - expect[k]).abs() < 1e-14,
            "{what}: component {k}: {:?} vs {expect:?}",
            got.shape
        );
    }
}

/// Rigid fields written as harmonics (cylindrical components at the point r = R, z = z0,
/// theta = 0; derivations in the comments), for both signs of the axis.
#[test]
fn rigid_body_fields_give_rigid_body_shapes() {
    let a = 1.7; // translation amplitude
    let om = 0.9; // rotation amplitude
    let z0 = 0.021; // axial position of point 0 in the section
    for s in [1.0, -1.0] {
        let point = AxisymmetricPoint {
            radius_m: R,
            axial_sign: s,
        };
        // e_z at the point is s y, e_r(0) = z, e_th(0) = s x.
        let (ex, ey, ez) = ([s, 0.0, 0.0], [0.0, s, 0.0], [0.0, 0.0, 1.0]);
        let scale = |e: [f64; 3], k: f64| e.map(|c| c * k);

        // Translation a e_z: n = 0, U = (0, 0, a).
        let m =
            modes_from_axisymmetric(&[fe(0, [0.0, 0.0, a], [0.0; 3], [0.0; 3])], &point).unwrap();
        assert_eq!(m.len(), 1);
        assert_eq!(m[0].member, None);
        assert_shape(
            &m[0],
            rigid_shape(scale(ey, a), [0.0; 3], z0, s),
            "axial translation",
        );

        // Rotation om about e_z: u = om e_z x (r e_r + z e_z) = om r e_th: U_th = om r.
        let m = modes_from_axisymmetric(
            &[fe(0, [0.0, om * R, 0.0], [0.0, om, 0.0], [0.0; 3])],
            &point,
        )
        .unwrap();
        assert_shape(
            &m[0],
            rigid_shape([0.0; 3], scale(ey, om), z0, s),
            "rotation about the axle",
        );

        // Translation a e_X with e_X = e_r(0) = cos th e_r - sin th e_th: u_r = a cos th,
        // u_th = -a sin th: the cos member of n = 1 with U = (a, -a, 0). Its sin member is
        // u_r = a sin th, u_th = a cos th: the translation a e_Y, e_Y = e_th(0).
        let m =
            modes_from_axisymmetric(&[fe(1, [a, -a, 0.0], [0.0; 3], [0.0; 3])], &point).unwrap();
        assert_eq!(m.len(), 2);
        assert_eq!(
            (m[0].member, m[1].member),
            (Some(Member::Cos), Some(Member::Sin))
        );
        assert_shape(
            &m[0],
            rigid_shape(scale(ez, a), [0.0; 3], z0, s),
            "translation along e_r(0)",
        );
        assert_shape(
            &m[1],
            rigid_shape(scale(ex, a), [0.0; 3], z0, s),
            "translation along e_th(0)",
        );

        // Rotation om about e_Y = e_th(0) = sin th e_r + cos th e_th, through the section
        // origin: u = om e_Y x (r e_r + z e_z) = om (z cos th e_r - z sin th e_th - r cos th e_z),
        // the cos member of n = 1 with U = om (z, -z, -r): dU/dr = (0, 0, -om),
        // dU/dz = (om, -om, 0). Its sin member (rotated by pi/2 about the axle) is the
        // rotation om e_th(pi/2) = -om e_r(0).
        let m = modes_from_axisymmetric(
            &[fe(
                1,
                [om * z0, -om * z0, -om * R],
                [0.0, 0.0, -om],
                [om, -om, 0.0],
            )],
            &point,
        )
        .unwrap();
        assert_shape(
            &m[0],
            rigid_shape([0.0; 3], scale(ex, om), z0, s),
            "rotation about e_th(0)",
        );
        assert_shape(
            &m[1],
            rigid_shape([0.0; 3], scale(ez, -om), z0, s),
            "rotation about -e_r(0)",
        );
    }
}

/// Quadratic section field `U_c(r, z)` about the point (R, z0): value, d/dr, d/dz, and the
/// three second-order coefficients (rr, rz, zz).
#[derive(Debug, Clone)]
struct SectionField {
    n: u32,
    coef: [[f64; 6]; 3],
}

impl SectionField {
    fn u(&self, r: f64, z: f64, z0: f64) -> [f64; 3] {
        let (dr, dz) = (r - R, z - z0);
        self.coef.map(|c| {
            c[0] + c[1] * dr + c[2] * dz + c[3] * dr * dr + c[4] * dr * dz + c[5] * dz * dz
        })
    }

    fn fe(&self) -> AxisymmetricMode {
        let c = &self.coef;
        fe(
            self.n,
            [c[0][0], c[1][0], c[2][0]],
            [c[0][1], c[1][1], c[2][1]],
            [c[0][2], c[1][2], c[2][2]],
        )
    }

    /// The 3-D displacement, wheel-frame components, at the wheel-frame point `x` (relative
    /// to point 0), of the given member; straight from the definitions of docs/design.md and the
    /// brief, with the section origin at `-R z - z0 s y`.
    fn displacement(&self, member: Option<Member>, x: [f64; 3], z0: f64, s: f64) -> [f64; 3] {
        let d = [x[0], x[1] + z0 * s, x[2] + R];
        let z = s * d[1];
        let r = (d[0] * d[0] + d[2] * d[2]).sqrt();
        // e_r(th) = cos th e_r(0) + sin th e_th(0), e_r(0) = z, e_th(0) = s x.
        let th = (s * d[0]).atan2(d[2]);
        let e_r = [s * th.sin(), 0.0, th.cos()];
        let e_th = [s * th.cos(), 0.0, -th.sin()];
        let e_z = [0.0, s, 0.0];
        let u = self.u(r, z, z0);
        let nth = f64::from(self.n) * th;
        let (gr, gt, gz) = match member {
            Some(Member::Cos) => (nth.cos(), nth.sin(), nth.cos()),
            Some(Member::Sin) => (nth.sin(), -nth.cos(), nth.sin()),
            None => (1.0, 1.0, 1.0),
        };
        std::array::from_fn(|k| u[0] * gr * e_r[k] + u[1] * gt * e_th[k] + u[2] * gz * e_z[k])
    }

    /// Point-0 shape by central differences: displacement and half the Cartesian curl.
    fn numerical_shape(&self, member: Option<Member>, z0: f64, s: f64, h: f64) -> [f64; 6] {
        let du = |j: usize| -> [f64; 3] {
            let mut xp = [0.0; 3];
            let mut xm = [0.0; 3];
            xp[j] = h;
            xm[j] = -h;
            let (p, m) = (
                self.displacement(member, xp, z0, s),
                self.displacement(member, xm, z0, s),
            );
            std::array::from_fn(|k| (p[k] - m[k]) / (2.0 * h))
        };
        let (dx, dy, dz) = (du(0), du(1), du(2)); // d u / d x_j
        let u0 = self.displacement(member, [0.0; 3], z0, s);
        [
            u0[0],
            u0[1],
            u0[2],
            0.5 * (dy[2] - dz[1]),
            0.5 * (dz[0] - dx[2]),
            0.5 * (dx[1] - dy[0]),
        ]
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn shapes_match_numerical_curl_of_the_3d_field(
        n in 0u32..5,
        coef in prop::array::uniform3(prop::array::uniform6(-1.0f64..1.0)),
        z0 in -0.05f64..0.05,
        negative_axis in any::<bool>(),
    ) {
        let s = if negative_axis { -1.0 } else { 1.0 };
        let field = SectionField { n, coef };
        let point = AxisymmetricPoint { radius_m: R, axial_sign: s };
        let modes = modes_from_axisymmetric(&[field.fe()], &point).unwrap();
        let members: Vec<Option<Member>> = if n == 0 { vec![None] } else { vec![Some(Member::Cos), Some(Member::Sin)] };
        prop_assert_eq!(modes.len(), members.len());
        // Central differences, h = 1e-5 m: truncation h^2/6 |u'''| with |u'''| up to about
        // ((n + 2)/R)^3 |U| ~ 5e3 for n = 4 gives < 1e-7; round-off eps |u| / h ~ 1e-10.
        // Rotations are O(|U|/R) ~ 10, displacements are evaluated exactly (1e-14).
        let h = 1e-5;
        for (mode, member) in modes.iter().zip(members) {
            prop_assert_eq!(mode.member, member);
            let num = field.numerical_shape(member, z0, s, h);
            for k in 0..6 {
                let tol = if k < 3 { 1e-13 } else { 1e-6 };
                prop_assert!((mode.shape[k] - num[k]).abs() < tol,
                    "n = {}, member {:?}, s = {}, component {}: {} vs numerical {}", n, member, s, k, mode.shape[k], num[k]);
            }
        }
    }
}

#[test]
fn converter_output_is_a_valid_model_with_complete_pairs() {
    let modes = modes_from_axisymmetric(
        &[
            fe(0, [1.0, 0.0, 0.5], [0.1; 3], [0.2; 3]),
            fe(2, [0.3, 0.2, 1.0], [0.5; 3], [-0.5; 3]),
        ],
        &AxisymmetricPoint {
            radius_m: R,
            axial_sign: -1.0,
        },
    )
    .unwrap();
    assert_eq!(modes.len(), 3);
    assert!(wheel_modal::WheelModel::new("fe", "test", modes).is_ok());
}

#[test]
fn converter_rejects_bad_input_naming_the_field() {
    let point = AxisymmetricPoint {
        radius_m: R,
        axial_sign: 1.0,
    };
    let good = fe(1, [1.0; 3], [0.0; 3], [0.0; 3]);
    let field_of =
        |modes: &[AxisymmetricMode], p: &AxisymmetricPoint| match modes_from_axisymmetric(modes, p)
        {
            Err(WheelModalError::AxisymmetricField { mode, field, .. }) => {
                format!("{mode}:{field}")
            }
            Err(WheelModalError::Argument { field, .. }) => field.to_string(),
            other => panic!("expected an error, got {other:?}"),
        };
    let mut bad = good;
    bad.frequency_hz = 0.0;
    assert_eq!(field_of(&[good, bad], &point), "1:frequency_hz");
    bad = good;
    bad.damping_ratio = 1.0;
    assert_eq!(field_of(&[bad], &point), "0:damping_ratio");
    bad = good;
    bad.d_dz[1] = f64::NAN;
    assert_eq!(field_of(&[bad], &point), "0:d_dz[1]");
    bad = good;
    bad.amplitude[2] = f64::INFINITY;
    assert_eq!(field_of(&[bad], &point), "0:amplitude[2]");
    assert_eq!(
        field_of(
            &[good],
            &AxisymmetricPoint {
                radius_m: 0.0,
                axial_sign: 1.0
            }
        ),
        "point.radius_m"
    );
    // 340 "m": a radius in mm.
    let mm = AxisymmetricPoint {
        radius_m: 340.0,
        axial_sign: 1.0,
    };
    assert_eq!(field_of(&[good], &mm), "point.radius_m");
    assert_eq!(
        field_of(
            &[good],
            &AxisymmetricPoint {
                radius_m: R,
                axial_sign: 0.5
            }
        ),
        "point.axial_sign"
    );
    let msg = modes_from_axisymmetric(&[bad], &point)
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("amplitude[2]") && msg.contains("inf") && msg.contains("finite"),
        "{msg}"
    );
}
