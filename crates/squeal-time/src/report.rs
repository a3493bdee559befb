//! Everything a user wants to know about one simulated case, in one serialisable record:
//! steady state, solver and rail-model quality, the dominant tone with its limit-cycle
//! amplitude, what became of each predicted squeal frequency, the energy balance over the
//! analysis window, and the radiated sound.

use crate::crossing_growth::{CrossingGrowth, GrowthParams};
use crate::energy::EnergyBalance;
use crate::error::Result;
use crate::linear_growth::LinearTone;
use crate::radiation::{ModeSound, RadiationParams, Sound};
use crate::simulation::{Simulation, SolverStats, SteadyContact};
use crate::spectrum::Tone;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use squeal_loop::UnstableFrequency;
use track_mobility::RailFitReport;

/// Knobs of a case report.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReportParams {
    /// Band searched for the dominant tone, Hz (the scenario's `frequency_hz`).
    pub band_hz: [f64; 2],
    /// Crossing growth test.
    pub growth: GrowthParams,
    /// Radiation model and receiver.
    pub radiation: RadiationParams,
    /// Modes listed in the sound contributions (largest first).
    pub top_modes: usize,
}

impl Default for ReportParams {
    fn default() -> Self {
        Self {
            band_hz: [100.0, 5000.0],
            growth: GrowthParams::default(),
            radiation: RadiationParams::default(),
            top_modes: 5,
        }
    }
}

/// Sound levels of a case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct SoundSummary {
    /// Sound power level, dB re 1 pW.
    pub power_level_db: f64,
    /// SPL at the receiver, dB re 20 µPa.
    pub spl_db: f64,
    /// A-weighted SPL at the receiver, dB(A).
    pub spl_dba: f64,
    /// Receiver distance from the wheel, m.
    pub receiver_distance_m: f64,
    /// Receiver height above the rail head, m.
    pub receiver_height_m: f64,
    /// The modes that radiate most.
    pub top_modes: Vec<ModeSound>,
}

/// The record of one simulated case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct CaseReport {
    /// Time step, s.
    pub time_step_s: f64,
    /// Simulated time, s.
    pub duration_s: f64,
    /// Analysis window `[start, end]`, s.
    pub analysis_window_s: [f64; 2],
    /// Steady state of the contacts.
    pub contacts: Vec<SteadyContact>,
    /// Implicit solve statistics.
    pub solver: SolverStats,
    /// The rail model (absent for a rigid rail).
    #[serde(deserialize_with = "squeal_loop::nullable")]
    pub rail: Option<RailFitReport>,
    /// The dominant tone (absent without vibration).
    #[serde(deserialize_with = "squeal_loop::nullable")]
    pub dominant_tone: Option<Tone>,
    /// The frequency-domain crossings and their growth.
    pub crossings: Vec<CrossingGrowth>,
    /// The tones growing in the linear phase (the initial window), fastest first: growth
    /// rate and frequency by the matrix pencil method (Hua & Sarkar 1990).
    pub linear_tones: Vec<LinearTone>,
    /// Energy balance over the analysis window.
    pub energy: EnergyBalance,
    /// Relative energy residual (of the friction work).
    pub energy_relative_residual: f64,
    /// Radiated sound over the analysis window.
    pub sound: SoundSummary,
}

impl Simulation {
    /// The report of this simulation against the frequency-domain `crossings` of its case.
    pub fn report(
        &self,
        crossings: &[UnstableFrequency],
        params: &ReportParams,
    ) -> Result<CaseReport> {
        self.report_with_sound(crossings, params).map(|(r, _)| r)
    }

    /// [`Self::report`] and the [`Sound`] it summarises (its line spectrum for `sound.csv`),
    /// computed once. The radiation's modal spectra and the linear phase's fits run on all
    /// threads, each merged in mode order: the same report whatever the number of threads.
    pub fn report_with_sound(
        &self,
        crossings: &[UnstableFrequency],
        params: &ReportParams,
    ) -> Result<(CaseReport, Sound)> {
        let (sound, linear_tones) = rayon::join(
            || self.sound(&params.radiation),
            || self.linear_tones(params.band_hz[0], params.band_hz[1]),
        );
        let sound = sound?;
        Ok((
            self.assemble(crossings, params, &sound, linear_tones),
            sound,
        ))
    }

    /// [`Self::report_with_sound`] with the linear tones already fitted (by
    /// [`ModalWindow::linear_tones`](crate::ModalWindow::linear_tones) of this simulation's
    /// initial window, e.g. beside the stepping): the same report.
    pub fn report_with_tones(
        &self,
        crossings: &[UnstableFrequency],
        params: &ReportParams,
        linear_tones: Vec<LinearTone>,
    ) -> Result<(CaseReport, Sound)> {
        let sound = self.sound(&params.radiation)?;
        Ok((
            self.assemble(crossings, params, &sound, linear_tones),
            sound,
        ))
    }

    /// The report from its two costly parts.
    fn assemble(
        &self,
        crossings: &[UnstableFrequency],
        params: &ReportParams,
        sound: &Sound,
        linear_tones: Vec<LinearTone>,
    ) -> CaseReport {
        let (w0, w1) = self.analysis_window();
        let energy = self.energy_balance(w0, w1);
        CaseReport {
            time_step_s: self.time_step_s,
            duration_s: self.end_time_s(),
            analysis_window_s: [w0, w1],
            contacts: self.contacts.clone(),
            solver: self.solver,
            rail: self.rail.clone(),
            dominant_tone: self.dominant_tone(params.band_hz[0], params.band_hz[1]),
            crossings: self.crossing_growth(crossings, &params.growth),
            linear_tones,
            energy,
            energy_relative_residual: energy.relative_residual(),
            sound: SoundSummary {
                power_level_db: sound.power_level_db,
                spl_db: sound.spl_db,
                spl_dba: sound.spl_dba,
                receiver_distance_m: params.radiation.receiver_distance_m,
                receiver_height_m: params.radiation.receiver_height_m,
                top_modes: sound.modes.iter().take(params.top_modes).copied().collect(),
            },
        }
    }
}

impl Sound {
    /// Writes the line spectrum as CSV:
    /// `frequency_hz,axial_power_w,radial_power_w,pressure_sq_pa2,spl_db,a_weight_db`.
    pub fn write_csv(
        &self,
        w: &mut impl std::io::Write,
        max_frequency_hz: f64,
    ) -> std::io::Result<()> {
        writeln!(
            w,
            "frequency_hz,axial_power_w,radial_power_w,pressure_sq_pa2,spl_db,a_weight_db"
        )?;
        for l in self.spectrum.iter().filter(|l| l.frequency_hz > 0.0) {
            if l.frequency_hz > max_frequency_hz {
                break;
            }
            let spl = 10.0 * (l.pressure_sq_pa2.max(1e-300) / 4e-10).log10();
            writeln!(
                w,
                "{},{:e},{:e},{:e},{spl:.3},{:.3}",
                l.frequency_hz,
                l.axial_power_w,
                l.radial_power_w,
                l.pressure_sq_pa2,
                crate::a_weighting::a_weighting_db(l.frequency_hz)
            )?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_report_does_not_depend_on_the_number_of_threads() {
        // Case 0 of the 18 m curve (473 modes): the report on one thread and on three
        // (more than this machine's cores, so that the blocks split unevenly), equal to the
        // last bit, sound spectrum included.
        let sim = crate::test_case0::simulation();
        let params = ReportParams::default();
        let on = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| sim.report_with_sound(&[], &params).unwrap())
        };
        let (one, sound_one) = on(1);
        let (three, sound_three) = on(3);
        assert!(!one.linear_tones.is_empty() && !sound_one.modes.is_empty());
        assert_eq!(one, three);
        assert_eq!(sound_one, sound_three);
    }
}
