//! The one error type of this crate.

/// What went wrong while setting up or running a time-domain simulation.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TimeError {
    /// A parameter outside its allowed range.
    #[error("{field}: {value} is not allowed; allowed: {allowed}")]
    Invalid {
        /// Name of the parameter (e.g. `duration_s`).
        field: String,
        /// The value given, as text.
        value: String,
        /// The allowed range, with its unit.
        allowed: String,
    },
    /// The case could not be prepared by the loop crate.
    #[error("{0}")]
    Loop(#[from] squeal_loop::LoopError),
    /// A contact computation failed during the integration.
    #[error("contacts[{contact}] at t = {time_s} s: {cause}")]
    Contact {
        /// Scenario index of the contact.
        contact: usize,
        /// Simulated time, s.
        time_s: f64,
        /// The contact crate's error.
        cause: contact_fastsim::ContactError,
    },
    /// The rail mobility could not be evaluated.
    #[error("track: {0}")]
    Track(#[from] track_mobility::TrackError),
    /// The implicit contact equations of one step did not converge.
    #[error(
        "the contact forces did not converge at t = {time_s} s after {iterations} iterations \
         (last correction {correction:e} of the force scale, allowed {tolerance:e}); use a \
         smaller time_step_s"
    )]
    NoConvergence {
        /// Simulated time, s.
        time_s: f64,
        /// Iterations made.
        iterations: usize,
        /// Last scaled correction.
        correction: f64,
        /// The tolerance.
        tolerance: f64,
    },
    /// The caller stopped the simulation (its progress callback returned `false`).
    #[error("the simulation was stopped at t = {time_s} s")]
    Stopped {
        /// Simulated time reached, s.
        time_s: f64,
    },
    /// A feature of the case that the time-domain model does not support.
    #[error("{field}: {message}")]
    Unsupported {
        /// The input at fault.
        field: String,
        /// What is not supported and what to do.
        message: String,
    },
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, TimeError>;

use squeal_loop::scenario::Compact;

pub(crate) fn invalid(
    field: impl Into<String>,
    value: impl std::fmt::Display,
    allowed: impl Into<String>,
) -> TimeError {
    TimeError::Invalid {
        field: field.into(),
        value: value.to_string(),
        allowed: allowed.into(),
    }
}

/// Checks `lo < value <= hi` (or `lo <= value` when `inclusive_lo`), finite.
pub(crate) fn check_range(
    field: &str,
    value: f64,
    lo: f64,
    inclusive_lo: bool,
    hi: f64,
    unit: &str,
) -> Result<f64> {
    let above = if inclusive_lo {
        value >= lo
    } else {
        value > lo
    };
    if value.is_finite() && above && value <= hi {
        Ok(value)
    } else {
        let open = if inclusive_lo { "[" } else { "(" };
        let (lo, hi) = (Compact(lo), Compact(hi));
        Err(invalid(
            field,
            Compact(value),
            format!("{open}{lo}, {hi}] {unit}"),
        ))
    }
}
