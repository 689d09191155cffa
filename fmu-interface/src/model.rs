//! The model traits the FMU glue drives: [`CoSimModel`] (a model that takes communication steps)
//! and [`ModelExchange`] (the same model as ODEs with events), and [`EventUpdate`].

use model_description::values::Values;

use crate::{Context, Interface, ModelError};

/// The default [`CoSimModel::max_communication_step`]: 10 s per fmi2DoStep.
pub const DEFAULT_MAX_COMMUNICATION_STEP: f64 = 10.0;

/// A model that can be exported as an FMI 2.0 Co-Simulation FMU.
///
/// The glue owns the variable values ([`Values`]); the model reads its parameters and inputs from them and
/// writes its outputs into them. The model object itself exists from the end of initialization on (it is
/// built from the parameters by [`CoSimModel::initialize`]) and holds the internal state: everything it
/// holds must be serializable, so that FMU states can be saved, restored and serialized exactly.
pub trait CoSimModel:
    Clone + Send + serde::Serialize + serde::de::DeserializeOwned + 'static
{
    /// The variable table and the model's description. Built once.
    fn interface() -> &'static Interface;

    /// Builds the model from the parameter (and input) values, at the start time. Writes the initial
    /// outputs into `values`. Called when initialization mode ends, and in initialization mode when a
    /// tool reads a calculated variable.
    fn initialize(values: &mut Values, context: &Context) -> Result<Self, ModelError>;

    /// The longest communication step one fmi2DoStep may take, in seconds. A longer step is refused
    /// with fmi2Error naming the step and this limit, before the model sees it: the cost of a step
    /// grows with its length and an FMU call cannot be interrupted (issue 9, item 5). Default
    /// [`DEFAULT_MAX_COMMUNICATION_STEP`]; a model whose step costs little may allow more.
    fn max_communication_step() -> f64 {
        DEFAULT_MAX_COMMUNICATION_STEP
    }

    /// Advances the model from `time` to `time + step` with the inputs in `values`, then writes the
    /// outputs at `time + step`. An `Err` is returned with its [`ModelStatus`]: a
    /// [`ModelError::discard`] leaves the instance usable (state StepFailed); a warning is
    /// [`Context::warn`] and `Ok`.
    fn do_step(
        &mut self,
        values: &mut Values,
        time: f64,
        step: f64,
        context: &Context,
    ) -> Result<(), ModelError>;

    /// A tunable parameter changed between steps; the model takes the new value or refuses it (then the
    /// glue restores the previous values).
    fn tunable_changed(&mut self, _values: &Values) -> Result<(), ModelError> {
        Ok(())
    }

    /// fmi2Terminate: the model releases what it holds outside the process (a link to hardware, a
    /// file). The instance is Terminated afterwards whether or not this succeeds; an `Err` is logged and
    /// returned as fmi2Error. Default: nothing.
    fn terminate(&mut self) -> Result<(), ModelError> {
        Ok(())
    }
}

/// What a discrete update (an event) of a [`ModelExchange`] model found: the fields of FMI 2.0's
/// `fmi2EventInfo` (FMI 3.0's `fmi3UpdateDiscreteStates` returns the same facts as out-arguments).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventUpdate {
    /// The update must be repeated at the same time (an event iteration): a discrete state changed
    /// that other discrete equations read.
    pub discrete_states_need_update: bool,
    /// The model asks to end the simulation.
    pub terminate_simulation: bool,
    /// The nominal values of the continuous states changed.
    pub nominals_of_continuous_states_changed: bool,
    /// The values of the continuous states changed (a re-initialization): the importer must read them
    /// again and restart its integrator.
    pub values_of_continuous_states_changed: bool,
    /// The time of the next time event, if one is scheduled (a sample instant).
    pub next_event_time: Option<f64>,
}

/// A model as a system of ordinary differential equations with events, for an importer that
/// integrates it with its own solver: what FMI calls Model Exchange (FMI 2.0 chapter 3; FMI 3.0
/// chapter 3). The trait does not know which standard wraps it: the FMI 2.0 glue
/// (`fmi2_export::export_fmu!` with `model_exchange`) calls it, and an FMI 3.0 glue can call the same
/// methods for fmi3GetContinuousStates, fmi3GetContinuousStateDerivatives, fmi3GetEventIndicators,
/// fmi3UpdateDiscreteStates and so on.
///
/// The model's part beside Co-Simulation: [`CoSimModel::initialize`] builds it at the start time,
/// [`CoSimModel::interface`] declares the continuous states and their derivatives
/// ([`InterfaceBuilder::derivative`], in the order of the state vector) and the number of event
/// indicators ([`InterfaceBuilder::model_exchange`]); `CoSimModel::do_step` is not called for a
/// Model Exchange instance. The lengths of the slices are those of the interface
/// ([`Interface::continuous_state_count`], [`Interface::event_indicator_count`]); the glue checks them.
///
/// Time and state are set by the importer ([`ModelExchange::set_time`],
/// [`ModelExchange::set_continuous_states`]), inputs through the variable values; the model
/// computes from whatever is set last (it may cache, but must not assume an order of the calls).
pub trait ModelExchange: CoSimModel {
    /// Sets the independent variable, s (fmi2SetTime / fmi3SetTime).
    fn set_time(&mut self, time: f64);

    /// Writes the continuous states x into `x` (fmi2GetContinuousStates).
    fn continuous_states(&self, x: &mut [f64]);

    /// Sets the continuous states (fmi2SetContinuousStates). A value the model cannot take (not
    /// finite) is refused with nothing changed.
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError>;

    /// The nominal value of each continuous state, for the importer's absolute tolerances
    /// (fmi2GetNominalsOfContinuousStates). Default 1.
    fn nominals(&self, nominal: &mut [f64]) {
        nominal.fill(1.0);
    }

    /// The state derivatives ẋ at the current time, state and inputs (fmi2GetDerivatives).
    fn derivatives(&mut self, values: &Values, dx: &mut [f64]) -> Result<(), ModelError>;

    /// The event indicators z at the current time, state and inputs (fmi2GetEventIndicators): an
    /// event happens where one changes sign. Default: none.
    fn event_indicators(&mut self, _values: &Values, _z: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    /// Writes the continuous-time outputs (and the locals the table shows) at the current time,
    /// state and inputs into `values`; the glue calls it before variables are read after the time,
    /// the states or the inputs changed.
    fn outputs(&mut self, values: &mut Values) -> Result<(), ModelError>;

    /// The discrete update at an event (fmi2NewDiscreteStates / fmi3UpdateDiscreteStates): time
    /// events at the sample instants the model scheduled, state events where an indicator changed
    /// sign, step events and the first event after initialization. Returns what changed and the
    /// next time event.
    fn update_discrete_states(
        &mut self,
        values: &mut Values,
        context: &Context,
    ) -> Result<EventUpdate, ModelError>;

    /// The importer accepted an integrator step (fmi2CompletedIntegratorStep). Returns whether the
    /// model asks for an event (a step event). Default: no.
    fn completed_integrator_step(&mut self, _values: &Values) -> Result<bool, ModelError> {
        Ok(false)
    }

    /// The directional derivative Σ_j (∂unknown_i/∂known_j) seed_j into `sensitivity`
    /// (fmi2GetDirectionalDerivative), unknowns and knowns by value reference: only called when the
    /// interface declares `providesDirectionalDerivative`
    /// ([`InterfaceBuilder::provides_directional_derivative`]). Default: refused.
    fn directional_derivative(
        &mut self,
        _values: &Values,
        _unknowns: &[u32],
        _knowns: &[u32],
        _seed: &[f64],
        _sensitivity: &mut [f64],
    ) -> Result<(), ModelError> {
        Err(ModelError::new(
            "directional derivatives are not provided by this model",
        ))
    }
}
