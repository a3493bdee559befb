//! The section field `wheel-fe` writes into a `squeal-wheel-modal/2` model: at every stored
//! boundary node, the field's wheel-frame motion (`SectionField::locate` and `motion`, no
//! forward offset) equals the point shape `modes_from_axisymmetric` gives when that node is
//! taken as point 0 — a second path through the cylindrical-to-wheel-frame mapping, the
//! edge interpolation and the node search.

use wheel_fe::{Group, Params, Section, solve_section_groups};
use wheel_modal::{AxisymmetricPoint, modes_from_axisymmetric};

#[test]
fn the_boundary_field_at_each_node_is_the_point_shape_there() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/curve18m/wheel-section.json"
    ))
    .unwrap();
    let mut s = Section::from_json_str(&text).unwrap();
    s.mesh.element_size = 0.012;
    s.max_hz = 3000.0;
    let res = solve_section_groups(
        &s,
        &[Group::AxialRadial0, Group::Harmonic { n: 3 }],
        &Params::default(),
        &mut |_| {},
    )
    .unwrap();
    let model = res.wheel_model().unwrap();
    let field = model.section_field().expect("a version 2 model");
    assert!(field.nodes_m.len() >= 5, "{} nodes", field.nodes_m.len());
    let [r0, z0] = field.nominal_point_m;
    let sign = field.axial_sign;
    let mut checked = 0;
    for &[r, z] in &field.nodes_m {
        let p = field.locate([0.0, sign * (z - z0), r - r0]);
        // A middle node off its edge's chord (a curved edge) is not a point of the stored
        // boundary; every end node and every middle node of a straight edge is.
        if p.distance_m > 1e-12 {
            continue;
        }
        checked += 1;
        let ax = res.axisymmetric_modes_at(r, z).unwrap();
        let point = AxisymmetricPoint {
            radius_m: r,
            axial_sign: sign,
        };
        let at_node = modes_from_axisymmetric(&ax, &point).unwrap();
        let scale = at_node
            .iter()
            .flat_map(|m| m.shape)
            .fold(0.0f64, |a, v| a.max(v.abs()));
        for (m, (mode, want)) in model.modes().iter().zip(&at_node).enumerate() {
            let got = field.motion(model.harmonic_field(m).unwrap(), mode, &p);
            for c in 0..6 {
                assert!(
                    (got[c] - want.shape[c]).abs() <= 1e-9 * scale,
                    "node ({r}, {z}) mode {m} component {c}: {} vs {}",
                    got[c],
                    want.shape[c]
                );
            }
        }
    }
    assert!(
        checked >= field.nodes_m.len() / 2,
        "{checked} nodes checked"
    );
}
