//! The plots' error type.

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A plot could not be drawn or written (the message names the file).
    #[error("{0}")]
    Draw(String),
}

pub type Result<T, E = Error> = std::result::Result<T, E>;
