//! The plant as FMI Model Exchange: its continuous states as variables of the table, their
//! derivatives, and [`ModelExchange`] over `pam_arm::Plant`'s right-hand side
//! (`pam-arm/src/plant/exchange.rs` has the states, event indicators and sampled parts).
//!
//! The states are the variables `joint[i].angle`, `joint[i].velocity`, `muscle[i].a.pressure`,
//! `muscle[i].b.pressure` (outputs) and the locals `valve[i].spool`, `muscle[i].a.hysteresis`,
//! `muscle[i].b.hysteresis`; their derivatives are `joint[i].velocity` (of the angle) and the
//! locals `der(...)`, declared after the parameters so that every value reference of the
//! Co-Simulation interface stays as it was.

use fmu_interface::model_description::{Causality, Variability};
use fmu_interface::{
    Context, EventUpdate, InterfaceBuilder, ModelError, ModelExchange, RealAttributes, RealVar,
    Values,
};
use pam_arm::{AXES, CONTINUOUS_STATES, Plant, SAMPLE_PERIOD_S};

use crate::{PlantModel, PlantVariables, plant_interface, valve_commands, write_outputs};

/// The state variables that are not outputs, and every state derivative in the order of the state
/// vector.
#[derive(Clone, Debug)]
pub struct StateVariables {
    /// `valve[i].spool`: spool position, −1..1.
    pub spool: [RealVar; AXES],
    /// `muscle[i].a.hysteresis`: Bouc-Wen state of muscle a.
    pub hysteresis_a: [RealVar; AXES],
    /// `muscle[i].b.hysteresis`; None for axis 1.
    pub hysteresis_b: [Option<RealVar>; AXES],
    /// The derivative of each continuous state, in the order of the state vector.
    pub derivatives: Vec<RealVar>,
}

fn local(b: &mut InterfaceBuilder, name: &str, description: &str, unit: &'static str) -> RealVar {
    b.real(
        name,
        description,
        Causality::Local,
        Variability::Continuous,
        None,
        RealAttributes::unit(unit),
    )
}

/// Declares the state locals and the derivatives (after everything else of the table).
pub fn declare_state_variables(b: &mut InterfaceBuilder, vars: &PlantVariables) -> StateVariables {
    let spool = std::array::from_fn(|i| {
        local(
            b,
            &format!("valve[{}].spool", i + 1),
            &format!(
                "spool position of valve {} (-1..1; +1 fills muscle a): first-order lag of the command",
                i + 1
            ),
            "1",
        )
    });
    let hysteresis = |b: &mut InterfaceBuilder, i: usize, side: &str| {
        local(
            b,
            &format!("muscle[{}].{side}.hysteresis", i + 1),
            &format!(
                "Bouc-Wen state of muscle {side} of axis {} (-1..1; constant while hysteresis is off)",
                i + 1
            ),
            "1",
        )
    };
    let hysteresis_a = std::array::from_fn(|i| hysteresis(b, i, "a"));
    let hysteresis_b = std::array::from_fn(|i| (i > 0).then(|| hysteresis(b, i, "b")));
    // The states in the order of the state vector, with their names and the derivative's unit.
    let mut states: Vec<(RealVar, String, &'static str)> = Vec::new();
    for i in 0..AXES {
        let name = format!("joint[{}].velocity", i + 1);
        states.push((vars.velocity[i], name, "rad/s2"));
    }
    for i in 0..AXES {
        states.push((
            vars.pressure_a[i],
            format!("muscle[{}].a.pressure", i + 1),
            "Pa/s",
        ));
    }
    for i in 1..AXES {
        let var = vars.pressure_b[i].expect("axes 2-4 have muscle b");
        states.push((var, format!("muscle[{}].b.pressure", i + 1), "Pa/s"));
    }
    for (i, var) in spool.iter().enumerate() {
        states.push((*var, format!("valve[{}].spool", i + 1), "1/s"));
    }
    for (i, var) in hysteresis_a.iter().enumerate() {
        states.push((*var, format!("muscle[{}].a.hysteresis", i + 1), "1/s"));
    }
    for (i, var) in hysteresis_b.iter().enumerate().skip(1) {
        let var = var.expect("axes 2-4 have muscle b");
        states.push((var, format!("muscle[{}].b.hysteresis", i + 1), "1/s"));
    }
    let mut derivatives: Vec<RealVar> = vars.velocity.to_vec();
    for i in 0..AXES {
        b.derivative(vars.velocity[i], vars.angle[i]);
    }
    // The state vector in its order, for the dependency lists.
    let vector: Vec<RealVar> = (vars.angle.iter().copied())
        .chain(states.iter().map(|(state, _, _)| *state))
        .collect();
    for (state, name, unit) in states {
        let der = local(
            b,
            &format!("der({name})"),
            &format!("time derivative of {name}"),
            unit,
        );
        b.derivative(der, state);
        derivatives.push(der);
    }
    debug_assert_eq!(derivatives.len(), CONTINUOUS_STATES);
    // `<Derivatives>` dependencies from the right-hand side's structure: states and valve commands.
    for (derivative, on) in derivatives.iter().zip(Plant::derivative_dependencies()) {
        let knowns: Vec<RealVar> = (on.iter())
            .map(|&j| {
                vector
                    .get(j)
                    .copied()
                    .unwrap_or_else(|| vars.valve_u[j - CONTINUOUS_STATES])
            })
            .collect();
        b.derivative_dependencies(*derivative, &knowns);
    }
    StateVariables {
        spool,
        hysteresis_a,
        hysteresis_b,
        derivatives,
    }
}

/// Writes the state locals and the derivatives into the values.
pub(crate) fn write_states(model: &mut PlantModel, values: &mut Values) {
    let PlantInterfaceRef { vars, states } = interface();
    let x = model.plant.continuous_states();
    let dx = model.plant.state_derivatives(valve_commands(values, vars));
    for i in 0..AXES {
        values.set_real(states.spool[i], x[15 + i]);
        values.set_real(states.hysteresis_a[i], x[19 + i]);
        if let Some(v) = states.hysteresis_b[i] {
            values.set_real(v, x[22 + i]);
        }
    }
    for (var, rate) in states.derivatives.iter().zip(dx).skip(AXES) {
        values.set_real(*var, rate);
    }
}

struct PlantInterfaceRef {
    vars: &'static PlantVariables,
    states: &'static StateVariables,
}

fn interface() -> PlantInterfaceRef {
    let i = plant_interface();
    PlantInterfaceRef {
        vars: &i.vars,
        states: &i.states,
    }
}

fn plant_error(e: pam_arm::PlantError) -> ModelError {
    ModelError::new(e.to_string())
}

impl ModelExchange for PlantModel {
    fn set_time(&mut self, time: f64) {
        self.plant.set_time(time);
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(&self.plant.continuous_states());
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        let x: &[f64; CONTINUOUS_STATES] = x
            .try_into()
            .map_err(|_| ModelError::new(format!("{} states, not {CONTINUOUS_STATES}", x.len())))?;
        self.plant.set_continuous_states(x).map_err(plant_error)
    }

    fn nominals(&self, nominal: &mut [f64]) {
        nominal.copy_from_slice(&Plant::state_nominals());
    }

    fn derivatives(&mut self, values: &Values, dx: &mut [f64]) -> Result<(), ModelError> {
        let u = valve_commands(values, interface().vars);
        dx.copy_from_slice(&self.plant.state_derivatives(u));
        Ok(())
    }

    fn event_indicators(&mut self, _values: &Values, z: &mut [f64]) -> Result<(), ModelError> {
        z.copy_from_slice(&self.plant.event_indicators());
        Ok(())
    }

    fn outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        if !self.plant.needs_sampling() {
            self.plant.read_sensors();
        }
        write_outputs(values, interface().vars, &self.plant.outputs());
        write_states(self, values);
        Ok(())
    }

    /// While sampling is needed ([`Plant::needs_sampling`]: a disturbance or the sensor noise on), the
    /// sample instants t₀ + k·10 ms reached by now (normally the one the importer stopped at) are
    /// taken in order and the next one is the next time event; otherwise there is no time event.
    fn update_discrete_states(
        &mut self,
        values: &mut Values,
        context: &Context,
    ) -> Result<EventUpdate, ModelError> {
        let start = context.start_time;
        let instant = |k: u64| start + k as f64 * SAMPLE_PERIOD_S;
        let now = self.plant.time().max(start);
        let tolerance = 1e-9 * now.abs().max(1.0);
        if !self.plant.needs_sampling() {
            // The instants already passed are not taken if sampling starts later (a tunable change).
            while instant(self.samples) <= now + tolerance {
                self.samples += 1;
            }
            return Ok(EventUpdate::default());
        }
        let u = valve_commands(values, interface().vars);
        while instant(self.samples) <= now + tolerance {
            let t = instant(self.samples);
            self.plant.sample(u, t, SAMPLE_PERIOD_S, self.samples > 0);
            self.samples += 1;
        }
        Ok(EventUpdate {
            next_event_time: Some(instant(self.samples)),
            ..EventUpdate::default()
        })
    }

    /// ∂ẋ/∂(x, u) · seed by a central difference of the right-hand side (two evaluations, as the
    /// Rosenbrock-W path of `advance` builds its Jacobian): unknowns are state derivatives, knowns
    /// continuous states or valve commands. The step is 10⁻⁶ of the nominal of the most perturbed
    /// known (1 V for a command), so the result has about 6 significant digits where the
    /// right-hand side is smooth (not across a kink such as a spool at the centre).
    fn directional_derivative(
        &mut self,
        values: &Values,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Result<(), ModelError> {
        let states = <PlantModel as fmu_interface::CoSimModel>::interface().states();
        let vars = interface().vars;
        let nominal = Plant::state_nominals();
        let (mut dx, mut du) = ([0.0; CONTINUOUS_STATES], [0.0; AXES]);
        for (&vr, &s) in knowns.iter().zip(seed) {
            if let Some(k) = states.iter().position(|(x, _)| x.0 == vr) {
                dx[k] += s;
            } else if let Some(i) = vars.valve_u.iter().position(|v| v.0 == vr) {
                du[i] += s;
            } else {
                return Err(ModelError::new(format!(
                    "known value reference {vr} is neither a continuous state nor a valve command"
                )));
            }
        }
        let rows = unknowns
            .iter()
            .map(|&vr| {
                states.iter().position(|(_, d)| d.0 == vr).ok_or_else(|| {
                    ModelError::new(format!(
                        "unknown value reference {vr} is not a state derivative"
                    ))
                })
            })
            .collect::<Result<Vec<usize>, ModelError>>()?;
        let size = (0..CONTINUOUS_STATES)
            .map(|k| dx[k].abs() / nominal[k])
            .chain(du.iter().map(|u| u.abs()))
            .fold(0.0, f64::max);
        if size == 0.0 {
            sensitivity.fill(0.0);
            return Ok(());
        }
        let h = 1e-6 / size;
        let x = self.plant.continuous_states();
        let u = valve_commands(values, vars);
        let mut at = |sign: f64| -> Result<[f64; CONTINUOUS_STATES], ModelError> {
            let shifted: [f64; CONTINUOUS_STATES] =
                std::array::from_fn(|k| x[k] + sign * h * dx[k]);
            self.plant
                .set_continuous_states(&shifted)
                .map_err(plant_error)?;
            Ok(self
                .plant
                .state_derivatives(std::array::from_fn(|i| u[i] + sign * h * du[i])))
        };
        let (plus, minus) = (at(1.0)?, at(-1.0)?);
        self.plant.set_continuous_states(&x).map_err(plant_error)?;
        for (out, k) in sensitivity.iter_mut().zip(rows) {
            *out = (plus[k] - minus[k]) / (2.0 * h);
        }
        Ok(())
    }
}
