//! The modes' field on the section boundary near the nominal contact point, for the
//! `section_field` of a `squeal-wheel-modal/2` model (`wheel_modal::SectionField`).
//!
//! Stored: the boundary edges (end, middle, end node) whose three nodes lie within
//! [`FIELD_WINDOW_M`] of the nominal point 0 in the section, i.e. the tread and the flange
//! where contacts can be; per elastic mode (one set per harmonic, shared by both members)
//! the displacement amplitudes U and the rotation amplitudes W
//! (`wheel_modal::rotation_amplitude`) at every node. U and its derivatives at a node come
//! from [`WheelFeResult::axisymmetric_modes_at`], which averages the derivatives over the
//! elements sharing the node (the usual nodal averaging of a recovered gradient).
//!
//! Point 0 is made an end node of the boundary (the edge through it split in two, new
//! middle nodes at the chord midpoints), so that the field evaluated there is bit for bit
//! the point-0 shape written in the model: the two transfer methods agree at zero offset.

use wheel_modal::{HarmonicField, SectionField, rotation_amplitude};

use crate::analysis::WheelFeResult;
use crate::error::Result;

/// Boundary nodes within this distance (m) of the nominal point in the section are stored:
/// it covers the contacts of Table 1 (flange back 41.5 mm from point 0 in (y, z)) with
/// a margin of about one element, and keeps the file small.
pub const FIELD_WINDOW_M: f64 = 0.045;

/// A point closer than this (m) to a boundary chord lies on it.
const ON_BOUNDARY_M: f64 = 1e-7;

type Edge = [[f64; 2]; 3];

/// The same mesh node: coordinates copied from one node are equal bit for bit.
fn same_node(a: [f64; 2], b: [f64; 2]) -> bool {
    a.map(f64::to_bits) == b.map(f64::to_bits)
}

fn midpoint(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]
}

/// The boundary edges near `p0`, with `p0` made an end node; `None` if `p0` is not on them.
fn edges_near(result: &WheelFeResult, p0: [f64; 2]) -> Option<Vec<Edge>> {
    let mesh = &result.mesh;
    let near = |p: [f64; 2]| (p[0] - p0[0]).hypot(p[1] - p0[1]) <= FIELD_WINDOW_M;
    let mut edges: Vec<Edge> = mesh
        .boundary_edges
        .iter()
        .map(|e| e.map(|n| mesh.nodes[n]))
        .filter(|e| e.iter().all(|&p| near(p)))
        .collect();
    let (k, t) = edges.iter().enumerate().find_map(|(k, [a, _, b])| {
        let d = [b[0] - a[0], b[1] - a[1]];
        let t = ((p0[0] - a[0]) * d[0] + (p0[1] - a[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1]);
        let q = [a[0] + t * d[0], a[1] + t * d[1]];
        ((0.0..=1.0).contains(&t) && (q[0] - p0[0]).hypot(q[1] - p0[1]) <= ON_BOUNDARY_M)
            .then_some((k, t))
    })?;
    let [a, _, b] = edges[k];
    // Close to an end node: move that node onto p0 exactly (in every edge it ends).
    let snap = [(a, t), (b, 1.0 - t)]
        .into_iter()
        .find(|(_, s)| *s < 1e-6)
        .map(|(node, _)| node);
    match snap {
        Some(node) => {
            for p in edges.iter_mut().flatten().filter(|p| same_node(**p, node)) {
                *p = p0;
            }
        }
        None => {
            edges[k] = [a, midpoint(a, p0), p0];
            edges.push([p0, midpoint(p0, b), b]);
        }
    }
    Some(edges)
}

impl WheelFeResult {
    /// The section field of the elastic modes (in the order of
    /// [`WheelFeResult::wheel_model`]: both members of every n ≥ 1 mode, cos first), or
    /// `None` when the nominal contact point does not lie on the section boundary.
    pub fn section_field(&self) -> Result<Option<SectionField>> {
        let p0 = self.contact_point;
        let Some(edges) = edges_near(self, p0) else {
            return Ok(None);
        };
        let mut nodes_m: Vec<[f64; 2]> = Vec::new();
        let mut index = |p: [f64; 2]| match nodes_m.iter().position(|q| same_node(*q, p)) {
            Some(i) => i,
            None => {
                nodes_m.push(p);
                nodes_m.len() - 1
            }
        };
        let edges: Vec<[usize; 3]> = edges.iter().map(|e| e.map(&mut index)).collect();
        let per_node = nodes_m
            .iter()
            .map(|&[r, z]| Ok((r, self.axisymmetric_modes_at(r, z)?)))
            .collect::<Result<Vec<_>>>()?;
        let mut next = 0;
        let harmonics = (0..per_node.first().map_or(0, |(_, m)| m.len()))
            .map(|h| {
                let n = per_node[0].1[h].nodal_diameters;
                let members = if n == 0 { 1 } else { 2 };
                let modes = (next..next + members).collect();
                next += members;
                HarmonicField {
                    modes,
                    displacement: per_node.iter().map(|(_, m)| m[h].amplitude).collect(),
                    rotation: per_node
                        .iter()
                        .map(|(r, m)| {
                            rotation_amplitude(n, *r, &m[h].amplitude, &m[h].d_dr, &m[h].d_dz)
                        })
                        .collect(),
                }
            })
            .collect();
        Ok(Some(SectionField {
            axial_sign: self.axial_sign,
            nominal_point_m: p0,
            nodes_m,
            edges,
            harmonics,
        }))
    }
}
