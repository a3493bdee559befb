//! The Monte Carlo over uncertain contact conditions (paper Sect. 4: 450 cases per wheel).
//!
//! Case i draws its inputs from its own random stream seeded from (seed, i) and is analysed
//! independently, so results do not depend on the thread count, the order of evaluation, or
//! how many other cases run. Cases run in parallel with rayon; the rail mobility is
//! tabulated once and shared, unless a track key is a distribution: each case then tabulates
//! its own track, to the coarser [`DRAWN_TRACK_TABLE`] tolerance. A fixed elastic track also
//! gets its rational fit, once (the rail at complex frequency, for the closed-loop poles:
//! `track_mobility::RailFit`, the one the time domain realises); a drawn one does not (a fit
//! costs some 0.2 s of CPU, a case's analysis a few ms), so its cases have no poles.

use crate::analysis::{CaseAnalysis, analyse};
use crate::case_model::{CaseInput, CaseModel, ElasticRail};
use crate::error::{LoopError, Result, invalid};
use crate::scenario::{Drawn, FrequencyRange, Range, Scenario};
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use track_mobility::{RailFit, RailFitParams, RailMobilityTable, TableParams, TrackConfig};

/// Most worker threads of a run: beyond the cores of any workstation, each thread only adds
/// its stack (and the OS refuses a few thousand).
pub const MAX_THREADS: usize = 256;

/// What one case drew and found (serialisable: the per-case records of a shard of a sweep,
/// `cases.jsonl`, from which the merge rebuilds the summary).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CaseRecord {
    /// Case index (0-based).
    pub index: usize,
    /// The drawn values of every distribution leaf (JSON path, value in the file's unit).
    pub drawn: Vec<Drawn>,
    /// Names of the contacts that dropped out for want of load.
    pub dropped: Vec<String>,
    /// The analysis, or the reason it could not be made.
    pub outcome: std::result::Result<CaseAnalysis, String>,
}

/// The table of a drawn track, built once per case: the shared table's settings
/// ([`TableParams::default`]) but refined until every interval's midpoint is predicted within
/// 1e-3 of the row and column scale (instead of 3e-5). Measured on the default track over
/// 95-5250 Hz at 2000 frequencies: 171 nodes instead of 405, built in about 70 ms instead
/// of 175 ms on one core, largest error 7.4e-4 of the row and column scale (instead of
/// 2.7e-5); the bound is tested in `tests/drawn_inputs.rs`.
pub fn drawn_track_table() -> TableParams {
    TableParams {
        build_tolerance: 1e-3,
        ..TableParams::default()
    }
}

/// The rail table of `track` over the analysis band `f` (none for a rigid track), with a
/// margin so that bisection at the ends stays inside the table.
pub(crate) fn rail_table(
    track: &TrackConfig,
    f: FrequencyRange,
    params: &TableParams,
) -> Result<Option<RailMobilityTable>> {
    let track = track.build()?;
    if matches!(track, track_mobility::Track::Rigid) {
        return Ok(None);
    }
    let table = RailMobilityTable::new(&track, 0.95 * f.min, 1.05 * f.max, params)?;
    Ok(Some(table))
}

/// A scenario ready for its Monte Carlo.
pub struct Study<'s> {
    scenario: &'s Scenario,
    rail: Option<RailMobilityTable>,
    fit: Option<RailFit>,
}

impl<'s> Study<'s> {
    /// Builds the shared rail table (none for a rigid track; of the nominal track when a
    /// track key is drawn) and, for a fixed elastic track, the rail's rational fit (both at
    /// once, on two threads when there are).
    pub fn new(scenario: &'s Scenario) -> Result<Self> {
        let f = scenario.file.frequency_hz;
        let (table, fit) = rayon::join(
            || rail_table(&scenario.track, f, &TableParams::default()),
            || Self::fit_rail(scenario),
        );
        Ok(Self {
            scenario,
            rail: table?,
            fit: fit?,
        })
    }

    /// The rail's rational fit of [`new`](Self::new) alone (none for a rigid or a drawn
    /// track): what a time-domain simulation needs of the rail, so that it can start before
    /// the table ([`Self::model_on_fit`], then [`Self::with_rail_fit`] for the rest).
    pub fn fit_rail(scenario: &Scenario) -> Result<Option<RailFit>> {
        if scenario.track_is_drawn() {
            return Ok(None);
        }
        let f = scenario.file.frequency_hz;
        // The band and settings of the time domain's rail (`squeal-time`), so that a
        // closed-loop pole is the pole of the system `squeal simulate --linear` integrates.
        let track = scenario.track.build()?;
        Ok(RailFit::for_track(
            &track,
            f.min,
            f.max,
            &RailFitParams::default(),
        )?)
    }

    /// [`new`](Self::new) with the fit already made (`fit`: [`Self::fit_rail`]'s): builds
    /// the shared rail table alone. The same study as [`new`](Self::new)'s.
    pub fn with_rail_fit(scenario: &'s Scenario, fit: Option<RailFit>) -> Result<Self> {
        let f = scenario.file.frequency_hz;
        Ok(Self {
            scenario,
            rail: rail_table(&scenario.track, f, &TableParams::default())?,
            fit,
        })
    }

    /// The scenario studied.
    pub fn scenario(&self) -> &'s Scenario {
        self.scenario
    }

    /// The shared rail table, if the track is not rigid (of the nominal track when a track
    /// key is drawn).
    pub fn rail(&self) -> Option<&RailMobilityTable> {
        self.rail.as_ref()
    }

    /// The rail's rational fit, if the track is elastic and fixed.
    pub fn rail_fit(&self) -> Option<&RailFit> {
        self.fit.as_ref()
    }

    /// The model of a resolved case: with the case's own wheel and rail table when it drew
    /// them, else the scenario's.
    pub fn model<'a>(&'a self, input: &'a CaseInput) -> Result<CaseModel<'a>> {
        let rail = match &input.rail {
            Some(own) => Some(own),
            None => self.rail.as_ref(),
        };
        CaseModel::new(
            input,
            input.wheel.as_ref().unwrap_or(&self.scenario.wheel),
            // No fit when the track is drawn: the shared one would be the nominal track's.
            rail.map(|table| ElasticRail {
                table,
                fit: self.fit.as_ref(),
            }),
            self.scenario.analysis.min_normal_force_n,
        )
    }

    /// The model of a resolved case of `scenario` for the time domain, before the study's
    /// table exists: [`CaseModel::on_rail_fit`] with `fit` ([`Self::fit_rail`]'s), the
    /// case's own wheel as in [`Self::model`]. A drawn track (whose cases have their own
    /// tables, and no fit) is refused.
    pub fn model_on_fit<'a>(
        scenario: &'a Scenario,
        fit: Option<&'a RailFit>,
        input: &'a CaseInput,
    ) -> Result<CaseModel<'a>> {
        if input.rail.is_some() || scenario.track_is_drawn() {
            return Err(invalid(
                "track",
                "a drawn track: each case has its own rail table, and no rational fit",
            ));
        }
        CaseModel::on_rail_fit(
            input,
            input.wheel.as_ref().unwrap_or(&scenario.wheel),
            fit,
            scenario.analysis.min_normal_force_n,
        )
    }

    /// Forms the nominal case (every distribution at its mean) and its linearised model:
    /// what `squeal validate` checks, and what every run checks first, so that a scenario
    /// whose nominal case cannot even be formed is refused before any work.
    pub fn check_nominal(&self) -> Result<()> {
        let (input, _) = self.scenario.nominal()?;
        self.model(&input).map(|_| ())
    }

    /// Draws and analyses case `index`.
    pub fn run_case(&self, index: usize) -> CaseRecord {
        match self.scenario.case(index) {
            Ok((input, drawn)) => self.analyse_input(index, &input, drawn),
            Err(e) => failed_record(index, e.to_string()),
        }
    }

    /// Analyses a resolved case.
    pub fn analyse_input(&self, index: usize, input: &CaseInput, drawn: Vec<Drawn>) -> CaseRecord {
        let f = self.scenario.file.frequency_hz;
        let model = self.model(input);
        let dropped = match &model {
            Ok(m) => m
                .dropped()
                .iter()
                .map(|&k| input.contacts[k].name.clone())
                .collect(),
            Err(_) => Vec::new(),
        };
        let outcome = model
            .and_then(|m| analyse(&m, f.min, f.max, &self.scenario.analysis))
            .map_err(|e| e.to_string());
        CaseRecord {
            index,
            drawn,
            dropped,
            outcome,
        }
    }

    /// Runs cases `0..cases` on `threads` threads (None: all cores; at most
    /// [`MAX_THREADS`]), calling `progress` after each case. Records are in case order. The
    /// nominal case is checked first ([`Study::check_nominal`]); a run in which every case
    /// fails is an error with the first failure's message.
    pub fn run(
        &self,
        cases: usize,
        threads: Option<usize>,
        progress: &(dyn Fn() + Sync),
    ) -> Result<Vec<CaseRecord>> {
        self.run_while(cases, threads, &|| {
            progress();
            true
        })
    }

    /// [`Study::run`] that can be stopped: `progress` is called after each case and returns
    /// whether to go on. Once it has returned `false` no further case starts, the cases
    /// under way finish, and the run ends with [`LoopError::Stopped`] (an interrupted
    /// Monte Carlo has no summary: its cases would not be `0..cases`).
    pub fn run_while(
        &self,
        cases: usize,
        threads: Option<usize>,
        progress: &(dyn Fn() -> bool + Sync),
    ) -> Result<Vec<CaseRecord>> {
        let records = self.run_each(cases, threads, progress, &|i| self.run_case(i))?;
        some_case_succeeded(&records)?;
        Ok(records)
    }

    /// The cases `cases` (a block of `0..n`, e.g. one shard of a run split over machines)
    /// like [`Study::run_while`], record `i` for case `cases.start + i`; each record is the
    /// one the whole run makes (case i depends only on the seed and i). Unlike a whole run,
    /// a block whose every case failed is not an error here: whether the run failed is
    /// decided over all its blocks ([`some_case_succeeded`]).
    pub fn run_block(
        &self,
        cases: std::ops::Range<usize>,
        threads: Option<usize>,
        progress: &(dyn Fn() -> bool + Sync),
    ) -> Result<Vec<CaseRecord>> {
        let first = cases.start;
        self.run_each(cases.len(), threads, progress, &|i| {
            self.run_case(first + i)
        })
    }

    /// Runs the case at each point of `points` (one quantile per distribution leaf,
    /// [`Scenario::case_at`]; record `i` for point `i`) like [`Study::run`].
    pub fn run_points(
        &self,
        points: &[Vec<f64>],
        threads: Option<usize>,
        progress: &(dyn Fn() + Sync),
    ) -> Result<Vec<CaseRecord>> {
        let records = self.run_points_from(0, points, threads, &|| {
            progress();
            true
        })?;
        some_case_succeeded(&records)?;
        Ok(records)
    }

    /// The runs `first..first + points.len()` of a longer list of points (a block of a
    /// design, e.g. one shard of it), record `i` for run `first + i`, like
    /// [`Study::run_block`]: each record is the whole list's (run r depends only on its
    /// point), and a block whose every run failed is not an error here.
    pub fn run_points_from(
        &self,
        first: usize,
        points: &[Vec<f64>],
        threads: Option<usize>,
        progress: &(dyn Fn() -> bool + Sync),
    ) -> Result<Vec<CaseRecord>> {
        self.run_each(
            points.len(),
            threads,
            progress,
            &|i| match self.scenario.case_at(&points[i]) {
                Ok((input, drawn)) => self.analyse_input(first + i, &input, drawn),
                Err(e) => failed_record(first + i, e.to_string()),
            },
        )
    }

    /// `case(i)` for `i` in `0..n` on `threads` threads, in order, after checking the threads
    /// and the nominal case, while `progress` (called after each) says to go on.
    fn run_each(
        &self,
        n: usize,
        threads: Option<usize>,
        progress: &(dyn Fn() -> bool + Sync),
        case: &(dyn Fn(usize) -> CaseRecord + Sync),
    ) -> Result<Vec<CaseRecord>> {
        if let Some(t) = threads {
            Range::between(1.0, true, MAX_THREADS as f64, true, "(whole number)")
                .check("threads", t as f64)?;
        }
        self.check_nominal()?;
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads.unwrap_or(0))
            .build()
            .map_err(|e| invalid("threads", e.to_string()))?;
        let stop = AtomicBool::new(false);
        let records: Option<Vec<CaseRecord>> = pool.install(|| {
            (0..n)
                .into_par_iter()
                .map(|i| {
                    if stop.load(Ordering::Relaxed) {
                        return None;
                    }
                    let r = case(i);
                    if !progress() {
                        stop.store(true, Ordering::Relaxed);
                    }
                    Some(r)
                })
                .collect()
        });
        let records = match records {
            Some(r) if !stop.load(Ordering::Relaxed) => r,
            _ => return Err(LoopError::Stopped { cases: n }),
        };
        Ok(records)
    }
}

/// The record of a case that could not be formed.
fn failed_record(index: usize, error: String) -> CaseRecord {
    CaseRecord {
        index,
        drawn: Vec::new(),
        dropped: Vec::new(),
        outcome: Err(error),
    }
}

/// A run in which every case failed is an error quoting the first failure (a sweep reporting
/// "0 with possible squeal" would read as a quiet curve).
pub fn some_case_succeeded(records: &[CaseRecord]) -> Result<()> {
    match records.first().map(|r| &r.outcome) {
        Some(Err(first)) if records.iter().all(|r| r.outcome.is_err()) => Err(invalid(
            "cases",
            format!(
                "every one of the {} cases failed; case 0: {first}",
                records.len()
            ),
        )),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn failed(index: usize) -> CaseRecord {
        CaseRecord {
            index,
            drawn: Vec::new(),
            dropped: Vec::new(),
            outcome: Err(format!("case {index}: no Hertz ellipse")),
        }
    }

    #[test]
    fn a_run_whose_every_case_failed_is_an_error_quoting_case_0() {
        let e = some_case_succeeded(&[failed(0), failed(1)])
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("cases: every one of the 2 cases failed; case 0: case 0: no Hertz"),
            "{e}"
        );
        assert!(some_case_succeeded(&[]).is_ok());
        let mut one_ok = failed(1);
        one_ok.outcome = Ok(CaseAnalysis {
            unstable: Vec::new(),
            evaluations: 0,
            truncated: false,
            closed_loop: None,
        });
        assert!(some_case_succeeded(&[failed(0), one_ok]).is_ok());
    }
}
