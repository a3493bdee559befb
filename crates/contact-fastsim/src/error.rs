//! The one error type of this crate.

/// What went wrong in a contact computation. Every variant names the offending input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ContactError {
    /// A number outside its allowed range (or not finite).
    #[error("{field}: {value} is outside the allowed range {allowed}")]
    InvalidParameter {
        /// Name of the input, as in the file formats (e.g. `normal_force_n`).
        field: String,
        /// The value given.
        value: f64,
        /// The allowed range, with its unit.
        allowed: &'static str,
    },
    /// The two surfaces do not form a Hertzian ellipse (a relative curvature is not positive).
    #[error("{field}: relative curvature {value} 1/m is not positive: {reason}")]
    NotHertzian {
        /// The principal direction at fault (`geometry` in the rolling or transverse plane).
        field: String,
        /// The relative curvature (half the sum of both bodies' curvatures), 1/m.
        value: f64,
        /// What the user can change.
        reason: &'static str,
    },
    /// A quantity derived from valid inputs is not a finite positive number (an overflow or
    /// underflow of extreme but finite inputs); `input` names the input behind it.
    #[error("{input}: makes {quantity} = {value}, not a finite positive number")]
    Derived {
        /// The input (as in the file formats) the quantity is made from.
        input: &'static str,
        /// The derived quantity.
        quantity: &'static str,
        /// Its value.
        value: f64,
    },
    /// An iterative solution did not converge within its cap of steps.
    #[error("{what} did not converge in {iterations} iterations")]
    NotConverged {
        /// What was being solved, and from which input.
        what: &'static str,
        /// The cap reached.
        iterations: usize,
    },
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, ContactError>;

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(field: &str, value: f64, allowed: &'static str) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(invalid(field, value, allowed))
    }
}

/// Checks that `value` is finite.
pub(crate) fn finite(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(invalid(field, value, "(-inf, inf), finite"))
    }
}

/// Checks that a derived quantity is finite and strictly positive, naming its input.
pub(crate) fn derived(input: &'static str, quantity: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ContactError::Derived {
            input,
            quantity,
            value,
        })
    }
}

/// Builds an [`ContactError::InvalidParameter`].
pub(crate) fn invalid(field: &str, value: f64, allowed: &'static str) -> ContactError {
    ContactError::InvalidParameter {
        field: field.to_owned(),
        value,
        allowed,
    }
}
