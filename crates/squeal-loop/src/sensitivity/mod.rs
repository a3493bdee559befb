//! Variance-based global sensitivity of the squeal prediction to its drawn inputs: Sobol
//! first-order and total indices (Sobol 1993, "Sensitivity estimates for nonlinear
//! mathematical models", Math. Model. Comput. Exp. 1) on a Saltelli design ([`saltelli`])
//! with Jansen's estimators and bootstrap intervals ([`jansen`]), following Saltelli et al.
//! 2010, "Variance based sensitivity analysis of model output. Design and estimator for the
//! total sensitivity index", Comput. Phys. Commun. 181.
//!
//! The first-order index S_i is the share of the output's variance that input i explains
//! alone; the total index S_Ti the share that involves input i at all (alone or with
//! others): `1 - S_Ti` is what is left if input i were fixed. Inputs are taken as
//! independent, each with its scenario distribution; the indices hold for those
//! distributions only.
//!
//! Outputs, per wheel mode (degenerate pairs as one mode) that squeals in at least one run:
//! - `squeals`: 1 if the mode is the dominant mode of a possible squeal frequency of the
//!   run, else 0 (defined in every run that could be analysed);
//! - `squeal_hz`: the frequency of the mode's crossing with the largest Re λ (the strongest
//!   instability), undefined in a run in which the mode does not squeal;
//! - `growth_rate_per_s`: the largest growth rate of the closed-loop poles of the mode's
//!   crossings (rigid track only), undefined without one.
//!
//! An undefined output (and every output of a run that failed) leaves its rows out of the
//! estimate ([`jansen`]): `squeal_hz` and `growth_rate_per_s` indices describe the output
//! given that the mode squeals, and `rows` says how many of the N rows they rest on.

pub mod jansen;
pub mod saltelli;

use crate::analysis::CaseAnalysis;
use crate::occurrence::degenerate_groups;
use crate::provenance::Provenance;
use crate::study::CaseRecord;
use jansen::{Interval, bootstrap, jansen};
use saltelli::SaltelliDesign;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use wheel_modal::{Family, WheelModel};

/// An output of a run, per wheel mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// 1 if the mode squeals, else 0.
    Squeals,
    /// The squeal frequency, Hz.
    SquealHz,
    /// The growth rate of the squeal, 1/s.
    GrowthRatePerS,
}

impl Quantity {
    /// The name in files and tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::Squeals => "squeals",
            Self::SquealHz => "squeal_hz",
            Self::GrowthRatePerS => "growth_rate_per_s",
        }
    }

    /// The quantity of one mode group in one analysed run.
    fn of(self, a: &CaseAnalysis, group_of: &[usize], group: usize) -> Option<f64> {
        let mine = a
            .unstable
            .iter()
            .filter(|u| u.mode.is_some_and(|m| group_of[m.index] == group));
        match self {
            Self::Squeals => Some(f64::from(u8::from(mine.count() > 0))),
            Self::SquealHz => mine
                .max_by(|x, y| x.re_lambda.total_cmp(&y.re_lambda))
                .map(|u| u.frequency_hz),
            Self::GrowthRatePerS => mine
                .filter_map(|u| u.pole.map(|p| p.growth_rate_per_s))
                .max_by(f64::total_cmp),
        }
    }
}

/// The indices of one output of one mode to one input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct IndexEntry {
    /// Index of the mode in the wheel model (the lower of a degenerate pair).
    pub mode_index: usize,
    /// Its natural frequency, Hz.
    pub mode_hz: f64,
    /// Its family.
    pub family: Family,
    /// Its number of nodal diameters.
    pub nodal_diameters: u32,
    /// The output.
    pub output: Quantity,
    /// The input: JSON path of the distribution leaf.
    pub input: String,
    /// First-order index S_i.
    pub first_order: f64,
    /// 95 % bootstrap interval of S_i (null if too few resamples had an estimate).
    pub first_order_ci: Option<Interval>,
    /// Total index S_Ti.
    pub total: f64,
    /// 95 % bootstrap interval of S_Ti.
    pub total_ci: Option<Interval>,
    /// Variance of the output over the rows used.
    pub variance: f64,
    /// Rows of the design the estimate rests on (N unless the output was undefined in some).
    pub rows: usize,
}

/// `sensitivity.json` of `squeal sensitivity`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct SensitivityReport {
    /// Format, scenario, program version and seed.
    #[serde(flatten)]
    pub provenance: Provenance,
    /// The inputs: JSON paths of the scenario's distribution leaves, in draw order.
    pub inputs: Vec<String>,
    /// Samples N (rows of A and of B).
    pub samples: usize,
    /// Model runs, N (k + 2).
    pub runs: usize,
    /// Runs that could not be analysed (their rows are left out).
    pub runs_failed: usize,
    /// Bootstrap resamples of the intervals.
    pub bootstrap_resamples: usize,
    /// Indices per mode, output and input: by mode frequency, output, then input order.
    pub indices: Vec<IndexEntry>,
    /// Wall-clock time of the runs, s.
    pub elapsed_s: f64,
}

impl SensitivityReport {
    /// Format tag.
    pub const SCHEMA: &'static str = "squeal-sensitivity/1";
}

/// The indices of every output of every mode that squeals in some run, to every input, from
/// the records of the design's runs (in run order). Bootstrap resamples are seeded from
/// `seed`.
pub fn sobol_indices(
    design: &SaltelliDesign,
    records: &[CaseRecord],
    inputs: &[String],
    wheel: &WheelModel,
    resamples: usize,
    seed: u64,
) -> Vec<IndexEntry> {
    let modes = wheel.modes();
    let mode_hz: Vec<f64> = modes.iter().map(|m| m.frequency_hz).collect();
    let group_of = degenerate_groups(&mode_hz);
    let mut groups: Vec<usize> = records
        .iter()
        .filter_map(|r| r.outcome.as_ref().ok())
        .flat_map(|a| {
            a.unstable
                .iter()
                .filter_map(|u| u.mode.map(|m| group_of[m.index]))
        })
        .collect();
    groups.sort_by(|a, b| mode_hz[*a].total_cmp(&mode_hz[*b]).then(a.cmp(b)));
    groups.dedup();
    let mut out = Vec::new();
    for &g in &groups {
        for q in [
            Quantity::Squeals,
            Quantity::SquealHz,
            Quantity::GrowthRatePerS,
        ] {
            let values: Vec<Option<f64>> = records
                .iter()
                .map(|r| r.outcome.as_ref().ok().and_then(|a| q.of(a, &group_of, g)))
                .collect();
            let (fa, fb, fab) = design.split(&values);
            let all: Vec<usize> = (0..design.samples()).collect();
            for (i, input) in inputs.iter().enumerate() {
                let Some(e) = jansen(fa, fb, fab[i], &all) else {
                    continue;
                };
                let ci = bootstrap(fa, fb, fab[i], resamples, seed);
                out.push(IndexEntry {
                    mode_index: g,
                    mode_hz: mode_hz[g],
                    family: modes[g].family,
                    nodal_diameters: modes[g].nodal_diameters,
                    output: q,
                    input: input.clone(),
                    first_order: e.first_order,
                    first_order_ci: ci.map(|c| c.0),
                    total: e.total,
                    total_ci: ci.map(|c| c.1),
                    variance: e.variance,
                    rows: e.rows,
                });
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::jansen::{bootstrap, jansen};
    use super::saltelli::SaltelliDesign;
    use std::f64::consts::PI;

    /// Jansen's estimates of every input of `f` on a Saltelli design with `n` rows, inputs
    /// uniform on `[lo, hi]`: (first order, total, their bootstrap intervals) per input.
    fn estimate(
        k: usize,
        n: usize,
        lo: f64,
        hi: f64,
        f: impl Fn(&[f64]) -> f64,
    ) -> Vec<(f64, f64, [f64; 2], [f64; 2])> {
        let d = SaltelliDesign::new(k, n, 5).unwrap();
        let values: Vec<Option<f64>> = (0..d.runs())
            .map(|r| {
                let x: Vec<f64> = d.point(r).iter().map(|u| lo + (hi - lo) * u).collect();
                Some(f(&x))
            })
            .collect();
        let (fa, fb, fab) = d.split(&values);
        let all: Vec<usize> = (0..n).collect();
        (0..k)
            .map(|i| {
                let e = jansen(fa, fb, fab[i], &all).unwrap();
                let (c1, ct) = bootstrap(fa, fb, fab[i], 200, 9).unwrap();
                (e.first_order, e.total, c1, ct)
            })
            .collect()
    }

    /// Checks estimates against exact indices: within 0.02 (at N = 2^14 the Jansen
    /// estimators' standard errors here are about 0.005-0.01: the bootstrap intervals'
    /// half widths, asserted below 0.025), and the exact value inside a slightly widened
    /// (x 1.5) bootstrap interval.
    fn check(est: &[(f64, f64, [f64; 2], [f64; 2])], exact: &[(f64, f64)], what: &str) {
        for (i, (e, x)) in est.iter().zip(exact).enumerate() {
            for (name, v, ci, want) in [("S", e.0, e.2, x.0), ("ST", e.1, e.3, x.1)] {
                assert!((v - want).abs() < 0.02, "{what} {name}{i}: {v} vs {want}");
                let half = 0.5 * (ci[1] - ci[0]);
                assert!(half < 0.025, "{what} {name}{i}: interval {ci:?}");
                let mid = 0.5 * (ci[0] + ci[1]);
                assert!(
                    (want - mid).abs() <= 1.5 * half + 1e-12,
                    "{what} {name}{i}: {want} outside {ci:?}"
                );
            }
        }
    }

    #[test]
    fn jansen_estimates_the_ishigami_functions_analytic_indices() {
        // Ishigami & Homma 1990: Y = sin x1 + a sin² x2 + b x3⁴ sin x1, x_i ~ U(-π, π).
        // Analytic variances (Sobol & Levitan 1999; Saltelli et al. 2010, Sect. 5):
        // V1 = (1 + b π⁴/5)² / 2, V2 = a²/8, V3 = 0, V13 = b² π⁸ (1/18 - 1/50), V = V1 + V2 + V13.
        let (a, b) = (7.0, 0.1);
        let v1 = 0.5 * (1.0 + b * PI.powi(4) / 5.0).powi(2);
        let v2 = a * a / 8.0;
        let v13 = b * b * PI.powi(8) * (1.0 / 18.0 - 1.0 / 50.0);
        let v = v1 + v2 + v13;
        let exact = [((v1 / v), (v1 + v13) / v), (v2 / v, v2 / v), (0.0, v13 / v)];
        let est = estimate(3, 1 << 14, -PI, PI, |x| {
            x[0].sin() + a * x[1].sin().powi(2) + b * x[2].powi(4) * x[0].sin()
        });
        check(&est, &exact, "Ishigami");
    }

    #[test]
    fn jansen_estimates_a_linear_models_analytic_indices() {
        // Y = Σ c_i x_i with independent x_i ~ U(0, 1): V_i = c_i² / 12, no interactions, so
        // S_i = S_Ti = c_i² / Σ c_j²; an input with c = 0 has both zero.
        let c = [1.0, 2.0, 3.0, 0.0];
        let sum: f64 = c.iter().map(|v| v * v).sum();
        let exact: Vec<(f64, f64)> = c.iter().map(|v| (v * v / sum, v * v / sum)).collect();
        let est = estimate(4, 1 << 14, 0.0, 1.0, |x| {
            x.iter().zip(&c).map(|(x, c)| x * c).sum()
        });
        check(&est, &exact, "linear");
    }

    #[test]
    // With one input Jansen's first-order estimate is 1 exactly (see below).
    #[allow(clippy::float_cmp)]
    fn each_modes_outputs_are_read_from_the_runs() {
        use super::{Quantity, sobol_indices};
        use crate::analysis::{CaseAnalysis, ModeParticipation, UnstableFrequency};
        use crate::closed_loop::ClosedLoopPole;
        use crate::study::CaseRecord;
        use wheel_modal::{Family, Member, Mode, WheelModel};
        // A degenerate pair (modes 0 and 1) and a mode that never squeals (2). One input x:
        // the pair squeals (through mode 1) when x < 0.5, with two crossings, the stronger
        // at 1000 + 100 x Hz growing at 10 x 1/s. With one input f(A_B^0) = f(B), so Jansen's
        // first-order estimate is exactly 1.
        let mode = |f: f64, member| Mode {
            frequency_hz: f,
            damping_ratio: 1e-3,
            family: Family::Axial,
            nodal_diameters: 2,
            member,
            shape: [0.0, 0.1, 0.0, 0.0, 0.0, 0.0],
        };
        let wheel = WheelModel::new(
            "w",
            "test",
            vec![
                mode(1000.0, Some(Member::Cos)),
                mode(1000.0, Some(Member::Sin)),
                mode(2000.0, None),
            ],
        )
        .unwrap();
        let d = SaltelliDesign::new(1, 64, 3).unwrap();
        let crossing = |f: f64, re: f64, g: f64| UnstableFrequency {
            frequency_hz: f,
            re_lambda: re,
            sense: 1,
            mode: Some(ModeParticipation {
                index: 1,
                frequency_hz: 1000.0,
                share: 0.9,
            }),
            pole: Some(ClosedLoopPole {
                frequency_hz: f,
                growth_rate_per_s: g,
            }),
        };
        let records: Vec<CaseRecord> = (0..d.runs())
            .map(|r| {
                let x = d.point(r)[0];
                let unstable = if x < 0.5 {
                    vec![
                        crossing(990.0, 1.1, 1.0),
                        crossing(1000.0 + 100.0 * x, 1.5, 10.0 * x),
                    ]
                } else {
                    Vec::new()
                };
                CaseRecord {
                    index: r,
                    drawn: Vec::new(),
                    dropped: Vec::new(),
                    outcome: Ok(CaseAnalysis {
                        unstable,
                        evaluations: 0,
                        truncated: false,
                        closed_loop: None,
                    }),
                }
            })
            .collect();
        let e = sobol_indices(&d, &records, &["x".to_owned()], &wheel, 20, 1);
        let outputs: Vec<Quantity> = e.iter().map(|e| e.output).collect();
        assert_eq!(
            outputs,
            [
                Quantity::Squeals,
                Quantity::SquealHz,
                Quantity::GrowthRatePerS
            ]
        );
        assert!(e.iter().all(|e| e.mode_index == 0 && e.first_order == 1.0));
        assert_eq!(e[0].rows, 64);
        // squeal_hz and the growth rate exist only in rows where the three runs squeal: in
        // A and B both (A_B^0 = B), about a quarter of the rows.
        let both = (0..64).filter(|&j| d.point(j)[0] < 0.5 && d.point(64 + j)[0] < 0.5);
        assert_eq!(e[1].rows, both.count());
        // squeal_hz is the stronger crossing's 1000 + 100 x, x in [0, 0.5): a spread of 50 Hz
        // (variance 50²/12 = 208 for uniform x, at most 50²/4), not the weaker's constant.
        assert!(
            e[1].variance > 50.0 && e[1].variance <= 625.0,
            "{}",
            e[1].variance
        );
    }

    #[test]
    fn undefined_outputs_leave_their_rows_out() {
        // The linear model of one input, undefined in every other row: the estimate rests on
        // the rows where f(A), f(B) and f(A_B^0) are all defined.
        let d = SaltelliDesign::new(1, 400, 3).unwrap();
        let values: Vec<Option<f64>> = (0..d.runs())
            .map(|r| (r % 400 % 2 == 0).then(|| d.point(r)[0]))
            .collect();
        let (fa, fb, fab) = d.split(&values);
        let all: Vec<usize> = (0..400).collect();
        let e = jansen(fa, fb, fab[0], &all).unwrap();
        assert_eq!(e.rows, 200);
        assert!(
            (e.first_order - 1.0).abs() < 0.05 && (e.total - 1.0).abs() < 0.05,
            "{e:?}"
        );
        // A constant output has no indices.
        let flat = vec![Some(1.0); d.runs()];
        let (fa, fb, fab) = d.split(&flat);
        assert!(jansen(fa, fb, fab[0], &all).is_none());
    }
}
