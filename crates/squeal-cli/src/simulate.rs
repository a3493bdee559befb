//! Cases of a scenario integrated in time (`squeal-time`) and their result files: what
//! `squeal simulate` computes and writes, callable without a command line (the Python
//! package's `simulate` and `save`).
//!
//! [`setup`] checks the options and prepares the time domain (the rail's fit; the study's
//! rail table is built when a case's crossings first need it, [`Setup::study`]);
//! [`run_case`] simulates one case and reports it ([`CaseRun`]: the [`Simulation`] and the
//! [`CaseSummary`] of `case-N/summary.json`); [`write_case`] puts the case's files into a
//! [`ResultSet`] and [`write_summary`] the files over all cases (`summary.json`,
//! `cases.csv`). [`simulate_and_write_case`] (`squeal simulate`) and [`run_case_beside`] (the
//! Python package's `simulate`) are the same runs with the stepping started from the rail's
//! fit and the table, the crossings, the linear phase and the time history's text made
//! beside it.

use crate::plots;
use crate::result_set::{ResultSet, StreamedCsv, check_csv, json_text};
use crate::scenario_source::Source;
use anyhow::{Context, Result};
use squeal_loop::scenario::{Drawn, Scenario};
use squeal_loop::{CaseAnalysis, CaseInput, CaseModel, Study, analyse};
use squeal_time::{
    CaseLabel, CaseReport, CaseSummary, ContactModel, LinearTone, ModalWindow, RadiationParams,
    RecordedChunk, ReportParams, Sample, SimulateSummary, Simulation, SimulationParams, Sound,
    SpectrogramParams, TimeDomain, TimeError, push_time_history_rows, time_history_header,
    write_spectra_csv,
};
use std::fmt::Write as _;
use std::sync::OnceLock;
use track_mobility::RailFit;

/// How to simulate, beyond the scenario (whose seed draws the cases and the perturbation's
/// signs). The defaults are those of `squeal simulate`. Serialised in the `shard.json` of
/// `simulate --shard`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Options {
    /// Simulated time per case, s, in (0, 1000] and at most 1e9 time steps (`--duration`).
    pub duration_s: f64,
    /// Time step, s (None: 1/(20 f_max)); at most 1/(4 f_max) and 0.01 s (`--time-step`).
    pub time_step_s: Option<f64>,
    /// The loop's linearised contact law instead of Hertz + FASTSIM (`--linear`).
    pub linear: bool,
    /// Initial contact velocity of each mode, m/s (`--perturbation`).
    pub perturbation_m_s: f64,
    /// Wheel radius for the radiation model, m (`--wheel-radius`).
    pub wheel_radius_m: f64,
    /// Receiver distance from the wheel, m (`--receiver-distance`).
    pub receiver_distance_m: f64,
    /// Receiver height above the rail head, m (`--receiver-height`).
    pub receiver_height_m: f64,
}

impl Default for Options {
    fn default() -> Self {
        let radiation = RadiationParams::default();
        Self {
            duration_s: 0.5,
            time_step_s: None,
            linear: false,
            perturbation_m_s: 1e-4,
            wheel_radius_m: radiation.wheel_radius_m,
            receiver_distance_m: radiation.receiver_distance_m,
            receiver_height_m: radiation.receiver_height_m,
        }
    }
}

/// The library's parameters set by a flag of `squeal simulate`.
const FLAGS: &[(&str, &str)] = &[
    ("duration_s", "--duration"),
    ("time_step_s", "--time-step"),
    ("perturbation_m_s", "--perturbation"),
    ("radiation.wheel_radius_m", "--wheel-radius"),
    ("radiation.receiver_distance_m", "--receiver-distance"),
    ("radiation.receiver_height_m", "--receiver-height"),
];

/// A range error of the time-domain library named by the flag that set the value. The hub
/// radius has no flag: it must stay below `--wheel-radius`, which is then at fault.
fn named_as_flag(e: TimeError, options: &Options) -> anyhow::Error {
    match e {
        TimeError::Invalid { field, .. } if field == "radiation.hub_radius_m" => {
            TimeError::Invalid {
                field: "--wheel-radius".into(),
                value: options.wheel_radius_m.to_string(),
                allowed: format!(
                    "above the radiation model's hub radius {} m",
                    RadiationParams::default().hub_radius_m
                ),
            }
            .into()
        }
        TimeError::Invalid {
            field,
            value,
            allowed,
        } => TimeError::Invalid {
            field: FLAGS
                .iter()
                .find(|(f, _)| *f == field)
                .map_or(field, |(_, flag)| (*flag).to_owned()),
            value,
            allowed,
        }
        .into(),
        other => other.into(),
    }
}

/// What every case of a run shares: the loop study, the time domain and the report's
/// parameters.
pub struct Setup<'a> {
    scenario: &'a Scenario,
    /// The study's rail fit, made first: the stepping needs it, not the table.
    rail_fit: Option<RailFit>,
    /// The scenario's study (its rail table), built when first asked for ([`Self::study`]).
    study: OnceLock<Result<Study<'a>>>,
    /// The time integration.
    pub time_domain: TimeDomain,
    /// Band and radiation model of the reports.
    pub report_params: ReportParams,
}

impl<'a> Setup<'a> {
    /// The scenario's study (its cases' models for the frequency domain), its rail table
    /// built on the first call (on the calling thread's pool); [`Study::new`]'s.
    pub fn study(&self) -> Result<&Study<'a>> {
        self.study
            .get_or_init(|| Ok(Study::with_rail_fit(self.scenario, self.rail_fit.clone())?))
            .as_ref()
            // The error is kept for a later call; each caller gets its text.
            .map_err(|e| anyhow::anyhow!("{e:#}"))
    }

    /// The model of a case's drawn `input` for the stepping alone, without the study's
    /// table ([`Study::model_on_fit`]).
    fn model_on_fit<'m>(&'m self, input: &'m CaseInput) -> squeal_loop::Result<CaseModel<'m>> {
        Study::model_on_fit(self.scenario, self.rail_fit.as_ref(), input)
    }
}

/// Checks the nominal case and `options` (range errors name the flags) and prepares the
/// time domain of `source`: the rail's fit, not its table (built when a case's
/// frequency-domain analysis first needs it, [`Setup::study`]; its errors then).
pub fn setup<'a>(source: &'a Source, options: &Options) -> Result<Setup<'a>> {
    let scenario = &source.scenario;
    let f = scenario.file.frequency_hz;
    let rail_fit = Study::fit_rail(scenario)?;
    let params = SimulationParams {
        duration_s: options.duration_s,
        time_step_s: options.time_step_s,
        contact: if options.linear {
            ContactModel::Linearised
        } else {
            ContactModel::Nonlinear
        },
        perturbation_m_s: options.perturbation_m_s,
        // The seed recorded in the outputs (--seed, the sweep's or the scenario's) draws the
        // perturbation's signs.
        seed: scenario.file.seed,
        ..SimulationParams::default()
    };
    let time_domain = TimeDomain::for_study_fit(scenario, rail_fit.as_ref(), params)
        .map_err(|e| named_as_flag(e, options))?;
    // The nominal check of `Study::check_nominal` (the model's set-up does not read the
    // table); after the time domain's, whose refusal of a drawn track says what to change.
    let (nominal, _) = scenario.nominal()?;
    Study::model_on_fit(scenario, rail_fit.as_ref(), &nominal)?;
    let report_params = ReportParams {
        band_hz: [f.min, f.max],
        radiation: RadiationParams {
            wheel_radius_m: options.wheel_radius_m,
            receiver_distance_m: options.receiver_distance_m,
            receiver_height_m: options.receiver_height_m,
            ..RadiationParams::default()
        },
        ..ReportParams::default()
    };
    report_params
        .radiation
        .check()
        .map_err(|e| named_as_flag(e, options))?;
    Ok(Setup {
        scenario,
        rail_fit,
        study: OnceLock::new(),
        time_domain,
        report_params,
    })
}

/// One case simulated.
pub struct CaseRun {
    /// Its folder in the result set: `case-N` or `nominal`.
    pub label: String,
    /// The time histories.
    pub simulation: Simulation,
    /// The content of `case-N/summary.json`.
    pub summary: CaseSummary,
    /// The radiated sound its report summarises (the lines of `sound.csv`).
    pub sound: Sound,
}

/// The folder of case `case` (None: the nominal case) in the result set: `case-N` or
/// `nominal`.
pub fn label(case: Option<usize>) -> String {
    case.map_or("nominal".to_owned(), |c| format!("case-{c}"))
}

/// Simulates case `case` (None: the nominal case) of `source`, calling `progress(step,
/// steps)` as it goes (every 1024 steps and after the last); the simulation stops with an
/// error ([`TimeError::Stopped`]) when it returns `false`.
pub fn run_case(
    source: &Source,
    setup: &Setup,
    case: Option<usize>,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<CaseRun> {
    let scenario = &source.scenario;
    let f = scenario.file.frequency_hz;
    let (input, drawn) = case_input(source, case)?;
    let label = label(case);
    let model = case_model(setup, &input, &label)?;
    let analysis = analyse(&model, f.min, f.max, &scenario.analysis)?;
    let simulation = setup
        .time_domain
        .simulate_while(&model, progress)
        .with_context(|| format!("{label}: simulating"))?;
    let (report, sound) = simulation.report_with_sound(&analysis.unstable, &setup.report_params)?;
    Ok(case_run(
        source, setup, case, &drawn, simulation, report, sound,
    ))
}

/// The drawn input of case `case` (None: the nominal case) and its drawn values.
fn case_input(source: &Source, case: Option<usize>) -> Result<(CaseInput, Vec<Drawn>)> {
    Ok(match case {
        Some(c) => source.scenario.case(c)?,
        None => source.scenario.nominal()?,
    })
}

/// The model of a case's drawn `input` (`label`: its folder, named in an error).
fn case_model<'a>(setup: &'a Setup, input: &'a CaseInput, label: &str) -> Result<CaseModel<'a>> {
    setup
        .study()?
        .model(input)
        .with_context(|| format!("{label}: preparing the case"))
}

/// The run of case `case` from its simulation and report.
fn case_run(
    source: &Source,
    setup: &Setup,
    case: Option<usize>,
    drawn: &[Drawn],
    simulation: Simulation,
    report: CaseReport,
    sound: Sound,
) -> CaseRun {
    let summary = CaseSummary::new(
        source.provenance(CaseSummary::SCHEMA),
        CaseLabel::from(case),
        drawn,
        setup.time_domain.params(),
        report,
    );
    CaseRun {
        label: label(case),
        simulation,
        summary,
        sound,
    }
}

/// The CSV text that `write` produces.
fn csv_text(name: &str, write: impl FnOnce(&mut Vec<u8>) -> std::io::Result<()>) -> Result<String> {
    let mut bytes = Vec::new();
    write(&mut bytes).with_context(|| format!("formatting {name}"))?;
    String::from_utf8(bytes).with_context(|| format!("{name}: not UTF-8 text"))
}

/// `time_history.csv` of a case.
pub fn time_history_csv(sim: &Simulation) -> Result<String> {
    csv_text("time_history.csv", |w| sim.write_time_history_csv(w))
}

/// The analysis files of a case, as (file name, text): `spectrum.csv` and `sound.csv` over
/// the analysis window and `spectrogram.csv`, up to 1.25 times the band's top.
pub fn analysis_csv(
    sim: &Simulation,
    report_params: &ReportParams,
) -> Result<Vec<(&'static str, String)>> {
    analysis_files(sim, report_params, &sim.sound(&report_params.radiation)?)
}

/// [`analysis_csv`] with the case's `sound` already computed (by its report).
fn analysis_files(
    sim: &Simulation,
    report_params: &ReportParams,
    sound: &Sound,
) -> Result<Vec<(&'static str, String)>> {
    let mut files = spectra_files(sim, report_params)?;
    files.push(sound_file(report_params, sound)?);
    Ok(files)
}

/// `sound.csv`: the line spectrum of `sound` up to 1.25 times the band's top.
fn sound_file(report_params: &ReportParams, sound: &Sound) -> Result<(&'static str, String)> {
    let f_max = report_params.band_hz[1];
    let text = csv_text("sound.csv", |w| sound.write_csv(w, 1.25 * f_max))?;
    Ok(("sound.csv", text))
}

/// `spectrum.csv` (the analysis window) and `spectrogram.csv`, up to 1.25 times the band's
/// top, as (file name, text).
fn spectra_files(
    sim: &Simulation,
    report_params: &ReportParams,
) -> Result<Vec<(&'static str, String)>> {
    let f_max = report_params.band_hz[1];
    let (t0, t1) = sim.analysis_window();
    let (axial, radial) = sim.spectra(t0, t1);
    let spectrum = csv_text("spectrum.csv", |w| {
        write_spectra_csv(w, &axial, &radial, 1.25 * f_max)
    })?;
    let sg = sim.spectrogram(&SpectrogramParams {
        max_frequency_hz: 1.25 * f_max,
        ..SpectrogramParams::default()
    });
    let spectrogram = csv_text("spectrogram.csv", |w| sg.write_csv(w))?;
    Ok(vec![
        ("spectrum.csv", spectrum),
        ("spectrogram.csv", spectrogram),
    ])
}

/// Writes the files of one case into its folder of `set`: `time_history.csv`,
/// `spectrum.csv`, `spectrogram.csv`, `sound.csv`, `summary.json`, and with `figures` the
/// time history and the spectrograms.
pub fn write_case(
    set: &mut ResultSet,
    report_params: &ReportParams,
    run: &CaseRun,
    figures: bool,
) -> Result<()> {
    let label = &run.label;
    // The time history's text (the largest file) on another core while the analysis
    // files are computed.
    let (history, analysis) = alongside(
        || time_history_csv(&run.simulation),
        || analysis_files(&run.simulation, report_params, &run.sound),
    );
    let history = history?;
    set.write_csv(&format!("{label}/time_history.csv"), &history)?;
    set.write_all(&files_after_history(run, analysis?)?)?;
    if figures {
        plots::simulation(set, label, &run.simulation)?;
    }
    Ok(())
}

/// The files of a case after `time_history.csv` but for the figures, checked, as (name in
/// the set, bytes) for [`ResultSet::write_all`]: the `analysis` files and `summary.json`.
fn files_after_history(
    run: &CaseRun,
    analysis: Vec<(&'static str, String)>,
) -> Result<Vec<(String, Vec<u8>)>> {
    let label = &run.label;
    let mut files = Vec::new();
    for (name, text) in analysis {
        let rel = format!("{label}/{name}");
        check_csv(&rel, &text)?;
        files.push((rel, text.into_bytes()));
    }
    let rel = format!("{label}/summary.json");
    let summary = json_text(&rel, &run.summary)?;
    files.push((rel, summary.into_bytes()));
    Ok(files)
}

/// What is recorded during a case's stepping, for the work beside it.
enum Recorded {
    Samples(Vec<Sample>),
    /// Shared with the recorder, which takes it back into the simulation.
    InitialWindow(std::sync::Arc<ModalWindow>),
}

/// What the work beside the stepping made: the frequency-domain analysis (the crossings),
/// the linear phase's tones and, when it was given one, `time_history.csv`, written but not
/// landed.
struct Beside {
    analysis: CaseAnalysis,
    linear_tones: Vec<LinearTone>,
    history: Option<StreamedCsv>,
}

/// [`run_case`] with the work of [`simulate_and_write_case`] beside the stepping but for the
/// time history's file (the stepping from the rail's fit; the rail table, the crossings and
/// the linear phase's pencils on a second thread): the same run (the Python package's
/// `simulate`, whose files are written later by [`write_case`]).
pub fn run_case_beside(
    source: &Source,
    setup: &Setup,
    case: Option<usize>,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<CaseRun> {
    let (input, drawn) = case_input(source, case)?;
    let label = label(case);
    let (simulation, beside) = step_beside(source, setup, (&input, &label), None, progress)?;
    let (report, sound) = simulation.report_with_tones(
        &beside.analysis.unstable,
        &setup.report_params,
        beside.linear_tones,
    )?;
    Ok(case_run(
        source, setup, case, &drawn, simulation, report, sound,
    ))
}

/// Steps the case `input` (labelled `label`) from the rail's fit while the work beside it
/// ([`beside_the_stepping`]) runs on a second thread, streaming the rows to `history` if
/// given. An error or a stop drops `history` (its temporary file removed).
fn step_beside(
    source: &Source,
    setup: &Setup,
    (input, label): (&CaseInput, &str),
    history: Option<StreamedCsv>,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<(Simulation, Beside)> {
    let model = setup
        .model_on_fit(input)
        .with_context(|| format!("{label}: preparing the case"))?;
    let rows = history.is_some();
    let failed = std::sync::atomic::AtomicBool::new(false);
    let (tx, rx) = std::sync::mpsc::channel();
    let (beside, simulation) = alongside(
        || {
            let done = beside_the_stepping(source, setup, (input, label), &model, history, rx);
            failed.store(done.is_err(), std::sync::atomic::Ordering::Relaxed);
            done
        },
        || {
            // A failure beside stops the stepping (its error is the one reported).
            let mut progress = |done, total| {
                !failed.load(std::sync::atomic::Ordering::Relaxed) && progress(done, total)
            };
            let simulation = setup.time_domain.simulate_observed(
                &model,
                &mut progress,
                &mut |chunk: RecordedChunk| {
                    // A send fails only when the thread beside has stopped on an error.
                    if let Some(w) = chunk.initial_window {
                        let _ = tx.send(Recorded::InitialWindow(std::sync::Arc::clone(w)));
                    }
                    if rows {
                        let _ = tx.send(Recorded::Samples(chunk.samples.to_vec()));
                    }
                },
            );
            // The channel closed: the thread beside finishes what it was sent.
            drop(tx);
            simulation
        },
    );
    let beside = beside?;
    let simulation = simulation.with_context(|| format!("{label}: simulating"))?;
    Ok((simulation, beside))
}

/// [`run_case`] and [`write_case`] in one, the same files: the stepping starts from the
/// rail's fit (the case's model without the table, [`Study::model_on_fit`]), and what does
/// not need the end of the history is done on a second thread while the case is stepped
/// (the rail table on the first case, then the frequency-domain analysis of its crossings;
/// the linear phase's matrix pencils once the initial window is recorded;
/// `time_history.csv`, its text, finite check, SHA-256 and temporary file, as the rows are
/// recorded), so that after the last step only the sound, the spectra and the figures
/// remain, on all threads, beside the time history's landing; the small files then land at
/// once ([`ResultSet::write_all`]). An error or a stop leaves the time history's temporary
/// file removed. Returns the case's summary.
pub fn simulate_and_write_case(
    set: &mut ResultSet,
    source: &Source,
    setup: &Setup,
    case: Option<usize>,
    figures: bool,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<CaseSummary> {
    let (input, drawn) = case_input(source, case)?;
    let label = label(case);
    let history = set.stream_csv(&format!("{label}/time_history.csv"))?;
    let (simulation, beside) =
        step_beside(source, setup, (&input, &label), Some(history), progress)?;
    let history = beside
        .history
        .context("time_history.csv was not streamed")?;
    let params = &setup.report_params;
    let staged = figures
        .then(|| plots::SimulationFigures::stage(set, &label))
        .transpose()?;
    // After the last step, all at once: the time history's landing (its sync, some 50 ms of
    // disk for 30 MB) on a thread of its own, and on the rayon pool the report (the sound's
    // modal spectra), the spectra and the figures.
    let (landed, (report, (spectra, pictures))) = alongside(
        || set.land(history),
        || {
            rayon::join(
                || {
                    simulation.report_with_tones(
                        &beside.analysis.unstable,
                        params,
                        beside.linear_tones,
                    )
                },
                || {
                    rayon::join(
                        || spectra_files(&simulation, params),
                        || staged.map(|f| f.draw(&simulation)).transpose(),
                    )
                },
            )
        },
    );
    landed?;
    let (report, sound) = report?;
    let mut analysis = spectra?;
    analysis.push(sound_file(params, &sound)?);
    let run = case_run(source, setup, case, &drawn, simulation, report, sound);
    // The small files and the figures' land at once (their syncs wait for the disk).
    let mut files = files_after_history(&run, analysis)?;
    files.extend(
        pictures?
            .into_iter()
            .flatten()
            .flat_map(plots::Drawn::into_files),
    );
    // The simulation's some 100 MB of histories are freed beside the writes, not after.
    let CaseRun {
        simulation,
        summary,
        ..
    } = run;
    let ((), written) = alongside(move || drop(simulation), || set.write_all(&files));
    written?;
    Ok(summary)
}

/// The work beside the stepping of `model` (of the case `input`, labelled `label`), fed by
/// `rx`: the rail table (on the first case) and the crossings, the linear phase's pencils,
/// and the rows of `history` if given.
fn beside_the_stepping(
    source: &Source,
    setup: &Setup,
    (input, label): (&CaseInput, &str),
    model: &CaseModel,
    mut history: Option<StreamedCsv>,
    rx: std::sync::mpsc::Receiver<Recorded>,
) -> Result<Beside> {
    let f = source.scenario.file.frequency_hz;
    // One thread for the rail table, the crossings and the pencils, so that the stepping
    // keeps the other core (none of them depends on the number of threads).
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let analysis = one.install(|| -> Result<CaseAnalysis> {
        let with_table = case_model(setup, input, label)?;
        Ok(analyse(
            &with_table,
            f.min,
            f.max,
            &source.scenario.analysis,
        )?)
    })?;
    let names: Vec<&str> = model
        .active()
        .iter()
        .map(|a| model.input().contacts[a.index].name.as_str())
        .collect();
    if let Some(h) = &mut history {
        h.write(&time_history_header(&names))?;
    }
    let [f_lo, f_hi] = setup.report_params.band_hz;
    let mut linear_tones = None;
    let mut text = Vec::new();
    for recorded in rx {
        match recorded {
            Recorded::InitialWindow(w) => {
                let modes = model.wheel_model().modes();
                linear_tones = Some(one.install(|| w.linear_tones(modes, f_lo, f_hi)));
            }
            Recorded::Samples(samples) => {
                if let Some(h) = &mut history {
                    text.clear();
                    push_time_history_rows(&mut text, &samples, names.len());
                    h.write(std::str::from_utf8(&text).context("time_history.csv")?)?;
                }
            }
        }
    }
    Ok(Beside {
        analysis,
        linear_tones: linear_tones
            .context("the initial window was not handed out by the simulation")?,
        history,
    })
}

/// The content of `summary.json` over the cases `rows` (label and report).
pub fn summary(
    source: &Source,
    setup: &Setup,
    rows: &[(CaseLabel, CaseReport)],
) -> SimulateSummary {
    SimulateSummary::new(
        source.provenance(SimulateSummary::SCHEMA),
        &setup.time_domain,
        rows,
    )
}

/// Writes `summary.json` and `cases.csv` over the cases `rows` into `set` (without
/// finishing it).
pub fn write_summary(
    set: &mut ResultSet,
    summary: &SimulateSummary,
    rows: &[(CaseLabel, CaseReport)],
) -> Result<()> {
    let summary = json_text("summary.json", summary)?;
    let cases = cases_csv(rows);
    check_csv("cases.csv", &cases)?;
    set.write_all(&[
        ("summary.json".to_owned(), summary.into_bytes()),
        ("cases.csv".to_owned(), cases.into_bytes()),
    ])
}

/// `cases.csv`: one row per case, its winning tone, level, crossings and linear tones.
pub fn cases_csv(rows: &[(CaseLabel, CaseReport)]) -> String {
    let mut s = String::from(
        "case,dominant_hz,axial_rms_m_s,radial_rms_m_s,limit_cycle,spl_db,spl_dba,predicted,grew,grew_hz,state,linear_hz,linear_growth_per_s\n",
    );
    for (c, r) in rows {
        let t = r.dominant_tone;
        let grew: Vec<String> = r
            .crossings
            .iter()
            .filter(|x| x.grew)
            .map(|x| format!("{:.1}", x.frequency_hz))
            .collect();
        let list = |f: fn(&squeal_time::LinearTone) -> f64| {
            let v: Vec<String> = r
                .linear_tones
                .iter()
                .map(|l| format!("{:.2}", f(l)))
                .collect();
            v.join(";")
        };
        let _ = writeln!(
            s,
            "{},{},{},{},{},{:.2},{:.2},{},{},{},{},{},{}",
            c.index().map_or("nominal".to_owned(), |c| c.to_string()),
            t.map_or(String::new(), |t| format!("{:.2}", t.frequency_hz)),
            t.map_or(String::new(), |t| format!("{:e}", t.axial_rms_m_s)),
            t.map_or(String::new(), |t| format!("{:e}", t.radial_rms_m_s)),
            t.map_or(String::new(), |t| t.limit_cycle.to_string()),
            r.sound.spl_db,
            r.sound.spl_dba,
            r.crossings.len(),
            grew.len(),
            grew.join(";"),
            t.map_or(String::new(), |t| t.state.to_string()),
            list(|l| l.frequency_hz),
            list(|l| l.growth_rate_per_s)
        );
    }
    s
}

/// `a` on a thread of its own while `b` runs on this one; both results, a panic of either
/// raised here. A plain thread, not a rayon task, so that `a` (a channel's receiver, a sync
/// to disk, a file's text) never holds one of the pool's workers that `b` uses.
pub fn alongside<A: Send, B>(a: impl FnOnce() -> A + Send, b: impl FnOnce() -> B) -> (A, B) {
    std::thread::scope(|s| {
        let a = s.spawn(a);
        let b = b();
        let a = a
            .join()
            .unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        (a, b)
    })
}
