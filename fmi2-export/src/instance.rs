//! One FMU instance: its state, values, model and time keeping. Safe Rust; the glue owns the C side.

use std::collections::HashSet;
use std::ffi::CString;

use model_description::{BaseType, Causality, Initial, ScalarVariable, Variability, VariableType};
use serde::{Deserialize, Serialize};

use crate::CoSimModel;
use crate::interface::{Context, ModelError, ModelStatus, Values};
use crate::readable;
use crate::state::State;

/// The part of an instance that an FMU state saves and restores.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub(crate) struct Snapshot<M> {
    pub state: State,
    pub values: Values,
    pub model: Option<M>,
    pub clock: Clock,
    /// Values were set since the model was last built (initialization mode).
    pub dirty: bool,
}

/// Time keeping: time = base + n * h for the current run of equal steps, never accumulated.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Clock {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub base_time: f64,
    pub step: f64,
    pub steps: u64,
}

impl Clock {
    pub fn new(start_time: f64, stop_time: Option<f64>) -> Clock {
        Clock {
            start_time,
            stop_time,
            base_time: start_time,
            step: 0.0,
            steps: 0,
        }
    }
    pub fn time(&self) -> f64 {
        self.base_time + self.steps as f64 * self.step
    }
    /// The time after a step of `h`, and the clock that has taken it.
    pub fn after(&self, h: f64) -> Clock {
        let mut next = *self;
        if h != self.step {
            next.base_time = self.time();
            next.step = h;
            next.steps = 0;
        }
        next.steps += 1;
        next
    }
    /// Tolerance for comparing communication points with the instance's time.
    pub fn tolerance(&self, t: f64) -> f64 {
        1e-9 * t.abs().max(1.0)
    }
}

/// What a Model Exchange instance calls of its model besides the Co-Simulation interface, as
/// plain functions (the instance is generic over [`CoSimModel`] only): how its outputs are brought
/// up to date ([`crate::ModelExchange::outputs`]) and its event indicators computed (for FMI 3.0,
/// where they are variables too). None for a Co-Simulation instance.
pub struct Refresh<M> {
    /// The model's outputs at the current time, state and inputs.
    pub outputs: fn(&mut M, &mut Values) -> Result<(), ModelError>,
    /// The model's event indicators.
    pub event_indicators: fn(&mut M, &Values, &mut [f64]) -> Result<(), ModelError>,
}

impl<M> Clone for Refresh<M> {
    fn clone(&self) -> Refresh<M> {
        *self
    }
}
impl<M> Copy for Refresh<M> {}

/// An instance of model `M`.
pub(crate) struct Instance<M> {
    pub context: Context,
    pub snapshot: Snapshot<M>,
    pub enabled_categories: HashSet<String>,
    /// Strings returned by fmi2GetString, valid until the next call.
    pub string_buffer: Vec<CString>,
    /// Model Exchange: how the outputs are computed; None for Co-Simulation.
    pub refresh: Option<Refresh<M>>,
    /// Model Exchange: time, states or inputs changed since the outputs were last computed.
    pub stale: bool,
}

/// A refusal: the function's status and the message to log.
#[derive(Debug)]
pub(crate) struct Refusal {
    pub message: String,
    pub status: ModelStatus,
}

impl Refusal {
    pub fn error(message: impl Into<String>) -> Refusal {
        Refusal {
            message: message.into(),
            status: ModelStatus::Error,
        }
    }
    pub fn fatal(message: impl Into<String>) -> Refusal {
        Refusal {
            message: message.into(),
            status: ModelStatus::Fatal,
        }
    }
}

impl From<ModelError> for Refusal {
    /// Keeps the model's status (Discard, Error, Fatal) and logs the message with its causes.
    fn from(e: ModelError) -> Refusal {
        Refusal {
            message: e.full_message(),
            status: e.status(),
        }
    }
}

impl<M: CoSimModel> Instance<M> {
    pub fn new(context: Context, logging_on: bool) -> Instance<M> {
        let values = M::interface().start_values().clone();
        let enabled_categories = if logging_on {
            M::interface()
                .log_categories()
                .iter()
                .map(|c| c.name.clone())
                .collect()
        } else {
            HashSet::new()
        };
        Instance {
            context,
            snapshot: Snapshot {
                state: State::Instantiated,
                values,
                model: None,
                clock: Clock::new(0.0, None),
                dirty: true,
            },
            enabled_categories,
            string_buffer: Vec::new(),
            refresh: None,
            stale: false,
        }
    }

    /// Whether this is a Model Exchange instance.
    pub fn model_exchange(&self) -> bool {
        self.refresh.is_some()
    }

    /// Model Exchange: the outputs are computed again before they are read.
    pub fn refresh_outputs(&mut self) -> Result<(), Refusal> {
        if let (Some(refresh), Some(model)) = (self.refresh, self.snapshot.model.as_mut()) {
            (refresh.outputs)(model, &mut self.snapshot.values)?;
        }
        self.stale = false;
        Ok(())
    }

    /// Model Exchange: the event indicators at the time, state and inputs last set.
    pub fn event_indicators(&mut self) -> Result<Vec<f64>, Refusal> {
        let n = M::interface().event_indicator_count();
        let mut z = vec![0.0; n];
        let (refresh, model) = match (self.refresh, self.snapshot.model.as_mut()) {
            (Some(refresh), Some(model)) => (refresh, model),
            _ => {
                return Err(Refusal::error(
                    "event indicators are computed after initialization of a Model Exchange instance",
                ));
            }
        };
        (refresh.event_indicators)(model, &self.snapshot.values, &mut z)?;
        Ok(z)
    }

    pub fn state(&self) -> State {
        self.snapshot.state
    }

    /// Whether a message of this category is to be sent to the logger.
    pub fn logs(&self, category: &str) -> bool {
        self.enabled_categories.contains(category) || self.enabled_categories.contains("logAll")
    }

    pub fn reset(&mut self) {
        self.snapshot = Snapshot {
            state: State::Instantiated,
            values: M::interface().start_values().clone(),
            model: None,
            clock: Clock::new(0.0, None),
            dirty: true,
        };
    }

    pub fn setup_experiment(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Refusal> {
        if !start_time.is_finite() {
            return Err(Refusal::error(format!(
                "startTime {} is not finite",
                readable(start_time)
            )));
        }
        if let Some(stop) = stop_time
            && (!stop.is_finite() || stop < start_time)
        {
            return Err(Refusal::error(format!(
                "stopTime {} is not finite or before startTime {}",
                readable(stop),
                readable(start_time)
            )));
        }
        self.snapshot.clock = Clock::new(start_time, stop_time);
        self.context.start_time = start_time;
        // A model built before (fmi2GetNominalsOfContinuousStates may build it) is rebuilt.
        self.snapshot.dirty = true;
        Ok(())
    }

    /// Builds the model from the values if they changed since it was last built.
    pub fn ensure_model(&mut self) -> Result<(), Refusal> {
        if self.snapshot.dirty || self.snapshot.model.is_none() {
            let mut values = self.snapshot.values.clone();
            let model = M::initialize(&mut values, &self.context)?;
            self.snapshot.values = values;
            self.snapshot.model = Some(model);
            self.snapshot.dirty = false;
        }
        Ok(())
    }

    pub fn exit_initialization(&mut self) -> Result<(), Refusal> {
        self.ensure_model()?;
        self.snapshot.state = if self.model_exchange() {
            State::EventMode
        } else {
            State::StepComplete
        };
        Ok(())
    }

    pub fn do_step(&mut self, current: f64, h: f64) -> Result<(), Refusal> {
        if !h.is_finite() || h <= 0.0 {
            return Err(Refusal::error(format!(
                "communicationStepSize {} must be finite and > 0",
                readable(h)
            )));
        }
        let max_step = M::max_communication_step();
        if h > max_step {
            return Err(Refusal::error(format!(
                "communicationStepSize {} s is longer than this FMU's maximum communication step of {} s per doStep call; take several shorter steps",
                readable(h),
                readable(max_step)
            )));
        }
        if !current.is_finite() {
            return Err(Refusal::error(format!(
                "currentCommunicationPoint {} is not finite",
                readable(current)
            )));
        }
        let clock = self.snapshot.clock;
        let now = clock.time();
        if (current - now).abs() > clock.tolerance(now) {
            return Err(Refusal::error(format!(
                "currentCommunicationPoint {} is not the instance's time {} (tolerance {})",
                readable(current),
                readable(now),
                readable(clock.tolerance(now))
            )));
        }
        let next = clock.after(h);
        if let Some(stop) = clock.stop_time
            && next.time() > stop + clock.tolerance(stop)
        {
            return Err(Refusal::error(format!(
                "a step of {} from {} ends at {} past the stopTime {} of the experiment (fmi2SetupExperiment, fmi3EnterInitializationMode)",
                readable(h),
                readable(now),
                readable(next.time()),
                readable(stop)
            )));
        }
        let model = self
            .snapshot
            .model
            .as_mut()
            .ok_or_else(|| Refusal::error("the model is not initialized"))?;
        // A failed step leaves the instance in the Error state, where the standard allows only inspection,
        // reset and restoring an FMU state: no copy is needed to undo it.
        model.do_step(&mut self.snapshot.values, now, h, &self.context)?;
        self.snapshot.clock = next;
        Ok(())
    }

    /// Checks that `variable` may be set now, by the standard's rules (section 2.2.7).
    fn settable(&self, variable: &ScalarVariable) -> Result<(), Refusal> {
        let initial = || {
            variable.initial.or_else(|| {
                model_description::default_initial(variable.causality, variable.variability)
            })
        };
        let allowed = match self.snapshot.state {
            State::Instantiated => {
                variable.variability != Variability::Constant
                    && (matches!(initial(), Some(Initial::Exact | Initial::Approx))
                        || variable.causality == Causality::Input)
            }
            State::InitializationMode => {
                variable.variability != Variability::Constant
                    && (initial() == Some(Initial::Exact) || variable.causality == Causality::Input)
            }
            State::StepComplete | State::EventMode => {
                variable.causality == Causality::Input
                    || (variable.causality == Causality::Parameter
                        && variable.variability == Variability::Tunable)
            }
            // Model Exchange between events: the continuous inputs only (FMI 2.0 section 3.2.3).
            State::ContinuousTimeMode => {
                variable.causality == Causality::Input
                    && variable.variability == Variability::Continuous
            }
            _ => false,
        };
        if allowed {
            Ok(())
        } else {
            Err(Refusal::error(format!(
                "variable {} ({:?}, {:?}) may not be set in state {:?}",
                variable.name, variable.causality, variable.variability, self.snapshot.state
            )))
        }
    }

    pub(crate) fn lookup(
        &self,
        base: BaseType,
        vr: u32,
    ) -> Result<&'static ScalarVariable, Refusal> {
        M::interface()
            .variable(base, vr)
            .ok_or_else(|| unknown(base, vr))
    }

    /// Reading in initialization mode computes what is calculated from the current parameters.
    /// A Model Exchange instance computes its outputs at the time and state last set.
    pub(crate) fn prepare_read(&mut self) -> Result<(), Refusal> {
        if self.snapshot.state == State::InitializationMode {
            self.ensure_model()?;
        } else if self.stale {
            self.refresh_outputs()?;
        }
        Ok(())
    }

    /// Hands each value to `write` with its index in `vrs` (no allocation on the stepping path); stops at
    /// the first unknown value reference.
    pub fn get_reals(
        &mut self,
        vrs: &[u32],
        mut write: impl FnMut(usize, f64),
    ) -> Result<(), Refusal> {
        self.prepare_read()?;
        // Value references of a base type are dense (0..count): a bound check is the lookup.
        let count = M::interface().count(BaseType::Real);
        let values = &self.snapshot.values.reals;
        for (index, &vr) in vrs.iter().enumerate() {
            if vr as usize >= count {
                return Err(unknown(BaseType::Real, vr));
            }
            write(index, values[vr as usize]);
        }
        Ok(())
    }

    /// Hands each value to `write` with its index in `vrs` (no allocation on the stepping path); stops at
    /// the first unknown value reference.
    pub fn get_integers(
        &mut self,
        vrs: &[u32],
        mut write: impl FnMut(usize, i32),
    ) -> Result<(), Refusal> {
        self.prepare_read()?;
        // Value references of a base type are dense (0..count): a bound check is the lookup.
        let count = M::interface().count(BaseType::Integer);
        let values = &self.snapshot.values.integers;
        for (index, &vr) in vrs.iter().enumerate() {
            if vr as usize >= count {
                return Err(unknown(BaseType::Integer, vr));
            }
            write(index, values[vr as usize]);
        }
        Ok(())
    }

    /// Hands each value to `write` with its index in `vrs` (no allocation on the stepping path); stops at
    /// the first unknown value reference.
    pub fn get_booleans(
        &mut self,
        vrs: &[u32],
        mut write: impl FnMut(usize, bool),
    ) -> Result<(), Refusal> {
        self.prepare_read()?;
        // Value references of a base type are dense (0..count): a bound check is the lookup.
        let count = M::interface().count(BaseType::Boolean);
        let values = &self.snapshot.values.booleans;
        for (index, &vr) in vrs.iter().enumerate() {
            if vr as usize >= count {
                return Err(unknown(BaseType::Boolean, vr));
            }
            write(index, values[vr as usize]);
        }
        Ok(())
    }

    pub fn get_strings(&mut self, vrs: &[u32]) -> Result<Vec<String>, Refusal> {
        self.prepare_read()?;
        vrs.iter()
            .map(|&vr| {
                self.lookup(BaseType::String, vr)
                    .map(|_| self.snapshot.values.strings[vr as usize].clone())
            })
            .collect()
    }

    /// Sets values atomically: every value is checked first; on any refusal nothing changes. `check`
    /// returns the value to store (a Real within round-off of a bound is stored as the bound).
    pub fn set_values<T: Clone + Default>(
        &mut self,
        base: BaseType,
        vrs: &[u32],
        new: &[T],
        check: impl Fn(&ScalarVariable, &T) -> Result<T, String>,
        store: impl Fn(&mut Values, u32, T),
    ) -> Result<(), Refusal> {
        // Every value is checked before any is stored: a refused call changes nothing. The
        // accepted values of a short call (the stepping path: a component's inputs) stay on the
        // stack.
        const INLINE: usize = 16;
        let mut inline: [T; INLINE] = std::array::from_fn(|_| T::default());
        let mut spilled = Vec::new();
        let mut tunable = false;
        let count = vrs.len().min(new.len());
        for (k, (vr, value)) in vrs.iter().zip(new).enumerate() {
            let variable = self.lookup(base, *vr)?;
            self.settable(variable)?;
            let value = check(variable, value).map_err(Refusal::error)?;
            if k < INLINE {
                inline[k] = value;
            } else {
                spilled.push(value);
            }
            tunable |= variable.causality == Causality::Parameter;
        }
        let accepted = vrs[..count].iter().zip(inline.into_iter().chain(spilled));
        if matches!(self.snapshot.state, State::StepComplete | State::EventMode) && tunable {
            // The model may refuse the new tunables: change a copy, keep it only if accepted.
            let mut values = self.snapshot.values.clone();
            for (vr, value) in accepted {
                store(&mut values, *vr, value);
            }
            let model = self
                .snapshot
                .model
                .as_mut()
                .ok_or_else(|| Refusal::error("the model is not initialized"))?;
            let mut changed = model.clone();
            changed.tunable_changed(&values)?;
            *model = changed;
            self.snapshot.values = values;
        } else {
            // The stepping path (inputs): stored in place, no copy of every value per call.
            for (vr, value) in accepted {
                store(&mut self.snapshot.values, *vr, value);
            }
        }
        if matches!(
            self.snapshot.state,
            State::Instantiated | State::InitializationMode
        ) {
            self.snapshot.dirty = true;
        }
        self.stale |= self.model_exchange();
        Ok(())
    }
}

fn unknown(base: BaseType, vr: u32) -> Refusal {
    Refusal::error(format!("unknown {base:?} value reference {vr}"))
}

/// How far outside [min, max] a Real may be and still count as the bound: round-off of the importer's
/// interpolation (FMPy's linear input interpolation gives 10.000000000000002 for 10).
fn round_off(bound: f64) -> f64 {
    1e-12 * bound.abs().max(1.0)
}

/// Range and finiteness checks of a Real value against its variable; returns the value to store.
pub(crate) fn check_real(variable: &ScalarVariable, value: &f64) -> Result<f64, String> {
    if !value.is_finite() {
        return Err(format!(
            "{} = {} refused: not a finite number",
            variable.name,
            readable(*value)
        ));
    }
    let mut stored = *value;
    if let VariableType::Real(r) = &variable.value {
        if let Some(min) = r.min {
            if *value < min - round_off(min) {
                return Err(format!(
                    "{} = {} refused: below its min {}",
                    variable.name,
                    readable(*value),
                    readable(min)
                ));
            }
            stored = stored.max(min);
        }
        if let Some(max) = r.max {
            if *value > max + round_off(max) {
                return Err(format!(
                    "{} = {} refused: above its max {}",
                    variable.name,
                    readable(*value),
                    readable(max)
                ));
            }
            stored = stored.min(max);
        }
    }
    Ok(stored)
}

/// Range and item checks of an Integer or Enumeration value.
pub(crate) fn check_integer<M: CoSimModel>(
    variable: &ScalarVariable,
    value: &i32,
) -> Result<i32, String> {
    match &variable.value {
        VariableType::Integer(i) => {
            if let Some(min) = i.min
                && *value < min
            {
                return Err(format!(
                    "{} = {value} refused: below its min {min}",
                    variable.name
                ));
            }
            if let Some(max) = i.max
                && *value > max
            {
                return Err(format!(
                    "{} = {value} refused: above its max {max}",
                    variable.name
                ));
            }
            Ok(*value)
        }
        VariableType::Enumeration(e) => {
            let items = M::interface().enumeration_items(&e.declared_type);
            if items.iter().any(|item| item.value == *value) {
                Ok(*value)
            } else {
                let names: Vec<String> = items
                    .iter()
                    .map(|i| format!("{}={}", i.value, i.name))
                    .collect();
                Err(format!(
                    "{} = {value} refused: not an item of {} ({})",
                    variable.name,
                    e.declared_type,
                    names.join(", ")
                ))
            }
        }
        _ => Ok(*value),
    }
}

#[cfg(test)]
mod tests {
    use super::Clock;

    #[test]
    fn time_is_counted_not_accumulated() {
        let mut clock = Clock::new(0.0, None);
        let mut accumulated = 0.0;
        for _ in 0..3000 {
            clock = clock.after(0.01);
            accumulated += 0.01;
        }
        assert_eq!(clock.time(), 30.0);
        assert_ne!(
            accumulated, 30.0,
            "plain accumulation drifts, which is why the clock counts"
        );
        clock = clock.after(0.5);
        assert_eq!(clock.time(), 30.5);
    }
}
