//! The FMU side of the FMI 2.0 C ABI, Co-Simulation and Model Exchange, written once for every model
//! of the project.
//!
//! A model implements the safe [`CoSimModel`] trait over a variable table ([`Interface`]) and one line,
//! [`export_fmu!`], emits every `fmi2*` function of `fmi2Functions.h` that a Co-Simulation FMU provides.
//! The table is the single source of truth: it drives get/set dispatch (generic, by value reference), the
//! generated `modelDescription.xml` and its GUID.
//!
//! What the glue guarantees, for any model:
//! * the FMI 2.0 state machines (standard sections 4.2.4 and 3.2.3) as one table of allowed states checked by one guard
//!   at the top of every function ([`state`]); an illegal call returns `fmi2Error` and logs the function
//!   and the state; after an Error only the calls the standard still allows are accepted;
//! * every exported body runs under `catch_unwind`: a panic becomes `fmi2Fatal` with a log line;
//! * the logger is always called with the format `"%s"` and the message as its argument;
//! * bad input (unknown value reference, NaN, out of range, not settable now) is refused with a message
//!   naming the variable and the value, and no variable of the instance changes;
//! * FMU state save/restore is exact, serialized bytes carry a format version, the GUID and a checksum;
//! * a model that also implements [`ModelExchange`] is exported with both interfaces in one binary
//!   ([`export_fmu!`] with `model_exchange`, functions in [`glue_me`]); the instance's type is chosen
//!   by fmi2Instantiate and each function checks it.

mod component;
mod ffi;
pub mod fmi3;
pub mod fmu_state;
pub mod glue;
pub mod glue_me;
mod instance;
pub mod me;
mod snapshot;
pub mod state;

// The variable table, the model traits and the parameter glue live in `fmu-interface` (standard-
// and ABI-neutral, issue 18); re-exported so FMU crates name them from here, and aliased so the
// glue's `crate::interface::...` paths read as before.
pub use fmi_sys::fmi2 as sys;
pub use fmi_sys::fmi3 as sys3;
use fmu_interface as interface;
pub use fmu_interface::{
    BoolVar, CoSimModel, Context, DEFAULT_MAX_COMMUNICATION_STEP, EventUpdate, IntVar, Interface,
    InterfaceBuilder, LogCategory, ModelError, ModelExchange, ModelStatus, RealAttributes, RealVar,
    StrVar, Values, WARNING_CATEGORY, parameters,
};
pub use model_description;

/// What a `<modelIdentifier>-description` binary prints for its arguments: the FMI 2.0
/// modelDescription.xml with none, the FMI 3.0 one with `--fmi3`; anything else is refused by name.
pub fn description_for_args<M: CoSimModel>(
    args: impl IntoIterator<Item = String>,
) -> Result<String, String> {
    let args: Vec<String> = args.into_iter().collect();
    match args.as_slice() {
        [] => Ok(M::interface().model_description().to_xml()),
        [flag] if flag == "--fmi3" => Ok(M::interface().fmi3_model_description().to_xml()),
        other => Err(format!(
            "unknown arguments {other:?}; usage: {}-description [--fmi3]",
            M::interface().model_identifier
        )),
    }
}

pub use model_description::text::{compact_numbers, readable};

/// Emits every `fmi2*` and every `fmi3*` function of a Co-Simulation FMU for the model type, as
/// `#[no_mangle]` C symbols: one shared library serves the FMI 2.0 and the FMI 3.0 archive (the two
/// standards' names do not clash; see [`fmi3`]). With `model_exchange`, the FMI 2.0 Model Exchange
/// functions too (the model implements [`ModelExchange`] and its interface declares
/// [`InterfaceBuilder::model_exchange`]): one binary, both interfaces.
///
/// Use once per shared library: `fmi2_export::export_fmu!(PlantModel);` or
/// `fmi2_export::export_fmu!(PlantModel, model_exchange);`
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        $crate::__export_fmu_functions!($model, None);
        $crate::__export_fmi2_directional_derivative!(
            $model,
            glue::directional_derivative_unsupported
        );
        $crate::__export_fmi3_functions!($model, None, enter_event_mode);
        $crate::__export_fmi3_model_exchange_unsupported!($model);
    };
    ($model:ty, model_exchange) => {
        $crate::__export_fmu_functions!($model, $crate::glue_me::model_exchange::<$model>());
        $crate::__export_fmi2_directional_derivative!($model, glue_me::get_directional_derivative);
        $crate::__export_model_exchange_functions!($model);
        $crate::__export_fmi3_functions!(
            $model,
            $crate::glue_me::model_exchange::<$model>(),
            enter_event_mode_me
        );
        $crate::__export_fmi3_model_exchange!($model);
    };
}

/// fmi2GetDirectionalDerivative, whose body is `$module::$function` (Model Exchange's, or the
/// refusal of an FMU that does not provide it).
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2_directional_derivative {
    ($model:ty, $module:ident :: $function:ident) => {
        const _: () = {
            use $crate::sys::*;
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                unknown: *const fmi2ValueReference,
                n_unknown: usize,
                known: *const fmi2ValueReference,
                n_known: usize,
                dv_known: *const fmi2Real,
                dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    $crate::$module::$function::<$model>(
                        c, unknown, n_unknown, known, n_known, dv_known, dv_unknown,
                    )
                }
            }
        };
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __export_model_exchange_functions {
    ($model:ty) => {
        const _: () = {
            use $crate::glue_me;
            use $crate::sys::*;

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                unsafe { glue_me::enter_event_mode::<$model>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                event_info: *mut fmi2EventInfo,
            ) -> fmi2Status {
                unsafe { glue_me::new_discrete_states::<$model>(c, event_info) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                unsafe { glue_me::enter_continuous_time_mode::<$model>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                no_set_fmu_state_prior: fmi2Boolean,
                enter_event_mode: *mut fmi2Boolean,
                terminate_simulation: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe {
                    glue_me::completed_integrator_step::<$model>(
                        c,
                        no_set_fmu_state_prior,
                        enter_event_mode,
                        terminate_simulation,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
                unsafe { glue_me::set_time::<$model>(c, time) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                x: *const fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                unsafe { glue_me::set_continuous_states::<$model>(c, x, nx) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                dx: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                unsafe { glue_me::get_derivatives::<$model>(c, dx, nx) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                z: *mut fmi2Real,
                ni: usize,
            ) -> fmi2Status {
                unsafe { glue_me::get_event_indicators::<$model>(c, z, ni) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                x: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                unsafe { glue_me::get_continuous_states::<$model>(c, x, nx) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                x: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                unsafe { glue_me::get_nominals_of_continuous_states::<$model>(c, x, nx) }
            }
        };
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmu_functions {
    ($model:ty, $refresh:expr) => {
        const _: () = {
            use ::std::os::raw::c_char;
            use $crate::glue;
            use $crate::sys::*;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                glue::types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                glue::version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                logging_on: fmi2Boolean,
                n: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                unsafe { glue::set_debug_logging::<$model>(c, logging_on, n, categories) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                instance_name: fmi2String,
                fmu_type: fmi2Type,
                guid: fmi2String,
                resource_location: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                unsafe {
                    glue::instantiate::<$model>(
                        instance_name,
                        fmu_type,
                        guid,
                        resource_location,
                        functions,
                        visible,
                        logging_on,
                        $refresh,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { glue::free_instance::<$model>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tolerance_defined: fmi2Boolean,
                tolerance: fmi2Real,
                start_time: fmi2Real,
                stop_time_defined: fmi2Boolean,
                stop_time: fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    glue::setup_experiment::<$model>(
                        c,
                        tolerance_defined,
                        tolerance,
                        start_time,
                        stop_time_defined,
                        stop_time,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { glue::enter_initialization_mode::<$model>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { glue::exit_initialization_mode::<$model>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { glue::terminate::<$model>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { glue::reset::<$model>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { glue::get_real::<$model>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { glue::get_integer::<$model>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { glue::get_boolean::<$model>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { glue::get_string::<$model>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { glue::set_real::<$model>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                unsafe { glue::set_integer::<$model>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                unsafe { glue::set_boolean::<$model>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2String,
            ) -> fmi2Status {
                unsafe { glue::set_string::<$model>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { glue::get_fmu_state::<$model>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { glue::set_fmu_state::<$model>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { glue::free_fmu_state::<$model>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                state: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                unsafe { glue::serialized_fmu_state_size::<$model>(c, state, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                unsafe { glue::serialize_fmu_state::<$model>(c, state, bytes, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { glue::deserialize_fmu_state::<$model>(c, bytes, size, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                order: *const fmi2Integer,
                value: *const fmi2Real,
            ) -> fmi2Status {
                let _ = (vr, nvr, order, value);
                unsafe { glue::unsupported::<$model>(c, glue::Function::SetRealInputDerivatives) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                order: *const fmi2Integer,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                let _ = (vr, nvr, order, value);
                unsafe { glue::unsupported::<$model>(c, glue::Function::GetRealOutputDerivatives) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                current_communication_point: fmi2Real,
                communication_step_size: fmi2Real,
                no_set_fmu_state_prior: fmi2Boolean,
            ) -> fmi2Status {
                unsafe {
                    glue::do_step::<$model>(
                        c,
                        current_communication_point,
                        communication_step_size,
                        no_set_fmu_state_prior,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe { glue::cancel_step::<$model>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Status,
            ) -> fmi2Status {
                unsafe { glue::get_status::<$model>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { glue::get_real_status::<$model>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { glue::get_integer_status::<$model>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { glue::get_boolean_status::<$model>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { glue::get_string_status::<$model>(c, kind, value) }
            }
        };
    };
}
