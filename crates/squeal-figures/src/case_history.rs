//! The figures of one case integrated in time (`squeal simulate`): the contact forces and
//! the wheel velocity against time, and spectrograms of the wheel's vibration (the paper's
//! Fig. 2, where a squeal tone is a bright horizontal band and its harmonics lie at integer
//! multiples).
//!
//! The inputs are the simulation's samples in SI units; the time history shows forces in kN
//! (a wheel load is tens of kN) and velocities in m/s.

use super::axis::Axis;
use super::output::Format;
use super::series::Series;
use super::spectrogram::{Heatmap, heatmap};
use super::time_series::{Panel, TimeSeries, time_series};
use crate::error::Result;
use std::path::{Path, PathBuf};

/// One contact's signals, one value per sample of [`CaseHistory::time_s`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactHistory<'a> {
    /// Name of the contact (legend text), e.g. `"tread"`.
    pub name: &'a str,
    /// Normal contact force, N.
    pub normal_force_n: &'a [f64],
    /// Lateral (y) tangential contact force, N.
    pub lateral_force_n: &'a [f64],
    /// Lateral (y) wheel velocity at the contact, m/s.
    pub lateral_velocity_m_s: &'a [f64],
}

/// The signals of one simulated case.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CaseHistory<'a> {
    /// Which case, as it appears in the title, e.g. `"case-3"` or `"nominal"`.
    pub label: &'a str,
    /// Sample times, s, strictly increasing.
    pub time_s: &'a [f64],
    /// The contacts (at least one).
    pub contacts: &'a [ContactHistory<'a>],
}

/// Writes the time history of a case, `base.svg` / `base.png` (as `formats` ask): three
/// stacked panels, normal force (kN), lateral force (kN) and lateral wheel velocity (m/s),
/// one curve per contact. Returns the files written.
///
/// ```
/// use squeal_figures::{CaseHistory, ContactHistory, Format, case_time_history};
///
/// let dir = std::env::temp_dir().join(format!("squeal-figures-th-{}", std::process::id()));
/// std::fs::create_dir_all(&dir)?;
/// let t: Vec<f64> = (0..200).map(|i| 1e-4 * f64::from(i)).collect(); // s
/// let n: Vec<f64> = t.iter().map(|t| 60e3 + 1e3 * (9738.0 * t).sin()).collect(); // N
/// let fy: Vec<f64> = n.iter().map(|n| -0.3 * n).collect(); // N
/// let vy: Vec<f64> = t.iter().map(|t| 1e-3 * (9738.0 * t).cos()).collect(); // m/s
/// let contacts = [ContactHistory {
///     name: "tread",
///     normal_force_n: &n,
///     lateral_force_n: &fy,
///     lateral_velocity_m_s: &vy,
/// }];
/// let case = CaseHistory { label: "nominal", time_s: &t, contacts: &contacts };
/// let files = case_time_history(&dir.join("time-history"), &[Format::Svg], &case)?;
/// let svg = std::fs::read_to_string(&files[0])?;
/// assert!(svg.contains("Time history, nominal") && svg.contains("Normal force (kN)"));
/// # std::fs::remove_dir_all(&dir)?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn case_time_history(
    base: &Path,
    formats: &[Format],
    case: &CaseHistory,
) -> Result<Vec<PathBuf>> {
    let kilo = |v: &[f64]| -> Vec<f64> { v.iter().map(|f| f / 1e3).collect() };
    let normal: Vec<Vec<f64>> = case
        .contacts
        .iter()
        .map(|c| kilo(c.normal_force_n))
        .collect();
    let lateral: Vec<Vec<f64>> = case
        .contacts
        .iter()
        .map(|c| kilo(c.lateral_force_n))
        .collect();
    let tag = |q: &str| -> Vec<String> {
        case.contacts
            .iter()
            .map(|c| format!("{q} {}", c.name))
            .collect()
    };
    let (ln, ll, lv) = (tag("N"), tag("Fy"), tag("vy"));
    let t = case.time_s;
    let sn = labelled(normal.iter().map(Vec::as_slice), &ln, t);
    let sl = labelled(lateral.iter().map(Vec::as_slice), &ll, t);
    let sv = labelled(case.contacts.iter().map(|c| c.lateral_velocity_m_s), &lv, t);
    let panels = [
        Panel {
            y: Axis::linear("Normal force (kN)"),
            series: &sn,
        },
        Panel {
            y: Axis::linear("Lateral force (kN)"),
            series: &sl,
        },
        Panel {
            y: Axis::linear("Lateral wheel velocity (m/s)"),
            series: &sv,
        },
    ];
    let title = format!("Time history, {}", case.label);
    time_series(
        base,
        formats,
        &TimeSeries {
            title: &title,
            panels: &panels,
            ..Default::default()
        },
    )
}

/// One solid curve per contact against time `t`.
fn labelled<'a>(
    data: impl Iterator<Item = &'a [f64]>,
    labels: &'a [String],
    t: &'a [f64],
) -> Vec<Series<'a>> {
    data.zip(labels)
        .map(|(y, label)| Series {
            label,
            x: t,
            y,
            ..Default::default()
        })
        .collect()
}

/// A spectrogram of one component of the wheel's vibration velocity at its nominal contact
/// point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelSpectrogram<'a> {
    /// Which case, as it appears in the title, e.g. `"case-3"` or `"nominal"`.
    pub label: &'a str,
    /// Which component, e.g. `"axial"` or `"radial"`.
    pub component: &'a str,
    /// Centres of the time frames, s, strictly increasing (at least 2).
    pub time_s: &'a [f64],
    /// Centres of the frequency bins, Hz, strictly increasing (at least 2).
    pub frequency_hz: &'a [f64],
    /// Velocity levels, dB re 1e-9 m/s, time-major (`time_s.len() x frequency_hz.len()`).
    pub level_db: &'a [f64],
}

/// Writes the spectrogram `base.svg` / `base.png` (as `formats` ask), the colour range 60 dB
/// below the highest level. Returns the files written.
///
/// ```
/// use squeal_figures::{Format, WheelSpectrogram, wheel_spectrogram};
///
/// let dir = std::env::temp_dir().join(format!("squeal-figures-sg-{}", std::process::id()));
/// std::fs::create_dir_all(&dir)?;
/// let t = [0.0, 0.01, 0.02]; // s
/// let f = [1000.0, 1550.0, 3100.0]; // Hz
/// // A 1550 Hz tone with its second harmonic, growing in time.
/// let level = [40.0, 60.0, 30.0, 50.0, 80.0, 45.0, 55.0, 100.0, 60.0]; // dB re 1e-9 m/s
/// let fig = WheelSpectrogram {
///     label: "case-0",
///     component: "axial",
///     time_s: &t,
///     frequency_hz: &f,
///     level_db: &level,
/// };
/// let files = wheel_spectrogram(&dir.join("spectrogram-axial"), &[Format::Svg], &fig)?;
/// assert_eq!(files, [dir.join("spectrogram-axial.svg")]);
/// # std::fs::remove_dir_all(&dir)?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn wheel_spectrogram(
    base: &Path,
    formats: &[Format],
    fig: &WheelSpectrogram,
) -> Result<Vec<PathBuf>> {
    let title = format!(
        "Wheel vibration at the nominal contact point, {}, {}",
        fig.component, fig.label
    );
    heatmap(
        base,
        formats,
        &Heatmap {
            title: &title,
            time_s: fig.time_s,
            frequency_hz: fig.frequency_hz,
            level_db: fig.level_db,
            level_label: "Velocity level (dB re 1e-9 m/s)",
            ..Default::default()
        },
    )
}

#[cfg(test)]
mod tests {
    use super::super::output::Canvas;
    use super::super::test_support::{assert_texts, check_outputs, out_dir, svg_texts};
    use super::*;

    #[test]
    fn time_history_has_a_panel_per_quantity_and_a_curve_per_contact() {
        let dir = out_dir("case-history");
        let t: Vec<f64> = (0..50).map(|i| 1e-3 * f64::from(i)).collect();
        let n = vec![50e3; 50];
        let fy = vec![-20e3; 50];
        let vy: Vec<f64> = t.iter().map(|t| (1e3 * t).sin()).collect();
        let contacts = [
            ContactHistory {
                name: "tread",
                normal_force_n: &n,
                lateral_force_n: &fy,
                lateral_velocity_m_s: &vy,
            },
            ContactHistory {
                name: "flange",
                normal_force_n: &n,
                lateral_force_n: &fy,
                lateral_velocity_m_s: &vy,
            },
        ];
        let case = CaseHistory {
            label: "case-7",
            time_s: &t,
            contacts: &contacts,
        };
        let svg = check_outputs(&dir, Canvas::default(), |b, f| {
            case_time_history(b, f, &case)
        });
        // 50 kN drawn in kN: a tick label of the normal-force panel reads 50, none 50000.
        assert_texts(
            &svg,
            &[
                "Time history, case-7",
                "Normal force (kN)",
                "Lateral force (kN)",
                "Lateral wheel velocity (m/s)",
                "N tread",
                "Fy flange",
                "vy tread",
                "50",
            ],
        );
        assert!(!svg_texts(&svg).iter().any(|t| t == "50000"));
    }

    #[test]
    fn a_short_signal_is_refused_with_its_contact_named() {
        let dir = out_dir("case-history-bad");
        let t = [0.0, 1e-3, 2e-3];
        let short = [1.0, 2.0];
        let contacts = [ContactHistory {
            name: "tread",
            normal_force_n: &t,
            lateral_force_n: &t,
            lateral_velocity_m_s: &short,
        }];
        let case = CaseHistory {
            label: "nominal",
            time_s: &t,
            contacts: &contacts,
        };
        let e = case_time_history(&dir.join("fig"), &[Format::Svg], &case)
            .unwrap_err()
            .to_string();
        assert!(e.contains("'vy tread'") && e.contains("has 2"), "{e}");
        assert!(!dir.join("fig.svg").exists());
    }
}
