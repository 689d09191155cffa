//! A safe FMI 3.0 Co-Simulation instance: every call through [`Instance3::call`] (the watchdog,
//! the trace at `pamsim -vvv`, the status as `Result`), as on the FMI 2.0 side.

use std::ffi::{c_char, c_void};
use std::sync::Arc;

use fmi_sys::fmi3::{Fmi3Binding, fmi3Instance, fmi3Status};

use super::{Fmu3, Fmu3Inner};
use crate::Mode;
use crate::call::{self, Fmi2Call};
use crate::logging::{count_warning, status_from_raw};
use crate::me_step::{Driver, MeSettings};
use crate::{Error, Result, Status};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    Initialization,
    StepMode,
    Terminated,
    Failed,
}

/// What the FMU's log callback needs: the instance's name (boxed, lives as long as the instance).
struct LogTarget {
    name: String,
}

/// fmi3LogMessageCallback: the FMU's messages to the `log` crate (target `pamsim::fmu`).
unsafe extern "C" fn log_message(
    environment: *mut c_void,
    status: fmi3Status,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the FMU passes NUL-terminated strings valid for the call (FMI 3.0 2.3.1).
    let text = |pointer: *const c_char| unsafe { crate::logging::text(pointer) };
    // SAFETY: `environment` is the `LogTarget` box this instance owns, alive while it may log.
    let name = unsafe { (environment as *const LogTarget).as_ref() }
        .map(|t| t.name.as_str())
        .unwrap_or("?");
    let level = match status_from_raw(status) {
        Status::Ok => log::Level::Info,
        Status::Warning | Status::Discard | Status::Pending => log::Level::Warn,
        _ => log::Level::Error,
    };
    if level == log::Level::Warn {
        count_warning();
    }
    log::log!(target: "pamsim::fmu", level, "[{name}] [{}] {}", text(category), text(message));
}

/// One FMI 3.0 Co-Simulation instance of an [`Fmu3`] (event mode off, no early return).
pub struct Instance3 {
    instance: fmi3Instance,
    fmu: Arc<Fmu3Inner>,
    _log: Box<LogTarget>,
    phase: Phase,
    name: String,
    id: u64,
    /// The tolerance, start and stop time for fmi3EnterInitializationMode (the engine's
    /// `setup_experiment`).
    experiment: (Option<f64>, f64, Option<f64>),
    /// FMU states saved by this instance and not yet freed.
    states: Vec<fmi_sys::fmi3::fmi3FMUState>,
    /// A Model Exchange instance's integrator (taken out while it drives the instance).
    model_exchange: Option<Box<Driver>>,
}

impl std::fmt::Debug for Instance3 {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance3")
            .field("name", &self.name)
            .field("phase", &self.phase)
            .finish()
    }
}

// SAFETY: an FMI instance may be used from any one thread at a time (FMI 3.0 section 2.1.5);
// `Instance3` is not Sync and every call takes `&mut self`.
unsafe impl Send for Instance3 {}

/// Whether the library exports `name`.
pub(crate) fn exports(binding: &Fmi3Binding, name: &str) -> bool {
    match name {
        "fmi3InstantiateCoSimulation" => binding.fmi3InstantiateCoSimulation.is_ok(),
        "fmi3FreeInstance" => binding.fmi3FreeInstance.is_ok(),
        "fmi3EnterInitializationMode" => binding.fmi3EnterInitializationMode.is_ok(),
        "fmi3ExitInitializationMode" => binding.fmi3ExitInitializationMode.is_ok(),
        "fmi3Terminate" => binding.fmi3Terminate.is_ok(),
        "fmi3DoStep" => binding.fmi3DoStep.is_ok(),
        "fmi3GetFloat64" => binding.fmi3GetFloat64.is_ok(),
        "fmi3SetFloat64" => binding.fmi3SetFloat64.is_ok(),
        "fmi3InstantiateModelExchange" => binding.fmi3InstantiateModelExchange.is_ok(),
        "fmi3EnterEventMode" => binding.fmi3EnterEventMode.is_ok(),
        "fmi3UpdateDiscreteStates" => binding.fmi3UpdateDiscreteStates.is_ok(),
        "fmi3EnterContinuousTimeMode" => binding.fmi3EnterContinuousTimeMode.is_ok(),
        "fmi3CompletedIntegratorStep" => binding.fmi3CompletedIntegratorStep.is_ok(),
        "fmi3SetTime" => binding.fmi3SetTime.is_ok(),
        "fmi3SetContinuousStates" => binding.fmi3SetContinuousStates.is_ok(),
        "fmi3GetContinuousStateDerivatives" => binding.fmi3GetContinuousStateDerivatives.is_ok(),
        "fmi3GetEventIndicators" => binding.fmi3GetEventIndicators.is_ok(),
        "fmi3GetContinuousStates" => binding.fmi3GetContinuousStates.is_ok(),
        "fmi3GetNominalsOfContinuousStates" => binding.fmi3GetNominalsOfContinuousStates.is_ok(),
        _ => false,
    }
}

/// Typed fmi3Get*/fmi3Set* of the fixed-size types: one shape, one table.
macro_rules! typed_access {
    ($($get:ident $set:ident $cget:ident $cset:ident $t:ty;)*) => {$(
        #[doc = concat!("`", stringify!($cget), "`: the values of `references` one after the other")]
        #[doc = "(a scalar one, an array all its elements; `nValues` is `values.len()`)."]
        pub fn $get(&mut self, references: &[u32], values: &mut [$t]) -> Result<()> {
            check_lengths(references.len(), values.len());
            let (n, count, out) = (references.len(), values.len(), values.as_mut_ptr());
            if n == 0 { return Ok(()); }
            // SAFETY: `references` holds `n` and `values` `count` elements, both passed as such;
            // the function is checked to exist first.
            self.call(Fmi2Call::Fmi3Get, stringify!($cget), |b, i| match &b.$cget {
                Ok(f) => unsafe { f(i, references.as_ptr(), n, out, count) },
                Err(_) => MISSING,
            })
        }
        #[doc = concat!("`", stringify!($cset), "`: as the get, `nValues` is `values.len()`.")]
        pub fn $set(&mut self, references: &[u32], values: &[$t]) -> Result<()> {
            check_lengths(references.len(), values.len());
            let (n, count) = (references.len(), values.len());
            if n == 0 { return Ok(()); }
            // SAFETY: `references` holds `n` and `values` `count` elements, both passed as such;
            // the function is checked to exist first.
            self.call(Fmi2Call::Fmi3Set, stringify!($cset), |b, i| match &b.$cset {
                Ok(f) => unsafe { f(i, references.as_ptr(), n, values.as_ptr(), count) },
                Err(_) => MISSING,
            })
        }
    )*};
}

/// At least one value per value reference (an array has more): a caller's bug otherwise.
fn check_lengths(references: usize, values: usize) {
    assert!(
        values >= references,
        "{values} values for {references} value references"
    );
}

/// The status a missing optional function answers with (fmi3Error, logged as such).
pub(crate) const MISSING: fmi3Status = fmi_sys::fmi3::fmi3Status_fmi3Error;

impl Instance3 {
    pub(crate) fn new(
        fmu: &Fmu3,
        name: &str,
        logging_on: bool,
        mode: Mode,
        settings: &MeSettings,
    ) -> Result<Instance3> {
        settings.validate()?;
        let inner = Arc::clone(&fmu.inner);
        let c = |text: &str| crate::instance::c_string(text, "text");
        let (c_name, token, resources) = (
            c(name)?,
            c(&inner.description.instantiation_token)?,
            c(&inner.resource_path)?,
        );
        let mut log = Box::new(LogTarget {
            name: name.to_string(),
        });
        let environment: *mut LogTarget = &mut *log;
        let id = call::register_instance(&inner.archive_path.display().to_string(), name);
        let strings = (c_name.as_ptr(), token.as_ptr(), resources.as_ptr());
        let instance = match mode {
            // SAFETY: the strings live through the call; the environment box outlives the
            // instance; no intermediate variables, no intermediate-update callback (early return
            // not allowed).
            Mode::CoSimulation => call::guarded(Fmi2Call::Fmi3Instantiate, id, || unsafe {
                inner.binding.fmi3InstantiateCoSimulation(
                    strings.0,
                    strings.1,
                    strings.2,
                    false,
                    logging_on,
                    false,
                    false,
                    std::ptr::null(),
                    0,
                    environment.cast(),
                    Some(log_message),
                    None,
                )
            }),
            // SAFETY: as above; the function is exported (checked by `me::check_interface`).
            Mode::ModelExchange => call::guarded(Fmi2Call::Fmi3Instantiate, id, || unsafe {
                match &inner.binding.fmi3InstantiateModelExchange {
                    Ok(f) => f(
                        strings.0,
                        strings.1,
                        strings.2,
                        false,
                        logging_on,
                        environment.cast(),
                        Some(log_message),
                    ),
                    Err(_) => std::ptr::null_mut(),
                }
            }),
        };
        if instance.is_null() {
            call::unregister_instance(id);
            return Err(Error::Fmi {
                instance: name.to_string(),
                function: match mode {
                    Mode::CoSimulation => "fmi3InstantiateCoSimulation",
                    Mode::ModelExchange => "fmi3InstantiateModelExchange",
                },
                status: Status::Error,
                message: Some("returned NULL".into()),
            });
        }
        let model_exchange =
            (mode == Mode::ModelExchange).then(|| Box::new(super::me::driver(&inner, settings)));
        Ok(Instance3 {
            instance,
            fmu: inner,
            _log: log,
            phase: Phase::Instantiated,
            name: name.into(),
            id,
            experiment: (None, 0.0, None),
            states: Vec::new(),
            model_exchange,
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// The FMU this instance was made of.
    pub(crate) fn fmu(&self) -> &Fmu3Inner {
        &self.fmu
    }

    /// Keeps the tolerance, start and stop time for [`Instance3::enter_initialization_mode`]
    /// when it is called through the engine's [`crate::Component`].
    pub(crate) fn set_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) {
        self.experiment = (tolerance, start, stop);
    }

    /// The number of event instants a Model Exchange instance has handled.
    pub fn events(&self) -> u64 {
        self.model_exchange.as_ref().map_or(0, |d| d.events)
    }

    pub(crate) fn id(&self) -> u64 {
        self.id
    }

    pub(crate) fn states(&self) -> &[fmi_sys::fmi3::fmi3FMUState] {
        &self.states
    }

    pub(crate) fn states_mut(&mut self) -> &mut Vec<fmi_sys::fmi3::fmi3FMUState> {
        &mut self.states
    }

    pub(crate) fn experiment(&self) -> (Option<f64>, f64, Option<f64>) {
        self.experiment
    }

    /// The one choke point of the C calls: watchdog, trace, status into `Result`.
    pub(crate) fn call(
        &mut self,
        call: Fmi2Call,
        function: &'static str,
        ffi: impl FnOnce(&Fmi3Binding, fmi3Instance) -> fmi3Status,
    ) -> Result<()> {
        if self.phase == Phase::Failed {
            return Err(self.failed(
                function,
                Status::Error,
                Some("instance failed earlier".into()),
            ));
        }
        let (binding, instance) = (&self.fmu.binding, self.instance);
        let raw = call::guarded(call, self.id, || ffi(binding, instance));
        if call::tracing() {
            log::trace!(target: "pamsim::fmi", "[{}] {function} -> {:?}", self.name, status_from_raw(raw));
        }
        match status_from_raw(raw) {
            Status::Ok => Ok(()),
            Status::Warning => {
                count_warning();
                log::warn!(target: "pamsim::fmu", "[{}] {function} returned fmi3Warning", self.name);
                Ok(())
            }
            Status::Discard => Err(Error::Discard {
                instance: self.name.clone(),
                function,
                message: None,
            }),
            status => {
                self.phase = Phase::Failed;
                Err(self.failed(function, status, None))
            }
        }
    }

    fn failed(&self, function: &'static str, status: Status, message: Option<String>) -> Error {
        Error::Fmi {
            instance: self.name.clone(),
            function,
            status,
            message,
        }
    }

    /// fmi3EnterInitializationMode(tolerance, startTime, stopTime).
    pub fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()> {
        self.experiment = (tolerance, start, stop);
        let (tolerance_defined, tolerance) = (tolerance.is_some(), tolerance.unwrap_or(0.0));
        let (stop_defined, stop) = (stop.is_some(), stop.unwrap_or(0.0));
        // SAFETY: valid instance, plain values.
        self.call(
            Fmi2Call::Fmi3EnterInitializationMode,
            "fmi3EnterInitializationMode",
            |b, i| unsafe {
                b.fmi3EnterInitializationMode(
                    i,
                    tolerance_defined,
                    tolerance,
                    start,
                    stop_defined,
                    stop,
                )
            },
        )?;
        self.phase = Phase::Initialization;
        Ok(())
    }

    /// fmi3ExitInitializationMode: into step mode (event mode is not used).
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        // SAFETY: valid instance.
        self.call(
            Fmi2Call::Fmi3ExitInitializationMode,
            "fmi3ExitInitializationMode",
            |b, i| unsafe { b.fmi3ExitInitializationMode(i) },
        )?;
        self.phase = Phase::StepMode;
        if let Some(mut driver) = self.model_exchange.take() {
            // Model Exchange: the FMU is in Event Mode now (FMI 3.0 section 3.2).
            let result = driver.start(self, self.experiment.1);
            self.model_exchange = Some(driver);
            result?;
        }
        Ok(())
    }

    /// One communication step. `terminateSimulation` comes back as [`Error::Terminated`] (the
    /// values at its `lastSuccessfulTime` are valid), a Discard as [`Error::Discard`].
    pub fn do_step(&mut self, time: f64, step: f64, no_set_prior: bool) -> Result<()> {
        if let Some(mut driver) = self.model_exchange.take() {
            let result = driver.advance(self, time + step);
            self.model_exchange = Some(driver);
            return result;
        }
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, time + step);
        let outs = (
            &mut event as *mut bool,
            &mut terminate as *mut bool,
            &mut early as *mut bool,
            &mut last as *mut f64,
        );
        // SAFETY: valid instance; the four out-pointers point to locals that outlive the call.
        self.call(Fmi2Call::Fmi3DoStep, "fmi3DoStep", |b, i| unsafe {
            b.fmi3DoStep(i, time, step, no_set_prior, outs.0, outs.1, outs.2, outs.3)
        })?;
        if terminate {
            return Err(Error::Terminated {
                instance: self.name.clone(),
                time: last,
            });
        }
        Ok(())
    }

    /// fmi3Terminate, from initialization or step mode.
    pub fn terminate(&mut self) -> Result<()> {
        if !matches!(self.phase, Phase::StepMode | Phase::Initialization) {
            return Ok(());
        }
        // SAFETY: valid instance.
        self.call(Fmi2Call::Fmi3Terminate, "fmi3Terminate", |b, i| unsafe {
            b.fmi3Terminate(i)
        })?;
        self.phase = Phase::Terminated;
        Ok(())
    }

    /// fmi3Reset: back to the instantiated state (before initialisation).
    pub fn reset(&mut self) -> Result<()> {
        // SAFETY: valid instance; a missing fmi3Reset answers fmi3Error.
        self.call(Fmi2Call::Fmi3Reset, "fmi3Reset", |b, i| {
            match &b.fmi3Reset {
                Ok(f) => unsafe { f(i) },
                Err(_) => MISSING,
            }
        })?;
        self.phase = Phase::Instantiated;
        Ok(())
    }

    typed_access! {
        get_float64 set_float64 fmi3GetFloat64 fmi3SetFloat64 f64;
        get_float32 set_float32 fmi3GetFloat32 fmi3SetFloat32 f32;
        get_int8 set_int8 fmi3GetInt8 fmi3SetInt8 i8;
        get_uint8 set_uint8 fmi3GetUInt8 fmi3SetUInt8 u8;
        get_int16 set_int16 fmi3GetInt16 fmi3SetInt16 i16;
        get_uint16 set_uint16 fmi3GetUInt16 fmi3SetUInt16 u16;
        get_int32 set_int32 fmi3GetInt32 fmi3SetInt32 i32;
        get_uint32 set_uint32 fmi3GetUInt32 fmi3SetUInt32 u32;
        get_int64 set_int64 fmi3GetInt64 fmi3SetInt64 i64;
        get_uint64 set_uint64 fmi3GetUInt64 fmi3SetUInt64 u64;
        get_boolean set_boolean fmi3GetBoolean fmi3SetBoolean bool;
    }
}

impl Drop for Instance3 {
    fn drop(&mut self) {
        if self.phase != Phase::Failed {
            for mut pointer in std::mem::take(&mut self.states) {
                let out: *mut fmi_sys::fmi3::fmi3FMUState = &mut pointer;
                // SAFETY: a state this instance saved and did not free; freed once here.
                let _ = self.call(Fmi2Call::Fmi3State, "fmi3FreeFMUState", |b, i| {
                    match &b.fmi3FreeFMUState {
                        Ok(f) => unsafe { f(i, out) },
                        Err(_) => MISSING,
                    }
                });
            }
        }
        if self.phase == Phase::StepMode {
            let _ = self.terminate();
        }
        let (binding, instance) = (&self.fmu.binding, self.instance);
        // SAFETY: the instance was created by this binding and is freed exactly once.
        call::guarded(Fmi2Call::Fmi3FreeInstance, self.id, || unsafe {
            binding.fmi3FreeInstance(instance)
        });
        call::unregister_instance(self.id);
    }
}
