//! The squeal loop: scenario model, assembly of the one- or two-contact loop, open-loop
//! eigenvalues, instability detection and the Monte Carlo over uncertain contact conditions.
//!
//! # Model (the paper's Sect. 3, Eq. 3.1–3.9; docs/design.md "The loop")
//! At the contacts, in contact-frame DOFs (x, y, z, spin) per contact, the sliding
//! velocities and the forces the rail exerts on the wheel are related by the summed
//! mobility `Y = Y^W + Y^R + Y^C` (wheel modes, rail, Hertz springs `iω/k_H`). The normal
//! sliding velocities vanish, which gives the normal forces from the tangential ones,
//! `F_n = B F_t` with `B = −Y_nn⁻¹ Y_nt`, and `V_t = E F_t` with `E = Y_tt + Y_tn B`. The
//! linearised contact law `F_t = K V_t + H F_n` (K, H from `contact-fastsim`) closes the loop
//! `F_t = G F_t`, `G = K E + H B`. A frequency at which an eigenvalue of G(ω) is real and
//! greater than one is a possible squeal frequency (generalised Nyquist criterion). The
//! uncertain contact conditions are drawn case by case (Monte Carlo).
//!
//! Assumptions: linear wheel, rail and contact dynamics about the steady curving state; the
//! wheel and rail move rigidly between the nominal point and the contacts; the contact law
//! is FASTSIM with a friction law, linearised. Details and tests: `docs/squeal-loop.md`.
//!
//! # Example
//! ```
//! use squeal_loop::{analyse, scenario::Scenario, Study};
//! // One lateral wheel mode at 1420 Hz on a rigid rail, one tread contact in full slip.
//! let text = r#"{
//!   "schema": "squeal-scenario/1", "name": "one mode", "seed": 1, "cases": 1,
//!   "frequency_hz": { "min": 1000, "max": 2000 }, "speed_m_s": 2.5,
//!   "material": { "young_pa": 2.1e11, "poisson": 0.28 },
//!   "wheel": { "modal_model": { "schema": "squeal-wheel-modal/1", "name": "m", "source": "doc",
//!     "modes": [ { "frequency_hz": 1420, "damping_ratio": 0.001, "family": "axial",
//!                  "nodal_diameters": 0, "member": null, "shape": [0, 0.2, 0, 0, 0, 0] } ] } },
//!   "track": { "model": "rigid" },
//!   "contacts": [ { "name": "tread", "position_mm": [0, 0, 0], "angle_deg": 0, "normal_force_kn": 20,
//!     "creepage": { "x": 0, "y": -0.05, "spin_per_m": 0 },
//!     "geometry": { "wheel_rolling_radius_m": 0.34, "rail_transverse_radius_m": 0.3 },
//!     "friction": { "law": "falling", "mu_static": 0.3, "lambda": 0.8, "kappa": 0.05 } } ] }"#;
//! let scenario = Scenario::from_json(text, std::path::Path::new("."))?;
//! let study = Study::new(&scenario)?;
//! let (input, _) = scenario.nominal()?;
//! let a = analyse(&study.model(&input)?, 1000.0, 2000.0, &scenario.analysis)?;
//! // Falling friction makes the lightly damped lateral mode squeal at its natural frequency.
//! assert_eq!(a.unstable.len(), 1);
//! assert!((a.unstable[0].frequency_hz - 1420.0).abs() < 0.1);
//! # Ok::<(), squeal_loop::LoopError>(())
//! ```

mod analysis;
mod case_model;
mod closed_loop;
mod crossings;
mod damping_design;
mod damping_report;
mod eig_lanes;
mod eig_small;
mod eigen_derivative;
mod error;
mod frequency_grid;
mod loop_pole;
mod occurrence;
mod open_loop;
mod provenance;
pub mod scenario;
pub mod sensitivity;
mod study;
mod study_summary;

pub use analysis::{AnalysisParams, CaseAnalysis, ModeParticipation, UnstableFrequency, analyse};
pub use case_model::{
    ActiveContact, CaseInput, CaseModel, ContactInput, ElasticRail, StackedSelectors,
    total_mobility,
};
pub use closed_loop::{ClosedLoopPole, closed_loop_poles, constrained_poles};
pub use crossings::{Crossing, Pole, ScanOutcome, ScanParams, loci, scan};
pub use damping_design::{
    DampingOutcome, MAX_FACTOR, SearchParams, TARGET, apply_multipliers, multipliers_outcome,
    occurrence_per_mode, search_multipliers,
};
pub use damping_report::{DampingReport, DampingSearch, ModeFraction, UnreachableMode};
pub use eig_lanes::{LANES, eigenvalues_lanes};
pub use eig_small::{MAX_N, SmallMat, eigenvalues, eigenvector};
pub use error::{LoopError, Result};
pub use frequency_grid::frequency_grid;
pub use loop_pole::{MAX_HALVINGS, MAX_ITERATIONS, MAX_STEP, pole_of_crossing};
pub use occurrence::{
    BandOccurrence, ModeOccurrence, ToneOccurrence, band_occurrence, bin_occurrence,
    mode_occurrence, tone_occurrence,
};
pub use open_loop::{
    ContactMatrix, DOFS_PER_CONTACT, LinearisedContact, LoopMatrices, MAX_CONTACTS, assemble,
    assemble_g,
};
pub use provenance::{Provenance, hex, nullable, sha256_hex};
pub use study::{CaseRecord, MAX_THREADS, Study, drawn_track_table, some_case_succeeded};
pub use study_summary::{
    AnalysisSettings, FailedCase, ModeOccurrenceEntry, StudySummary, ToneSummary, UnstableEntry,
    UnstablePole,
};
