//! The figures each command writes: results turned into the plain data `squeal_figures`
//! draws, written into the command's result set with its provenance inside each file.

use crate::figure_provenance;
use crate::result_set::ResultSet;
use anyhow::{Context, Result};
use num_complex::Complex64 as C;
use squeal_figures::{
    self as figures, CaseHistory, ContactHistory, Crossing, Format, Line, Marker, Quad, Series,
    SquealDot, WheelSpectrogram,
};
use squeal_loop::{CaseModel, CaseRecord, ContactMatrix, UnstableFrequency, bin_occurrence};
use squeal_time::{Simulation, SpectrogramParams};
use std::path::{Path, PathBuf};

/// SVG for reading, PNG for reports.
pub const FORMATS: [Format; 2] = [Format::Svg, Format::Png];

/// Draws one figure into `set` as `rel.svg` and `rel.png`. `squeal_figures` writes to a
/// staging name in the same folder (journalled, so a killed run leaves nothing the next run
/// does not remove); the bytes are read back, given the set's provenance (SVG metadata, PNG
/// text chunk) and written through the set. Returns the names written.
fn figure(
    set: &mut ResultSet,
    rel: &str,
    draw: impl FnOnce(&Path) -> figures::Result<Vec<PathBuf>>,
) -> Result<Vec<String>> {
    let drawn = Staged::new(set, rel)?.draw(draw)?;
    write_drawn(set, drawn)
}

/// A figure's staging name in a result set, journalled, and the provenance its files get:
/// what drawing it needs of the set, so that it can be drawn on another thread while the
/// set is busy ([`figure`] is the three steps in a row).
pub struct Staged {
    rel: String,
    base: PathBuf,
    provenance: String,
}

/// A figure drawn and marked with its provenance: its files (name in the set, bytes), for
/// [`write_drawn`].
pub struct Drawn(Vec<(String, Vec<u8>)>);

impl Drawn {
    /// Its files (name in the set, bytes), in the order [`write_drawn`] writes them: for
    /// [`ResultSet::write_all`] with other files.
    pub fn into_files(self) -> Vec<(String, Vec<u8>)> {
        self.0
    }
}

impl Staged {
    /// Stages `rel` (both [`FORMATS`]) in `set`.
    fn new(set: &mut ResultSet, rel: &str) -> Result<Self> {
        let extensions = FORMATS.map(Format::extension);
        let base = set.stage(rel, &extensions)?;
        let mut provenance = set.provenance().clone();
        // A shard's figures (`simulate --shard`) are the whole run's, which `merge` copies:
        // they carry the run's provenance, without the manifest's `shard` object.
        if let Some(p) = provenance.as_object_mut() {
            p.remove("shard");
        }
        provenance["schema"] = serde_json::json!("squeal-figure/1");
        provenance["figure"] = serde_json::json!(rel);
        Ok(Self {
            rel: rel.to_owned(),
            base,
            provenance: provenance.to_string(),
        })
    }

    /// Draws the figure to the staging name and reads its files back, marked.
    fn draw(self, draw: impl FnOnce(&Path) -> figures::Result<Vec<PathBuf>>) -> Result<Drawn> {
        let mut files = Vec::new();
        for path in draw(&self.base)? {
            let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
            let bytes =
                std::fs::read(&path).with_context(|| format!("reading {}", path.display()))?;
            std::fs::remove_file(&path).with_context(|| format!("removing {}", path.display()))?;
            let name = format!("{}.{ext}", self.rel);
            let marked = figure_provenance::with_provenance(ext, &bytes, &self.provenance)
                .with_context(|| name.clone())?;
            files.push((name, marked));
        }
        Ok(Drawn(files))
    }
}

/// Writes the files of a drawn figure through `set`; their names.
pub fn write_drawn(set: &mut ResultSet, drawn: Drawn) -> Result<Vec<String>> {
    let mut names = Vec::new();
    for (name, bytes) in drawn.0 {
        set.write(&name, &bytes)?;
        names.push(name);
    }
    Ok(names)
}

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// `|Y_ii|` against frequency (floored so that a dB axis never sees zero).
fn driving_point(parts: &[ContactMatrix], dof: usize) -> Vec<f64> {
    parts
        .iter()
        .map(|m| m[dof][dof].norm().max(1e-300))
        .collect()
}

/// Labels of the tones, kept alive for the markers that borrow them.
fn tone_labels(tones: &[f64]) -> Vec<String> {
    tones.iter().map(|t| format!("{t:.0} Hz")).collect()
}

fn tone_markers<'a>(tones: &[f64], labels: &'a [String]) -> Vec<Marker<'a>> {
    tones
        .iter()
        .zip(labels)
        .map(|(&x, l)| Marker { x, label: l })
        .collect()
}

/// The paper's Fig. 4 (one dot per possible squeal frequency per case over the wheel's
/// mobility at the flange contact, normal dashed and lateral solid) and the occurrence
/// against frequency in 1 % bands, tones marked.
pub fn sweep(
    set: &mut ResultSet,
    title: &str,
    records: &[CaseRecord],
    model: &CaseModel,
    grid_hz: &[f64],
    tones: &[f64],
) -> Result<Vec<String>> {
    let dots: Vec<SquealDot> = records
        .iter()
        .filter_map(|r| r.outcome.as_ref().ok().map(|a| (r.index, a)))
        .flat_map(|(case, a)| {
            a.unstable.iter().map(move |u| SquealDot {
                case,
                frequency_hz: u.frequency_hz,
            })
        })
        .collect();
    // The flange contact is the last active one of the nominal case.
    let k = model.active().len() - 1;
    let wheel = grid_hz
        .iter()
        .map(|f| model.mobility_parts(TWO_PI * f).map(|p| p[0]))
        .collect::<squeal_loop::Result<Vec<_>>>()?;
    let (normal, lateral) = (
        driving_point(&wheel, 4 * k + 2),
        driving_point(&wheel, 4 * k + 1),
    );
    let contact = model.active()[k].index + 1;
    let (nl, ll) = (
        format!("wheel, normal, contact {contact}"),
        format!("wheel, lateral, contact {contact}"),
    );
    let series = [
        Series {
            label: &nl,
            x: grid_hz,
            y: &normal,
            line: Line::Dashed,
        },
        Series {
            label: &ll,
            x: grid_hz,
            y: &lateral,
            line: Line::Solid,
        },
    ];
    let labels = tone_labels(tones);
    let marks = tone_markers(tones, &labels);
    let mut written = figure(set, "fig4-squeal-dots", |base| {
        figures::squeal_dots_over_mobility(
            base,
            &FORMATS,
            &figures::SquealDots {
                title,
                cases: records.len().max(1),
                dots: &dots,
                mobility: &series,
                markers: &marks,
                ..Default::default()
            },
        )
    })?;
    // 1 % wide bands: narrow enough to tell 1420 from 1550 Hz.
    let bands = figures::constant_ratio_bands(grid_hz[0], grid_hz[grid_hz.len() - 1], 1.01);
    let fraction: Vec<f64> = bin_occurrence(records, &bands)
        .into_iter()
        .map(|(_, f)| f)
        .collect();
    let hist_title = format!("{title}: occurrence");
    written.extend(figure(set, "occurrence", |base| {
        figures::occurrence_histogram(
            base,
            &FORMATS,
            &figures::Occurrence {
                title: &hist_title,
                bands: &bands,
                fraction: &fraction,
                markers: &marks,
                bar_label: "cases with possible squeal in the 1 % band",
                ..Default::default()
            },
        )
    })?);
    Ok(written)
}

/// Driving-point mobilities in dB re 1 m/(N s): the wheel and the rail at each contact DOF
/// (x, y, z, spin), and the rail at its reference point (vertical, lateral, longitudinal,
/// yaw).
pub fn mobility(
    set: &mut ResultSet,
    grid_hz: &[f64],
    names: &[&str],
    wheel: &[ContactMatrix],
    rail: &[ContactMatrix],
    rail_ref: Option<&[squeal_frames::Mat6<C>]>,
) -> Result<Vec<String>> {
    let mut written = Vec::new();
    for (part, data) in [("wheel", wheel), ("rail", rail)] {
        if data
            .iter()
            .all(|m| m.iter().flatten().all(|v| v.norm() == 0.0))
        {
            continue; // rigid rail
        }
        let curves: Vec<Vec<f64>> = (0..names.len()).map(|d| driving_point(data, d)).collect();
        let labels: Vec<String> = names.iter().map(|n| format!("{part} {n}{n}")).collect();
        let series: Vec<Series> = curves
            .iter()
            .zip(&labels)
            .enumerate()
            .map(|(d, (y, l))| Series {
                label: l,
                x: grid_hz,
                y,
                line: if d % 4 == 2 {
                    Line::Dashed
                } else {
                    Line::Solid
                },
            })
            .collect();
        let t = format!(
            "{} at the contacts, nominal case",
            if part == "wheel" { "Wheel" } else { "Rail" }
        );
        written.extend(figure(set, &format!("mobility-{part}"), |base| {
            figures::frequency_lines(
                base,
                &FORMATS,
                &figures::FrequencyLines {
                    title: &t,
                    series: &series,
                    ..Default::default()
                },
            )
        })?);
    }
    if let Some(r) = rail_ref {
        let dofs = [
            (2usize, "vertical uz/Fz"),
            (1, "lateral uy/Fy"),
            (0, "longitudinal ux/Fx"),
            (5, "yaw rz/Mz"),
        ];
        let curves: Vec<Vec<f64>> = dofs
            .iter()
            .map(|&(d, _)| r.iter().map(|m| m[d][d].norm().max(1e-300)).collect())
            .collect();
        let series: Vec<Series> = curves
            .iter()
            .zip(&dofs)
            .map(|(y, (_, l))| Series {
                label: l,
                x: grid_hz,
                y,
                line: Line::Solid,
            })
            .collect();
        let t = "Rail at its reference point, nominal case".to_owned();
        written.extend(figure(set, "mobility-rail-ref", |base| {
            figures::frequency_lines(
                base,
                &FORMATS,
                &figures::FrequencyLines {
                    title: &t,
                    series: &series,
                    y: figures::Axis::decibel(
                        "Mobility (dB re 1 m/(N s); yaw re 1 rad/(N m s))",
                        1.0,
                    ),
                    ..Default::default()
                },
            )
        })?);
    }
    Ok(written)
}

/// Eigenvalue loci in the complex plane with the crossings beyond +1.
pub fn loci(
    set: &mut ResultSet,
    title: &str,
    samples: &[(f64, Vec<C>)],
    crossings: &[UnstableFrequency],
) -> Result<Vec<String>> {
    let n = samples.iter().map(|s| s.1.len()).max().unwrap_or(0);
    let re: Vec<Vec<f64>> = (0..n)
        .map(|j| {
            samples
                .iter()
                .filter_map(|s| s.1.get(j).map(|l| l.re))
                .collect()
        })
        .collect();
    let im: Vec<Vec<f64>> = (0..n)
        .map(|j| {
            samples
                .iter()
                .filter_map(|s| s.1.get(j).map(|l| l.im))
                .collect()
        })
        .collect();
    let labels: Vec<String> = (0..n).map(|j| format!("locus {}", j + 1)).collect();
    let series: Vec<Series> = (0..n)
        .map(|j| Series {
            label: &labels[j],
            x: &re[j],
            y: &im[j],
            line: Line::Solid,
        })
        .collect();
    let crossing_labels: Vec<String> = crossings
        .iter()
        .map(|u| format!("{:.1} Hz", u.frequency_hz))
        .collect();
    let marks: Vec<Crossing> = crossings
        .iter()
        .zip(&crossing_labels)
        .map(|(u, l)| Crossing {
            re: u.re_lambda,
            im: 0.0,
            label: l,
        })
        .collect();
    figure(set, "loci", |base| {
        figures::loci(
            base,
            &FORMATS,
            &figures::Loci {
                title,
                loci: &series,
                crossings: &marks,
                ..Default::default()
            },
        )
    })
}

/// The wheel section's mesh, and a few mode shapes drawn on it, as `<stem>-mesh` and
/// `<stem>-mode-<Hz>hz-n<n>` beside the model file.
pub fn wheel_fe(
    set: &mut ResultSet,
    stem: &str,
    result: &wheel_fe::WheelFeResult,
    modes: &[usize],
) -> Result<Vec<String>> {
    let mesh = &result.mesh;
    let quads: Vec<Quad> = mesh
        .elements
        .iter()
        .map(|e| Quad {
            nodes: &e.nodes,
            region: e.region,
        })
        .collect();
    let regions: Vec<&str> = mesh.regions.iter().map(|r| r.name.as_str()).collect();
    let title = format!("Wheel section mesh ({} elements)", mesh.elements.len());
    let mut written = figure(set, &format!("{stem}-mesh"), |base| {
        figures::section_mesh(
            base,
            &FORMATS,
            &figures::SectionMesh {
                title: &title,
                nodes: &mesh.nodes,
                elements: &quads,
                regions: &regions,
                ..Default::default()
            },
        )
    })?;
    for &i in modes {
        let m = &result.modes[i];
        let displacement: Vec<[f64; 2]> = m.field.iter().map(|u| [u[0], u[2]]).collect();
        let family = format!("{:?}", m.family).to_lowercase();
        let label = format!(
            "{:.1} Hz, {family}, n = {}",
            m.frequency_hz, m.nodal_diameters
        );
        let title = format!("Wheel mode {label}");
        let name = format!("{stem}-mode-{:.0}hz-n{}", m.frequency_hz, m.nodal_diameters);
        written.extend(figure(set, &name, |base| {
            figures::section_mesh(
                base,
                &FORMATS,
                &figures::SectionMesh {
                    title: &title,
                    nodes: &mesh.nodes,
                    elements: &quads,
                    regions: &regions,
                    displacement: &displacement,
                    displacement_label: &label,
                    ..Default::default()
                },
            )
        })?);
    }
    Ok(written)
}

/// The figures of one simulated case: contact forces and wheel velocities against time, and
/// the spectrograms of the axial and radial wheel velocity at point 0 (the paper's Fig. 2).
/// The files go into the folder `label` of the set.
pub fn simulation(set: &mut ResultSet, label: &str, sim: &Simulation) -> Result<Vec<String>> {
    let files: Vec<(String, Vec<u8>)> = SimulationFigures::stage(set, label)?
        .draw(sim)?
        .into_iter()
        .flat_map(Drawn::into_files)
        .collect();
    set.write_all(&files)?;
    Ok(files.into_iter().map(|(name, _)| name).collect())
}

/// The figures of a simulated case ([`simulation`]) staged, to be drawn without the set (on
/// other threads, while the set lands other files).
pub struct SimulationFigures {
    label: String,
    history: Staged,
    /// Axial and radial; staged whether or not the run makes two spectrogram frames (a
    /// staging name without files costs a journal line).
    spectrograms: [(&'static str, Staged); 2],
}

impl SimulationFigures {
    /// Stages the figures of case folder `label` in `set`.
    pub fn stage(set: &mut ResultSet, label: &str) -> Result<Self> {
        let history = Staged::new(set, &format!("{label}/time-history"))?;
        let mut spectrogram =
            |component| Staged::new(set, &format!("{label}/spectrogram-{component}"));
        let spectrograms = [
            ("axial", spectrogram("axial")?),
            ("radial", spectrogram("radial")?),
        ];
        Ok(Self {
            label: label.to_owned(),
            history,
            spectrograms,
        })
    }

    /// Draws the figures of `sim`, the time history beside the spectrograms (their
    /// spectrogram, then the two maps side by side), in the order [`simulation`] writes them.
    pub fn draw(self, sim: &Simulation) -> Result<Vec<Drawn>> {
        let Self {
            label,
            history,
            spectrograms,
        } = self;
        let label = label.as_str();
        let (history, maps) = rayon::join(
            || history.draw(|base| time_history(base, label, sim)),
            || -> Result<Vec<Drawn>> {
                let sg = sim.spectrogram(&SpectrogramParams::default());
                if sg.time_s.len() < 2 {
                    return Ok(Vec::new());
                }
                let [axial, radial] = spectrograms;
                let map = |(component, staged): (&str, Staged)| {
                    let levels = if component == "axial" {
                        &sg.axial_db
                    } else {
                        &sg.radial_db
                    };
                    let flat: Vec<f64> = levels.iter().flatten().copied().collect();
                    staged.draw(|base| {
                        figures::wheel_spectrogram(
                            base,
                            &FORMATS,
                            &WheelSpectrogram {
                                label,
                                component,
                                time_s: &sg.time_s,
                                frequency_hz: &sg.frequency_hz,
                                level_db: &flat,
                            },
                        )
                    })
                };
                let (axial, radial) = rayon::join(|| map(axial), || map(radial));
                Ok(vec![axial?, radial?])
            },
        );
        let mut drawn = vec![history?];
        drawn.extend(maps?);
        Ok(drawn)
    }
}

/// The time-history figure of `sim` at the staging `base`.
fn time_history(base: &Path, label: &str, sim: &Simulation) -> figures::Result<Vec<PathBuf>> {
    let t: Vec<f64> = sim.samples.iter().map(|s| s.time_s).collect();
    let per_contact = |f: &dyn Fn(&squeal_time::ContactSample) -> f64| -> Vec<Vec<f64>> {
        (0..sim.contacts.len())
            .map(|k| sim.samples.iter().map(|s| f(&s.contacts[k])).collect())
            .collect()
    };
    let normal = per_contact(&|c| c.normal_n);
    let lateral = per_contact(&|c| c.tangential[1]);
    let velocity = per_contact(&|c| c.wheel_velocity[1]);
    let contacts: Vec<ContactHistory> = sim
        .contacts
        .iter()
        .enumerate()
        .map(|(k, c)| ContactHistory {
            name: &c.name,
            normal_force_n: &normal[k],
            lateral_force_n: &lateral[k],
            lateral_velocity_m_s: &velocity[k],
        })
        .collect();
    figures::case_time_history(
        base,
        &FORMATS,
        &CaseHistory {
            label,
            time_s: &t,
            contacts: &contacts,
        },
    )
}

/// The Sobol indices of squeal occurrence as two maps, one cell per input (across, numbered
/// as in `sensitivity.csv`) and wheel mode (up, numbered by rising natural frequency among
/// the modes with indices; the frequencies are in `sensitivity.csv`): the total index
/// (`sensitivity-total`) and the first-order index (`sensitivity-first`), each coloured
/// over [0, 1] (the scenario is named in each file's provenance). Needs two inputs and two modes with indices; returns the names written
/// (none otherwise).
pub fn sensitivity(
    set: &mut ResultSet,
    report: &squeal_loop::sensitivity::SensitivityReport,
) -> Result<Vec<String>> {
    use squeal_loop::sensitivity::Quantity;
    let squeals: Vec<_> = report
        .indices
        .iter()
        .filter(|e| e.output == Quantity::Squeals)
        .collect();
    // By rising frequency already (the report's order).
    let mut modes: Vec<usize> = squeals.iter().map(|e| e.mode_index).collect();
    modes.dedup();
    let inputs: Vec<f64> = (1..=report.inputs.len()).map(|i| i as f64).collect();
    let rank: Vec<f64> = (1..=modes.len()).map(|m| m as f64).collect();
    if modes.len() < 2 || inputs.len() < 2 {
        return Ok(Vec::new());
    }
    let mut names = Vec::new();
    for (rel, what, pick) in [
        (
            "sensitivity-total",
            "Total index S_T of squeal occurrence",
            (|e: &squeal_loop::sensitivity::IndexEntry| e.total) as fn(&_) -> f64,
        ),
        (
            "sensitivity-first",
            "First-order index S_1 of squeal occurrence",
            |e| e.first_order,
        ),
    ] {
        // Input-major cells; an input without an estimate for a mode is drawn as 0.
        let mut level = vec![0.0; inputs.len() * modes.len()];
        for e in &squeals {
            let i = report.inputs.iter().position(|p| *p == e.input);
            let m = modes.iter().position(|&m| m == e.mode_index);
            if let (Some(i), Some(m)) = (i, m) {
                level[i * modes.len() + m] = pick(e);
            }
        }
        names.extend(figure(set, rel, |base| {
            figures::heatmap(
                base,
                &FORMATS,
                &figures::Heatmap {
                    title: what,
                    x: figures::Axis::linear("Input (number in sensitivity.csv)"),
                    y: figures::Axis::linear("Wheel mode (by rising frequency)"),
                    time_s: &inputs,
                    frequency_hz: &rank,
                    level_db: &level,
                    level_label: what,
                    level_range_db: Some([0.0, 1.0]),
                    ..Default::default()
                },
            )
        })?);
    }
    Ok(names)
}

/// The contact points of every case on each side's wheel and rail profile, as
/// `contact-points-left` and `contact-points-right`: the rail profile as read (height = -z),
/// the wheel profile drawn [`WHEEL_LIFT_MM`] above its centred place (so that the two do not
/// overlap), a dot at each contact on both, the rail's labelled with the case's shift.
pub fn contact_points(
    set: &mut ResultSet,
    wheelset: &profile_contact::Wheelset,
    cases: &[profile_contact::WheelsetContacts],
) -> Result<Vec<String>> {
    use profile_contact::Side;
    let mut written = Vec::new();
    for side in Side::BOTH {
        let [wheel, rail] = wheelset.profiles(side);
        let offset = (wheelset.wheel_offset_m(side) - wheelset.rail_shift_m(side)) * 1e3;
        let (ry, rz): (Vec<f64>, Vec<f64>) = rail
            .points_m()
            .iter()
            .map(|p| (p[0] * 1e3, -p[1] * 1e3))
            .unzip();
        let (wy, wz): (Vec<f64>, Vec<f64>) = wheel
            .points_m()
            .iter()
            .map(|p| (p[0] * 1e3 + offset, -p[1] * 1e3 + WHEEL_LIFT_MM))
            .unzip();
        let labels: Vec<String> = cases
            .iter()
            .map(|c| format!("{:.1} mm", c.pose.lateral_m * 1e3))
            .collect();
        let label_rail = cases.len() <= 12;
        let mut points = Vec::new();
        for (c, label) in cases.iter().zip(&labels) {
            for k in c.wheel(side) {
                points.push(figures::PlanePoint {
                    x: k.y_rail_m * 1e3,
                    y: -k.z_rail_m * 1e3,
                    label: if label_rail { label } else { "" },
                });
                points.push(figures::PlanePoint {
                    x: k.y_wheel_m * 1e3 + offset,
                    y: -k.z_wheel_m * 1e3 + WHEEL_LIFT_MM,
                    label: "",
                });
            }
        }
        let series = [
            Series {
                label: rail.name(),
                x: &ry,
                y: &rz,
                line: Line::Solid,
            },
            Series {
                label: wheel.name(),
                x: &wy,
                y: &wz,
                line: Line::Dashed,
            },
        ];
        let title = format!(
            "Contact points, {} wheel and rail (wheel drawn {WHEEL_LIFT_MM} mm above its place)",
            side.name()
        );
        written.extend(figure(
            set,
            &format!("contact-points-{}", side.name()),
            |base| {
                figures::plane_curves(
                    base,
                    &FORMATS,
                    &figures::PlaneCurves {
                        title: &title,
                        x: figures::Axis::linear("Lateral position on the rail profile (mm)"),
                        y: figures::Axis::linear("Height (mm)"),
                        curves: &series,
                        points: &points,
                        points_label: "contact (label: wheelset shift)",
                        ..Default::default()
                    },
                )
            },
        )?);
    }
    Ok(written)
}

/// How far above its place the wheel profile is drawn in the contact-point figures, mm.
pub const WHEEL_LIFT_MM: f64 = 20.0;
