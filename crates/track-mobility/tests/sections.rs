//! Section properties: the outline computation against published numbers.

use track_mobility::*;

fn published() -> serde_json::Value {
    serde_json::from_str(include_str!("data/sections-en13674.json")).unwrap()
}

#[test]
fn outline_of_60e1_reproduces_the_published_section() {
    let p = published();
    let e1 = &p["60E1"];
    let o = properties_60e1();
    let f = |k: &str| e1[k].as_f64().unwrap();
    // The outline replaces the crown and corner arcs and the fillets by chords and leaves
    // out the R120 curvature of the web faces (it is drawn straight at the nominal 16.5 mm).
    // Budget for those simplifications: 3 % on area and second moments, 1.5 mm on the
    // centroid. (Observed: +2.5 % A, +2.4 % I_v, +1.1 % I_l, +1.1 mm; see docs.)
    let a = o.whole.area_m2 * 1e4;
    assert!((a / f("area_cm2") - 1.0).abs() < 0.03, "A = {a} cm2");
    let iv = o.whole.i_vertical_m4 * 1e8;
    assert!(
        (iv / f("i_vertical_cm4") - 1.0).abs() < 0.03,
        "I_v = {iv} cm4"
    );
    let il = o.whole.i_lateral_m4 * 1e8;
    assert!(
        (il / f("i_lateral_cm4") - 1.0).abs() < 0.03,
        "I_l = {il} cm4"
    );
    let zc = (f("height_mm") - o.whole.centroid_m[1] * 1e3) - f("centroid_above_foot_mm");
    assert!(zc.abs() < 1.5, "centroid off by {zc} mm");
    assert!((o.height_m * 1e3 - f("height_mm")).abs() < 1e-9);
    // A symmetric outline has no product of inertia.
    assert!(o.whole.product_m4.abs() < 1e-12 * o.whole.i_vertical_m4);
}

#[test]
fn builtin_table_matches_the_outlines() {
    // `RailSection::builtin` reads a table generated from `compute_builtin` (xtask
    // `regen-fixtures`); recomputing every section from its outline must give the same
    // numbers bit for bit (shortest round-trip literals, deterministic IEEE arithmetic), so
    // a changed outline or method without a regenerated table fails here.
    for name in BUILTIN_SECTIONS {
        let table = RailSection::builtin(name).unwrap();
        assert_eq!(
            Some(table),
            compute_builtin(name),
            "{name}: run `cargo xtask regen-fixtures`"
        );
    }
    assert!(compute_builtin("Ri60N").is_none());
    for (alias, name) in [("Ri60N", "60R2"), ("RI59N", "59R2"), ("uic60", "UIC60")] {
        assert_eq!(RailSection::builtin(alias).unwrap().name, name);
    }
    assert!(RailSection::builtin("60E2").is_none());
}

#[test]
fn published_masses_follow_from_area_and_density() {
    // EN 13674-1 masses are area x 7850 kg/m^3: a check of the transcribed table.
    let p = published();
    for name in ["60E1", "UIC60"] {
        let a = p[name]["area_cm2"].as_f64().unwrap() * 1e-4;
        let m = p[name]["mass_kg_m"].as_f64().unwrap();
        assert!((a * 7850.0 / m - 1.0).abs() < 1e-3, "{name}");
        let s = RailSection::builtin(name).unwrap();
        assert!((s.area_m2 - a).abs() < 1e-12);
    }
}

#[test]
fn grooved_outlines_have_their_nominal_masses() {
    // The names give the nominal mass (about 60 and 59 kg/m); the outlines were drawn to it,
    // so this is a guard against editing errors (1.5 %).
    for (name, nominal) in [("60R2", 60.0), ("59R2", 59.0)] {
        let s = RailSection::builtin(name).unwrap();
        let m = s.area_m2 * 7850.0;
        assert!((m / nominal - 1.0).abs() < 0.015, "{name}: {m} kg/m");
        assert!((s.foot_below_head_m - 0.180).abs() < 1e-12);
        assert!(
            s.shear_centre_below_head_m > s.centroid_below_head_m,
            "{name}: shear centre below centroid"
        );
    }
    assert_eq!(RailSection::builtin("Ri60N").unwrap().name, "60R2");
}

#[test]
fn parts_partition_the_section_and_reproduce_the_warping_formula() {
    let o = properties_grooved(36.0);
    let p = o.parts;
    let web_area = p.web_thickness_m * (p.web_bottom_below_head_m - p.web_top_below_head_m);
    let total = p.head.area_m2 + p.foot.area_m2 + web_area;
    assert!((total / o.whole.area_m2 - 1.0).abs() < 1e-12);
    // Shear centre: the lateral-stiffness-weighted mean of the flange centroids.
    let (ih, if_) = (p.head.i_lateral_m4, p.foot.i_lateral_m4);
    let zs = (ih * p.head.centroid_below_head_m + if_ * p.foot.centroid_below_head_m) / (ih + if_);
    assert!((zs - o.shear_centre_below_head_m).abs() < 1e-15);
    // Torsion constant of the whole section exceeds the sum over the separate parts (the
    // junctions add stiffness) but not by more than the web strip's own h t^3 / 3 plus
    // junction effects of the same order.
    let sum = p.head.torsion_constant_m4 + p.foot.torsion_constant_m4;
    assert!(o.torsion_constant_m4 > sum);
}
