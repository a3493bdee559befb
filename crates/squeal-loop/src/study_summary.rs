//! The summary of a Monte Carlo study (`summary.json` of `squeal sweep`): every possible
//! squeal frequency of every case, occurrence per one-third-octave band and per wheel mode,
//! the cases that failed or lost a contact, and the analysis settings. One type written by
//! the sweep, read back by `simulate --from-sweep` and compared by the fixture check; its
//! JSON Schema is `squeal schema summary`.

use crate::error::Result;
use crate::occurrence::{
    BandOccurrence, ToneOccurrence, band_occurrence, mode_occurrence, tone_occurrence,
};
use crate::provenance::{Provenance, nullable};
use crate::scenario::{FrequencyRange, Scenario, parse_json};
use crate::study::CaseRecord;
use indexmap::IndexMap;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use track_mobility::RailFitReport;
use wheel_modal::{Family, Member};

/// `summary.json` of `squeal sweep`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct StudySummary {
    /// Format, scenario, program version and seed.
    #[serde(flatten)]
    pub provenance: Provenance,
    /// Cases drawn.
    pub cases: usize,
    /// Cases with at least one possible squeal frequency.
    pub cases_with_squeal: usize,
    /// Cases that could not be analysed (listed in `failed`).
    pub cases_failed: usize,
    /// The frequency range analysed, Hz.
    pub frequency_hz: FrequencyRange,
    /// Every possible squeal frequency of every case, by case, then rising frequency.
    pub unstable: Vec<UnstableEntry>,
    /// Occurrence per one-third-octave band touching the frequency range, rising.
    pub occurrence: Vec<BandOccurrence>,
    /// Occurrence per wheel mode (modes that squeal in at least one case), by frequency.
    pub occurrence_by_mode: Vec<ModeOccurrenceEntry>,
    /// Contact name: number of cases in which it dropped out for want of load (in order of
    /// first appearance).
    #[schemars(with = "std::collections::BTreeMap<String, usize>")]
    pub dropped_contacts: IndexMap<String, usize>,
    /// The cases that could not be analysed, with the reason.
    pub failed: Vec<FailedCase>,
    /// Analysis settings and effort.
    pub analysis: AnalysisSettings,
    /// Largest error of the rail's rational fit over its band (`[0.5 f_min, 1.25 f_max]`),
    /// relative to the diagonal mobilities (`track_mobility::RailFitReport`), dimensionless:
    /// the rail of the closed-loop poles on an elastic track (null: a rigid track).
    // Added after the first release: a summary.json written before it reads as null.
    #[serde(default)]
    pub rail_fit_max_relative_error: Option<f64>,
    /// Wall-clock time of the Monte Carlo, s.
    pub elapsed_s: f64,
    /// Closed-loop poles with a positive growth rate: the distinct Newton poles of the
    /// crossings (present when some case listed them: rigid rail, `analysis.closed_loop`
    /// and a wheel of at most `analysis.closed_loop_max_modes` modes).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub closed_loop_unstable_poles: Option<Vec<UnstablePole>>,
    /// Occurrence near given tones (present with `--tones`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tones: Option<ToneSummary>,
}

/// One possible squeal frequency of one case.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct UnstableEntry {
    /// Case index (0-based).
    pub case: usize,
    /// Frequency of the crossing, Hz.
    pub frequency_hz: f64,
    /// Re λ at the crossing (> 1), dimensionless.
    pub re_lambda: f64,
    /// Direction of the crossing: +1 destabilising, −1 the reverse.
    pub sense: i8,
    /// Index of the dominant wheel mode in the wheel model (null if not named).
    #[serde(deserialize_with = "nullable")]
    pub mode_index: Option<usize>,
    /// Natural frequency of the dominant wheel mode, Hz (null if not named).
    #[serde(deserialize_with = "nullable")]
    pub mode_hz: Option<f64>,
    /// Share of the dominant mode in Σ |q̇_m|², in (0, 1] (null if not named).
    #[serde(deserialize_with = "nullable")]
    pub mode_share: Option<f64>,
    /// Growth rate Re s of the closed-loop pole the crossing leads to, 1/s (positive: the
    /// tone grows as e^{σt}; an elastic rail through its rational fit; null when the
    /// Newton iteration did not converge, or in a summary written before the field).
    // Added after the first release: a summary.json written before it reads as null.
    #[serde(default)]
    pub growth_rate_per_s: Option<f64>,
    /// Frequency Im s / 2π of that pole, Hz (null as `growth_rate_per_s`).
    // Added after the first release: a summary.json written before it reads as null.
    #[serde(default)]
    pub pole_frequency_hz: Option<f64>,
}

/// Occurrence attributed to one wheel mode, with the mode's labels.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ModeOccurrenceEntry {
    /// Index of the mode in the wheel model (the lower of a degenerate pair).
    pub mode_index: usize,
    /// Its natural frequency, Hz.
    pub mode_hz: f64,
    /// Its family label.
    pub family: Family,
    /// Its number of nodal diameters.
    pub nodal_diameters: u32,
    /// Member of its degenerate pair (null for n = 0 or an unpaired mode).
    #[serde(deserialize_with = "nullable")]
    pub member: Option<Member>,
    /// Cases in which the mode dominates at least one crossing.
    pub cases: usize,
    /// `cases` over the cases analysed, dimensionless.
    pub fraction: f64,
    /// Mean frequency of its crossings, Hz.
    pub mean_squeal_hz: f64,
    /// Lowest, median and highest frequency of its crossings, Hz.
    pub squeal_hz_range: [f64; 3],
    /// Lowest, median and highest growth rate of the closed-loop poles of its crossings,
    /// 1/s (null when none has a pole).
    // Added after the first release: a summary.json written before it reads as null.
    #[serde(default)]
    pub growth_rate_per_s_range: Option<[f64; 3]>,
}

/// A case that could not be analysed.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
pub struct FailedCase {
    /// Case index (0-based).
    pub case: usize,
    /// Why.
    pub error: String,
}

/// The analysis settings of the study and the effort spent.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct AnalysisSettings {
    /// A contact loaded below this drops out of the case, N.
    pub min_normal_force_n: f64,
    /// Grid density of the frequency sweep, points per decade.
    pub points_per_decade: usize,
    /// Largest relative change of G between grid points before refining, dimensionless.
    pub max_relative_change: f64,
    /// Frequency resolution of the crossings, Hz.
    pub frequency_tolerance_hz: f64,
    /// Evaluations of G over all cases.
    pub evaluations: usize,
    /// Cases whose sweep hit its evaluation limit.
    pub cases_truncated: usize,
}

/// A closed-loop pole with a positive growth rate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct UnstablePole {
    /// Case index (0-based).
    pub case: usize,
    /// Damped natural frequency, Hz.
    pub frequency_hz: f64,
    /// Growth rate Re s, 1/s (> 0).
    pub growth_rate_per_s: f64,
}

/// Occurrence of squeal near given tones.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ToneSummary {
    /// A case squeals near a tone when a possible squeal frequency lies within this fraction
    /// of the tone, dimensionless.
    pub relative_tolerance: f64,
    /// Per tone, in the order given.
    pub occurrence: Vec<ToneOccurrence>,
}

impl StudySummary {
    /// The `schema` of the format.
    pub const SCHEMA: &'static str = "squeal-sweep-summary/1";

    /// The summary of the case `records` of `scenario`'s Monte Carlo (with the rail's
    /// rational fit `rail_fit`, none for a rigid track), with occurrence near `tones_hz`
    /// (within `tone_tolerance` relative; none if empty) and the study's wall-clock time
    /// `elapsed_s`.
    pub fn new(
        provenance: Provenance,
        scenario: &Scenario,
        rail_fit: Option<&RailFitReport>,
        records: &[CaseRecord],
        tones_hz: &[f64],
        tone_tolerance: f64,
        elapsed_s: f64,
    ) -> Self {
        let f = scenario.file.frequency_hz;
        let modes = scenario.wheel.modes();
        let mode_hz: Vec<f64> = modes.iter().map(|m| m.frequency_hz).collect();
        let analysed = || {
            records
                .iter()
                .filter_map(|r| r.outcome.as_ref().ok().map(|a| (r.index, a)))
        };
        let unstable = analysed()
            .flat_map(|(case, a)| {
                a.unstable.iter().map(move |u| UnstableEntry {
                    case,
                    frequency_hz: u.frequency_hz,
                    re_lambda: u.re_lambda,
                    sense: u.sense,
                    mode_index: u.mode.map(|m| m.index),
                    mode_hz: u.mode.map(|m| m.frequency_hz),
                    mode_share: u.mode.map(|m| m.share),
                    growth_rate_per_s: u.pole.map(|p| p.growth_rate_per_s),
                    pole_frequency_hz: u.pole.map(|p| p.frequency_hz),
                })
            })
            .collect();
        let failed: Vec<FailedCase> = records
            .iter()
            .filter_map(|r| {
                r.outcome.as_ref().err().map(|e| FailedCase {
                    case: r.index,
                    error: e.clone(),
                })
            })
            .collect();
        let occurrence_by_mode = mode_occurrence(records, &mode_hz)
            .iter()
            .map(|m| {
                let mode = &modes[m.mode_index];
                ModeOccurrenceEntry {
                    mode_index: m.mode_index,
                    mode_hz: m.mode_hz,
                    family: mode.family,
                    nodal_diameters: mode.nodal_diameters,
                    member: mode.member,
                    cases: m.cases,
                    fraction: m.fraction,
                    mean_squeal_hz: m.mean_squeal_hz,
                    squeal_hz_range: m.squeal_hz_range,
                    growth_rate_per_s_range: m.growth_rate_per_s_range,
                }
            })
            .collect();
        let mut dropped_contacts = IndexMap::new();
        for name in records.iter().flat_map(|r| &r.dropped) {
            *dropped_contacts.entry(name.clone()).or_insert(0) += 1;
        }
        let closed_loop_unstable_poles =
            analysed().any(|(_, a)| a.closed_loop.is_some()).then(|| {
                analysed()
                    .filter_map(|(case, a)| a.closed_loop.as_ref().map(|p| (case, p)))
                    .flat_map(|(case, poles)| {
                        poles
                            .iter()
                            .filter(|p| p.growth_rate_per_s > 0.0)
                            .map(move |p| UnstablePole {
                                case,
                                frequency_hz: p.frequency_hz,
                                growth_rate_per_s: p.growth_rate_per_s,
                            })
                    })
                    .collect()
            });
        let a = &scenario.analysis;
        Self {
            provenance,
            cases: records.len(),
            cases_with_squeal: analysed().filter(|(_, a)| !a.unstable.is_empty()).count(),
            cases_failed: failed.len(),
            frequency_hz: f,
            unstable,
            occurrence: band_occurrence(records, f.min, f.max),
            occurrence_by_mode,
            dropped_contacts,
            failed,
            analysis: AnalysisSettings {
                min_normal_force_n: a.min_normal_force_n,
                points_per_decade: a.scan.points_per_decade,
                max_relative_change: a.scan.max_relative_change,
                frequency_tolerance_hz: a.scan.frequency_tolerance_hz,
                evaluations: analysed().map(|(_, a)| a.evaluations).sum(),
                cases_truncated: analysed().filter(|(_, a)| a.truncated).count(),
            },
            rail_fit_max_relative_error: rail_fit.map(|r| r.max_relative_error),
            elapsed_s,
            closed_loop_unstable_poles,
            tones: (!tones_hz.is_empty()).then(|| ToneSummary {
                relative_tolerance: tone_tolerance,
                occurrence: tone_occurrence(records, tones_hz, tone_tolerance),
            }),
        }
    }

    /// Reads a summary, naming the JSON path of a missing or ill-typed field; an error too
    /// if the file is of another format.
    pub fn from_json(text: &str) -> Result<Self> {
        Provenance::from_json(text, Self::SCHEMA)?;
        parse_json(text)
    }

    /// The cases with at least one possible squeal frequency, rising.
    pub fn squealing_cases(&self) -> Vec<usize> {
        let mut cases: Vec<usize> = self.unstable.iter().map(|u| u.case).collect();
        cases.sort_unstable();
        cases.dedup();
        cases
    }
}
