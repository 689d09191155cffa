//! The SSP layer's error type: what can go wrong reading, writing and checking a system file.

use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Opening a component FMU or an archive failed (the importer's error, as it is).
    #[error(transparent)]
    Import(#[from] fmi_import::Error),
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// The system file is malformed or names something that is not there.
    #[error("{0}")]
    System(String),
    /// The caller asked for something the system does not have (an unknown component or
    /// parameter, a value that does not parse).
    #[error("{0}")]
    Usage(String),
    /// The system breaks a rule of SSP or FMI (the problems, one a line).
    #[error("{0}")]
    Validation(String),
}

impl Error {
    pub fn io(path: impl AsRef<Path>, source: std::io::Error) -> Error {
        Error::Io {
            path: path.as_ref().to_path_buf(),
            source,
        }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;
