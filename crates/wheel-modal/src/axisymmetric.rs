//! Point-0 shapes of the modes of an axisymmetric wheel, from axisymmetric FE results.
//!
//! # Field
//! Cylindrical coordinates (r, theta, z) of the wheel section, right-handed with
//! `e_theta = e_z x e_r`; the nominal contact point 0 lies at theta = 0, at the bottom of the
//! wheel, at radius `r` ([`AxisymmetricPoint::radius_m`]). A mode with n >= 1 nodal diameters
//! is a degenerate pair:
//! - member `cos`: `u_r = U_r cos n th`, `u_th = U_th sin n th`, `u_z = U_z cos n th`;
//! - member `sin`: `u_r = U_r sin n th`, `u_th = -U_th cos n th`, `u_z = U_z sin n th`,
//!   which is the cos member rotated by pi/(2n) about the axle.
//!
//! For n = 0 the field does not depend on theta, `u = (U_r, U_th, U_z)` (one mode, member
//! null). `U` is mass-normalised in 3-D (an FE model with the factor pi, 2 pi for n = 0, in
//! its harmonic mass matrix), so every member is mass-normalised as it stands.
//!
//! # Point-0 shape
//! The small rotation is half the curl of the displacement field, in cylindrical
//! components (the standard expression of the curl in cylindrical coordinates; the small
//! rotation of linear elasticity is w = (1/2) curl u):
//! ```text
//! w_r  = 1/2 (1/r du_z/dth - du_th/dz)
//! w_th = 1/2 (du_r/dz - du_z/dr)
//! w_z  = 1/2 (1/r d(r u_th)/dr - 1/r du_r/dth)
//! ```
//! At theta = 0 the cylindrical unit vectors are, in the wheel frame (x forward, y lateral,
//! z down), `e_r = +z`, `e_z = s y`, `e_th = e_z x e_r = s (y x z) = s x`, with
//! `s` = [`AxisymmetricPoint::axial_sign`]. Hence
//! ```text
//! ux = s u_th,  uy = s u_z,  uz = u_r,   rx = s w_th,  ry = s w_z,  rz = w_r.
//! ```
//!
//! # Handedness (s = -1)
//! The map (e_r, e_th, e_z) -> (z, s x, s y) has determinant s^2 = +1 for either sign: with
//! s = -1 it is the rotation by pi about the wheel's z (radial) axis, not a reflection,
//! because e_th flips together with e_z (the section's cylindrical frame stays right-handed).
//! Rotations are pseudo-vectors, but under a proper rotation pseudo-vectors and vectors
//! transform alike, so the rotations map with the same signs as the displacements, as
//! above. (A reflection would have needed an extra minus sign on rx, ry, rz; the tests
//! check the signs with rigid-body fields and with a numerical curl of the 3-D field.)

use crate::{Family, MAX_FREQUENCY_HZ, Member, Mode, WheelModalError};

/// One mode of an axisymmetric FE model: harmonic n and the section field at the point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisymmetricMode {
    /// Natural frequency in Hz, 0 < f <= [`crate::MAX_FREQUENCY_HZ`].
    pub frequency_hz: f64,
    /// Modal damping ratio, 0 <= zeta < 1.
    pub damping_ratio: f64,
    /// Circumferential harmonic n (nodal diameters).
    pub nodal_diameters: u32,
    /// Family label, copied to both members.
    pub family: Family,
    /// (U_r, U_theta, U_z) at the point, 3-D mass-normalised (m/sqrt(kg)).
    pub amplitude: [f64; 3],
    /// d/dr of (U_r, U_theta, U_z) at the point (1/sqrt(kg)).
    pub d_dr: [f64; 3],
    /// d/dz of (U_r, U_theta, U_z) at the point (1/sqrt(kg)).
    pub d_dz: [f64; 3],
}

/// Where point 0 lies in the section and how the section's axis maps to the wheel frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisymmetricPoint {
    /// r of the point (nominal contact point 0 on the tread), in m, 0 < r < 5.
    pub radius_m: f64,
    /// +1: the section's axial z axis is the wheel frame's +y; -1: -y.
    pub axial_sign: f64,
}

/// The theta-factors `(g_r, g_th)` of a member at the angle `theta` (rad): the displacement
/// is `(U_r g_r, U_th g_th, U_z g_r)` and the rotation `(W_r g_th, W_th g_r, W_z g_th)` (see
/// [`rotation_amplitude`]). Cos member `(cos n th, sin n th)`, sin member
/// `(sin n th, -cos n th)`, n = 0 (member null) `(1, 1)`.
pub fn member_factors(n: u32, member: Option<Member>, theta_rad: f64) -> (f64, f64) {
    let (s, c) = (f64::from(n) * theta_rad).sin_cos();
    match member {
        Some(Member::Cos) => (c, s),
        Some(Member::Sin) => (s, -c),
        None => (1.0, 1.0),
    }
}

/// The rotation amplitudes `(W_r, W_th, W_z)` of harmonic n at a section point of radius
/// `r` (m), from the displacement amplitudes and their r- and z-derivatives: half the curl
/// (module documentation) with the theta-derivatives of the member factors taken out,
/// ```text
/// W_r  = -1/2 (n U_z / r + dU_th/dz)
/// W_th =  1/2 (dU_r/dz - dU_z/dr)
/// W_z  =  1/2 (U_th / r + dU_th/dr + n U_r / r)
/// ```
/// so that the rotation of a member is `(W_r g_th, W_th g_r, W_z g_th)` with the factors of
/// [`member_factors`]: e.g. for the cos member `w_r = 1/2 (1/r du_z/dth - du_th/dz)
/// = 1/2 (-n U_z / r - dU_th/dz) sin n th`. For n = 0 the terms in n vanish and the
/// rotation is W itself.
pub fn rotation_amplitude(
    n: u32,
    r: f64,
    u: &[f64; 3],
    d_dr: &[f64; 3],
    d_dz: &[f64; 3],
) -> [f64; 3] {
    let n = f64::from(n);
    [
        -(0.5 * (n * u[2] / r + d_dz[1])),
        0.5 * (d_dz[0] - d_dr[2]),
        0.5 * (u[1] / r + d_dr[1] + n * u[0] / r),
    ]
}

/// Displacement and rotation of one member at the angle `theta_rad`, in cylindrical
/// components `[u_r, u_th, u_z, w_r, w_th, w_z]`.
pub(crate) fn member_motion(
    n: u32,
    member: Option<Member>,
    theta_rad: f64,
    u: &[f64; 3],
    w: &[f64; 3],
) -> [f64; 6] {
    let (gr, gt) = member_factors(n, member, theta_rad);
    [
        u[0] * gr,
        u[1] * gt,
        u[2] * gr,
        w[0] * gt,
        w[1] * gr,
        w[2] * gt,
    ]
}

/// The six point-0 components of one member (see the module documentation).
fn point_shape(
    m: &AxisymmetricMode,
    member: Option<Member>,
    point: &AxisymmetricPoint,
) -> [f64; 6] {
    let w = rotation_amplitude(
        m.nodal_diameters,
        point.radius_m,
        &m.amplitude,
        &m.d_dr,
        &m.d_dz,
    );
    let [ur, ut, uz, wr, wt, wz] = member_motion(m.nodal_diameters, member, 0.0, &m.amplitude, &w);
    let s = point.axial_sign;
    [s * ut, s * uz, ur, s * wt, s * wz, wr]
}

fn check(
    mode: usize,
    field: &str,
    value: f64,
    ok: bool,
    allowed: &'static str,
) -> Result<(), WheelModalError> {
    if ok {
        Ok(())
    } else {
        Err(WheelModalError::AxisymmetricField {
            mode,
            field: field.to_string(),
            value,
            allowed,
        })
    }
}

/// Wheel-frame modes (shapes at point 0) from the modes of an axisymmetric model.
///
/// Each n >= 1 mode gives two modes, `cos` then `sin` member, with the same frequency,
/// damping and family; each n = 0 mode gives one mode with member null. The output order
/// follows the input. Errors name the input mode, the field and the allowed range; the
/// point's errors are [`WheelModalError::Argument`] on `point.radius_m` / `point.axial_sign`.
pub fn modes_from_axisymmetric(
    modes: &[AxisymmetricMode],
    point: &AxisymmetricPoint,
) -> Result<Vec<Mode>, WheelModalError> {
    // Railway wheels have radii of 0.3-0.6 m; 5 m or more is a value in mm passed as m.
    if !(point.radius_m > 0.0 && point.radius_m < 5.0) {
        return Err(WheelModalError::Argument {
            field: "point.radius_m",
            value: point.radius_m,
            allowed: "0 < radius_m < 5 (m)",
        });
    }
    if ![1.0, -1.0].contains(&point.axial_sign) {
        return Err(WheelModalError::Argument {
            field: "point.axial_sign",
            value: point.axial_sign,
            allowed: "+1 or -1",
        });
    }
    let mut out = Vec::with_capacity(2 * modes.len());
    for (i, m) in modes.iter().enumerate() {
        let f = m.frequency_hz;
        check(
            i,
            "frequency_hz",
            f,
            f > 0.0 && f <= MAX_FREQUENCY_HZ,
            "0 < frequency_hz <= 1e8 (Hz)",
        )?;
        let z = m.damping_ratio;
        check(
            i,
            "damping_ratio",
            z,
            z.is_finite() && (0.0..1.0).contains(&z),
            "0 <= damping_ratio < 1",
        )?;
        for (name, v) in [
            ("amplitude", &m.amplitude),
            ("d_dr", &m.d_dr),
            ("d_dz", &m.d_dz),
        ] {
            for (c, x) in v.iter().enumerate() {
                check(
                    i,
                    &format!("{name}[{c}]"),
                    *x,
                    x.is_finite(),
                    "a finite number",
                )?;
            }
        }
        let members: &[Option<Member>] = if m.nodal_diameters == 0 {
            &[None]
        } else {
            &[Some(Member::Cos), Some(Member::Sin)]
        };
        for &member in members {
            out.push(Mode {
                frequency_hz: m.frequency_hz,
                damping_ratio: m.damping_ratio,
                family: m.family,
                nodal_diameters: m.nodal_diameters,
                member,
                shape: point_shape(m, member, point),
            });
        }
    }
    Ok(out)
}
