//! The bodies of the FMI 2.0 Model Exchange functions (standard chapter 3), generic over a
//! [`ModelExchange`] model; the Co-Simulation and common functions are in [`crate::glue`], whose
//! guard, panic firewall and logging every function here runs under. All `unsafe` is pointer
//! handling at the top of each function, as there.

use crate::glue::{Component, Function, input_slice, output_slice, with_instance};
use crate::instance::Refusal;
use crate::interface::{Context, ModelExchange, Values};
use crate::readable;
use crate::state::State;
use crate::sys::*;

const OK: fmi2Status = fmi2Status_fmi2OK;

/// The Model Exchange instance's model, its values and context; refused for a Co-Simulation
/// instance (the same binary exports both interfaces). Before initialization ends the model is
/// built from the values set so far.
fn model_of<M: ModelExchange>(
    comp: &mut Component<M>,
    function: Function,
) -> Result<(&mut M, &mut Values, &Context), Refusal> {
    if !comp.inner.model_exchange() {
        return Err(Refusal::error(format!(
            "{} is a Model Exchange function; this instance was instantiated for Co-Simulation",
            function.name()
        )));
    }
    if matches!(
        comp.inner.state(),
        State::Instantiated | State::InitializationMode
    ) {
        // Built from the values set so far (rebuilt when more are set: the model is then dirty).
        comp.inner.ensure_model()?;
    }
    let inner = &mut comp.inner;
    let model = inner
        .snapshot
        .model
        .as_mut()
        .ok_or_else(|| Refusal::error("the model is not initialized"))?;
    Ok((model, &mut inner.snapshot.values, &inner.context))
}

/// The length the interface gives a vector argument, or a refusal naming both.
fn check_length(what: &str, given: usize, expected: usize) -> Result<(), Refusal> {
    if given == expected {
        Ok(())
    } else {
        Err(Refusal::error(format!(
            "{what} is {given}, this FMU has {expected}"
        )))
    }
}

/// The outputs `refresh` of a Model Exchange instance ([`ModelExchange::outputs`]).
fn refresh<M: ModelExchange>(model: &mut M, values: &mut Values) -> Result<(), crate::ModelError> {
    model.outputs(values)
}

/// `fmi2Instantiate` of an FMU with both interfaces: a Model Exchange or a Co-Simulation instance.
///
/// # Safety
/// As [`crate::glue::instantiate`].
pub unsafe fn instantiate<M: ModelExchange>(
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
        crate::glue::instantiate_as::<M>(
            (instance_name, fmu_type, guid, resource_location),
            functions,
            visible,
            logging_on,
            Some(refresh::<M>),
        )
    }
}

/// `fmi2EnterEventMode`.
///
/// # Safety
/// `c` as in [`crate::glue::with_instance`].
pub unsafe fn enter_event_mode<M: ModelExchange>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::EnterEventMode, |comp| {
            model_of(comp, Function::EnterEventMode)?;
            comp.inner.snapshot.state = State::EventMode;
            Ok(OK)
        })
    }
}

/// `fmi2EnterContinuousTimeMode`.
///
/// # Safety
/// `c` as in [`crate::glue::with_instance`].
pub unsafe fn enter_continuous_time_mode<M: ModelExchange>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::EnterContinuousTimeMode, |comp| {
            model_of(comp, Function::EnterContinuousTimeMode)?;
            comp.inner.snapshot.state = State::ContinuousTimeMode;
            Ok(OK)
        })
    }
}

/// `fmi2NewDiscreteStates`: the model's discrete update, reported in `event_info`.
///
/// # Safety
/// `c` as in [`crate::glue::with_instance`]; `event_info` NULL or valid.
pub unsafe fn new_discrete_states<M: ModelExchange>(
    c: fmi2Component,
    event_info: *mut fmi2EventInfo,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::NewDiscreteStates, |comp| {
            if event_info.is_null() {
                return Err(Refusal::error("fmi2EventInfo is NULL"));
            }
            let (model, values, context) = model_of(comp, Function::NewDiscreteStates)?;
            let update = model.update_discrete_states(values, context)?;
            comp.inner.stale = true;
            let flag = |b: bool| fmi2Boolean::from(b);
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
            comp.log_event(|| match update.next_event_time {
                Some(t) => format!("discrete update; next time event at {}", readable(t)),
                None => "discrete update; no time event scheduled".into(),
            });
            Ok(OK)
        })
    }
}

/// `fmi2CompletedIntegratorStep`: asks for a step event when the model does.
///
/// # Safety
/// `c` as in [`crate::glue::with_instance`]; the two out-pointers NULL or valid.
pub unsafe fn completed_integrator_step<M: ModelExchange>(
    c: fmi2Component,
    _no_set_fmu_state_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::CompletedIntegratorStep, |comp| {
            if enter_event_mode.is_null() || terminate_simulation.is_null() {
                return Err(Refusal::error(
                    "enterEventMode or terminateSimulation is NULL",
                ));
            }
            let (model, values, _) = model_of(comp, Function::CompletedIntegratorStep)?;
            let event = model.completed_integrator_step(values)?;
            *enter_event_mode = fmi2Boolean::from(event);
            *terminate_simulation = fmi2Boolean::from(false);
            Ok(OK)
        })
    }
}

/// `fmi2SetTime`: a time that is not finite is refused.
///
/// # Safety
/// `c` as in [`crate::glue::with_instance`].
pub unsafe fn set_time<M: ModelExchange>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::SetTime, |comp| {
            if !time.is_finite() {
                return Err(Refusal::error(format!(
                    "time {} is not finite",
                    readable(time)
                )));
            }
            let (model, _, _) = model_of(comp, Function::SetTime)?;
            model.set_time(time);
            let clock = &mut comp.inner.snapshot.clock;
            clock.base_time = time;
            clock.steps = 0;
            comp.inner.stale = true;
            Ok(OK)
        })
    }
}

/// `fmi2SetContinuousStates`: `nx` must be the number of states; non-finite values are refused
/// with nothing changed.
///
/// # Safety
/// `c` as in [`crate::glue::with_instance`]; `x` NULL or valid for `nx` elements.
pub unsafe fn set_continuous_states<M: ModelExchange>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::SetContinuousStates, |comp| {
            check_length("nx", nx, M::interface().continuous_state_count())?;
            let x = input_slice(x, nx, "x")?;
            if let Some(k) = x.iter().position(|v| !v.is_finite()) {
                return Err(Refusal::error(format!(
                    "continuous state {} (of {}) = {} refused: not a finite number",
                    k + 1,
                    state_name::<M>(k),
                    readable(x[k])
                )));
            }
            let (model, _, _) = model_of(comp, Function::SetContinuousStates)?;
            model.set_continuous_states(x)?;
            comp.inner.stale = true;
            Ok(OK)
        })
    }
}

/// The name of the variable that is continuous state `k` (0-based).
fn state_name<M: ModelExchange>(k: usize) -> String {
    let interface = M::interface();
    interface
        .states()
        .get(k)
        .and_then(|(state, _)| interface.variable(model_description::BaseType::Real, state.0))
        .map_or_else(|| "?".into(), |v| v.name.clone())
}

/// The vector functions: derivatives, event indicators, states, nominals.
#[derive(Clone, Copy)]
enum Vector {
    Derivatives,
    EventIndicators,
    States,
    Nominals,
}

/// One of the vector getters: length check, then the model fills the slice.
///
/// # Safety
/// `c` as in [`crate::glue::with_instance`]; `out` NULL or valid for `n` elements.
unsafe fn get_vector<M: ModelExchange>(
    c: fmi2Component,
    which: Vector,
    out: *mut fmi2Real,
    n: usize,
) -> fmi2Status {
    let (function, what, expected) = match which {
        Vector::Derivatives => (
            Function::GetDerivatives,
            "nx",
            M::interface().continuous_state_count(),
        ),
        Vector::EventIndicators => (
            Function::GetEventIndicators,
            "ni",
            M::interface().event_indicator_count(),
        ),
        Vector::States => (
            Function::GetContinuousStates,
            "nx",
            M::interface().continuous_state_count(),
        ),
        Vector::Nominals => (
            Function::GetNominalsOfContinuousStates,
            "nx",
            M::interface().continuous_state_count(),
        ),
    };
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, function, |comp| {
            check_length(what, n, expected)?;
            let out = output_slice(out, n, what)?;
            let (model, values, _) = model_of(comp, function)?;
            match which {
                Vector::Derivatives => model.derivatives(values, out)?,
                Vector::EventIndicators => model.event_indicators(values, out)?,
                Vector::States => model.continuous_states(out),
                Vector::Nominals => model.nominals(out),
            }
            Ok(OK)
        })
    }
}

/// `fmi2GetDerivatives`.
///
/// # Safety
/// `c` as in [`crate::glue::with_instance`]; `dx` NULL or valid for `nx` elements.
pub unsafe fn get_derivatives<M: ModelExchange>(
    c: fmi2Component,
    dx: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_vector::<M>(c, Vector::Derivatives, dx, nx) }
}

/// `fmi2GetEventIndicators`.
///
/// # Safety
/// `c` as in [`crate::glue::with_instance`]; `z` NULL or valid for `ni` elements.
pub unsafe fn get_event_indicators<M: ModelExchange>(
    c: fmi2Component,
    z: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_vector::<M>(c, Vector::EventIndicators, z, ni) }
}

/// `fmi2GetContinuousStates`.
///
/// # Safety
/// `c` as in [`crate::glue::with_instance`]; `x` NULL or valid for `nx` elements.
pub unsafe fn get_continuous_states<M: ModelExchange>(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_vector::<M>(c, Vector::States, x, nx) }
}

/// `fmi2GetNominalsOfContinuousStates`.
///
/// # Safety
/// `c` as in [`crate::glue::with_instance`]; `x` NULL or valid for `nx` elements.
pub unsafe fn get_nominals_of_continuous_states<M: ModelExchange>(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { get_vector::<M>(c, Vector::Nominals, x, nx) }
}

/// `fmi2GetDirectionalDerivative`: refused unless the interface declares
/// `providesDirectionalDerivative`; value references are checked by the model.
///
/// # Safety
/// `c` as in [`crate::glue::with_instance`]; the arrays NULL or valid for their lengths.
pub unsafe fn get_directional_derivative<M: ModelExchange>(
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: usize,
    known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    let function = Function::GetDirectionalDerivative;
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, function, |comp| {
            if !M::interface().provides_directional_derivative() {
                return Err(Refusal::error(
                    "not supported by this FMU (providesDirectionalDerivative is false)",
                ));
            }
            let unknowns = input_slice(unknown, n_unknown, "vUnknown_ref")?;
            let knowns = input_slice(known, n_known, "vKnown_ref")?;
            let seed = input_slice(dv_known, n_known, "dvKnown")?;
            let out = output_slice(dv_unknown, n_unknown, "dvUnknown")?;
            let (model, values, _) = model_of(comp, function)?;
            model.directional_derivative(values, unknowns, knowns, seed, out)?;
            Ok(OK)
        })
    }
}
