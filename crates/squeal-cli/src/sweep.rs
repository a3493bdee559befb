//! The Monte Carlo of a scenario and its result files: what `squeal sweep` computes and
//! writes, callable without a command line (the Python package's `sweep` and `save`).
//!
//! [`run`] draws and analyses the cases and reduces them to the [`StudySummary`] of
//! `summary.json`; [`write`] puts `summary.json`, `unstable.csv`, `cases.csv` and (unless
//! told not to) the Fig. 4 analogue and occurrence figures into a [`ResultSet`].

use crate::plots;
use crate::result_set::ResultSet;
use crate::scenario_source::Source;
use anyhow::Result;
use squeal_loop::scenario::{Range, ranges};
use squeal_loop::{CaseRecord, Study, StudySummary};
use std::fmt::Write as _;
use std::time::Instant;

/// How to run a sweep, beyond the scenario (whose `cases` and `seed` are already applied).
#[derive(Debug, Clone)]
pub struct Options {
    /// Worker threads (None: all cores), 1 to [`squeal_loop::MAX_THREADS`].
    pub threads: Option<usize>,
    /// Tones to compare with (Hz, each in [1, 20000]); the summary gains the fraction of
    /// cases squealing within `tone_tolerance` of each.
    pub tones: Vec<f64>,
    /// Relative tolerance for `tones`, in (0, 1).
    pub tone_tolerance: f64,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            threads: None,
            tones: Vec::new(),
            tone_tolerance: 0.05,
        }
    }
}

impl Options {
    /// Checks the tones (`--tones`) and their tolerance (`--tone-tolerance`).
    pub fn check(&self) -> Result<()> {
        for &t in &self.tones {
            ranges::FREQUENCY_HZ.check("--tones", t)?;
        }
        Range::between(0.0, false, 1.0, false, "")
            .check("--tone-tolerance", self.tone_tolerance)?;
        Ok(())
    }
}

/// A finished sweep: one record per case and their summary.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The case records, in case order.
    pub records: Vec<CaseRecord>,
    /// The content of `summary.json`.
    pub summary: StudySummary,
    /// The tones compared with (for the figures' markers).
    pub tones: Vec<f64>,
}

/// Runs the sweep of `source` on `study` (made from `source.scenario`). `keep_going` is
/// called after each case and returns whether to go on (see [`Study::run_while`]).
/// `elapsed_s` of the summary counts from `start`.
pub fn run(
    source: &Source,
    study: &Study,
    options: &Options,
    start: Instant,
    keep_going: &(dyn Fn() -> bool + Sync),
) -> Result<Sweep> {
    options.check()?;
    let records = study.run_while(source.scenario.file.cases, options.threads, keep_going)?;
    summarise(
        source,
        study,
        records,
        options,
        start.elapsed().as_secs_f64(),
    )
}

/// The [`Sweep`] of `records` (cases `0..n` of `source`, in order: a whole run's, or the
/// merged records of its shards), its summary taking `elapsed_s` as the run's time.
pub fn summarise(
    source: &Source,
    study: &Study,
    records: Vec<CaseRecord>,
    options: &Options,
    elapsed_s: f64,
) -> Result<Sweep> {
    let summary = StudySummary::new(
        source.provenance(StudySummary::SCHEMA),
        &source.scenario,
        study.rail_fit().map(|f| f.report()),
        &records,
        &options.tones,
        options.tone_tolerance,
        elapsed_s,
    );
    Ok(Sweep {
        records,
        summary,
        tones: options.tones.clone(),
    })
}

/// Writes the files of `sweep` into `set` (without finishing it): `summary.json`,
/// `unstable.csv`, `cases.csv`, and with `figures` the Fig. 4 analogue and the occurrence
/// histogram (SVG and PNG), drawn over the nominal case of `study`.
pub fn write(
    set: &mut ResultSet,
    source: &Source,
    study: &Study,
    sweep: &Sweep,
    figures: bool,
) -> Result<()> {
    set.write_json("summary.json", &sweep.summary)?;
    set.write_csv("unstable.csv", &unstable_csv(&sweep.records))?;
    set.write_csv("cases.csv", &cases_csv(&sweep.records))?;
    if figures {
        let scenario = &source.scenario;
        let (input, _) = scenario.nominal()?;
        let model = study.model(&input)?;
        let band = scenario.file.frequency_hz;
        let grid = squeal_loop::frequency_grid(band.min, band.max, 800, scenario.wheel.modes());
        plots::sweep(
            set,
            &scenario.file.name,
            &sweep.records,
            &model,
            &grid,
            &sweep.tones,
        )?;
    }
    Ok(())
}

/// `unstable.csv`: one row per unstable frequency of every case.
pub fn unstable_csv(records: &[CaseRecord]) -> String {
    let mut s = String::from(
        "case,frequency_hz,re_lambda,sense,mode_index,mode_hz,mode_share,growth_rate_per_s,pole_frequency_hz\n",
    );
    for r in records {
        let Ok(a) = &r.outcome else { continue };
        for u in &a.unstable {
            let (mi, mh, ms) = match u.mode {
                Some(m) => (
                    m.index.to_string(),
                    format!("{}", m.frequency_hz),
                    format!("{}", m.share),
                ),
                None => (String::new(), String::new(), String::new()),
            };
            let (gr, pf) = u.pole.map_or((String::new(), String::new()), |p| {
                (
                    format!("{}", p.growth_rate_per_s),
                    format!("{}", p.frequency_hz),
                )
            });
            let _ = writeln!(
                s,
                "{},{},{},{},{mi},{mh},{ms},{gr},{pf}",
                r.index, u.frequency_hz, u.re_lambda, u.sense
            );
        }
    }
    s
}

/// `cases.csv`: one row per case, its drawn values, dropped contacts, count or error.
pub fn cases_csv(records: &[CaseRecord]) -> String {
    let columns: Vec<&str> = records
        .iter()
        .find(|r| !r.drawn.is_empty())
        .map_or(Vec::new(), |r| {
            r.drawn.iter().map(|d| d.0.as_str()).collect()
        });
    let mut s = String::from("case");
    for c in &columns {
        s.push(',');
        s.push_str(c);
    }
    s.push_str(",dropped_contacts,unstable_frequencies,error\n");
    for r in records {
        let _ = write!(s, "{}", r.index);
        for c in &columns {
            let v = r
                .drawn
                .iter()
                .find(|d| d.0 == *c)
                .map_or(String::new(), |d| format!("{}", d.1));
            let _ = write!(s, ",{v}");
        }
        let (n, err) = match &r.outcome {
            Ok(a) => (a.unstable.len().to_string(), String::new()),
            Err(e) => (String::new(), format!("\"{}\"", e.replace('"', "'"))),
        };
        let _ = writeln!(s, ",{},{n},{err}", r.dropped.join(";"));
    }
    s
}
