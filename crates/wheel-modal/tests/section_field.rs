//! Contact shapes from the FE field (`squeal-wheel-modal/2`) against rigid transfer and
//! against the harmonic field written out independently: a 3-D basis built by rotating
//! point 0's radial direction about the axle, and the sin member defined as the cos member
//! rotated by pi/(2n).

use std::f64::consts::FRAC_PI_2;
use std::path::PathBuf;

use squeal_frames::ContactPoint;
use wheel_modal::{
    ContactModes, ContactShapes, Family, HarmonicField, Member, Mode, SCHEMA_V2, SectionField,
    WheelModalError, WheelModel,
};

const R0: f64 = 0.34;
const Z0: f64 = 0.058;
/// The flange back face of the synthetic section, z = Z0 + 40 mm.
const ZF: f64 = Z0 + 0.040;

/// Linear fields in (r, z): `value_c = a_c + b_c (r - R0) / 1 cm + c_c (z - Z0) / 1 cm`
/// (the quadratic edge interpolation reproduces them exactly).
#[derive(Clone, Copy)]
struct Linear([[f64; 3]; 3]);

impl Linear {
    fn of(seed: f64) -> Self {
        let c = |k: f64| 0.1 * (seed * 1.7 + k * 2.3).sin();
        Self([
            [c(1.0), c(2.0), c(3.0)],
            [c(4.0), c(5.0), c(6.0)],
            [c(7.0), c(8.0), c(9.0)],
        ])
    }
    fn at(&self, [r, z]: [f64; 2]) -> [f64; 3] {
        let [a, b, c] = self.0;
        std::array::from_fn(|k| a[k] + b[k] * (r - R0) / 0.01 + c[k] * (z - Z0) / 0.01)
    }
}

/// Boundary of the synthetic section: the tread r = R0 from 20 mm before point 0 to the
/// flange back at ZF, then the flange back face z = ZF up to r = R0 + 20 mm; nodes every
/// 2 mm, point 0 an end node (nodes placed from exact offsets so that it is exactly (R0, Z0)).
fn boundary() -> (Vec<[f64; 2]>, Vec<[usize; 3]>) {
    let mut nodes: Vec<[f64; 2]> = (0..=30)
        .map(|k| [R0, Z0 + 0.002 * (f64::from(k) - 10.0)])
        .collect();
    nodes[30][1] = ZF;
    nodes.extend((1..=10).map(|j| [R0 + 0.002 * f64::from(j), ZF]));
    let edges = (0..20).map(|e| [2 * e, 2 * e + 1, 2 * e + 2]).collect();
    (nodes, edges)
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Cylindrical components of the cos member at the FE angle `th`: `(u, w)`.
fn cos_member(n: f64, th: f64, u: [f64; 3], w: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let (s, c) = (n * th).sin_cos();
    (
        [u[0] * c, u[1] * s, u[2] * c],
        [w[0] * s, w[1] * c, w[2] * s],
    )
}

/// The wheel-frame motion `[ux uy uz rx ry rz]` of a member at the wheel-frame angle `phi`
/// (forward arc / radius), written out independently of the crate.
fn expected_motion(
    n: u32,
    member: Option<Member>,
    s: f64,
    u: [f64; 3],
    w: [f64; 3],
    phi: f64,
) -> [f64; 6] {
    let th = s * phi;
    let nf = f64::from(n);
    let (uc, wc) = match member {
        None => (u, w),
        Some(Member::Cos) => cos_member(nf, th, u, w),
        // The cos member rotated about the axle by pi/(2n).
        Some(Member::Sin) => cos_member(nf, th - FRAC_PI_2 / nf, u, w),
    };
    // Axle e_z = s y; e_r(th) is point 0's radial direction (+z) rotated about the axle by th
    // (Rodrigues, axis perpendicular to +z); e_th = e_z x e_r.
    let ez = [0.0, s, 0.0];
    let z = [0.0, 0.0, 1.0];
    let ez_x_z = cross(ez, z);
    let er: [f64; 3] = std::array::from_fn(|i| z[i] * th.cos() + ez_x_z[i] * th.sin());
    let et = cross(ez, er);
    let vec = |c: [f64; 3]| -> [f64; 3] {
        std::array::from_fn(|i| c[0] * er[i] + c[1] * et[i] + c[2] * ez[i])
    };
    let (a, b) = (vec(uc), vec(wc));
    [a[0], a[1], a[2], b[0], b[1], b[2]]
}

/// Contact DOFs (longitudinal, lateral, normal, spin) of a motion in a contact's axes.
fn in_contact_axes(angle: f64, q: [f64; 6]) -> [f64; 4] {
    let ax = ContactPoint::new([0.0; 3], angle).axes();
    let dot = |a: [f64; 3], v: &[f64]| a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
    [
        dot(ax[0], &q[..3]),
        dot(ax[1], &q[..3]),
        dot(ax[2], &q[..3]),
        dot(ax[2], &q[3..]),
    ]
}

const HARMONICS: [u32; 5] = [0, 1, 2, 3, 5];

/// A model with harmonics n of [`HARMONICS`] (both members for n >= 1), the given axial
/// sign, point-0 shapes from [`expected_motion`] at phi = 0, and its section field.
fn model(s: f64) -> WheelModel {
    let (nodes, edges) = boundary();
    let mut modes = Vec::new();
    let mut harmonics = Vec::new();
    for (h, &n) in HARMONICS.iter().enumerate() {
        let (uf, wf) = (Linear::of(h as f64), Linear::of(10.0 + h as f64));
        let members: &[Option<Member>] = if n == 0 {
            &[None]
        } else {
            &[Some(Member::Cos), Some(Member::Sin)]
        };
        let first = modes.len();
        for &member in members {
            modes.push(Mode {
                frequency_hz: 500.0 * f64::from(h as u32 + 1),
                damping_ratio: 0.01,
                family: Family::Axial,
                nodal_diameters: n,
                member,
                shape: expected_motion(n, member, s, uf.at([R0, Z0]), wf.at([R0, Z0]), 0.0),
            });
        }
        harmonics.push(HarmonicField {
            modes: (first..modes.len()).collect(),
            displacement: nodes.iter().map(|&p| uf.at(p)).collect(),
            rotation: nodes.iter().map(|&p| wf.at(p)).collect(),
        });
    }
    let field = SectionField {
        axial_sign: s,
        nominal_point_m: [R0, Z0],
        nodes_m: nodes,
        edges,
        harmonics,
    };
    WheelModel::new("synthetic", "test", modes)
        .unwrap()
        .with_section_field(field)
        .unwrap()
}

#[test]
fn field_equals_rigid_transfer_at_the_nominal_point() {
    for s in [1.0, -1.0] {
        let model = model(s);
        assert_eq!(ContactShapes::best_for(&model), ContactShapes::Field);
        for angle in [0.0, 0.05, -1.2] {
            let contacts = [ContactPoint::new([0.0; 3], angle)];
            let rigid = ContactModes::new(&model, &contacts).unwrap();
            let field = ContactModes::with_shapes(&model, &contacts, ContactShapes::Field).unwrap();
            for (a, b) in rigid.modes().iter().zip(field.modes()) {
                for (x, y) in a.shape.iter().zip(&b.shape) {
                    assert!((x - y).abs() <= 1e-9 * x.abs().max(1e-3), "{x} vs {y}");
                }
            }
        }
    }
}

#[test]
fn offset_contacts_follow_cos_n_phi_and_sin_n_phi() {
    for s in [1.0, -1.0] {
        let model = model(s);
        // On the tread (lateral and forward offsets) and on the flange back face.
        // (axial, radial) section offsets from point 0 on the tread and on the flange back.
        for (dz, z) in [(0.0, 0.0), (-0.0073, 0.0), (0.004, 0.0), (0.040, 0.0104)] {
            let y = s * dz;
            // The section point of the contact lies on the boundary: the nearest point is itself.
            let section = [R0 + z, Z0 + s * y];
            for x in [0.0, 0.0201, -0.035, 0.0501] {
                let phi = x / section[0];
                for angle in [0.0, -1.19] {
                    let contacts = [
                        ContactPoint::new([x, y, z], angle),
                        ContactPoint::new([0.0, 0.0, 0.0], 0.05),
                    ];
                    let cm =
                        ContactModes::with_shapes(&model, &contacts, ContactShapes::Field).unwrap();
                    for (m, (mode, got)) in model.modes().iter().zip(cm.modes()).enumerate() {
                        assert!(model.harmonic_field(m).is_some());
                        let h = HARMONICS
                            .iter()
                            .position(|&n| n == mode.nodal_diameters)
                            .unwrap();
                        let (uf, wf) = (Linear::of(h as f64), Linear::of(10.0 + h as f64));
                        let q = expected_motion(
                            mode.nodal_diameters,
                            mode.member,
                            s,
                            uf.at(section),
                            wf.at(section),
                            phi,
                        );
                        let want = in_contact_axes(angle, q);
                        for d in 0..4 {
                            assert!(
                                (got.shape[d] - want[d]).abs() <= 1e-12,
                                "s {s} y {y} z {z} x {x} mode {m} dof {d}: {} vs {}",
                                got.shape[d],
                                want[d]
                            );
                        }
                        // The second contact, at point 0, keeps the point-0 shape.
                        let at0 = in_contact_axes(0.05, mode.shape);
                        for d in 0..4 {
                            assert!((got.shape[4 + d] - at0[d]).abs() <= 1e-12);
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn rigid_transfer_overstates_the_cos_member_by_one_over_cos_n_phi() {
    // The example: 50 mm ahead on the tread, the lateral DOF of a cos member.
    let model = model(1.0);
    let x = 0.050;
    let contacts = [ContactPoint::new([x, 0.0, 0.0], 0.0)];
    let rigid = ContactModes::new(&model, &contacts).unwrap();
    let field = ContactModes::with_shapes(&model, &contacts, ContactShapes::Field).unwrap();
    for (mode, (r, f)) in model
        .modes()
        .iter()
        .zip(rigid.modes().iter().zip(field.modes()))
    {
        if mode.member == Some(Member::Cos) {
            let n = f64::from(mode.nodal_diameters);
            let ratio = r.shape[1] / f.shape[1];
            assert!(
                (ratio * (n * x / R0).cos() - 1.0).abs() < 1e-12,
                "n {n}: {ratio}"
            );
        }
    }
}

/// The same JSON tree, every number equal to within one ulp (`f64::EPSILON` relative).
fn assert_within_an_ulp(a: &serde_json::Value, b: &serde_json::Value, path: &str) {
    use serde_json::Value;
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= f64::EPSILON * x.abs(),
                "{path}: {x} vs {y}"
            );
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{path}");
            for (i, (p, q)) in x.iter().zip(y).enumerate() {
                assert_within_an_ulp(p, q, &format!("{path}[{i}]"));
            }
        }
        (Value::Object(x), Value::Object(y)) => {
            assert!(x.keys().eq(y.keys()), "{path}");
            for (k, p) in x {
                assert_within_an_ulp(p, &y[k], &format!("{path}.{k}"));
            }
        }
        _ => assert_eq!(a, b, "{path}"),
    }
}

#[test]
fn version_2_round_trips_and_version_1_still_reads() {
    let model = model(-1.0);
    let text = model.to_json_string();
    assert!(text.contains(&format!("\"schema\": \"{SCHEMA_V2}\"")));
    // Through a JSON value the model comes back bit for bit; through text, serde_json's
    // default float parser (no `float_roundtrip`) may land one ulp off a 17-digit number.
    assert_eq!(
        WheelModel::from_json_value(&model.to_json_value()).unwrap(),
        model
    );
    let back = WheelModel::from_json_str(&text).unwrap();
    assert_within_an_ulp(&back.to_json_value(), &model.to_json_value(), "");
    let path = std::env::temp_dir().join(format!("wheel-modal-v2-{}.json", std::process::id()));
    model.write_to_path(&path).unwrap();
    let from_file = WheelModel::from_path(&path).unwrap();
    std::fs::remove_file(&path).unwrap();
    assert_within_an_ulp(&from_file.to_json_value(), &model.to_json_value(), "");

    let v1 = WheelModel::from_path(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/example-wheel.json"),
    )
    .unwrap();
    assert!(v1.section_field().is_none());
    assert_eq!(ContactShapes::best_for(&v1), ContactShapes::Rigid);
    let contacts = [ContactPoint::new([0.05, 0.04, 0.01], -1.2)];
    assert!(ContactModes::new(&v1, &contacts).is_ok());
    let e = ContactModes::with_shapes(&v1, &contacts, ContactShapes::Field).unwrap_err();
    assert!(matches!(e, WheelModalError::SectionField { .. }), "{e}");
}

#[test]
fn the_version_and_the_field_rules_are_checked() {
    let model = model(1.0);
    let mut v: serde_json::Value = serde_json::from_str(&model.to_json_string()).unwrap();
    let as_v1 = {
        let mut w = v.clone();
        w["schema"] = "squeal-wheel-modal/1".into();
        w
    };
    assert!(
        WheelModel::from_json_value(&as_v1)
            .unwrap_err()
            .to_string()
            .contains("section_field")
    );
    // A field that does not give the point-0 shape.
    v["section_field"]["harmonics"][1]["displacement"][10][2] = 0.5.into();
    let msg = WheelModel::from_json_value(&v).unwrap_err().to_string();
    assert!(msg.contains("nominal point"), "{msg}");
    // A pair split over two fields.
    let mut w: serde_json::Value = serde_json::from_str(&model.to_json_string()).unwrap();
    w["section_field"]["harmonics"][1]["modes"] = serde_json::json!([1]);
    assert!(WheelModel::from_json_value(&w).is_err());
    // A contact far from the stored boundary.
    let far = [ContactPoint::new([0.0, -0.05, 0.0], 0.0)];
    let e = ContactModes::with_shapes(&model, &far, ContactShapes::Field).unwrap_err();
    assert!(
        e.to_string().contains("from the nearest stored boundary"),
        "{e}"
    );
}

#[test]
fn the_18_m_wheel_fixture_carries_a_consistent_field() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/curve18m");
    for file in ["wheel.json", "wheel-outer.json"] {
        let model = WheelModel::from_path(&root.join(file)).unwrap();
        assert_eq!(
            ContactShapes::best_for(&model),
            ContactShapes::Field,
            "{file}"
        );
        let contacts = [
            ContactPoint::new([0.0; 3], 0.05),
            ContactPoint::new([0.0; 3], -1.2),
        ];
        let rigid = ContactModes::new(&model, &contacts).unwrap();
        let field = ContactModes::with_shapes(&model, &contacts, ContactShapes::Field).unwrap();
        let scale = rigid
            .modes()
            .iter()
            .flat_map(|m| m.shape)
            .fold(0.0f64, |a, v| a.max(v.abs()));
        for (a, b) in rigid.modes().iter().zip(field.modes()) {
            for (x, y) in a.shape.iter().zip(&b.shape) {
                assert!((x - y).abs() <= 1e-9 * scale, "{file}: {x} vs {y}");
            }
        }
    }
}
