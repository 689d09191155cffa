//! The bodies of the exported `fmi2*` functions, generic over the model: FMI 2.0's C arguments are
//! checked for NULL and turned into slices at the top of each function, then the work is done in safe
//! Rust ([`crate::instance`]) under the guard and panic firewall both standards share
//! ([`crate::component`]). The functions whose bodies are the same in FMI 3.0 (free, terminate, reset,
//! exit initialization, FMU states) are the shared ones, re-exported here under their FMI 2.0 names.

use std::ffi::c_char;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use model_description::BaseType;

use crate::CoSimModel;
use crate::component::{
    Component, Logger, enter_initialization, logger_name, refuse_instantiation, with_instance,
};
pub use crate::component::{exit_initialization_mode, free_instance, reset, terminate};
use crate::ffi::{DISCARD, OK, c_string, input_slice, output_slice, panic_message, text, texts};
pub use crate::fmu_state::{
    deserialize_fmu_state, free_fmu_state, get_fmu_state, serialize_fmu_state,
    serialized_fmu_state_size, set_fmu_state,
};
use crate::instance::{Refresh, Refusal, check_integer, check_real};
use crate::interface::Context;
pub use crate::state::Function;
use crate::sys::*;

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
/// `fmi2Instantiate`: an instance of `fmu_type` (Co-Simulation; Model Exchange too when `refresh`,
/// the model's way of computing its outputs, is given); NULL, with a logged reason, for a wrong type
/// or GUID or missing callbacks.
///
/// # Safety
/// String arguments are NULL or NUL-terminated; `functions` is NULL or points to a valid struct.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: CoSimModel>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
    refresh: Option<Refresh<M>>,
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
        let logger = Logger::Fmi2 {
            callbacks,
            instance_name: logger_name(&name),
        };
        let checked = (|| {
            let is_me = check_type(fmu_type, refresh.is_some())?;
            // SAFETY: NULL or NUL-terminated by the contract.
            let context = unsafe { context::<M>(&logger, name, guid, resource_location) }?;
            Ok::<_, String>((is_me, context))
        })();
        match checked {
            Ok((is_me, context)) => {
                let refresh = if is_me { refresh } else { None };
                Component::<M>::new(logger, context, logging_on != 0, refresh)
                    .into_raw("fmi2Instantiate")
            }
            Err(message) => refuse_instantiation(&logger, "fmi2Instantiate", &message, 3),
        }
    }));
    result.unwrap_or_else(|payload| {
        eprintln!(
            "fmi2Instantiate: panic: {}",
            panic_message(payload.as_ref())
        );
        std::ptr::null_mut()
    })
}

/// Whether `fmu_type` asks for Model Exchange (refused when the FMU offers Co-Simulation only).
fn check_type(fmu_type: fmi2Type, model_exchange: bool) -> Result<bool, String> {
    if fmu_type == fmi2Type_fmi2CoSimulation {
        Ok(false)
    } else if fmu_type == fmi2Type_fmi2ModelExchange && model_exchange {
        Ok(true)
    } else if model_exchange {
        Err(format!(
            "fmuType {fmu_type} is neither fmi2ModelExchange ({fmi2Type_fmi2ModelExchange}) nor fmi2CoSimulation ({fmi2Type_fmi2CoSimulation})"
        ))
    } else {
        Err(format!(
            "fmuType {fmu_type} is not fmi2CoSimulation ({fmi2Type_fmi2CoSimulation}); this FMU supports Co-Simulation only"
        ))
    }
}

/// The instance's context from fmi2Instantiate's name, GUID and resource location, or the reason
/// for refusing them. A resource location that is not a file URI is a logged warning.
///
/// # Safety
/// The strings NULL or NUL-terminated.
unsafe fn context<M: CoSimModel>(
    logger: &Logger,
    name: String,
    guid: fmi2String,
    resource_location: fmi2String,
) -> Result<Context, String> {
    if name.is_empty() {
        return Err("instanceName is NULL or empty".into());
    }
    let expected = M::interface().guid();
    // SAFETY: NULL or NUL-terminated by the contract.
    match unsafe { text(guid, "fmuGUID") } {
        Ok(g) if g == expected => {}
        Ok(g) => {
            return Err(format!(
                "fmuGUID {g} does not match this FMU's GUID {expected}"
            ));
        }
        Err(r) => return Err(r.message),
    }
    let resource_dir = if resource_location.is_null() {
        None
    } else {
        // SAFETY: non-NULL and NUL-terminated by the contract.
        let uri =
            unsafe { text(resource_location, "fmuResourceLocation") }.map_err(|r| r.message)?;
        let dir = resource_dir_from_uri(&uri);
        if dir.is_none() {
            logger.log(
                fmi2Status_fmi2Warning,
                "logStatusWarning",
                &format!(
                    "fmi2Instantiate: fmuResourceLocation {uri} is not a file:// URI; resources are unavailable"
                ),
            );
        }
        dir
    };
    Ok(Context {
        instance_name: name,
        resource_dir,
        ..Default::default()
    })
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
    unsafe { crate::component::set_debug_logging::<M>(c, logging_on != 0, n, categories) }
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
            enter_initialization(comp);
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
            let new = texts(value, nvr, "value", "a string value")?;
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

/// `fmi2GetDirectionalDerivative` of an FMU that does not provide it (Co-Simulation only).
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn directional_derivative_unsupported<M: CoSimModel>(
    c: fmi2Component,
    _unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { unsupported::<M>(c, Function::GetDirectionalDerivative) }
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
