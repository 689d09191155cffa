//! The bodies of the exported `fmi3*` functions of a Co-Simulation FMU without Event Mode, generic over
//! the model, over the same [`Instance`] as the FMI 2.0 glue. Pointer arguments are checked for NULL and
//! turned into slices at the top of each function; every body runs under `catch_unwind`.

use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use fmi_sys::fmi3::*;

use super::state::Function;
use crate::CoSimModel;
use crate::instance::{Instance, Refusal, Snapshot};
use crate::interface::{Context, ModelStatus, WARNING_CATEGORY};
use crate::state::State;

pub(crate) const OK: fmi3Status = fmi3Status_fmi3OK;
const WARNING: fmi3Status = fmi3Status_fmi3Warning;
const DISCARD: fmi3Status = fmi3Status_fmi3Discard;
pub(crate) const ERROR: fmi3Status = fmi3Status_fmi3Error;
const FATAL: fmi3Status = fmi3Status_fmi3Fatal;

/// An FMI 3.0 instance as the importer holds it: its logger, the safe instance and the FMU states it
/// handed out (freed with it; a pointer not in the list is refused).
pub struct Component<M> {
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    pub(crate) inner: Instance<M>,
    pub(crate) states: Vec<*mut Snapshot<M>>,
}

impl<M> Drop for Component<M> {
    fn drop(&mut self) {
        for state in self.states.drain(..) {
            // SAFETY: every pointer in the list came from Box::into_raw in `adopt_state` and leaves the
            // list when fmi3FreeFMUState frees it, so each is freed exactly once.
            drop(unsafe { Box::from_raw(state) });
        }
    }
}

pub(crate) fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).expect("NUL bytes were replaced")
}

/// Calls the importer's logger (FMI 3.0's is not variadic: the message is passed as it is).
fn call_logger(
    environment: fmi3InstanceEnvironment,
    logger: fmi3LogMessageCallback,
    status: fmi3Status,
    category: &str,
    message: &str,
) {
    if let Some(logger) = logger {
        let category = c_string(category);
        let message = c_string(message);
        // SAFETY: the logger is the importer's function pointer given to fmi3InstantiateCoSimulation,
        // valid until fmi3FreeInstance; both strings are NUL-terminated CStrings alive for the call.
        unsafe { logger(environment, status, category.as_ptr(), message.as_ptr()) }
    }
}

impl<M> Component<M> {
    /// The state behind `pointer` when this instance made it; other pointers are refused.
    pub(crate) fn own_state(&mut self, pointer: fmi3FMUState) -> Result<&mut Snapshot<M>, Refusal> {
        let pointer = pointer.cast::<Snapshot<M>>();
        if pointer.is_null() {
            return Err(Refusal::error("FMUState is NULL"));
        }
        if !self.states.contains(&pointer) {
            return Err(Refusal::error(
                "FMUState was not made by this instance (or was freed already)",
            ));
        }
        // SAFETY: the pointer is one of this instance's live states (checked above).
        Ok(unsafe { &mut *pointer })
    }

    pub(crate) fn adopt_state(&mut self, snapshot: Snapshot<M>) -> fmi3FMUState {
        let pointer = Box::into_raw(Box::new(snapshot));
        self.states.push(pointer);
        pointer.cast()
    }
}

impl<M: CoSimModel> Component<M> {
    pub(crate) fn log(&self, status: fmi3Status, category: &str, message: &str) {
        call_logger(
            self.environment,
            self.log_message,
            status,
            category,
            message,
        );
    }

    /// Discards, errors and fatal errors are always logged. A Discard of fmi3DoStep leaves the
    /// instance in StepFailed, of another function as it was; an Error moves it to Error, a Fatal
    /// to Fatal.
    fn log_refusal(&mut self, function: Function, refusal: &Refusal) -> fmi3Status {
        let (status, category) = match refusal.status {
            ModelStatus::Discard => (DISCARD, "logStatusDiscard"),
            ModelStatus::Error => (ERROR, "logStatusError"),
            ModelStatus::Fatal => (FATAL, "logStatusFatal"),
        };
        self.log(
            status,
            category,
            &format!("{}: {}", function.name(), refusal.message),
        );
        let state = &mut self.inner.snapshot.state;
        match refusal.status {
            ModelStatus::Fatal => *state = State::Fatal,
            _ if *state == State::Fatal => {}
            ModelStatus::Discard if function == Function::DoStep => *state = State::StepFailed,
            ModelStatus::Discard => {}
            ModelStatus::Error => *state = State::Error,
        }
        status
    }

    /// Sends the queued messages; returns whether one was a warning.
    fn flush_messages(&mut self) -> bool {
        if self.inner.context.messages.borrow().is_empty() {
            return false;
        }
        let messages: Vec<(&'static str, String)> =
            self.inner.context.messages.borrow_mut().drain(..).collect();
        let mut warned = false;
        for (category, message) in messages {
            if category == WARNING_CATEGORY {
                warned = true;
                self.log(WARNING, category, &message);
            } else if self.inner.logs(category) {
                self.log(OK, category, &message);
            }
        }
        warned
    }

    pub(crate) fn log_event(&self, message: impl FnOnce() -> String) {
        if self.inner.logs("logEvents") {
            self.log(OK, "logEvents", &message());
        }
    }
}

pub(crate) fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "a panic without a message".into()
    }
}

/// Runs `body` on the instance behind `instance`: NULL check, the state table's guard, panic
/// firewall, status conversion.
///
/// # Safety
/// `instance` is NULL or a pointer returned by [`instantiate_co_simulation`] for the same model type
/// and not yet freed.
pub(crate) unsafe fn with_instance<M: CoSimModel>(
    instance: fmi3Instance,
    function: Function,
    body: impl FnOnce(&mut Component<M>) -> Result<fmi3Status, Refusal>,
) -> fmi3Status {
    if instance.is_null() {
        return ERROR;
    }
    let component = instance.cast::<Component<M>>();
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: by the contract, `component` points to a live Component<M> that only this call
        // uses (FMI forbids concurrent calls on one instance).
        let comp = unsafe { &mut *component };
        let state = comp.inner.state();
        let allowed = if function.allowed_in(state) {
            Ok(())
        } else if function.allowed_states() == 0 {
            Err(Refusal::error(
                "not supported by this FMU (see its capability flags in modelDescription.xml: Co-Simulation without Event Mode, clocks or derivatives)",
            ))
        } else {
            Err(Refusal::error(format!(
                "{} is not allowed in state {state:?}",
                function.name()
            )))
        };
        let status = match allowed.and_then(|()| body(comp)) {
            Ok(status) => status,
            Err(refusal) => comp.log_refusal(function, &refusal),
        };
        if comp.flush_messages() && status == OK {
            WARNING
        } else {
            status
        }
    }));
    result.unwrap_or_else(|payload| {
        // SAFETY: the borrow inside the closure ended with the unwind; the Component is still
        // allocated. It may be inconsistent, which is why it goes to the Fatal state.
        let comp = unsafe { &mut *component };
        let refusal = Refusal::fatal(format!("panic: {}", panic_message(payload.as_ref())));
        comp.log_refusal(function, &refusal)
    })
}

/// A read-only slice from a C array; NULL is fine when `n` is 0.
///
/// # Safety
/// When `n > 0` and `ptr` is not NULL, `ptr` points to `n` readable elements.
pub(crate) unsafe fn input_slice<'a, T>(
    ptr: *const T,
    n: usize,
    what: &str,
) -> Result<&'a [T], Refusal> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(Refusal::error(format!("{what} is NULL for {n} elements")));
    }
    // SAFETY: non-NULL and, by the caller's contract, valid for n elements.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// A writable slice from a C array; NULL is fine when `n` is 0.
///
/// # Safety
/// When `n > 0` and `ptr` is not NULL, `ptr` points to `n` writable elements.
pub(crate) unsafe fn output_slice<'a, T>(
    ptr: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], Refusal> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(Refusal::error(format!("{what} is NULL for {n} elements")));
    }
    // SAFETY: non-NULL and, by the caller's contract, valid and writable for n elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// A Rust string from a C string argument.
///
/// # Safety
/// `ptr` is NULL or a NUL-terminated string.
pub(crate) unsafe fn text(ptr: fmi3String, what: &str) -> Result<String, Refusal> {
    if ptr.is_null() {
        return Err(Refusal::error(format!("{what} is NULL")));
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    let c = unsafe { CStr::from_ptr(ptr) };
    c.to_str()
        .map(str::to_owned)
        .map_err(|_| Refusal::error(format!("{what} is not UTF-8")))
}

/// `fmi3GetVersion`.
pub fn version() -> *const c_char {
    c"3.0".as_ptr()
}

/// What fmi3InstantiateCoSimulation was given, besides the callbacks.
pub struct InstantiateArguments {
    /// `instanceName`.
    pub instance_name: fmi3String,
    /// `instantiationToken`.
    pub token: fmi3String,
    /// `resourcePath`: an absolute path with a trailing separator, or NULL.
    pub resource_path: fmi3String,
    /// `loggingOn`.
    pub logging_on: bool,
    /// `eventModeUsed`: must be false (hasEventMode="false").
    pub event_mode_used: bool,
    /// `nRequiredIntermediateVariables`: must be 0 (providesIntermediateUpdate="false").
    pub required_intermediate: usize,
}

/// Checks the arguments of fmi3InstantiateCoSimulation; the context of the instance or the reason.
///
/// # Safety
/// The string arguments are NULL or NUL-terminated.
unsafe fn instantiation_context<M: CoSimModel>(
    args: &InstantiateArguments,
) -> Result<Context, String> {
    // SAFETY: NULL or NUL-terminated by the contract.
    let name = unsafe { text(args.instance_name, "instanceName") }.unwrap_or_default();
    if name.is_empty() {
        return Err("instanceName is NULL or empty".into());
    }
    let expected = M::interface().instantiation_token();
    // SAFETY: NULL or NUL-terminated by the contract.
    match unsafe { text(args.token, "instantiationToken") } {
        Ok(token) if token == expected => {}
        Ok(token) => {
            return Err(format!(
                "instantiationToken {token} does not match this FMU's {expected}"
            ));
        }
        Err(r) => return Err(r.message),
    }
    if args.event_mode_used {
        return Err("eventModeUsed is true, but this FMU declares hasEventMode=\"false\"".into());
    }
    if args.required_intermediate > 0 {
        return Err(format!(
            "{} required intermediate variables, but this FMU declares providesIntermediateUpdate=\"false\"",
            args.required_intermediate
        ));
    }
    let resource_dir = if args.resource_path.is_null() {
        None
    } else {
        // SAFETY: non-NULL and NUL-terminated by the contract.
        Some(PathBuf::from(
            unsafe { text(args.resource_path, "resourcePath") }.map_err(|r| r.message)?,
        ))
    };
    Ok(Context {
        instance_name: name,
        resource_dir,
        ..Default::default()
    })
}

/// `fmi3InstantiateCoSimulation`: NULL, with a logged reason, for a wrong token, Event Mode or
/// intermediate variables asked for, or no instance name.
///
/// # Safety
/// String arguments are NULL or NUL-terminated; `log_message` is NULL or a valid logger.
pub unsafe fn instantiate_co_simulation<M: CoSimModel>(
    args: InstantiateArguments,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| -> fmi3Instance {
        // SAFETY: forwarded contract.
        match unsafe { instantiation_context::<M>(&args) } {
            Ok(context) => {
                let component = Component::<M> {
                    environment,
                    log_message,
                    inner: Instance::new(context, args.logging_on),
                    states: Vec::new(),
                };
                component.log_event(|| {
                    format!(
                        "fmi3InstantiateCoSimulation: {} instantiated",
                        M::interface().model_identifier
                    )
                });
                Box::into_raw(Box::new(component)).cast()
            }
            Err(message) => {
                call_logger(
                    environment,
                    log_message,
                    ERROR,
                    "logStatusError",
                    &format!("fmi3InstantiateCoSimulation: {message}"),
                );
                std::ptr::null_mut()
            }
        }
    }));
    result.unwrap_or_else(|payload| {
        call_logger(
            environment,
            log_message,
            FATAL,
            "logStatusFatal",
            &format!(
                "fmi3InstantiateCoSimulation: panic: {}",
                panic_message(payload.as_ref())
            ),
        );
        std::ptr::null_mut()
    })
}

/// `fmi3InstantiateModelExchange` and `fmi3InstantiateScheduledExecution`: this FMU is
/// Co-Simulation only; NULL with a logged reason.
pub fn instantiate_unsupported<M: CoSimModel>(
    interface_type: &str,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    call_logger(
        environment,
        log_message,
        ERROR,
        "logStatusError",
        &format!(
            "fmi3Instantiate{interface_type}: {} supports Co-Simulation only",
            M::interface().model_identifier
        ),
    );
    std::ptr::null_mut()
}

/// `fmi3FreeInstance`.
///
/// # Safety
/// `instance` is NULL or a live instance of this model; it is invalid afterwards.
pub unsafe fn free_instance<M: CoSimModel>(instance: fmi3Instance) {
    if instance.is_null() {
        return;
    }
    // SAFETY: a live instance by the contract.
    let comp = unsafe { &mut *instance.cast::<Component<M>>() };
    if !Function::FreeInstance.allowed_in(comp.inner.state()) {
        let refusal = Refusal::error(format!("not allowed in state {:?}", comp.inner.state()));
        comp.log_refusal(Function::FreeInstance, &refusal);
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `instance` came from Box::into_raw in instantiate and is freed exactly once, here.
        drop(unsafe { Box::from_raw(instance.cast::<Component<M>>()) });
    }));
}

/// `fmi3SetDebugLogging`: unknown categories are refused.
///
/// # Safety
/// `instance` as in [`with_instance`]; `categories` NULL or `n` valid C strings.
pub unsafe fn set_debug_logging<M: CoSimModel>(
    instance: fmi3Instance,
    logging_on: bool,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::SetDebugLogging, |comp| {
            let known: Vec<String> = M::interface()
                .log_categories()
                .iter()
                .map(|c| c.name.clone())
                .collect();
            let names = input_slice(categories, n, "categories")?
                .iter()
                .map(|&p| text(p, "a category"))
                .collect::<Result<Vec<_>, _>>()?;
            if let Some(unknown) = names.iter().find(|name| !known.contains(name)) {
                return Err(Refusal::error(format!(
                    "log category \"{unknown}\" is not declared; known: {}",
                    known.join(", ")
                )));
            }
            let selected = if names.is_empty() { known } else { names };
            for name in selected {
                if logging_on {
                    comp.inner.enabled_categories.insert(name);
                } else {
                    comp.inner.enabled_categories.remove(&name);
                }
            }
            Ok(OK)
        })
    }
}

/// `fmi3EnterInitializationMode`: the experiment's start and stop time, then Initialization Mode.
///
/// # Safety
/// `instance` as in [`with_instance`].
pub unsafe fn enter_initialization_mode<M: CoSimModel>(
    instance: fmi3Instance,
    start_time: f64,
    stop_time: Option<f64>,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::EnterInitializationMode, |comp| {
            comp.inner.setup_experiment(start_time, stop_time)?;
            comp.inner.snapshot.state = State::InitializationMode;
            comp.log_event(|| "entered initialization mode".into());
            Ok(OK)
        })
    }
}

/// `fmi3ExitInitializationMode`: builds the model; without Event Mode the FMU is in Step Mode.
///
/// # Safety
/// `instance` as in [`with_instance`].
pub unsafe fn exit_initialization_mode<M: CoSimModel>(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::ExitInitializationMode, |comp| {
            comp.inner.exit_initialization()?;
            comp.log_event(|| "initialized; in Step Mode".into());
            Ok(OK)
        })
    }
}

/// `fmi3Terminate`.
///
/// # Safety
/// `instance` as in [`with_instance`].
pub unsafe fn terminate<M: CoSimModel>(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::Terminate, |comp| {
            // Terminated whatever the model says; a failed clean-up is reported.
            comp.inner.snapshot.state = State::Terminated;
            if let Some(model) = comp.inner.snapshot.model.as_mut() {
                model.terminate()?;
            }
            Ok(OK)
        })
    }
}

/// `fmi3Reset`: back to the state after instantiation, with the start values.
///
/// # Safety
/// `instance` as in [`with_instance`].
pub unsafe fn reset<M: CoSimModel>(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::Reset, |comp| {
            comp.inner.reset();
            Ok(OK)
        })
    }
}

/// What fmi3DoStep reports besides its status.
pub struct StepReport {
    /// `eventHandlingNeeded`.
    pub event_handling_needed: *mut fmi3Boolean,
    /// `terminateSimulation`.
    pub terminate_simulation: *mut fmi3Boolean,
    /// `earlyReturn`.
    pub early_return: *mut fmi3Boolean,
    /// `lastSuccessfulTime`.
    pub last_successful_time: *mut fmi3Float64,
}

/// `fmi3DoStep`: the same checks as fmi2DoStep; never returns early, never needs an event.
///
/// # Safety
/// `instance` as in [`with_instance`]; every pointer of `report` NULL or writable.
pub unsafe fn do_step<M: CoSimModel>(
    instance: fmi3Instance,
    current_communication_point: f64,
    communication_step_size: f64,
    report: StepReport,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::DoStep, |comp| {
            let result = comp
                .inner
                .do_step(current_communication_point, communication_step_size);
            let flags = [
                report.event_handling_needed,
                report.terminate_simulation,
                report.early_return,
            ];
            for flag in flags.into_iter().filter(|p| !p.is_null()) {
                *flag = false;
            }
            if !report.last_successful_time.is_null() {
                *report.last_successful_time = comp.inner.snapshot.clock.time();
            }
            result.map(|()| OK)
        })
    }
}

/// A function of a capability this FMU does not declare: fmi3Error with the reason.
///
/// # Safety
/// `instance` as in [`with_instance`].
pub unsafe fn unsupported<M: CoSimModel>(instance: fmi3Instance, name: &'static str) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { with_instance::<M>(instance, Function::Unsupported(name), |_| Ok(OK)) }
}

/// `fmi3EnterEventMode`: Event Mode is not used by this FMU.
///
/// # Safety
/// `instance` as in [`with_instance`].
pub unsafe fn enter_event_mode<M: CoSimModel>(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { with_instance::<M>(instance, Function::EnterEventMode, |_| Ok(OK)) }
}
