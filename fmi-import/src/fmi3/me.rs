//! FMI 3.0 Model Exchange: an [`Instance3`] made by fmi3InstantiateModelExchange is driven like
//! a Co-Simulation one by the importer's integrator ([`crate::me_step`], shared with FMI 2.0
//! over [`MeCalls`]): fmi3UpdateDiscreteStates answers the event iteration with its flags,
//! fmi3GetContinuousStateDerivatives gives the derivatives, fmi3CompletedIntegratorStep the step
//! events, nominals re-read when they change.

use model_description::fmi3_import::schema::VariableDependency;

use super::instance::MISSING;
use super::{Fmu3, Fmu3Inner, Instance3, refuse};
use crate::call::Fmi2Call;
use crate::me_step::{Driver, MeCalls, MeSettings};
use crate::{Error, EventInfo, Mode, Result};

/// The Model Exchange functions an instance of that interface needs.
const MODEL_EXCHANGE: &[&str] = &[
    "fmi3InstantiateModelExchange",
    "fmi3EnterEventMode",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
];

/// Refuses an interface the FMU does not declare, or whose functions its library lacks.
pub(crate) fn check_interface(fmu: &Fmu3, mode: Mode) -> Result<()> {
    let inner = &fmu.inner;
    let declared = match mode {
        Mode::CoSimulation => inner.description.co_simulation.is_some(),
        Mode::ModelExchange => inner.description.model_exchange.is_some(),
    };
    if !declared {
        let hint = match mode {
            Mode::CoSimulation if inner.description.model_exchange.is_some() => {
                " (it has Model Exchange: run it with --mode me)"
            }
            Mode::ModelExchange if inner.description.co_simulation.is_some() => {
                " (it has Co-Simulation: run it with --mode cs)"
            }
            _ => "",
        };
        return Err(refuse(
            &inner.archive_path,
            format!("the FMU does not support {mode}{hint}"),
        ));
    }
    let needed: &[&str] = match mode {
        Mode::CoSimulation => &["fmi3InstantiateCoSimulation", "fmi3DoStep"],
        Mode::ModelExchange => MODEL_EXCHANGE,
    };
    let missing: Vec<&str> = (needed.iter().copied())
        .filter(|name| !super::instance::exports(&inner.binding, name))
        .collect();
    if !missing.is_empty() {
        return Err(Error::Library {
            path: inner.archive_path.clone(),
            reason: format!("{mode}: the library lacks {}", missing.join(", ")),
        });
    }
    Ok(())
}

/// The number of values of the variables a `ModelStructure` list names (arrays count their
/// elements).
fn count(inner: &Fmu3Inner, pick: impl Fn(&VariableDependency) -> Option<u32>) -> usize {
    (inner.description.model_structure.unknowns.iter())
        .filter_map(pick)
        .map(|reference| {
            (inner.elements.iter())
                .find(|e| e.value_reference == reference)
                .map_or(1, |e| e.count)
        })
        .sum()
}

/// The integrator of a Model Exchange instance: its states (ContinuousStateDerivative) and
/// event indicators (EventIndicator) counted from the ModelStructure. fmi3CompletedIntegratorStep
/// is called after every step (always allowed; needed when needsCompletedIntegratorStep).
pub(crate) fn driver(inner: &Fmu3Inner, settings: &MeSettings) -> Driver {
    let states = count(inner, |u| match u {
        VariableDependency::ContinuousStateDerivative(d) => Some(d.value_reference),
        _ => None,
    });
    let indicators = count(inner, |u| match u {
        VariableDependency::EventIndicator(d) => Some(d.value_reference),
        _ => None,
    });
    Driver::new(settings, states, indicators, true)
}

impl Instance3 {
    /// A call of a vector function `f(instance, values, n)`.
    fn vector(
        &mut self,
        function: &'static str,
        pick: fn(&fmi_sys::fmi3::Fmi3Binding) -> Option<VectorFn>,
        pointer: *mut f64,
        length: usize,
    ) -> Result<()> {
        if length == 0 {
            return Ok(());
        }
        // SAFETY: `pointer` holds `length` values (the caller's slice); a missing function
        // answers fmi3Error.
        self.call(Fmi2Call::Fmi3Me, function, |b, i| match pick(b) {
            Some(f) => unsafe { f(i, pointer, length) },
            None => MISSING,
        })
    }
}

type VectorFn =
    unsafe extern "C" fn(fmi_sys::fmi3::fmi3Instance, *mut f64, usize) -> fmi_sys::fmi3::fmi3Status;

impl MeCalls for Instance3 {
    fn name(&self) -> &str {
        Instance3::name(self)
    }

    fn enter_event_mode(&mut self) -> Result<()> {
        // SAFETY: valid instance; a missing function answers fmi3Error.
        self.call(Fmi2Call::Fmi3Me, "fmi3EnterEventMode", |b, i| {
            match &b.fmi3EnterEventMode {
                Ok(f) => unsafe { f(i) },
                Err(_) => MISSING,
            }
        })
    }

    fn new_discrete_states(&mut self) -> Result<EventInfo> {
        let mut flags = [false; 5];
        let mut next = 0.0f64;
        let (p, next_out) = (flags.as_mut_ptr(), &mut next as *mut f64);
        // SAFETY: the six out-pointers point to locals that outlive the call.
        self.call(
            Fmi2Call::Fmi3Me,
            "fmi3UpdateDiscreteStates",
            |b, i| match &b.fmi3UpdateDiscreteStates {
                Ok(f) => unsafe { f(i, p, p.add(1), p.add(2), p.add(3), p.add(4), next_out) },
                Err(_) => MISSING,
            },
        )?;
        Ok(EventInfo {
            new_discrete_states_needed: flags[0],
            terminate_simulation: flags[1],
            nominals_of_continuous_states_changed: flags[2],
            values_of_continuous_states_changed: flags[3],
            next_event_time: flags[4].then_some(next),
        })
    }

    fn enter_continuous_time_mode(&mut self) -> Result<()> {
        // SAFETY: valid instance.
        self.call(
            Fmi2Call::Fmi3Me,
            "fmi3EnterContinuousTimeMode",
            |b, i| match &b.fmi3EnterContinuousTimeMode {
                Ok(f) => unsafe { f(i) },
                Err(_) => MISSING,
            },
        )
    }

    fn completed_integrator_step(&mut self, no_set_prior: bool) -> Result<(bool, bool)> {
        let (mut enter, mut terminate) = (false, false);
        let (enter_out, terminate_out) = (&mut enter as *mut bool, &mut terminate as *mut bool);
        // SAFETY: both out-pointers point to locals that outlive the call.
        self.call(
            Fmi2Call::Fmi3Me,
            "fmi3CompletedIntegratorStep",
            |b, i| match &b.fmi3CompletedIntegratorStep {
                Ok(f) => unsafe { f(i, no_set_prior, enter_out, terminate_out) },
                Err(_) => MISSING,
            },
        )?;
        Ok((enter, terminate))
    }

    fn set_time(&mut self, time: f64) -> Result<()> {
        // SAFETY: valid instance, a plain value.
        self.call(Fmi2Call::Fmi3Me, "fmi3SetTime", |b, i| {
            match &b.fmi3SetTime {
                Ok(f) => unsafe { f(i, time) },
                Err(_) => MISSING,
            }
        })
    }

    fn set_continuous_states(&mut self, states: &[f64]) -> Result<()> {
        if states.is_empty() {
            return Ok(());
        }
        // SAFETY: the buffer holds `states.len()` values and is only read.
        self.call(Fmi2Call::Fmi3Me, "fmi3SetContinuousStates", |b, i| match &b
            .fmi3SetContinuousStates
        {
            Ok(f) => unsafe { f(i, states.as_ptr(), states.len()) },
            Err(_) => MISSING,
        })
    }

    fn get_derivatives(&mut self, out: &mut [f64]) -> Result<()> {
        let (pointer, length) = (out.as_mut_ptr(), out.len());
        self.vector(
            "fmi3GetContinuousStateDerivatives",
            |b| b.fmi3GetContinuousStateDerivatives.as_ref().ok().copied(),
            pointer,
            length,
        )
    }

    fn get_event_indicators(&mut self, out: &mut [f64]) -> Result<()> {
        let (pointer, length) = (out.as_mut_ptr(), out.len());
        self.vector(
            "fmi3GetEventIndicators",
            |b| b.fmi3GetEventIndicators.as_ref().ok().copied(),
            pointer,
            length,
        )
    }

    fn get_continuous_states(&mut self, out: &mut [f64]) -> Result<()> {
        let (pointer, length) = (out.as_mut_ptr(), out.len());
        self.vector(
            "fmi3GetContinuousStates",
            |b| b.fmi3GetContinuousStates.as_ref().ok().copied(),
            pointer,
            length,
        )
    }

    fn get_nominals_of_continuous_states(&mut self, out: &mut [f64]) -> Result<()> {
        let (pointer, length) = (out.as_mut_ptr(), out.len());
        self.vector(
            "fmi3GetNominalsOfContinuousStates",
            |b| b.fmi3GetNominalsOfContinuousStates.as_ref().ok().copied(),
            pointer,
            length,
        )
    }
}
