//! A Model Exchange instance driven like a Co-Simulation one: [`Instance::do_step`] integrates the
//! FMU to the end of the communication step with the `ode` crate's solvers, handling on the way
//! (FMI 2.0 section 3.1, figure 6 of the standard's state machine):
//! - time events (`nextEventTime` of fmi2NewDiscreteStates): the solver stops exactly there;
//! - state events: a sign change of an event indicator over an accepted step is located by
//!   bisection on the solver's dense output, to [`MeSettings::event_tolerance`] in time; the event
//!   is handled at the end of the bracket, where the indicator has changed sign;
//! - step events (`enterEventMode` of fmi2CompletedIntegratorStep);
//! - at each event: fmi2EnterEventMode, fmi2NewDiscreteStates until no new iteration is needed,
//!   fmi2EnterContinuousTimeMode, states re-read (valuesOfContinuousStatesChanged), nominals and
//!   tolerances re-read (nominalsOfContinuousStatesChanged), the solver restarted;
//! - terminateSimulation ends the run normally ([`Error::Terminated`] at the event's time).
//!
//! Inputs set between steps take effect at the next step: the solver restarts at each communication
//! point (its derivative there is evaluated afresh).

use ode::{Method, Settings, Solver, StepError, System};

use crate::{Error, EventInfo, Instance, Result};

/// The Model Exchange calls the driver makes, the same in FMI 2.0 ([`Instance`]) and FMI 3.0
/// ([`crate::Instance3`]; fmi3UpdateDiscreteStates answers as an [`EventInfo`],
/// fmi3GetContinuousStateDerivatives is `get_derivatives`).
pub(crate) trait MeCalls {
    fn name(&self) -> &str;
    fn enter_event_mode(&mut self) -> Result<()>;
    /// fmi2NewDiscreteStates, fmi3UpdateDiscreteStates.
    fn new_discrete_states(&mut self) -> Result<EventInfo>;
    fn enter_continuous_time_mode(&mut self) -> Result<()>;
    /// `(enterEventMode, terminateSimulation)`.
    fn completed_integrator_step(&mut self, no_set_prior: bool) -> Result<(bool, bool)>;
    fn set_time(&mut self, time: f64) -> Result<()>;
    fn set_continuous_states(&mut self, states: &[f64]) -> Result<()>;
    fn get_derivatives(&mut self, out: &mut [f64]) -> Result<()>;
    fn get_event_indicators(&mut self, out: &mut [f64]) -> Result<()>;
    fn get_continuous_states(&mut self, out: &mut [f64]) -> Result<()>;
    fn get_nominals_of_continuous_states(&mut self, out: &mut [f64]) -> Result<()>;
}

impl MeCalls for Instance {
    fn name(&self) -> &str {
        Instance::name(self)
    }
    fn enter_event_mode(&mut self) -> Result<()> {
        Instance::enter_event_mode(self)
    }
    fn new_discrete_states(&mut self) -> Result<EventInfo> {
        Instance::new_discrete_states(self)
    }
    fn enter_continuous_time_mode(&mut self) -> Result<()> {
        Instance::enter_continuous_time_mode(self)
    }
    fn completed_integrator_step(&mut self, no_set_prior: bool) -> Result<(bool, bool)> {
        Instance::completed_integrator_step(self, no_set_prior)
    }
    fn set_time(&mut self, time: f64) -> Result<()> {
        Instance::set_time(self, time)
    }
    fn set_continuous_states(&mut self, states: &[f64]) -> Result<()> {
        Instance::set_continuous_states(self, states)
    }
    fn get_derivatives(&mut self, out: &mut [f64]) -> Result<()> {
        Instance::get_derivatives(self, out)
    }
    fn get_event_indicators(&mut self, out: &mut [f64]) -> Result<()> {
        Instance::get_event_indicators(self, out)
    }
    fn get_continuous_states(&mut self, out: &mut [f64]) -> Result<()> {
        Instance::get_continuous_states(self, out)
    }
    fn get_nominals_of_continuous_states(&mut self, out: &mut [f64]) -> Result<()> {
        Instance::get_nominals_of_continuous_states(self, out)
    }
}

/// How a Model Exchange instance is integrated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeSettings {
    pub method: Method,
    /// Relative tolerance; the absolute tolerance of each state is this times its nominal value.
    pub tolerance: f64,
    /// Width of the time bracket a state event is located to.
    pub event_tolerance: f64,
    /// The solver's largest step (0: none).
    pub max_step: f64,
}

impl Default for MeSettings {
    fn default() -> MeSettings {
        MeSettings {
            method: Method::DormandPrince,
            tolerance: 1e-6,
            event_tolerance: 1e-10,
            max_step: 0.0,
        }
    }
}

impl MeSettings {
    pub fn validate(&self) -> Result<()> {
        if !(self.tolerance > 0.0 && self.tolerance < 1.0) {
            return Err(Error::Usage(format!(
                "--tolerance must be in (0, 1), got {}",
                self.tolerance
            )));
        }
        if !(self.event_tolerance > 0.0 && self.event_tolerance.is_finite()) {
            return Err(Error::Usage(format!(
                "the event tolerance must be positive, got {}",
                self.event_tolerance
            )));
        }
        Ok(())
    }
}

/// Most event iterations (fmi2NewDiscreteStates calls) at one event instant.
const MAX_EVENT_ITERATIONS: usize = 1000;

/// The integration state of a Model Exchange instance.
#[derive(Debug)]
pub(crate) struct Driver {
    settings: MeSettings,
    solver: Solver,
    time: f64,
    states: Vec<f64>,
    nominals: Vec<f64>,
    indicators: Vec<f64>,
    indicators_new: Vec<f64>,
    interpolated: Vec<f64>,
    next_event: Option<f64>,
    call_completed_step: bool,
    /// The last step size, kept across restarts.
    last_h: Option<f64>,
    pub(crate) events: u64,
}

struct Rhs<'a, I: MeCalls>(&'a mut I);

impl<I: MeCalls> System for Rhs<'_, I> {
    type Error = Error;
    fn derivatives(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<()> {
        self.0.set_time(t)?;
        self.0.set_continuous_states(y)?;
        self.0.get_derivatives(dy)
    }
}

fn from_step(error: StepError<Error>, instance: &impl MeCalls) -> Error {
    match error {
        StepError::System(e) => e,
        other => Error::Fmi {
            instance: instance.name().to_string(),
            function: "the Model Exchange solver",
            status: crate::Status::Error,
            message: Some(other.to_string()),
        },
    }
}

impl Driver {
    pub(crate) fn new(
        settings: &MeSettings,
        states: usize,
        indicators: usize,
        call_completed_step: bool,
    ) -> Driver {
        let solver = Solver::new(
            Settings {
                method: settings.method,
                relative_tolerance: settings.tolerance,
                absolute_tolerance: settings.tolerance,
                max_step: settings.max_step,
                ..Settings::default()
            },
            states,
        );
        Driver {
            settings: *settings,
            solver,
            time: 0.0,
            states: vec![0.0; states],
            nominals: vec![1.0; states],
            indicators: vec![0.0; indicators],
            indicators_new: vec![0.0; indicators],
            interpolated: vec![0.0; states],
            next_event: None,
            call_completed_step,
            last_h: None,
            events: 0,
        }
    }

    pub(crate) fn stats(&self) -> ode::Stats {
        self.solver.stats()
    }

    /// After fmi2ExitInitializationMode (the instance is in event mode): the event iteration, then
    /// continuous-time mode.
    pub(crate) fn start(&mut self, instance: &mut impl MeCalls, time: f64) -> Result<()> {
        self.time = time;
        self.iterate_events(instance, true)
    }

    /// The event iteration at `self.time` (the instance in event mode), then continuous-time mode,
    /// states, nominals and indicators re-read.
    fn iterate_events(&mut self, instance: &mut impl MeCalls, first: bool) -> Result<()> {
        let mut info = EventInfo::default();
        let mut nominals_changed = first;
        for _ in 0..MAX_EVENT_ITERATIONS {
            info = instance.new_discrete_states()?;
            nominals_changed |= info.nominals_of_continuous_states_changed;
            if info.terminate_simulation {
                return Err(self.terminated(instance));
            }
            if !info.new_discrete_states_needed {
                break;
            }
        }
        if info.new_discrete_states_needed {
            return Err(Error::Fmi {
                instance: instance.name().to_string(),
                function: "the event iteration",
                status: crate::Status::Error,
                message: Some(format!(
                    "the event iteration at t = {} did not end after {MAX_EVENT_ITERATIONS} iterations",
                    self.time
                )),
            });
        }
        self.next_event = info.next_event_time;
        instance.enter_continuous_time_mode()?;
        // valuesOfContinuousStatesChanged or not, the states are re-read: the cost is one call.
        instance.get_continuous_states(&mut self.states)?;
        if nominals_changed {
            instance.get_nominals_of_continuous_states(&mut self.nominals)?;
            let absolute: Vec<f64> = self
                .nominals
                .iter()
                .map(|n| self.settings.tolerance * n.abs().max(f64::MIN_POSITIVE))
                .collect();
            self.solver.set_absolute_tolerances(&absolute);
        }
        instance.get_event_indicators(&mut self.indicators)?;
        self.events += 1;
        Ok(())
    }

    /// terminateSimulation (of fmi2NewDiscreteStates or fmi2CompletedIntegratorStep): the FMU
    /// ended the run at the current time; its values there are valid (FMI 2.0 section 3.2.2).
    fn terminated(&self, instance: &mut impl MeCalls) -> Error {
        // Outputs are read at the time the run ended.
        let _ = instance.set_time(self.time);
        Error::Terminated {
            instance: instance.name().to_string(),
            time: self.time,
        }
    }

    /// Integrates from the current time to `until`.
    pub(crate) fn advance(&mut self, instance: &mut impl MeCalls, until: f64) -> Result<()> {
        let mut restart = true;
        // A communication point a rounding error past the last event is that point.
        let close = 8.0 * f64::EPSILON * until.abs().max(1.0);
        while until - self.time > close {
            let limit = match self.next_event {
                Some(t) if t > self.time && t < until => t,
                _ => until,
            };
            let t_new = if self.states.is_empty() {
                limit
            } else {
                if restart {
                    self.solver
                        .restart(&mut Rhs(instance), self.time, &self.states, self.last_h)
                        .map_err(|e| from_step(e, instance))?;
                    restart = false;
                }
                let t_new = self
                    .solver
                    .step(&mut Rhs(instance), limit)
                    .map_err(|e| from_step(e, instance))?;
                self.last_h = Some(self.solver.next_step());
                t_new
            };
            self.states_at(instance, t_new)?;
            if let Some(t_event) = self.state_event(instance, t_new)? {
                self.handle_event(instance, t_event)?;
                restart = true;
                continue;
            }
            self.time = t_new;
            self.states.copy_from_slice(&self.interpolated);
            std::mem::swap(&mut self.indicators, &mut self.indicators_new);
            let step_event = if self.call_completed_step {
                let (enter, terminate) = instance.completed_integrator_step(true)?;
                if terminate {
                    return Err(self.terminated(instance));
                }
                enter
            } else {
                false
            };
            let time_event = self.next_event.is_some_and(|t| t <= self.time);
            if step_event || time_event {
                log::debug!(
                    target: "pamsim::events",
                    "[{}] {} event at t = {:?}",
                    instance.name(),
                    if time_event { "time" } else { "step" },
                    self.time
                );
                instance.enter_event_mode()?;
                self.iterate_events(instance, false)?;
                restart = true;
            }
        }
        if self.time != until {
            self.time = until;
            instance.set_time(until)?;
        }
        Ok(())
    }

    /// Sets the FMU to the dense output at `t` (the states into `self.interpolated`) and reads its
    /// indicators into `self.indicators_new`.
    fn states_at(&mut self, instance: &mut impl MeCalls, t: f64) -> Result<()> {
        if !self.states.is_empty() {
            self.solver.interpolate(t, &mut self.interpolated);
            if t == self.solver.t() {
                self.interpolated.copy_from_slice(self.solver.y());
            }
        }
        instance.set_time(t)?;
        instance.set_continuous_states(&self.interpolated)?;
        instance.get_event_indicators(&mut self.indicators_new)
    }

    fn crossed(&self) -> bool {
        self.indicators
            .iter()
            .zip(&self.indicators_new)
            .any(|(a, b)| (*a > 0.0) != (*b > 0.0))
    }

    /// The time just after the first indicator sign change in `(self.time, t_new]`, located by
    /// bisection on the dense output; `None` without a change. The FMU is left at that time with
    /// the interpolated states.
    fn state_event(&mut self, instance: &mut impl MeCalls, t_new: f64) -> Result<Option<f64>> {
        if !self.crossed() {
            return Ok(None);
        }
        let (mut left, mut right) = (self.time, t_new);
        while right - left > self.settings.event_tolerance {
            let middle = 0.5 * (left + right);
            if middle <= left || middle >= right {
                break;
            }
            self.states_at(instance, middle)?;
            if self.crossed() {
                right = middle;
            } else {
                left = middle;
            }
        }
        self.states_at(instance, right)?;
        Ok(Some(right))
    }

    /// A state event at `t` (the FMU is there): completed step, event mode, event iteration.
    fn handle_event(&mut self, instance: &mut impl MeCalls, t: f64) -> Result<()> {
        self.time = t;
        log::debug!(target: "pamsim::events", "[{}] state event at t = {t:?}", instance.name());
        if self.call_completed_step {
            let (_, terminate) = instance.completed_integrator_step(true)?;
            if terminate {
                return Err(self.terminated(instance));
            }
        }
        instance.enter_event_mode()?;
        self.iterate_events(instance, false)
    }
}
