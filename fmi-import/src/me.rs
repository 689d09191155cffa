//! The FMI 2.0 Model Exchange calls of an [`Instance`], each through the instance's one choke point
//! (watchdog, trace, status → `Result`). [`crate::me_step`] drives them.

use fmi_sys::fmi2::{fmi2Boolean, fmi2EventInfo};

use crate::call::{Fmi2Call, list};
use crate::{Error, Fmu, Instance, MODEL_EXCHANGE_FUNCTIONS, Result, has_function};

/// Which FMI 2.0 interface an instance uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Mode {
    #[default]
    CoSimulation,
    ModelExchange,
}

impl std::str::FromStr for Mode {
    type Err = String;
    fn from_str(text: &str) -> std::result::Result<Mode, String> {
        match text {
            "cs" | "co-simulation" => Ok(Mode::CoSimulation),
            "me" | "model-exchange" => Ok(Mode::ModelExchange),
            other => Err(format!("unknown mode `{other}` (expected cs or me)")),
        }
    }
}

impl std::fmt::Display for Mode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Mode::CoSimulation => "Co-Simulation",
            Mode::ModelExchange => "Model Exchange",
        })
    }
}

/// fmi2EventInfo as Rust values.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_of_continuous_states_changed: bool,
    pub values_of_continuous_states_changed: bool,
    pub next_event_time: Option<f64>,
}

/// Refuses an interface the FMU does not declare, or whose functions its library lacks, naming
/// what is missing.
pub(crate) fn check_interface(fmu: &Fmu, interface: Mode) -> Result<()> {
    let description = &fmu.inner.description;
    let refuse = |reason: String| Error::ModelDescription {
        path: fmu.inner.archive_path.clone(),
        reason,
    };
    match interface {
        Mode::CoSimulation if description.co_simulation.is_none() => Err(refuse(
            "the FMU does not support Co-Simulation (it has Model Exchange: run it with --mode me)"
                .into(),
        )),
        Mode::CoSimulation => Ok(()),
        Mode::ModelExchange => {
            let Some(model_exchange) = &description.model_exchange else {
                return Err(refuse(
                    "the FMU does not support Model Exchange (run it with --mode cs)".into(),
                ));
            };
            if model_exchange.model_identifier != fmu.model_identifier() {
                return Err(Error::Unsupported {
                    instance: fmu.model_identifier().to_string(),
                    what: format!(
                        "Model Exchange with its own library `{}` beside Co-Simulation's `{}`",
                        model_exchange.model_identifier,
                        fmu.model_identifier()
                    ),
                });
            }
            let missing: Vec<&str> = MODEL_EXCHANGE_FUNCTIONS
                .iter()
                .copied()
                .filter(|name| !has_function(&fmu.inner.binding, name))
                .collect();
            if missing.is_empty() {
                Ok(())
            } else {
                Err(Error::Library {
                    path: fmu.inner.archive_path.clone(),
                    reason: format!(
                        "{}.so declares Model Exchange but lacks {}",
                        fmu.model_identifier(),
                        missing.join(", ")
                    ),
                })
            }
        }
    }
}

impl Instance {
    pub fn enter_event_mode(&mut self) -> Result<()> {
        self.refuse_if_failed("fmi2EnterEventMode")?;
        self.call(
            Fmi2Call::EnterEventMode,
            // SAFETY: valid component of a Model Exchange instance (the function is exported:
            // checked at instantiation).
            |binding, component| unsafe { binding.fmi2EnterEventMode(component) },
            String::new,
        )
    }

    pub fn new_discrete_states(&mut self) -> Result<EventInfo> {
        self.refuse_if_failed("fmi2NewDiscreteStates")?;
        let mut info = fmi2EventInfo::default();
        let out = &mut info as *mut fmi2EventInfo;
        self.call(
            Fmi2Call::NewDiscreteStates,
            // SAFETY: valid component; `out` points to an fmi2EventInfo alive for the call.
            |binding, component| unsafe { binding.fmi2NewDiscreteStates(component, out) },
            String::new,
        )?;
        Ok(EventInfo {
            new_discrete_states_needed: info.newDiscreteStatesNeeded != 0,
            terminate_simulation: info.terminateSimulation != 0,
            nominals_of_continuous_states_changed: info.nominalsOfContinuousStatesChanged != 0,
            values_of_continuous_states_changed: info.valuesOfContinuousStatesChanged != 0,
            next_event_time: (info.nextEventTimeDefined != 0).then_some(info.nextEventTime),
        })
    }

    pub fn enter_continuous_time_mode(&mut self) -> Result<()> {
        self.refuse_if_failed("fmi2EnterContinuousTimeMode")?;
        self.call(
            Fmi2Call::EnterContinuousTimeMode,
            // SAFETY: valid component.
            |binding, component| unsafe { binding.fmi2EnterContinuousTimeMode(component) },
            String::new,
        )
    }

    /// fmi2CompletedIntegratorStep: `(enterEventMode, terminateSimulation)`.
    pub fn completed_integrator_step(&mut self, no_set_prior: bool) -> Result<(bool, bool)> {
        self.refuse_if_failed("fmi2CompletedIntegratorStep")?;
        let (mut enter, mut terminate): (fmi2Boolean, fmi2Boolean) = (0, 0);
        let (enter_out, terminate_out) = (&mut enter as *mut i32, &mut terminate as *mut i32);
        self.call(
            Fmi2Call::CompletedIntegratorStep,
            // SAFETY: valid component; both out pointers are alive for the call.
            |binding, component| unsafe {
                binding.fmi2CompletedIntegratorStep(
                    component,
                    i32::from(no_set_prior),
                    enter_out,
                    terminate_out,
                )
            },
            || format!("noSetFMUStatePriorToCurrentPoint={no_set_prior}"),
        )?;
        Ok((enter != 0, terminate != 0))
    }

    pub fn set_time(&mut self, time: f64) -> Result<()> {
        self.call(
            Fmi2Call::SetTime,
            // SAFETY: valid component, a plain value.
            |binding, component| unsafe { binding.fmi2SetTime(component, time) },
            || format!("time={time:?}"),
        )
    }

    pub fn set_continuous_states(&mut self, states: &[f64]) -> Result<()> {
        if states.is_empty() {
            return Ok(());
        }
        self.call(
            Fmi2Call::SetContinuousStates,
            // SAFETY: the buffer holds `states.len()` values and is only read.
            |binding, component| unsafe {
                binding.fmi2SetContinuousStates(component, states.as_ptr(), states.len())
            },
            || format!("x={}", list(states)),
        )
    }

    pub fn get_derivatives(&mut self, out: &mut [f64]) -> Result<()> {
        self.get_vector(Fmi2Call::GetDerivatives, out)
    }

    pub fn get_event_indicators(&mut self, out: &mut [f64]) -> Result<()> {
        self.get_vector(Fmi2Call::GetEventIndicators, out)
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Result<()> {
        self.get_vector(Fmi2Call::GetContinuousStates, out)
    }

    pub fn get_nominals_of_continuous_states(&mut self, out: &mut [f64]) -> Result<()> {
        self.get_vector(Fmi2Call::GetNominalsOfContinuousStates, out)
    }

    fn get_vector(&mut self, function: Fmi2Call, out: &mut [f64]) -> Result<()> {
        if out.is_empty() {
            return Ok(());
        }
        let (pointer, length) = (out.as_mut_ptr(), out.len());
        self.call(
            function,
            // SAFETY: the buffer holds `length` values; the function is one of the four getters of
            // a vector of reals, all exported (checked at instantiation).
            |binding, component| unsafe {
                match function {
                    Fmi2Call::GetDerivatives => {
                        binding.fmi2GetDerivatives(component, pointer, length)
                    }
                    Fmi2Call::GetEventIndicators => {
                        binding.fmi2GetEventIndicators(component, pointer, length)
                    }
                    Fmi2Call::GetContinuousStates => {
                        binding.fmi2GetContinuousStates(component, pointer, length)
                    }
                    _ => binding.fmi2GetNominalsOfContinuousStates(component, pointer, length),
                }
            },
            || format!("n={length}"),
        )
    }
}
