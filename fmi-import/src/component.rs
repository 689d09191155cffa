//! One component abstraction over the standards: [`Component`] is what a co-simulation master
//! drives (an FMI 2.0 Co-Simulation [`Instance`], an FMI 2.0 Model Exchange [`Instance`] wrapped
//! by its integrator, an FMI 3.0 Co-Simulation [`Instance3`]), [`AnyFmu`] what it opens. Both
//! describe their variables the same way: [`AnyFmu::description`] is an FMI 2.0-shaped
//! [`ModelDescription`] (for FMI 3.0 the scalar view of `fmi3::view`: one variable per scalar and
//! per array element) and [`AnyFmu::element`] says which get/set functions reach a variable.
//! Numbers cross as `f64` (Booleans 0/1), converted to the variable's type at the call.

use std::path::Path;

use model_description::{BaseType, ModelDescription, ScalarVariable};

use crate::fmi3::{Element, Fmu3, Instance3};
use crate::{Error, Fmu, Instance, MeSettings, Mode, Result, Value};

/// Which fmi2Get/Set or fmi3Get/Set functions read and write a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Access {
    /// fmi2Real, fmi3Float64.
    Float64,
    Float32,
    Int8,
    UInt8,
    Int16,
    UInt16,
    /// fmi2Integer (and FMI 2.0 Enumerations), fmi3Int32.
    Int32,
    UInt32,
    /// fmi3Int64 (and FMI 3.0 Enumerations).
    Int64,
    UInt64,
    Boolean,
    String,
    Binary,
}

impl Access {
    /// Whether values cross as numbers (every type but String and Binary).
    pub fn is_numeric(self) -> bool {
        !matches!(self, Access::String | Access::Binary)
    }
}

/// What a co-simulation master calls on one component, whatever its standard and interface.
/// The phases are FMI 2.0's: `setup_experiment`, the parameters, `enter_initialization_mode`,
/// `exit_initialization_mode`, `do_step` .., `terminate` (FMI 3.0 takes the experiment's times
/// in fmi3EnterInitializationMode: `setup_experiment` keeps them for it).
pub trait Component: Send + std::fmt::Debug {
    fn name(&self) -> &str;
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()>;
    fn enter_initialization_mode(&mut self) -> Result<()>;
    fn exit_initialization_mode(&mut self) -> Result<()>;
    /// One communication step (integrated by the importer for Model Exchange). An FMU that ends
    /// the simulation answers [`Error::Terminated`], a Discard [`Error::Discard`].
    fn do_step(&mut self, time: f64, step: f64, no_set_prior: bool) -> Result<()>;
    fn terminate(&mut self) -> Result<()>;
    /// Back to the instantiated state, same instance (fmi2Reset, fmi3Reset).
    fn reset(&mut self) -> Result<()>;
    /// Reads the variables `references` of type `access` as numbers: `values` holds one value per
    /// element (an array's elements follow each other; a scalar has one).
    fn get_numbers(&mut self, access: Access, references: &[u32], values: &mut [f64])
    -> Result<()>;
    /// Writes numbers, as [`Component::get_numbers`] reads them (converted by `as`, Booleans
    /// `!= 0`).
    fn set_numbers(&mut self, access: Access, references: &[u32], values: &[f64]) -> Result<()>;
    /// Writes one scalar variable of any type (parameters, start values).
    fn set_value(&mut self, reference: u32, value: &Value) -> Result<()>;
    /// Writes an integer past [`Value::Integer`]'s range (FMI 3.0 Int64, UInt64, UInt32);
    /// refused by FMI 2.0 instances, whose Integer is 32 bits.
    fn set_wide_integer(&mut self, reference: u32, value: i128) -> Result<()> {
        Err(Error::Usage(format!(
            "{}: value {value} for value reference {reference} is outside FMI 2.0's Integer range",
            self.name()
        )))
    }
}

fn unsupported(name: &str, what: String) -> Error {
    Error::Unsupported {
        instance: name.to_string(),
        what,
    }
}

/// The methods whose calls are the same in both standards: delegated to the instance's own.
macro_rules! delegated {
    ($instance:ident) => {
        fn name(&self) -> &str {
            $instance::name(self)
        }
        fn exit_initialization_mode(&mut self) -> Result<()> {
            $instance::exit_initialization_mode(self)
        }
        fn do_step(&mut self, time: f64, step: f64, no_set_prior: bool) -> Result<()> {
            $instance::do_step(self, time, step, no_set_prior)
        }
        fn terminate(&mut self) -> Result<()> {
            $instance::terminate(self)
        }
        fn reset(&mut self) -> Result<()> {
            $instance::reset(self)
        }
        fn set_value(&mut self, reference: u32, value: &Value) -> Result<()> {
            $instance::set_value(self, reference, value)
        }
    };
}

/// Reads numbers through a buffer of `T` that `get` fills, each converted by `to`.
pub(crate) fn read_via<T: Copy + Default>(
    values: &mut [f64],
    get: impl FnOnce(&mut [T]) -> Result<()>,
    to: impl Fn(T) -> f64,
) -> Result<()> {
    let mut raw = vec![T::default(); values.len()];
    get(&mut raw)?;
    values.iter_mut().zip(raw).for_each(|(v, r)| *v = to(r));
    Ok(())
}

/// Writes numbers through a buffer of `T`, each converted by `from`.
pub(crate) fn write_via<T>(
    values: &[f64],
    set: impl FnOnce(&[T]) -> Result<()>,
    from: impl Fn(f64) -> T,
) -> Result<()> {
    let raw: Vec<T> = values.iter().map(|&v| from(v)).collect();
    set(&raw)
}

impl Component for Instance {
    delegated!(Instance);
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()> {
        Instance::setup_experiment(self, tolerance, start, stop)
    }
    fn enter_initialization_mode(&mut self) -> Result<()> {
        Instance::enter_initialization_mode(self)
    }
    fn get_numbers(
        &mut self,
        access: Access,
        references: &[u32],
        values: &mut [f64],
    ) -> Result<()> {
        match access {
            Access::Float64 => self.get_real(references, values),
            Access::Int32 => read_via(values, |raw| self.get_integer(references, raw), f64::from),
            Access::Boolean => read_via(
                values,
                |raw| self.get_boolean(references, raw),
                |b| f64::from(u8::from(b)),
            ),
            other => Err(unsupported(
                self.name(),
                format!("{other:?} values in FMI 2.0"),
            )),
        }
    }
    fn set_numbers(&mut self, access: Access, references: &[u32], values: &[f64]) -> Result<()> {
        match access {
            Access::Float64 => self.set_real(references, values),
            Access::Int32 => write_via(
                values,
                |raw| self.set_integer(references, raw),
                |v| v as i32,
            ),
            Access::Boolean => write_via(
                values,
                |raw| self.set_boolean(references, raw),
                |v| v != 0.0,
            ),
            other => Err(unsupported(
                self.name(),
                format!("{other:?} values in FMI 2.0"),
            )),
        }
    }
}

/// An opened FMU of either standard.
#[derive(Debug, Clone)]
pub enum AnyFmu {
    Fmi2(Fmu),
    Fmi3(Fmu3),
}

impl AnyFmu {
    /// Opens an FMI 2.0 or 3.0 FMU (the version read from the archive's modelDescription.xml; FMI
    /// 1.0 is refused as "FMI 1.0 is not supported").
    pub fn open(path: impl AsRef<Path>) -> Result<AnyFmu> {
        AnyFmu::open_as(path.as_ref(), path.as_ref())
    }

    /// Opens the FMU at `path`, named `shown_as` in every error and message.
    pub fn open_as(path: impl AsRef<Path>, shown_as: impl AsRef<Path>) -> Result<AnyFmu> {
        let (path, shown_as) = (path.as_ref(), shown_as.as_ref());
        let xml =
            crate::archive_description_text(path).map_err(|e| crate::rename(e, path, shown_as))?;
        match model_description::read(&xml) {
            Ok(model_description::Description::Fmi3(_)) => {
                Ok(AnyFmu::Fmi3(Fmu3::open_as(path, shown_as)?))
            }
            // FMI 2.0, or a description that does not parse: Fmu::open says why.
            _ => Ok(AnyFmu::Fmi2(Fmu::open_as(path, shown_as)?)),
        }
    }

    /// The variables as FMI 2.0 scalars (FMI 3.0: the scalar view, arrays as elements).
    pub fn description(&self) -> &ModelDescription {
        match self {
            AnyFmu::Fmi2(fmu) => fmu.description(),
            AnyFmu::Fmi3(fmu) => fmu.scalar_view(),
        }
    }

    /// The view variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.description().variable(name)
    }

    /// How view variable `index` (its position in `description().model_variables`) is read and
    /// written.
    pub fn element(&self, index: usize) -> Element {
        match self {
            AnyFmu::Fmi2(fmu) => {
                let variable = &fmu.description().model_variables[index];
                Element {
                    access: match variable.value.base_type() {
                        BaseType::Real => Access::Float64,
                        BaseType::Integer => Access::Int32,
                        BaseType::Boolean => Access::Boolean,
                        BaseType::String => Access::String,
                    },
                    value_reference: variable.value_reference,
                    index: 0,
                    count: 1,
                }
            }
            AnyFmu::Fmi3(fmu) => fmu.elements()[index],
        }
    }

    /// The FMI version's major number (2 or 3).
    pub fn standard(&self) -> u32 {
        match self {
            AnyFmu::Fmi2(_) => 2,
            AnyFmu::Fmi3(_) => 3,
        }
    }

    pub fn archive_path(&self) -> &Path {
        match self {
            AnyFmu::Fmi2(fmu) => fmu.archive_path(),
            AnyFmu::Fmi3(fmu) => fmu.archive_path(),
        }
    }

    /// Whether the FMU declares `interface` (and this importer drives it).
    pub fn supports(&self, interface: Mode) -> bool {
        match self {
            AnyFmu::Fmi2(fmu) => fmu.supports(interface),
            AnyFmu::Fmi3(fmu) => fmu.supports(interface),
        }
    }

    /// Creates an instance of `interface` (see [`Fmu::instantiate_as`]).
    pub fn instantiate_as(
        &self,
        name: &str,
        logging_on: bool,
        interface: Mode,
        settings: &MeSettings,
    ) -> Result<Box<dyn Component>> {
        Ok(match self {
            AnyFmu::Fmi2(fmu) => {
                Box::new(fmu.instantiate_as(name, logging_on, interface, settings)?)
            }
            AnyFmu::Fmi3(fmu) => {
                Box::new(fmu.instantiate_as(name, logging_on, interface, settings)?)
            }
        })
    }
}

impl Component for Instance3 {
    delegated!(Instance3);
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()> {
        self.set_experiment(tolerance, start, stop);
        Ok(())
    }
    fn enter_initialization_mode(&mut self) -> Result<()> {
        let (tolerance, start, stop) = self.experiment();
        Instance3::enter_initialization_mode(self, tolerance, start, stop)
    }
    fn get_numbers(
        &mut self,
        access: Access,
        references: &[u32],
        values: &mut [f64],
    ) -> Result<()> {
        Instance3::get_numbers(self, access, references, values)
    }
    fn set_numbers(&mut self, access: Access, references: &[u32], values: &[f64]) -> Result<()> {
        Instance3::set_numbers(self, access, references, values)
    }
    fn set_wide_integer(&mut self, reference: u32, value: i128) -> Result<()> {
        Instance3::set_wide_integer(self, reference, value)
    }
}
