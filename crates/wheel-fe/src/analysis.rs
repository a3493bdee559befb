//! The driver: mesh a section, solve every harmonic group, classify, damp, and hand the
//! modes to `wheel_modal`.
//!
//! Groups are solved in the order n = 0 axial/radial, n = 0 torsional, n = 1, 2, ...,
//! `max_nodal_diameters`. With [`Params::stop_at_empty_harmonic`] the loop stops at the
//! first n ≥ 2 without a mode below `max_hz`: the lowest natural frequency of a wheel
//! section grows with n from n = 2 on (ring and plate bending both stiffen with n), so no
//! higher n can contribute.
//!
//! **Classification.** The family is the displacement component with the largest share of
//! the modal kinetic energy `∫ ρ U_c² r dr dz` over the whole section: U_z → axial,
//! U_r → radial, U_θ → circumferential (n ≥ 1) or torsional (the n = 0 U_θ group).
//! **Nodal circles** are counted as sign changes, along the radius, of that dominant
//! component averaged over radial bins of the section (bins whose mean is below
//! [`Params::nodal_circle_threshold`] of the largest are skipped, so that near-zero noise does
//! not count). Both are labels for people and for the damping rules; the physics is in
//! the mode shapes.

use faer::Mat;
use wheel_modal::{
    AxisymmetricMode, AxisymmetricPoint, Family, WheelModel, modes_from_axisymmetric,
};

use crate::assembly::{DofMap, Group, HubSupport, assemble};
use crate::axisymmetric::ElementParams;
use crate::damping::ModeForDamping;
use crate::eigen::{EigenSolver, LanczosParams, generalized_eigen};
use crate::error::{Result, WheelFeError};
use crate::mesh::{Mesh, mesh_blocks};
use crate::quad9::{gauss, shape_at};
use crate::section::Section;

/// Tuning knobs of the analysis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Element options (reduced volumetric integration threshold).
    pub element: ElementParams,
    /// Eigen-solver (default Lanczos).
    pub solver: EigenSolver,
    /// Lanczos options.
    pub lanczos: LanczosParams,
    /// Modes below this frequency (Hz) are rigid-body modes: their frequency is reported as
    /// 0 and they are left out of the wheel modal model (default 1 Hz).
    pub rigid_body_hz: f64,
    /// Relative threshold of the nodal-circle count (default 0.1).
    pub nodal_circle_threshold: f64,
    /// Number of radial bins of the nodal-circle count (default 48).
    pub nodal_circle_bins: usize,
    /// Stop at the first n ≥ 2 without modes below `max_hz` (default true).
    pub stop_at_empty_harmonic: bool,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            element: ElementParams::default(),
            solver: EigenSolver::Lanczos,
            lanczos: LanczosParams::default(),
            rigid_body_hz: 1.0,
            nodal_circle_threshold: 0.1,
            nodal_circle_bins: 48,
            stop_at_empty_harmonic: true,
        }
    }
}

/// Progress report, one per solved group.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// The group just solved.
    pub group: Group,
    /// How many groups are done (1-based).
    pub done: usize,
    /// Largest number of groups (some may be skipped by the early stop).
    pub total: usize,
    /// Reduced DOFs of the group.
    pub dofs: usize,
    /// Modes found below `max_hz` in this group.
    pub modes_found: usize,
    /// Wall-clock seconds spent on this group.
    pub seconds: f64,
}

/// One computed mode of the section.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FeMode {
    /// Natural frequency (Hz); 0 for rigid-body modes.
    pub frequency_hz: f64,
    /// Modal damping ratio from the section's rule.
    pub damping_ratio: f64,
    /// Group (n and, for n = 0, which of the two).
    pub group: Group,
    /// Circumferential harmonic n.
    pub nodal_diameters: u32,
    /// Family label.
    pub family: Family,
    /// Nodal circles (see the module documentation).
    pub nodal_circles: u32,
    /// Whether this is a rigid-body mode (below `Params::rigid_body_hz`).
    pub rigid_body: bool,
    /// Shares of the kinetic energy in U_r, U_θ, U_z.
    pub kinetic_fractions: [f64; 3],
    /// Shares of the strain energy in each region (order of `Mesh::regions`).
    pub strain_energy_fractions: Vec<f64>,
    /// Nodal field (U_r, U_θ, U_z) per mesh node, 3-D mass-normalised (m/√kg).
    #[serde(skip)]
    pub field: Vec<[f64; 3]>,
}

/// A raw eigen-solution of one group.
#[derive(Debug, Clone)]
pub struct GroupModes {
    /// Eigenvalues ω² (rad²/s²), ascending.
    pub omega2: Vec<f64>,
    /// Nodal fields (U_r, U_θ, U_z) per node, one per eigenvalue, with φᵀ M φ = 1.
    pub fields: Vec<Vec<[f64; 3]>>,
    /// Strain energy per region (J at unit modal amplitude, ½ φᵀ K_region φ).
    pub region_energy: Vec<Vec<f64>>,
    /// Reduced DOF count.
    pub dofs: usize,
}

/// Assemble and solve one group on a mesh: all modes with f ≤ `max_hz`.
pub fn solve_group(
    mesh: &Mesh,
    hub: &HubSupport,
    group: Group,
    max_hz: f64,
    params: &Params,
) -> Result<GroupModes> {
    let dofs = DofMap::new(mesh, group, hub);
    let asm = assemble(mesh, group, hub, &dofs, &params.element);
    let max_lambda = (2.0 * std::f64::consts::PI * max_hz).powi(2);
    let (omega2, phi) =
        generalized_eigen(&asm.k, &asm.m, max_lambda, params.solver, &params.lanczos).map_err(
            |message| WheelFeError::Eigen {
                harmonic: group.n(),
                message,
            },
        )?;
    let fields: Vec<Vec<[f64; 3]>> = (0..omega2.len()).map(|j| expand(&dofs, &phi, j)).collect();
    let region_energy = fields
        .iter()
        .map(|f| {
            let mut e = vec![0.0; mesh.regions.len()];
            for (el, ke) in mesh.elements.iter().zip(&asm.element_k) {
                let u: Vec<f64> = el.nodes.iter().flat_map(|&v| f[v]).collect();
                let mut s = 0.0;
                for a in 0..27 {
                    let row = &ke[a * 27..(a + 1) * 27];
                    s += u[a] * row.iter().zip(&u).map(|(k, x)| k * x).sum::<f64>();
                }
                e[el.region] += 0.5 * s;
            }
            e
        })
        .collect();
    Ok(GroupModes {
        omega2,
        fields,
        region_energy,
        dofs: dofs.count,
    })
}

fn expand(dofs: &DofMap, phi: &Mat<f64>, j: usize) -> Vec<[f64; 3]> {
    dofs.map
        .iter()
        .map(|entry| std::array::from_fn(|c| entry[c].map_or(0.0, |(d, coef)| coef * phi[(d, j)])))
        .collect()
}

/// Kinetic energy shares ∫ρU_c² r dA / Σ (the θ factor cancels).
fn kinetic_fractions(mesh: &Mesh, field: &[[f64; 3]]) -> [f64; 3] {
    let mut t = [0.0; 3];
    for el in &mesh.elements {
        let x: [[f64; 2]; 9] = std::array::from_fn(|i| mesh.nodes[el.nodes[i]]);
        let rho = mesh.regions[el.region].material.density;
        for &(xi, wx) in gauss(3) {
            for &(eta, wy) in gauss(3) {
                let s = shape_at(&x, xi, eta);
                let w = rho * wx * wy * s.det_j * s.r;
                for c in 0..3 {
                    let u: f64 = (0..9).map(|i| s.n[i] * field[el.nodes[i]][c]).sum();
                    t[c] += w * u * u;
                }
            }
        }
    }
    let total: f64 = t.iter().sum();
    if total > 0.0 { t.map(|v| v / total) } else { t }
}

fn nodal_circles(mesh: &Mesh, field: &[[f64; 3]], c: usize, params: &Params) -> u32 {
    let r0 = mesh.min_radius();
    let r1 = mesh.nodes.iter().map(|p| p[0]).fold(f64::MIN, f64::max);
    let nb = params.nodal_circle_bins.max(2);
    let mut sum = vec![0.0; nb];
    let mut cnt = vec![0usize; nb];
    for (p, u) in mesh.nodes.iter().zip(field) {
        let b = (((p[0] - r0) / (r1 - r0) * nb as f64) as usize).min(nb - 1);
        sum[b] += u[c];
        cnt[b] += 1;
    }
    let means: Vec<f64> = sum
        .iter()
        .zip(&cnt)
        .filter(|(_, n)| **n > 0)
        .map(|(s, &n)| s / n as f64)
        .collect();
    let peak = means.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let mut last: Option<bool> = None;
    let mut changes = 0;
    for v in means
        .into_iter()
        .filter(|v| v.abs() > params.nodal_circle_threshold * peak)
    {
        let positive = v > 0.0;
        if last.is_some_and(|l| l != positive) {
            changes += 1;
        }
        last = Some(positive);
    }
    changes
}

/// The result of a section analysis: the mesh and the modes, sorted by frequency.
#[derive(Debug, Clone)]
pub struct WheelFeResult {
    /// Name of the wheel.
    pub name: String,
    /// Source text (from the section file).
    pub source: String,
    /// The mesh (nodes in m, elements, regions).
    pub mesh: Mesh,
    /// The modes, ascending in frequency.
    pub modes: Vec<FeMode>,
    /// Nominal contact point (r, z) in m.
    pub contact_point: [f64; 2],
    /// +1: section z = wheel +y; −1: −y.
    pub axial_sign: f64,
}

/// Mesh and solve a section: every group from n = 0 to `section.max_nodal_diameters`.
/// `progress` is called after every harmonic group.
pub fn solve_section(
    section: &Section,
    params: &Params,
    progress: &mut dyn FnMut(&Progress),
) -> Result<WheelFeResult> {
    let mut groups = vec![Group::AxialRadial0, Group::Torsional0];
    groups.extend((1..=section.max_nodal_diameters).map(|n| Group::Harmonic { n }));
    solve_section_groups(section, &groups, params, progress)
}

/// As [`solve_section`], for the given groups only (e.g. the harmonics a tuning needs).
pub fn solve_section_groups(
    section: &Section,
    groups: &[Group],
    params: &Params,
    progress: &mut dyn FnMut(&Progress),
) -> Result<WheelFeResult> {
    let mesh = mesh_blocks(&section.blocks, &section.regions, &section.mesh)?;
    let contact = mesh
        .locate(section.contact_point[0], section.contact_point[1])
        .ok_or_else(|| WheelFeError::PointOutside {
            field: "contact_point".into(),
            r_mm: section.contact_point[0] * 1e3,
            z_mm: section.contact_point[1] * 1e3,
        })?;
    let total = groups.len();
    let mut modes = Vec::new();
    for (gi, &group) in groups.iter().enumerate() {
        let t0 = std::time::Instant::now();
        let sol = solve_group(&mesh, &section.hub, group, section.max_hz, params)?;
        progress(&Progress {
            group,
            done: gi + 1,
            total,
            dofs: sol.dofs,
            modes_found: sol.omega2.len(),
            seconds: t0.elapsed().as_secs_f64(),
        });
        let empty = sol.omega2.is_empty();
        for ((w2, mut field), energy) in sol
            .omega2
            .into_iter()
            .zip(sol.fields)
            .zip(sol.region_energy)
        {
            // Sign convention (eigenvectors have none): the largest component of the
            // amplitude at the contact point is positive or, if the mode does not move the
            // contact point (< 1e-6 of its largest nodal value), the largest nodal value.
            let at = mesh.evaluate(&contact, &field).value;
            let largest = |it: &mut dyn Iterator<Item = f64>| {
                it.fold(0.0f64, |a, v| if v.abs() > a.abs() { v } else { a })
            };
            let peak_node = largest(&mut field.iter().flatten().copied());
            let peak_at = largest(&mut at.iter().copied());
            let reference = if peak_at.abs() > 1e-6 * peak_node.abs() {
                peak_at
            } else {
                peak_node
            };
            if reference < 0.0 {
                field.iter_mut().flatten().for_each(|v| *v = -*v);
            }
            let f = w2.max(0.0).sqrt() / (2.0 * std::f64::consts::PI);
            let rigid = f < params.rigid_body_hz;
            let kf = kinetic_fractions(&mesh, &field);
            let (family, c) = match group {
                Group::Torsional0 => (Family::Torsional, 1),
                _ => {
                    let c = (0..3).max_by(|&a, &b| kf[a].total_cmp(&kf[b])).unwrap_or(2);
                    (
                        [Family::Radial, Family::Circumferential, Family::Axial][c],
                        c,
                    )
                }
            };
            let total_e: f64 = energy.iter().sum();
            let fractions: Vec<f64> = energy
                .iter()
                .map(|e| if total_e > 0.0 { e / total_e } else { 0.0 })
                .collect();
            modes.push(FeMode {
                frequency_hz: if rigid { 0.0 } else { f },
                damping_ratio: 0.0,
                group,
                nodal_diameters: group.n(),
                family,
                nodal_circles: nodal_circles(&mesh, &field, c, params),
                rigid_body: rigid,
                kinetic_fractions: kf,
                strain_energy_fractions: fractions,
                field,
            });
        }
        if params.stop_at_empty_harmonic && empty && group.n() >= 2 {
            break;
        }
    }
    modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    let damping_in: Vec<ModeForDamping> = modes
        .iter()
        .map(|m| ModeForDamping {
            nodal_diameters: m.nodal_diameters,
            family: m.family,
            frequency_hz: m.frequency_hz,
            energy_weighted_loss_factor: m
                .strain_energy_fractions
                .iter()
                .zip(&mesh.regions)
                .map(|(f, r)| f * r.material.loss_factor)
                .sum(),
        })
        .collect();
    for (m, z) in modes.iter_mut().zip(section.damping.apply(&damping_in)) {
        m.damping_ratio = if m.rigid_body { 0.0 } else { z };
    }
    Ok(WheelFeResult {
        name: section.name.clone(),
        source: section.source.clone(),
        mesh,
        modes,
        contact_point: section.contact_point,
        axial_sign: section.axial_sign,
    })
}

impl WheelFeResult {
    /// The elastic modes (rigid-body modes left out) as `wheel_modal` axisymmetric modes,
    /// with amplitudes and derivatives at the section point (r, z) in m.
    pub fn axisymmetric_modes_at(&self, r: f64, z: f64) -> Result<Vec<AxisymmetricMode>> {
        let loc = self
            .mesh
            .locate(r, z)
            .ok_or_else(|| WheelFeError::PointOutside {
                field: "point".into(),
                r_mm: r * 1e3,
                z_mm: z * 1e3,
            })?;
        Ok(self
            .modes
            .iter()
            .filter(|m| !m.rigid_body)
            .map(|m| {
                let p = self.mesh.evaluate(&loc, &m.field);
                AxisymmetricMode {
                    frequency_hz: m.frequency_hz,
                    damping_ratio: m.damping_ratio,
                    nodal_diameters: m.nodal_diameters,
                    family: m.family,
                    amplitude: p.value,
                    d_dr: p.d_dr,
                    d_dz: p.d_dz,
                }
            })
            .collect())
    }

    /// The wheel modal model at the nominal contact point: both members of every n ≥ 1
    /// pair, shapes `[ux, uy, uz, rx, ry, rz]` through
    /// [`wheel_modal::modes_from_axisymmetric`], and the field on the boundary near the
    /// point ([`WheelFeResult::section_field`]): a `squeal-wheel-modal/2` model, or version
    /// 1 (point-0 shapes only) when the nominal point is not on the section boundary.
    pub fn wheel_model(&self) -> Result<WheelModel> {
        let [r, z] = self.contact_point;
        let ax = self.axisymmetric_modes_at(r, z)?;
        let point = AxisymmetricPoint {
            radius_m: r,
            axial_sign: self.axial_sign,
        };
        let conv = |e: wheel_modal::WheelModalError| WheelFeError::Invalid {
            field: "wheel model".into(),
            message: e.to_string(),
        };
        let modes = modes_from_axisymmetric(&ax, &point).map_err(conv)?;
        let model = WheelModel::new(self.name.clone(), self.source.clone(), modes).map_err(conv)?;
        match self.section_field()? {
            Some(field) => model.with_section_field(field).map_err(conv),
            None => Ok(model),
        }
    }
}
