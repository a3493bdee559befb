//! The eigenvalue loci of one case's open loop: what `squeal loci` writes to `loci.csv` and
//! `loci.json`, shared with the Python package's `loci`.

use crate::flags;
use anyhow::Result;
use num_complex::Complex64 as C;
use squeal_loop::scenario::{Range, Scenario};
use squeal_loop::{CaseAnalysis, Study, analyse, loci};

/// Most grid frequencies: 200 000 samples of six eigenvalues are ~20 MB in memory and
/// ~10 MB of CSV, the eigenvalues at 1 µs each a fraction of a second.
pub const MAX_POINTS: usize = 200_000;

/// The loci of one case.
pub struct Loci {
    /// The case of the Monte Carlo (None: the nominal case).
    pub case: Option<usize>,
    /// The band, Hz.
    pub frequency_hz: [f64; 2],
    /// Each grid frequency (Hz) with the eigenvalues of the open loop there, tracked into
    /// continuous loci (frequencies where the open loop cannot be formed are left out).
    pub samples: Vec<(f64, Vec<C>)>,
    /// The case's analysis over the band: its crossings of the real axis beyond +1.
    pub analysis: CaseAnalysis,
}

/// The loci of case `case` (None: the nominal case) of `scenario` on a logarithmic grid of
/// `points` frequencies from `min_hz` to `max_hz` (default: the scenario's band, which they
/// must stay within). The flags are checked under their command-line names.
pub fn compute(
    scenario: &Scenario,
    case: Option<i64>,
    min_hz: Option<f64>,
    max_hz: Option<f64>,
    points: i64,
) -> Result<Loci> {
    let s = scenario;
    let (lo, hi) = (
        min_hz.unwrap_or(s.file.frequency_hz.min),
        max_hz.unwrap_or(s.file.frequency_hz.max),
    );
    let f = s.file.frequency_hz;
    Range::between(
        f.min,
        true,
        f.max,
        false,
        "Hz (the scenario's frequency_hz)",
    )
    .check("--min-hz", lo)?;
    Range::between(
        lo,
        false,
        f.max,
        true,
        "Hz (above --min-hz, within the scenario's frequency_hz)",
    )
    .check("--max-hz", hi)?;
    let points = flags::whole(
        "--points",
        points,
        &Range::between(2.0, true, MAX_POINTS as f64, true, "(whole number)"),
    )?;
    let case = flags::whole_opt("--case", case, &flags::CASE_INDEX)?;
    let study = Study::new(s)?;
    let (input, _) = match case {
        Some(i) => s.case(i)?,
        None => s.nominal()?,
    };
    let model = study.model(&input)?;
    let grid: Vec<f64> = (0..points)
        .map(|i| lo * (hi / lo).powf(i as f64 / (points - 1) as f64))
        .collect();
    let g = |w: f64| {
        model
            .open_loop(w)
            .ok()
            .flatten()
            .map(|m| (m.g, 3 * m.contacts))
    };
    let samples = loci(g, &grid);
    let analysis = analyse(&model, lo, hi, &s.analysis)?;
    Ok(Loci {
        case,
        frequency_hz: [lo, hi],
        samples,
        analysis,
    })
}
