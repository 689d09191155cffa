//! The FMI 2.0 Model Exchange functions (standard chapter 3): the shared bodies of [`crate::me`]
//! under their FMI 2.0 names, and the C conversions of the three whose out-arguments are FMI 2.0's
//! own (`fmi2EventInfo`, `fmi2Boolean`s, the directional derivative's value references).

pub use crate::me::{
    enter_continuous_time_mode, enter_event_mode, get_continuous_states, get_derivatives,
    get_event_indicators, get_nominals_of_continuous_states, model_exchange, set_continuous_states,
    set_time,
};

use crate::instance::Refusal;
use crate::interface::ModelExchange;
use crate::me::{DirectionalArguments, completed_step, directional_derivative, discrete_update};
use crate::sys::*;

/// `fmi2NewDiscreteStates`: the model's discrete update, reported in `event_info`.
///
/// # Safety
/// `c` as in [`crate::glue::instantiate`]'s result; `event_info` NULL or valid.
pub unsafe fn new_discrete_states<M: ModelExchange>(
    c: fmi2Component,
    event_info: *mut fmi2EventInfo,
) -> fmi2Status {
    let flag = |b: bool| fmi2Boolean::from(b);
    // SAFETY: forwarded contract; `event_info` is written only when it is not NULL.
    unsafe {
        discrete_update::<M>(c, !event_info.is_null(), |update| {
            *event_info = fmi2EventInfo {
                newDiscreteStatesNeeded: flag(update.discrete_states_need_update),
                terminateSimulation: flag(update.terminate_simulation),
                nominalsOfContinuousStatesChanged: flag(
                    update.nominals_of_continuous_states_changed,
                ),
                valuesOfContinuousStatesChanged: flag(update.values_of_continuous_states_changed),
                nextEventTimeDefined: flag(update.next_event_time.is_some()),
                nextEventTime: update.next_event_time.unwrap_or(0.0),
            };
        })
    }
}

/// `fmi2CompletedIntegratorStep`: asks for a step event when the model does.
///
/// # Safety
/// `c` a live instance; the two out-pointers NULL or valid.
pub unsafe fn completed_integrator_step<M: ModelExchange>(
    c: fmi2Component,
    _no_set_fmu_state_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    let valid = !enter_event_mode.is_null() && !terminate_simulation.is_null();
    // SAFETY: forwarded contract; the pointers are written only when neither is NULL.
    unsafe {
        completed_step::<M>(c, valid, |event| {
            *enter_event_mode = fmi2Boolean::from(event);
            *terminate_simulation = fmi2Boolean::from(false);
        })
    }
}

/// `fmi2GetDirectionalDerivative`: refused unless the interface declares
/// `providesDirectionalDerivative`; value references are checked by the model.
///
/// # Safety
/// `c` a live instance; the arrays NULL or valid for their lengths.
pub unsafe fn get_directional_derivative<M: ModelExchange>(
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: usize,
    known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    let args = DirectionalArguments {
        unknowns: (unknown, n_unknown),
        knowns: (known, n_known),
        seed: (dv_known, n_known),
        sensitivity: (dv_unknown, n_unknown),
    };
    let same = |vrs: &[u32]| Ok::<_, Refusal>(vrs.to_vec());
    // SAFETY: forwarded contract.
    unsafe { directional_derivative::<M>(c, args, same) }
}
