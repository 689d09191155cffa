//! The FMI 3.0 glue: every `fmi3*` function of `fmi3Functions.h` for a [`CoSimModel`], over the same
//! variable table, instance, state machine states and FMU-state snapshots as the FMI 2.0 glue.
//!
//! The FMU is Co-Simulation without Event Mode, early return or intermediate update (the model takes
//! whole steps); functions of capabilities it does not declare are exported (every importer resolves
//! them all) and refuse with fmi3Error and a logged reason. The description is generated from the
//! FMI 2.0 one by [`model_description::fmi3::from_fmi2`]; FMI 3.0 value references are FMI 2.0
//! ModelStructure indices, 0 is `time`.
//!
//! File layout: [`state`] the table of allowed states, `glue` instantiation, life cycle and stepping,
//! `values` get/set, `fmu_state` FMU states; the export macro is at the bottom of this file.

pub mod fmu_state;
pub mod glue;
pub mod me;
pub mod state;
pub mod values;

// `Interface::fmi3_model_description`, `instantiation_token` and `fmi3_value_references` are
// computed with the table, in `fmu-interface`.

/// Emits the `fmi3*` functions that take an instance and refuse, for capabilities the FMU does not
/// declare. Each: `name(instance, other arguments...)`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_unsupported {
    ($model:ty; $($name:ident($($arg:ident: $ty:ty),*);)*) => {
        $(
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
                $(let _ = $arg;)*
                unsafe { $crate::fmi3::glue::unsupported::<$model>(instance, stringify!($name)) }
            }
        )*
    };
}

/// Emits the fmi3Get/fmi3Set functions of types no variable of the FMU has.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_absent_types {
    ($model:ty; $($get:ident, $set:ident, $label:literal, $ty:ty;)*) => {
        $(
            $crate::__fmi3_absent_type!($model, $get, Get3, concat!("fmi3Get", $label), *mut $ty);
            $crate::__fmi3_absent_type!($model, $set, Set3, concat!("fmi3Set", $label), *const $ty);
        )*
    };
}

/// One fmi3Get/fmi3Set of an absent type (`$variant` is `Get3` or `Set3`).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_absent_type {
    ($model:ty, $name:ident, $variant:ident, $c_name:expr, $values:ty) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: $values,
            _n_values: usize,
        ) -> fmi3Status {
            unsafe {
                $crate::fmi3::values::absent_type::<$model>(
                    instance,
                    $crate::state::Function::$variant($c_name),
                    vr,
                    nvr,
                )
            }
        }
    };
}

/// Emits the `fmi3*` functions every FMU has for the model type (called by [`crate::export_fmu!`]:
/// one shared library carries both standards; their symbols do not clash): `$refresh` is the Model
/// Exchange refresh (None without), `$enter_event_mode` the glue function of fmi3EnterEventMode.
/// The Model Exchange functions are emitted by [`crate::__export_fmi3_model_exchange!`] or refused
/// by [`crate::__export_fmi3_model_exchange_unsupported!`].
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi3_functions {
    ($model:ty, $refresh:expr, $enter_event_mode:ident) => {
        const _: () = {
            use ::std::os::raw::c_char;
            use $crate::fmi3::{fmu_state, glue, values};
            use $crate::sys3::*;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                glue::version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                instance: fmi3Instance,
                logging_on: fmi3Boolean,
                n: usize,
                categories: *const fmi3String,
            ) -> fmi3Status {
                unsafe { glue::set_debug_logging::<$model>(instance, logging_on, n, categories) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                instance_name: fmi3String,
                token: fmi3String,
                resource_path: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                let args = glue::InstantiateArguments {
                    instance_name,
                    token,
                    resource_path,
                    logging_on,
                    event_mode_used: false,
                    required_intermediate: 0,
                };
                unsafe {
                    glue::instantiate_model_exchange::<$model>(
                        args,
                        environment,
                        log_message,
                        $refresh,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instance_name: fmi3String,
                token: fmi3String,
                resource_path: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                _early_return_allowed: fmi3Boolean,
                _required_intermediate_variables: *const fmi3ValueReference,
                n_required_intermediate_variables: usize,
                environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                _intermediate_update: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                let args = glue::InstantiateArguments {
                    instance_name,
                    token,
                    resource_path,
                    logging_on,
                    event_mode_used,
                    required_intermediate: n_required_intermediate_variables,
                };
                unsafe { glue::instantiate_co_simulation::<$model>(args, environment, log_message) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                _instance_name: fmi3String,
                _token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                _clock_update: fmi3ClockUpdateCallback,
                _lock_preemption: fmi3LockPreemptionCallback,
                _unlock_preemption: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                glue::instantiate_unsupported::<$model>(
                    "ScheduledExecution",
                    environment,
                    log_message,
                )
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
                unsafe { glue::free_instance::<$model>(instance) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                instance: fmi3Instance,
                _tolerance_defined: fmi3Boolean,
                _tolerance: fmi3Float64,
                start_time: fmi3Float64,
                stop_time_defined: fmi3Boolean,
                stop_time: fmi3Float64,
            ) -> fmi3Status {
                unsafe {
                    glue::enter_initialization_mode::<$model>(
                        instance,
                        start_time,
                        stop_time_defined.then_some(stop_time),
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                unsafe { glue::exit_initialization_mode::<$model>(instance) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { glue::$enter_event_mode::<$model>(instance) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
                unsafe { glue::terminate::<$model>(instance) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
                unsafe { glue::reset::<$model>(instance) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetFloat64(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3Float64,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { values::get_float64::<$model>(instance, vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetInt32(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3Int32,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { values::get_int32::<$model>(instance, vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetInt64(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3Int64,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { values::get_int64::<$model>(instance, vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetBoolean(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3Boolean,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { values::get_boolean::<$model>(instance, vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetString(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3String,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { values::get_string::<$model>(instance, vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetFloat64(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3Float64,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { values::set_float64::<$model>(instance, vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetInt32(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3Int32,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { values::set_int32::<$model>(instance, vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetInt64(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3Int64,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { values::set_int64::<$model>(instance, vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetBoolean(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3Boolean,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { values::set_boolean::<$model>(instance, vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetString(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3String,
                n_values: usize,
            ) -> fmi3Status {
                unsafe { values::set_string::<$model>(instance, vr, nvr, values, n_values) }
            }
            $crate::__fmi3_absent_types! { $model;
                fmi3GetFloat32, fmi3SetFloat32, "Float32", fmi3Float32;
                fmi3GetInt8, fmi3SetInt8, "Int8", fmi3Int8;
                fmi3GetUInt8, fmi3SetUInt8, "UInt8", fmi3UInt8;
                fmi3GetInt16, fmi3SetInt16, "Int16", fmi3Int16;
                fmi3GetUInt16, fmi3SetUInt16, "UInt16", fmi3UInt16;
                fmi3GetUInt32, fmi3SetUInt32, "UInt32", fmi3UInt32;
                fmi3GetUInt64, fmi3SetUInt64, "UInt64", fmi3UInt64;
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetFMUState(
                instance: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { fmu_state::get_fmu_state::<$model>(instance, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetFMUState(
                instance: fmi3Instance,
                state: fmi3FMUState,
            ) -> fmi3Status {
                unsafe { fmu_state::set_fmu_state::<$model>(instance, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                instance: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { fmu_state::free_fmu_state::<$model>(instance, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                instance: fmi3Instance,
                state: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                unsafe { fmu_state::serialized_fmu_state_size::<$model>(instance, state, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                instance: fmi3Instance,
                state: fmi3FMUState,
                bytes: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                unsafe { fmu_state::serialize_fmu_state::<$model>(instance, state, bytes, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                instance: fmi3Instance,
                bytes: *const fmi3Byte,
                size: usize,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { fmu_state::deserialize_fmu_state::<$model>(instance, bytes, size, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3DoStep(
                instance: fmi3Instance,
                current_communication_point: fmi3Float64,
                communication_step_size: fmi3Float64,
                _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut fmi3Float64,
            ) -> fmi3Status {
                let report = glue::StepReport {
                    event_handling_needed,
                    terminate_simulation,
                    early_return,
                    last_successful_time,
                };
                unsafe {
                    glue::do_step::<$model>(
                        instance,
                        current_communication_point,
                        communication_step_size,
                        report,
                    )
                }
            }
            $crate::__fmi3_unsupported! { $model;
                fmi3GetBinary(vr: *const fmi3ValueReference, nvr: usize, sizes: *mut usize, values: *mut fmi3Binary, n_values: usize);
                fmi3SetBinary(vr: *const fmi3ValueReference, nvr: usize, sizes: *const usize, values: *const fmi3Binary, n_values: usize);
                fmi3GetClock(vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Clock);
                fmi3SetClock(vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Clock);
                fmi3GetNumberOfVariableDependencies(vr: fmi3ValueReference, n: *mut usize);
                fmi3GetVariableDependencies(dependent: fmi3ValueReference, element_indices_of_dependent: *mut usize, independents: *mut fmi3ValueReference, element_indices_of_independents: *mut usize, kinds: *mut fmi3DependencyKind, n: usize);
                fmi3GetAdjointDerivative(unknowns: *const fmi3ValueReference, n_unknowns: usize, knowns: *const fmi3ValueReference, n_knowns: usize, seed: *const fmi3Float64, n_seed: usize, sensitivity: *mut fmi3Float64, n_sensitivity: usize);
                fmi3EnterConfigurationMode();
                fmi3ExitConfigurationMode();
                fmi3GetIntervalDecimal(vr: *const fmi3ValueReference, nvr: usize, intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier);
                fmi3GetIntervalFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier);
                fmi3GetShiftDecimal(vr: *const fmi3ValueReference, nvr: usize, shifts: *mut fmi3Float64);
                fmi3GetShiftFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64);
                fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, nvr: usize, intervals: *const fmi3Float64);
                fmi3SetIntervalFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);
                fmi3SetShiftDecimal(vr: *const fmi3ValueReference, nvr: usize, shifts: *const fmi3Float64);
                fmi3SetShiftFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);
                fmi3EvaluateDiscreteStates();
                fmi3EnterStepMode();
                fmi3GetOutputDerivatives(vr: *const fmi3ValueReference, nvr: usize, orders: *const fmi3Int32, values: *mut fmi3Float64, n_values: usize);
                fmi3ActivateModelPartition(clock_reference: fmi3ValueReference, activation_time: fmi3Float64);
            }
        };
    };
}
