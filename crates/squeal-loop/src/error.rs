//! The one error type of this crate.

/// What went wrong while reading a scenario or running the loop.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum LoopError {
    /// An input outside its allowed range, an unknown key, or a malformed file. `path` is the
    /// JSON path of the offending value (e.g. `contacts[1].normal_force_kn`).
    #[error("{path}: {message}")]
    Invalid {
        /// JSON path of the offending value.
        path: String,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// A contact computation failed (e.g. surfaces that do not form a Hertz ellipse).
    #[error("{path}: {cause}")]
    Contact {
        /// JSON path of the contact.
        path: String,
        /// The contact crate's error (shown in this error's message, so not chained again).
        cause: contact_fastsim::ContactError,
    },
    /// The wheel's modal model could not be read, edited or evaluated.
    #[error("{path}: {source}")]
    Wheel {
        /// Where in the scenario (e.g. `wheel.modal_model`, `wheel.damping_multipliers[0]`).
        path: String,
        /// The wheel crate's error.
        #[source]
        source: wheel_modal::WheelModalError,
    },
    /// The track's rail mobility could not be built or evaluated.
    #[error("track: {source}")]
    Track {
        /// The track crate's error.
        #[from]
        source: track_mobility::TrackError,
    },
    /// A run was stopped before all its cases were done ([`crate::Study::run_while`]).
    #[error("cases: the run was stopped before its {cases} cases were done")]
    Stopped {
        /// The number of cases the run was to do.
        cases: usize,
    },
    /// A file could not be read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, LoopError>;

/// `map_err` adaptor: the wheel crate's error at `path` of the scenario.
pub(crate) fn wheel_error(
    path: impl Into<String>,
) -> impl FnOnce(wheel_modal::WheelModalError) -> LoopError {
    let path = path.into();
    move |source| LoopError::Wheel { path, source }
}

pub(crate) fn invalid(path: impl Into<String>, message: impl Into<String>) -> LoopError {
    LoopError::Invalid {
        path: path.into(),
        message: message.into(),
    }
}
