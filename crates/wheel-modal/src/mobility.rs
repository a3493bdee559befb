//! Modal synthesis of the 6x6 mobility at point 0.
//!
//! With mass-normalised modes and `exp(+i w t)` (docs/design.md), a unit force `F_j` at point 0
//! drives mode m as `q_m'' + 2 zeta_m w_m q_m' + w_m^2 q_m = phi_jm F_j`, so the velocity
//! `i w phi_im q_m` gives
//! ```text
//! Y_ij(w) = sum_m i w phi_im phi_jm / (w_m^2 - w^2 + 2 i zeta_m w_m w)  [+ i w C_ij]
//! ```
//! (the modal FRF with viscous modal damping, e.g. D. J. Ewins, Modal Testing: Theory,
//! Practice and Application, 2nd ed., 2000, multiplied by i w for velocity; C the optional
//! residual flexibility). Each modal term has `Re = 2 zeta_m w_m w^2 phi^2 / |d|^2 >= 0`:
//! the wheel is passive and Y symmetric (reciprocal).

use num_complex::Complex64;
use squeal_frames::Mat6;

use crate::{WheelModalError, WheelModel};

/// `2 pi`: Hz to rad/s.
pub(crate) const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// The modal factor `i w / (w_m^2 - w^2 + 2 i zeta_m w_m w)` (s/kg per unit shape
/// product), as (re, im). Its denominator vanishes only at `w = w_m` with `zeta_m = 0`.
#[inline(always)]
pub(crate) fn modal_factor(omega: f64, omega_m: f64, two_zeta_omega_m: f64) -> (f64, f64) {
    let a = omega_m * omega_m - omega * omega;
    let b = two_zeta_omega_m * omega;
    // i w (a - i b) / (a^2 + b^2), one division
    let s = omega / (a * a + b * b);
    (b * s, a * s)
}

/// Largest angular frequency accepted, rad/s (about 160 MHz): far above any wheel mode,
/// and small enough that no intermediate of [`modal_factor`] overflows for the value ranges
/// a model may hold (frequencies up to 1e8 Hz, shapes up to 1e6).
pub const MAX_OMEGA_RAD_S: f64 = 1e9;

/// Checks a frequency argument (rad/s): finite and `|w| <= MAX_OMEGA_RAD_S`. Negative
/// frequencies are allowed and give the complex conjugate, `Y(-w) = conj(Y(w))`.
pub(crate) fn check_omega(omega: f64) -> Result<(), WheelModalError> {
    if omega.is_finite() && omega.abs() <= MAX_OMEGA_RAD_S {
        Ok(())
    } else {
        Err(WheelModalError::Argument {
            field: "omega_rad_s",
            value: omega,
            allowed: "a finite angular frequency with |omega| <= 1e9 rad/s",
        })
    }
}

/// The error for a non-finite mobility at an accepted frequency: with the ranges checked on
/// the model and on `omega`, that happens only where `omega` hits the pole of an undamped
/// mode (the modal denominator is exactly zero).
pub(crate) fn undamped_resonance(model: &WheelModel, omega: f64) -> WheelModalError {
    let pole = model.modes().iter().enumerate().find(|(_, m)| {
        let wm = TWO_PI * m.frequency_hz;
        let (hr, hi) = modal_factor(omega, wm, 2.0 * m.damping_ratio * wm);
        !(hr.is_finite() && hi.is_finite())
    });
    match pole {
        Some((mode, m)) => WheelModalError::UndampedResonance {
            omega_rad_s: omega,
            mode,
            frequency_hz: m.frequency_hz,
            damping_ratio: m.damping_ratio,
        },
        None => WheelModalError::Argument {
            field: "omega_rad_s",
            value: omega,
            allowed: "a frequency at which the mobility is finite",
        },
    }
}

/// The modes of a model prepared for evaluating the 6x6 mobility at point 0 (natural
/// frequencies converted to rad/s once).
///
/// This is the plain, readable evaluation (one complex term per mode and entry); the
/// contact-point evaluation [`crate::ContactModes`] is the fast one and is tested against it.
#[derive(Debug, Clone)]
pub struct PointMobility {
    model: WheelModel,
    omega_m: Vec<f64>,
    two_zeta_omega_m: Vec<f64>,
}

impl PointMobility {
    /// Prepares the model.
    pub fn new(model: &WheelModel) -> Self {
        let omega_m: Vec<f64> = model
            .modes()
            .iter()
            .map(|m| TWO_PI * m.frequency_hz)
            .collect();
        let two_zeta_omega_m = model
            .modes()
            .iter()
            .zip(&omega_m)
            .map(|(m, w)| 2.0 * m.damping_ratio * w)
            .collect();
        Self {
            model: model.clone(),
            omega_m,
            two_zeta_omega_m,
        }
    }

    /// The model this was prepared from.
    pub fn model(&self) -> &WheelModel {
        &self.model
    }

    /// `Y(w)` at point 0, rows and columns `ux uy uz rx ry rz`; units m/(N s), 1/(N s),
    /// rad/(N s) and rad/(N m s) as the row/column DOFs dictate. `omega_rad_s` in rad/s.
    pub fn at(&self, omega_rad_s: f64) -> Result<Mat6<Complex64>, WheelModalError> {
        check_omega(omega_rad_s)?;
        let w = omega_rad_s;
        let mut y = [[Complex64::new(0.0, 0.0); 6]; 6];
        for (m, mode) in self.model.modes().iter().enumerate() {
            let (hr, hi) = modal_factor(w, self.omega_m[m], self.two_zeta_omega_m[m]);
            let h = Complex64::new(hr, hi);
            let phi = &mode.shape;
            for i in 0..6 {
                for j in 0..6 {
                    y[i][j] += h * (phi[i] * phi[j]);
                }
            }
        }
        if let Some(c) = self.model.residual_flexibility() {
            for i in 0..6 {
                for j in 0..6 {
                    y[i][j] += Complex64::new(0.0, w * c[i][j]);
                }
            }
        }
        if y.iter().flatten().all(|v| v.is_finite()) {
            Ok(y)
        } else {
            Err(undamped_resonance(&self.model, w))
        }
    }

    /// [`PointMobility::at`] on a grid of angular frequencies (rad/s).
    pub fn on_grid(&self, omegas_rad_s: &[f64]) -> Result<Vec<Mat6<Complex64>>, WheelModalError> {
        omegas_rad_s.iter().map(|&w| self.at(w)).collect()
    }
}
