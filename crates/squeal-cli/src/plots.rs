//! The figures each command writes: results turned into the plain data `squeal_figures`
//! draws, written next to the command's other files.

use anyhow::Result;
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
    out: &Path,
    title: &str,
    records: &[CaseRecord],
    model: &CaseModel,
    grid_hz: &[f64],
    tones: &[f64],
) -> Result<Vec<PathBuf>> {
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
    let mut written = figures::squeal_dots_over_mobility(
        &out.join("fig4-squeal-dots"),
        &FORMATS,
        &figures::SquealDots {
            title,
            cases: records.len().max(1),
            dots: &dots,
            mobility: &series,
            markers: &marks,
            ..Default::default()
        },
    )?;
    // 1 % wide bands: narrow enough to tell 1420 from 1550 Hz.
    let bands = figures::constant_ratio_bands(grid_hz[0], grid_hz[grid_hz.len() - 1], 1.01);
    let fraction: Vec<f64> = bin_occurrence(records, &bands)
        .into_iter()
        .map(|(_, f)| f)
        .collect();
    let hist_title = format!("{title}: occurrence");
    written.extend(figures::occurrence_histogram(
        &out.join("occurrence"),
        &FORMATS,
        &figures::Occurrence {
            title: &hist_title,
            bands: &bands,
            fraction: &fraction,
            markers: &marks,
            bar_label: "cases with possible squeal in the 1 % band",
            ..Default::default()
        },
    )?);
    Ok(written)
}

/// Driving-point mobilities in dB re 1 m/(N s): the wheel and the rail at each contact DOF
/// (x, y, z, spin), and the rail at its reference point (vertical, lateral, longitudinal,
/// yaw).
pub fn mobility(
    out: &Path,
    grid_hz: &[f64],
    names: &[&str],
    wheel: &[ContactMatrix],
    rail: &[ContactMatrix],
    rail_ref: Option<&[squeal_frames::Mat6<C>]>,
) -> Result<Vec<PathBuf>> {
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
        written.extend(figures::frequency_lines(
            &out.join(format!("mobility-{part}")),
            &FORMATS,
            &figures::FrequencyLines {
                title: &t,
                series: &series,
                ..Default::default()
            },
        )?);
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
        written.extend(figures::frequency_lines(
            &out.join("mobility-rail-ref"),
            &FORMATS,
            &figures::FrequencyLines {
                title: &t,
                series: &series,
                y: figures::Axis::decibel("Mobility (dB re 1 m/(N s); yaw re 1 rad/(N m s))", 1.0),
                ..Default::default()
            },
        )?);
    }
    Ok(written)
}

/// Eigenvalue loci in the complex plane with the crossings beyond +1.
pub fn loci(
    out: &Path,
    title: &str,
    samples: &[(f64, Vec<C>)],
    crossings: &[UnstableFrequency],
) -> Result<Vec<PathBuf>> {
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
    Ok(figures::loci(
        &out.join("loci"),
        &FORMATS,
        &figures::Loci {
            title,
            loci: &series,
            crossings: &marks,
            ..Default::default()
        },
    )?)
}

/// The wheel section's mesh, and a few mode shapes drawn on it.
pub fn wheel_fe(
    base: &Path,
    result: &wheel_fe::WheelFeResult,
    modes: &[usize],
) -> Result<Vec<PathBuf>> {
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
    let mut written = figures::section_mesh(
        &base.with_file_name(format!("{}-mesh", stem(base))),
        &FORMATS,
        &figures::SectionMesh {
            title: &title,
            nodes: &mesh.nodes,
            elements: &quads,
            regions: &regions,
            ..Default::default()
        },
    )?;
    for &i in modes {
        let m = &result.modes[i];
        let displacement: Vec<[f64; 2]> = m.field.iter().map(|u| [u[0], u[2]]).collect();
        let family = format!("{:?}", m.family).to_lowercase();
        let label = format!(
            "{:.1} Hz, {family}, n = {}",
            m.frequency_hz, m.nodal_diameters
        );
        let title = format!("Wheel mode {label}");
        written.extend(figures::section_mesh(
            &base.with_file_name(format!(
                "{}-mode-{:.0}hz-n{}",
                stem(base),
                m.frequency_hz,
                m.nodal_diameters
            )),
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
        )?);
    }
    Ok(written)
}

/// The figures of one simulated case: contact forces and wheel velocities against time, and
/// the spectrograms of the axial and radial wheel velocity at point 0 (the paper's Fig. 2).
pub fn simulation(dir: &Path, label: &str, sim: &Simulation) -> Result<Vec<PathBuf>> {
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
    let mut written = figures::case_time_history(
        &dir.join("time-history"),
        &FORMATS,
        &CaseHistory {
            label,
            time_s: &t,
            contacts: &contacts,
        },
    )?;
    let sg = sim.spectrogram(&SpectrogramParams::default());
    if sg.time_s.len() >= 2 {
        for (component, levels) in [("axial", &sg.axial_db), ("radial", &sg.radial_db)] {
            let flat: Vec<f64> = levels.iter().flatten().copied().collect();
            written.extend(figures::wheel_spectrogram(
                &dir.join(format!("spectrogram-{component}")),
                &FORMATS,
                &WheelSpectrogram {
                    label,
                    component,
                    time_s: &sg.time_s,
                    frequency_hz: &sg.frequency_hz,
                    level_db: &flat,
                },
            )?);
        }
    }
    Ok(written)
}

fn stem(p: &Path) -> String {
    p.file_stem()
        .map_or_else(|| "wheel".to_owned(), |s| s.to_string_lossy().into_owned())
}
