//! A model's FMU interface, without the C ABI: the variable table ([`InterfaceBuilder`] builds an
//! [`Interface`]), the values the glue keeps for it ([`Values`] and the typed handles), the model
//! traits the glue drives ([`CoSimModel`], [`ModelExchange`]), the errors and the context a model
//! sees, and the parameter-table glue ([`parameters`]).
//!
//! Nothing here knows `fmi2*` or `fmi3*` symbols: `fmi2-export` exports a model of these traits as
//! an FMU (and re-exports this crate's items, so FMU crates name them from there); a program that
//! only needs the table, such as the DCP rig emulator, depends on this crate alone.
//!
//! File layout: [`Interface`] in `interface`, [`InterfaceBuilder`] in `builder`, the unit catalogue
//! in `units`, the traits in `model`, [`ModelError`] in `error`, [`Context`] in `context`.
#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]

mod builder;
mod context;
mod error;
mod interface;
mod model;
pub mod parameters;
mod units;

pub use builder::{InterfaceBuilder, RealAttributes, STANDARD_LOG_CATEGORIES};
pub use context::{Context, LogCategory, WARNING_CATEGORY};
pub use error::{ModelError, ModelStatus};
pub use interface::Interface;
pub use model::{CoSimModel, DEFAULT_MAX_COMMUNICATION_STEP, EventUpdate, ModelExchange};
pub use model_description;
pub use model_description::values::{BoolVar, IntVar, RealVar, StrVar, Values};
pub use units::si_unit;
