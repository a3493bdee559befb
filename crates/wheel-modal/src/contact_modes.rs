//! Mode shapes transferred once to the contact points, and the fast contact-frame mobility.
//!
//! # Shapes at a contact ([`ContactShapes`])
//! - `Rigid` (the paper's method, Sect. 3): the point-0 shape moved by a rigid translation
//!   and rotation, `psi_km = S_k phi_m` with `S_k` = rows of `A_k T(r_k)`.
//! - `Field` (a version 2 model): the FE displacement and rotation at the point of the
//!   section boundary nearest the contact, at its angular position
//!   ([`crate::SectionField`]: `phi = x / r_b`), in the wheel frame at point 0's axes,
//!   then in the contact axes: `psi_km = S_k(0) q_m(r_k)` with `S_k(0)` the selector of the
//!   contact's angle at zero offset. It follows the harmonic `cos n phi`, `sin n phi` of the
//!   FE field where the rigid transfer keeps the point-0 values plus `omega x r`, and it
//!   includes the deformation of the section between point 0 and the contact (the flange).
//!   At zero offset both give the same shapes. The residual flexibility (a point-0 matrix)
//!   is moved rigidly with either method.
//!
//! A rigid transfer is linear, so transferring the mobility matrix (docs/design.md, "The
//! loop", step 1, `Y_kl = S_k Y_0 S_l^T` with `S_k` =
//! [`squeal_frames::ContactPoint::selector`]) is the same as transferring every mode shape,
//! `psi_m = [S_1 phi_m; S_2 phi_m]`, and summing
//! ```text
//! Y_ij(w) = sum_m h_m(w) psi_im psi_jm [+ i w (S C S^T)_ij],
//! h_m(w) = i w / (w_m^2 - w^2 + 2 i zeta_m w_m w).
//! ```
//! The products `psi_im psi_jm` (upper triangle, 36 for two contacts) are formed once per
//! case; one frequency then costs one complex factor per pole and 36 real multiply-adds per
//! pole for each of the real and imaginary parts, in two separate arrays of accumulators
//! (structure of arrays) that the compiler vectorises. Modes with the same natural
//! frequency and damping (the members of a degenerate pair) share one pole: their products
//! are summed beforehand, which halves the work for an axisymmetric wheel.

use num_complex::Complex64;
use squeal_frames::ContactPoint;

use crate::section_field::MAX_BOUNDARY_DISTANCE_M;

use crate::mobility::{TWO_PI, check_omega, modal_factor, undamped_resonance};
use crate::{WheelModalError, WheelModel};

/// Poles per block in the evaluation (stack buffers of modal factors).
const POLE_BLOCK: usize = 32;
/// Contact offsets from point 0 must be smaller than this, in m.
const MAX_OFFSET_M: f64 = 1.0;
/// Largest number of contact DOFs (two contacts, 4 each).
const MAX_DOFS: usize = 8;
/// Entries of the upper triangle of an 8x8 matrix (two contacts).
const MAX_PRODUCTS: usize = MAX_DOFS * (MAX_DOFS + 1) / 2;
/// Entries of the upper triangle of a 4x4 matrix (one contact).
const PRODUCTS_ONE: usize = 10;
/// Products summed at once in the modal sum: 2 × 12 accumulators, six AVX2 registers.
const SUM_CHUNK: usize = 12;

/// A contact-frame mobility matrix over the loop DOFs `[x1 y1 z1 s1 x2 y2 z2 s2]`; with one
/// contact only the top-left 4x4 block is used (the rest is zero).
pub type ContactMatrix = [[Complex64; MAX_DOFS]; MAX_DOFS];

/// One mode in contact-frame DOFs: the modal form the loop's state-space analysis needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactModeShape {
    /// Natural frequency w_m, rad/s.
    pub omega_rad_s: f64,
    /// Damping ratio zeta_m.
    pub damping_ratio: f64,
    /// `psi_m = [S_1 phi_m; S_2 phi_m]`, DOFs `[x1 y1 z1 s1 x2 y2 z2 s2]` (m/sqrt(kg) and
    /// rad/(m sqrt(kg))); entries 4..8 are zero with one contact.
    pub shape: [f64; MAX_DOFS],
}

/// How the mode shapes at the contacts are obtained (module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ContactShapes {
    /// Rigid transfer of the point-0 shapes (the paper's method; any model).
    Rigid,
    /// The FE field at each contact (a model with a section field, version 2).
    Field,
}

impl ContactShapes {
    /// The more accurate method the model allows: `Field` with a section field, else
    /// `Rigid` (a version 1 model carries the point-0 shapes only).
    pub fn best_for(model: &WheelModel) -> Self {
        if model.section_field().is_some() {
            Self::Field
        } else {
            Self::Rigid
        }
    }
}

/// The modes of a wheel transferred to one or two contact points (one case).
#[derive(Debug, Clone)]
pub struct ContactModes {
    model: WheelModel,
    contacts: usize,
    /// Per mode, in model order.
    shapes: Vec<ContactModeShape>,
    /// Per distinct pole: w_m and 2 zeta_m w_m.
    pole_omega: Vec<f64>,
    pole_two_zeta_omega: Vec<f64>,
    /// Per distinct pole, the upper-triangle products `psi_i psi_j`, i <= j, row by row (10
    /// for one contact, 36 for two), summed over the modes that share the pole.
    products: Vec<f64>,
    /// `S C S^T`, contact DOFs, if the model has a residual flexibility.
    residual: Option<[[f64; MAX_DOFS]; MAX_DOFS]>,
}

/// Per mode, the contact DOFs of the FE field at every contact: the wheel-frame motion at
/// the boundary point ([`crate::SectionField::motion`]) seen in the contact's axes, through
/// the selector of a contact at zero offset (rows of `A_k`).
fn field_shapes(
    model: &WheelModel,
    contacts: &[ContactPoint],
) -> Result<Vec<[f64; MAX_DOFS]>, WheelModalError> {
    let field = model
        .section_field()
        .ok_or_else(|| WheelModalError::SectionField {
            field: "section_field".into(),
            message: "the model has none (a squeal-wheel-modal/1 file); allowed: contact shapes \"rigid\", or a version 2 model".into(),
        })?;
    let mut points = Vec::with_capacity(contacts.len());
    for (k, c) in contacts.iter().enumerate() {
        let p = field.locate(c.position_m);
        if p.distance_m > MAX_BOUNDARY_DISTANCE_M {
            return Err(WheelModalError::SectionField {
                field: format!("contacts[{k}].position_mm"),
                message: format!(
                    "its section point lies {:.1} mm from the nearest stored boundary point (r, z) = ({:.1}, {:.1}) mm; allowed: within {} mm",
                    p.distance_m * 1e3,
                    p.section_m[0] * 1e3,
                    p.section_m[1] * 1e3,
                    MAX_BOUNDARY_DISTANCE_M * 1e3
                ),
            });
        }
        points.push((p, ContactPoint::new([0.0; 3], c.angle_rad).selector()));
    }
    Ok(model
        .modes()
        .iter()
        .enumerate()
        .map(|(m, mode)| {
            let mut psi = [0.0; MAX_DOFS];
            // Every mode has a harmonic field once the model has a section field.
            if let Some(h) = model.harmonic_field(m) {
                for (k, (p, selector)) in points.iter().enumerate() {
                    let q = field.motion(h, mode, p);
                    for (r, row) in selector.iter().enumerate() {
                        psi[4 * k + r] = row.iter().zip(&q).map(|(s, v)| s * v).sum();
                    }
                }
            }
            psi
        })
        .collect())
}

impl ContactModes {
    /// Transfers the modes of `model` to the contact points (1 or 2; positions in m relative
    /// to point 0, each component smaller than 1 m in magnitude; angles in rad) by rigid
    /// transfer: `ContactModes::with_shapes(model, contacts, ContactShapes::Rigid)`.
    pub fn new(model: &WheelModel, contacts: &[ContactPoint]) -> Result<Self, WheelModalError> {
        Self::with_shapes(model, contacts, ContactShapes::Rigid)
    }

    /// The shapes at the contact points by `method`. `Field` needs a model with a section
    /// field and every contact within [`MAX_BOUNDARY_DISTANCE_M`] of its boundary
    /// (errors [`WheelModalError::SectionField`] otherwise).
    pub fn with_shapes(
        model: &WheelModel,
        contacts: &[ContactPoint],
        method: ContactShapes,
    ) -> Result<Self, WheelModalError> {
        if !(1..=2).contains(&contacts.len()) {
            return Err(WheelModalError::ContactCount {
                count: contacts.len(),
            });
        }
        const POSITION: [&str; 3] = ["position_m[0]", "position_m[1]", "position_m[2]"];
        for (k, c) in contacts.iter().enumerate() {
            for (d, p) in c.position_m.iter().enumerate() {
                // Contacts lie millimetres to centimetres from point 0; a metre or more is
                // almost surely a value in mm passed as m (Table 1 gives mm).
                let in_range = p.abs() < MAX_OFFSET_M; // false for NaN
                if !in_range {
                    return Err(WheelModalError::ContactField {
                        contact: k,
                        field: POSITION[d],
                        value: *p,
                        allowed: "a finite offset from point 0 with |value| < 1 m",
                    });
                }
            }
            if !c.angle_rad.is_finite() {
                return Err(WheelModalError::ContactField {
                    contact: k,
                    field: "angle_rad",
                    value: c.angle_rad,
                    allowed: "a finite angle (rad)",
                });
            }
        }
        let dofs = 4 * contacts.len();
        let selectors: Vec<_> = contacts.iter().map(ContactPoint::selector).collect();
        // Stacked selector rows, one per contact DOF.
        let rows: Vec<[f64; 6]> = selectors.iter().flatten().copied().collect();
        let field_shapes = match method {
            ContactShapes::Rigid => None,
            ContactShapes::Field => Some(field_shapes(model, contacts)?),
        };
        let pairs: Vec<(usize, usize)> = (0..dofs)
            .flat_map(|i| (i..dofs).map(move |j| (i, j)))
            .collect();
        let n_products = pairs.len();

        let mut shapes = Vec::with_capacity(model.modes().len());
        let mut pole_omega: Vec<f64> = Vec::new();
        let mut pole_two_zeta_omega: Vec<f64> = Vec::new();
        let mut products: Vec<f64> = Vec::new();
        for (m, mode) in model.modes().iter().enumerate() {
            let mut psi = [0.0; MAX_DOFS];
            match &field_shapes {
                None => {
                    for (i, row) in rows.iter().enumerate() {
                        psi[i] = row.iter().zip(&mode.shape).map(|(s, p)| s * p).sum();
                    }
                }
                Some(shapes) => psi = shapes[m],
            }
            let omega = TWO_PI * mode.frequency_hz;
            let two_zeta_omega = 2.0 * mode.damping_ratio * omega;
            shapes.push(ContactModeShape {
                omega_rad_s: omega,
                damping_ratio: mode.damping_ratio,
                shape: psi,
            });
            // Same pole (bit for bit: the same modal factor at every frequency)?
            let pole = pole_omega
                .iter()
                .zip(&pole_two_zeta_omega)
                .position(|(w, b)| {
                    w.to_bits() == omega.to_bits() && b.to_bits() == two_zeta_omega.to_bits()
                });
            let p = match pole {
                Some(p) => p,
                None => {
                    pole_omega.push(omega);
                    pole_two_zeta_omega.push(two_zeta_omega);
                    products.resize(products.len() + n_products, 0.0);
                    pole_omega.len() - 1
                }
            };
            let block = &mut products[p * n_products..(p + 1) * n_products];
            for (slot, &(i, j)) in block.iter_mut().zip(&pairs) {
                *slot += psi[i] * psi[j];
            }
        }

        let residual = model.residual_flexibility().map(|c| {
            let mut out = [[0.0; MAX_DOFS]; MAX_DOFS];
            // Upper triangle, mirrored: exactly symmetric, as the modal part.
            for (i, ri) in rows.iter().enumerate() {
                for (j, rj) in rows.iter().enumerate().skip(i) {
                    let v: f64 = (0..6)
                        .map(|a| ri[a] * (0..6).map(|b| c[a][b] * rj[b]).sum::<f64>())
                        .sum();
                    out[i][j] = v;
                    out[j][i] = v;
                }
            }
            out
        });

        Ok(Self {
            model: model.clone(),
            contacts: contacts.len(),
            shapes,
            pole_omega,
            pole_two_zeta_omega,
            products,
            residual,
        })
    }

    /// Number of contacts (1 or 2).
    pub fn contacts(&self) -> usize {
        self.contacts
    }

    /// Number of contact DOFs, 4 per contact.
    pub fn dofs(&self) -> usize {
        4 * self.contacts
    }

    /// The transferred modes, in model order (both members of every pair).
    pub fn modes(&self) -> &[ContactModeShape] {
        &self.shapes
    }

    /// Number of distinct poles the evaluation sums over (degenerate pairs count once).
    pub fn poles(&self) -> usize {
        self.pole_omega.len()
    }

    /// The residual flexibility transferred to the contact DOFs, `S C S^T` (SI), if any.
    pub fn residual_flexibility(&self) -> Option<&[[f64; MAX_DOFS]; MAX_DOFS]> {
        self.residual.as_ref()
    }

    /// The contact-frame wheel mobility at `omega_rad_s` (rad/s) into `out`: the top-left
    /// `4 nc` block in the DOF order `[x1 y1 z1 s1 x2 y2 z2 s2]` (m/(N s) for forces and
    /// velocities, rad/(N m s) for spin moment and spin velocity, 1/(N s) across); every other
    /// entry is set to zero.
    pub fn mobility(
        &self,
        omega_rad_s: f64,
        out: &mut ContactMatrix,
    ) -> Result<(), WheelModalError> {
        check_omega(omega_rad_s)?;
        let w = omega_rad_s;
        let factor = |wm: f64, bm: f64| modal_factor(w, wm, bm);
        if self.fill(factor, Complex64::new(0.0, w), out) {
            Ok(())
        } else {
            Err(undamped_resonance(&self.model, w))
        }
    }

    /// The modal sum with the per-pole factor `factor(w_m, 2 zeta_m w_m)` (re, im) and the
    /// residual flexibility times `residual` (iw, or s) into `out`; false if a sum is not
    /// finite. The products are real, so a complex factor costs two multiply-adds per
    /// product whether it is on the frequency axis or off it.
    ///
    /// The sum runs in code compiled for the widest vector instructions the CPU has (pulp's
    /// runtime dispatch, as contact-fastsim's FASTSIM grid: AVX2 on x86-64-v3, else the
    /// baseline SSE2): 4-wide multiply-adds where they exist. The operations and their order
    /// are the same in every variant and none is fused, so the sums are the same bits on any
    /// CPU.
    fn fill(
        &self,
        factor: impl Fn(f64, f64) -> (f64, f64),
        residual: Complex64,
        out: &mut ContactMatrix,
    ) -> bool {
        pulp::Arch::new().dispatch(Fill {
            modes: self,
            factor,
            residual,
            out,
        })
    }

    /// The body of [`ContactModes::fill`] for any instruction set.
    #[inline(always)]
    fn fill_any(
        &self,
        factor: impl Fn(f64, f64) -> (f64, f64),
        residual: Complex64,
        out: &mut ContactMatrix,
    ) -> bool {
        // A trip count known at compile time lets the compiler unroll and vectorise fully.
        if self.contacts == 1 {
            self.fill_for::<4, PRODUCTS_ONE>(factor, residual, out)
        } else {
            self.fill_for::<MAX_DOFS, MAX_PRODUCTS>(factor, residual, out)
        }
    }

    /// [`ContactModes::fill`] for `N` contact DOFs (4 or 8) and `NP = N (N + 1) / 2`
    /// products per pole.
    #[inline(always)]
    fn fill_for<const N: usize, const NP: usize>(
        &self,
        factor: impl Fn(f64, f64) -> (f64, f64),
        residual: Complex64,
        out: &mut ContactMatrix,
    ) -> bool {
        let mut re = [0.0f64; NP];
        let mut im = [0.0f64; NP];
        // Blocks of poles: first the modal factors of the block (a loop of divisions that
        // vectorises), then the multiply-adds into separate real and imaginary accumulators.
        let blocks = self
            .products
            .chunks(NP * POLE_BLOCK)
            .zip(self.pole_omega.chunks(POLE_BLOCK))
            .zip(self.pole_two_zeta_omega.chunks(POLE_BLOCK));
        for ((products, wm), bm) in blocks {
            let mut hr = [0.0f64; POLE_BLOCK];
            let mut hi = [0.0f64; POLE_BLOCK];
            for l in 0..wm.len() {
                (hr[l], hi[l]) = factor(wm[l], bm[l]);
            }
            // The products in chunks of [`SUM_CHUNK`], each summed over the block's poles:
            // its accumulators stay in registers (all 2 × 36 of two contacts were 18 AVX2
            // registers, more than the 16 there are). Every sum still runs over the poles in
            // order, so the bits are those of the pole-by-pole loop.
            let poles = wm.len();
            let mut k0 = 0;
            while k0 + SUM_CHUNK <= NP {
                let mut r: [f64; SUM_CHUNK] = std::array::from_fn(|k| re[k0 + k]);
                let mut i: [f64; SUM_CHUNK] = std::array::from_fn(|k| im[k0 + k]);
                for l in 0..poles {
                    let p = &products[l * NP + k0..l * NP + k0 + SUM_CHUNK];
                    for k in 0..SUM_CHUNK {
                        r[k] += hr[l] * p[k];
                        i[k] += hi[l] * p[k];
                    }
                }
                re[k0..k0 + SUM_CHUNK].copy_from_slice(&r);
                im[k0..k0 + SUM_CHUNK].copy_from_slice(&i);
                k0 += SUM_CHUNK;
            }
            for l in 0..poles {
                let p = &products[l * NP..(l + 1) * NP];
                for k in k0..NP {
                    re[k] += hr[l] * p[k];
                    im[k] += hi[l] * p[k];
                }
            }
        }
        if !(re.iter().chain(im.iter()).all(|v| v.is_finite())) {
            return false;
        }
        // Mirror the upper triangle. The indices are known at compile time here; through a
        // table of (row, col) pairs the whole evaluation ran twice slower (measured).
        *out = [[Complex64::new(0.0, 0.0); MAX_DOFS]; MAX_DOFS];
        let mut k = 0;
        for i in 0..N {
            for j in i..N {
                let v = Complex64::new(re[k], im[k]);
                out[i][j] = v;
                out[j][i] = v;
                k += 1;
            }
        }
        if let Some(c) = &self.residual {
            for i in 0..N {
                for j in 0..N {
                    out[i][j] += residual * c[i][j];
                }
            }
        }
        true
    }

    /// The contact-frame wheel mobility continued to complex frequency `s` (1/s, Laplace
    /// variable) into `out`, the same layout as [`ContactModes::mobility`]:
    /// ```text
    /// Y_ij(s) = sum_m s psi_im psi_jm / (s^2 + 2 zeta_m w_m s + w_m^2) [+ s (S C S^T)_ij]
    /// ```
    /// the Laplace form of the same viscously damped modal sum (mass-normalised modes, the
    /// velocity per unit force), analytic away from the modal poles; at `s = i w` it is
    /// [`ContactModes::mobility`] at `w`. Used to follow a closed-loop pole off the real
    /// frequency axis. `|s|` is limited like `omega` ([`crate::MAX_OMEGA_RAD_S`]). The same
    /// blocked sum as on the axis (it was a plain complex loop, 2-3 times slower per pole).
    pub fn mobility_at(
        &self,
        s: Complex64,
        out: &mut ContactMatrix,
    ) -> Result<(), WheelModalError> {
        check_omega(s.norm())?;
        let factor = |wm: f64, bm: f64| {
            let h = s / (s * s + bm * s + wm * wm);
            (h.re, h.im)
        };
        if self.fill(factor, s, out) {
            Ok(())
        } else {
            Err(WheelModalError::Argument {
                field: "s",
                value: s.im,
                allowed: "a complex frequency off the poles of the wheel modes",
            })
        }
    }

    /// [`ContactModes::mobility`] on a grid of angular frequencies (rad/s).
    pub fn on_grid(&self, omegas_rad_s: &[f64]) -> Result<Vec<ContactMatrix>, WheelModalError> {
        omegas_rad_s
            .iter()
            .map(|&w| {
                let mut y = [[Complex64::new(0.0, 0.0); MAX_DOFS]; MAX_DOFS];
                self.mobility(w, &mut y).map(|()| y)
            })
            .collect()
    }
}

/// [`ContactModes::fill`] as a pulp operation: `with_simd` is inlined into pulp's
/// target-feature function, so the whole sum is compiled with its instructions.
struct Fill<'a, F> {
    modes: &'a ContactModes,
    factor: F,
    residual: Complex64,
    out: &'a mut ContactMatrix,
}

impl<F: Fn(f64, f64) -> (f64, f64)> pulp::WithSimd for Fill<'_, F> {
    type Output = bool;
    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) -> bool {
        self.modes.fill_any(self.factor, self.residual, self.out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Family, Mode};

    /// The runtime-dispatched sum (AVX2 where the CPU has it) against the same body compiled
    /// for the baseline: the same bits, one and two contacts, on and off the frequency axis.
    /// On a CPU without AVX2 both run the baseline code and this checks nothing more.
    #[test]
    fn dispatched_sum_is_the_baseline_sum_bit_for_bit() {
        let modes: Vec<Mode> = (0..70)
            .map(|m| {
                let x = m as f64;
                Mode {
                    frequency_hz: 150.0 + 61.0 * x,
                    damping_ratio: 1e-3 * (1.0 + (x * 0.7).sin().abs()),
                    family: Family::Other,
                    nodal_diameters: 0,
                    member: None,
                    shape: [0.1, -0.3, 0.2, 0.05, 0.4, -0.1].map(|v| v * (1.0 + (x * v).cos())),
                }
            })
            .collect();
        let model = WheelModel::new("m", "test", modes).unwrap();
        let c1 = ContactPoint::new([0.0, 0.01, 0.002], 0.05);
        let c2 = ContactPoint::new([0.0, -0.03, 0.01], -1.2);
        for contacts in [vec![c1], vec![c1, c2]] {
            let cm = ContactModes::new(&model, &contacts).unwrap();
            for f in [120.0, 1420.0, 2381.7, 4999.0] {
                let w = TWO_PI * f;
                let factor = |wm: f64, bm: f64| modal_factor(w, wm, bm);
                let zero = [[Complex64::new(0.0, 0.0); MAX_DOFS]; MAX_DOFS];
                let (mut a, mut b) = (zero, zero);
                assert!(cm.fill(factor, Complex64::new(0.0, w), &mut a));
                assert!(cm.fill_any(factor, Complex64::new(0.0, w), &mut b));
                assert_eq!(a, b);
                let s = Complex64::new(-3.0, w);
                let (mut a, mut b) = (zero, zero);
                cm.mobility_at(s, &mut a).unwrap();
                let factor = |wm: f64, bm: f64| {
                    let h = s / (s * s + bm * s + wm * wm);
                    (h.re, h.im)
                };
                assert!(cm.fill_any(factor, s, &mut b));
                assert_eq!(a, b);
            }
        }
    }
}
