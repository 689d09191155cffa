//! The bodies of the exported `fmi2*` functions, generic over the model. All `unsafe` of the crate is
//! here: pointer arguments are checked for NULL and turned into slices at the top of each function, then
//! the work is done in safe Rust ([`crate::instance`]). Every body runs under `catch_unwind`.

use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use model_description::BaseType;

use crate::CoSimModel;
use crate::instance::{Instance, Refusal, check_integer, check_real};
use crate::interface::{Context, ModelStatus, WARNING_CATEGORY};
use crate::snapshot;
pub use crate::state::Function;
use crate::state::State;
use crate::sys::*;

/// An instance as the importer holds it: the callbacks, the safe instance and the FMU states it
/// handed out (freed with it by fmi2FreeInstance; a pointer not in the list is refused).
pub struct Component<M> {
    callbacks: fmi2CallbackFunctions,
    instance_name: CString,
    pub(crate) inner: Instance<M>,
    states: Vec<*mut crate::instance::Snapshot<M>>,
}

impl<M> Drop for Component<M> {
    fn drop(&mut self) {
        for state in self.states.drain(..) {
            // SAFETY: every pointer in the list came from Box::into_raw in this module and is removed
            // from the list when fmi2FreeFMUstate frees it, so each is freed exactly once.
            drop(unsafe { Box::from_raw(state) });
        }
    }
}

impl<M> Component<M> {
    /// The state behind `pointer` when this instance made it; other pointers are refused (a state
    /// of another instance or FMU, or one already freed).
    fn own_state(
        &mut self,
        pointer: fmi2FMUstate,
    ) -> Result<&mut crate::instance::Snapshot<M>, Refusal> {
        let pointer = pointer.cast::<crate::instance::Snapshot<M>>();
        if pointer.is_null() {
            return Err(Refusal::error("FMUstate is NULL"));
        }
        if !self.states.contains(&pointer) {
            return Err(Refusal::error(
                "FMUstate was not made by this instance (or was freed already)",
            ));
        }
        // SAFETY: the pointer is one of this instance's live states (checked above).
        Ok(unsafe { &mut *pointer })
    }

    fn adopt_state(&mut self, snapshot: crate::instance::Snapshot<M>) -> fmi2FMUstate {
        let pointer = Box::into_raw(Box::new(snapshot));
        self.states.push(pointer);
        pointer.cast()
    }
}

const OK: fmi2Status = fmi2Status_fmi2OK;
const WARNING: fmi2Status = fmi2Status_fmi2Warning;
const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
const ERROR: fmi2Status = fmi2Status_fmi2Error;
const FATAL: fmi2Status = fmi2Status_fmi2Fatal;

fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).expect("NUL bytes were replaced")
}

/// Calls the importer's logger with the format "%s" and the message as its argument.
fn call_logger(
    callbacks: &fmi2CallbackFunctions,
    instance_name: &CStr,
    status: fmi2Status,
    category: &str,
    message: &str,
) {
    if let Some(logger) = callbacks.logger {
        let category = c_string(category);
        let message = c_string(&crate::compact_numbers(message));
        // SAFETY: the logger is the importer's function pointer given to fmi2Instantiate, valid until
        // fmi2FreeInstance; every string argument is a NUL-terminated CString alive for the call, and the
        // format "%s" consumes exactly the one string argument passed.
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

impl<M: CoSimModel> Component<M> {
    fn log(&self, status: fmi2Status, category: &str, message: &str) {
        call_logger(
            &self.callbacks,
            &self.instance_name,
            status,
            category,
            message,
        );
    }

    /// Discards, errors and fatal errors are always logged, with their status. A Discard of
    /// fmi2DoStep leaves the instance in StepFailed (FMI 2.0 section 4.2.4); a Discard of another
    /// function leaves its state as it was; an Error moves it to Error, a Fatal to Fatal.
    fn log_refusal(&mut self, function: Function, refusal: &Refusal) -> fmi2Status {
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
        match refusal.status {
            ModelStatus::Fatal => self.inner.snapshot.state = State::Fatal,
            _ if self.inner.state() == State::Fatal => {}
            ModelStatus::Discard if function == Function::DoStep => {
                self.inner.snapshot.state = State::StepFailed
            }
            ModelStatus::Discard => {}
            ModelStatus::Error => self.inner.snapshot.state = State::Error,
        }
        status
    }

    /// Sends the queued messages: warnings always (status fmi2Warning), others when their category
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

    pub(crate) fn log_event(&self, message: impl FnOnce() -> String) {
        if self.inner.logs("logEvents") {
            self.log(OK, "logEvents", &message());
        }
    }
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "a panic without a message".into()
    }
}

/// Runs `body` on the instance behind `c`: NULL check, state guard, panic firewall, status conversion.
///
/// # Safety
/// `c` is NULL or a pointer returned by [`instantiate`] for the same model type and not yet freed.
pub(crate) unsafe fn with_instance<M: CoSimModel>(
    c: fmi2Component,
    function: Function,
    body: impl FnOnce(&mut Component<M>) -> Result<fmi2Status, Refusal>,
) -> fmi2Status {
    if c.is_null() {
        return ERROR;
    }
    let component = c.cast::<Component<M>>();
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: by the contract of this function, `component` points to a live Component<M> that only
        // this call uses (FMI forbids concurrent calls on one instance).
        let instance = unsafe { &mut *component };
        let status = match instance.inner.check(function).and_then(|()| body(instance)) {
            Ok(status) => status,
            Err(refusal) => instance.log_refusal(function, &refusal),
        };
        // A warning the model raised turns fmi2OK into fmi2Warning (statuses escalate).
        if instance.flush_messages() && status == OK {
            WARNING
        } else {
            status
        }
    }));
    match result {
        Ok(status) => status,
        Err(payload) => {
            // SAFETY: the borrow inside the closure ended with the unwind; the Component is still
            // allocated. It may be inconsistent, which is why it goes to the Fatal state.
            let instance = unsafe { &mut *component };
            let refusal = Refusal::fatal(format!("panic: {}", panic_message(payload.as_ref())));
            instance.log_refusal(function, &refusal)
        }
    }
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
unsafe fn text(ptr: fmi2String, what: &str) -> Result<String, Refusal> {
    if ptr.is_null() {
        return Err(Refusal::error(format!("{what} is NULL")));
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    let c = unsafe { CStr::from_ptr(ptr) };
    c.to_str()
        .map(str::to_owned)
        .map_err(|_| Refusal::error(format!("{what} is not UTF-8")))
}

/// `fmi2GetTypesPlatform`.
pub fn types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn version() -> *const c_char {
    c"2.0".as_ptr()
}

/// The `resources/` folder from an `fmuResourceLocation` URI: `file:///p`, `file:/p` or
/// `file://localhost/p`, percent-decoded. Other schemes give None.
pub fn resource_dir_from_uri(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        let slash = after.find('/')?;
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        &after[slash..]
    } else {
        rest
    };
    let bytes = path.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            if i + 3 > bytes.len() {
                return None;
            }
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok()?;
            decoded.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            decoded.push(bytes[i]);
            i += 1;
        }
    }
    let path = String::from_utf8(decoded).ok()?;
    Some(PathBuf::from(path))
}

/// `fmi2Instantiate`: NULL, with a logged reason, for a wrong type or GUID or missing callbacks.
///
/// # Safety
/// String arguments are NULL or NUL-terminated; `functions` is NULL or points to a valid struct.
pub unsafe fn instantiate<M: CoSimModel>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: forwarded contract.
    unsafe {
        instantiate_as::<M>(
            (instance_name, fmu_type, guid, resource_location),
            functions,
            visible,
            logging_on,
            None,
        )
    }
}

/// The arguments of fmi2Instantiate that are strings or the type: name, type, GUID, resources.
pub(crate) type InstantiateArguments = (fmi2String, fmi2Type, fmi2String, fmi2String);

/// `fmi2Instantiate` of an FMU that offers Co-Simulation and, when `refresh` is given, Model
/// Exchange: an instance of either type.
///
/// # Safety
/// As [`instantiate`].
pub(crate) unsafe fn instantiate_as<M: CoSimModel>(
    (instance_name, fmu_type, guid, resource_location): InstantiateArguments,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
    refresh: Option<crate::instance::Refresh<M>>,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| -> fmi2Component {
        if functions.is_null() {
            eprintln!("fmi2Instantiate: the callback functions are NULL; no instance is created");
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL, and a valid struct by the contract; copied so the importer's may go away.
        let callbacks = unsafe { *functions };
        if callbacks.logger.is_none() {
            eprintln!("fmi2Instantiate: the logger callback is NULL; no instance is created");
            return std::ptr::null_mut();
        }
        // SAFETY: NULL or NUL-terminated by the contract.
        let name = unsafe { text(instance_name, "instanceName") }.unwrap_or_default();
        let name_c = c_string(if name.is_empty() { "?" } else { &name });
        let refuse = |message: String| -> fmi2Component {
            call_logger(
                &callbacks,
                &name_c,
                ERROR,
                "logStatusError",
                &format!("fmi2Instantiate: {message}"),
            );
            std::ptr::null_mut()
        };
        if name.is_empty() {
            return refuse("instanceName is NULL or empty".into());
        }
        let refresh = match (fmu_type, refresh) {
            (t, _) if t == fmi2Type_fmi2CoSimulation => None,
            (t, Some(refresh)) if t == fmi2Type_fmi2ModelExchange => Some(refresh),
            (_, Some(_)) => {
                return refuse(format!(
                    "fmuType {fmu_type} is neither fmi2ModelExchange ({fmi2Type_fmi2ModelExchange}) nor fmi2CoSimulation ({fmi2Type_fmi2CoSimulation})"
                ));
            }
            (_, None) => {
                return refuse(format!(
                    "fmuType {fmu_type} is not fmi2CoSimulation ({fmi2Type_fmi2CoSimulation}); this FMU supports Co-Simulation only"
                ));
            }
        };
        let expected = M::interface().guid();
        // SAFETY: NULL or NUL-terminated by the contract.
        match unsafe { text(guid, "fmuGUID") } {
            Ok(g) if g == expected => {}
            Ok(g) => {
                return refuse(format!(
                    "fmuGUID {g} does not match this FMU's GUID {expected}"
                ));
            }
            Err(r) => return refuse(r.message),
        }
        let resource_dir = if resource_location.is_null() {
            None
        } else {
            // SAFETY: non-NULL and NUL-terminated by the contract.
            match unsafe { text(resource_location, "fmuResourceLocation") } {
                Ok(uri) => {
                    let dir = resource_dir_from_uri(&uri);
                    if dir.is_none() {
                        call_logger(
                            &callbacks,
                            &name_c,
                            fmi2Status_fmi2Warning,
                            "logStatusWarning",
                            &format!(
                                "fmi2Instantiate: fmuResourceLocation {uri} is not a file:// URI; resources are unavailable"
                            ),
                        );
                    }
                    dir
                }
                Err(r) => return refuse(r.message),
            }
        };
        let context = Context {
            instance_name: name,
            resource_dir,
            ..Default::default()
        };
        let mut inner = Instance::new(context, logging_on != 0);
        inner.refresh = refresh;
        let component = Component::<M> {
            callbacks,
            instance_name: name_c,
            inner,
            states: Vec::new(),
        };
        component.log_event(|| {
            format!(
                "fmi2Instantiate: {} instantiated",
                M::interface().model_identifier
            )
        });
        Box::into_raw(Box::new(component)).cast()
    }));
    result.unwrap_or_else(|payload| {
        eprintln!(
            "fmi2Instantiate: panic: {}",
            panic_message(payload.as_ref())
        );
        std::ptr::null_mut()
    })
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` is NULL or a live instance of this model; it is invalid afterwards.
pub unsafe fn free_instance<M: CoSimModel>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: `c` is a live instance by the contract.
    let allowed = unsafe { &*c.cast::<Component<M>>() }
        .inner
        .check(Function::FreeInstance);
    if let Err(refusal) = allowed {
        // SAFETY: as above.
        unsafe { &mut *c.cast::<Component<M>>() }.log_refusal(Function::FreeInstance, &refusal);
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` came from Box::into_raw in instantiate and is freed exactly once, here.
        drop(unsafe { Box::from_raw(c.cast::<Component<M>>()) });
    }));
}

/// `fmi2SetDebugLogging`: unknown categories are refused.
///
/// # Safety
/// `c` as in [`with_instance`]; `categories` NULL or `n` valid C strings.
pub unsafe fn set_debug_logging<M: CoSimModel>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::SetDebugLogging, |comp| {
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
                if logging_on != 0 {
                    comp.inner.enabled_categories.insert(name);
                } else {
                    comp.inner.enabled_categories.remove(&name);
                }
            }
            Ok(OK)
        })
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn setup_experiment<M: CoSimModel>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::SetupExperiment, |comp| {
            comp.inner
                .setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))?;
            Ok(OK)
        })
    }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn enter_initialization_mode<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::EnterInitializationMode, |comp| {
            comp.inner.snapshot.state = State::InitializationMode;
            comp.log_event(|| "entered initialization mode".into());
            Ok(OK)
        })
    }
}

/// `fmi2ExitInitializationMode`: builds the model from the parameters.
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn exit_initialization_mode<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::ExitInitializationMode, |comp| {
            comp.inner.exit_initialization()?;
            comp.log_event(|| "initialized".into());
            Ok(OK)
        })
    }
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn terminate<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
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

/// `fmi2Reset`: back to the state after fmi2Instantiate, with the start values.
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn reset<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::Reset, |comp| {
            comp.inner.reset();
            Ok(OK)
        })
    }
}

macro_rules! getter {
    ($name:ident, $function:expr, $c_type:ty, $read:ident, $convert:expr) => {
        /// `fmi2Get*`: values by value reference.
        ///
        /// # Safety
        /// `c` as in [`with_instance`]; `vr` and `value` NULL or valid for `nvr` elements.
        pub unsafe fn $name<M: CoSimModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $c_type,
        ) -> fmi2Status {
            // SAFETY: forwarded contract.
            unsafe {
                with_instance::<M>(c, $function, |comp| {
                    let vrs = input_slice(vr, nvr, "vr")?;
                    let out = output_slice(value, nvr, "value")?;
                    comp.inner.$read(vrs, |index, v| out[index] = $convert(v))?;
                    Ok(OK)
                })
            }
        }
    };
}

getter!(get_real, Function::GetReal, fmi2Real, get_reals, |v: f64| v);
getter!(
    get_integer,
    Function::GetInteger,
    fmi2Integer,
    get_integers,
    |v: i32| v
);
getter!(
    get_boolean,
    Function::GetBoolean,
    fmi2Boolean,
    get_booleans,
    |v: bool| v as fmi2Boolean
);

/// `fmi2GetString`: the strings stay valid until the next call on this instance.
///
/// # Safety
/// `c` as in [`with_instance`]; `vr` and `value` NULL or valid for `nvr` elements.
pub unsafe fn get_string<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::GetString, |comp| {
            let vrs = input_slice(vr, nvr, "vr")?;
            let out = output_slice(value, nvr, "value")?;
            let strings = comp.inner.get_strings(vrs)?;
            comp.inner.string_buffer = strings.iter().map(|s| c_string(s)).collect();
            for (slot, s) in out.iter_mut().zip(&comp.inner.string_buffer) {
                *slot = s.as_ptr();
            }
            Ok(OK)
        })
    }
}

/// `fmi2SetReal`: NaN, infinite and out-of-range values are refused; nothing changes then.
///
/// # Safety
/// `c` as in [`with_instance`]; `vr` and `value` NULL or valid for `nvr` elements.
pub unsafe fn set_real<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::SetReal, |comp| {
            let vrs = input_slice(vr, nvr, "vr")?;
            let new = input_slice(value, nvr, "value")?;
            comp.inner
                .set_values(BaseType::Real, vrs, new, check_real, |values, vr, v| {
                    values.reals[vr as usize] = v
                })?;
            Ok(OK)
        })
    }
}

/// `fmi2SetInteger` (Integer and Enumeration variables).
///
/// # Safety
/// `c` as in [`with_instance`]; `vr` and `value` NULL or valid for `nvr` elements.
pub unsafe fn set_integer<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::SetInteger, |comp| {
            let vrs = input_slice(vr, nvr, "vr")?;
            let new = input_slice(value, nvr, "value")?;
            comp.inner.set_values(
                BaseType::Integer,
                vrs,
                new,
                check_integer::<M>,
                |values, vr, v| values.integers[vr as usize] = v,
            )?;
            Ok(OK)
        })
    }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// `c` as in [`with_instance`]; `vr` and `value` NULL or valid for `nvr` elements.
pub unsafe fn set_boolean<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::SetBoolean, |comp| {
            let vrs = input_slice(vr, nvr, "vr")?;
            let new: Vec<bool> = input_slice(value, nvr, "value")?
                .iter()
                .map(|&b| b != 0)
                .collect();
            comp.inner.set_values(
                BaseType::Boolean,
                vrs,
                &new,
                |_, v| Ok(*v),
                |values, vr, v| values.booleans[vr as usize] = v,
            )?;
            Ok(OK)
        })
    }
}

/// `fmi2SetString`.
///
/// # Safety
/// `c` as in [`with_instance`]; `vr` and `value` NULL or valid for `nvr` elements, each string NULL or
/// NUL-terminated.
pub unsafe fn set_string<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::SetString, |comp| {
            let vrs = input_slice(vr, nvr, "vr")?;
            let new = input_slice(value, nvr, "value")?
                .iter()
                .map(|&p| text(p, "a string value"))
                .collect::<Result<Vec<_>, _>>()?;
            comp.inner.set_values(
                BaseType::String,
                vrs,
                &new,
                |_, v| Ok(v.clone()),
                |values, vr, v| values.strings[vr as usize] = v,
            )?;
            Ok(OK)
        })
    }
}

type SavedState<M> = crate::instance::Snapshot<M>;

/// FMU state functions of a model whose interface declares `canGetAndSetFMUstate="false"` (see
/// [`crate::InterfaceBuilder::capabilities`]) are refused with a message, before anything is touched.
fn refuse_without_state_capability<M: CoSimModel>(function: &str) -> Result<(), Refusal> {
    if M::interface().can_get_and_set_fmu_state() {
        Ok(())
    } else {
        Err(Refusal::error(format!(
            "{function} is not supported: this FMU declares canGetAndSetFMUstate=\"false\" ({})",
            M::interface().state_refusal_reason()
        )))
    }
}

/// `fmi2GetFMUstate`: a new state, or the one `*state` points to overwritten.
///
/// # Safety
/// `c` as in [`with_instance`]; `state` NULL or valid, `*state` NULL or a state of this model.
pub unsafe fn get_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::GetFmuState, |comp| {
            refuse_without_state_capability::<M>("fmi2GetFMUstate")?;
            if state.is_null() {
                return Err(Refusal::error("FMUstate is NULL"));
            }
            let saved = comp.inner.snapshot.clone();
            if (*state).is_null() {
                *state = comp.adopt_state(saved);
            } else {
                *comp.own_state(*state)? = saved;
            }
            Ok(OK)
        })
    }
}

/// `fmi2SetFMUstate`: restores everything, including the state of the state machine.
///
/// # Safety
/// `c` as in [`with_instance`]; `state` NULL or a state of this model.
pub unsafe fn set_fmu_state<M: CoSimModel>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::SetFmuState, |comp| {
            refuse_without_state_capability::<M>("fmi2SetFMUstate")?;
            comp.inner.snapshot = comp.own_state(state)?.clone();
            comp.inner.stale = comp.inner.model_exchange();
            Ok(OK)
        })
    }
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// `c` as in [`with_instance`]; `state` NULL or valid, `*state` NULL or a state of this model.
pub unsafe fn free_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::FreeFmuState, |comp| {
            refuse_without_state_capability::<M>("fmi2FreeFMUstate")?;
            if !state.is_null() && !(*state).is_null() {
                comp.own_state(*state)?;
                let pointer = (*state).cast::<SavedState<M>>();
                comp.states.retain(|p| *p != pointer);
                drop(Box::from_raw(pointer));
                *state = std::ptr::null_mut();
            }
            Ok(OK)
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` as in [`with_instance`]; `state` NULL or a state of this model; `size` NULL or valid.
pub unsafe fn serialized_fmu_state_size<M: CoSimModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::SerializedFmuStateSize, |comp| {
            refuse_without_state_capability::<M>("fmi2SerializedFMUstateSize")?;
            if state.is_null() || size.is_null() {
                return Err(Refusal::error("FMUstate or size is NULL"));
            }
            let bytes = snapshot::serialize(&*comp.own_state(state)?).map_err(Refusal::error)?;
            *size = bytes.len();
            Ok(OK)
        })
    }
}

/// `fmi2SerializeFMUstate`: `size` must be at least fmi2SerializedFMUstateSize.
///
/// # Safety
/// `c` as in [`with_instance`]; `state` NULL or a state of this model; `bytes` NULL or `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::SerializeFmuState, |comp| {
            refuse_without_state_capability::<M>("fmi2SerializeFMUstate")?;
            let serialized =
                snapshot::serialize(&*comp.own_state(state)?).map_err(Refusal::error)?;
            if size < serialized.len() {
                return Err(Refusal::error(format!(
                    "the buffer has {size} bytes, the serialized state needs {}",
                    serialized.len()
                )));
            }
            let out = output_slice(bytes.cast::<u8>(), serialized.len(), "serializedState")?;
            out.copy_from_slice(&serialized);
            Ok(OK)
        })
    }
}

/// `fmi2DeSerializeFMUstate`: refuses foreign, truncated or corrupt bytes and leaves the instance as it was.
///
/// # Safety
/// `c` as in [`with_instance`]; `bytes` NULL or `size` readable bytes; `state` NULL or valid, `*state`
/// NULL or a state of this model.
pub unsafe fn deserialize_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::DeserializeFmuState, |comp| {
            refuse_without_state_capability::<M>("fmi2DeSerializeFMUstate")?;
            if state.is_null() {
                return Err(Refusal::error("FMUstate is NULL"));
            }
            let data = input_slice(bytes.cast::<u8>(), size, "serializedState")?;
            let restored: SavedState<M> =
                snapshot::deserialize::<M>(data).map_err(Refusal::error)?;
            if (*state).is_null() {
                *state = comp.adopt_state(restored);
            } else {
                *comp.own_state(*state)? = restored;
            }
            Ok(OK)
        })
    }
}

/// A function of the API that the model does not support (directional derivatives, input/output
/// derivatives, as the capability flags say): fmi2Error with a message.
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn unsupported<M: CoSimModel>(c: fmi2Component, function: Function) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, function, |_| {
            Err(Refusal::error(
                "not supported by this FMU (see its capability flags in modelDescription.xml)",
            ))
        })
    }
}

/// `fmi2DoStep`: refuses non-positive or non-finite steps, a communication point that is not the
/// instance's time, and steps past the stop time.
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn do_step<M: CoSimModel>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::DoStep, |comp| {
            comp.inner
                .do_step(current_communication_point, communication_step_size)?;
            Ok(OK)
        })
    }
}

/// `fmi2CancelStep`: only legal while an asynchronous step runs, which never happens here.
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn cancel_step<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { with_instance::<M>(c, Function::CancelStep, |_| Ok(OK)) }
}

/// `fmi2GetStatus`: steps are synchronous, so there is no pending step status: fmi2Discard.
///
/// # Safety
/// `c` as in [`with_instance`]; `value` NULL or valid.
pub unsafe fn get_status<M: CoSimModel>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::GetStatus, |comp| {
            if !value.is_null() {
                *value = OK;
            }
            comp.log(
                DISCARD,
                "logStatusWarning",
                "fmi2GetStatus: no asynchronous step status; steps are synchronous",
            );
            Ok(DISCARD)
        })
    }
}

/// `fmi2GetRealStatus`: fmi2LastSuccessfulTime is the instance's time.
///
/// # Safety
/// `c` as in [`with_instance`]; `value` NULL or valid.
pub unsafe fn get_real_status<M: CoSimModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::GetStatus, |comp| {
            if value.is_null() {
                return Err(Refusal::error("value is NULL"));
            }
            if kind == fmi2StatusKind_fmi2LastSuccessfulTime {
                *value = comp.inner.snapshot.clock.time();
                Ok(OK)
            } else {
                Ok(DISCARD)
            }
        })
    }
}

/// `fmi2GetIntegerStatus`: no Integer status is defined by the standard.
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn get_integer_status<M: CoSimModel>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { with_instance::<M>(c, Function::GetStatus, |_| Ok(DISCARD)) }
}

/// `fmi2GetBooleanStatus`: fmi2Terminated is false (the slave never asks to end the simulation).
///
/// # Safety
/// `c` as in [`with_instance`]; `value` NULL or valid.
pub unsafe fn get_boolean_status<M: CoSimModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::GetStatus, |_| {
            if value.is_null() {
                return Err(Refusal::error("value is NULL"));
            }
            if kind == fmi2StatusKind_fmi2Terminated {
                *value = fmi2False as fmi2Boolean;
                Ok(OK)
            } else {
                Ok(DISCARD)
            }
        })
    }
}

/// `fmi2GetStringStatus`: fmi2PendingStatus has nothing pending.
///
/// # Safety
/// `c` as in [`with_instance`]; `value` NULL or valid.
pub unsafe fn get_string_status<M: CoSimModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::GetStatus, |_| {
            if value.is_null() {
                return Err(Refusal::error("value is NULL"));
            }
            if kind == fmi2StatusKind_fmi2PendingStatus {
                *value = c"no step is pending".as_ptr();
                Ok(OK)
            } else {
                Ok(DISCARD)
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::resource_dir_from_uri;
    use std::path::PathBuf;

    #[test]
    fn resource_uris() {
        assert_eq!(
            resource_dir_from_uri("file:///tmp/a%20b/resources"),
            Some(PathBuf::from("/tmp/a b/resources"))
        );
        assert_eq!(
            resource_dir_from_uri("file:/tmp/r"),
            Some(PathBuf::from("/tmp/r"))
        );
        assert_eq!(
            resource_dir_from_uri("file://localhost/tmp/r/"),
            Some(PathBuf::from("/tmp/r/"))
        );
        assert_eq!(resource_dir_from_uri("http://host/r"), None);
        assert_eq!(resource_dir_from_uri("file://otherhost/r"), None);
        assert_eq!(resource_dir_from_uri("file:///bad%zz"), None);
    }
}
