//! The instance as the importer holds it, written once for both standards: the importer's logger
//! (FMI 2.0's variadic callback or FMI 3.0's plain one), the safe [`Instance`], the FMU states it handed
//! out; the guard, panic firewall, refusal logging and message queue every exported function runs
//! under; and the functions whose bodies are the same in both standards (free, debug logging,
//! terminate, reset). Each standard's glue only converts its C arguments.

use std::ffi::{CString, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use fmi_sys::{fmi2, fmi3};

use crate::CoSimModel;
use crate::ffi::{DISCARD, ERROR, FATAL, OK, Status, WARNING, c_string, panic_message, texts};
use crate::instance::{Instance, Refresh, Refusal, Snapshot};
use crate::interface::{Context, ModelStatus, WARNING_CATEGORY};
use crate::state::{Function, Standard, State};

/// The importer's logger, as the standard through which the instance was made passes it.
pub(crate) enum Logger {
    /// FMI 2.0: the callback struct (copied) and the instance name the logger is given.
    Fmi2 {
        callbacks: fmi2::fmi2CallbackFunctions,
        instance_name: CString,
    },
    /// FMI 3.0: the environment pointer and the (non-variadic) logger.
    Fmi3 {
        environment: fmi3::fmi3InstanceEnvironment,
        log_message: fmi3::fmi3LogMessageCallback,
    },
}

impl Logger {
    /// The standard whose functions serve this instance.
    pub fn standard(&self) -> Standard {
        match self {
            Logger::Fmi2 { .. } => Standard::Fmi2,
            Logger::Fmi3 { .. } => Standard::Fmi3,
        }
    }

    /// Sends one message. FMI 2.0's logger gets the format "%s" and the message as its argument.
    pub fn log(&self, status: Status, category: &str, message: &str) {
        let category = c_string(category);
        let message = c_string(&crate::compact_numbers(message));
        match self {
            Logger::Fmi2 {
                callbacks,
                instance_name,
            } => {
                if let Some(logger) = callbacks.logger {
                    // SAFETY: the logger is the importer's function pointer given to fmi2Instantiate,
                    // valid until fmi2FreeInstance; every string argument is a NUL-terminated CString
                    // alive for the call, and the format "%s" consumes exactly the one string passed.
                    unsafe {
                        logger(
                            callbacks.componentEnvironment,
                            instance_name.as_ptr(),
                            status,
                            category.as_ptr(),
                            c"%s".as_ptr(),
                            message.as_ptr(),
                        )
                    }
                }
            }
            Logger::Fmi3 {
                environment,
                log_message,
            } => {
                if let Some(logger) = log_message {
                    // SAFETY: the logger is the importer's function pointer given to
                    // fmi3Instantiate*, valid until fmi3FreeInstance; both strings are NUL-terminated
                    // CStrings alive for the call.
                    unsafe { logger(*environment, status, category.as_ptr(), message.as_ptr()) }
                }
            }
        }
    }
}

/// An instance as the importer holds it: its logger, the safe instance and the FMU states it
/// handed out (freed with it by fmi2/fmi3FreeInstance; a pointer not in the list is refused).
pub(crate) struct Component<M> {
    logger: Logger,
    pub inner: Instance<M>,
    states: Vec<*mut Snapshot<M>>,
}

impl<M> Drop for Component<M> {
    fn drop(&mut self) {
        for state in self.states.drain(..) {
            // SAFETY: every pointer in the list came from Box::into_raw in `adopt_state` and leaves
            // the list when it is released, so each is freed exactly once.
            drop(unsafe { Box::from_raw(state) });
        }
    }
}

impl<M> Component<M> {
    /// The standard whose functions serve this instance.
    pub fn standard(&self) -> Standard {
        self.logger.standard()
    }

    /// The state behind `pointer` when this instance made it; other pointers are refused (a state
    /// of another instance or FMU, or one already freed).
    pub fn own_state(&mut self, pointer: *mut c_void) -> Result<&mut Snapshot<M>, Refusal> {
        let word = self.standard().fmu_state();
        let pointer = pointer.cast::<Snapshot<M>>();
        if pointer.is_null() {
            return Err(Refusal::error(format!("{word} is NULL")));
        }
        if !self.states.contains(&pointer) {
            return Err(Refusal::error(format!(
                "{word} was not made by this instance (or was freed already)"
            )));
        }
        // SAFETY: the pointer is one of this instance's live states (checked above).
        Ok(unsafe { &mut *pointer })
    }

    /// Hands out a new FMU state.
    pub fn adopt_state(&mut self, snapshot: Snapshot<M>) -> *mut c_void {
        let pointer = Box::into_raw(Box::new(snapshot));
        self.states.push(pointer);
        pointer.cast()
    }

    /// Frees an FMU state this instance handed out.
    pub fn release_state(&mut self, pointer: *mut c_void) -> Result<(), Refusal> {
        self.own_state(pointer)?;
        let pointer = pointer.cast::<Snapshot<M>>();
        self.states.retain(|p| *p != pointer);
        // SAFETY: one of this instance's live states (checked above), now out of the list.
        drop(unsafe { Box::from_raw(pointer) });
        Ok(())
    }
}

impl<M: CoSimModel> Component<M> {
    /// A new instance of `M` with this logger; Model Exchange when `refresh` is given.
    pub fn new(
        logger: Logger,
        context: Context,
        logging_on: bool,
        refresh: Option<Refresh<M>>,
    ) -> Component<M> {
        let mut inner = Instance::new(context, logging_on);
        inner.refresh = refresh;
        Component {
            logger,
            inner,
            states: Vec::new(),
        }
    }

    /// The component boxed for the importer, with the "instantiated" event logged.
    pub fn into_raw(self, function: &str) -> *mut c_void {
        self.log_event(|| {
            format!(
                "{function}: {} instantiated",
                M::interface().model_identifier
            )
        });
        Box::into_raw(Box::new(self)).cast()
    }

    pub fn log(&self, status: Status, category: &str, message: &str) {
        self.logger.log(status, category, message);
    }

    /// Discards, errors and fatal errors are always logged, with their status. A Discard of a
    /// DoStep leaves the instance in StepFailed (FMI 2.0 section 4.2.4, FMI 3.0 section 4.2); a
    /// Discard of another function leaves its state as it was; an Error moves it to Error, a Fatal
    /// to Fatal.
    pub fn log_refusal(&mut self, function: Function, refusal: &Refusal) -> Status {
        let (status, category) = match refusal.status {
            ModelStatus::Discard => (DISCARD, "logStatusDiscard"),
            ModelStatus::Error => (ERROR, "logStatusError"),
            ModelStatus::Fatal => (FATAL, "logStatusFatal"),
        };
        let name = function.name_in(self.standard());
        self.log(status, category, &format!("{name}: {}", refusal.message));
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

    /// Sends the queued messages: warnings always (status Warning), others when their category
    /// is enabled. Returns whether there was a warning.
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

    pub fn log_event(&self, message: impl FnOnce() -> String) {
        if self.inner.logs("logEvents") {
            self.log(OK, "logEvents", &message());
        }
    }
}

/// Runs `body` on the instance behind `c`: NULL check, the standard's state guard, panic firewall,
/// status conversion.
///
/// # Safety
/// `c` is NULL or a pointer returned by an instantiate function of this crate for the same model
/// type and not yet freed.
pub(crate) unsafe fn with_instance<M: CoSimModel>(
    c: *mut c_void,
    function: Function,
    body: impl FnOnce(&mut Component<M>) -> Result<Status, Refusal>,
) -> Status {
    if c.is_null() {
        return ERROR;
    }
    let component = c.cast::<Component<M>>();
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: by the contract of this function, `component` points to a live Component<M> that
        // only this call uses (FMI forbids concurrent calls on one instance).
        let comp = unsafe { &mut *component };
        let allowed = function.check(comp.standard(), comp.inner.state());
        let status = match allowed.and_then(|()| body(comp)) {
            Ok(status) => status,
            Err(refusal) => comp.log_refusal(function, &refusal),
        };
        // A warning the model raised turns OK into Warning (statuses escalate).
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

/// `fmi2FreeInstance` / `fmi3FreeInstance`.
///
/// # Safety
/// `c` is NULL or a live instance of this model; it is invalid afterwards.
pub unsafe fn free_instance<M: CoSimModel>(c: *mut c_void) {
    if c.is_null() {
        return;
    }
    // SAFETY: a live instance by the contract.
    let comp = unsafe { &mut *c.cast::<Component<M>>() };
    let allowed = Function::FreeInstance.check(comp.standard(), comp.inner.state());
    if let Err(refusal) = allowed {
        comp.log_refusal(Function::FreeInstance, &refusal);
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` came from Box::into_raw in `Component::into_raw` and is freed exactly once, here.
        drop(unsafe { Box::from_raw(c.cast::<Component<M>>()) });
    }));
}

/// `fmi2SetDebugLogging` / `fmi3SetDebugLogging`: unknown categories are refused.
///
/// # Safety
/// `c` as in [`with_instance`]; `categories` NULL or `n` valid C strings.
pub unsafe fn set_debug_logging<M: CoSimModel>(
    c: *mut c_void,
    logging_on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::SetDebugLogging, |comp| {
            let known: Vec<String> = M::interface()
                .log_categories()
                .iter()
                .map(|c| c.name.clone())
                .collect();
            let names = texts(categories, n, "categories", "a category")?;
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

/// `fmi2Terminate` / `fmi3Terminate`.
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn terminate<M: CoSimModel>(c: *mut c_void) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::Terminate, |comp| {
            // The instance is Terminated whatever the model says: a failed clean-up (e.g. a lost link to
            // hardware) is reported, but the simulation is over either way.
            comp.inner.snapshot.state = State::Terminated;
            if let Some(model) = comp.inner.snapshot.model.as_mut() {
                model.terminate()?;
            }
            Ok(OK)
        })
    }
}

/// `fmi2Reset` / `fmi3Reset`: back to the state after instantiation, with the start values.
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn reset<M: CoSimModel>(c: *mut c_void) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::Reset, |comp| {
            comp.inner.reset();
            Ok(OK)
        })
    }
}

/// Initialization Mode entered (fmi2EnterInitializationMode; fmi3EnterInitializationMode after
/// the experiment's times are set).
pub(crate) fn enter_initialization<M: CoSimModel>(comp: &mut Component<M>) {
    comp.inner.snapshot.state = State::InitializationMode;
    comp.log_event(|| "entered initialization mode".into());
}

/// `fmi2ExitInitializationMode` / `fmi3ExitInitializationMode`: builds the model from the
/// parameters; Co-Simulation goes to Step Mode, Model Exchange to Event Mode.
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn exit_initialization_mode<M: CoSimModel>(c: *mut c_void) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::ExitInitializationMode, |comp| {
            comp.inner.exit_initialization()?;
            comp.log_event(|| format!("initialized; in {:?}", comp.inner.state()));
            Ok(OK)
        })
    }
}

/// Logs why an instantiation is refused (the instance does not exist yet: `logger` is the
/// importer's) and returns NULL.
pub(crate) fn refuse_instantiation(
    logger: &Logger,
    function: &str,
    message: &str,
    status: Status,
) -> *mut c_void {
    let category = if status == FATAL {
        "logStatusFatal"
    } else {
        "logStatusError"
    };
    logger.log(status, category, &format!("{function}: {message}"));
    std::ptr::null_mut()
}

/// The instance name for the FMI 2.0 logger: "?" when none was given.
pub(crate) fn logger_name(name: &str) -> CString {
    c_string(if name.is_empty() { "?" } else { name })
}
