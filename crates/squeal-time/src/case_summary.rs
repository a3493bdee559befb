//! The result files of `squeal simulate`: per case (`case-N/summary.json`) what was drawn,
//! how it was simulated and its [`CaseReport`]; over the cases (`summary.json`) the winning
//! tone of each, its level, and the winning tones grouped. Their JSON Schemas are
//! `squeal schema case-summary` and `squeal schema simulate`.

use crate::contact::ContactModel;
use crate::crossing_growth::CrossingGrowth;
use crate::linear_growth::LinearTone;
use crate::report::CaseReport;
use crate::spectrum::ToneState;
use crate::time_domain::{SimulationParams, TimeDomain};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use squeal_loop::Provenance;
use squeal_loop::nullable;
use squeal_loop::scenario::Drawn;
use track_mobility::RailFitReport;

/// Which case of a scenario: one of its Monte Carlo, or the nominal one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum CaseLabel {
    /// Case index of the Monte Carlo (0-based).
    Drawn(usize),
    /// Every distribution at its mean: the string `nominal`.
    Nominal(Nominal),
}

/// The nominal case's label.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
pub enum Nominal {
    /// `nominal`.
    #[serde(rename = "nominal")]
    Nominal,
}

impl CaseLabel {
    /// The case index, `None` for the nominal case.
    pub fn index(self) -> Option<usize> {
        match self {
            CaseLabel::Drawn(c) => Some(c),
            CaseLabel::Nominal(_) => None,
        }
    }
}

impl From<Option<usize>> for CaseLabel {
    fn from(case: Option<usize>) -> Self {
        case.map_or(CaseLabel::Nominal(Nominal::Nominal), CaseLabel::Drawn)
    }
}

/// One drawn value of a case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct DrawnValue {
    /// JSON path of the distribution in the scenario file.
    pub path: String,
    /// The value drawn, in the file's unit of that key.
    pub value: f64,
}

/// The files written beside a case's summary, with what they hold.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct CaseFiles {
    /// Time histories of the contacts and point 0.
    pub time_history: String,
    /// Velocity spectra over the analysis window.
    pub spectrum: String,
    /// Velocity spectrograms at point 0.
    pub spectrogram: String,
    /// Radiated sound spectrum over the analysis window.
    pub sound: String,
}

impl Default for CaseFiles {
    fn default() -> Self {
        Self {
            time_history: "time_history.csv".into(),
            spectrum: "spectrum.csv (analysis window; mean square per line, levels dB re 1e-9 m/s)"
                .into(),
            spectrogram: "spectrogram.csv (point-0 axial uy and radial uz, dB re 1e-9 m/s)".into(),
            sound: "sound.csv (analysis window)".into(),
        }
    }
}

/// `case-N/summary.json` (`nominal/summary.json`) of `squeal simulate`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct CaseSummary {
    /// Format, scenario, program version and seed.
    #[serde(flatten)]
    pub provenance: Provenance,
    /// Which case.
    pub case: CaseLabel,
    /// The values its distributions drew.
    pub drawn: Vec<DrawnValue>,
    /// The contact law integrated.
    pub contact_law: ContactModel,
    /// Initial contact velocity of each mode, m/s.
    pub perturbation_m_s: f64,
    /// The other files of the case.
    pub files: CaseFiles,
    /// What the simulation found.
    pub report: CaseReport,
}

impl CaseSummary {
    /// The `schema` of the format.
    pub const SCHEMA: &'static str = "squeal-simulate-case/1";

    /// The summary of `case`, drawn as `drawn`, simulated with `params`.
    pub fn new(
        provenance: Provenance,
        case: CaseLabel,
        drawn: &[Drawn],
        params: &SimulationParams,
        report: CaseReport,
    ) -> Self {
        Self {
            provenance,
            case,
            drawn: drawn
                .iter()
                .map(|(path, value)| DrawnValue {
                    path: path.clone(),
                    value: *value,
                })
                .collect(),
            contact_law: params.contact,
            perturbation_m_s: params.perturbation_m_s,
            files: CaseFiles::default(),
            report,
        }
    }
}

/// `summary.json` of `squeal simulate`: all cases run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct SimulateSummary {
    /// Format, scenario, program version and seed.
    #[serde(flatten)]
    pub provenance: Provenance,
    /// The contact law integrated.
    pub contact_law: ContactModel,
    /// Simulated time per case, s.
    pub duration_s: f64,
    /// Time step, s.
    pub time_step_s: f64,
    /// The rail model (null for a rigid rail).
    #[serde(deserialize_with = "nullable")]
    pub rail: Option<RailFitReport>,
    /// One row per case, in the order run.
    pub cases: Vec<CaseRow>,
    /// The winning tones grouped over the cases (within 3 % of each other), most wins
    /// first.
    pub tones: Vec<WinningTone>,
}

/// One case in [`SimulateSummary`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct CaseRow {
    /// Which case.
    pub case: CaseLabel,
    /// Frequency of the dominant tone, Hz (null without vibration).
    #[serde(deserialize_with = "nullable")]
    pub dominant_hz: Option<f64>,
    /// Its axial RMS velocity at point 0, m/s (null without vibration).
    #[serde(deserialize_with = "nullable")]
    pub axial_rms_m_s: Option<f64>,
    /// Its radial RMS velocity at point 0, m/s (null without vibration).
    #[serde(deserialize_with = "nullable")]
    pub radial_rms_m_s: Option<f64>,
    /// Whether it settled into a limit cycle (null without vibration).
    #[serde(deserialize_with = "nullable")]
    pub limit_cycle: Option<bool>,
    /// Its growth rate over the analysis window, 1/s (null without vibration).
    #[serde(deserialize_with = "nullable")]
    pub growth_rate_per_s: Option<f64>,
    /// What its envelope does over the analysis window (null without vibration).
    #[serde(deserialize_with = "nullable")]
    pub state: Option<ToneState>,
    /// The tones growing in the linear phase, fastest first (matrix pencil fit of the
    /// initial window).
    pub linear_tones: Vec<LinearTone>,
    /// SPL at the receiver, dB re 20 µPa.
    pub spl_db: f64,
    /// A-weighted SPL at the receiver, dB(A).
    pub spl_dba: f64,
    /// Sound power level, dB re 1 pW.
    pub sound_power_level_db: f64,
    /// The frequency-domain crossings and their growth.
    pub crossings: Vec<CrossingGrowth>,
    /// Relative energy residual (of the friction work), dimensionless.
    pub energy_relative_residual: f64,
}

/// A tone that wins in some cases.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct WinningTone {
    /// Frequency of the first case's tone in the group, Hz.
    pub frequency_hz: f64,
    /// Cases whose dominant tone it is.
    pub cases_won: usize,
    /// Energy mean of their A-weighted SPL, dB(A).
    pub mean_spl_dba: f64,
}

/// Relative distance within which two winning tones are one, dimensionless.
const SAME_TONE: f64 = 0.03;

impl SimulateSummary {
    /// The `schema` of the format.
    pub const SCHEMA: &'static str = "squeal-simulate/1";

    /// The summary of the cases `runs` (label and report) simulated by `td`.
    pub fn new(provenance: Provenance, td: &TimeDomain, runs: &[(CaseLabel, CaseReport)]) -> Self {
        Self {
            provenance,
            contact_law: td.params().contact,
            duration_s: td.params().duration_s,
            time_step_s: td.time_step_s(),
            rail: td.rail().map(|r| r.report().clone()),
            cases: runs.iter().map(|(c, r)| CaseRow::new(*c, r)).collect(),
            tones: winning_tones(runs.iter().map(|(_, r)| r)),
        }
    }
}

impl CaseRow {
    fn new(case: CaseLabel, r: &CaseReport) -> Self {
        let t = r.dominant_tone;
        Self {
            case,
            dominant_hz: t.map(|t| t.frequency_hz),
            axial_rms_m_s: t.map(|t| t.axial_rms_m_s),
            radial_rms_m_s: t.map(|t| t.radial_rms_m_s),
            limit_cycle: t.map(|t| t.limit_cycle),
            growth_rate_per_s: t.map(|t| t.growth_rate_per_s),
            state: t.map(|t| t.state),
            linear_tones: r.linear_tones.clone(),
            spl_db: r.sound.spl_db,
            spl_dba: r.sound.spl_dba,
            sound_power_level_db: r.sound.power_level_db,
            crossings: r.crossings.clone(),
            energy_relative_residual: r.energy_relative_residual,
        }
    }
}

/// The winning tones grouped (within [`SAME_TONE`] of the group's first tone): how often
/// each wins and the energy mean of its A-weighted levels.
fn winning_tones<'a>(reports: impl Iterator<Item = &'a CaseReport>) -> Vec<WinningTone> {
    let mut groups: Vec<(f64, Vec<f64>)> = Vec::new();
    for r in reports {
        let Some(t) = r.dominant_tone else { continue };
        match groups
            .iter_mut()
            .find(|(f, _)| (t.frequency_hz / *f - 1.0).abs() < SAME_TONE)
        {
            Some((_, levels)) => levels.push(r.sound.spl_dba),
            None => groups.push((t.frequency_hz, vec![r.sound.spl_dba])),
        }
    }
    groups.sort_by_key(|g| std::cmp::Reverse(g.1.len()));
    groups
        .iter()
        .map(|(f, levels)| WinningTone {
            frequency_hz: *f,
            cases_won: levels.len(),
            mean_spl_dba: 10.0
                * (levels.iter().map(|l| 10f64.powf(l / 10.0)).sum::<f64>() / levels.len() as f64)
                    .log10(),
        })
        .collect()
}
