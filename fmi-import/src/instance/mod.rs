//! A safe, typed FMI 2.0 instance: Co-Simulation, or Model Exchange driven by [`crate::me_step`].
//!
//! Every C call goes through [`Instance::call`], the one choke point: it runs the call under the
//! watchdog ([`super::call`]), logs it at `trace` level with its arguments and status (`pamsim -vvv`)
//! and turns its `fmi2Status` into `Result`. The callback table and the logger context are boxed and
//! owned by the instance, so they live exactly as long as the FMU may use them; `Drop` frees the FMU
//! states this instance saved and not yet freed, terminates (when initialised and not failed) and
//! frees the instance.

use std::ffi::CString;
use std::sync::Arc;

use fmi_sys::fmi2::{
    Fmi2Binding, fmi2CallbackFunctions, fmi2Component, fmi2ComponentEnvironment, fmi2FMUstate,
    fmi2Status, fmi2Status_fmi2Discard, fmi2Status_fmi2OK, fmi2Status_fmi2Warning, fmi2String,
    fmi2Type_fmi2CoSimulation, fmi2Type_fmi2ModelExchange,
};
use fmi_sys::fmi2::{
    fmi2Boolean as fmi2_sys_boolean, fmi2StatusKind_fmi2LastSuccessfulTime,
    fmi2StatusKind_fmi2Terminated,
};

mod state;

use super::call::{self, Fmi2Call, list};
use super::logging::{
    LogContext, count_warning, pamsim_allocate_memory, pamsim_free_memory, pamsim_logger,
    status_from_raw,
};
use super::me_step::{Driver, MeSettings};
use super::{Fmu, FmuInner, Mode, Value};
use crate::Status;
use crate::{Error, Result};
use model_description::BaseType;

/// The get/set pairs whose C buffers are plain arrays of one type (fmi2Real, fmi2Integer and
/// fmi2Boolean as `int`): one shape, generated from a table (`get set type: C-get C-set calls`).
macro_rules! typed_access {
    ($($vis:vis $get:ident $set:ident $t:ty: $cget:ident $cset:ident $call_get:ident $call_set:ident;)*) => {$(
        #[doc = concat!("`", stringify!($cget), "`: one value per value reference.")]
        $vis fn $get(&mut self, references: &[u32], values: &mut [$t]) -> Result<()> {
            assert_eq!(references.len(), values.len(), "one value per value reference");
            if references.is_empty() {
                return Ok(());
            }
            let out = values.as_mut_ptr();
            self.call(
                Fmi2Call::$call_get,
                // SAFETY: both buffers hold `references.len()` elements.
                |binding, component| unsafe {
                    binding.$cget(component, references.as_ptr(), references.len(), out)
                },
                || format!("vr={}, value={}", list(references), list(values)),
            )
        }

        #[doc = concat!("`", stringify!($cset), "`: one value per value reference.")]
        $vis fn $set(&mut self, references: &[u32], values: &[$t]) -> Result<()> {
            assert_eq!(references.len(), values.len(), "one value per value reference");
            if references.is_empty() {
                return Ok(());
            }
            self.call(
                Fmi2Call::$call_set,
                // SAFETY: both buffers hold `references.len()` elements and are only read.
                |binding, component| unsafe {
                    binding.$cset(component, references.as_ptr(), references.len(), values.as_ptr())
                },
                || format!("vr={}, value={}", list(references), list(values)),
            )
        }
    )*};
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    Initialization,
    StepMode,
    Terminated,
    /// After fmi2Error or fmi2Fatal: only fmi2FreeInstance is called.
    Failed,
}

/// A saved FMU state (fmi2GetFMUstate), tied to the instance that saved it: only that instance
/// restores or frees it, and a state never freed is released with the instance.
#[derive(Debug)]
pub struct FmuState {
    pointer: fmi2FMUstate,
    owner: u64,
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
    /// Process-unique id: ties FMU states to this instance, names it for the watchdog.
    id: u64,
    /// FMU states saved by this instance and not yet freed.
    states: Vec<fmi2FMUstate>,
    /// A Model Exchange instance's integrator (taken out while it drives the instance).
    model_exchange: Option<Box<Driver>>,
    interface: Mode,
    start_time: f64,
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
// through the Arc. The saved states are only handed back to this instance. Instances are Send, not
// Sync.
unsafe impl Send for Instance {}

pub(crate) fn c_string(text: &str, what: &str) -> Result<CString> {
    CString::new(text).map_err(|_| Error::Usage(format!("{what} `{text}` contains a NUL byte")))
}

fn status_name(raw: fmi2Status) -> String {
    status_from_raw(raw).to_string()
}

impl Instance {
    pub(super) fn new(
        fmu: &Fmu,
        instance_name: &str,
        logging_on: bool,
        interface: Mode,
        settings: &MeSettings,
    ) -> Result<Instance> {
        settings.validate()?;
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
        let id = call::register_instance(&inner.archive_path.display().to_string(), instance_name);
        let visible = 0;
        let fmu_type = match interface {
            Mode::CoSimulation => fmi2Type_fmi2CoSimulation,
            Mode::ModelExchange => fmi2Type_fmi2ModelExchange,
        };
        // SAFETY: the strings are NUL-terminated and alive for the call; `callbacks` and the logger
        // context it points to are boxed and owned by the Instance, which frees the component first.
        let component = call::guarded(Fmi2Call::Instantiate, id, || unsafe {
            inner.binding.fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                visible,
                i32::from(logging_on),
            )
        });
        if call::tracing() {
            call::trace(
                instance_name,
                Fmi2Call::Instantiate,
                &format!(
                    "instanceName={instance_name:?}, fmuType={interface}, fmuGUID={:?}, fmuResourceLocation={:?}, visible=false, loggingOn={logging_on}",
                    description.guid, inner.resource_uri
                ),
                if component.is_null() {
                    "NULL"
                } else {
                    "instance"
                },
            );
        }
        if component.is_null() {
            call::unregister_instance(id);
            return Err(Error::Fmi {
                instance: instance_name.to_string(),
                function: "fmi2Instantiate",
                status: Status::Error,
                message: log_context
                    .take_last_problem()
                    .or(Some("returned NULL".into())),
            });
        }
        let can_get_and_set_state = match interface {
            Mode::CoSimulation => description
                .co_simulation
                .as_ref()
                .is_some_and(|c| c.can_get_and_set_fmu_state),
            Mode::ModelExchange => description
                .model_exchange
                .as_ref()
                .is_some_and(|m| m.can_get_and_set_fmu_state),
        };
        let model_exchange = match (interface, &description.model_exchange) {
            (Mode::ModelExchange, Some(me)) => Some(Box::new(Driver::new(
                settings,
                description.model_structure.derivatives.len(),
                description.number_of_event_indicators.unwrap_or(0) as usize,
                !me.completed_integrator_step_not_needed,
            ))),
            _ => None,
        };
        Ok(Instance {
            component,
            fmu: inner,
            _callbacks: callbacks,
            log_context,
            phase: Phase::Instantiated,
            can_get_and_set_state,
            name: instance_name.to_string(),
            id,
            states: Vec::new(),
            model_exchange,
            interface,
            start_time: 0.0,
        })
    }

    /// The interface this instance was made for.
    pub fn interface(&self) -> Mode {
        self.interface
    }

    /// The number of event instants a Model Exchange instance has handled (initialisation included).
    pub fn events(&self) -> u64 {
        self.model_exchange.as_ref().map_or(0, |d| d.events)
    }

    /// The solver counts of a Model Exchange instance.
    pub fn solver_stats(&self) -> Option<ode::Stats> {
        self.model_exchange.as_ref().map(|d| d.stats())
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// The model description of this instance's FMU.
    pub fn description(&self) -> &model_description::ModelDescription {
        &self.fmu.description
    }

    /// The one choke point of every FMI call on the instance: runs `ffi` under the watchdog, traces
    /// the call (`arguments` is evaluated after the call, only when tracing, so it may show outputs)
    /// and converts the status.
    pub(crate) fn call(
        &mut self,
        function: Fmi2Call,
        ffi: impl FnOnce(&Fmi2Binding, fmi2Component) -> fmi2Status,
        arguments: impl FnOnce() -> String,
    ) -> Result<()> {
        let binding = &self.fmu.binding;
        let component = self.component;
        let raw = call::guarded(function, self.id, || ffi(binding, component));
        if call::tracing() {
            call::trace(&self.name, function, &arguments(), &status_name(raw));
        }
        self.check(function.name(), raw)
    }

    /// The one conversion of `fmi2Status` into `Result`. A Warning is reported (logged and counted)
    /// and passes; a Discard leaves the instance usable; worse fails the instance.
    fn check(&mut self, function: &'static str, raw: u32) -> Result<()> {
        #[allow(non_upper_case_globals)]
        match raw {
            fmi2Status_fmi2OK => Ok(()),
            fmi2Status_fmi2Warning => {
                if !self.log_context.take_warned() {
                    count_warning();
                    log::warn!(target: "pamsim::fmu", "[{}] {function} returned fmi2Warning", self.name);
                }
                let _ = self.log_context.take_last_problem();
                Ok(())
            }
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

    pub(crate) fn refuse_if_failed(&self, function: &'static str) -> Result<()> {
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
        self.call(
            Fmi2Call::SetDebugLogging,
            // SAFETY: valid component; zero categories means all categories (nullptr allowed then).
            |binding, component| unsafe {
                binding.fmi2SetDebugLogging(component, i32::from(on), 0, std::ptr::null())
            },
            || format!("loggingOn={on}, nCategories=0"),
        )
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<()> {
        self.refuse_if_failed("fmi2SetupExperiment")?;
        self.start_time = start_time;
        self.call(
            Fmi2Call::SetupExperiment,
            // SAFETY: valid component, plain values.
            |binding, component| unsafe {
                binding.fmi2SetupExperiment(
                    component,
                    i32::from(tolerance.is_some()),
                    tolerance.unwrap_or(0.0),
                    start_time,
                    i32::from(stop_time.is_some()),
                    stop_time.unwrap_or(0.0),
                )
            },
            || format!("tolerance={tolerance:?}, startTime={start_time:?}, stopTime={stop_time:?}"),
        )
    }

    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        self.refuse_if_failed("fmi2EnterInitializationMode")?;
        self.call(
            Fmi2Call::EnterInitializationMode,
            // SAFETY: valid component.
            |binding, component| unsafe { binding.fmi2EnterInitializationMode(component) },
            String::new,
        )?;
        self.phase = Phase::Initialization;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        self.refuse_if_failed("fmi2ExitInitializationMode")?;
        self.call(
            Fmi2Call::ExitInitializationMode,
            // SAFETY: valid component.
            |binding, component| unsafe { binding.fmi2ExitInitializationMode(component) },
            String::new,
        )?;
        self.phase = Phase::StepMode;
        if let Some(mut driver) = self.model_exchange.take() {
            let result = driver.start(self, self.start_time);
            self.model_exchange = Some(driver);
            result?;
        }
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<()> {
        // FMI 2.0 allows fmi2Terminate only after initialisation (issue 9 item 12: an instance
        // still in initialisation mode is only freed).
        if self.phase != Phase::StepMode {
            return Ok(());
        }
        self.call(
            Fmi2Call::Terminate,
            // SAFETY: valid component.
            |binding, component| unsafe { binding.fmi2Terminate(component) },
            String::new,
        )?;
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
        self.call(
            Fmi2Call::Reset,
            // SAFETY: valid component; fmi2Reset is exported (checked above).
            |binding, component| unsafe { binding.fmi2Reset(component) },
            String::new,
        )?;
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
        if let Some(mut driver) = self.model_exchange.take() {
            let result = driver.advance(self, current_time + step_size);
            self.model_exchange = Some(driver);
            return result;
        }
        let result = self.call(
            Fmi2Call::DoStep,
            // SAFETY: valid component, plain values.
            |binding, component| unsafe {
                binding.fmi2DoStep(
                    component,
                    current_time,
                    step_size,
                    i32::from(no_set_fmu_state_prior),
                )
            },
            || {
                format!(
                    "currentCommunicationPoint={current_time:?}, communicationStepSize={step_size:?}, noSetFMUStatePriorToCurrentPoint={no_set_fmu_state_prior}"
                )
            },
        );
        match result {
            Err(Error::Discard { .. }) if self.terminated() => Err(Error::Terminated {
                instance: self.name.clone(),
                time: self
                    .last_successful_time()
                    .unwrap_or(current_time + step_size),
            }),
            other => other,
        }
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)` after a Discard: whether the FMU ended the
    /// simulation (false when the function is missing or does not answer OK).
    fn terminated(&mut self) -> bool {
        if self.fmu.binding.fmi2GetBooleanStatus.is_err() {
            return false;
        }
        let mut value: fmi2_sys_boolean = 0;
        let out: *mut fmi2_sys_boolean = &mut value;
        let asked = self.call(
            Fmi2Call::GetBooleanStatus,
            // SAFETY: valid component; `out` points to one fmi2Boolean that outlives the call.
            |binding, component| unsafe {
                binding.fmi2GetBooleanStatus(component, fmi2StatusKind_fmi2Terminated, out)
            },
            || "s=fmi2Terminated".into(),
        );
        asked.is_ok() && value != 0
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`, None when missing or not answered OK.
    fn last_successful_time(&mut self) -> Option<f64> {
        if self.fmu.binding.fmi2GetRealStatus.is_err() {
            return None;
        }
        let mut value = f64::NAN;
        let out: *mut f64 = &mut value;
        let asked = self.call(
            Fmi2Call::GetRealStatus,
            // SAFETY: valid component; `out` points to one fmi2Real that outlives the call.
            |binding, component| unsafe {
                binding.fmi2GetRealStatus(component, fmi2StatusKind_fmi2LastSuccessfulTime, out)
            },
            || "s=fmi2LastSuccessfulTime".into(),
        );
        (asked.is_ok() && value.is_finite()).then_some(value)
    }

    typed_access! {
        pub get_real set_real f64: fmi2GetReal fmi2SetReal GetReal SetReal;
        pub get_integer set_integer i32: fmi2GetInteger fmi2SetInteger GetInteger SetInteger;
        get_boolean_raw set_boolean_raw i32: fmi2GetBoolean fmi2SetBoolean GetBoolean SetBoolean;
    }

    /// fmi2GetBoolean, as Rust `bool`s.
    pub fn get_boolean(&mut self, references: &[u32], values: &mut [bool]) -> Result<()> {
        let mut raw = vec![0i32; values.len()];
        self.get_boolean_raw(references, &mut raw)?;
        for (value, raw) in values.iter_mut().zip(raw) {
            *value = raw != 0;
        }
        Ok(())
    }

    /// fmi2SetBoolean, from Rust `bool`s.
    pub fn set_boolean(&mut self, references: &[u32], values: &[bool]) -> Result<()> {
        let raw: Vec<i32> = values.iter().map(|v| i32::from(*v)).collect();
        self.set_boolean_raw(references, &raw)
    }

    pub fn get_string(&mut self, references: &[u32]) -> Result<Vec<String>> {
        if references.is_empty() {
            return Ok(Vec::new());
        }
        let mut raw: Vec<fmi2String> = vec![std::ptr::null(); references.len()];
        let out = raw.as_mut_ptr();
        self.call(
            Fmi2Call::GetString,
            // SAFETY: both buffers hold `references.len()` elements; the FMU fills pointers to
            // strings it owns.
            |binding, component| unsafe {
                binding.fmi2GetString(component, references.as_ptr(), references.len(), out)
            },
            || format!("vr={}", list(references)),
        )?;
        Ok(raw
            .into_iter()
            // SAFETY: null or the FMU's strings, valid until the next call into this instance; copied now.
            .map(|pointer| unsafe { super::logging::text(pointer) })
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
        self.call(
            Fmi2Call::SetString,
            // SAFETY: both buffers hold `references.len()` elements; the strings outlive the call (FMI
            // 2.0 says the FMU copies them).
            |binding, component| unsafe {
                binding.fmi2SetString(
                    component,
                    references.as_ptr(),
                    references.len(),
                    pointers.as_ptr(),
                )
            },
            || format!("vr={}, value={}", list(references), list(values)),
        )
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

    /// The last message of status Warning or worse that the FMU logged, if not yet reported.
    pub fn take_last_problem(&self) -> Option<String> {
        self.log_context.take_last_problem()
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if self.phase != Phase::Failed && self.fmu.binding.fmi2FreeFMUstate.is_ok() {
            for mut pointer in std::mem::take(&mut self.states) {
                let out = &mut pointer as *mut fmi2FMUstate;
                // SAFETY: a state this instance saved and did not free; freed exactly once here.
                let _ = self.call(
                    Fmi2Call::FreeFmuState,
                    |binding, component| unsafe { binding.fmi2FreeFMUstate(component, out) },
                    || "FMUstate (left by the importer)".into(),
                );
            }
        }
        if self.phase == Phase::StepMode {
            // SAFETY: valid component in a state where fmi2Terminate is allowed; the result is ignored.
            let _ = self.call(
                Fmi2Call::Terminate,
                |binding, component| unsafe { binding.fmi2Terminate(component) },
                String::new,
            );
        }
        let binding = &self.fmu.binding;
        let component = self.component;
        // SAFETY: valid component, freed exactly once; the callbacks are dropped after this call.
        call::guarded(Fmi2Call::FreeInstance, self.id, || unsafe {
            binding.fmi2FreeInstance(component)
        });
        if call::tracing() {
            call::trace(&self.name, Fmi2Call::FreeInstance, "", "void");
        }
        self.log_context.flush_repeats();
        call::unregister_instance(self.id);
    }
}
