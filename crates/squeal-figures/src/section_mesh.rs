//! The finite-element mesh of an axisymmetric wheel cross-section, coloured by region, with
//! an optional displaced shape (a mode shape) drawn over it.
//!
//! The section lies in the (r, z) half-plane (r radius, z along the axle). It is drawn as a
//! wheel drawing shows it: z (axial) across, r (radius) up, so the tread is at the top and the
//! hub at the bottom; both in mm with one scale (a millimetre is as long across as up).
//! Elements are quadrilaterals of 4, 8 or 9 nodes, corners first counter-clockwise, then the
//! mid-side nodes (edge 0-1, 1-2, 2-3, 3-0), then the centre (the order of `wheel-fe`); the
//! outline runs through the corners and mid-side nodes. A displacement field `(u_r, u_z)` per
//! node (any unit: mode shapes are mass-normalised, so only the shape matters) is scaled so
//! that its largest nodal displacement is drawn as `displacement_fraction` of the section's
//! larger extent, and the displaced element outlines are drawn in black.

use super::axis::{Axis, AxisPlan, Fit, ticks_along};
use super::colour::{INK, series_colour, tint};
use super::draw::{self, Entry, Margins, Swatch};
use super::output::{Canvas, Drawn, Figure, Format, render};
use super::series::Line;
use crate::error::{Result, reject};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// One element: its node indices and its region.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Quad<'a> {
    /// 4, 8 or 9 indices into the node list (corners, mid-sides, centre).
    pub nodes: &'a [usize],
    /// Index into the region names.
    pub region: usize,
}

/// Tuning of the mesh figure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionParams {
    /// Largest nodal displacement drawn as this fraction of the section's larger extent
    /// (0 < f <= 1; default 0.1).
    pub displacement_fraction: f64,
}

impl Default for SectionParams {
    fn default() -> Self {
        Self {
            displacement_fraction: 0.1,
        }
    }
}

/// A wheel cross-section mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionMesh<'a> {
    /// Title (must not be empty).
    pub title: &'a str,
    /// Node coordinates `[r, z]`, m (r >= 0).
    pub nodes: &'a [[f64; 2]],
    /// Elements (at least one).
    pub elements: &'a [Quad<'a>],
    /// Region names (tyre, rubber, web, hub, ...), indexed by `Quad::region`.
    pub regions: &'a [&'a str],
    /// Nodal displacements `[u_r, u_z]`, one per node, or empty for the mesh alone.
    pub displacement: &'a [[f64; 2]],
    /// What the displacement is, e.g. "mode 1420 Hz, n = 3" (legend text).
    pub displacement_label: &'a str,
    /// Tuning.
    pub params: SectionParams,
    /// Canvas size (default 900 x 1000 px, portrait).
    pub canvas: Canvas,
}

impl Default for SectionMesh<'_> {
    fn default() -> Self {
        Self {
            title: "",
            nodes: &[],
            elements: &[],
            regions: &[],
            displacement: &[],
            displacement_label: "displaced shape",
            params: SectionParams::default(),
            // Portrait: a wheel section is taller (radius) than wide (axial).
            canvas: Canvas {
                width_px: 900,
                height_px: 1000,
            },
        }
    }
}

/// Writes `base.svg` / `base.png` (as `formats` ask) and returns the files written.
pub fn section_mesh(base: &Path, formats: &[Format], fig: &SectionMesh) -> Result<Vec<PathBuf>> {
    render(&Prepared::new(fig)?, fig.canvas, base, formats)
}

const Z_LABEL: &str = "z, axial (mm)";
const R_LABEL: &str = "r, radius (mm)";

struct Prepared {
    title: String,
    /// Element outlines in plot space (z, r) in mm, with their region.
    outlines: Vec<(Vec<(f64, f64)>, usize)>,
    displaced: Vec<Vec<(f64, f64)>>,
    regions: Vec<String>,
    displaced_label: String,
    /// Extent of everything drawn: (z0, z1, r0, r1), mm.
    extent: (f64, f64, f64, f64),
}

/// Local node order of the outline: corners and mid-sides alternating.
fn outline_order(n: usize) -> &'static [usize] {
    if n == 4 {
        &[0, 1, 2, 3]
    } else {
        &[0, 4, 1, 5, 2, 6, 3, 7]
    }
}

impl Prepared {
    fn new(fig: &SectionMesh) -> Result<Self> {
        super::validate::text("title", fig.title)?;
        if fig.nodes.is_empty() {
            reject!("nodes is empty: a mesh needs nodes");
        }
        if fig.elements.is_empty() {
            reject!("elements is empty: a mesh needs at least one element");
        }
        for (i, n) in fig.nodes.iter().enumerate() {
            if !(n[0].is_finite() && n[1].is_finite()) {
                reject!(
                    "nodes[{i}] = [{}, {}]: coordinates must be finite",
                    n[0],
                    n[1]
                );
            }
            if n[0] < 0.0 {
                reject!("nodes[{i}] r = {} m: a radius must be >= 0", n[0]);
            }
        }
        let p = fig.params.displacement_fraction;
        if !(p > 0.0 && p <= 1.0) {
            reject!("params.displacement_fraction = {p}: allowed 0 < f <= 1");
        }
        for (e, q) in fig.elements.iter().enumerate() {
            if ![4, 8, 9].contains(&q.nodes.len()) {
                reject!(
                    "elements[{e}] has {} nodes: allowed 4, 8 or 9",
                    q.nodes.len()
                );
            }
            if let Some(&n) = q.nodes.iter().find(|&&n| n >= fig.nodes.len()) {
                reject!(
                    "elements[{e}] node {n}: allowed 0..{} (nodes)",
                    fig.nodes.len()
                );
            }
            if q.region >= fig.regions.len() {
                reject!(
                    "elements[{e}].region = {}: allowed 0..{} (regions)",
                    q.region,
                    fig.regions.len()
                );
            }
        }
        let mm = |n: &[f64; 2]| (1e3 * n[1], 1e3 * n[0]);
        let outline = |q: &Quad, at: &dyn Fn(usize) -> (f64, f64)| -> Vec<(f64, f64)> {
            outline_order(q.nodes.len())
                .iter()
                .map(|&k| at(q.nodes[k]))
                .collect()
        };
        let outlines: Vec<(Vec<(f64, f64)>, usize)> = fig
            .elements
            .iter()
            .map(|q| (outline(q, &|n| mm(&fig.nodes[n])), q.region))
            .collect();
        let (r0, r1) = super::validate::extent(fig.nodes.iter().map(|n| n[0]));
        let (z0, z1) = super::validate::extent(fig.nodes.iter().map(|n| n[1]));
        let size = (r1 - r0).max(z1 - z0);
        if size <= 0.0 {
            reject!("nodes all lie at one point: the section has no extent");
        }
        let mut displaced = Vec::new();
        let mut displaced_label = String::new();
        if !fig.displacement.is_empty() {
            super::validate::same_len(
                "nodes",
                fig.nodes.len(),
                "displacement",
                fig.displacement.len(),
            )?;
            for (i, u) in fig.displacement.iter().enumerate() {
                if !(u[0].is_finite() && u[1].is_finite()) {
                    reject!(
                        "displacement[{i}] = [{}, {}]: values must be finite",
                        u[0],
                        u[1]
                    );
                }
            }
            let umax = fig
                .displacement
                .iter()
                .map(|u| u[0].hypot(u[1]))
                .fold(0.0, f64::max);
            if umax == 0.0 {
                reject!("displacement is zero at every node: there is no shape to draw");
            }
            let s = p * size / umax;
            let moved = |n: usize| {
                let (x, u) = (fig.nodes[n], fig.displacement[n]);
                mm(&[x[0] + s * u[0], x[1] + s * u[1]])
            };
            displaced = fig.elements.iter().map(|q| outline(q, &moved)).collect();
            displaced_label = format!(
                "{} (largest displacement drawn as {:.0} % of the section)",
                if fig.displacement_label.is_empty() {
                    "displaced shape"
                } else {
                    fig.displacement_label
                },
                100.0 * p
            );
        }
        let all = outlines
            .iter()
            .map(|o| &o.0)
            .chain(displaced.iter())
            .flatten();
        let (a, b) = super::validate::extent(all.clone().map(|p| p.0));
        let (c, d) = super::validate::extent(all.map(|p| p.1));
        Ok(Self {
            title: fig.title.to_string(),
            outlines,
            displaced,
            regions: fig.regions.iter().map(|s| s.to_string()).collect(),
            displaced_label,
            extent: (a, b, c, d),
        })
    }
}

/// Ranges (mm) around the extent, 4 % air each side, widened in one direction so that a
/// millimetre spans as many pixels across (`width_px`) as up (`height_px`).
fn equal_aspect(
    extent: (f64, f64, f64, f64),
    width_px: u32,
    height_px: u32,
) -> ([f64; 2], [f64; 2]) {
    let (z0, z1, r0, r1) = extent;
    let pad = 0.04 * (z1 - z0).max(r1 - r0);
    let (dz, dr) = (z1 - z0 + 2.0 * pad, r1 - r0 + 2.0 * pad);
    let mm_per_px = (dz / f64::from(width_px)).max(dr / f64::from(height_px));
    let (hz, hr) = (
        0.5 * mm_per_px * f64::from(width_px),
        0.5 * mm_per_px * f64::from(height_px),
    );
    let (cz, cr) = (0.5 * (z0 + z1), 0.5 * (r0 + r1));
    ([cz - hz, cz + hz], [cr - hr, cr + hr])
}

impl Figure for Prepared {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let area = draw::titled(root, &self.title)?;
        let fill = |region: usize| tint(series_colour(region), 0.6);
        let mut entries: Vec<Entry> = self
            .regions
            .iter()
            .enumerate()
            .filter(|(k, _)| self.outlines.iter().any(|o| o.1 == *k))
            .map(|(k, name)| Entry {
                swatch: Swatch::Fill(fill(k)),
                text: name.clone(),
            })
            .collect();
        if !self.displaced.is_empty() {
            entries.push(Entry {
                swatch: Swatch::Stroke(INK, Line::Solid),
                text: self.displaced_label.clone(),
            });
        }
        let area = draw::legend_band(&area, &entries)?;
        // The plot's pixel size does not depend on the ranges (fixed label areas): build
        // once to measure it, then with ranges of equal scale.
        let (z, r) = (Axis::linear(Z_LABEL), Axis::linear(R_LABEL));
        let (e0, e1, e2, e3) = self.extent;
        let probe_z = AxisPlan::new(&z, "z", e0, e1, Fit::Exact, 3)?;
        let probe_r = AxisPlan::new(&r, "r", e2, e3, Fit::Exact, 3)?;
        let (w, h) = draw::chart(&area, &probe_z, &probe_r, Margins::default())?
            .plotting_area()
            .dim_in_pixel();
        let ([z0, z1], [r0, r1]) = equal_aspect(self.extent, w, h);
        // One label per 110 px both ways: the axes share one scale, so the steps match.
        let zp = AxisPlan::new(
            &z.with_range(z0, z1),
            "z",
            z0,
            z1,
            Fit::Exact,
            ticks_along(w, 110, 9),
        )?;
        let rp = AxisPlan::new(
            &r.with_range(r0, r1),
            "r",
            r0,
            r1,
            Fit::Exact,
            ticks_along(h, 110, 9),
        )?;
        let mut chart = draw::chart(&area, &zp, &rp, Margins::default())?;
        draw::mesh(&mut chart, &zp, &rp, Z_LABEL, R_LABEL)?;
        let plot = chart.plotting_area();
        let edge = RGBColor(110, 110, 110);
        for (outline, region) in &self.outlines {
            plot.draw(&Polygon::new(outline.clone(), fill(*region).filled()))
                .drawn("an element")?;
            let mut closed = outline.clone();
            closed.push(outline[0]);
            plot.draw(&PathElement::new(closed, edge.stroke_width(1)))
                .drawn("an element")?;
        }
        for outline in &self.displaced {
            let mut closed = outline.clone();
            closed.push(outline[0]);
            plot.draw(&PathElement::new(closed, INK.stroke_width(2)))
                .drawn("the displaced shape")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{check_outputs, out_dir, svg_texts};
    use super::*;

    /// A structured mesh of 9-node quads on [r0, r1] x [z0, z1] (m), `m` x `k` elements.
    fn block(
        r: [f64; 2],
        z: [f64; 2],
        m: usize,
        k: usize,
        region: usize,
        nodes: &mut Vec<[f64; 2]>,
    ) -> Vec<([usize; 9], usize)> {
        let base = nodes.len();
        let (nr, nz) = (2 * m + 1, 2 * k + 1);
        for i in 0..nr {
            for j in 0..nz {
                let a = i as f64 / (nr - 1) as f64;
                let b = j as f64 / (nz - 1) as f64;
                nodes.push([r[0] + a * (r[1] - r[0]), z[0] + b * (z[1] - z[0])]);
            }
        }
        let id = |i: usize, j: usize| base + i * nz + j;
        let mut out = Vec::new();
        for e in 0..m {
            for f in 0..k {
                let (i, j) = (2 * e, 2 * f);
                out.push((
                    [
                        id(i, j),
                        id(i, j + 2),
                        id(i + 2, j + 2),
                        id(i + 2, j),
                        id(i, j + 1),
                        id(i + 1, j + 2),
                        id(i + 2, j + 1),
                        id(i + 1, j),
                        id(i + 1, j + 1),
                    ],
                    region,
                ));
            }
        }
        out
    }

    #[test]
    fn equal_aspect_gives_one_scale() {
        for (w, h) in [(1000, 500), (400, 900), (777, 777)] {
            let ([z0, z1], [r0, r1]) = equal_aspect((-60.0, 70.0, 100.0, 380.0), w, h);
            let (sz, sr) = ((z1 - z0) / f64::from(w), (r1 - r0) / f64::from(h));
            assert!((sz - sr).abs() < 1e-12 * sz, "{w}x{h}: {sz} vs {sr} mm/px");
            assert!(z0 < -60.0 && z1 > 70.0 && r0 < 100.0 && r1 > 380.0);
        }
    }

    #[test]
    fn draws_regions_and_a_displaced_shape() {
        // A web (r 0.12..0.30 m, 20 mm thick) and a tyre (r 0.30..0.37 m, 130 mm wide).
        let mut nodes = Vec::new();
        let mut quads = block([0.12, 0.30], [-0.01, 0.01], 6, 1, 0, &mut nodes);
        quads.extend(block([0.30, 0.37], [-0.07, 0.06], 2, 6, 1, &mut nodes));
        let elements: Vec<Quad> = quads
            .iter()
            .map(|(n, r)| Quad {
                nodes: n,
                region: *r,
            })
            .collect();
        // An axial (z) bending shape growing with radius, as a one-nodal-circle mode.
        let displacement: Vec<[f64; 2]> = nodes
            .iter()
            .map(|n| [0.0, ((n[0] - 0.12) / 0.25).powi(2)])
            .collect();
        let fig = SectionMesh {
            title: "Resilient wheel section, mode 1420 Hz",
            nodes: &nodes,
            elements: &elements,
            regions: &["web", "tyre"],
            displacement: &displacement,
            displacement_label: "mode 1420 Hz, n = 2",
            ..Default::default()
        };
        let svg = check_outputs(&out_dir("section_mesh"), fig.canvas, |b, fm| {
            section_mesh(b, fm, &fig)
        });
        let texts = svg_texts(&svg);
        for s in [
            "z, axial (mm)",
            "r, radius (mm)",
            "web",
            "tyre",
            "mode 1420 Hz, n = 2 (largest displacement drawn as 10 % of the section)",
        ] {
            assert!(texts.iter().any(|x| x == s), "{s} missing from {texts:?}");
        }
        // One filled polygon per element.
        assert_eq!(svg.matches("<polygon").count(), elements.len());
    }

    #[test]
    fn rejects_broken_meshes() {
        let nodes = [[0.1, 0.0], [0.1, 0.01], [0.11, 0.01], [0.11, 0.0]];
        let q = [0, 1, 2, 3];
        let elements = [Quad {
            nodes: &q,
            region: 0,
        }];
        let fig = SectionMesh {
            title: "t",
            nodes: &nodes,
            elements: &elements,
            regions: &["tyre"],
            ..Default::default()
        };
        let base = Path::new("/nonexistent/x");
        assert!(Prepared::new(&fig).is_ok());
        let bad = [0, 1, 2, 7];
        let e = section_mesh(
            base,
            &[Format::Svg],
            &SectionMesh {
                elements: &[Quad {
                    nodes: &bad,
                    region: 0,
                }],
                ..fig
            },
        )
        .unwrap_err()
        .to_string();
        assert_eq!(e, "elements[0] node 7: allowed 0..4 (nodes)");
        let e = section_mesh(
            base,
            &[Format::Svg],
            &SectionMesh {
                regions: &[],
                ..fig
            },
        )
        .unwrap_err()
        .to_string();
        assert_eq!(e, "elements[0].region = 0: allowed 0..0 (regions)");
        let e = section_mesh(
            base,
            &[Format::Svg],
            &SectionMesh {
                displacement: &[[0.0, 0.0]; 4],
                ..fig
            },
        )
        .unwrap_err()
        .to_string();
        assert!(e.starts_with("displacement is zero"), "{e}");
        let e = section_mesh(
            base,
            &[Format::Svg],
            &SectionMesh {
                displacement: &[[0.0, 1.0]; 3],
                ..fig
            },
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("nodes has 4 values but displacement has 3"),
            "{e}"
        );
        let neg = [[-0.1, 0.0], [0.1, 0.01], [0.11, 0.01], [0.11, 0.0]];
        let e = section_mesh(base, &[Format::Svg], &SectionMesh { nodes: &neg, ..fig })
            .unwrap_err()
            .to_string();
        assert_eq!(e, "nodes[0] r = -0.1 m: a radius must be >= 0");
    }
}
