//! The crate's one error type.

use std::path::PathBuf;

/// Everything that can go wrong when reading, checking, editing or evaluating a wheel
/// modal model. Every variant names the offending field, its value and what is allowed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum WheelModalError {
    /// The model file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// The JSON is malformed, has an unknown key, a missing key or a value of the wrong type.
    #[error("{path}: {message}")]
    Json {
        /// JSON path of the offending value (`.` for the document itself).
        path: String,
        /// serde's description, e.g. "unknown field `dampng_ratio`, expected one of ...".
        message: String,
    },
    /// The `schema` key does not name this format.
    #[error(
        "schema: {found:?} is not supported; allowed: \"squeal-wheel-modal/1\" or \"squeal-wheel-modal/2\""
    )]
    Schema {
        /// The value found in the file.
        found: String,
    },
    /// A model without modes.
    #[error("modes: the list is empty; allowed: at least one mode")]
    NoModes,
    /// A numeric field of a mode is out of range (or not finite).
    #[error("modes[{mode}].{field}: {value} is not allowed; allowed: {allowed}")]
    ModeField {
        /// Index of the mode in `modes`.
        mode: usize,
        /// The field, e.g. `frequency_hz` or `shape[3] (rx)`.
        field: String,
        /// The offending value.
        value: f64,
        /// The allowed range.
        allowed: &'static str,
    },
    /// A mode with zero nodal diameters carries a `cos`/`sin` member.
    #[error(
        "modes[{mode}].member: {member:?} with nodal_diameters = 0; allowed: null (an n = 0 mode has no degenerate partner)"
    )]
    MemberWithoutDiameters {
        /// Index of the mode.
        mode: usize,
        /// The member given.
        member: String,
    },
    /// A `cos` (or `sin`) member without its partner.
    #[error(
        "modes[{mode}].member: the {member:?} member of the n = {nodal_diameters} mode at {frequency_hz} Hz has no {missing:?} partner; allowed: every degenerate pair complete (same nodal_diameters and family, frequency within a relative 1e-6)"
    )]
    UnpairedMember {
        /// Index of the mode.
        mode: usize,
        /// Its member (`cos` or `sin`).
        member: String,
        /// The missing member.
        missing: String,
        /// Its number of nodal diameters.
        nodal_diameters: u32,
        /// Its natural frequency in Hz.
        frequency_hz: f64,
    },
    /// An entry of the residual flexibility matrix is not finite or breaks symmetry.
    #[error(
        "residual_flexibility_m_per_n[{row}][{col}]: {value} is not allowed; allowed: {allowed}"
    )]
    ResidualEntry {
        /// Row (0..6, order `ux uy uz rx ry rz`).
        row: usize,
        /// Column.
        col: usize,
        /// The offending value.
        value: f64,
        /// The allowed range.
        allowed: &'static str,
    },
    /// The residual flexibility matrix has a negative eigenvalue (it would be an active spring).
    #[error(
        "residual_flexibility_m_per_n: smallest eigenvalue {min_eigenvalue} (largest {max_eigenvalue}); allowed: positive semidefinite (eigenvalues >= -1e-9 x the largest)"
    )]
    ResidualNotPositive {
        /// Smallest eigenvalue.
        min_eigenvalue: f64,
        /// Largest eigenvalue.
        max_eigenvalue: f64,
    },
    /// A scalar argument of an edit or a query is out of range.
    #[error("{field}: {value} is not allowed; allowed: {allowed}")]
    Argument {
        /// The argument, e.g. `factor` or `omega_rad_s`.
        field: &'static str,
        /// The offending value.
        value: f64,
        /// The allowed range.
        allowed: &'static str,
    },
    /// A damping edit would give a damping ratio of 1 or more.
    #[error(
        "modes[{mode}].damping_ratio: {before} x {factor} = {after} is not allowed; allowed: a damping ratio in [0, 1)"
    )]
    EditedDamping {
        /// Index of the mode.
        mode: usize,
        /// Damping ratio before the edit.
        before: f64,
        /// Factor of the edit.
        factor: f64,
        /// Result of the edit.
        after: f64,
    },
    /// No mode lies near the frequency named in a damping edit.
    #[error(
        "mode_hz: {frequency_hz} Hz has no mode near it (nearest: {nearest_hz} Hz); allowed: within a relative {max_relative_offset} of a natural frequency"
    )]
    NoModeNear {
        /// The frequency asked for, in Hz.
        frequency_hz: f64,
        /// The nearest natural frequency, in Hz.
        nearest_hz: f64,
        /// The relative distance allowed ([`crate::DampingEditParams`]).
        max_relative_offset: f64,
    },
    /// Not one or two contact points.
    #[error("contacts: {count} contact points; allowed: 1 or 2")]
    ContactCount {
        /// Number given.
        count: usize,
    },
    /// A contact point has a position out of range or a non-finite angle.
    #[error("contacts[{contact}].{field}: {value} is not allowed; allowed: {allowed}")]
    ContactField {
        /// Index of the contact.
        contact: usize,
        /// `position_m[0..3]` or `angle_rad`.
        field: &'static str,
        /// The offending value.
        value: f64,
        /// The allowed range.
        allowed: &'static str,
    },
    /// The mobility was asked for exactly at the natural frequency of an undamped mode,
    /// where it is infinite (or of a mode so lightly damped that it overflows).
    #[error(
        "omega_rad_s: {omega_rad_s} is the natural frequency of modes[{mode}] ({frequency_hz} Hz) with damping_ratio = {damping_ratio}: the mobility is infinite there; allowed: any other frequency, or a damped mode"
    )]
    UndampedResonance {
        /// The angular frequency asked for.
        omega_rad_s: f64,
        /// Index of the mode.
        mode: usize,
        /// Its natural frequency in Hz.
        frequency_hz: f64,
        /// Its damping ratio (0, or small enough for the peak to overflow).
        damping_ratio: f64,
    },
    /// A rule of the `section_field` of a version 2 file, or a contact too far from it.
    #[error("{field}: {message}")]
    SectionField {
        /// JSON path of the offending field (or `contacts[k]`).
        field: String,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// A field of an axisymmetric (FE) mode given to the converter is out of range.
    #[error("axisymmetric mode {mode}: {field} = {value} is not allowed; allowed: {allowed}")]
    AxisymmetricField {
        /// Index in the slice given to [`crate::modes_from_axisymmetric`].
        mode: usize,
        /// The field, e.g. `d_dz[1]`.
        field: String,
        /// The offending value.
        value: f64,
        /// The allowed range.
        allowed: &'static str,
    },
}
