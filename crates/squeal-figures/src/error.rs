//! The one error type of the crate: what was wrong with a figure's input, or what failed
//! while drawing or writing it.

use std::path::PathBuf;

/// Why a figure was not written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The input was rejected before anything was drawn. The message names the field, the
    /// index, the value and what is allowed, e.g. `markers[0].x = 0: needs a value > 0 on a
    /// logarithmic axis`.
    #[error("{0}")]
    Invalid(String),
    /// plotters failed while drawing (its backend-generic errors are not `'static` in
    /// generic code, so they are carried as text).
    #[error("drawing {what}: {message}")]
    Draw {
        /// The part of the figure being drawn.
        what: String,
        /// plotters' message.
        message: String,
    },
    /// A finished SVG could not be written.
    #[error("writing {}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// What the file system said.
        #[source]
        source: std::io::Error,
    },
    /// A PNG could not be encoded or written (plotters' bitmap backend reports both as one
    /// error, carried as text).
    #[error("writing {}: {message}", path.display())]
    Png {
        /// The file.
        path: PathBuf,
        /// plotters' message.
        message: String,
    },
    /// The font compiled into the crate is not a TrueType font plotters can use.
    #[error(
        "the embedded font assets/fonts/DejaVuSans.ttf ({bytes} bytes) is not a valid TrueType file"
    )]
    Font {
        /// Size of the embedded font file.
        bytes: usize,
    },
}

/// The crate's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Returns an [`Error::Invalid`] with a formatted message from the enclosing function.
macro_rules! reject {
    ($($arg:tt)*) => {
        return Err($crate::Error::Invalid(format!($($arg)*)))
    };
}
pub(crate) use reject;
