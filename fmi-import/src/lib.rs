//! FMI 2.0 Co-Simulation and Model Exchange importer: opens an `.fmu`, loads its shared library, and gives safe,
//! typed instances. All of pamsim's `unsafe` lives in this module.

pub mod archive;
mod call;
pub mod component;
pub mod error;
pub mod fmi3;
mod instance;
pub mod logging;
mod me;
mod me_step;
pub mod user_file;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

use fmi_sys::fmi2::Fmi2Binding;
use model_description::{
    BaseType, Description, Interface, ModelDescription, ScalarVariable, Validation,
};

pub use archive::{ExtractLimits, TempFolder, remove_temp_root, set_temp_root, temp_root};
pub use call::{Fmi2Call, set_call_timeout};
pub use component::{Access, AnyFmu, Component};
pub use error::{Error, Result, Status};
pub use fmi3::{Element, Fmu3, Fmu3State, Instance3};
pub use instance::{FmuState, Instance};
pub use logging::warning_count;
pub use me::{EventInfo, Mode};
pub use me_step::MeSettings;

/// A typed value of an FMI 2.0 variable (Enumeration values are Integers).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    /// Parses the text of a start value or parameter for a variable of `base_type`.
    pub fn parse(base_type: BaseType, text: &str) -> Result<Value> {
        let text = text.trim();
        let bad = || Error::Usage(format!("`{text}` is not a valid {base_type:?} value"));
        Ok(match base_type {
            BaseType::Real => Value::Real(text.parse().map_err(|_| bad())?),
            BaseType::Integer => Value::Integer(text.parse().map_err(|_| bad())?),
            BaseType::Boolean => Value::Boolean(match text {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => return Err(bad()),
            }),
            BaseType::String => Value::String(text.to_string()),
        })
    }

    /// The value as a number for results: Boolean 0/1, String NaN.
    pub fn as_f64(&self) -> f64 {
        match self {
            Value::Real(v) => *v,
            Value::Integer(v) => f64::from(*v),
            Value::Boolean(v) => f64::from(u8::from(*v)),
            Value::String(_) => f64::NAN,
        }
    }
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Real(v) => write!(f, "{v:?}"),
            Value::Integer(v) => write!(f, "{v}"),
            Value::Boolean(v) => write!(f, "{v}"),
            Value::String(v) => f.write_str(v),
        }
    }
}

/// The functions pamsim calls on every Co-Simulation FMU; an FMU lacking one is refused at load.
const REQUIRED_FUNCTIONS: &[&str] = &[
    "fmi2GetVersion",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
];

/// The Co-Simulation function, required when the FMU declares Co-Simulation.
const CO_SIMULATION_FUNCTIONS: &[&str] = &["fmi2DoStep"];

/// The Model Exchange functions, required when an instance of that interface is made.
pub(crate) const MODEL_EXCHANGE_FUNCTIONS: &[&str] = &[
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

pub(crate) struct FmuInner {
    // Field order is drop order: the library is closed before its folder is removed.
    pub(crate) binding: Fmi2Binding,
    pub(crate) description: ModelDescription,
    pub(crate) resource_uri: String,
    pub(crate) archive_path: PathBuf,
    pub(crate) library_path: PathBuf,
    pub(crate) dir: TempFolder,
}

/// An opened FMU: extracted archive, parsed model description and loaded library.
/// Cheap to clone; every instance keeps the library loaded.
#[derive(Clone)]
pub struct Fmu {
    pub(crate) inner: Arc<FmuInner>,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu")
            .field("archive", &self.inner.archive_path)
            .field("model", &self.inner.description.model_name)
            .finish()
    }
}

/// Reads and parses `modelDescription.xml` from an extracted FMU folder and applies the
/// `model-description` validation for Co-Simulation (Model Exchange for an FMU without
/// Co-Simulation): the errors (or, with [`set_strict`], every
/// problem) are listed in one [`Error::Validation`]; the warnings are logged once per FMU
/// ([`report_warnings`]).
pub fn read_model_description(archive_path: &Path, folder: &Path) -> Result<ModelDescription> {
    let description = read_model_description_unchecked(archive_path, folder)?;
    let interface = if description.co_simulation.is_some() {
        Interface::CoSimulation
    } else {
        Interface::ModelExchange
    };
    checked(archive_path, &description.validation(Some(interface)))?;
    Ok(description)
}

static STRICT: AtomicBool = AtomicBool::new(false);

/// Whether warnings of the validation refuse an FMU too (`pamsim run --strict`); off by default.
pub fn set_strict(strict: bool) {
    STRICT.store(strict, Ordering::Relaxed);
}

/// See [`set_strict`].
pub fn strict() -> bool {
    STRICT.load(Ordering::Relaxed)
}

/// Refuses the FMU named `archive_path` if `validation` refuses it (errors; every problem when
/// [`strict`]), one line per problem; otherwise logs its warnings once.
pub fn checked(archive_path: &Path, validation: &Validation) -> Result<()> {
    let strict = strict();
    let refusals: Vec<String> = validation
        .refusals(strict)
        .map(|p| format!("{}: {p}", p.severity))
        .collect();
    if !refusals.is_empty() {
        return Err(Error::Validation(format!(
            "{}: modelDescription.xml: {} problem(s):\n  {}",
            archive_path.display(),
            refusals.len(),
            refusals.join("\n  ")
        )));
    }
    report_warnings(archive_path, validation);
    Ok(())
}

/// Whether the warnings of the FMU at `archive_path` are still to be reported (true once, then
/// false): `pamsim validate` prints them itself and calls this before it opens the FMU.
pub fn first_report(archive_path: &Path) -> bool {
    static REPORTED: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
    let mut reported = REPORTED.lock().unwrap_or_else(|e| e.into_inner());
    if reported.iter().any(|p| p == archive_path) {
        return false;
    }
    reported.push(archive_path.to_path_buf());
    true
}

/// Logs the warnings of `validation` (`warning: FMU: location: message (section)`), once per FMU
/// path for the life of the process: an FMU opened for every run of a sweep is reported once.
pub fn report_warnings(archive_path: &Path, validation: &Validation) {
    if validation.warnings().next().is_none() {
        return;
    }
    if !first_report(archive_path) {
        return;
    }
    for problem in validation.warnings() {
        log::warn!(target: "pamsim::validation", "{}: modelDescription.xml: {problem}", archive_path.display());
    }
}

/// Reads and parses `modelDescription.xml` from an extracted FMU folder, without the validation.
pub fn read_model_description_unchecked(
    archive_path: &Path,
    folder: &Path,
) -> Result<ModelDescription> {
    let xml = read_description_text(archive_path, folder)?;
    ModelDescription::from_xml(&xml).map_err(|e| Error::ModelDescription {
        path: archive_path.to_path_buf(),
        reason: e.to_string(),
    })
}

/// Reads `modelDescription.xml` of either standard (FMI 2.0 or 3.0; FMI 1.0 is refused as
/// "FMI 1.0 is not supported") from an extracted FMU folder, without the validation.
pub fn read_description_unchecked(archive_path: &Path, folder: &Path) -> Result<Description> {
    let xml = read_description_text(archive_path, folder)?;
    model_description::read(&xml).map_err(|e| Error::ModelDescription {
        path: archive_path.to_path_buf(),
        reason: e.to_string(),
    })
}

/// [`read_description_unchecked`] of an `.fmu` (extracted to a temporary folder, nothing loaded).
pub fn read_description_from_fmu_unchecked(path: &Path) -> Result<Description> {
    let dir = archive::extract_to_temp(path, ExtractLimits::default())?;
    read_description_unchecked(path, dir.path())
}

/// The text of `modelDescription.xml` in `folder`, at most
/// [`model_description::MAX_MODEL_DESCRIPTION_BYTES`].
fn read_description_text(archive_path: &Path, folder: &Path) -> Result<String> {
    let xml_path = folder.join("modelDescription.xml");
    let refuse = |reason: String| Error::ModelDescription {
        path: archive_path.to_path_buf(),
        reason,
    };
    let size = std::fs::metadata(&xml_path)
        .map_err(|e| refuse(format!("cannot be read: {e}")))?
        .len();
    if size > model_description::MAX_MODEL_DESCRIPTION_BYTES as u64 {
        return Err(refuse(format!(
            "{size} bytes, more than the limit of {} bytes",
            model_description::MAX_MODEL_DESCRIPTION_BYTES
        )));
    }
    let xml =
        std::fs::read_to_string(&xml_path).map_err(|e| refuse(format!("cannot be read: {e}")))?;
    user_file::refuse_doctype(&xml).map_err(refuse)?;
    Ok(xml)
}

/// Reads the model description of an `.fmu` without loading its library (validated, see
/// [`read_model_description`]). An FMI 3.0 FMU gives its scalar view ([`fmi3::view`]), validated
/// by FMI 3.0's rules.
pub fn read_model_description_from_fmu(path: &Path) -> Result<ModelDescription> {
    let dir = archive::extract_to_temp(path, ExtractLimits::default())?;
    match read_description_unchecked(path, dir.path())? {
        Description::Fmi3(description) => {
            let interface = fmi3::validation_interface(&description);
            checked(path, &description.validation(Some(interface)))?;
            fmi3_view(path, &description)
        }
        Description::Fmi2(_) => read_model_description(path, dir.path()),
    }
}

/// The scalar view of an FMI 3.0 description, or the error naming the FMU.
fn fmi3_view(
    path: &Path,
    description: &model_description::fmi3_import::Fmi3Description,
) -> Result<ModelDescription> {
    fmi3::view::scalar_view(description)
        .map(|(view, _)| view)
        .map_err(|reason| Error::ModelDescription {
            path: path.to_path_buf(),
            reason,
        })
}

/// [`read_model_description_from_fmu`] without the validation (for `pamsim validate`, which lists
/// the problems itself).
pub fn read_model_description_from_fmu_unchecked(path: &Path) -> Result<ModelDescription> {
    let dir = archive::extract_to_temp(path, ExtractLimits::default())?;
    read_model_description_unchecked(path, dir.path())
}

/// The text of `modelDescription.xml` read straight from the `.fmu` archive at `path` (nothing
/// extracted), at most [`model_description::MAX_MODEL_DESCRIPTION_BYTES`].
pub(crate) fn archive_description_text(path: &Path) -> Result<String> {
    use std::io::Read;
    let refuse = |reason: String| Error::ModelDescription {
        path: path.to_path_buf(),
        reason,
    };
    let file = archive::open_regular_file(path)?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| Error::Archive {
        path: path.to_path_buf(),
        reason: format!("not a zip archive: {e}"),
    })?;
    let entry = zip
        .by_name("modelDescription.xml")
        .map_err(|e| refuse(format!("cannot be read: {e}")))?;
    let limit = model_description::MAX_MODEL_DESCRIPTION_BYTES as u64;
    let mut xml = String::new();
    entry
        .take(limit + 1)
        .read_to_string(&mut xml)
        .map_err(|e| refuse(format!("cannot be read: {e}")))?;
    if xml.len() as u64 > limit {
        return Err(refuse(format!("more than the limit of {limit} bytes")));
    }
    user_file::refuse_doctype(&xml).map_err(refuse)?;
    Ok(xml)
}

/// Reads `modelDescription.xml` straight from the `.fmu` archive at `path` (nothing extracted), at
/// most [`model_description::MAX_MODEL_DESCRIPTION_BYTES`]; not validated. An FMI 3.0
/// description gives its scalar view ([`fmi3::view`]).
pub fn read_model_description_from_archive(path: &Path) -> Result<ModelDescription> {
    let xml = archive_description_text(path)?;
    let refuse = |reason: String| Error::ModelDescription {
        path: path.to_path_buf(),
        reason,
    };
    match model_description::read(&xml).map_err(|e| refuse(e.to_string()))? {
        Description::Fmi3(description) => fmi3_view(path, &description),
        Description::Fmi2(description) => Ok(*description),
    }
}

/// The same error naming `shown_as` where it named `path`.
fn rename(error: Error, path: &Path, shown_as: &Path) -> Error {
    let swap = |p: PathBuf| if p == path { shown_as.to_path_buf() } else { p };
    match error {
        Error::Io { path, source } => Error::Io {
            path: swap(path),
            source,
        },
        Error::Archive { path, reason } => Error::Archive {
            path: swap(path),
            reason,
        },
        other => other,
    }
}

/// Refuses a modelIdentifier that is empty or names a path (it becomes a file name in the archive).
pub(crate) fn check_identifier(archive_path: &Path, identifier: &str) -> Result<()> {
    if identifier.is_empty() || identifier.contains(['/', '\\']) || identifier.contains("..") {
        return Err(Error::ModelDescription {
            path: archive_path.to_path_buf(),
            reason: format!("invalid modelIdentifier `{identifier}`"),
        });
    }
    Ok(())
}

/// `file://` URI of a folder, percent-encoded, ending with `/`.
pub fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for byte in path.to_string_lossy().bytes() {
        match byte {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'.' | b'_' | b'~' | b'/' => {
                uri.push(byte as char)
            }
            other => uri.push_str(&format!("%{other:02X}")),
        }
    }
    if !uri.ends_with('/') {
        uri.push('/');
    }
    uri
}

impl Fmu {
    /// Opens an FMI 2.0 Co-Simulation FMU with the default extraction limits.
    pub fn open(path: impl AsRef<Path>) -> Result<Fmu> {
        Fmu::open_with_limits(path, ExtractLimits::default())
    }

    /// Opens the FMU at `path` and names it `shown_as` in every error and message (an FMU inside an
    /// `.ssp` is named `system.ssp:resources/x.fmu`, not by its temporary folder).
    pub fn open_as(path: impl AsRef<Path>, shown_as: impl AsRef<Path>) -> Result<Fmu> {
        Fmu::open_from(path.as_ref(), shown_as.as_ref(), ExtractLimits::default())
    }

    pub fn open_with_limits(path: impl AsRef<Path>, limits: ExtractLimits) -> Result<Fmu> {
        Fmu::open_from(path.as_ref(), path.as_ref(), limits)
    }

    fn open_from(path: &Path, shown_as: &Path, limits: ExtractLimits) -> Result<Fmu> {
        let archive_path = shown_as.to_path_buf();
        let dir = archive::extract_to_temp(path, limits).map_err(|e| rename(e, path, shown_as))?;
        let description = read_model_description(&archive_path, dir.path())?;
        if !description.fmi_version.starts_with("2.") {
            return Err(Error::ModelDescription {
                path: archive_path,
                reason: format!("fmiVersion {} is not FMI 2.0", description.fmi_version),
            });
        }
        let identifier = match (&description.co_simulation, &description.model_exchange) {
            (Some(co_simulation), _) => co_simulation.model_identifier.clone(),
            (None, Some(model_exchange)) => model_exchange.model_identifier.clone(),
            (None, None) => {
                return Err(Error::ModelDescription {
                    path: archive_path,
                    reason: "the FMU declares neither Co-Simulation nor Model Exchange".into(),
                });
            }
        };
        check_identifier(&archive_path, &identifier)?;
        let library_path = dir
            .path()
            .join("binaries")
            .join("linux64")
            .join(format!("{identifier}.so"));
        if !library_path.is_file() {
            return Err(Error::Library {
                path: archive_path,
                reason: format!("binaries/linux64/{identifier}.so is missing"),
            });
        }
        // dlopen maps the file: a segment past its end is a SIGBUS when touched (issue 9, item 2).
        check_elf_file(&library_path).map_err(|reason| Error::Library {
            path: archive_path.clone(),
            reason: format!("binaries/linux64/{identifier}.so: {reason}"),
        })?;
        // SAFETY: loading a shared library runs its initialisers; that is the contract of importing
        // an FMU at all. The file comes from our private folder, extracted with the checks above.
        let binding = unsafe { Fmi2Binding::new(&library_path) }.map_err(|e| Error::Library {
            path: archive_path.clone(),
            // The loader's message names the extracted file: name the entry instead.
            reason: format!(
                "cannot load {identifier}.so: {}",
                e.to_string()
                    .replace(&format!("{}/", dir.path().display()), "")
            ),
        })?;
        let co_simulation = if description.co_simulation.is_some() {
            CO_SIMULATION_FUNCTIONS
        } else {
            &[]
        };
        let missing: Vec<&str> = REQUIRED_FUNCTIONS
            .iter()
            .chain(co_simulation)
            .copied()
            .filter(|name| !has_function(&binding, name))
            .collect();
        if !missing.is_empty() {
            return Err(Error::Library {
                path: archive_path,
                reason: format!("{identifier}.so lacks {}", missing.join(", ")),
            });
        }
        let resource_uri = file_uri(&dir.path().join("resources"));
        Ok(Fmu {
            inner: Arc::new(FmuInner {
                binding,
                description,
                resource_uri,
                archive_path,
                library_path,
                dir,
            }),
        })
    }

    pub fn description(&self) -> &ModelDescription {
        &self.inner.description
    }

    /// The model identifier of the loaded library: Co-Simulation's, or Model Exchange's for an
    /// FMU without Co-Simulation.
    pub fn model_identifier(&self) -> &str {
        let description = &self.inner.description;
        description
            .co_simulation
            .as_ref()
            .map(|c| c.model_identifier.as_str())
            .or(description
                .model_exchange
                .as_ref()
                .map(|m| m.model_identifier.as_str()))
            .unwrap_or("")
    }

    pub fn archive_path(&self) -> &Path {
        &self.inner.archive_path
    }

    pub fn unzip_dir(&self) -> &Path {
        self.inner.dir.path()
    }

    pub fn library_path(&self) -> &Path {
        &self.inner.library_path
    }

    /// The `file://` URI of the FMU's `resources/` folder, as given to fmi2Instantiate.
    pub fn resource_uri(&self) -> &str {
        &self.inner.resource_uri
    }

    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.inner.description.variable(name)
    }

    /// Whether the library exports `name` (e.g. "fmi2GetFMUstate").
    pub fn has_function(&self, name: &str) -> bool {
        has_function(&self.inner.binding, name)
    }

    /// Creates a Co-Simulation instance (fmi2Instantiate, not visible); for an FMU with Model
    /// Exchange only, a Model Exchange instance integrated by the importer with the default
    /// [`MeSettings`] (see [`Fmu::instantiate_as`]).
    pub fn instantiate(&self, instance_name: &str, logging_on: bool) -> Result<Instance> {
        let interface = if self.inner.description.co_simulation.is_some() {
            Mode::CoSimulation
        } else {
            Mode::ModelExchange
        };
        self.instantiate_as(instance_name, logging_on, interface, &MeSettings::default())
    }

    /// Whether the FMU declares `interface`.
    pub fn supports(&self, interface: Mode) -> bool {
        match interface {
            Mode::CoSimulation => self.inner.description.co_simulation.is_some(),
            Mode::ModelExchange => self.inner.description.model_exchange.is_some(),
        }
    }

    /// Creates an instance of `interface`. A Model Exchange instance is driven like a Co-Simulation
    /// one: its [`Instance::do_step`] integrates the FMU with `settings` (the solver, its tolerance)
    /// to the end of the step, handling time, state and step events on the way.
    pub fn instantiate_as(
        &self,
        instance_name: &str,
        logging_on: bool,
        interface: Mode,
        settings: &MeSettings,
    ) -> Result<Instance> {
        me::check_interface(self, interface)?;
        Instance::new(self, instance_name, logging_on, interface, settings)
    }
}

/// Checks that `path` is a complete 64-bit ELF file: its header, program headers and section headers
/// parse, and every segment and section lies inside the file. A truncated library would otherwise be
/// mapped by dlopen and crash the process with SIGBUS when a page past its end is touched.
pub fn check_elf_file(path: &Path) -> Result<(), String> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot be read: {e}"))?;
    check_elf(&bytes)
}

/// [`check_elf_file`] on bytes in memory.
pub fn check_elf(bytes: &[u8]) -> Result<(), String> {
    use object::read::elf::{FileHeader, ProgramHeader, SectionHeader};
    let length = bytes.len() as u64;
    let broken = |what: &str, e: object::Error| {
        format!("not a complete 64-bit ELF shared library ({length} bytes): {what}: {e}")
    };
    let header = object::elf::FileHeader64::<object::Endianness>::parse(bytes)
        .map_err(|e| broken("header", e))?;
    let endian = header.endian().map_err(|e| broken("header", e))?;
    for segment in header
        .program_headers(endian, bytes)
        .map_err(|e| broken("program headers", e))?
    {
        let (offset, size) = segment.file_range(endian);
        if offset.checked_add(size).is_none_or(|end| end > length) {
            return Err(format!(
                "a truncated ELF file: a segment spans bytes {offset}..{} but the file has {length} bytes",
                offset.saturating_add(size)
            ));
        }
    }
    let sections = header
        .sections(endian, bytes)
        .map_err(|e| broken("section headers", e))?;
    for section in sections.iter() {
        if let Some((offset, size)) = section.file_range(endian)
            && offset.checked_add(size).is_none_or(|end| end > length)
        {
            return Err(format!(
                "a truncated ELF file: a section spans bytes {offset}..{} but the file has {length} bytes",
                offset.saturating_add(size)
            ));
        }
    }
    Ok(())
}

pub(crate) fn has_function(binding: &Fmi2Binding, name: &str) -> bool {
    match name {
        "fmi2GetTypesPlatform" => binding.fmi2GetTypesPlatform.is_ok(),
        "fmi2GetVersion" => binding.fmi2GetVersion.is_ok(),
        "fmi2SetDebugLogging" => binding.fmi2SetDebugLogging.is_ok(),
        "fmi2Instantiate" => binding.fmi2Instantiate.is_ok(),
        "fmi2FreeInstance" => binding.fmi2FreeInstance.is_ok(),
        "fmi2SetupExperiment" => binding.fmi2SetupExperiment.is_ok(),
        "fmi2EnterInitializationMode" => binding.fmi2EnterInitializationMode.is_ok(),
        "fmi2ExitInitializationMode" => binding.fmi2ExitInitializationMode.is_ok(),
        "fmi2Terminate" => binding.fmi2Terminate.is_ok(),
        "fmi2Reset" => binding.fmi2Reset.is_ok(),
        "fmi2GetReal" => binding.fmi2GetReal.is_ok(),
        "fmi2GetInteger" => binding.fmi2GetInteger.is_ok(),
        "fmi2GetBoolean" => binding.fmi2GetBoolean.is_ok(),
        "fmi2GetString" => binding.fmi2GetString.is_ok(),
        "fmi2SetReal" => binding.fmi2SetReal.is_ok(),
        "fmi2SetInteger" => binding.fmi2SetInteger.is_ok(),
        "fmi2SetBoolean" => binding.fmi2SetBoolean.is_ok(),
        "fmi2SetString" => binding.fmi2SetString.is_ok(),
        "fmi2GetFMUstate" => binding.fmi2GetFMUstate.is_ok(),
        "fmi2SetFMUstate" => binding.fmi2SetFMUstate.is_ok(),
        "fmi2FreeFMUstate" => binding.fmi2FreeFMUstate.is_ok(),
        "fmi2DoStep" => binding.fmi2DoStep.is_ok(),
        "fmi2CancelStep" => binding.fmi2CancelStep.is_ok(),
        "fmi2GetStatus" => binding.fmi2GetStatus.is_ok(),
        "fmi2GetRealStatus" => binding.fmi2GetRealStatus.is_ok(),
        "fmi2EnterEventMode" => binding.fmi2EnterEventMode.is_ok(),
        "fmi2NewDiscreteStates" => binding.fmi2NewDiscreteStates.is_ok(),
        "fmi2EnterContinuousTimeMode" => binding.fmi2EnterContinuousTimeMode.is_ok(),
        "fmi2CompletedIntegratorStep" => binding.fmi2CompletedIntegratorStep.is_ok(),
        "fmi2SetTime" => binding.fmi2SetTime.is_ok(),
        "fmi2SetContinuousStates" => binding.fmi2SetContinuousStates.is_ok(),
        "fmi2GetDerivatives" => binding.fmi2GetDerivatives.is_ok(),
        "fmi2GetEventIndicators" => binding.fmi2GetEventIndicators.is_ok(),
        "fmi2GetContinuousStates" => binding.fmi2GetContinuousStates.is_ok(),
        "fmi2GetNominalsOfContinuousStates" => binding.fmi2GetNominalsOfContinuousStates.is_ok(),
        _ => false,
    }
}
