//! The entry point that reads either standard: [`read`] looks at `fmiVersion` first and hands
//! the file to the FMI 2.0 or the FMI 3.0 reader, so that an FMI 1.0 file is refused as such and
//! an FMI 3.0 file is not read as a broken FMI 2.0 one.

use crate::fmi3_import::Fmi3Description;
use crate::problem::{Interface, Validation};
use crate::{Error, ModelDescription};

/// A model description of either standard.
#[derive(Debug, PartialEq)]
pub enum Description {
    /// FMI 2.0.
    Fmi2(Box<ModelDescription>),
    /// FMI 3.0.
    Fmi3(Box<Fmi3Description>),
}

/// Reads a modelDescription.xml of FMI 2.0 or 3.0. Refused: FMI 1.0 ([`Error::Fmi1`], "FMI 1.0
/// is not supported"), any other version ([`Error::Version`]), XML that does not parse
/// ([`Error::Parse`]), a file past the reader's limits ([`Error::Limit`]).
pub fn read(xml: &str) -> Result<Description, Error> {
    let version = crate::check_reader_limits(xml)?;
    match version.as_deref().map(crate::standard_of).transpose()? {
        Some(3) => Ok(Description::Fmi3(Box::new(Fmi3Description::from_xml(xml)?))),
        // FMI 2.0, or no fmiVersion (which the FMI 2.0 reader reports as a parse error).
        _ => Ok(Description::Fmi2(Box::new(ModelDescription::from_xml(
            xml,
        )?))),
    }
}

impl Description {
    /// "2.0" or "3.0": the standard, as the file names it.
    pub fn fmi_version(&self) -> &str {
        match self {
            Description::Fmi2(md) => &md.fmi_version,
            Description::Fmi3(md) => &md.fmi_version,
        }
    }

    /// The name of the model.
    pub fn model_name(&self) -> &str {
        match self {
            Description::Fmi2(md) => &md.model_name,
            Description::Fmi3(md) => &md.model_name,
        }
    }

    /// The GUID (FMI 2.0) or instantiation token (FMI 3.0) the importer passes to the binary.
    pub fn instantiation_token(&self) -> &str {
        match self {
            Description::Fmi2(md) => &md.guid,
            Description::Fmi3(md) => &md.instantiation_token,
        }
    }

    /// The model identifier of an interface the description declares.
    pub fn model_identifier(&self, interface: Interface) -> Option<&str> {
        match (self, interface) {
            (Description::Fmi3(md), _) => md.model_identifier(interface),
            (Description::Fmi2(md), Interface::ModelExchange) => md
                .model_exchange
                .as_ref()
                .map(|m| m.model_identifier.as_str()),
            (Description::Fmi2(md), Interface::CoSimulation) => md
                .co_simulation
                .as_ref()
                .map(|c| c.model_identifier.as_str()),
            (Description::Fmi2(_), Interface::ScheduledExecution) => None,
        }
    }

    /// The problems by the rules of its own standard, for `mode` (None: whichever interface the
    /// description offers); see [`Validation::refuses`].
    pub fn validation(&self, mode: Option<Interface>) -> Validation {
        match self {
            Description::Fmi2(md) => md.validation(mode),
            Description::Fmi3(md) => md.validation(mode),
        }
    }
}
