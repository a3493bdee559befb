//! The scenario file (`squeal-scenario/1`) and its resolution into SI case inputs.

use super::contact::{CreepageSpec, FastsimSpec, FrictionSpec, GeometrySpec, MaterialSpec};
use super::param::{Param, Range};
use super::ranges;
use super::sampler::{AtQuantiles, Draw, Nominal, Sampler, Validate};
use crate::analysis::AnalysisParams;
use crate::case_model::{CaseInput, ContactInput};
use crate::crossings::ScanParams;
use crate::error::{LoopError, Result, invalid, wheel_error};
use rand_pcg::Pcg64;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use squeal_frames::ContactPoint;
use std::path::{Path, PathBuf};
use track_mobility::TrackConfig;
use wheel_modal::{ContactShapes, WheelModalError, WheelModel};

/// The schema tag of scenario files.
pub const SCENARIO_SCHEMA: &str = "squeal-scenario/1";

/// A scenario file as written by a user (units in the key names).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Must be `squeal-scenario/1`.
    pub schema: String,
    /// A title for reports.
    pub name: String,
    /// Free text.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// Seed of the Monte Carlo (case i draws from its own stream seeded from (seed, i)).
    pub seed: u64,
    /// Number of Monte-Carlo cases.
    pub cases: usize,
    /// Frequency range of the stability analysis, Hz.
    pub frequency_hz: FrequencyRange,
    /// Rolling speed V0, m/s.
    pub speed_m_s: Param,
    /// Elastic constants of wheel and rail.
    pub material: MaterialSpec,
    /// The wheel's modal model and damping edits.
    pub wheel: WheelSpec,
    /// The track (`model`: `rigid`, `continuous`, `embedded`); every number may be a
    /// distribution, drawn per case (the case's rail table is then built per case).
    pub track: TrackConfig<Param>,
    /// One or two contacts.
    pub contacts: Vec<ContactSpec>,
    /// Analysis settings (all optional).
    #[serde(default)]
    pub analysis: AnalysisSpec,
}

/// `{ "min": .., "max": .. }` in Hz.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FrequencyRange {
    /// Lowest frequency, Hz (> 0).
    pub min: f64,
    /// Highest frequency, Hz (> min, <= 20000).
    pub max: f64,
}

/// The wheel: a modal model (file path relative to the scenario, or inline) and damping edits.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct WheelSpec {
    /// Path to a `squeal-wheel-modal/1` or `/2` file (relative to the scenario) or the model inline.
    pub modal_model: ModalModelSpec,
    /// Multiply the damping ratio of the mode(s) nearest `mode_hz` by `factor` (a number,
    /// or a distribution drawn per case).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub damping_multipliers: Vec<DampingMultiplier<Param>>,
    /// How the mode shapes reach the contacts: `"rigid"`, the paper's rigid transfer of the
    /// point-0 shapes, or `"field"`, the FE displacement and rotation at each contact (the
    /// nearest point of the section boundary, at the angle x / r of its forward offset; needs
    /// a `squeal-wheel-modal/2` model). Default: `"field"` when the model carries the section
    /// field (version 2), `"rigid"` for a version 1 model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_shapes: Option<ContactShapesSpec>,
}

/// `wheel.contact_shapes` of a scenario (see [`WheelSpec::contact_shapes`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum ContactShapesSpec {
    /// Rigid transfer from point 0 (the paper's method).
    Rigid,
    /// The FE field at each contact (a version 2 wheel model).
    Field,
}

/// Where the wheel's modal model comes from.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum ModalModelSpec {
    /// A file path, relative to the scenario file.
    Path(String),
    /// The model itself.
    Inline(serde_json::Value),
}

/// A damping edit of the paper's damping study. In a scenario file the factor may be a
/// distribution, drawn per case.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(rename = "DampingMultiplier")]
pub struct DampingMultiplier<T = f64> {
    /// Frequency near which the mode is chosen, Hz.
    pub mode_hz: f64,
    /// Factor on its damping ratio (> 0).
    pub factor: T,
}

/// One contact of a scenario.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ContactSpec {
    /// Name (e.g. `tread`, `flange back`).
    pub name: String,
    /// Position P relative to point 0 in the wheel frame, mm.
    pub position_mm: [Param; 3],
    /// Contact angle θ, degrees (rotation about x; positive tilts the normal towards −y).
    pub angle_deg: Param,
    /// Normal load N0, kN (a contact below the threshold drops out of the case).
    pub normal_force_kn: Param,
    /// Steady creepages.
    pub creepage: CreepageSpec,
    /// Radii or semi-axes.
    pub geometry: GeometrySpec,
    /// Friction law.
    pub friction: FrictionSpec,
    /// FASTSIM settings.
    #[serde(default)]
    pub fastsim: FastsimSpec,
}

/// Optional analysis settings of a scenario.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct AnalysisSpec {
    /// A contact loaded below this drops out of the case, N.
    pub min_normal_force_n: f64,
    /// Density of the coarse frequency grid, points per decade.
    pub points_per_decade: usize,
    /// Refinement threshold on the change of an eigenvalue between samples.
    pub max_relative_change: f64,
    /// Width to which crossings are bisected, Hz.
    pub frequency_tolerance_hz: f64,
    /// Compute closed-loop poles when the track is rigid.
    pub closed_loop: bool,
    /// ...for wheels with at most this many modes.
    pub closed_loop_max_modes: usize,
}

impl Default for AnalysisSpec {
    fn default() -> Self {
        let p = AnalysisParams::default();
        Self {
            min_normal_force_n: p.min_normal_force_n,
            points_per_decade: p.scan.points_per_decade,
            max_relative_change: p.scan.max_relative_change,
            frequency_tolerance_hz: p.scan.frequency_tolerance_hz,
            closed_loop: p.closed_loop,
            closed_loop_max_modes: p.closed_loop_max_modes,
        }
    }
}

impl ScenarioFile {
    /// Parses scenario text; unknown keys and wrong types are reported with their JSON path.
    pub fn from_json(text: &str) -> Result<Self> {
        super::parse_json(text)
    }
}

impl AnalysisSpec {
    fn resolve(&self) -> Result<AnalysisParams> {
        Range::non_negative("N").check("analysis.min_normal_force_n", self.min_normal_force_n)?;
        Range::between(10.0, true, 100_000.0, true, "")
            .check("analysis.points_per_decade", self.points_per_decade as f64)?;
        Range::between(0.0, false, 1.0, true, "")
            .check("analysis.max_relative_change", self.max_relative_change)?;
        Range::between(1e-6, true, 10.0, true, "Hz").check(
            "analysis.frequency_tolerance_hz",
            self.frequency_tolerance_hz,
        )?;
        Ok(AnalysisParams {
            scan: ScanParams {
                points_per_decade: self.points_per_decade,
                max_relative_change: self.max_relative_change,
                frequency_tolerance_hz: self.frequency_tolerance_hz,
                min_interval_hz: self.frequency_tolerance_hz.min(1e-3),
                ..ScanParams::default()
            },
            min_normal_force_n: self.min_normal_force_n,
            closed_loop: self.closed_loop,
            closed_loop_max_modes: self.closed_loop_max_modes,
        })
    }
}

/// A scenario read, checked and ready to run: the file as read plus the wheel and track
/// models it names (with every distribution of the track and of the damping factors at its
/// mean: the nominal models).
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The file as read.
    pub file: ScenarioFile,
    /// The wheel's modal model with the fixed damping edits applied (a drawn factor is
    /// applied per case).
    pub wheel: WheelModel,
    /// The track parameters with every default filled in (a distribution at its mean).
    pub track: TrackConfig,
    /// Analysis settings.
    pub analysis: AnalysisParams,
}

/// A numeric leaf as drawn for a case: its JSON path and value in the file's unit.
pub type Drawn = (String, f64);

/// Records the values of distribution leaves while delegating to another sampler.
struct Recording<'s, S> {
    inner: &'s mut S,
    drawn: Vec<Drawn>,
}

impl<S: Sampler> Sampler for Recording<'_, S> {
    fn value(&mut self, path: &str, param: &Param, range: &Range) -> Result<f64> {
        let v = self.inner.value(path, param, range)?;
        if !matches!(param, Param::Value(_)) {
            self.drawn.push((path.to_owned(), v));
        }
        Ok(v)
    }
}

impl Scenario {
    /// Reads a scenario file; relative paths inside resolve against its folder.
    pub fn from_path(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|source| LoopError::Io {
            path: path.display().to_string(),
            source,
        })?;
        Self::from_json(&text, path.parent().unwrap_or(Path::new(".")))
    }

    /// Parses scenario text; `base_dir` is where relative paths point.
    pub fn from_json(text: &str, base_dir: &Path) -> Result<Self> {
        Self::from_file(ScenarioFile::from_json(text)?, base_dir)
    }

    /// Checks a parsed file and loads the models it names.
    pub fn from_file(file: ScenarioFile, base_dir: &Path) -> Result<Self> {
        if file.schema != SCENARIO_SCHEMA {
            return Err(invalid(
                "schema",
                format!(
                    "`{}` is not supported; expected `{SCENARIO_SCHEMA}`",
                    file.schema
                ),
            ));
        }
        ranges::CASES.check("cases", file.cases as f64)?;
        let f = file.frequency_hz;
        let hz = ranges::FREQUENCY_HZ;
        Range::between(hz.lo, true, hz.hi, false, hz.unit).check("frequency_hz.min", f.min)?;
        Range::between(f.min, false, hz.hi, true, hz.unit).check("frequency_hz.max", f.max)?;
        if !(1..=2).contains(&file.contacts.len()) {
            return Err(invalid(
                "contacts",
                format!(
                    "{} contacts given; the loop takes 1 or 2",
                    file.contacts.len()
                ),
            ));
        }
        let mut wheel = load_wheel(&file.wheel.modal_model, base_dir)?;
        let damping = &file.wheel.damping_multipliers;
        scale_damping(&mut wheel, damping, false, &mut Validate)?;
        if file.wheel.contact_shapes == Some(ContactShapesSpec::Field)
            && wheel.section_field().is_none()
        {
            return Err(invalid(
                "wheel.contact_shapes",
                "\"field\" needs a wheel model with a section field (squeal-wheel-modal/2); allowed: \"rigid\" for this model, or leave it out",
            ));
        }
        let track = resolve_track(&file.track, &mut Validate)?.resolved()?;
        let analysis = file.analysis.resolve()?;
        let scenario = Self {
            file,
            wheel,
            track,
            analysis,
        };
        scenario.resolve(&mut Validate)?;
        Ok(scenario)
    }

    /// The same scenario with further damping edits on the wheel (the paper's damping study).
    pub fn with_damping_multipliers(&self, edits: &[DampingMultiplier]) -> Result<Self> {
        let mut s = self.clone();
        for (i, d) in edits.iter().enumerate() {
            let path = format!("damping multiplier {i} ({} Hz x {})", d.mode_hz, d.factor);
            ranges::FREQUENCY_HZ.check(&path, d.mode_hz)?;
            ranges::DAMPING_FACTOR.check(&path, d.factor)?;
            s.wheel
                .scale_damping_near(d.mode_hz, d.factor, &Default::default())
                .map_err(wheel_error(path))?;
        }
        Ok(s)
    }

    /// How the wheel's shapes reach the contacts: `wheel.contact_shapes`, or by default the
    /// more accurate method the model allows ([`ContactShapes::best_for`]).
    pub fn contact_shapes(&self) -> ContactShapes {
        match self.file.wheel.contact_shapes {
            Some(ContactShapesSpec::Rigid) => ContactShapes::Rigid,
            Some(ContactShapesSpec::Field) => ContactShapes::Field,
            None => ContactShapes::best_for(&self.wheel),
        }
    }

    /// The nominal case: every distribution at its mean.
    pub fn nominal(&self) -> Result<(CaseInput, Vec<Drawn>)> {
        self.resolve(&mut Nominal)?.with_rail(self)
    }

    /// Case `index` of the Monte Carlo: its own random stream, so that the draws depend only
    /// on (seed, index).
    pub fn case(&self, index: usize) -> Result<(CaseInput, Vec<Drawn>)> {
        let mut rng = case_stream(self.file.seed, index);
        self.resolve(&mut Draw(&mut rng))?.with_rail(self)
    }

    /// The JSON paths of the distribution leaves, in the order they are drawn (the inputs of
    /// a sensitivity analysis).
    pub fn drawn_leaves(&self) -> Result<Vec<String>> {
        let r = self.resolve(&mut Validate)?;
        Ok(r.drawn.into_iter().map(|d| d.0).collect())
    }

    /// The case with every distribution leaf at its quantile in `quantiles` (one per leaf
    /// of [`Scenario::drawn_leaves`], in that order): a point of a sampling design.
    pub fn case_at(&self, quantiles: &[f64]) -> Result<(CaseInput, Vec<Drawn>)> {
        let mut s = AtQuantiles { quantiles, used: 0 };
        let r = self.resolve(&mut s)?;
        if s.used != quantiles.len() {
            return Err(invalid(
                "quantiles",
                format!(
                    "{} given for {} distribution leaves",
                    quantiles.len(),
                    s.used
                ),
            ));
        }
        r.with_rail(self)
    }

    /// Whether a track key is a distribution (each case then has its own rail table).
    pub fn track_is_drawn(&self) -> bool {
        let mut drawn = false;
        let _ = self.file.track.try_map(&mut |_, p: &Param| {
            drawn |= !matches!(p, Param::Value(_));
            Ok::<_, ()>(())
        });
        drawn
    }

    /// Whether a damping factor is a distribution (each case then has its own wheel).
    pub fn damping_is_drawn(&self) -> bool {
        let damping = &self.file.wheel.damping_multipliers;
        damping.iter().any(|d| !matches!(d.factor, Param::Value(_)))
    }

    /// Resolves every leaf through `s`: speed, material and contacts in the file's order,
    /// then the drawn track keys and the drawn damping factors (after the contacts, so that
    /// a scenario without them draws exactly what it drew before they existed).
    fn resolve<S: Sampler>(&self, s: &mut S) -> Result<Resolved> {
        let mut r = Recording {
            inner: s,
            drawn: Vec::new(),
        };
        let speed_m_s = r.value("speed_m_s", &self.file.speed_m_s, &ranges::SPEED_M_S)?;
        let material = self.file.material.resolve("material", &mut r)?;
        let contacts = self
            .file
            .contacts
            .iter()
            .enumerate()
            .map(|(k, c)| c.resolve(k, &mut r))
            .collect::<Result<Vec<_>>>()?;
        let track = if self.track_is_drawn() {
            Some(resolve_track(&self.file.track, &mut r)?.resolved()?)
        } else {
            None
        };
        let wheel = if self.damping_is_drawn() {
            let mut wheel = self.wheel.clone();
            scale_damping(
                &mut wheel,
                &self.file.wheel.damping_multipliers,
                true,
                &mut r,
            )?;
            Some(wheel)
        } else {
            None
        };
        Ok(Resolved {
            input: CaseInput {
                speed_m_s,
                material,
                contacts,
                wheel_shapes: self.contact_shapes(),
                wheel,
                rail: None,
            },
            drawn: r.drawn,
            track,
        })
    }
}

/// A case's leaves as numbers, before the case's rail table is built.
struct Resolved {
    input: CaseInput,
    drawn: Vec<Drawn>,
    /// The case's own track, when a track key is drawn.
    track: Option<TrackConfig>,
}

impl Resolved {
    /// The case input with the rail table of its own track, if it has one
    /// ([`crate::study::drawn_track_table`]).
    fn with_rail(mut self, scenario: &Scenario) -> Result<(CaseInput, Vec<Drawn>)> {
        if let Some(track) = &self.track {
            let table = crate::study::drawn_track_table();
            let f = scenario.file.frequency_hz;
            self.input.rail = crate::study::rail_table(track, f, &table)?;
        }
        Ok((self.input, self.drawn))
    }
}

/// The track's numbers through `s` (each key path prefixed with `track.`), every key's
/// range from [`ranges::track_leaf`].
fn resolve_track(track: &TrackConfig<Param>, s: &mut impl Sampler) -> Result<TrackConfig> {
    track.try_map(&mut |key, p| s.value(&format!("track.{key}"), p, &ranges::track_leaf(key)))
}

/// Applies the edits of `wheel.damping_multipliers` whose factor is a distribution
/// (`drawn`) or a number (not `drawn`) to `wheel`, in order, each factor through `s`, naming
/// each edit's path on failure.
fn scale_damping(
    wheel: &mut WheelModel,
    edits: &[DampingMultiplier<Param>],
    drawn: bool,
    s: &mut impl Sampler,
) -> Result<()> {
    for (i, d) in edits.iter().enumerate() {
        if matches!(d.factor, Param::Value(_)) == drawn {
            continue;
        }
        let path = format!("wheel.damping_multipliers[{i}]");
        ranges::FREQUENCY_HZ.check(&format!("{path}.mode_hz"), d.mode_hz)?;
        let factor = s.value(
            &format!("{path}.factor"),
            &d.factor,
            &ranges::DAMPING_FACTOR,
        )?;
        wheel
            .scale_damping_near(d.mode_hz, factor, &Default::default())
            .map_err(wheel_error(path))?;
    }
    Ok(())
}

/// The random stream of case `index`: PCG-64 with the state from the seed and the stream
/// selector from the index (O'Neill 2014: distinct streams are independent sequences).
pub fn case_stream(seed: u64, index: usize) -> Pcg64 {
    // SplitMix64 spreads small seeds over the state space.
    let mut z = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    Pcg64::new(u128::from(z) << 64 | u128::from(seed), index as u128)
}

fn load_wheel(spec: &ModalModelSpec, base_dir: &Path) -> Result<WheelModel> {
    match spec {
        ModalModelSpec::Path(p) => {
            let path: PathBuf = base_dir.join(p);
            WheelModel::from_path(&path).map_err(|source| {
                // An I/O error names the file already; the others only their JSON path.
                let key = match source {
                    WheelModalError::Io { .. } => "wheel.modal_model".to_owned(),
                    _ => format!("wheel.modal_model: {}", path.display()),
                };
                LoopError::Wheel { path: key, source }
            })
        }
        ModalModelSpec::Inline(v) => {
            WheelModel::from_json_value(v).map_err(wheel_error("wheel.modal_model"))
        }
    }
}

impl ContactSpec {
    fn resolve(&self, k: usize, s: &mut impl Sampler) -> Result<ContactInput> {
        let path = format!("contacts[{k}]");
        let p = |i: usize| format!("{path}.position_mm[{i}]");
        let offset = ranges::POSITION_MM;
        let position_m = [
            s.value(&p(0), &self.position_mm[0], &offset)? * 1e-3,
            s.value(&p(1), &self.position_mm[1], &offset)? * 1e-3,
            s.value(&p(2), &self.position_mm[2], &offset)? * 1e-3,
        ];
        let angle = s.value(
            &format!("{path}.angle_deg"),
            &self.angle_deg,
            &ranges::ANGLE_DEG,
        )?;
        let normal_force_kn = s.value(
            &format!("{path}.normal_force_kn"),
            &self.normal_force_kn,
            &ranges::NORMAL_FORCE_KN,
        )?;
        let creepage = self.creepage.resolve(&format!("{path}.creepage"), s)?;
        let geometry = self
            .geometry
            .resolve(&format!("{path}.geometry"), angle.to_radians(), s)?;
        let friction = self.friction.resolve(&format!("{path}.friction"), s)?;
        let fastsim = self.fastsim.resolve(&format!("{path}.fastsim"))?;
        Ok(ContactInput {
            name: self.name.clone(),
            point: ContactPoint::new(position_m, angle.to_radians()),
            normal_force_n: normal_force_kn * 1e3,
            creepage,
            geometry,
            friction,
            fastsim,
        })
    }
}
