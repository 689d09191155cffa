//! The bodies of the exported `fmi3*` functions, generic over the model, over the same instance,
//! guard, panic firewall and logging as the FMI 2.0 glue ([`crate::component`]): instantiation
//! (Co-Simulation without Event Mode, early return or intermediate update; Model Exchange when the
//! model offers it), the life cycle and `fmi3DoStep`. The functions whose bodies are the same in
//! FMI 2.0 are the shared ones, re-exported here under their FMI 3.0 names.

use std::ffi::c_char;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use fmi_sys::fmi3::*;

use super::state::Function;
use crate::CoSimModel;
use crate::component::{
    Component, Logger, enter_initialization, refuse_instantiation, with_instance,
};
pub use crate::component::{
    exit_initialization_mode, free_instance, reset, set_debug_logging, terminate,
};
use crate::ffi::{ERROR, FATAL, OK, panic_message, text};
use crate::instance::{Refresh, Refusal};
use crate::interface::Context;

/// `fmi3GetVersion`.
pub fn version() -> *const c_char {
    c"3.0".as_ptr()
}

/// What fmi3InstantiateCoSimulation and fmi3InstantiateModelExchange were given, besides the
/// callbacks (Model Exchange has neither Event Mode nor intermediate variables to ask for: false, 0).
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

/// Checks the arguments of an instantiation; the context of the instance or the reason.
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

/// An instance (Model Exchange when `refresh` is given), or NULL with the logged reason.
///
/// # Safety
/// String arguments are NULL or NUL-terminated; `log_message` is NULL or a valid logger.
unsafe fn instantiate<M: CoSimModel>(
    function: &str,
    args: InstantiateArguments,
    logger: Logger,
    refresh: Option<Refresh<M>>,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| -> fmi3Instance {
        // SAFETY: forwarded contract.
        match unsafe { instantiation_context::<M>(&args) } {
            Ok(context) => {
                Component::<M>::new(logger, context, args.logging_on, refresh).into_raw(function)
            }
            Err(message) => refuse_instantiation(&logger, function, &message, ERROR),
        }
    }));
    result.unwrap_or_else(|payload| {
        let message = format!("panic: {}", panic_message(payload.as_ref()));
        let logger = fmi3_logger(std::ptr::null_mut(), None);
        refuse_instantiation(&logger, function, &message, FATAL)
    })
}

fn fmi3_logger(
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> Logger {
    Logger::Fmi3 {
        environment,
        log_message,
    }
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
    let logger = fmi3_logger(environment, log_message);
    // SAFETY: forwarded contract.
    unsafe { instantiate::<M>("fmi3InstantiateCoSimulation", args, logger, None) }
}

/// `fmi3InstantiateModelExchange`: an instance when the model offers Model Exchange (`refresh`,
/// from [`crate::me::model_exchange`]), else NULL with the reason; the same checks as
/// Co-Simulation otherwise.
///
/// # Safety
/// String arguments are NULL or NUL-terminated; `log_message` is NULL or a valid logger.
pub unsafe fn instantiate_model_exchange<M: CoSimModel>(
    args: InstantiateArguments,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    refresh: Option<Refresh<M>>,
) -> fmi3Instance {
    if refresh.is_none() {
        return instantiate_unsupported::<M>("ModelExchange", environment, log_message);
    }
    let logger = fmi3_logger(environment, log_message);
    // SAFETY: forwarded contract.
    unsafe { instantiate::<M>("fmi3InstantiateModelExchange", args, logger, refresh) }
}

/// `fmi3InstantiateScheduledExecution`, and `fmi3InstantiateModelExchange` of a model without
/// Model Exchange: NULL with a logged reason.
pub fn instantiate_unsupported<M: CoSimModel>(
    interface_type: &str,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let offered = if M::interface().model_exchange() {
        "Co-Simulation and Model Exchange"
    } else {
        "Co-Simulation"
    };
    let message = format!(
        "{} supports {offered} only",
        M::interface().model_identifier
    );
    let function = format!("fmi3Instantiate{interface_type}");
    let logger = fmi3_logger(environment, log_message);
    refuse_instantiation(&logger, &function, &message, ERROR)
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
            enter_initialization(comp);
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

/// `fmi3EnterEventMode` of a Co-Simulation instance (which has no Event Mode), or of any instance
/// of a model without Model Exchange: refused with the reason.
///
/// # Safety
/// `instance` as in [`with_instance`].
pub unsafe fn enter_event_mode<M: CoSimModel>(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(instance, Function::EnterEventMode, |_| {
            Err(Refusal::error(
                "not supported by this FMU's Co-Simulation (hasEventMode=\"false\")",
            ))
        })
    }
}

/// `fmi3EnterEventMode` of an FMU with Model Exchange: Event Mode for a Model Exchange instance,
/// refused for a Co-Simulation one.
///
/// # Safety
/// `instance` as in [`with_instance`].
pub unsafe fn enter_event_mode_me<M: crate::ModelExchange>(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: `instance` is NULL or a live Component<M> by the contract.
    let model_exchange = !instance.is_null()
        && unsafe { &*instance.cast::<Component<M>>() }
            .inner
            .model_exchange();
    if model_exchange {
        // SAFETY: forwarded contract.
        unsafe { crate::me::enter_event_mode::<M>(instance) }
    } else {
        // SAFETY: forwarded contract.
        unsafe { enter_event_mode::<M>(instance) }
    }
}
