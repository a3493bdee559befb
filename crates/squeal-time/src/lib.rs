//! The squeal loop integrated in time with the nonlinear contact laws: limit cycles,
//! spectra, spectrograms and radiated sound.
//!
//! The frequency-domain model (`squeal-loop`, after the paper's Sect. 3) predicts *possible*
//! squeal frequencies. The paper ends: "In order to verify whether all the predicted
//! unstable frequencies would really appear and what the noise levels would be, a time
//! domain solution of the same loop can be developed." This crate is that solution, on the
//! same models: the same modal wheel (shapes transferred to the contacts by `wheel-modal`),
//! the same rail (`track-mobility`, fitted by a causal rational model), the same Hertz and
//! FASTSIM contact laws (`contact-fastsim`) at the same steady state.
//!
//! # Model (docs/design.md frames and signs: forces on the wheel, sliding = wheel − rail)
//! ```text
//! wheel   q̈_m + 2ζ_mω_m q̇_m + ω_m² q_m = ψ_mᵀ (F − F₀)                  (M modes)
//! rail    ẋ_p = a_p x_p + r,  u_r = Σ R_p x_p,  v_r = Σ R_p a_p x_p + Y_∞ r,  r = −Sᵀ(F − F₀)
//! normal  N_k = N₀ (δ_k/δ₀)^{3/2} (0 if δ_k ≤ 0),  δ_k = δ₀ + Δu₃,k,   F₃,k = −N_k
//! tangent (F_x, F_y, M_z)_k = FASTSIM(γ₀ + Δv_k/V₀, N_k) with the friction law
//! ```
//! Δu, Δv: wheel minus rail displacement and velocity at the contacts. The modes and rail
//! states advance exactly with the force linear over each step; the contact forces of the
//! step's end solve an implicit equation by Newton iterations ([`TimeDomain`]). With the
//! linearised law ([`ContactModel::Linearised`]) the system is the closed loop of
//! `squeal_loop::closed_loop_poles` (rigid rail), which the tests reproduce.
//!
//! # Outputs
//! Time histories ([`Simulation::samples`]: contact forces, creepages, wheel velocities at
//! the contacts and at point 0, power and energy terms; CSV), spectra and spectrograms of
//! the axial and radial wheel velocity ([`Simulation::spectra`], [`Simulation::spectrogram`]),
//! the dominant tone with its limit-cycle amplitude ([`Simulation::dominant_tone`]), the
//! growth of each open-loop crossing ([`Simulation::crossing_growth`]), the energy balance
//! ([`Simulation::energy_balance`]) and the radiated sound: power, and SPL at 7.5 m in dB
//! and dB(A) ([`Simulation::sound`]); all of it for one case in [`Simulation::report`].
//!
//! # Sources
//! Van Loan (1978) for the exact first-order-hold steps; Gustavsen & Semlyen (1999, 2001),
//! Gustavsen (2006), Deschrijver et al. (2008) for the rail's rational fit and its
//! passivity; Kalker (1982) FASTSIM and Johnson (1985) Hertz through `contact-fastsim`;
//! Remington (1976), Lamb (1932), Thompson & Jones (2002) for the radiation;
//! IEC 61672-1:2013 for the A weighting. Details and assumptions: `docs/squeal-time.md`.
//!
//! # Example
//! ```
//! use squeal_loop::{Study, scenario::Scenario};
//! use squeal_time::{SimulationParams, TimeDomain};
//! // One lateral wheel mode at 1420 Hz on a rigid rail, one tread contact in full slip.
//! let scenario = Scenario::from_json(r#"{
//!   "schema": "squeal-scenario/1", "name": "doc", "seed": 1, "cases": 1,
//!   "frequency_hz": { "min": 100, "max": 5000 }, "speed_m_s": 2.5,
//!   "material": { "young_pa": 2.1e11, "poisson": 0.28 },
//!   "wheel": { "modal_model": { "schema": "squeal-wheel-modal/1", "name": "w", "source": "doc",
//!     "modes": [ { "frequency_hz": 1420, "damping_ratio": 0.002, "family": "axial",
//!                  "nodal_diameters": 0, "shape": [0, 0.1, 0, 0, 0, 0] } ] } },
//!   "track": { "model": "rigid" },
//!   "contacts": [ { "name": "tread", "position_mm": [0, 0, 0], "angle_deg": 0,
//!     "normal_force_kn": 20, "creepage": { "x": 0, "y": -0.05, "spin_per_m": 0 },
//!     "geometry": { "wheel_rolling_radius_m": 0.34, "wheel_transverse_radius_m": null,
//!                   "rail_transverse_radius_m": 0.3 },
//!     "friction": { "law": "falling", "mu_static": 0.3, "lambda": 0.8, "kappa": 0.05 } } ]
//! }"#, std::path::Path::new("."))?;
//! let (input, _) = scenario.nominal()?;
//! let study = Study::new(&scenario)?;
//! let case = study.model(&input)?;
//! let params = SimulationParams { duration_s: 0.1, ..SimulationParams::default() };
//! let td = TimeDomain::new(&scenario, params)?;
//! let sim = td.simulate(&case, &mut |_, _| {})?;
//! // The steady state is an exact equilibrium: with the small perturbation the normal
//! // load stays at N0 = 20 kN to within a fraction of a per cent.
//! let n0 = sim.contacts[0].normal_force_n;
//! assert!(sim.samples.iter().all(|s| (s.contacts[0].normal_n / n0 - 1.0).abs() < 1e-2));
//! // The mode is unstable (falling friction, K_yy φ²/(2ζω) ≈ 4): starting from 1e-4 m/s,
//! // its vibration grows at σ ≈ ζω(4 − 1) ≈ 50 1/s, tenfold and more by the end.
//! let tone = sim.dominant_tone(100.0, 5000.0).unwrap();
//! assert!((tone.frequency_hz - 1420.0).abs() < 30.0 && tone.axial_rms_m_s > 1e-3);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod a_weighting;
mod case_summary;
mod contact;
mod crossing_growth;
mod dense;
mod energy;
mod error;
mod fft;
mod float_text;
mod linear_growth;
mod modal_step;
mod radiation;
mod rail_model;
mod report;
mod simulation;
mod spectrum;
mod stepper;
#[cfg(test)]
mod test_case0;
mod time_domain;

pub use a_weighting::a_weighting_db;
pub use case_summary::{
    CaseFiles, CaseLabel, CaseRow, CaseSummary, DrawnValue, Nominal, SimulateSummary, WinningTone,
};
pub use contact::{ContactForce, ContactModel};
pub use crossing_growth::{CrossingGrowth, GrowthParams};
pub use energy::EnergyBalance;
pub use error::{Result, TimeError};
pub use linear_growth::{FittedPole, LinearTone, MAX_POLES, RANK_TOLERANCE, matrix_pencil};
pub use modal_step::ModalStep;
pub use radiation::{
    ModeSound, POWER_REFERENCE_W, PRESSURE_REFERENCE_PA, RadiationParams, Sound, SoundLine,
    axial_profile_factor, axial_radiation_efficiency, radial_radiation_efficiency,
};
pub use report::{CaseReport, ReportParams, SoundSummary};
pub use simulation::{
    ContactSample, ModalWindow, Sample, Simulation, SolverStats, SteadyContact,
    push_time_history_rows, time_history_header,
};
pub use spectrum::{
    STEADY_ENVELOPE, Spectrogram, SpectrogramParams, Spectrum, Tone, ToneState,
    VELOCITY_REFERENCE_M_S, write_spectra_csv,
};
pub use time_domain::{RecordedChunk, SimulationParams, TimeDomain};
/// The rail's rational model (moved to `track-mobility`, where the loop uses it too).
pub use track_mobility::{PASSIVITY_TOLERANCE, RailFit, RailFitParams, RailFitReport};
