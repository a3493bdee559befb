//! Sound radiated by the wheel: sound power from the modal velocities and a radiation-
//! efficiency model, and the sound pressure level at a wayside receiver (7.5 m), in dB and
//! dB(A).
//!
//! # Model
//! The sound power is the sum over modes (modes radiate incoherently; Thompson, Railway
//! Noise and Vibration, 2009, ch. 5, sums the wheel's radiation over its modes in the same
//! way) of an axial part (out-of-plane motion of the web and tyre faces) and a radial part
//! (in-plane motion of the tread):
//!
//! ```text
//! W(f) = ρc Σ_m [σ_ax(ka) S_ax ε c_n A_ax,m² + σ_rad(ka) S_rad c_n A_rad,m²] ⟨q̇_m²⟩(f)
//! ```
//!
//! - ⟨q̇_m²⟩(f): the mean-square spectrum of mode m's velocity over the analysis window;
//! - A_ax,m, A_rad,m: the mode's axial (uy) and radial (uz) shape at point 0 (for the
//!   members of a degenerate pair, the larger of the two members' values: the sin member
//!   has a node at point 0 where the cos member has its antinode); c_n = ½ for n ≥ 1 nodal
//!   diameters (the mean of cos² nθ around the wheel), 1 for n = 0;
//! - ε: mean square of a velocity that falls linearly from the tread to zero at the hub,
//!   over the annulus between them, relative to the tread value:
//!   `ε = 2(L²/4 + x_h L/3)/(1 − x_h²)`, x_h = r_hub/a, L = 1 − x_h;
//! - S_ax = 2π(a² − r_hub²) (both faces), S_rad = 2πab (tread of width b);
//! - σ_ax: the unbaffled rigid disc of the wheel's radius moving axially, which Remington
//!   (J. Sound Vib. 46(3), 1976, 359–370) found to agree with measured radiation
//!   efficiencies of wheels: a dipole with the disc's added mass (8/3)ρa³ (Lamb,
//!   Hydrodynamics, 6th ed., 1932, art. 108) at low frequency, `σ → s = 8(ka)⁴/(27π²)`
//!   (both faces), and σ → 1 above; the bridge `σ_ax = s/(1 + s)` between the exact limits
//!   is this crate's assumption (it is 3 dB below both asymptotes where they meet,
//!   ka ≈ 2.4, about 380 Hz for a 0.34 m wheel);
//! - σ_rad: the pulsating sphere of the wheel's radius, `(ka)²/(1 + (ka)²)` (exact for the
//!   sphere; Kinsler et al., Fundamentals of Acoustics, 4th ed., 2000, sect. 7.2).
//!
//! Both σ ignore the lower efficiency of modes with many nodal diameters below their rim
//! coincidence (ka < n) that Thompson & Jones (J. Sound Vib. 253(2), 2002, 401–419) fitted
//! from boundary-element results; their fitted constants could not be obtained for this
//! work. For squeal (ka ≳ 6 above 1 kHz) the difference is small for n ≤ 5; below, the
//! model overestimates.
//!
//! # Receiver
//! A point source at the wheel centre over a reflecting ground, receiver at horizontal
//! distance d from the wheel (7.5 m) and height h above the rail head (1.2 m, ISO 3095
//! position), image source below the ground plane, the two paths added in energy
//! (incoherently; a pure tone at one point can be up to 3 dB higher or much lower through
//! interference). Directivity after Thompson & Jones (2002), who found simple monopole and
//! dipole characteristics adequate: the axial part radiates as a dipole along the axle,
//! `D = 3cos²θ` (θ from the axle, which points at a wayside receiver), the radial part as a
//! monopole (D = 1). `p² = ρc/(4π) Σ_paths D_i W / r_i²`.

use crate::a_weighting::a_weighting_db;
use crate::error::{Result, check_range, invalid};
use crate::simulation::Simulation;
use crate::spectrum::{line_frequencies, mean_square_lines};
use rayon::prelude::*;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use wheel_modal::Mode;

/// Modal spectra (their mean squares per line, as [`Spectrum::of`](crate::Spectrum::of))
/// computed at once (in parallel) by [`Simulation::sound`].
const SPECTRA_PER_BLOCK: usize = 32;

/// Reference sound power, W.
pub const POWER_REFERENCE_W: f64 = 1e-12;
/// Reference sound pressure, Pa.
pub const PRESSURE_REFERENCE_PA: f64 = 2e-5;

/// The acoustic and geometric inputs of the radiation model (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadiationParams {
    /// Air density, kg/m³ (default 1.2).
    pub air_density_kg_m3: f64,
    /// Speed of sound, m/s (default 343).
    pub speed_of_sound_m_s: f64,
    /// Wheel radius a, m (default 0.34, the tram wheel of the 18 m curve fixture).
    pub wheel_radius_m: f64,
    /// Hub radius, m (default 0.115).
    pub hub_radius_m: f64,
    /// Tread width b, m (default 0.1).
    pub tyre_width_m: f64,
    /// Horizontal distance from the wheel to the receiver, m (default 7.5).
    pub receiver_distance_m: f64,
    /// Receiver height above the rail head, m (default 1.2).
    pub receiver_height_m: f64,
    /// Rail head above the reflecting ground, m (default 0.15, ballast surface); `None`:
    /// free field.
    pub ground_below_rail_m: Option<f64>,
}

impl Default for RadiationParams {
    fn default() -> Self {
        Self {
            air_density_kg_m3: 1.2,
            speed_of_sound_m_s: 343.0,
            wheel_radius_m: 0.34,
            hub_radius_m: 0.115,
            tyre_width_m: 0.1,
            receiver_distance_m: 7.5,
            receiver_height_m: 1.2,
            ground_below_rail_m: Some(0.15),
        }
    }
}

/// One line of the sound spectrum.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SoundLine {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Sound power of the axial part, W.
    pub axial_power_w: f64,
    /// Sound power of the radial part, W.
    pub radial_power_w: f64,
    /// Mean-square sound pressure at the receiver, Pa².
    pub pressure_sq_pa2: f64,
}

/// A mode's share of the sound power.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ModeSound {
    /// Index of the mode in the wheel model.
    pub index: usize,
    /// Its natural frequency, Hz.
    pub frequency_hz: f64,
    /// Its sound power, W.
    pub power_w: f64,
}

/// Radiated sound over the analysis window.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sound {
    /// Total sound power, W.
    pub power_w: f64,
    /// Sound power level, dB re 1 pW.
    pub power_level_db: f64,
    /// Sound pressure level at the receiver, dB re 20 µPa.
    pub spl_db: f64,
    /// A-weighted sound pressure level at the receiver, dB(A) re 20 µPa.
    pub spl_dba: f64,
    /// Modes by falling sound power (those that radiate).
    pub modes: Vec<ModeSound>,
    /// The line spectrum.
    pub spectrum: Vec<SoundLine>,
}

/// Radiation efficiency of the axial part at ka.
pub fn axial_radiation_efficiency(ka: f64) -> f64 {
    let s = 8.0 * ka.powi(4) / (27.0 * PI * PI);
    s / (1.0 + s)
}

/// Radiation efficiency of the radial part at ka.
pub fn radial_radiation_efficiency(ka: f64) -> f64 {
    let k2 = ka * ka;
    k2 / (1.0 + k2)
}

/// Mean square of a velocity falling linearly from the rim (radius 1) to zero at `x_hub`,
/// over the annulus, relative to the rim value.
pub fn axial_profile_factor(x_hub: f64) -> f64 {
    let l = 1.0 - x_hub;
    2.0 * (l * l / 4.0 + x_hub * l / 3.0) / (1.0 - x_hub * x_hub)
}

/// `(A_ax, A_rad, c_n)` of every mode (see the module documentation).
fn amplitudes(modes: &[Mode]) -> Vec<(f64, f64, f64)> {
    modes
        .iter()
        .map(|m| {
            let partner = m.member.and_then(|mem| {
                modes.iter().find(|o| {
                    o.nodal_diameters == m.nodal_diameters
                        && o.family == m.family
                        && o.member.is_some_and(|x| x != mem)
                        && (o.frequency_hz - m.frequency_hz).abs()
                            <= wheel_modal::DEGENERATE_RELATIVE_TOLERANCE
                                * o.frequency_hz.max(m.frequency_hz)
                })
            });
            let pick = |d: usize| {
                let own = m.shape[d].abs();
                partner.map_or(own, |p| own.max(p.shape[d].abs()))
            };
            let c = if m.nodal_diameters == 0 { 1.0 } else { 0.5 };
            (pick(1), pick(2), c)
        })
        .collect()
}

impl RadiationParams {
    /// Checks every parameter against its range (done by [`Simulation::sound`]; callers may
    /// check first, before any simulation).
    pub fn check(&self) -> Result<()> {
        check_range(
            "radiation.air_density_kg_m3",
            self.air_density_kg_m3,
            0.0,
            false,
            100.0,
            "kg/m³",
        )?;
        check_range(
            "radiation.speed_of_sound_m_s",
            self.speed_of_sound_m_s,
            0.0,
            false,
            1e4,
            "m/s",
        )?;
        check_range(
            "radiation.wheel_radius_m",
            self.wheel_radius_m,
            0.0,
            false,
            5.0,
            "m",
        )?;
        check_range(
            "radiation.hub_radius_m",
            self.hub_radius_m,
            0.0,
            true,
            5.0,
            "m",
        )?;
        if self.hub_radius_m >= self.wheel_radius_m {
            return Err(invalid(
                "radiation.hub_radius_m",
                self.hub_radius_m,
                format!("below the wheel radius {} m", self.wheel_radius_m),
            ));
        }
        check_range(
            "radiation.tyre_width_m",
            self.tyre_width_m,
            0.0,
            false,
            5.0,
            "m",
        )?;
        check_range(
            "radiation.receiver_distance_m",
            self.receiver_distance_m,
            0.0,
            false,
            1e4,
            "m",
        )?;
        check_range(
            "radiation.receiver_height_m",
            self.receiver_height_m,
            -1e3,
            true,
            1e3,
            "m",
        )?;
        if let Some(g) = self.ground_below_rail_m {
            check_range("radiation.ground_below_rail_m", g, 0.0, true, 100.0, "m")?;
        }
        Ok(())
    }

    /// `(Σ D_ax/r², Σ D_rad/r²)` over the direct and (if any) reflected paths, 1/m².
    pub fn path_factors(&self) -> (f64, f64) {
        let d = self.receiver_distance_m;
        let g = self.ground_below_rail_m.unwrap_or(0.0);
        let (hs, hr) = (self.wheel_radius_m + g, self.receiver_height_m + g);
        let mut paths = vec![hr - hs];
        if self.ground_below_rail_m.is_some() {
            paths.push(hr + hs);
        }
        paths.iter().fold((0.0, 0.0), |(ax, ra), dz| {
            let r2 = d * d + dz * dz;
            (ax + 3.0 * d * d / r2 / r2, ra + 1.0 / r2)
        })
    }
}

impl Simulation {
    /// The sound radiated over the analysis window.
    pub fn sound(&self, params: &RadiationParams) -> Result<Sound> {
        params.check()?;
        let rho_c = params.air_density_kg_m3 * params.speed_of_sound_m_s;
        let a = params.wheel_radius_m;
        let s_ax = 2.0 * PI * (a * a - params.hub_radius_m.powi(2));
        let s_rad = 2.0 * PI * a * params.tyre_width_m;
        let eps = axial_profile_factor(params.hub_radius_m / a);
        let amps = amplitudes(&self.modes);
        let dt = self.modal_window.time_step_s;
        let mut lines: Vec<SoundLine> = Vec::new();
        // Per line: ρc σ_ax S_ax ε and ρc σ_rad S_rad (the product's leading factors, in the
        // order the per-mode term multiplies them).
        let mut factors: Vec<(f64, f64)> = Vec::new();
        let mut modes = Vec::new();
        let (g_ax, g_rad) = params.path_factors();
        let radiating: Vec<usize> = (0..self.modal_window.velocity.len())
            .filter(|&m| {
                let (aa, ar, _) = amps[m];
                !(aa == 0.0 && ar == 0.0) && self.modal_window.velocity[m].len() >= 2
            })
            .collect();
        // The modal spectra of a block on all threads, summed in mode order: the same sums
        // whatever the number of threads, and a bounded number of spectra held at once.
        for block in radiating.chunks(SPECTRA_PER_BLOCK) {
            let spectra: Vec<Vec<f64>> = block
                .par_iter()
                .map(|&m| mean_square_lines(&self.modal_window.velocity[m]))
                .collect();
            for (&m, mean_square) in block.iter().zip(&spectra) {
                if lines.is_empty() {
                    lines = line_frequencies(self.modal_window.velocity[m].len(), dt)
                        .iter()
                        .map(|&f| SoundLine {
                            frequency_hz: f,
                            axial_power_w: 0.0,
                            radial_power_w: 0.0,
                            pressure_sq_pa2: 0.0,
                        })
                        .collect();
                    factors = lines
                        .iter()
                        .map(|line| {
                            let ka = 2.0 * PI * line.frequency_hz * a / params.speed_of_sound_m_s;
                            (
                                rho_c * axial_radiation_efficiency(ka) * s_ax * eps,
                                rho_c * radial_radiation_efficiency(ka) * s_rad,
                            )
                        })
                        .collect();
                }
                let (aa, ar, c) = amps[m];
                let mut power = 0.0;
                for ((line, ms), (fa, fr)) in lines.iter_mut().zip(mean_square).zip(&factors) {
                    let wa = fa * c * aa * aa * ms;
                    let wr = fr * c * ar * ar * ms;
                    line.axial_power_w += wa;
                    line.radial_power_w += wr;
                    power += wa + wr;
                }
                modes.push(ModeSound {
                    index: m,
                    frequency_hz: self.modes[m].frequency_hz,
                    power_w: power,
                });
            }
        }
        for line in &mut lines {
            line.pressure_sq_pa2 =
                rho_c / (4.0 * PI) * (line.axial_power_w * g_ax + line.radial_power_w * g_rad);
        }
        modes.sort_by(|x, y| y.power_w.total_cmp(&x.power_w));
        modes.retain(|m| m.power_w > 0.0);
        let power_w: f64 = lines
            .iter()
            .map(|l| l.axial_power_w + l.radial_power_w)
            .sum();
        let p2: f64 = lines.iter().map(|l| l.pressure_sq_pa2).sum();
        let p2a: f64 = lines
            .iter()
            .filter(|l| l.frequency_hz > 0.0)
            .map(|l| l.pressure_sq_pa2 * 10f64.powf(a_weighting_db(l.frequency_hz) / 10.0))
            .sum();
        let db = |x: f64, r: f64| 10.0 * (x.max(1e-300) / r).log10();
        Ok(Sound {
            power_w,
            power_level_db: db(power_w, POWER_REFERENCE_W),
            spl_db: db(p2, PRESSURE_REFERENCE_PA * PRESSURE_REFERENCE_PA),
            spl_dba: db(p2a, PRESSURE_REFERENCE_PA * PRESSURE_REFERENCE_PA),
            modes,
            spectrum: lines,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radiation_efficiencies_have_the_exact_limits() {
        // Rigid disc, low ka: 8(ka)⁴/(27π²) (dipole with Lamb's added mass); → 1 above.
        for ka in [1e-3, 1e-2] {
            let s = axial_radiation_efficiency(ka);
            let expect = 8.0 * ka.powi(4) / (27.0 * PI * PI);
            assert!((s / expect - 1.0).abs() < 1e-6);
        }
        assert!((axial_radiation_efficiency(100.0) - 1.0).abs() < 1e-6);
        assert!((radial_radiation_efficiency(1e-3) / 1e-6 - 1.0).abs() < 1e-5);
        assert!((radial_radiation_efficiency(1e3) - 1.0).abs() < 1e-5);
    }

    #[test]
    fn profile_factor_matches_quadrature() {
        // ∫ ((r − r_h)/(1 − r_h))² 2r dr / (1 − r_h²) by the midpoint rule, 1e5 cells
        // (error O(1e-10)).
        for xh in [0.0, 0.34, 0.8] {
            let n = 100_000;
            let dr = (1.0 - xh) / n as f64;
            let q: f64 = (0..n)
                .map(|i| {
                    let r = xh + (i as f64 + 0.5) * dr;
                    ((r - xh) / (1.0 - xh)).powi(2) * 2.0 * r * dr
                })
                .sum::<f64>()
                / (1.0 - xh * xh);
            assert!((axial_profile_factor(xh) - q).abs() < 1e-9, "{xh}");
        }
        assert!((axial_profile_factor(0.0) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn free_field_monopole_follows_the_inverse_square_law() {
        // I = W/(4πr²) at r = 7.5 m, receiver at the source height.
        let p = RadiationParams {
            ground_below_rail_m: None,
            receiver_height_m: 0.34,
            ..RadiationParams::default()
        };
        let (ax, ra) = p.path_factors();
        assert!((ra - 1.0 / 56.25).abs() < 1e-15);
        assert!((ax - 3.0 / 56.25).abs() < 1e-15);
    }
}
