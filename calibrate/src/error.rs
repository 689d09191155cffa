//! Calibration's error type: a config that does not hold, or a run, file or plot that failed.

use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    Import(#[from] fmi_import::Error),
    #[error(transparent)]
    Ssp(#[from] ssp::Error),
    #[error(transparent)]
    Cosim(#[from] cosim::Error),
    #[error(transparent)]
    Plot(#[from] plot::Error),
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// The config or an override is wrong (the message names the key and what was expected).
    #[error("{0}")]
    Usage(String),
    /// The fit could not be done (no usable evaluation, a measured file that does not fit).
    #[error("{0}")]
    System(String),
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
