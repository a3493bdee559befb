//! How often each frequency band and each wheel mode squeals over the cases of a study.
//!
//! Occurrence is the fraction of cases with at least one possible squeal frequency in the
//! band (or attributed to the mode): the paper's measure ("involved in squeal in less than
//! 10 % of the 450 cases"). Bands are the one-third-octave bands of IEC 61260-1 (base-10
//! mid-band frequencies 10^(k/10) Hz, edges at 10^(±1/20) of the mid-band).

use crate::study::CaseRecord;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Occurrence in one one-third-octave band.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct BandOccurrence {
    /// Exact mid-band frequency, Hz.
    pub centre_hz: f64,
    /// Lower and upper band edges, Hz.
    pub band_hz: [f64; 2],
    /// Cases with a possible squeal frequency in the band.
    pub cases: usize,
    /// `cases` over the number of cases analysed, dimensionless.
    pub fraction: f64,
}

/// Occurrence attributed to one wheel mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeOccurrence {
    /// Index of the mode in the wheel model.
    pub mode_index: usize,
    /// Its natural frequency, Hz.
    pub mode_hz: f64,
    /// Cases in which the mode dominates at least one crossing.
    pub cases: usize,
    /// `cases` over the number of cases analysed, dimensionless.
    pub fraction: f64,
    /// Mean frequency of its crossings, Hz (shows the shift above the natural frequency).
    pub mean_squeal_hz: f64,
    /// Lowest, median and highest frequency of its crossings, Hz.
    pub squeal_hz_range: [f64; 3],
    /// Lowest, median and highest growth rate of the closed-loop poles of its crossings,
    /// 1/s (`None` when none of its crossings has a pole).
    pub growth_rate_per_s_range: Option<[f64; 3]>,
}

/// Lowest, median (the upper one of an even count) and highest of a non-empty list.
fn spread(v: &mut [f64]) -> [f64; 3] {
    v.sort_by(f64::total_cmp);
    [v[0], v[v.len() / 2], v[v.len() - 1]]
}

/// Occurrence of squeal near a given tone (e.g. a measured one).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ToneOccurrence {
    /// The tone, Hz.
    pub tone_hz: f64,
    /// Cases with a possible squeal frequency within the relative tolerance of the tone.
    pub cases: usize,
    /// `cases` over the number of cases analysed, dimensionless.
    pub fraction: f64,
}

/// Occurrence near each tone: cases with a possible squeal frequency within
/// `relative_tolerance × tone` of it.
pub fn tone_occurrence(
    records: &[CaseRecord],
    tones_hz: &[f64],
    relative_tolerance: f64,
) -> Vec<ToneOccurrence> {
    let n = analysed(records) as f64;
    tones_hz
        .iter()
        .map(|&t| {
            let cases = records
                .iter()
                .filter(|r| {
                    r.outcome.as_ref().is_ok_and(|a| {
                        a.unstable
                            .iter()
                            .any(|u| (u.frequency_hz - t).abs() <= relative_tolerance * t)
                    })
                })
                .count();
            ToneOccurrence {
                tone_hz: t,
                cases,
                fraction: cases as f64 / n,
            }
        })
        .collect()
}

fn analysed(records: &[CaseRecord]) -> usize {
    records.iter().filter(|r| r.outcome.is_ok()).count().max(1)
}

/// Cases with a possible squeal frequency in each band `[lo, hi)`, and that over the cases
/// analysed.
pub fn bin_occurrence(records: &[CaseRecord], bands_hz: &[[f64; 2]]) -> Vec<(usize, f64)> {
    let n = analysed(records) as f64;
    bands_hz
        .iter()
        .map(|band| {
            let cases = records
                .iter()
                .filter(|r| match &r.outcome {
                    Ok(a) => a
                        .unstable
                        .iter()
                        .any(|u| u.frequency_hz >= band[0] && u.frequency_hz < band[1]),
                    Err(_) => false,
                })
                .count();
            (cases, cases as f64 / n)
        })
        .collect()
}

/// One-third-octave occurrence over [f_min, f_max] Hz (bands touching the range).
pub fn band_occurrence(
    records: &[CaseRecord],
    f_min_hz: f64,
    f_max_hz: f64,
) -> Vec<BandOccurrence> {
    let k_lo = (10.0 * f_min_hz.log10() - 0.5).floor() as i32;
    let k_hi = (10.0 * f_max_hz.log10() + 0.5).ceil() as i32;
    let bands: Vec<(f64, [f64; 2])> = (k_lo..=k_hi)
        .map(|k| {
            let centre = 10f64.powf(f64::from(k) / 10.0);
            (
                centre,
                [centre * 10f64.powf(-0.05), centre * 10f64.powf(0.05)],
            )
        })
        .filter(|(_, b)| b[1] >= f_min_hz && b[0] <= f_max_hz)
        .collect();
    let edges: Vec<[f64; 2]> = bands.iter().map(|b| b.1).collect();
    bands
        .iter()
        .zip(bin_occurrence(records, &edges))
        .map(
            |(&(centre_hz, band_hz), (cases, fraction))| BandOccurrence {
                centre_hz,
                band_hz,
                cases,
                fraction,
            },
        )
        .collect()
}

/// The group of each mode: the lowest index with the same natural frequency (within 1e-6
/// relative), so that the two members of a degenerate pair count as one mode.
pub(crate) fn degenerate_groups(mode_hz: &[f64]) -> Vec<usize> {
    (0..mode_hz.len())
        .map(|i| {
            (0..=i)
                .find(|&j| (mode_hz[j] - mode_hz[i]).abs() <= 1e-6 * mode_hz[i])
                .unwrap_or(i)
        })
        .collect()
}

/// Occurrence per dominant wheel mode, for modes that squeal in at least one case; by mode
/// frequency. `mode_hz[i]` is the natural frequency of mode i. The two members of a
/// degenerate pair (equal frequencies within 1e-6 relative) count as one mode, reported
/// under the lower index.
pub fn mode_occurrence(records: &[CaseRecord], mode_hz: &[f64]) -> Vec<ModeOccurrence> {
    let n = analysed(records) as f64;
    let group = degenerate_groups(mode_hz);
    let mut cases = vec![0usize; mode_hz.len()];
    let mut freqs: Vec<Vec<f64>> = vec![Vec::new(); mode_hz.len()];
    let mut growth: Vec<Vec<f64>> = vec![Vec::new(); mode_hz.len()];
    for r in records {
        let Ok(a) = &r.outcome else { continue };
        let mut seen = vec![false; mode_hz.len()];
        for u in &a.unstable {
            if let Some(m) = u.mode {
                let g = group[m.index];
                seen[g] = true;
                freqs[g].push(u.frequency_hz);
                growth[g].extend(u.pole.map(|p| p.growth_rate_per_s));
            }
        }
        for (c, s) in cases.iter_mut().zip(seen) {
            *c += usize::from(s);
        }
    }
    let mut out: Vec<ModeOccurrence> = (0..mode_hz.len())
        .filter(|&i| cases[i] > 0)
        .map(|i| {
            // Sorted before the mean: the sum in rising order, as always.
            let squeal_hz_range = spread(&mut freqs[i]);
            let f = &freqs[i];
            let g = &mut growth[i];
            ModeOccurrence {
                mode_index: i,
                mode_hz: mode_hz[i],
                cases: cases[i],
                fraction: cases[i] as f64 / n,
                mean_squeal_hz: f.iter().sum::<f64>() / f.len() as f64,
                squeal_hz_range,
                growth_rate_per_s_range: (!g.is_empty()).then(|| spread(g)),
            }
        })
        .collect();
    out.sort_by(|a, b| {
        a.mode_hz
            .total_cmp(&b.mode_hz)
            .then(a.mode_index.cmp(&b.mode_index))
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::{CaseAnalysis, ModeParticipation, UnstableFrequency};

    fn record(index: usize, freqs: &[(f64, usize)]) -> CaseRecord {
        let unstable = freqs
            .iter()
            .map(|&(f, m)| UnstableFrequency {
                frequency_hz: f,
                re_lambda: 1.5,
                sense: 1,
                mode: Some(ModeParticipation {
                    index: m,
                    frequency_hz: 1000.0,
                    share: 1.0,
                }),
                pole: None,
            })
            .collect();
        CaseRecord {
            index,
            drawn: vec![],
            dropped: vec![],
            outcome: Ok(CaseAnalysis {
                unstable,
                ..Default::default()
            }),
        }
    }

    #[test]
    fn bands_count_cases_not_crossings() {
        let r = vec![
            record(0, &[(1000.0, 0), (1010.0, 0)]),
            record(1, &[(1000.0, 1)]),
            record(2, &[]),
        ];
        let bands = band_occurrence(&r, 900.0, 1100.0);
        let b = bands
            .iter()
            .find(|b| (b.centre_hz - 1000.0).abs() < 1e-9)
            .unwrap();
        assert_eq!(b.cases, 2);
        assert!((b.fraction - 2.0 / 3.0).abs() < 1e-15);
        // Contiguous bands: each upper edge is the next lower edge.
        for w in bands.windows(2) {
            assert!((w[0].band_hz[1] - w[1].band_hz[0]).abs() < 1e-9);
        }
        let modes = mode_occurrence(&r, &[1000.0, 1100.0]);
        assert_eq!(modes.len(), 2);
        assert_eq!((modes[0].cases, modes[1].cases), (1, 1));
        assert!((modes[0].mean_squeal_hz - 1005.0).abs() < 1e-12);
        // Exact: the range is made of the input frequencies themselves.
        assert!(
            modes[0]
                .squeal_hz_range
                .iter()
                .zip([1000.0, 1010.0, 1010.0])
                .all(|(a, b)| (a - b).abs() == 0.0)
        );
        let tones = tone_occurrence(&r, &[1005.0, 2000.0], 0.01);
        assert_eq!((tones[0].cases, tones[1].cases), (2, 0));
        // A degenerate pair counts once, under its first member.
        let pair = mode_occurrence(&r, &[1000.0, 1000.0]);
        assert_eq!(pair.len(), 1);
        assert_eq!((pair[0].mode_index, pair[0].cases), (0, 2));
    }
}
