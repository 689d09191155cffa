//! The FMI 3.0 Model Exchange functions (standard chapter 3): the shared bodies of [`crate::me`]
//! (the same as FMI 2.0's) under their FMI 3.0 names, the C conversions of those whose arguments are
//! FMI 3.0's own (fmi3UpdateDiscreteStates' six out-arguments, fmi3CompletedIntegratorStep's,
//! directional derivatives by FMI 3.0 value reference, the two counts), and the export macros.

pub use crate::me::{
    enter_continuous_time_mode, get_continuous_states, get_derivatives, get_event_indicators,
    get_nominals_of_continuous_states, set_continuous_states, set_time,
};

use fmi_sys::fmi3::*;
use model_description::fmi3::{Fmi3Target, Fmi3Type};

use crate::component::with_instance;
use crate::ffi::OK;
use crate::instance::Refusal;
use crate::interface::ModelExchange;
use crate::me::{DirectionalArguments, completed_step, directional_derivative, discrete_update};
use crate::state::Function;

/// The six out-arguments of fmi3UpdateDiscreteStates.
pub struct DiscreteUpdateReport {
    /// `discreteStatesNeedUpdate`.
    pub discrete_states_need_update: *mut fmi3Boolean,
    /// `terminateSimulation`.
    pub terminate_simulation: *mut fmi3Boolean,
    /// `nominalsOfContinuousStatesChanged`.
    pub nominals_changed: *mut fmi3Boolean,
    /// `valuesOfContinuousStatesChanged`.
    pub values_changed: *mut fmi3Boolean,
    /// `nextEventTimeDefined`.
    pub next_event_time_defined: *mut fmi3Boolean,
    /// `nextEventTime`.
    pub next_event_time: *mut fmi3Float64,
}

/// `fmi3UpdateDiscreteStates`: the model's discrete update, reported in the out-arguments.
///
/// # Safety
/// `instance` a live instance or NULL; every pointer of `report` NULL or writable.
pub unsafe fn update_discrete_states<M: ModelExchange>(
    instance: fmi3Instance,
    report: DiscreteUpdateReport,
) -> fmi3Status {
    let flags = [
        report.discrete_states_need_update,
        report.terminate_simulation,
        report.nominals_changed,
        report.values_changed,
        report.next_event_time_defined,
    ];
    let valid = flags.iter().all(|p| !p.is_null()) && !report.next_event_time.is_null();
    // SAFETY: forwarded contract; the pointers are written only when none is NULL.
    unsafe {
        discrete_update::<M>(instance, valid, |update| {
            *report.discrete_states_need_update = update.discrete_states_need_update;
            *report.terminate_simulation = update.terminate_simulation;
            *report.nominals_changed = update.nominals_of_continuous_states_changed;
            *report.values_changed = update.values_of_continuous_states_changed;
            *report.next_event_time_defined = update.next_event_time.is_some();
            *report.next_event_time = update.next_event_time.unwrap_or(0.0);
        })
    }
}

/// `fmi3CompletedIntegratorStep`: asks for a step event when the model does.
///
/// # Safety
/// `instance` a live instance or NULL; the two out-pointers NULL or valid.
pub unsafe fn completed_integrator_step<M: ModelExchange>(
    instance: fmi3Instance,
    _no_set_fmu_state_prior: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    let valid = !enter_event_mode.is_null() && !terminate_simulation.is_null();
    // SAFETY: forwarded contract; the pointers are written only when neither is NULL.
    unsafe {
        completed_step::<M>(instance, valid, |event| {
            *enter_event_mode = event;
            *terminate_simulation = false;
        })
    }
}

/// `fmi3GetNumberOfContinuousStates` / `fmi3GetNumberOfEventIndicators` (`states` chooses): the
/// interface's counts (no structural parameter changes them).
///
/// # Safety
/// `instance` a live instance or NULL; `n` NULL or writable.
pub unsafe fn get_number<M: ModelExchange>(
    instance: fmi3Instance,
    states: bool,
    n: *mut usize,
) -> fmi3Status {
    let (function, count) = if states {
        (
            Function::GetNumberOfContinuousStates,
            M::interface().continuous_state_count(),
        )
    } else {
        (
            Function::GetNumberOfEventIndicators,
            M::interface().event_indicator_count(),
        )
    };
    // SAFETY: forwarded contract; `n` is written only when it is not NULL.
    unsafe {
        with_instance::<M>(instance, function, |_| {
            if n.is_null() {
                return Err(Refusal::error("the count's pointer is NULL"));
            }
            *n = count;
            Ok(OK)
        })
    }
}

/// FMI 3.0 value references as the FMI 2.0 Real value references the model answers for; refused
/// when one is not a Float64 variable of the table.
fn fmi2_reals<M: ModelExchange>(vrs: &[u32]) -> Result<Vec<u32>, Refusal> {
    let references = M::interface().fmi3_value_references();
    vrs.iter()
        .map(|&vr| match references.target(vr) {
            Some(Fmi3Target::Variable {
                kind: Fmi3Type::Float64,
                value_reference,
                ..
            }) => Ok(value_reference),
            _ => Err(Refusal::error(format!(
                "value reference {vr} is not a Float64 variable of this FMU's states, derivatives or inputs"
            ))),
        })
        .collect()
}

/// `fmi3GetDirectionalDerivative`: refused unless `providesDirectionalDerivatives`; the value
/// references are FMI 3.0's, mapped to the table's; the lengths of seed and sensitivity must be the
/// numbers of knowns and unknowns (every variable is a scalar).
///
/// # Safety
/// `instance` a live instance or NULL; the arrays NULL or valid for their lengths.
pub unsafe fn get_directional_derivative<M: ModelExchange>(
    instance: fmi3Instance,
    args: DirectionalArguments,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { directional_derivative::<M>(instance, args, fmi2_reals::<M>) }
}

/// Emits the FMI 3.0 Model Exchange functions of a model that implements [`ModelExchange`].
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi3_model_exchange {
    ($model:ty) => {
        const _: () = {
            use $crate::fmi3::me;
            use $crate::sys3::*;

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                unsafe { me::enter_continuous_time_mode::<$model>(instance) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                instance: fmi3Instance,
                discrete_states_need_update: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                nominals_changed: *mut fmi3Boolean,
                values_changed: *mut fmi3Boolean,
                next_event_time_defined: *mut fmi3Boolean,
                next_event_time: *mut fmi3Float64,
            ) -> fmi3Status {
                let report = me::DiscreteUpdateReport {
                    discrete_states_need_update,
                    terminate_simulation,
                    nominals_changed,
                    values_changed,
                    next_event_time_defined,
                    next_event_time,
                };
                unsafe { me::update_discrete_states::<$model>(instance, report) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                instance: fmi3Instance,
                no_set_fmu_state_prior: fmi3Boolean,
                enter_event_mode: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
            ) -> fmi3Status {
                unsafe {
                    me::completed_integrator_step::<$model>(
                        instance,
                        no_set_fmu_state_prior,
                        enter_event_mode,
                        terminate_simulation,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetTime(
                instance: fmi3Instance,
                time: fmi3Float64,
            ) -> fmi3Status {
                unsafe { me::set_time::<$model>(instance, time) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                instance: fmi3Instance,
                states: *const fmi3Float64,
                n: usize,
            ) -> fmi3Status {
                unsafe { me::set_continuous_states::<$model>(instance, states, n) }
            }
            $crate::__fmi3_vector! { $model;
                fmi3GetContinuousStateDerivatives => get_derivatives;
                fmi3GetEventIndicators => get_event_indicators;
                fmi3GetContinuousStates => get_continuous_states;
                fmi3GetNominalsOfContinuousStates => get_nominals_of_continuous_states;
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                instance: fmi3Instance,
                n: *mut usize,
            ) -> fmi3Status {
                unsafe { me::get_number::<$model>(instance, true, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                instance: fmi3Instance,
                n: *mut usize,
            ) -> fmi3Status {
                unsafe { me::get_number::<$model>(instance, false, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                instance: fmi3Instance,
                unknowns: *const fmi3ValueReference,
                n_unknowns: usize,
                knowns: *const fmi3ValueReference,
                n_knowns: usize,
                seed: *const fmi3Float64,
                n_seed: usize,
                sensitivity: *mut fmi3Float64,
                n_sensitivity: usize,
            ) -> fmi3Status {
                let args = $crate::me::DirectionalArguments {
                    unknowns: (unknowns, n_unknowns),
                    knowns: (knowns, n_knowns),
                    seed: (seed, n_seed),
                    sensitivity: (sensitivity, n_sensitivity),
                };
                unsafe { me::get_directional_derivative::<$model>(instance, args) }
            }
        };
    };
}

/// The four vector getters of FMI 3.0 Model Exchange: `name(instance, values, n)`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_vector {
    ($model:ty; $($name:ident => $body:ident;)*) => {
        $(
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name(
                instance: fmi3Instance,
                values: *mut fmi3Float64,
                n: usize,
            ) -> fmi3Status {
                unsafe { me::$body::<$model>(instance, values, n) }
            }
        )*
    };
}

/// Emits the FMI 3.0 Model Exchange functions of a Co-Simulation-only model, each refusing.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi3_model_exchange_unsupported {
    ($model:ty) => {
        const _: () = {
            use $crate::sys3::*;
            $crate::__fmi3_unsupported! { $model;
                fmi3GetDirectionalDerivative(unknowns: *const fmi3ValueReference, n_unknowns: usize, knowns: *const fmi3ValueReference, n_knowns: usize, seed: *const fmi3Float64, n_seed: usize, sensitivity: *mut fmi3Float64, n_sensitivity: usize);
                fmi3UpdateDiscreteStates(discrete_states_need_update: *mut fmi3Boolean, terminate_simulation: *mut fmi3Boolean, nominals_changed: *mut fmi3Boolean, values_changed: *mut fmi3Boolean, next_event_time_defined: *mut fmi3Boolean, next_event_time: *mut fmi3Float64);
                fmi3EnterContinuousTimeMode();
                fmi3CompletedIntegratorStep(no_set_fmu_state_prior: fmi3Boolean, enter_event_mode: *mut fmi3Boolean, terminate_simulation: *mut fmi3Boolean);
                fmi3SetTime(time: fmi3Float64);
                fmi3SetContinuousStates(states: *const fmi3Float64, n: usize);
                fmi3GetContinuousStateDerivatives(derivatives: *mut fmi3Float64, n: usize);
                fmi3GetEventIndicators(indicators: *mut fmi3Float64, n: usize);
                fmi3GetContinuousStates(states: *mut fmi3Float64, n: usize);
                fmi3GetNominalsOfContinuousStates(nominals: *mut fmi3Float64, n: usize);
                fmi3GetNumberOfEventIndicators(n: *mut usize);
                fmi3GetNumberOfContinuousStates(n: *mut usize);
            }
        };
    };
}
