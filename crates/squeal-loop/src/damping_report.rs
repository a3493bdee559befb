//! The record of a damping study (`damping.json` of `squeal damping`): the multipliers, the
//! occurrence per wheel mode before and after them, and the modes no multiplier brought
//! below the target. Its JSON Schema is `squeal schema damping`.

use crate::damping_design::DampingOutcome;
use crate::occurrence::ModeOccurrence;
use crate::provenance::Provenance;
use crate::scenario::DampingMultiplier;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `damping.json` of `squeal damping`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct DampingReport {
    /// Format, scenario, program version and seed.
    #[serde(flatten)]
    pub provenance: Provenance,
    /// Cases per Monte-Carlo run.
    pub cases: usize,
    /// Whether the multipliers were given or searched for.
    pub mode: DampingSearch,
    /// Target occurrence per mode, fraction of cases (dimensionless).
    pub target: f64,
    /// The multipliers applied (on top of the scenario's own).
    pub multipliers: Vec<DampingMultiplier>,
    /// Occurrence per wheel mode without the multipliers, by mode frequency.
    pub before: Vec<ModeFraction>,
    /// Occurrence per wheel mode with them, by mode frequency.
    pub after: Vec<ModeFraction>,
    /// Modes still at or above the target with the largest multiplier tried.
    pub unreachable: Vec<UnreachableMode>,
    /// Monte-Carlo runs made.
    pub monte_carlo_runs: usize,
}

/// How the multipliers of a damping study were chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum DampingSearch {
    /// Given on the command line.
    Given,
    /// Searched for (the smallest that bring every mode below the target).
    Search,
}

/// Occurrence attributed to one wheel mode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ModeFraction {
    /// Index of the mode in the wheel model.
    pub mode_index: usize,
    /// Its natural frequency, Hz.
    pub mode_hz: f64,
    /// Cases in which the mode dominates at least one crossing.
    pub cases: usize,
    /// `cases` over the cases analysed, dimensionless.
    pub fraction: f64,
    /// Mean frequency of its crossings, Hz.
    pub mean_squeal_hz: f64,
}

/// A mode that stayed above the target.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct UnreachableMode {
    /// Its natural frequency, Hz.
    pub mode_hz: f64,
    /// Its occurrence with the largest multiplier, fraction of cases (dimensionless).
    pub fraction: f64,
}

impl DampingReport {
    /// The `schema` of the format.
    pub const SCHEMA: &'static str = "squeal-damping/1";

    /// The record of a damping study of `cases` cases per run against `target`.
    pub fn new(
        provenance: Provenance,
        cases: usize,
        mode: DampingSearch,
        target: f64,
        outcome: &DampingOutcome,
    ) -> Self {
        let fractions = |occ: &[ModeOccurrence]| {
            occ.iter()
                .map(|m| ModeFraction {
                    mode_index: m.mode_index,
                    mode_hz: m.mode_hz,
                    cases: m.cases,
                    fraction: m.fraction,
                    mean_squeal_hz: m.mean_squeal_hz,
                })
                .collect()
        };
        Self {
            provenance,
            cases,
            mode,
            target,
            multipliers: outcome.multipliers.clone(),
            before: fractions(&outcome.before),
            after: fractions(&outcome.after),
            unreachable: outcome
                .unreachable
                .iter()
                .map(|&(mode_hz, fraction)| UnreachableMode { mode_hz, fraction })
                .collect(),
            monte_carlo_runs: outcome.runs,
        }
    }
}
