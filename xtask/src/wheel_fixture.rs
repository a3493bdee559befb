//! The resilient wheel of the 18 m curve: `fixtures/curve18m/wheel.json` from
//! `fixtures/curve18m/wheel-section.json` and a tuning of the rubber (shear modulus and
//! Poisson's ratio) and of the tyre depth, done here by code, so that three modes of the
//! axisymmetric FE model fall at the wheel modes the paper names (Sect. 2: "rubber
//! parameters have been tuned to match identified modes"):
//!
//! | paper | FE mode (family, n) |
//! |---|---|
//! | 1270 Hz | radial, n = 3 (tyre in-plane bending on the rubber) |
//! | 1420 Hz | axial, n = 3 (tyre out-of-plane bending on the rubber) |
//! | 2480 Hz | axial, n = 4 |
//!
//! Each target is the lowest mode of its (family, n). The tuning is a Newton iteration on
//! the logarithms of the three frequencies with a forward-difference Jacobian; it stops
//! when every frequency is within 0.05 % of its target. The reasons for the choice of modes
//! and every dimension: fixtures/curve18m/wheel-README.md.

use std::path::Path;

use anyhow::{Context, Result, bail};
use wheel_fe::{
    Family, GeometrySpec, Group, Params, SectionFile, solve_section, solve_section_groups,
};

const SECTION: &str = "fixtures/curve18m/wheel-section.json";
/// The inner (left) wheel, flange towards wheel +y, as the section file describes it.
const OUTPUT: &str = "fixtures/curve18m/wheel.json";
/// The outer (right) wheel: the same wheel mirrored, flange towards wheel −y
/// (`axial_sign` −1), so that one frame serves both wheels of the axle (docs/design.md,
/// "Frames, DOFs and signs").
const OUTPUT_OUTER: &str = "fixtures/curve18m/wheel-outer.json";

/// (family, n, target Hz) of the tuned modes.
const TARGETS: [(Family, u32, f64); 3] = [
    (Family::Radial, 3, 1270.0),
    (Family::Axial, 3, 1420.0),
    (Family::Axial, 4, 2480.0),
];

/// Relative tolerance of the tuning on each frequency.
const TUNE_TOLERANCE: f64 = 5e-4;

/// Relative tolerance of `verify` on frequencies and on the tuned parameters: the tuning is
/// deterministic on one machine; across machines the sparse factorisation and the eigen
/// solver round differently (~1e-12), amplified by the Newton stop (the iterate may
/// stop one step earlier or later inside the 5e-4 band), so 1e-3 relative is allowed.
const VERIFY_FREQUENCY: f64 = 1e-3;

/// Tuned values: rubber shear modulus (Pa), rubber Poisson's ratio, tyre depth (mm).
#[derive(Debug, Clone, Copy)]
struct Tuning {
    shear_pa: f64,
    poisson: f64,
    tyre_depth_mm: f64,
}

fn apply(file: &SectionFile, t: &Tuning) -> Result<SectionFile> {
    let mut f = file.clone();
    let rubber_name = match &f.geometry {
        GeometrySpec::ResilientWheel(d) => d
            .region_materials
            .get("rubber")
            .cloned()
            .context("no rubber region")?,
        _ => bail!("{SECTION}: the tuning needs a `resilient_wheel` geometry"),
    };
    let rubber = f
        .materials
        .get_mut(&rubber_name)
        .context("rubber material missing")?;
    rubber.shear_modulus_pa = Some(t.shear_pa);
    rubber.young_pa = None;
    rubber.poisson = t.poisson;
    if let GeometrySpec::ResilientWheel(d) = &mut f.geometry {
        d.tyre_depth_mm = t.tyre_depth_mm;
    }
    Ok(f)
}

fn initial(file: &SectionFile) -> Result<Tuning> {
    let GeometrySpec::ResilientWheel(d) = &file.geometry else {
        bail!("{SECTION}: needs a `resilient_wheel` geometry")
    };
    let rubber = &file.materials[d
        .region_materials
        .get("rubber")
        .context("no rubber region")?];
    Ok(Tuning {
        shear_pa: rubber
            .shear_modulus_pa
            .context("rubber: give shear_modulus_pa")?,
        poisson: rubber.poisson,
        tyre_depth_mm: d.tyre_depth_mm,
    })
}

/// Frequencies (Hz) of the three target modes for a tuning.
fn target_frequencies(file: &SectionFile, t: &Tuning) -> Result<[f64; 3]> {
    let section = apply(file, t)?.to_section()?;
    let groups = [Group::Harmonic { n: 3 }, Group::Harmonic { n: 4 }];
    let res = solve_section_groups(&section, &groups, &Params::default(), &mut |_| {})?;
    let mut out = [0.0; 3];
    for (k, (family, n, _)) in TARGETS.iter().enumerate() {
        out[k] = res
            .modes
            .iter()
            .filter(|m| m.family == *family && m.nodal_diameters == *n)
            .map(|m| m.frequency_hz)
            .fold(f64::INFINITY, f64::min);
        if !out[k].is_finite() {
            bail!("no {family:?} mode with n = {n} below the frequency limit");
        }
    }
    Ok(out)
}

fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(a);
    if d.abs() < 1e-300 {
        return None;
    }
    let mut x = [0.0; 3];
    for c in 0..3 {
        let mut m = a;
        for r in 0..3 {
            m[r][c] = b[r];
        }
        x[c] = det(m) / d;
    }
    Some(x)
}

/// Parameters in the Newton space: (ln G, ν, ln tyre depth), bounded.
fn to_vec(t: &Tuning) -> [f64; 3] {
    [t.shear_pa.ln(), t.poisson, t.tyre_depth_mm.ln()]
}
fn from_vec(x: [f64; 3]) -> Tuning {
    Tuning {
        shear_pa: x[0].exp().clamp(0.5e6, 50e6),
        poisson: x[1].clamp(0.45, 0.4995),
        tyre_depth_mm: x[2].exp().clamp(35.0, 65.0),
    }
}

fn tune(file: &SectionFile) -> Result<(Tuning, [f64; 3])> {
    let mut t = initial(file)?;
    let steps = [0.02, 0.002, 0.02];
    for _ in 0..12 {
        let f = target_frequencies(file, &t)?;
        let r: [f64; 3] = std::array::from_fn(|k| (f[k] / TARGETS[k].2).ln());
        if r.iter().all(|v| v.abs() < TUNE_TOLERANCE) {
            return Ok((t, f));
        }
        let x = to_vec(&t);
        let mut jac = [[0.0; 3]; 3];
        for p in 0..3 {
            let mut xp = x;
            xp[p] += steps[p];
            let tp = from_vec(xp);
            let fp = target_frequencies(file, &tp)?;
            let dx = to_vec(&tp)[p] - x[p];
            for k in 0..3 {
                jac[k][p] = ((fp[k] / TARGETS[k].2).ln() - r[k]) / dx;
            }
        }
        let dx = solve3(jac, r.map(|v| -v)).context("tuning: singular Jacobian")?;
        t = from_vec(std::array::from_fn(|p| x[p] + dx[p]));
    }
    bail!("tuning did not converge within 12 Newton steps")
}

/// The inner and the outer wheel's modal models (JSON), the tuning and the tuned frequencies.
fn generate(root: &Path) -> Result<([String; 2], Tuning, [f64; 3])> {
    let path = root.join(SECTION);
    let text =
        std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let file = SectionFile::from_json_str(&text)?;
    let (t, f) = tune(&file)?;
    let tuned = apply(&file, &t)?;
    let mut section = tuned.to_section()?;
    section.source = format!(
        "{}; tuned by xtask wheel_fixture: rubber shear modulus {:.4} MPa, rubber Poisson ratio {:.5}, tyre depth {:.3} mm; tuned modes {:.1} Hz (radial n=3), {:.1} Hz (axial n=3), {:.1} Hz (axial n=4)",
        section.source,
        t.shear_pa * 1e-6,
        t.poisson,
        t.tyre_depth_mm,
        f[0],
        f[1],
        f[2]
    );
    let mut res = solve_section(&section, &Params::default(), &mut |_| {})?;
    let inner = res.wheel_model()?.to_json_string();
    res.axial_sign = -res.axial_sign;
    res.name = res.name.replace(
        "inner wheel, flange towards +y",
        "outer wheel, flange towards -y",
    );
    let outer = res.wheel_model()?.to_json_string();
    Ok(([inner, outer], t, f))
}

/// |a − b| ≤ tol, false for NaN.
fn within(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// Write `fixtures/curve18m/wheel.json` and `wheel-outer.json` from the section file and
/// the tuning.
pub fn regen(root: &Path) -> Result<()> {
    let ([inner, outer], t, f) = generate(root)?;
    std::fs::write(root.join(OUTPUT), inner + "\n")?;
    std::fs::write(root.join(OUTPUT_OUTER), outer + "\n")?;
    println!("wrote {OUTPUT} and {OUTPUT_OUTER}: {t:?}, tuned modes {f:?} Hz");
    Ok(())
}

/// Re-run the tuning and the model and compare with the committed `wheel.json` and
/// `wheel-outer.json`: same modes (family, n, member) in the same order, frequencies within
/// [`VERIFY_FREQUENCY`] relative, damping within 1e-3 relative, shapes within 1e-3 of the
/// largest shape entry.
pub fn verify(root: &Path) -> Result<()> {
    let (fresh, _, _) = generate(root)?;
    for (json, output) in fresh.iter().zip([OUTPUT, OUTPUT_OUTER]) {
        compare(root, json, output)?;
    }
    Ok(())
}

fn compare(root: &Path, json: &str, output: &str) -> Result<()> {
    let fresh: serde_json::Value = serde_json::from_str(json)?;
    let committed: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(root.join(output)).with_context(|| format!("reading {output}"))?,
    )?;
    let modes = |v: &serde_json::Value| v["modes"].as_array().cloned().unwrap_or_default();
    let (a, b) = (modes(&fresh), modes(&committed));
    if a.len() != b.len() {
        bail!(
            "{output}: {} modes committed, {} regenerated",
            b.len(),
            a.len()
        );
    }
    let num = |v: &serde_json::Value| v.as_f64().unwrap_or(f64::NAN);
    let scale = a
        .iter()
        .flat_map(|m| m["shape"].as_array().cloned().unwrap_or_default())
        .map(|x| num(&x).abs())
        .fold(0.0, f64::max);
    for (i, (x, y)) in a.iter().zip(&b).enumerate() {
        for key in ["family", "nodal_diameters", "member"] {
            if x[key] != y[key] {
                bail!(
                    "{output}: mode {i}: {key} {} committed, {} regenerated",
                    y[key],
                    x[key]
                );
            }
        }
        let (fx, fy) = (num(&x["frequency_hz"]), num(&y["frequency_hz"]));
        if !within(fx, fy, VERIFY_FREQUENCY * fy) {
            bail!("{output}: mode {i}: {fy} Hz committed, {fx} Hz regenerated");
        }
        let (zx, zy) = (num(&x["damping_ratio"]), num(&y["damping_ratio"]));
        if !within(zx, zy, 1e-3 * zy.abs().max(1e-6)) {
            bail!("{output}: mode {i}: damping {zy} committed, {zx} regenerated");
        }
        let (sx, sy) = (
            x["shape"].as_array().cloned().unwrap_or_default(),
            y["shape"].as_array().cloned().unwrap_or_default(),
        );
        for (c, (p, q)) in sx.iter().zip(&sy).enumerate() {
            if !within(num(p), num(q), 1e-3 * scale) {
                bail!(
                    "{output}: mode {i}: shape[{c}] {} committed, {} regenerated",
                    num(q),
                    num(p)
                );
            }
        }
    }
    compare_field(&fresh, &committed, output)?;
    println!("{output}: {} modes verified", a.len());
    Ok(())
}

/// The `schema` and the `section_field` of a version 2 file: the same boundary nodes and
/// edges (nodes within 1e-9 m), the same harmonics and modes, every displacement and
/// rotation amplitude within 1e-3 of the largest of its kind.
fn compare_field(
    fresh: &serde_json::Value,
    committed: &serde_json::Value,
    output: &str,
) -> Result<()> {
    if fresh["schema"] != committed["schema"] {
        bail!(
            "{output}: schema {} committed, {} regenerated",
            committed["schema"],
            fresh["schema"]
        );
    }
    let (a, b) = (&fresh["section_field"], &committed["section_field"]);
    for key in ["axial_sign", "edges"] {
        if a[key] != b[key] {
            bail!("{output}: section_field.{key} differs from the regenerated one");
        }
    }
    let numbers = |v: &serde_json::Value| -> Vec<f64> {
        let mut out = Vec::new();
        let mut stack = vec![v];
        while let Some(v) = stack.pop() {
            match v {
                serde_json::Value::Array(items) => stack.extend(items.iter().rev()),
                other => out.push(other.as_f64().unwrap_or(f64::NAN)),
            }
        }
        out
    };
    let points = |v: &serde_json::Value| {
        let mut p = numbers(&v["nodes_m"]);
        p.extend(numbers(&v["nominal_point_m"]));
        p
    };
    let (pa, pb) = (points(a), points(b));
    if pa.len() != pb.len() || pa.iter().zip(&pb).any(|(p, q)| !within(*p, *q, 1e-9)) {
        bail!("{output}: section_field nodes differ from the regenerated ones");
    }
    let harmonics = |v: &serde_json::Value| v["harmonics"].as_array().cloned().unwrap_or_default();
    let (ha, hb) = (harmonics(a), harmonics(b));
    if ha.len() != hb.len() {
        bail!(
            "{output}: section_field: {} harmonics committed, {} regenerated",
            hb.len(),
            ha.len()
        );
    }
    for kind in ["displacement", "rotation"] {
        let all = |h: &[serde_json::Value]| -> Vec<f64> {
            h.iter().flat_map(|f| numbers(&f[kind])).collect()
        };
        let (xa, xb) = (all(&ha), all(&hb));
        let scale = xa.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if xa.len() != xb.len()
            || xa
                .iter()
                .zip(&xb)
                .any(|(p, q)| !within(*p, *q, 1e-3 * scale))
        {
            bail!(
                "{output}: section_field {kind} differs from the regenerated one by more than 1e-3 of its largest value"
            );
        }
    }
    if ha.iter().zip(&hb).any(|(x, y)| x["modes"] != y["modes"]) {
        bail!("{output}: section_field harmonics belong to other modes than regenerated");
    }
    Ok(())
}
