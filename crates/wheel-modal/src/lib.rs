//! Wheel modal model: the `squeal-wheel-modal/1` and `/2` file formats, mobility synthesis at the
//! nominal contact point 0, transfer of the mode shapes to the contact points, damping
//! edits, and the conversion of axisymmetric FE modes to point-0 shapes.
//!
//! # Model
//! The paper (seed/curve-squeal-two-point-contact.md, Sect. 2-3) represents the wheel "by
//! means of its modal basis to give the mobilities at the nominal contact point" and moves
//! them to the tread and flange contact points "by means of rigid translations and
//! rotations". With mass-normalised real modes phi_m (shape at point 0, DOFs
//! `ux uy uz rx ry rz`, wheel frame x forward, y lateral, z down), viscous modal damping
//! zeta_m and time dependence `exp(+i w t)` (docs/design.md):
//! ```text
//! Y_0(w) = sum_m i w phi_m phi_m^T / (w_m^2 - w^2 + 2 i zeta_m w_m w)  + i w C      (6x6)
//! Y_kl(w) = S_k Y_0(w) S_l^T = sum_m h_m(w) psi_km psi_lm^T + i w S_k C S_l^T    (4x4 blocks)
//! ```
//! with `h_m = i w / (w_m^2 - w^2 + 2 i zeta_m w_m w)`, `S_k` the 4x6 selector of contact k
//! ([`squeal_frames::ContactPoint::selector`]: rows longitudinal, lateral, normal, spin of
//! `A_k T(r_k)`), `psi_km = S_k phi_m` the transferred shape and C an optional residual
//! flexibility for the modes above the band (modal FRF synthesis with viscous modal damping
//! and an upper residual, as in D. J. Ewins, Modal Testing: Theory, Practice and
//! Application, 2nd ed., 2000, and e.g. the StructuralVibration.jl documentation, "FRF
//! reconstruction"). Every driving-point mobility has `Re >= 0` and `Re Y` is positive
//! semidefinite (passivity); Y is symmetric (reciprocity).
//!
//! - [`WheelModel`]: the validated model, read from / written to `squeal-wheel-modal/1` or `/2`.
//! - [`PointMobility`]: the 6x6 at point 0 (plain, the reference).
//! - [`ContactModes`]: shapes transferred once per case, the (4 nc)x(4 nc) contact-frame
//!   mobility in about one microsecond per frequency, and the modal form (w_m, zeta_m,
//!   psi_m) for a state-space analysis.
//! - [`WheelModel::scale_damping_near`] and friends: the paper's damping study.
//! - [`modes_from_axisymmetric`]: point-0 shapes from the harmonic (cos/sin) fields of an
//!   axisymmetric FE model, rotations as half the curl in cylindrical coordinates.
//!
//! # Assumptions
//! Linear, non-rotating wheel (no gyroscopic splitting of the pairs); real modes with
//! viscous modal damping (classical damping); the wheel moves rigidly between point 0 and
//! the contact points (a few cm); units SI inside (frequencies in the model file in Hz,
//! converted to rad/s once when a [`PointMobility`] or [`ContactModes`] is prepared).
//!
//! # Example
//! ```
//! use squeal_frames::ContactPoint;
//! use wheel_modal::{ContactModes, DampingEditParams, Family, Member, Mode, WheelModel};
//! let member = |member, shape| Mode {
//!     frequency_hz: 1420.0, damping_ratio: 2e-3, family: Family::Axial, nodal_diameters: 3,
//!     member: Some(member), shape,
//! };
//! let mut wheel = WheelModel::new("example", "doctest", vec![
//!     member(Member::Cos, [0.0, 0.2, 0.01, 0.6, 0.0, 0.0]),
//!     member(Member::Sin, [0.01, 0.0, 0.0, 0.0, -0.1, 1.1]),
//! ])?;
//! // The paper's damping study: x5 on the 1420 Hz pair (both members).
//! assert_eq!(wheel.scale_damping_near(1420.0, 5.0, &DampingEditParams::default())?, vec![0, 1]);
//! // Tread and flange-back contacts of Table 1 (inner wheel), positions in m.
//! let contacts = [
//!     ContactPoint::new([0.0, -0.0045, -0.00022], 2.9f64.to_radians()),
//!     ContactPoint::new([0.0501, 0.0402, 0.0104], (-68.0f64).to_radians()),
//! ];
//! let cm = ContactModes::new(&wheel, &contacts)?;
//! let mut y = [[num_complex::Complex64::new(0.0, 0.0); 8]; 8];
//! cm.mobility(2.0 * std::f64::consts::PI * 1420.0, &mut y)?;
//! // Lateral driving point at the tread (y1, y1): passive; reciprocal across the contacts.
//! assert!(y[1][1].re > 0.0 && y[1][6] == y[6][1]);
//! # Ok::<(), wheel_modal::WheelModalError>(())
//! ```
//!
//! The converter in a few lines:
//! ```
//! use wheel_modal::{modes_from_axisymmetric, AxisymmetricMode, AxisymmetricPoint, Family};
//! // A rigid rotation about the axle written as an n = 0 field: u_theta = Omega r.
//! let fe = AxisymmetricMode {
//!     frequency_hz: 1420.0, damping_ratio: 1e-3, nodal_diameters: 0, family: Family::Torsional,
//!     amplitude: [0.0, 0.34, 0.0], d_dr: [0.0, 1.0, 0.0], d_dz: [0.0; 3],
//! };
//! let modes = modes_from_axisymmetric(&[fe], &AxisymmetricPoint { radius_m: 0.34, axial_sign: 1.0 })?;
//! // At the bottom of the wheel: forward velocity Omega r and rotation about +y.
//! assert!((modes[0].shape[0] - 0.34).abs() < 1e-15 && (modes[0].shape[4] - 1.0).abs() < 1e-15);
//! # Ok::<(), wheel_modal::WheelModalError>(())
//! ```

mod axisymmetric;
mod contact_modes;
mod damping;
mod error;
mod mobility;
mod modal_model;
mod residual;
mod section_field;

pub use axisymmetric::{
    AxisymmetricMode, AxisymmetricPoint, member_factors, modes_from_axisymmetric,
    rotation_amplitude,
};
pub use contact_modes::{ContactMatrix, ContactModeShape, ContactModes, ContactShapes};
pub use damping::DampingEditParams;
pub use error::WheelModalError;
pub use mobility::{MAX_OMEGA_RAD_S, PointMobility};
pub use modal_model::{
    DEGENERATE_RELATIVE_TOLERANCE, Family, MAX_FREQUENCY_HZ, MAX_SHAPE, Member, Mode, SCHEMA,
    SCHEMA_V2, WheelModel,
};
pub use section_field::{
    FieldPoint, HarmonicField, MAX_BOUNDARY_DISTANCE_M, NOMINAL_RELATIVE_TOLERANCE, SectionField,
};
