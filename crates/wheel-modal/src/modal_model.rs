//! The wheel modal model and its file formats `squeal-wheel-modal/1` and `/2`.
//!
//! A model is a list of modes, each with its natural frequency, modal damping ratio, a
//! family label, its number of nodal diameters n, for n >= 1 which member of the
//! degenerate (cos, sin) pair it is, and its mass-normalised shape at the nominal contact
//! point 0: `[ux, uy, uz, rx, ry, rz]` in m/sqrt(kg) and rad/(m sqrt(kg)), wheel frame
//! (x forward, y lateral, z down; docs/design.md). An optional residual flexibility matrix at
//! point 0 stands for the modes above the modal band (added to the mobility as `i w C`).
//!
//! Version 2 adds `section_field`: the FE field of every mode on part of the section
//! boundary ([`SectionField`]), from which the shapes at the real contact points follow
//! (`crate::ContactShapes::Field`). A model without it is written as version 1.
//!
//! Every constructor validates, so a [`WheelModel`] in hand is always a valid one.

use std::path::Path;

use serde::{Deserialize, Serialize};
use serde_json::Value;
use squeal_frames::{Mat6, POINT_DOF_NAMES};

use crate::WheelModalError;
use crate::residual::check_residual_flexibility;
use crate::section_field::SectionField;

/// The value of the `schema` key of a version 1 wheel modal model file (shapes at point 0
/// only); also the version written for a model without a section field.
pub const SCHEMA: &str = "squeal-wheel-modal/1";

/// The value of the `schema` key of a version 2 file: version 1 plus `section_field`.
pub const SCHEMA_V2: &str = "squeal-wheel-modal/2";

/// Relative distance in frequency within which two modes count as one degenerate pair (or
/// as "the modes nearest a frequency" in a damping edit): `|f1 - f2| <= 1e-6 max(f1, f2)`.
///
/// An axisymmetric FE model gives both members of a pair from the same harmonic matrices,
/// so their frequencies agree to round-off; 1e-6 leaves room for values printed with seven
/// significant digits while no two distinct wheel modes (separated by at least about a hertz
/// in a few kHz) come that close.
pub const DEGENERATE_RELATIVE_TOLERANCE: f64 = 1e-6;

/// Largest natural frequency accepted, Hz. Far above any wheel mode; with
/// [`MAX_SHAPE`] and [`crate::MAX_OMEGA_RAD_S`] it keeps every intermediate of the mobility
/// synthesis finite.
pub const MAX_FREQUENCY_HZ: f64 = 1e8;

/// Largest magnitude of a shape component accepted (m/sqrt(kg) or rad/(m sqrt(kg))). A
/// steel wheel of a few hundred kg has translations of order 0.1 and rotations of order 1-10
/// at the tread; 1e6 would mean a modal mass of 1e-12 kg.
pub const MAX_SHAPE: f64 = 1e6;

/// Mode family, as a railway-noise engineer labels wheel modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Family {
    /// Axial (out-of-plane) modes, the usual squeal modes.
    Axial,
    /// Radial (in-plane) modes.
    Radial,
    /// Circumferential (in-plane, tangential) modes.
    Circumferential,
    /// Torsional modes (n = 0 rotation of the rim about the axle).
    Torsional,
    /// Anything else (e.g. measured modes without a clear label).
    Other,
}

impl Family {
    /// The label as written in files (`axial`, `radial`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Family::Axial => "axial",
            Family::Radial => "radial",
            Family::Circumferential => "circumferential",
            Family::Torsional => "torsional",
            Family::Other => "other",
        }
    }
}

/// Member of a degenerate pair of an axisymmetric wheel (n >= 1): which of the two
/// orthogonal shapes, `cos n theta` or `sin n theta` in the radial displacement.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Member {
    /// `u_r = U_r cos n theta`.
    Cos,
    /// `u_r = U_r sin n theta` (the cos member rotated by pi/(2n)).
    Sin,
}

impl Member {
    fn name(self) -> &'static str {
        match self {
            Member::Cos => "cos",
            Member::Sin => "sin",
        }
    }
}

/// One wheel mode: natural frequency, damping and mass-normalised shape at point 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mode {
    /// Natural frequency in Hz, 0 < f <= [`MAX_FREQUENCY_HZ`].
    pub frequency_hz: f64,
    /// Modal (viscous) damping ratio zeta, 0 <= zeta < 1.
    pub damping_ratio: f64,
    /// Family label.
    pub family: Family,
    /// Number of nodal diameters n (circumferential harmonic).
    pub nodal_diameters: u32,
    /// Member of the degenerate pair for n >= 1 (`null` for n = 0, or for a mode that is not
    /// part of a pair, e.g. a measured mode of a wheel that is not axisymmetric).
    #[serde(default)]
    pub member: Option<Member>,
    /// Mass-normalised shape at point 0, `[ux, uy, uz, rx, ry, rz]`: m/sqrt(kg) for the
    /// translations, rad/(m sqrt(kg)) for the rotations.
    pub shape: [f64; 6],
}

/// The on-disk form: exactly the keys of `squeal-wheel-modal/1`, plus `section_field` in
/// version 2.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct WheelModelFile {
    schema: String,
    name: String,
    source: String,
    modes: Vec<Mode>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    residual_flexibility_m_per_n: Option<Mat6<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    section_field: Option<SectionField>,
}

/// A validated wheel modal model.
///
/// Build one with [`WheelModel::new`], read one with [`WheelModel::from_path`] /
/// [`WheelModel::from_json_value`], edit damping with the methods of
/// [`crate::damping`](crate::DampingEditParams), write it back with
/// [`WheelModel::write_to_path`].
#[derive(Debug, Clone, PartialEq)]
pub struct WheelModel {
    name: String,
    source: String,
    modes: Vec<Mode>,
    residual: Option<Mat6<f64>>,
    /// The section field and, per mode, the index of its harmonic field.
    field: Option<(SectionField, Vec<usize>)>,
}

impl WheelModel {
    /// A model from its modes, checked as a file would be (see [`WheelModel::validate`]
    /// for the rules).
    pub fn new(
        name: impl Into<String>,
        source: impl Into<String>,
        modes: Vec<Mode>,
    ) -> Result<Self, WheelModalError> {
        let model = Self {
            name: name.into(),
            source: source.into(),
            modes,
            residual: None,
            field: None,
        };
        model.validate()?;
        Ok(model)
    }

    /// The same model with the FE field of its modes on the section boundary (a version 2
    /// model), checked against the modes: every mode in exactly one harmonic field, the
    /// members of a pair together, and the field at the nominal point equal to every
    /// `shape` (docs/wheel-modal.md lists the rules).
    pub fn with_section_field(mut self, field: SectionField) -> Result<Self, WheelModalError> {
        let of_mode = field.harmonic_of_modes(&self.modes)?;
        self.field = Some((field, of_mode));
        Ok(self)
    }

    /// The section field, if the model has one (version 2).
    pub fn section_field(&self) -> Option<&SectionField> {
        self.field.as_ref().map(|(f, _)| f)
    }

    /// The harmonic field of mode `index`, if the model has a section field.
    pub fn harmonic_field(&self, index: usize) -> Option<&crate::HarmonicField> {
        self.field
            .as_ref()
            .and_then(|(f, of)| of.get(index).map(|&h| &f.harmonics[h]))
    }

    /// The same model with a residual flexibility matrix at point 0 (SI: m/N, m/(N m) = 1/N,
    /// rad/N, rad/(N m), rows and columns `ux uy uz rx ry rz`), which must have entries of
    /// magnitude at most 1, be symmetric and positive semidefinite. It represents the quasi-static contribution of
    /// the modes above the modal band: `Y += i w C`.
    pub fn with_residual_flexibility(mut self, c: Mat6<f64>) -> Result<Self, WheelModalError> {
        check_residual_flexibility(&c)?;
        self.residual = Some(c);
        Ok(self)
    }

    /// Name of the model.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Where the model comes from (FE run, measurement, paper).
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The modes, in file order.
    pub fn modes(&self) -> &[Mode] {
        &self.modes
    }

    /// The residual flexibility at point 0, if any.
    pub fn residual_flexibility(&self) -> Option<&Mat6<f64>> {
        self.residual.as_ref()
    }

    pub(crate) fn modes_mut(&mut self) -> &mut [Mode] {
        &mut self.modes
    }

    /// Checks every rule of the format:
    /// - at least one mode;
    /// - `frequency_hz` in (0, [`MAX_FREQUENCY_HZ`]], `damping_ratio` in [0, 1), six shape
    ///   components with magnitude at most [`MAX_SHAPE`] (NaN and infinities are rejected);
    /// - `member` null when `nodal_diameters` = 0;
    /// - degenerate pairs complete: every `cos` member has a `sin` partner with the same
    ///   `nodal_diameters` and `family` and a frequency within
    ///   [`DEGENERATE_RELATIVE_TOLERANCE`], and vice versa;
    /// - the residual flexibility, if present, with entries of magnitude at most 1 (SI),
    ///   symmetric, positive semidefinite.
    pub fn validate(&self) -> Result<(), WheelModalError> {
        if self.modes.is_empty() {
            return Err(WheelModalError::NoModes);
        }
        for (i, m) in self.modes.iter().enumerate() {
            validate_mode(i, m)?;
        }
        check_pairs(&self.modes)?;
        if let Some(c) = &self.residual {
            check_residual_flexibility(c)?;
        }
        Ok(())
    }

    /// Reads a model from a JSON value (e.g. a model embedded in a scenario), version 1 or
    /// 2. Unknown keys, a wrong `schema`, a `section_field` in version 1 or none in version 2,
    /// and every rule of [`WheelModel::validate`] and [`WheelModel::with_section_field`] are
    /// errors.
    pub fn from_json_value(value: &Value) -> Result<Self, WheelModalError> {
        match value.get("schema") {
            Some(Value::String(s)) if s == SCHEMA || s == SCHEMA_V2 => {}
            Some(Value::String(s)) => return Err(WheelModalError::Schema { found: s.clone() }),
            Some(other) => {
                return Err(WheelModalError::Schema {
                    found: other.to_string(),
                });
            }
            None if value.is_object() => {
                return Err(WheelModalError::Json {
                    path: "schema".into(),
                    message: format!("missing field `schema` (expected \"{SCHEMA}\")"),
                });
            }
            None => {}
        }
        let file: WheelModelFile =
            serde_path_to_error::deserialize(value).map_err(|e| WheelModalError::Json {
                path: e.path().to_string(),
                message: e.into_inner().to_string(),
            })?;
        let version2 = file.schema == SCHEMA_V2;
        if version2 != file.section_field.is_some() {
            return Err(WheelModalError::Json {
                path: "section_field".into(),
                message: format!(
                    "{} in a \"{}\" file; allowed: present exactly in \"{SCHEMA_V2}\"",
                    if version2 { "missing" } else { "present" },
                    file.schema
                ),
            });
        }
        let model = Self {
            name: file.name,
            source: file.source,
            modes: file.modes,
            residual: file.residual_flexibility_m_per_n,
            field: None,
        };
        model.validate()?;
        match file.section_field {
            Some(field) => model.with_section_field(field),
            None => Ok(model),
        }
    }

    /// Reads a model from JSON text.
    pub fn from_json_str(text: &str) -> Result<Self, WheelModalError> {
        let value: Value = serde_json::from_str(text).map_err(|e| WheelModalError::Json {
            path: ".".into(),
            message: e.to_string(),
        })?;
        Self::from_json_value(&value)
    }

    /// Reads a model file.
    pub fn from_path(path: &Path) -> Result<Self, WheelModalError> {
        let text = std::fs::read_to_string(path).map_err(|source| WheelModalError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_json_str(&text)
    }

    /// The model as a JSON value in the file format.
    pub fn to_json_value(&self) -> Value {
        let field = self.section_field().cloned();
        let file = WheelModelFile {
            schema: if field.is_some() { SCHEMA_V2 } else { SCHEMA }.to_string(),
            name: self.name.clone(),
            source: self.source.clone(),
            modes: self.modes.clone(),
            residual_flexibility_m_per_n: self.residual,
            section_field: field,
        };
        // Serialising plain structs of strings and finite numbers cannot fail.
        serde_json::to_value(file).unwrap_or(Value::Null)
    }

    /// The model as pretty-printed JSON text (a trailing newline included), every array
    /// of numbers on one line (a shape, a node, a field).
    pub fn to_json_string(&self) -> String {
        let pretty = serde_json::to_string_pretty(&self.to_json_value()).unwrap_or_default();
        let mut text = numbers_on_one_line(&pretty);
        text.push('\n');
        text
    }

    /// Writes the model file (pretty JSON).
    pub fn write_to_path(&self, path: &Path) -> Result<(), WheelModalError> {
        std::fs::write(path, self.to_json_string()).map_err(|source| WheelModalError::Io {
            path: path.to_path_buf(),
            source,
        })
    }
}

/// The per-mode rules; `i` names the mode in errors.
pub(crate) fn validate_mode(i: usize, m: &Mode) -> Result<(), WheelModalError> {
    let field = |field: &str, value: f64, allowed: &'static str| WheelModalError::ModeField {
        mode: i,
        field: field.to_string(),
        value,
        allowed,
    };
    if !(m.frequency_hz > 0.0 && m.frequency_hz <= MAX_FREQUENCY_HZ) {
        return Err(field(
            "frequency_hz",
            m.frequency_hz,
            "0 < frequency_hz <= 1e8 (Hz)",
        ));
    }
    if !(m.damping_ratio.is_finite() && (0.0..1.0).contains(&m.damping_ratio)) {
        return Err(field(
            "damping_ratio",
            m.damping_ratio,
            "0 <= damping_ratio < 1",
        ));
    }
    for (k, v) in m.shape.iter().enumerate() {
        let in_range = v.abs() <= MAX_SHAPE; // false for NaN
        if !in_range {
            return Err(field(
                &format!("shape[{k}] ({})", POINT_DOF_NAMES[k]),
                *v,
                "a finite number with |value| <= 1e6 (m/sqrt(kg) or rad/(m sqrt(kg)))",
            ));
        }
    }
    if let (0, Some(member)) = (m.nodal_diameters, m.member) {
        return Err(WheelModalError::MemberWithoutDiameters {
            mode: i,
            member: member.name().into(),
        });
    }
    Ok(())
}

/// `|f1 - f2| <= DEGENERATE_RELATIVE_TOLERANCE max(f1, f2)`.
pub(crate) fn same_frequency(f1: f64, f2: f64) -> bool {
    (f1 - f2).abs() <= DEGENERATE_RELATIVE_TOLERANCE * f1.abs().max(f2.abs())
}

/// Every `cos` member matched with one `sin` member (same n, family, frequency) and back.
fn check_pairs(modes: &[Mode]) -> Result<(), WheelModalError> {
    let mut partner: Vec<Option<usize>> = vec![None; modes.len()];
    for (i, mi) in modes.iter().enumerate() {
        if mi.member != Some(Member::Cos) {
            continue;
        }
        // The closest unmatched sin member of the same harmonic and family.
        let best = modes
            .iter()
            .enumerate()
            .filter(|(j, mj)| {
                partner[*j].is_none()
                    && mj.member == Some(Member::Sin)
                    && mj.nodal_diameters == mi.nodal_diameters
                    && mj.family == mi.family
                    && same_frequency(mj.frequency_hz, mi.frequency_hz)
            })
            .min_by(|(_, a), (_, b)| {
                let da = (a.frequency_hz - mi.frequency_hz).abs();
                let db = (b.frequency_hz - mi.frequency_hz).abs();
                da.total_cmp(&db)
            })
            .map(|(j, _)| j);
        if let Some(j) = best {
            partner[i] = Some(j);
            partner[j] = Some(i);
        }
    }
    for (i, m) in modes.iter().enumerate() {
        if let (Some(member), None) = (m.member, partner[i]) {
            let missing = match member {
                Member::Cos => Member::Sin,
                Member::Sin => Member::Cos,
            };
            return Err(WheelModalError::UnpairedMember {
                mode: i,
                member: member.name().into(),
                missing: missing.name().into(),
                nodal_diameters: m.nodal_diameters,
                frequency_hz: m.frequency_hz,
            });
        }
    }
    Ok(())
}

/// Pretty JSON with every array that holds no object and no string (numbers, `null`s and
/// arrays of them) joined onto one line: `[\n  1.0,\n  2.0\n]` becomes `[1.0, 2.0]`.
fn numbers_on_one_line(pretty: &str) -> String {
    let bytes = pretty.as_bytes();
    let mut out = String::with_capacity(pretty.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'[' {
            // The matching bracket, unless an object or a string comes first.
            let mut depth = 0;
            let mut end = None;
            for (j, &b) in bytes.iter().enumerate().skip(i) {
                match b {
                    b'[' => depth += 1,
                    b']' => {
                        depth -= 1;
                        if depth == 0 {
                            end = Some(j);
                            break;
                        }
                    }
                    b'{' | b'"' => break,
                    _ => {}
                }
            }
            if let Some(j) = end {
                let inner: String = pretty[i..=j]
                    .split_whitespace()
                    .collect::<Vec<_>>()
                    .join(" ");
                out.push_str(&inner.replace("[ ", "[").replace(" ]", "]"));
                i = j + 1;
                continue;
            }
        }
        // Strings hold no brackets that matter here except inside quotes: copy them whole.
        if bytes[i] == b'"' {
            let mut j = i + 1;
            while j < bytes.len() && bytes[j] != b'"' {
                j += if bytes[j] == b'\\' { 2 } else { 1 };
            }
            out.push_str(&pretty[i..=j.min(bytes.len() - 1)]);
            i = j + 1;
            continue;
        }
        out.push(bytes[i] as char);
        i += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::Family;

    #[test]
    fn family_names_are_the_file_labels() {
        for f in [
            Family::Axial,
            Family::Radial,
            Family::Circumferential,
            Family::Torsional,
            Family::Other,
        ] {
            assert_eq!(serde_json::to_value(f).ok(), Some(f.name().into()));
        }
    }
}
