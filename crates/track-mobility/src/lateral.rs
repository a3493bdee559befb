//! Lateral bending coupled with torsion about the shear centre (one beam).
//!
//! Fields `v` (lateral displacement of the shear centre), `psi` (section rotation about z,
//! the yaw `rz`, `= dv/dx` in the Euler-Bernoulli limit) and `theta` (twist about x, `rx`).
//! Timoshenko lateral bending plus Vlasov torsion with warping; the centroid lies `e` above
//! the shear centre (its lateral displacement is `v + e theta`), the support acts at the
//! foot, `a` below the shear centre (lateral deflection there `v - a theta`), with roll
//! stiffness `s_r`:
//!
//! ```text
//! D_vv = kG*A k^2 - rho A w^2 + s_y           D_vpsi = -i k kG*A,  D_psiv = +i k kG*A
//! D_psipsi = E*I_l k^2 + kG*A - rho I_l w^2   D_vtheta = D_thetav = -rho A e w^2 - a s_y
//! D_thetatheta = E*Gamma k^4 + G*J k^2 - rho (I_p + A e^2) w^2 + a^2 s_y + s_r
//! ```
//!
//! (Timoshenko beam: Graff 1975, Sect. 3.4; torsion with warping and the shear-centre /
//! centroid offset: Vlasov, Thin-walled Elastic Beams, 1961, Ch. V, and Gere, J. Struct.
//! Div. ASCE 80, 1954; applied to rails by Wu & Thompson, JASA 106, 1999, Sect. II, and
//! Thompson, Railway Noise and Vibration, 2009, Sect. 3.6.) The receptances are the residue
//! sums of [`crate::wavenumber`] over the four roots in `k^2` of `det D`. Validity: the
//! cross-section is rigid, so the model holds up to about 1.5 kHz; above that the web bends
//! and the head moves laterally on it (Wu & Thompson 1999): use [`crate::web`].
//!
//! # Yaw of the head
//! `psi` is the yaw of the section about the shear centre; the head, `z_s` above it, also
//! turns under non-uniform torsion. Vlasov's sectorial-area law gives the axial (warping)
//! displacement `u_x = -omega theta'`, `omega` the sectorial coordinate about the shear
//! centre (Vlasov 1961, Ch. I, Sect. 3-4); along the centre line of a flange at distance `z_s`
//! from the shear centre `d omega / dy = z_s`, so the flange turns about the vertical axis by
//! `z_s theta'` besides the bending rotation: it bends laterally with the deflection
//! `v + z_s theta` (the flange bending of an I-beam in non-uniform torsion: Timoshenko & Gere,
//! Theory of Elastic Stability, 1961, Sect. 5.2, flange deflection `(h/2) phi`). The head's
//! yaw is therefore
//!
//! ```text
//! rz_head = psi + z_s theta'      (Euler-Bernoulli: v' + z_s theta' = (v + z_s theta)')
//! ```
//!
//! and, by virtual work, a yaw moment `M_z` on the head loads the beam with the moment `M_z`
//! on `psi` and the bimoment `z_s M_z` on `theta'`. [`LateralBeam::head_receptance`] gives the
//! receptance in `(v, rz_head, theta)`: with `d/dx <-> -i k` the outputs are `C(k) U`,
//! `C = I - i k z_s E_(psi,theta)`, and the receptance is that of `C D^-1 C(-k)^T`
//! ([`crate::wavenumber`]). The `rz_head` point entry contains `z_s^2 k^2 (D^-1)_thetatheta
//! ~ z_s^2 / (E*Gamma k^2)`: it needs the warping stiffness (`Gamma > 0`; without it a
//! concentrated yaw moment meets a section that warps freely, and its point receptance is
//! infinite). Assumption: the head is the flange whose centre line is at the head top, the
//! thin-walled idealisation behind `Gamma` and `z_s` themselves ([`crate::section`]).

use num_complex::Complex64 as C;

use crate::error::TrackError;
use crate::wavenumber::{PolyMatrix, Residues};

/// Parameters of the one-beam lateral/torsion model (complex stiffnesses include the loss).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralBeam {
    /// `E* I_l`, N m^2.
    pub ei: C,
    /// `kappa_l G* A`, N.
    pub gak: C,
    /// `G* J`, N m^2.
    pub gj: C,
    /// `E* Gamma`, N m^4.
    pub e_gamma: C,
    /// `rho A`, kg/m.
    pub mass_per_m: f64,
    /// `rho I_l`, kg m.
    pub rotary_inertia: f64,
    /// `rho I_p` (polar, about the centroid), kg m.
    pub polar_inertia: f64,
    /// Height of the centroid above the shear centre, m.
    pub centroid_above_sc_m: f64,
    /// Depth of the support (foot underside) below the shear centre, m.
    pub support_below_sc_m: f64,
    /// Height of the head (the rail reference point) above the shear centre, `z_s`, m.
    pub head_above_sc_m: f64,
}

impl LateralBeam {
    /// The dynamic stiffness matrix `D(k)` (row-major) at a complex wavenumber `k` (1/m).
    pub fn stiffness_matrix(&self, s_y: C, s_r: C, omega: f64, k: C) -> Vec<C> {
        self.dynamic_stiffness(s_y, s_r, omega).eval(k)
    }

    /// Receptance matrix (row-major, fields in the order of the module docs) at `x` (m) from
    /// a unit load at 0, by residues.
    pub fn receptance(&self, s_y: C, s_r: C, omega: f64, x: f64) -> Result<Vec<C>, TrackError> {
        Ok(Residues::new(
            &self.dynamic_stiffness(s_y, s_r, omega),
            omega / (2.0 * std::f64::consts::PI),
        )?
        .at(x))
    }

    /// Receptance matrix (row-major) in `(v, rz_head, theta)` at `x` (m) from a unit load at
    /// 0: as [`LateralBeam::receptance`] with the section's yaw `psi` replaced by the head's
    /// yaw `psi + z_s theta'` (module docs), and its load by the head's yaw moment. Fails for
    /// a zero warping constant, where the head's point yaw receptance is infinite.
    pub fn head_receptance(
        &self,
        s_y: C,
        s_r: C,
        omega: f64,
        x: f64,
    ) -> Result<Vec<C>, TrackError> {
        if self.e_gamma.norm() == 0.0 {
            return Err(crate::error::out_of_range(
                "rail.warping_constant_m6",
                0.0,
                "a warping constant > 0 for the one-beam model (the head's yaw z_s theta' \
                 needs warping stiffness)",
            ));
        }
        let d = self.dynamic_stiffness(s_y, s_r, omega);
        let mut c = PolyMatrix::zeros(&d.parity);
        for i in 0..3 {
            c.add(i, i, 0, C::new(1.0, 0.0));
        }
        c.add(1, 2, 1, C::new(0.0, -self.head_above_sc_m));
        Ok(Residues::new(&d, omega / (2.0 * std::f64::consts::PI))?
            .transformed(&c)
            .at(x))
    }

    /// `D(k)` at `omega` for lateral support `s_y` (N/m^2) and roll support `s_r` (N/rad).
    pub(crate) fn dynamic_stiffness(&self, s_y: C, s_r: C, omega: f64) -> PolyMatrix {
        let w2 = omega * omega;
        let (e, a) = (self.centroid_above_sc_m, self.support_below_sc_m);
        let mut d = PolyMatrix::zeros(&[1.0, -1.0, 1.0]);
        d.add(0, 0, 2, self.gak);
        d.add(0, 0, 0, s_y - self.mass_per_m * w2);
        d.add(0, 1, 1, C::new(0.0, -1.0) * self.gak);
        d.add(1, 0, 1, C::new(0.0, 1.0) * self.gak);
        d.add(1, 1, 2, self.ei);
        d.add(1, 1, 0, self.gak - self.rotary_inertia * w2);
        let c = -self.mass_per_m * e * w2 - a * s_y;
        d.add(0, 2, 0, c);
        d.add(2, 0, 0, c);
        d.add(2, 2, 4, self.e_gamma);
        d.add(2, 2, 2, self.gj);
        let i0 = self.polar_inertia + self.mass_per_m * e * e;
        d.add(2, 2, 0, a * a * s_y + s_r - i0 * w2);
        d
    }
}
