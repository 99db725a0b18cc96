//! The library's one error type: every fallible operation of plants, models, controllers,
//! configs and evaluation reports one of these, with the fields a caller needs to say what
//! was wrong (the service maps each variant to an HTTP status).

use thiserror::Error;

/// Everything that can go wrong in the library, with structured fields.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// An action, state or other vector had the wrong length.
    #[error("{what} has length {got}, expected {want}")]
    Shape {
        /// What the vector is ("action", "initial_state", ...).
        what: &'static str,
        /// The length received.
        got: usize,
        /// The length required.
        want: usize,
    },
    /// A vector held NaN or an infinity.
    #[error("{what}[{index}] is not finite ({value})")]
    NonFinite {
        /// What the vector is.
        what: &'static str,
        /// The first offending index.
        index: usize,
        /// The offending value, printed (NaN, inf, -inf).
        value: String,
    },
    /// An action component lies outside the action space and the plant rejects such actions.
    #[error("action[{index}] = {value} is outside [{low}, {high}] (action_bounds = \"reject\")")]
    ActionOutOfBounds {
        /// The first offending index.
        index: usize,
        /// The offending value.
        value: f64,
        /// Lower bound of that component.
        low: f64,
        /// Upper bound of that component.
        high: f64,
    },
    /// `step` was called when the episode cannot go on.
    #[error("the episode needs a reset: {reason}")]
    NeedsReset {
        /// Why: never reset, terminated, or truncated.
        reason: &'static str,
    },
    /// A configuration value or file was invalid.
    #[error("invalid config: {0}")]
    Config(String),
    /// A robot description (URDF) that cannot be used, with what is wrong.
    #[error("bad URDF: {0}")]
    Urdf(String),
    /// An unknown plant id.
    #[error("unknown plant '{0}' (see `mtlhrl plants`)")]
    UnknownPlant(String),
    /// An unknown controller name, or one that does not apply to the plant.
    #[error("unknown controller '{name}' for plant '{plant}'; available: {available}")]
    UnknownController {
        /// The name asked for.
        name: String,
        /// The plant it was asked for.
        plant: String,
        /// The names that would have worked.
        available: String,
    },
    /// An unknown training run id (the daemon's runs).
    #[error("no run '{0}' (deleted, or never submitted)")]
    UnknownRun(String),
    /// An unknown evaluation job id.
    #[error("no evaluation '{0}' (never submitted)")]
    UnknownEvaluation(String),
    /// The request does not fit the thing's current state (a finished run asked to stop, ...).
    #[error("{0}")]
    Conflict(String),
    /// The service holds as many queued requests of this kind as it takes (HTTP 429).
    #[error("{0}")]
    QueueFull(String),
    /// A numerical routine failed (singular matrix, no stabilizing solution, ...).
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// The service refused a request of the remote client, or could not be reached.
    #[error("remote: {code} (HTTP {status}): {message}")]
    Remote {
        /// HTTP status (0 when no reply came).
        status: u16,
        /// The service's error code.
        code: String,
        /// The service's message.
        message: String,
    },
    /// Reading or writing a file (checkpoint, replay buffer, plot, report, run log) failed:
    /// the operating system's error kept as the source.
    #[error("I/O error: {path}: {source}")]
    File {
        /// The file or directory (with what was being done to it, where that helps).
        path: String,
        /// What the operating system said.
        #[source]
        source: IoError,
    },
    /// Another exchange with the outside world failed: a child process, a serialization, a
    /// benchmark's peer.
    #[error("I/O error: {0}")]
    Io(String),
    /// A reset's `initial_state` lies outside what the plant admits (joint limits, the
    /// divergence bound).
    #[error("initial_state: {0}")]
    InitialState(String),
}

/// An operating system's I/O error, shared so that [`Error`] stays `Clone`; two are equal when
/// their kinds and messages are.
#[derive(Clone, Debug)]
pub struct IoError(pub std::sync::Arc<std::io::Error>);

impl std::fmt::Display for IoError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

impl std::error::Error for IoError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.0.source()
    }
}

impl PartialEq for IoError {
    fn eq(&self, other: &Self) -> bool {
        self.0.kind() == other.0.kind() && self.0.to_string() == other.0.to_string()
    }
}

/// The [`Error::File`] of an I/O error on `path` (`.map_err(io_at(&path))`).
pub fn io_at(path: &std::path::Path) -> impl Fn(std::io::Error) -> Error + '_ {
    move |e| io_on(path.display(), e)
}

/// The [`Error::File`] of an I/O error on `what` (a path and what was done to it).
pub fn io_on(what: impl std::fmt::Display, e: std::io::Error) -> Error {
    Error::File {
        path: what.to_string(),
        source: IoError(std::sync::Arc::new(e)),
    }
}

/// Shorthand for results with the library's error.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Checks that `values` has length `want` and holds only finite numbers.
pub fn check_vector(what: &'static str, values: &[f64], want: usize) -> Result<()> {
    if values.len() != want {
        return Err(Error::Shape {
            what,
            got: values.len(),
            want,
        });
    }
    match values.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(Error::NonFinite {
            what,
            index,
            value: values[index].to_string(),
        }),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_error_keeps_the_operating_system_s_error_as_its_source() {
        let read = std::fs::read("/nonexistent/mtlhrl/checkpoint").unwrap_err();
        let error = io_at(std::path::Path::new("/nonexistent/mtlhrl/checkpoint"))(read);
        assert_eq!(
            error.to_string(),
            "I/O error: /nonexistent/mtlhrl/checkpoint: No such file or directory (os error 2)"
        );
        let source = std::error::Error::source(&error).expect("a source");
        let io = source.downcast_ref::<IoError>().expect("the I/O error");
        assert_eq!(io.0.kind(), std::io::ErrorKind::NotFound);
        assert_eq!(error.clone(), error);
        let other = io_on(
            "elsewhere",
            std::io::Error::from(std::io::ErrorKind::NotFound),
        );
        assert_ne!(other, error);
    }
}
