//! A safe, typed FMI 2.0 Co-Simulation instance.
//!
//! Every C call goes through one of the small wrappers here and its status through [`Instance::check`],
//! the one place where `fmi2Status` becomes `Result`. The callback table and the logger context are
//! boxed and owned by the instance, so they live exactly as long as the FMU may use them; `Drop`
//! terminates (when initialised and not failed) and frees the instance.

use std::ffi::{CStr, CString};
use std::sync::Arc;

use fmi_sys::fmi2::{
    fmi2CallbackFunctions, fmi2Component, fmi2ComponentEnvironment, fmi2FMUstate,
    fmi2Status_fmi2Discard, fmi2Status_fmi2OK, fmi2Status_fmi2Warning, fmi2String,
    fmi2Type_fmi2CoSimulation,
};

use super::logging::{
    LogContext, pamsim_allocate_memory, pamsim_free_memory, pamsim_logger, status_from_raw,
};
use super::{Fmu, FmuInner, Value};
use crate::error::Status;
use crate::{Error, Result};
use model_description::BaseType;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    Initialization,
    StepMode,
    Terminated,
    /// After fmi2Error or fmi2Fatal: only fmi2FreeInstance is called.
    Failed,
}

/// A saved FMU state (fmi2GetFMUstate). Free it with [`Instance::free_fmu_state`]; a state that is
/// never freed is released with the instance.
#[derive(Debug)]
pub struct FmuState {
    pointer: fmi2FMUstate,
}

/// One Co-Simulation instance of an [`Fmu`].
pub struct Instance {
    component: fmi2Component,
    fmu: Arc<FmuInner>,
    // Both boxes are handed to the FMU by address and must outlive `component`.
    _callbacks: Box<fmi2CallbackFunctions>,
    log_context: Box<LogContext>,
    phase: Phase,
    can_get_and_set_state: bool,
    name: String,
}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .field("phase", &self.phase)
            .finish()
    }
}

// SAFETY: FMI 2.0 allows an instance to be used from any thread as long as calls into one instance are
// not concurrent; `&mut self` on every call guarantees that. The callback table and logger context are
// owned by the instance (the context is internally synchronised), and the library stays loaded
// through the Arc. Instances are Send, not Sync.
unsafe impl Send for Instance {}

fn c_string(text: &str, what: &str) -> Result<CString> {
    CString::new(text).map_err(|_| Error::Usage(format!("{what} `{text}` contains a NUL byte")))
}

impl Instance {
    pub(super) fn new(fmu: &Fmu, instance_name: &str, logging_on: bool) -> Result<Instance> {
        let inner = Arc::clone(&fmu.inner);
        let description = &inner.description;
        let name = c_string(instance_name, "instance name")?;
        let guid = c_string(&description.guid, "guid")?;
        let resources = c_string(&inner.resource_uri, "resource location")?;
        let log_context = Box::new(LogContext::new(instance_name));
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(pamsim_logger),
            allocateMemory: Some(pamsim_allocate_memory),
            freeMemory: Some(pamsim_free_memory),
            stepFinished: None,
            componentEnvironment: &*log_context as *const LogContext as fmi2ComponentEnvironment,
        });
        // SAFETY: the strings are NUL-terminated and alive for the call; `callbacks` and the logger
        // context it points to are boxed and owned by the Instance, which frees the component first.
        let component = unsafe {
            inner.binding.fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                0,
                i32::from(logging_on),
            )
        };
        if component.is_null() {
            return Err(Error::Fmi {
                instance: instance_name.to_string(),
                function: "fmi2Instantiate",
                status: Status::Error,
                message: log_context
                    .take_last_problem()
                    .or(Some("returned NULL".into())),
            });
        }
        let can_get_and_set_state = description
            .co_simulation
            .as_ref()
            .map(|c| c.can_get_and_set_fmu_state)
            .unwrap_or(false);
        Ok(Instance {
            component,
            fmu: inner,
            _callbacks: callbacks,
            log_context,
            phase: Phase::Instantiated,
            can_get_and_set_state,
            name: instance_name.to_string(),
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// The model description of this instance's FMU.
    pub fn description(&self) -> &model_description::ModelDescription {
        &self.fmu.description
    }

    /// The one conversion of `fmi2Status` into `Result`.
    fn check(&mut self, function: &'static str, raw: u32) -> Result<()> {
        #[allow(non_upper_case_globals)]
        match raw {
            fmi2Status_fmi2OK | fmi2Status_fmi2Warning => Ok(()),
            fmi2Status_fmi2Discard => Err(Error::Discard {
                instance: self.name.clone(),
                function,
                message: self.log_context.take_last_problem(),
            }),
            other => {
                self.phase = Phase::Failed;
                Err(Error::Fmi {
                    instance: self.name.clone(),
                    function,
                    status: status_from_raw(other),
                    message: self.log_context.take_last_problem(),
                })
            }
        }
    }

    fn refuse_if_failed(&self, function: &'static str) -> Result<()> {
        if self.phase == Phase::Failed {
            return Err(Error::Fmi {
                instance: self.name.clone(),
                function,
                status: Status::Error,
                message: Some("instance failed earlier; only freeing is allowed".into()),
            });
        }
        Ok(())
    }

    pub fn set_debug_logging(&mut self, on: bool) -> Result<()> {
        if self.fmu.binding.fmi2SetDebugLogging.is_err() {
            return Ok(());
        }
        // SAFETY: valid component; zero categories means all categories (nullptr allowed then).
        let status = unsafe {
            self.fmu
                .binding
                .fmi2SetDebugLogging(self.component, i32::from(on), 0, std::ptr::null())
        };
        self.check("fmi2SetDebugLogging", status)
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<()> {
        self.refuse_if_failed("fmi2SetupExperiment")?;
        // SAFETY: valid component, plain values.
        let status = unsafe {
            self.fmu.binding.fmi2SetupExperiment(
                self.component,
                i32::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start_time,
                i32::from(stop_time.is_some()),
                stop_time.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", status)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        self.refuse_if_failed("fmi2EnterInitializationMode")?;
        // SAFETY: valid component.
        let status = unsafe { self.fmu.binding.fmi2EnterInitializationMode(self.component) };
        self.check("fmi2EnterInitializationMode", status)?;
        self.phase = Phase::Initialization;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        self.refuse_if_failed("fmi2ExitInitializationMode")?;
        // SAFETY: valid component.
        let status = unsafe { self.fmu.binding.fmi2ExitInitializationMode(self.component) };
        self.check("fmi2ExitInitializationMode", status)?;
        self.phase = Phase::StepMode;
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<()> {
        // FMI 2.0 allows fmi2Terminate only after initialisation (issue 9 item 12: an instance
        // still in initialisation mode is only freed).
        if self.phase != Phase::StepMode {
            return Ok(());
        }
        // SAFETY: valid component.
        let status = unsafe { self.fmu.binding.fmi2Terminate(self.component) };
        self.check("fmi2Terminate", status)?;
        self.phase = Phase::Terminated;
        Ok(())
    }

    /// fmi2Reset: back to the Instantiated state (when the FMU exports it).
    pub fn reset(&mut self) -> Result<()> {
        if self.fmu.binding.fmi2Reset.is_err() {
            return Err(Error::Unsupported {
                instance: self.name.clone(),
                what: "fmi2Reset".into(),
            });
        }
        // SAFETY: valid component; fmi2Reset is exported (checked above).
        let status = unsafe { self.fmu.binding.fmi2Reset(self.component) };
        self.check("fmi2Reset", status)?;
        self.phase = Phase::Instantiated;
        Ok(())
    }

    /// One communication step from `current_time` over `step_size`. A Discard comes back as
    /// `Err(Error::Discard)` and leaves the instance usable (its last good state stands).
    pub fn do_step(
        &mut self,
        current_time: f64,
        step_size: f64,
        no_set_fmu_state_prior: bool,
    ) -> Result<()> {
        self.refuse_if_failed("fmi2DoStep")?;
        // SAFETY: valid component, plain values.
        let status = unsafe {
            self.fmu.binding.fmi2DoStep(
                self.component,
                current_time,
                step_size,
                i32::from(no_set_fmu_state_prior),
            )
        };
        self.check("fmi2DoStep", status)
    }

    pub fn get_real(&mut self, references: &[u32], values: &mut [f64]) -> Result<()> {
        assert_eq!(
            references.len(),
            values.len(),
            "one value per value reference"
        );
        if references.is_empty() {
            return Ok(());
        }
        // SAFETY: both buffers hold `references.len()` elements.
        let status = unsafe {
            self.fmu.binding.fmi2GetReal(
                self.component,
                references.as_ptr(),
                references.len(),
                values.as_mut_ptr(),
            )
        };
        self.check("fmi2GetReal", status)
    }

    pub fn set_real(&mut self, references: &[u32], values: &[f64]) -> Result<()> {
        assert_eq!(
            references.len(),
            values.len(),
            "one value per value reference"
        );
        if references.is_empty() {
            return Ok(());
        }
        // SAFETY: both buffers hold `references.len()` elements and are only read.
        let status = unsafe {
            self.fmu.binding.fmi2SetReal(
                self.component,
                references.as_ptr(),
                references.len(),
                values.as_ptr(),
            )
        };
        self.check("fmi2SetReal", status)
    }

    pub fn get_integer(&mut self, references: &[u32], values: &mut [i32]) -> Result<()> {
        assert_eq!(
            references.len(),
            values.len(),
            "one value per value reference"
        );
        if references.is_empty() {
            return Ok(());
        }
        // SAFETY: both buffers hold `references.len()` elements.
        let status = unsafe {
            self.fmu.binding.fmi2GetInteger(
                self.component,
                references.as_ptr(),
                references.len(),
                values.as_mut_ptr(),
            )
        };
        self.check("fmi2GetInteger", status)
    }

    pub fn set_integer(&mut self, references: &[u32], values: &[i32]) -> Result<()> {
        assert_eq!(
            references.len(),
            values.len(),
            "one value per value reference"
        );
        if references.is_empty() {
            return Ok(());
        }
        // SAFETY: both buffers hold `references.len()` elements and are only read.
        let status = unsafe {
            self.fmu.binding.fmi2SetInteger(
                self.component,
                references.as_ptr(),
                references.len(),
                values.as_ptr(),
            )
        };
        self.check("fmi2SetInteger", status)
    }

    pub fn get_boolean(&mut self, references: &[u32], values: &mut [bool]) -> Result<()> {
        assert_eq!(
            references.len(),
            values.len(),
            "one value per value reference"
        );
        if references.is_empty() {
            return Ok(());
        }
        let mut raw = vec![0i32; references.len()];
        // SAFETY: both buffers hold `references.len()` elements.
        let status = unsafe {
            self.fmu.binding.fmi2GetBoolean(
                self.component,
                references.as_ptr(),
                references.len(),
                raw.as_mut_ptr(),
            )
        };
        self.check("fmi2GetBoolean", status)?;
        for (value, raw) in values.iter_mut().zip(raw) {
            *value = raw != 0;
        }
        Ok(())
    }

    pub fn set_boolean(&mut self, references: &[u32], values: &[bool]) -> Result<()> {
        assert_eq!(
            references.len(),
            values.len(),
            "one value per value reference"
        );
        if references.is_empty() {
            return Ok(());
        }
        let raw: Vec<i32> = values.iter().map(|v| i32::from(*v)).collect();
        // SAFETY: both buffers hold `references.len()` elements and are only read.
        let status = unsafe {
            self.fmu.binding.fmi2SetBoolean(
                self.component,
                references.as_ptr(),
                references.len(),
                raw.as_ptr(),
            )
        };
        self.check("fmi2SetBoolean", status)
    }

    pub fn get_string(&mut self, references: &[u32]) -> Result<Vec<String>> {
        if references.is_empty() {
            return Ok(Vec::new());
        }
        let mut raw: Vec<fmi2String> = vec![std::ptr::null(); references.len()];
        // SAFETY: both buffers hold `references.len()` elements; the FMU fills pointers to strings it owns.
        let status = unsafe {
            self.fmu.binding.fmi2GetString(
                self.component,
                references.as_ptr(),
                references.len(),
                raw.as_mut_ptr(),
            )
        };
        self.check("fmi2GetString", status)?;
        Ok(raw
            .into_iter()
            .map(|pointer| {
                if pointer.is_null() {
                    String::new()
                } else {
                    // SAFETY: the FMU's strings stay valid until the next call into this instance; copied now.
                    unsafe { CStr::from_ptr(pointer) }
                        .to_string_lossy()
                        .into_owned()
                }
            })
            .collect())
    }

    pub fn set_string(&mut self, references: &[u32], values: &[&str]) -> Result<()> {
        assert_eq!(
            references.len(),
            values.len(),
            "one value per value reference"
        );
        if references.is_empty() {
            return Ok(());
        }
        let owned: Vec<CString> = values
            .iter()
            .map(|v| c_string(v, "string value"))
            .collect::<Result<_>>()?;
        let pointers: Vec<fmi2String> = owned.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: both buffers hold `references.len()` elements; the strings outlive the call (FMI 2.0
        // says the FMU copies them).
        let status = unsafe {
            self.fmu.binding.fmi2SetString(
                self.component,
                references.as_ptr(),
                references.len(),
                pointers.as_ptr(),
            )
        };
        self.check("fmi2SetString", status)
    }

    /// Reads one variable of any type.
    pub fn get_value(&mut self, base_type: BaseType, reference: u32) -> Result<Value> {
        Ok(match base_type {
            BaseType::Real => {
                let mut v = [0.0];
                self.get_real(&[reference], &mut v)?;
                Value::Real(v[0])
            }
            BaseType::Integer => {
                let mut v = [0];
                self.get_integer(&[reference], &mut v)?;
                Value::Integer(v[0])
            }
            BaseType::Boolean => {
                let mut v = [false];
                self.get_boolean(&[reference], &mut v)?;
                Value::Boolean(v[0])
            }
            BaseType::String => Value::String(self.get_string(&[reference])?.remove(0)),
        })
    }

    /// Writes one variable of any type.
    pub fn set_value(&mut self, reference: u32, value: &Value) -> Result<()> {
        match value {
            Value::Real(v) => self.set_real(&[reference], &[*v]),
            Value::Integer(v) => self.set_integer(&[reference], &[*v]),
            Value::Boolean(v) => self.set_boolean(&[reference], &[*v]),
            Value::String(v) => self.set_string(&[reference], &[v.as_str()]),
        }
    }

    fn require_state_support(&self, function: &'static str) -> Result<()> {
        let exported = match function {
            "fmi2GetFMUstate" => self.fmu.binding.fmi2GetFMUstate.is_ok(),
            "fmi2SetFMUstate" => self.fmu.binding.fmi2SetFMUstate.is_ok(),
            _ => self.fmu.binding.fmi2FreeFMUstate.is_ok(),
        };
        if !self.can_get_and_set_state {
            return Err(Error::Unsupported {
                instance: self.name.clone(),
                what: format!("{function} (canGetAndSetFMUstate is false)"),
            });
        }
        if !exported {
            return Err(Error::Unsupported {
                instance: self.name.clone(),
                what: format!("{function} (not exported by the library)"),
            });
        }
        Ok(())
    }

    /// Saves the FMU state; refused cleanly when the FMU declares canGetAndSetFMUstate="false".
    pub fn get_fmu_state(&mut self) -> Result<FmuState> {
        self.require_state_support("fmi2GetFMUstate")?;
        self.refuse_if_failed("fmi2GetFMUstate")?;
        let mut pointer: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: valid component; a null state asks the FMU to allocate a new one.
        let status = unsafe {
            self.fmu
                .binding
                .fmi2GetFMUstate(self.component, &mut pointer)
        };
        self.check("fmi2GetFMUstate", status)?;
        Ok(FmuState { pointer })
    }

    pub fn set_fmu_state(&mut self, state: &FmuState) -> Result<()> {
        self.require_state_support("fmi2SetFMUstate")?;
        self.refuse_if_failed("fmi2SetFMUstate")?;
        // SAFETY: `state` was produced by fmi2GetFMUstate of an instance of this FMU.
        let status = unsafe {
            self.fmu
                .binding
                .fmi2SetFMUstate(self.component, state.pointer)
        };
        self.check("fmi2SetFMUstate", status)
    }

    pub fn free_fmu_state(&mut self, state: FmuState) -> Result<()> {
        self.require_state_support("fmi2FreeFMUstate")?;
        let mut pointer = state.pointer;
        // SAFETY: `pointer` came from fmi2GetFMUstate of this instance and is freed once (moved in).
        let status = unsafe {
            self.fmu
                .binding
                .fmi2FreeFMUstate(self.component, &mut pointer)
        };
        self.check("fmi2FreeFMUstate", status)
    }

    /// The last message of status Warning or worse that the FMU logged, if not yet reported.
    pub fn take_last_problem(&self) -> Option<String> {
        self.log_context.take_last_problem()
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if self.phase == Phase::StepMode {
            // SAFETY: valid component in a state where fmi2Terminate is allowed; the result is ignored.
            let _ = unsafe { self.fmu.binding.fmi2Terminate(self.component) };
        }
        // SAFETY: valid component, freed exactly once; the callbacks are dropped after this call.
        unsafe { self.fmu.binding.fmi2FreeInstance(self.component) };
    }
}
