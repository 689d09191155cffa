//! FMI 3.0 Co-Simulation import: [`Fmu3`] opens an `.fmu` with the same hardening as the FMI 2.0
//! side (private temporary folder and archive limits, the ELF check before `dlopen`, the call
//! watchdog) and gives [`Instance3`]s. The description is model-description's
//! [`Fmi3Description`] (fmi-schema 0.8 types where they read the standard right); the binding is
//! fmi-sys's `Fmi3Binding` (its `fmi3` feature).
//!
//! Refused, each with its reason: an FMU without Co-Simulation, clocks (Scheduled Execution and
//! clocked Co-Simulation need event mode, which this importer does not drive), a missing
//! platform binary or function.

mod instance;
mod me;
mod text;
mod values;
pub mod view;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use fmi_sys::fmi3::Fmi3Binding;
use model_description::fmi3_import::{Fmi3Description, Variable, VariableKind};
use model_description::{Description, Interface};

use crate::archive::{self, ExtractLimits, TempFolder};
use crate::{
    Error, MeSettings, Mode, Result, check_elf_file, checked, read_description_unchecked, rename,
};

pub use instance::Instance3;
pub use text::Fmu3State;
pub use view::Element;

/// The functions every FMI 3.0 binary must export for this importer (and, for the interface an
/// instance is made for, those of `me::check_interface`).
const REQUIRED: &[&str] = &[
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3Terminate",
    "fmi3GetFloat64",
    "fmi3SetFloat64",
];

pub(crate) struct Fmu3Inner {
    // Field order is drop order: the library is closed before its folder is removed.
    pub(crate) binding: Fmi3Binding,
    pub(crate) description: Fmi3Description,
    /// The scalar view of the description and its elements ([`view::scalar_view`]).
    pub(crate) view: model_description::ModelDescription,
    pub(crate) elements: Vec<Element>,
    pub(crate) resource_path: String,
    pub(crate) archive_path: PathBuf,
    pub(crate) dir: TempFolder,
}

/// An opened FMI 3.0 Co-Simulation FMU (cheap to clone; instances keep the library loaded).
#[derive(Clone)]
pub struct Fmu3 {
    pub(crate) inner: Arc<Fmu3Inner>,
}

impl std::fmt::Debug for Fmu3 {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu3")
            .field("archive", &self.inner.archive_path)
            .field("model", &self.inner.description.model_name)
            .finish()
    }
}

impl Fmu3 {
    /// Opens an FMI 3.0 Co-Simulation FMU.
    pub fn open(path: impl AsRef<Path>) -> Result<Fmu3> {
        Fmu3::open_as(path.as_ref(), path.as_ref())
    }

    /// Opens the FMU at `path`, named `shown_as` in every error and message.
    pub fn open_as(path: impl AsRef<Path>, shown_as: impl AsRef<Path>) -> Result<Fmu3> {
        let (path, shown_as) = (path.as_ref(), shown_as.as_ref());
        let archive_path = shown_as.to_path_buf();
        let dir = archive::extract_to_temp(path, ExtractLimits::default())
            .map_err(|e| rename(e, path, shown_as))?;
        let description = match read_description_unchecked(&archive_path, dir.path())? {
            Description::Fmi3(description) => *description,
            Description::Fmi2(_) => {
                return Err(refuse(
                    &archive_path,
                    "an FMI 2.0 FMU: open it with Fmu::open",
                ));
            }
        };
        checked(
            &archive_path,
            &description.validation(Some(validation_interface(&description))),
        )?;
        let identifier = supported_identifier(&archive_path, &description)?;
        let (view, elements) =
            view::scalar_view(&description).map_err(|reason| refuse(&archive_path, reason))?;
        let binding = load(&archive_path, dir.path(), &identifier)?;
        let resource_path = format!("{}/", dir.path().join("resources").display());
        Ok(Fmu3 {
            inner: Arc::new(Fmu3Inner {
                binding,
                description,
                view,
                elements,
                resource_path,
                archive_path,
                dir,
            }),
        })
    }

    pub fn description(&self) -> &Fmi3Description {
        &self.inner.description
    }

    /// The variables as FMI 2.0-shaped scalars, arrays as their elements ([`view`]).
    pub fn scalar_view(&self) -> &model_description::ModelDescription {
        &self.inner.view
    }

    /// How each variable of [`Fmu3::scalar_view`] is read and written.
    pub fn elements(&self) -> &[Element] {
        &self.inner.elements
    }

    pub fn archive_path(&self) -> &Path {
        &self.inner.archive_path
    }

    pub fn unzip_dir(&self) -> &Path {
        self.inner.dir.path()
    }

    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.inner.description.variable(name)
    }

    /// Creates a Co-Simulation instance (event mode off, early return not allowed); for an FMU
    /// with Model Exchange only, a Model Exchange instance with the default [`MeSettings`].
    pub fn instantiate(&self, instance_name: &str, logging_on: bool) -> Result<Instance3> {
        let mode = if self.supports(Mode::CoSimulation) {
            Mode::CoSimulation
        } else {
            Mode::ModelExchange
        };
        self.instantiate_as(instance_name, logging_on, mode, &MeSettings::default())
    }

    /// Whether the FMU declares `interface`.
    pub fn supports(&self, interface: Mode) -> bool {
        let description = &self.inner.description;
        match interface {
            Mode::CoSimulation => description.co_simulation.is_some(),
            Mode::ModelExchange => description.model_exchange.is_some(),
        }
    }

    /// Creates an instance of `interface`: Model Exchange is integrated by the importer with
    /// `settings` in [`Instance3::do_step`], as for FMI 2.0 ([`crate::Fmu::instantiate_as`]).
    pub fn instantiate_as(
        &self,
        instance_name: &str,
        logging_on: bool,
        interface: Mode,
        settings: &MeSettings,
    ) -> Result<Instance3> {
        me::check_interface(self, interface)?;
        Instance3::new(self, instance_name, logging_on, interface, settings)
    }
}

/// The interface the description is validated for: Co-Simulation where declared.
pub(crate) fn validation_interface(description: &Fmi3Description) -> Interface {
    if description.co_simulation.is_none() && description.model_exchange.is_some() {
        Interface::ModelExchange
    } else {
        Interface::CoSimulation
    }
}

fn refuse(archive_path: &Path, reason: impl Into<String>) -> Error {
    Error::ModelDescription {
        path: archive_path.to_path_buf(),
        reason: reason.into(),
    }
}

/// The Co-Simulation model identifier, if this importer can run the FMU.
fn supported_identifier(archive_path: &Path, description: &Fmi3Description) -> Result<String> {
    let identifier = match (&description.co_simulation, &description.model_exchange) {
        (Some(co_simulation), _) => co_simulation.model_identifier.clone(),
        (None, Some(model_exchange)) => model_exchange.model_identifier.clone(),
        (None, None) => {
            let other = if description.scheduled_execution.is_some() {
                " (Scheduled Execution is not supported)"
            } else {
                ""
            };
            return Err(refuse(
                archive_path,
                format!("the FMU supports neither Co-Simulation nor Model Exchange{other}"),
            ));
        }
    };
    let clocks: Vec<&str> = (description.model_variables.variables.iter())
        .filter(|v| v.kind() == VariableKind::Clock)
        .map(Variable::name)
        .collect();
    if !clocks.is_empty() {
        return Err(refuse(
            archive_path,
            format!(
                "clocks are not supported (they need event mode, which pamsim does not drive): {}",
                clocks.join(", ")
            ),
        ));
    }
    crate::check_identifier(archive_path, &identifier)?;
    Ok(identifier)
}

/// Checks and loads `binaries/x86_64-linux/<identifier>.so` (FMI 3.0 section 2.5.1.1).
fn load(archive_path: &Path, folder: &Path, identifier: &str) -> Result<Fmi3Binding> {
    let entry = format!("binaries/x86_64-linux/{identifier}.so");
    let library = folder.join(&entry);
    let broken = |reason: String| Error::Library {
        path: archive_path.to_path_buf(),
        reason,
    };
    if !library.is_file() {
        return Err(broken(format!("{entry} is missing")));
    }
    check_elf_file(&library).map_err(|reason| broken(format!("{entry}: {reason}")))?;
    // SAFETY: loading a shared library runs its initialisers; that is the contract of importing
    // an FMU at all. The file comes from our private folder, extracted with the checks above.
    let binding = unsafe { Fmi3Binding::new(&library) }.map_err(|e| {
        broken(format!(
            "cannot load {identifier}.so: {}",
            e.to_string().replace(&format!("{}/", folder.display()), "")
        ))
    })?;
    let missing: Vec<&str> = (REQUIRED.iter().copied())
        .filter(|name| !instance::exports(&binding, name))
        .collect();
    if !missing.is_empty() {
        return Err(broken(format!(
            "{identifier}.so lacks {}",
            missing.join(", ")
        )));
    }
    Ok(binding)
}
