//! The FE field of the modes on the section boundary (`squeal-wheel-modal/2`), and the mode
//! shapes it gives at a contact point.
//!
//! # Field
//! An axisymmetric FE model gives, per harmonic n, the section field of displacement
//! amplitudes `U = (U_r, U_th, U_z)` and rotation amplitudes `W = (W_r, W_th, W_z)`
//! ([`crate::rotation_amplitude`], half the curl); a member at the FE angle th moves as
//! `u = (U_r g_r, U_th g_th, U_z g_r)`, `w = (W_r g_th, W_th g_r, W_z g_th)` with
//! `(g_r, g_th)` = [`crate::member_factors`] (`cos`: (cos n th, sin n th), `sin`:
//! (sin n th, -cos n th), n = 0: (1, 1)). The model stores U and W at the nodes of a
//! part of the section boundary (quadratic edges: end, middle, end node), one set per
//! harmonic, shared by both members of a pair; between the nodes of an edge both are
//! interpolated with the quadratic Lagrange polynomials of the edge's straight chord
//! (exact for the displacement of 9-node elements with straight edges; for the rotation,
//! an interpolation of the nodal values, which the writer averages over the elements that
//! share a node).
//!
//! # A contact
//! A contact at the wheel-frame offset `(x, y, z)` from point 0 (x forward, y lateral,
//! z down) is placed at the section point `(r, z_s) = (r_0 + z, z_0 + s y)` (point 0 at
//! `(r_0, z_0)`, s the axial sign), moved to the nearest point `(r_b, z_b)` of the stored
//! boundary; its angular position is the arc `x` on the circle of radius `r_b`:
//! `phi = x / r_b`, FE angle `th = s phi` (the cylindrical `e_th = e_z x e_r` points along
//! `s x` at the bottom of the wheel). The cylindrical unit vectors at th, in the wheel
//! frame at point 0's axes, are `e_r = cos th z + s sin th x`, `e_th = -sin th z +
//! s cos th x`, `e_z = s y`; hence, for the displacement and (a proper rotation, see
//! [`crate::modes_from_axisymmetric`]) the rotation alike,
//! ```text
//! ux = s (u_r sin th + u_th cos th),  uy = s u_z,  uz = u_r cos th - u_th sin th.
//! ```
//! At zero offset this is exactly the point-0 shape of [`crate::modes_from_axisymmetric`]
//! (th = 0, the nominal point a node of the boundary); a file must satisfy it (checked when
//! read).
//!
//! # Assumptions
//! Axisymmetric wheel (harmonic fields); the contact lies on the wheel surface near the
//! stored boundary (within [`MAX_BOUNDARY_DISTANCE_M`]); the radial offset z of the contact
//! is taken as a change of radius and the forward offset x as an arc (the exact radius
//! `sqrt(x^2 + (r_0 + z)^2)` differs by `x^2 / (2 r_0)`, 3.6 mm for the flange back of
//! Table 1, below the size of a boundary edge).

use serde::{Deserialize, Serialize};

use crate::axisymmetric::member_motion;
use crate::{MAX_SHAPE, Member, Mode, WheelModalError};

/// Largest distance (m) from a contact's section point to the stored boundary. A contact
/// lies on the wheel surface; 10 mm off means the boundary stored does not reach it.
pub const MAX_BOUNDARY_DISTANCE_M: f64 = 0.01;

/// Relative tolerance of the point-0 check: the field at the nominal point must give each
/// component of a mode's `shape` within `1e-6 max |shape|` (room for shapes printed with
/// seven significant digits; the writer makes them agree to the last bit).
pub const NOMINAL_RELATIVE_TOLERANCE: f64 = 1e-6;

/// The section field of one harmonic: U and W at every boundary node.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HarmonicField {
    /// Indices (into the model's modes) of the members this field belongs to: one mode for
    /// n = 0 (member null), the cos and the sin member for n >= 1.
    pub modes: Vec<usize>,
    /// `(U_r, U_th, U_z)` per node, 3-D mass-normalised, m/sqrt(kg).
    pub displacement: Vec<[f64; 3]>,
    /// `(W_r, W_th, W_z)` per node, rad/(m sqrt(kg)).
    pub rotation: Vec<[f64; 3]>,
}

/// The boundary field of every mode: the `section_field` of a `squeal-wheel-modal/2` file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionField {
    /// +1: the section's axial z is the wheel frame's +y; -1: -y.
    pub axial_sign: f64,
    /// (r, z) of the nominal contact point 0 in the section, m.
    pub nominal_point_m: [f64; 2],
    /// (r, z) of the boundary nodes, m.
    pub nodes_m: Vec<[f64; 2]>,
    /// Boundary edges as (end, middle, end) node indices.
    pub edges: Vec<[usize; 3]>,
    /// One field per harmonic mode (pair or n = 0 mode).
    pub harmonics: Vec<HarmonicField>,
}

/// A point of the stored boundary, ready to evaluate fields at: interpolation weights on an
/// edge and the FE angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldPoint {
    /// Edge of [`SectionField::edges`].
    pub edge: usize,
    /// Quadratic Lagrange weights of the edge's (end, middle, end) nodes.
    pub weights: [f64; 3],
    /// (r_b, z_b) of the boundary point, m.
    pub section_m: [f64; 2],
    /// Distance from the contact's section point to the boundary point, m.
    pub distance_m: f64,
    /// FE angle th = s x / r_b, rad.
    pub theta_rad: f64,
}

fn invalid(field: impl Into<String>, message: impl Into<String>) -> WheelModalError {
    WheelModalError::SectionField {
        field: field.into(),
        message: message.into(),
    }
}

impl SectionField {
    /// The nearest point of the stored boundary to the contact at the wheel-frame offset
    /// `offset_m` from point 0 (module documentation).
    pub fn locate(&self, offset_m: [f64; 3]) -> FieldPoint {
        let [r0, z0] = self.nominal_point_m;
        let p = [r0 + offset_m[2], z0 + self.axial_sign * offset_m[1]];
        let mut best = (f64::INFINITY, 0, 0.0);
        for (e, edge) in self.edges.iter().enumerate() {
            let a = self.nodes_m[edge[0]];
            let b = self.nodes_m[edge[2]];
            let d = [b[0] - a[0], b[1] - a[1]];
            let t = (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1]))
                .clamp(0.0, 1.0);
            let q = [a[0] + t * d[0], a[1] + t * d[1]];
            let dist = (p[0] - q[0]).hypot(p[1] - q[1]);
            if dist < best.0 {
                best = (dist, e, t);
            }
        }
        let (distance_m, edge, t) = best;
        let weights = [
            (1.0 - t) * (1.0 - 2.0 * t),
            4.0 * t * (1.0 - t),
            t * (2.0 * t - 1.0),
        ];
        let section_m = self.interpolate(edge, &weights, &self.nodes_m);
        FieldPoint {
            edge,
            weights,
            section_m,
            distance_m,
            theta_rad: self.axial_sign * offset_m[0] / section_m[0],
        }
    }

    fn interpolate<const N: usize>(
        &self,
        edge: usize,
        weights: &[f64; 3],
        values: &[[f64; N]],
    ) -> [f64; N] {
        let nodes = self.edges[edge];
        std::array::from_fn(|c| {
            weights[0] * values[nodes[0]][c]
                + weights[1] * values[nodes[1]][c]
                + weights[2] * values[nodes[2]][c]
        })
    }

    /// The motion `[ux, uy, uz, rx, ry, rz]` (wheel frame, point 0's axes) of `mode`, whose
    /// field is `harmonic`, at `point`.
    pub fn motion(&self, harmonic: &HarmonicField, mode: &Mode, point: &FieldPoint) -> [f64; 6] {
        let u = self.interpolate(point.edge, &point.weights, &harmonic.displacement);
        let w = self.interpolate(point.edge, &point.weights, &harmonic.rotation);
        let th = point.theta_rad;
        let [ur, ut, uz, wr, wt, wz] = member_motion(mode.nodal_diameters, mode.member, th, &u, &w);
        let (sn, c) = th.sin_cos();
        let s = self.axial_sign;
        [
            s * (ur * sn + ut * c),
            s * uz,
            ur * c - ut * sn,
            s * (wr * sn + wt * c),
            s * wz,
            wr * c - wt * sn,
        ]
    }

    /// Index of the harmonic field of every mode, checking every rule of the format
    /// (docs/wheel-modal.md) against the model's modes.
    pub(crate) fn harmonic_of_modes(&self, modes: &[Mode]) -> Result<Vec<usize>, WheelModalError> {
        if ![1.0, -1.0].contains(&self.axial_sign) {
            return Err(invalid(
                "section_field.axial_sign",
                format!("{}; allowed: +1 or -1", self.axial_sign),
            ));
        }
        let in_section = |v: &[f64; 2]| v[0].abs() < 5.0 && v[1].abs() < 5.0;
        if !(in_section(&self.nominal_point_m) && self.nominal_point_m[0] > 0.0) {
            return Err(invalid(
                "section_field.nominal_point_m",
                format!(
                    "{:?}; allowed: 0 < r < 5 m, |z| < 5 m",
                    self.nominal_point_m
                ),
            ));
        }
        if let Some(i) = self
            .nodes_m
            .iter()
            .position(|v| !(in_section(v) && v[0] > 0.0))
        {
            return Err(invalid(
                format!("section_field.nodes_m[{i}]"),
                format!("{:?}; allowed: 0 < r < 5 m, |z| < 5 m", self.nodes_m[i]),
            ));
        }
        if self.edges.is_empty() {
            return Err(invalid(
                "section_field.edges",
                "empty; allowed: at least one edge",
            ));
        }
        for (e, edge) in self.edges.iter().enumerate() {
            let field = format!("section_field.edges[{e}]");
            if edge.iter().any(|&i| i >= self.nodes_m.len()) {
                return Err(invalid(
                    field,
                    format!(
                        "{edge:?}; allowed: node indices below {}",
                        self.nodes_m.len()
                    ),
                ));
            }
            let (a, b) = (self.nodes_m[edge[0]], self.nodes_m[edge[2]]);
            let has_length = (a[0] - b[0]).hypot(a[1] - b[1]) > 0.0;
            if !has_length {
                return Err(invalid(
                    field,
                    "end nodes at the same point; allowed: an edge of non-zero length",
                ));
            }
        }
        let mut of_mode: Vec<Option<usize>> = vec![None; modes.len()];
        for (h, field) in self.harmonics.iter().enumerate() {
            let path = format!("section_field.harmonics[{h}]");
            for (name, values) in [
                ("displacement", &field.displacement),
                ("rotation", &field.rotation),
            ] {
                if values.len() != self.nodes_m.len() {
                    return Err(invalid(
                        format!("{path}.{name}"),
                        format!(
                            "{} entries; allowed: one per node ({})",
                            values.len(),
                            self.nodes_m.len()
                        ),
                    ));
                }
                if let Some(i) = values
                    .iter()
                    .position(|v| !v.iter().all(|x| x.abs() <= MAX_SHAPE))
                {
                    return Err(invalid(
                        format!("{path}.{name}[{i}]"),
                        format!(
                            "{:?}; allowed: finite numbers with |value| <= 1e6",
                            values[i]
                        ),
                    ));
                }
            }
            let members: Vec<Option<Member>> = field
                .modes
                .iter()
                .map(|&m| modes.get(m).map(|mode| mode.member))
                .collect::<Option<_>>()
                .ok_or_else(|| {
                    invalid(
                        format!("{path}.modes"),
                        format!(
                            "{:?}; allowed: mode indices below {}",
                            field.modes,
                            modes.len()
                        ),
                    )
                })?;
            let n = field.modes.first().map(|&m| modes[m].nodal_diameters);
            let same_n = field
                .modes
                .iter()
                .all(|&m| Some(modes[m].nodal_diameters) == n);
            let complete = match n {
                Some(0) => members == [None],
                Some(_) => {
                    members == [Some(Member::Cos), Some(Member::Sin)]
                        || members == [Some(Member::Sin), Some(Member::Cos)]
                }
                None => false,
            };
            if !(same_n && complete) {
                return Err(invalid(
                    format!("{path}.modes"),
                    format!(
                        "{:?}; allowed: one n = 0 mode (member null) or the cos and sin members of one pair",
                        field.modes
                    ),
                ));
            }
            for &m in &field.modes {
                if of_mode[m].replace(h).is_some() {
                    return Err(invalid(
                        format!("{path}.modes"),
                        format!("mode {m} has two fields; allowed: one"),
                    ));
                }
            }
        }
        let of_mode = of_mode
            .iter()
            .enumerate()
            .map(|(m, h)| {
                h.ok_or_else(|| {
                    invalid(
                        "section_field.harmonics",
                        format!("modes[{m}] has no field; allowed: every mode in one harmonic"),
                    )
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let nominal = self.locate([0.0; 3]);
        for (m, (mode, &h)) in modes.iter().zip(&of_mode).enumerate() {
            let at = self.motion(&self.harmonics[h], mode, &nominal);
            let scale = mode.shape.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let tol = NOMINAL_RELATIVE_TOLERANCE * scale;
            let agrees = |c: usize| (at[c] - mode.shape[c]).abs() <= tol; // false for NaN
            if let Some(c) = (0..6).find(|&c| !agrees(c)) {
                return Err(invalid(
                    format!("section_field.harmonics[{h}]"),
                    format!(
                        "the field at the nominal point gives {} for modes[{m}].shape[{c}] = {}; allowed: within 1e-6 of the largest shape entry",
                        at[c], mode.shape[c]
                    ),
                ));
            }
        }
        Ok(of_mode)
    }
}
