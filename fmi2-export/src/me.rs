//! The Model Exchange functions (FMI 2.0 chapter 3, FMI 3.0 chapter 3), written once for both
//! standards over a [`ModelExchange`] model: what the two standards' C signatures share is exported
//! from here under both names ([`crate::glue_me`], [`crate::fmi3::me`]); the functions whose
//! out-arguments differ (the discrete update, the completed step, directional derivatives) have
//! their bodies here and their C conversions there. Every function runs under the guard, panic
//! firewall and logging of [`crate::component`]; all `unsafe` is pointer handling.

use std::ffi::c_void;

use crate::component::{Component, with_instance};
use crate::ffi::{OK, Status, input_slice, output_slice};
use crate::instance::{Refresh, Refusal};
use crate::interface::{Context, EventUpdate, ModelExchange, Values};
use crate::readable;
use crate::state::{Function, State};

/// The Model Exchange instance's model, its values and context; refused for a Co-Simulation
/// instance (the same binary exports both interfaces). Before initialization ends the model is
/// built from the values set so far.
pub(crate) fn model_of<M: ModelExchange>(
    comp: &mut Component<M>,
    function: Function,
) -> Result<(&mut M, &mut Values, &Context), Refusal> {
    if !comp.inner.model_exchange() {
        return Err(Refusal::error(format!(
            "{} is a Model Exchange function; this instance was instantiated for Co-Simulation",
            function.name_in(comp.standard())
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

/// How a Model Exchange instance of `M` computes its outputs and event indicators: given to the instantiate
/// functions of an FMU that offers Model Exchange ([`crate::export_fmu!`] with `model_exchange`).
pub fn model_exchange<M: ModelExchange>() -> Option<Refresh<M>> {
    Some(Refresh {
        outputs: M::outputs,
        event_indicators: M::event_indicators,
    })
}

/// `fmi2EnterEventMode` / `fmi3EnterEventMode` (Model Exchange).
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn enter_event_mode<M: ModelExchange>(c: *mut c_void) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::EnterEventMode, |comp| {
            model_of(comp, Function::EnterEventMode)?;
            comp.inner.snapshot.state = State::EventMode;
            Ok(OK)
        })
    }
}

/// `fmi2EnterContinuousTimeMode` / `fmi3EnterContinuousTimeMode`.
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn enter_continuous_time_mode<M: ModelExchange>(c: *mut c_void) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::EnterContinuousTimeMode, |comp| {
            model_of(comp, Function::EnterContinuousTimeMode)?;
            comp.inner.snapshot.state = State::ContinuousTimeMode;
            Ok(OK)
        })
    }
}

/// fmi2NewDiscreteStates / fmi3UpdateDiscreteStates: the model's discrete update, handed to
/// `report` (the standard's out-arguments, checked for NULL before: `out_valid`).
///
/// # Safety
/// `c` as in [`with_instance`]; `report` writes only where `out_valid` said it may.
pub(crate) unsafe fn discrete_update<M: ModelExchange>(
    c: *mut c_void,
    out_valid: bool,
    report: impl FnOnce(&EventUpdate),
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::NewDiscreteStates, |comp| {
            if !out_valid {
                return Err(Refusal::error("an out-argument is NULL"));
            }
            let (model, values, context) = model_of(comp, Function::NewDiscreteStates)?;
            let update = model.update_discrete_states(values, context)?;
            comp.inner.stale = true;
            report(&update);
            comp.log_event(|| match update.next_event_time {
                Some(t) => format!("discrete update; next time event at {}", readable(t)),
                None => "discrete update; no time event scheduled".into(),
            });
            Ok(OK)
        })
    }
}

/// fmi2CompletedIntegratorStep / fmi3CompletedIntegratorStep: whether the model asks for a step
/// event, handed to `report` (the out-arguments, checked for NULL before: `out_valid`).
///
/// # Safety
/// `c` as in [`with_instance`]; `report` writes only where `out_valid` said it may.
pub(crate) unsafe fn completed_step<M: ModelExchange>(
    c: *mut c_void,
    out_valid: bool,
    report: impl FnOnce(bool),
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, Function::CompletedIntegratorStep, |comp| {
            if !out_valid {
                return Err(Refusal::error(
                    "enterEventMode or terminateSimulation is NULL",
                ));
            }
            let (model, values, _) = model_of(comp, Function::CompletedIntegratorStep)?;
            report(model.completed_integrator_step(values)?);
            Ok(OK)
        })
    }
}

/// `fmi2SetTime` / `fmi3SetTime`: a time that is not finite is refused.
///
/// # Safety
/// `c` as in [`with_instance`].
pub unsafe fn set_time<M: ModelExchange>(c: *mut c_void, time: f64) -> Status {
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

/// `fmi2SetContinuousStates` / `fmi3SetContinuousStates`: `nx` must be the number of states; non-finite values are refused
/// with nothing changed.
///
/// # Safety
/// `c` as in [`with_instance`]; `x` NULL or valid for `nx` elements.
pub unsafe fn set_continuous_states<M: ModelExchange>(
    c: *mut c_void,
    x: *const f64,
    nx: usize,
) -> Status {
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
/// `c` as in [`with_instance`]; `out` NULL or valid for `n` elements.
unsafe fn get_vector<M: ModelExchange>(
    c: *mut c_void,
    which: Vector,
    out: *mut f64,
    n: usize,
) -> Status {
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

/// `fmi2GetDerivatives` / `fmi3GetContinuousStateDerivatives`.
///
/// # Safety
/// `c` as in [`with_instance`]; `dx` NULL or valid for `nx` elements.
pub unsafe fn get_derivatives<M: ModelExchange>(c: *mut c_void, dx: *mut f64, nx: usize) -> Status {
    // SAFETY: forwarded contract.
    unsafe { get_vector::<M>(c, Vector::Derivatives, dx, nx) }
}

/// `fmi2GetEventIndicators` / `fmi3GetEventIndicators`.
///
/// # Safety
/// `c` as in [`with_instance`]; `z` NULL or valid for `ni` elements.
pub unsafe fn get_event_indicators<M: ModelExchange>(
    c: *mut c_void,
    z: *mut f64,
    ni: usize,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { get_vector::<M>(c, Vector::EventIndicators, z, ni) }
}

/// `fmi2GetContinuousStates` / `fmi3GetContinuousStates`.
///
/// # Safety
/// `c` as in [`with_instance`]; `x` NULL or valid for `nx` elements.
pub unsafe fn get_continuous_states<M: ModelExchange>(
    c: *mut c_void,
    x: *mut f64,
    nx: usize,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { get_vector::<M>(c, Vector::States, x, nx) }
}

/// `fmi2GetNominalsOfContinuousStates` / `fmi3GetNominalsOfContinuousStates`.
///
/// # Safety
/// `c` as in [`with_instance`]; `x` NULL or valid for `nx` elements.
pub unsafe fn get_nominals_of_continuous_states<M: ModelExchange>(
    c: *mut c_void,
    x: *mut f64,
    nx: usize,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { get_vector::<M>(c, Vector::Nominals, x, nx) }
}

/// The arguments of fmi2GetDirectionalDerivative / fmi3GetDirectionalDerivative (FMI 2.0 has no
/// separate seed and sensitivity lengths: they are the knowns' and unknowns').
pub struct DirectionalArguments {
    /// The unknowns' value references and their number.
    pub unknowns: (*const u32, usize),
    /// The knowns' value references and their number.
    pub knowns: (*const u32, usize),
    /// The seed and its length.
    pub seed: (*const f64, usize),
    /// The sensitivity (written) and its length.
    pub sensitivity: (*mut f64, usize),
}

/// The directional derivative: refused unless the interface declares
/// `providesDirectionalDerivative(s)`; the value references are turned into the FMI 2.0 ones of the
/// table by `translate` (the identity for FMI 2.0), then checked by the model.
///
/// # Safety
/// `c` as in [`with_instance`]; the arrays NULL or valid for their lengths.
pub(crate) unsafe fn directional_derivative<M: ModelExchange>(
    c: *mut c_void,
    args: DirectionalArguments,
    translate: fn(&[u32]) -> Result<Vec<u32>, Refusal>,
) -> Status {
    let function = Function::GetDirectionalDerivative;
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, function, |comp| {
            if !M::interface().provides_directional_derivative() {
                return Err(Refusal::error(
                    "not supported by this FMU (providesDirectionalDerivative is false)",
                ));
            }
            let (n_unknown, n_known) = (args.unknowns.1, args.knowns.1);
            check_length("the seed's length", args.seed.1, n_known)?;
            check_length("the sensitivity's length", args.sensitivity.1, n_unknown)?;
            let unknowns = translate(input_slice(args.unknowns.0, n_unknown, "unknowns")?)?;
            let knowns = translate(input_slice(args.knowns.0, n_known, "knowns")?)?;
            let seed = input_slice(args.seed.0, n_known, "seed")?;
            let out = output_slice(args.sensitivity.0, n_unknown, "sensitivity")?;
            let (model, values, _) = model_of(comp, function)?;
            model.directional_derivative(values, &unknowns, &knowns, seed, out)?;
            Ok(OK)
        })
    }
}
