//! Cross-section properties computed from a polygonal outline of a rail profile.
//!
//! Coordinates are `(y, z)` in m: `y` lateral (to the right), `z` DOWNWARD from the top of
//! the head on its centre line, as the global axes of docs/design.md.
//!
//! * Area, centroid, second moments and product of inertia: exact for the polygon, by
//!   Green's theorem (e.g. Bourke, "Calculating the area and centroid of a polygon", 1988;
//!   Steger 1996, "On the calculation of arbitrary moments of polygons").
//! * St Venant torsion constant: Prandtl's stress function, `lap(phi) = -2` in the section,
//!   `phi = 0` on the outline, `J = 2 int phi dA` (Timoshenko & Goodier, Theory of
//!   Elasticity, 1970, Sect. 104), solved by finite differences on a square grid with the
//!   boundary distance built into the diagonal (symmetric ghost-point rule of Gibou et al.,
//!   J. Comput. Phys. 176, 2002), by conjugate gradients. Error `O(h^2)` (tested: about
//!   `2.3 (h/t)^2` relative for a strip of thickness `t`).
//! * Shear centre and warping constant: the head and foot (above the web top and below the
//!   web bottom) act as the two flanges of a monosymmetric I-section (Timoshenko & Gere,
//!   Theory of Elastic Stability, 1961, Sect. 5.4; Vlasov 1961): with `I_h`, `I_f` their
//!   lateral second moments and `d` the distance of their centroids, the shear centre lies at
//!   `z_s = (I_h z_h + I_f z_f) / (I_h + I_f)` and `Gamma = d^2 I_h I_f / (I_h + I_f)`. The
//!   web's own contribution is neglected (its lateral second moment is below 1 % of the
//!   rail's).

/// A closed polygon, vertices in order (either orientation), in m.
pub type Polygon = Vec<[f64; 2]>;

/// Area properties of a polygon about its own centroid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AreaProperties {
    /// Area, m^2.
    pub area_m2: f64,
    /// Centroid `(y, z)`, m.
    pub centroid_m: [f64; 2],
    /// `int (z - z_c)^2 dA`: second moment for vertical bending, m^4.
    pub i_vertical_m4: f64,
    /// `int (y - y_c)^2 dA`: second moment for lateral bending, m^4.
    pub i_lateral_m4: f64,
    /// `int (y - y_c)(z - z_c) dA`, m^4 (zero for a profile symmetric about its centre line).
    pub product_m4: f64,
}

/// Exact area properties of `p` (Green's theorem).
pub fn area_properties(p: &[[f64; 2]]) -> AreaProperties {
    let (mut a, mut sy, mut sz, mut syy, mut szz, mut syz) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for i in 0..p.len() {
        let [y0, z0] = p[i];
        let [y1, z1] = p[(i + 1) % p.len()];
        let c = y0 * z1 - y1 * z0;
        a += c;
        sy += (y0 + y1) * c;
        sz += (z0 + z1) * c;
        syy += (y0 * y0 + y0 * y1 + y1 * y1) * c;
        szz += (z0 * z0 + z0 * z1 + z1 * z1) * c;
        syz += (y0 * z1 + 2.0 * y0 * z0 + 2.0 * y1 * z1 + y1 * z0) * c;
    }
    let sgn = if a < 0.0 { -1.0 } else { 1.0 };
    let area = 0.5 * a * sgn;
    let yc = sy * sgn / (6.0 * area);
    let zc = sz * sgn / (6.0 * area);
    AreaProperties {
        area_m2: area,
        centroid_m: [yc, zc],
        i_vertical_m4: szz * sgn / 12.0 - area * zc * zc,
        i_lateral_m4: syy * sgn / 12.0 - area * yc * yc,
        product_m4: syz * sgn / 24.0 - area * yc * zc,
    }
}

/// The part of `p` with `z_min <= z <= z_max` (Sutherland-Hodgman clipping by two
/// horizontal lines; exact for the convex band).
pub fn clip_band(p: &[[f64; 2]], z_min: f64, z_max: f64) -> Polygon {
    let clip = |poly: &[[f64; 2]], keep: &dyn Fn(f64) -> bool, zc: f64| -> Polygon {
        let mut out = Vec::new();
        for i in 0..poly.len() {
            let a = poly[i];
            let b = poly[(i + 1) % poly.len()];
            let (ia, ib) = (keep(a[1]), keep(b[1]));
            if ia {
                out.push(a);
            }
            if ia != ib {
                let t = (zc - a[1]) / (b[1] - a[1]);
                out.push([a[0] + t * (b[0] - a[0]), zc]);
            }
        }
        out
    };
    let upper = clip(p, &|z| z >= z_min, z_min);
    clip(&upper, &|z| z <= z_max, z_max)
}

fn inside(p: &[[f64; 2]], y: f64, z: f64) -> bool {
    let mut c = false;
    for i in 0..p.len() {
        let [y0, z0] = p[i];
        let [y1, z1] = p[(i + 1) % p.len()];
        if (z0 > z) != (z1 > z) && y < y0 + (z - z0) * (y1 - y0) / (z1 - z0) {
            c = !c;
        }
    }
    c
}

/// Distance from (y, z) along direction (dy, dz) (unit, axis-aligned) to the outline.
fn ray_distance(p: &[[f64; 2]], y: f64, z: f64, dy: f64, dz: f64) -> f64 {
    let mut best = f64::INFINITY;
    for i in 0..p.len() {
        let [y0, z0] = p[i];
        let [y1, z1] = p[(i + 1) % p.len()];
        // Solve (y, z) + t (dy, dz) = (y0, z0) + s (y1 - y0, z1 - z0).
        let (ey, ez) = (y1 - y0, z1 - z0);
        let den = dy * ez - dz * ey;
        if den.abs() < 1e-300 {
            continue;
        }
        let t = ((y0 - y) * ez - (z0 - z) * ey) / den;
        let s = ((y0 - y) * dz - (z0 - z) * dy) / den;
        if t >= 0.0 && (0.0..=1.0).contains(&s) {
            best = best.min(t);
        }
    }
    best
}

/// St Venant torsion constant (m^4) of the polygon by Prandtl's stress function on a grid of
/// spacing `h` (m). See the module docs for the method and its error.
pub fn torsion_constant(p: &[[f64; 2]], h: f64) -> f64 {
    let (mut ymin, mut ymax, mut zmin, mut zmax) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &[y, z] in p {
        ymin = ymin.min(y);
        ymax = ymax.max(y);
        zmin = zmin.min(z);
        zmax = zmax.max(z);
    }
    let ny = ((ymax - ymin) / h).ceil() as usize + 2;
    let nz = ((zmax - zmin) / h).ceil() as usize + 2;
    let yc = |i: usize| ymin + (i as f64 - 0.5) * h;
    let zc = |j: usize| zmin + (j as f64 - 0.5) * h;
    let mut index = vec![usize::MAX; ny * nz];
    let mut cells = Vec::new();
    for j in 0..nz {
        for i in 0..ny {
            if inside(p, yc(i), zc(j)) {
                index[j * ny + i] = cells.len();
                cells.push((i, j));
            }
        }
    }
    let n = cells.len();
    // Matrix of -lap: diagonal and up to four neighbours (symmetric).
    let mut diag = vec![0.0; n];
    let mut nbr: Vec<[usize; 4]> = vec![[usize::MAX; 4]; n];
    let dirs: [(isize, isize, f64, f64); 4] = [
        (1, 0, 1.0, 0.0),
        (-1, 0, -1.0, 0.0),
        (0, 1, 0.0, 1.0),
        (0, -1, 0.0, -1.0),
    ];
    for (c, &(i, j)) in cells.iter().enumerate() {
        for (d, &(di, dj, dy, dz)) in dirs.iter().enumerate() {
            let (ii, jj) = (i as isize + di, j as isize + dj);
            let other = index[jj as usize * ny + ii as usize];
            if other != usize::MAX {
                diag[c] += 1.0 / (h * h);
                nbr[c][d] = other;
            } else {
                // Boundary at distance theta h (0 < theta <= 1) with phi = 0 there.
                let theta = (ray_distance(p, yc(i), zc(j), dy, dz) / h).clamp(1e-3, 1.0);
                diag[c] += 1.0 / (theta * h * h);
            }
        }
    }
    let apply = |x: &[f64], out: &mut [f64]| {
        for c in 0..n {
            let mut v = diag[c] * x[c];
            for &o in &nbr[c] {
                if o != usize::MAX {
                    v -= x[o] / (h * h);
                }
            }
            out[c] = v;
        }
    };
    // Conjugate gradients for (-lap) phi = 2.
    let b = vec![2.0; n];
    let mut x = vec![0.0; n];
    let mut r = b.clone();
    let mut pv = r.clone();
    let mut ap = vec![0.0; n];
    let mut rr: f64 = r.iter().map(|v| v * v).sum();
    let rr0 = rr;
    for _ in 0..20 * (nz + ny) {
        apply(&pv, &mut ap);
        let alpha = rr / pv.iter().zip(&ap).map(|(a, b)| a * b).sum::<f64>();
        for c in 0..n {
            x[c] += alpha * pv[c];
            r[c] -= alpha * ap[c];
        }
        let rr_new: f64 = r.iter().map(|v| v * v).sum();
        if rr_new < 1e-24 * rr0 {
            break;
        }
        let beta = rr_new / rr;
        rr = rr_new;
        for c in 0..n {
            pv[c] = r[c] + beta * pv[c];
        }
    }
    2.0 * x.iter().sum::<f64>() * h * h
}

/// Shear-centre depth (m, below the head top) and warping constant (m^6) from the head and
/// foot parts (the two flanges), see the module docs.
pub fn shear_centre_and_warping(head: &AreaProperties, foot: &AreaProperties) -> (f64, f64) {
    let (ih, if_) = (head.i_lateral_m4, foot.i_lateral_m4);
    let (zh, zf) = (head.centroid_m[1], foot.centroid_m[1]);
    let zs = (ih * zh + if_ * zf) / (ih + if_);
    let d = zf - zh;
    (zs, d * d * ih * if_ / (ih + if_))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(b: f64, t: f64) -> Polygon {
        vec![[0.0, 0.0], [b, 0.0], [b, t], [0.0, t]]
    }

    #[test]
    fn rectangle_area_properties_are_exact() {
        let p = area_properties(&rect(0.3, 0.1));
        assert!((p.area_m2 - 0.03).abs() < 1e-15);
        assert!((p.i_vertical_m4 - 0.3 * 0.1f64.powi(3) / 12.0).abs() < 1e-18);
        assert!((p.i_lateral_m4 - 0.1 * 0.3f64.powi(3) / 12.0).abs() < 1e-18);
        assert!(p.product_m4.abs() < 1e-18);
    }

    #[test]
    fn rectangle_torsion_constant_matches_the_series_solution() {
        // Exact (Timoshenko & Goodier Sect. 109): J = a b^3 / 3 [1 - 192 b / (pi^5 a)
        // sum_{n odd} tanh(n pi a / (2 b)) / n^5], a >= b.
        let (a, b) = (0.06, 0.02);
        let s: f64 = (0..50)
            .map(|m| {
                let n = (2 * m + 1) as f64;
                (n * std::f64::consts::PI * a / (2.0 * b)).tanh() / n.powi(5)
            })
            .sum();
        let exact =
            a * b.powi(3) / 3.0 * (1.0 - 192.0 * b / (std::f64::consts::PI.powi(5) * a) * s);
        // A second-order scheme: halving h divides the error by 4 (observed order within
        // 1.8-2.2) and Richardson's extrapolation (4 J(h/2) - J(h)) / 3 removes the leading
        // term, leaving O(h^3): below 1e-4 relative at b/40 -> b/80.
        let order = |exact: f64, p: &Polygon, h: f64| {
            let (j1, j2) = (torsion_constant(p, h), torsion_constant(p, h / 2.0));
            let (e1, e2) = (j1 / exact - 1.0, j2 / exact - 1.0);
            ((e1 / e2).log2(), ((4.0 * j2 - j1) / 3.0) / exact - 1.0)
        };
        let (p, rich) = order(exact, &rect(a, b), b / 40.0);
        assert!((1.8..2.2).contains(&p), "rectangle: observed order {p}");
        assert!(rich.abs() < 1e-4, "rectangle: extrapolated error {rich}");
        // Slanted edges: an equilateral triangle (side s): J = sqrt(3) s^4 / 80.
        let sd = 0.05;
        let tri = vec![[0.0, 0.0], [sd, 0.0], [0.5 * sd, 0.5 * 3f64.sqrt() * sd]];
        let (p, rich) = order(3f64.sqrt() * sd.powi(4) / 80.0, &tri, sd / 100.0);
        assert!((1.8..2.2).contains(&p), "triangle: observed order {p}");
        assert!(rich.abs() < 1e-4, "triangle: extrapolated error {rich}");
    }

    #[test]
    fn clipping_a_rectangle_gives_the_band() {
        let p = clip_band(&rect(0.2, 0.1), 0.02, 0.05);
        let a = area_properties(&p);
        assert!((a.area_m2 - 0.2 * 0.03).abs() < 1e-15);
        assert!((a.centroid_m[1] - 0.035).abs() < 1e-15);
    }

    #[test]
    fn symmetric_i_section_has_its_shear_centre_midway() {
        let head = area_properties(&[[-0.05, 0.0], [0.05, 0.0], [0.05, 0.02], [-0.05, 0.02]]);
        let foot = area_properties(&[[-0.05, 0.18], [0.05, 0.18], [0.05, 0.2], [-0.05, 0.2]]);
        let (zs, gw) = shear_centre_and_warping(&head, &foot);
        assert!((zs - 0.1).abs() < 1e-15);
        // Gamma = I_f h^2 / 2 for equal flanges with I_f each... = d^2 I / 2.
        let i = 0.02 * 0.1f64.powi(3) / 12.0;
        assert!((gw - 0.18 * 0.18 * i / 2.0).abs() < 1e-18);
    }
}
