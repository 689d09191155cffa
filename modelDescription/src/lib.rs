//! FMI 2.0 `modelDescription.xml`: types, writer, reader, GUID and validation; FMI 3.0 reading and
//! validation in [`fmi3_import`], and [`read`], which reads either standard.
//!
//! Validation: [`ModelDescription::validation`] and [`fmi3_import::Fmi3Description::validation`]
//! return a [`Validation`], whose [`Problem`]s are errors (a correct run is impossible: refuse)
//! or warnings (a rule of the standard broken without harm to a run: report and go on), each
//! naming the standard and section of its rule; [`Validation::refuses`] with `strict` refuses on
//! warnings too. [`ModelDescription::validate`] lists all of them, for callers that refuse on any.
//!
//! File layout: the serde types of the FMI 2.0 schema, one line per attribute (see `xml`), in
//! `elements` (the root, interfaces, units, type definitions) and `variables` (ScalarVariable and
//! its typed attributes, ModelStructure); reading, writing and the GUID here; the checks in their
//! own modules.
//!
//! The types follow the FMI 2.0 standard (section 2.2, "FMI Description Schema"); the doc comments quote
//! or paraphrase it. One set of serde types serves both directions: [`ModelDescription::to_xml`] writes,
//! [`ModelDescription::from_xml`] reads, and unknown elements (vendor annotations, ModelExchange) are
//! ignored on reading.
//!
//! [`ModelStructure::from_variables`] computes `<Outputs>` and `<InitialUnknowns>` by the standard's rules,
//! and [`guid_for`] hashes the interface, so that the GUID changes whenever the interface changes.
#![forbid(unsafe_code)]

#[macro_use]
mod xml;
mod any;
mod elements;
pub mod fmi3;
pub mod fmi3_import;
pub mod problem;
mod structure;
mod structure_checks;
pub mod text;
mod validate;
pub mod values;
mod variables;

use serde::Serialize;
use sha2::{Digest, Sha256};

pub use any::{Description, read};
pub use elements::*;
pub use problem::{Interface, Problem, Severity, Validation};
pub use structure::{OutputDependencies, default_initial, initial_unknown_indices};
pub use variables::*;

/// Errors of reading a modelDescription.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The XML does not parse into an FMI 2.0 model description.
    #[error("modelDescription.xml does not parse: {0}")]
    Parse(String),
    /// The file declares an FMI version this reader does not read (see [`Error::Fmi1`] and
    /// [`Error::Fmi3`] for the two it recognises).
    #[error("fmiVersion is \"{0}\", this reader supports \"2.0\" and \"3.0\"")]
    Version(String),
    /// An FMI 1.0 description (`fmiVersion="1.0"`).
    #[error("FMI 1.0 is not supported (fmiVersion=\"{0}\"): only FMI 2.0 and 3.0 are")]
    Fmi1(String),
    /// An FMI 3.0 description given to the FMI 2.0 reader [`ModelDescription::from_xml`]; read it
    /// with [`read`].
    #[error("this is an FMI 3.0 description (fmiVersion=\"{0}\"), not FMI 2.0")]
    Fmi3(String),
    /// The file is larger than a reader limit allows (see [`MAX_MODEL_DESCRIPTION_BYTES`] and
    /// [`MAX_ATTRIBUTES_PER_ELEMENT`]).
    #[error("modelDescription.xml refused: {0}")]
    Limit(String),
}

/// The largest modelDescription.xml [`ModelDescription::from_xml`] reads (64 MiB). FMI 2.0 sets no
/// limit; 64 MiB holds a few hundred thousand variables, and a larger file costs gigabytes to parse.
pub const MAX_MODEL_DESCRIPTION_BYTES: usize = 64 << 20;

/// The most attributes one element may carry (256). The FMI 2.0 schema defines at most 21 on any
/// element; the limit leaves room for vendor attributes and keeps the XML reader's duplicate-attribute
/// check (quadratic in the attributes of one element) cheap: 40 000 attributes on one element took
/// 13 s before this limit (issue 9, item 3).
pub const MAX_ATTRIBUTES_PER_ELEMENT: usize = 256;

/// Refuses a document past the reader's limits, in one linear pass over the XML that does not check
/// attributes for duplicates (the deserializer does that afterwards, on at most
/// [`MAX_ATTRIBUTES_PER_ELEMENT`] per element). Returns the `fmiVersion` attribute of the root
/// element, if it has one.
pub(crate) fn check_reader_limits(xml: &str) -> Result<Option<String>, Error> {
    if xml.len() > MAX_MODEL_DESCRIPTION_BYTES {
        return Err(Error::Limit(format!(
            "{} bytes, more than the limit of {MAX_MODEL_DESCRIPTION_BYTES} bytes",
            xml.len()
        )));
    }
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut version = None;
    let mut root = true;
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Start(element))
            | Ok(quick_xml::events::Event::Empty(element)) => {
                let count = element.attributes().with_checks(false).count();
                if count > MAX_ATTRIBUTES_PER_ELEMENT {
                    return Err(Error::Limit(format!(
                        "element <{}> at byte {} has {count} attributes, more than the limit of \
                         {MAX_ATTRIBUTES_PER_ELEMENT}",
                        String::from_utf8_lossy(element.name().as_ref()),
                        reader.buffer_position()
                    )));
                }
                if std::mem::take(&mut root) {
                    version = (element.attributes().with_checks(false).flatten())
                        .find(|a| a.key.as_ref() == b"fmiVersion")
                        .map(|a| String::from_utf8_lossy(&a.value).into_owned());
                }
            }
            Ok(quick_xml::events::Event::Eof) => return Ok(version),
            Ok(_) => {}
            // Malformed XML is reported by the deserializer, with its own message.
            Err(_) => return Ok(version),
        }
    }
}

/// The standard a `fmiVersion` names: Ok for "2.0" and FMI 3.0 ("3.0", "3.0.1", ...), the
/// error that names it otherwise.
pub(crate) fn standard_of(version: &str) -> Result<u8, Error> {
    match version.trim() {
        "2.0" => Ok(2),
        v if v.starts_with("1.") => Err(Error::Fmi1(v.into())),
        v if v == "3.0" || v.starts_with("3.0.") || v.starts_with("3.0-") => Ok(3),
        v => Err(Error::Version(v.into())),
    }
}

impl ModelDescription {
    /// Reads a modelDescription.xml.
    ///
    /// Refused with [`Error::Limit`]: a document larger than [`MAX_MODEL_DESCRIPTION_BYTES`] or an
    /// element with more than [`MAX_ATTRIBUTES_PER_ELEMENT`] attributes.
    pub fn from_xml(xml: &str) -> Result<ModelDescription, Error> {
        // The version first: an FMI 1.0 or 3.0 file fails the FMI 2.0 types with a message
        // about a missing field, not about its version.
        if let Some(version) = check_reader_limits(xml)?
            && standard_of(&version)? == 3
        {
            return Err(Error::Fmi3(version));
        }
        let md: ModelDescription =
            quick_xml::de::from_str(xml).map_err(|e| Error::Parse(e.to_string()))?;
        if md.fmi_version != "2.0" {
            return Err(Error::Version(md.fmi_version));
        }
        Ok(md)
    }

    /// Writes the modelDescription.xml (UTF-8, with XML declaration, indented by two spaces).
    pub fn to_xml(&self) -> String {
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::new(&mut body);
        ser.indent(' ', 2);
        self.serialize(ser)
            .expect("a ModelDescription always serializes");
        format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
    }

    /// The variable with this name.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables.iter().find(|v| v.name == name)
    }

    /// The variable of this base type and value reference.
    pub fn variable_by_reference(
        &self,
        base: BaseType,
        value_reference: u32,
    ) -> Option<&ScalarVariable> {
        self.model_variables
            .iter()
            .find(|v| v.value.base_type() == base && v.value_reference == value_reference)
    }

    /// Every problem the standard's rules find in this description, errors and warnings (empty:
    /// valid). For an importer that refuses on every problem (the exporter's own check, `fmu-pack`,
    /// `--strict`); an importer that runs with warnings uses [`ModelDescription::validation`].
    pub fn validate(&self) -> Vec<Problem> {
        validate::validate(self, None)
    }

    /// The problems for an importer that means to use `mode` (None: whichever interface the
    /// description offers), split into errors and warnings (see [`Validation::refuses`]).
    ///
    /// With a mode, its missing interface element is an error, and a `<Derivatives>` that cannot
    /// be mapped onto the continuous states is an error for Model Exchange and a warning for
    /// Co-Simulation. The GUID against the binary, and the binary for the platform, are the
    /// importer's to check.
    pub fn validation(&self, mode: Option<Interface>) -> Validation {
        Validation {
            problems: validate::validate(self, mode),
        }
    }
}

/// The GUID of an interface: a SHA-256 over everything a tool can see of it (model identifier, units,
/// types, variables), printed in the 8-4-4-4-12 form. It changes whenever the interface changes.
pub fn guid_for(model_identifier: &str, md: &ModelDescription) -> String {
    let mut canonical = md.clone();
    canonical.guid = String::new();
    canonical.generation_tool = None;
    canonical.description = None;
    guid_from_text(model_identifier, &canonical.to_xml())
}

/// The GUID form of a SHA-256 over the model identifier and a canonical description text.
pub(crate) fn guid_from_text(model_identifier: &str, canonical_xml: &str) -> String {
    let mut hasher = Sha256::new();
    hasher.update(model_identifier.as_bytes());
    hasher.update(canonical_xml.as_bytes());
    let digest = hasher.finalize();
    let hex: String = digest.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

#[cfg(test)]
mod tests;
