//! The 6x6 rail mobility at the rail reference point and its transfer to contact points.
//!
//! Reference point: top of the head on the head centre line, under the wheel's nominal
//! contact point 0; axes of docs/design.md (x forward, y right, z down), DOFs `ux uy uz rx ry rz`.
//! The sub-models are uncoupled in their own reference points and meet through rigid
//! transfers (squeal-frames, `Y_ref = T(r) Y_b T(r)^T`, `r` the head top relative to the
//! sub-model's point):
//!
//! * at the centroid (depth `z_c`): vertical bending (`uz`, `ry = -phi`, `My = -M_phi`) and
//!   the rod (`ux`). A head force `F_x` thus also loads the beam with `M_y = -z_c F_x` and the
//!   head moves by `u_c - z_c ry`: the coupling of a head load with vertical bending;
//! * at the shear centre (depth `z_s`, one-beam model) or at the head centroid (two-beam
//!   model): `uy`, `rx = theta`, `rz` the head's yaw (`psi + z_s theta'` for one beam, the
//!   warping rotation of the head included: [`crate::lateral`]; the head beam's `psi_h` for
//!   two). A lateral force at the head top, above the shear centre, applies `M_x = z_s F_y`
//!   and twists the rail (right-handed, z down: head to +y).
//!
//! Point receptances are taken at `x = 0` (entries odd in `k` vanish there), mobility
//! `Y = i w alpha`. Each sub-block is a driving-point mobility of a passive, reciprocal
//! waveguide and the transfer is a congruence, so `Y` is symmetric with `Re Y` positive
//! semidefinite. Assumption: the section is symmetric about its vertical centre line (the
//! lateral offset of a grooved rail's web and its product of inertia are not modelled), so
//! vertical and lateral motions do not couple.

use num_complex::Complex64 as C;
use squeal_frames::{ContactPoint, Mat6, congruence, rigid_transfer};

use crate::error::TrackError;
use crate::longitudinal::rod_receptance;
use crate::support::Direction;
use crate::track::{SupportedRail, Track};
use crate::vertical::BeamTheory;

/// Which lateral/torsion model to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LateralModel {
    /// Rigid cross-section: lateral bending + torsion with warping ([`crate::LateralBeam`]).
    OneBeam,
    /// Head and foot beams coupled by the flexible web ([`crate::TwoBeam`]) when the section
    /// has parts (built-in sections whose lateral numbers were not overridden); falls back
    /// to `OneBeam` otherwise ([`uses_web_model`] tells which).
    #[default]
    TwoBeam,
}

/// Tuning knobs of the mobility models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct MobilityParams {
    /// Beam theory for vertical bending.
    pub vertical_theory: BeamTheory,
    /// Lateral/torsion model.
    pub lateral_model: LateralModel,
}

const ZERO: C = C::new(0.0, 0.0);

/// Whether the two-beam model is used for `rail` with `params`.
pub fn uses_web_model(rail: &SupportedRail, params: &MobilityParams) -> bool {
    params.lateral_model == LateralModel::TwoBeam && rail.section.parts.is_some()
}

/// The 6x6 rail mobility (m/(N s), rad/(N m s), ...) at the rail reference point at angular
/// frequency `omega` (rad/s, > 0).
pub fn rail_mobility(
    track: &Track,
    omega: f64,
    params: &MobilityParams,
) -> Result<Mat6<C>, TrackError> {
    let rail = match track {
        Track::Rigid => return Ok([[ZERO; 6]; 6]),
        Track::Supported(r) => r,
    };
    if !(omega.is_finite() && omega > 0.0) {
        return Err(crate::error::out_of_range(
            "omega",
            omega,
            "a finite angular frequency > 0 rad/s",
        ));
    }
    let iw = C::new(0.0, omega);
    let sup = &rail.support;
    // Centroid block: rod and vertical beam.
    let mut yc = [[ZERO; 6]; 6];
    let ea = rail.material.young() * rail.section.area_m2;
    yc[0][0] = iw
        * rod_receptance(
            ea,
            rail.mass_per_m(),
            sup.stiffness_per_m(Direction::Longitudinal, omega),
            omega,
            0.0,
        );
    let v = rail.vertical_beam(params.vertical_theory).receptance(
        sup.stiffness_per_m(Direction::Vertical, omega),
        omega,
        0.0,
    );
    yc[2][2] = iw * v.w_f;
    yc[2][4] = -iw * v.w_m;
    yc[4][2] = -iw * v.phi_f;
    yc[4][4] = iw * v.phi_m;
    // Lateral block at the shear centre (one beam) or the head centroid (two beams).
    let s_y = sup.stiffness_per_m(Direction::Lateral, omega);
    let s_r = sup.stiffness_per_m(Direction::Roll, omega);
    let (a, depth) = match rail.two_beam().filter(|_| uses_web_model(rail, params)) {
        Some(tb) => (
            tb.receptance(s_y, s_r, omega, 0.0)?,
            tb.parts.head.centroid_below_head_m,
        ),
        None => (
            rail.lateral_beam().head_receptance(s_y, s_r, omega, 0.0)?,
            rail.section.shear_centre_below_head_m,
        ),
    };
    let n = (a.len() as f64).sqrt().round() as usize;
    // Fields (v, head yaw, theta) of the loaded beam (the head, for two beams) -> (uy, rz, rx).
    let dof = [1usize, 5, 3];
    let mut ys = [[ZERO; 6]; 6];
    for i in 0..3 {
        for j in 0..3 {
            ys[dof[i]][dof[j]] = iw * a[i * n + j];
        }
    }
    let to_head = |y: &Mat6<C>, depth: f64| {
        let t = rigid_transfer([0.0, 0.0, -depth]);
        congruence(&t, y, &t)
    };
    let y1 = to_head(&yc, rail.section.centroid_below_head_m);
    let y2 = to_head(&ys, depth);
    let mut y = [[ZERO; 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            y[i][j] = y1[i][j] + y2[i][j];
        }
    }
    Ok(y)
}

/// The rail mobility at the contact points: `Y_kl = S_k Y_ref S_l^T` (4x4 blocks in the
/// contact DOFs longitudinal, lateral, normal, spin), with the same positions and angles as
/// the wheel's contact points (`squeal_frames::ContactPoint::selector`).
pub fn at_contacts(y_ref: &Mat6<C>, contacts: &[ContactPoint]) -> Vec<Vec<[[C; 4]; 4]>> {
    contacts
        .iter()
        .map(|k| {
            contacts
                .iter()
                .map(|l| congruence(&k.selector(), y_ref, &l.selector()))
                .collect()
        })
        .collect()
}
