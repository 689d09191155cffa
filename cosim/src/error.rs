//! The engine's error type: what can go wrong building, running and recording a co-simulation.

use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// An FMU could not be opened, or one of its calls failed or returned fmi2Discard.
    #[error(transparent)]
    Import(#[from] fmi_import::Error),
    /// The system file could not be read or is not valid.
    #[error(transparent)]
    Ssp(#[from] ssp::Error),
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// The system cannot be simulated as given (an algebraic loop, a connection of mismatched
    /// types, results that do not fit together).
    #[error("{0}")]
    System(String),
    /// The caller asked for something the run cannot do (an unknown variable, an invalid option).
    #[error("{0}")]
    Usage(String),
    /// The stop flag ([`crate::interrupt::request`]) asked the run to stop.
    #[error("interrupted")]
    Interrupted,
}

impl Error {
    pub fn io(path: impl AsRef<Path>, source: std::io::Error) -> Error {
        Error::Io {
            path: path.as_ref().to_path_buf(),
            source,
        }
    }

    /// Whether a component ended the simulation itself ([`fmi_import::Error::Terminated`]).
    pub fn is_terminated(&self) -> bool {
        matches!(self, Error::Import(fmi_import::Error::Terminated { .. }))
    }

    /// Whether this is an FMU's fmi2Discard (the step was not done; the last good state stands).
    pub fn is_discard(&self) -> bool {
        matches!(self, Error::Import(fmi_import::Error::Discard { .. }))
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;
