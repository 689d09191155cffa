//! The plant as a system of ordinary differential equations with events, for an importer that
//! integrates it with its own solver (FMI Model Exchange). The right-hand side is the one
//! [`Plant::advance`] integrates ([`Model::derivative`] plus the spool lag), read from the state the
//! importer sets; nothing here is on the path of `advance`, whose results are unchanged.
//!
//! **Continuous states** (26, in this order; nominal in brackets):
//! joint angles q₁..q₄ (1 rad), velocities q̇₁..q̇₄ (1 rad/s), pressures P_a,1..4 and P_b,2..4
//! (axis 1 has no muscle b; 10⁵ Pa), spool positions x₁..x₄ (1), Bouc-Wen states z_a,1..4 and
//! z_b,2..4 (1; their rates are 0 while `hysteresis` is off). `advance` solves the spool lag
//! τ_v ẋ = x_cmd − x exactly; here it is the state equation itself, with x_cmd from the valve
//! command at the current time.
//!
//! **Event indicators** (20): where the right-hand side switches from one smooth piece to
//! another, so that the importer's solver stops there instead of stepping over a kink:
//! * end-stop contact, upper and lower, of each joint: q − q_max, q_min − q (8);
//! * the end of the end-stop damper's 0.1° engagement ramp, upper and lower:
//!   q − q_max − 0.1°, q_min − q − 0.1° (8);
//! * each spool passing the centre, where the valve's paths swap (C_max·max(±x, 0)): x_i (4), the
//!   same instants at which `advance` ends a step (`SpoolLag::centre_crossings`).
//!
//! Not indicators, and why: the Coulomb friction is tanh-smoothed (analytic, no switch); the ISO 6358
//! flow function is continuous with a continuous slope at the critical ratio and continuous at the
//! laminar ratio, and the Bouc-Wen rate's sgn(L̇ z) switches where its rate is zero — kinks of
//! second order that the error control of either integrator handles (as `advance` does); the braid
//! lock (κ ≥ κ_max) and the passive stretch (κ < 0) lie outside the contractions the joint range
//! reaches (κ stays in (0, κ_max) over the range plus the end-stop penetration, see
//! `StiffnessBound::of`).
//!
//! **Sampled parts**: while a disturbance (`crate::disturbances`) or the sensor noise is on, the
//! sensor readings (encoder, pressure-sensor noise) and the disturbances change only at the sample
//! instants t₀ + k·T ([`SAMPLE_PERIOD_S`]), as time events, and are held in between:
//! [`Plant::sample`]. With all of them off (the datasheet set) there are no time events: the
//! readings are the encoder's quantization of the current angle ([`Plant::read_sensors`]).
use super::model::{HYSTERESIS_A, HYSTERESIS_B, PRESSURE_A, PRESSURE_B, VELOCITY};
use super::{END_STOP_DAMPING_RAMP_RAD, Plant};
use crate::disturbances::{Disturbances, supply_mass_flow};
use crate::plant::model::{ANGLE, Model};
use crate::pneumatics::spool_set_point;
use crate::{AXES, PlantError};

/// Number of continuous states.
pub const CONTINUOUS_STATES: usize = 26;
/// Number of event indicators.
pub const EVENT_INDICATORS: usize = 20;
/// Sample period of the sensors and disturbances in Model Exchange, s: the default communication
/// step of the FMU (10 ms), so that a Co-Simulation run with that step and a Model Exchange run draw
/// the same disturbances at the same instants.
pub const SAMPLE_PERIOD_S: f64 = 0.01;

/// Offsets of the parts of the state vector.
const X_ANGLE: usize = 0;
const X_VELOCITY: usize = 4;
const X_PRESSURE_A: usize = 8;
/// Axes 2-4 only.
const X_PRESSURE_B: usize = 12;
const X_SPOOL: usize = 15;
const X_HYSTERESIS_A: usize = 19;
/// Axes 2-4 only.
const X_HYSTERESIS_B: usize = 23;

/// The names of the continuous states, in order (for messages).
pub const STATE_NAMES: [&str; CONTINUOUS_STATES] = [
    "q1", "q2", "q3", "q4", "dq1", "dq2", "dq3", "dq4", "Pa1", "Pa2", "Pa3", "Pa4", "Pb2", "Pb3",
    "Pb4", "x1", "x2", "x3", "x4", "za1", "za2", "za3", "za4", "zb2", "zb3", "zb4",
];

impl Plant {
    /// The continuous states x (layout in the module documentation).
    pub fn continuous_states(&self) -> [f64; CONTINUOUS_STATES] {
        let s = &self.state;
        let mut x = [0.0; CONTINUOUS_STATES];
        x[X_ANGLE..X_ANGLE + AXES].copy_from_slice(&s.angle);
        x[X_VELOCITY..X_VELOCITY + AXES].copy_from_slice(&s.velocity);
        x[X_PRESSURE_A..X_PRESSURE_A + AXES].copy_from_slice(&s.pressure_a);
        x[X_PRESSURE_B..X_PRESSURE_B + 3].copy_from_slice(&s.pressure_b[1..]);
        x[X_SPOOL..X_SPOOL + AXES].copy_from_slice(&s.spool);
        x[X_HYSTERESIS_A..X_HYSTERESIS_A + AXES].copy_from_slice(&s.hysteresis_a);
        x[X_HYSTERESIS_B..X_HYSTERESIS_B + 3].copy_from_slice(&s.hysteresis_b[1..]);
        x
    }

    /// Sets the continuous states; a non-finite value is refused with nothing changed. Clears the
    /// memory of `advance`'s integrator (its next step starts afresh from this state).
    pub fn set_continuous_states(
        &mut self,
        x: &[f64; CONTINUOUS_STATES],
    ) -> Result<(), PlantError> {
        if let Some(index) = x.iter().position(|v| !v.is_finite()) {
            return Err(PlantError::NonFiniteState {
                index: index + 1,
                name: STATE_NAMES[index],
                value: x[index],
            });
        }
        let s = &mut self.state;
        s.angle.copy_from_slice(&x[X_ANGLE..X_ANGLE + AXES]);
        s.velocity
            .copy_from_slice(&x[X_VELOCITY..X_VELOCITY + AXES]);
        s.pressure_a
            .copy_from_slice(&x[X_PRESSURE_A..X_PRESSURE_A + AXES]);
        s.pressure_b[1..].copy_from_slice(&x[X_PRESSURE_B..X_PRESSURE_B + 3]);
        s.spool.copy_from_slice(&x[X_SPOOL..X_SPOOL + AXES]);
        s.hysteresis_a
            .copy_from_slice(&x[X_HYSTERESIS_A..X_HYSTERESIS_A + AXES]);
        s.hysteresis_b[1..].copy_from_slice(&x[X_HYSTERESIS_B..X_HYSTERESIS_B + 3]);
        self.end_rate = None;
        self.stiff = None;
        Ok(())
    }

    /// Sets the simulated time, s (the importer's independent variable).
    pub fn set_time(&mut self, time_s: f64) {
        self.time = time_s;
    }

    /// The nominal value of each continuous state: 1 rad, 1 rad/s, 10⁵ Pa, 1 (spools, Bouc-Wen).
    pub fn state_nominals() -> [f64; CONTINUOUS_STATES] {
        std::array::from_fn(|k| {
            if (X_PRESSURE_A..X_SPOOL).contains(&k) {
                1.0e5
            } else {
                1.0
            }
        })
    }

    /// The model constants and the external torque in effect in Model Exchange: those of the last
    /// sample ([`Plant::sample`]) when disturbances are on, the plain ones otherwise.
    fn exchange_model(&self, valve_u: [f64; AXES]) -> (Model, [f64; AXES], [f64; AXES]) {
        let mut m = self.model();
        let mut external = self.external_torque_n_m;
        let mut u = valve_u;
        if let Some(held) = &self.sampled {
            m.supply_pa += held.supply_offset_pa;
            for (e, t) in external.iter_mut().zip(held.interaction_torque_n_m) {
                *e += t;
            }
            if Disturbances::shapes_valve(&self.params) {
                u = held.valve_u;
            }
        }
        (m, external, u)
    }

    /// ẋ at the current state for the valve commands `valve_u`, V (clamped to 0..10 V by the valve,
    /// as in `advance`; with the valve dead band or play on, the command of the last sample is used).
    pub fn state_derivatives(&self, valve_u: [f64; AXES]) -> [f64; CONTINUOUS_STATES] {
        let (m, external, u) = self.exchange_model(valve_u);
        let y = self.state.vector();
        let rate = m.derivative(&y, &self.state.spool, &external);
        let centre = self.params.valve_centre_voltage;
        let mut dx = [0.0; CONTINUOUS_STATES];
        dx[X_ANGLE..X_ANGLE + AXES].copy_from_slice(&rate[ANGLE..ANGLE + AXES]);
        dx[X_VELOCITY..X_VELOCITY + AXES].copy_from_slice(&rate[VELOCITY..VELOCITY + AXES]);
        dx[X_PRESSURE_A..X_PRESSURE_A + AXES].copy_from_slice(&rate[PRESSURE_A..PRESSURE_A + AXES]);
        dx[X_PRESSURE_B..X_PRESSURE_B + 3]
            .copy_from_slice(&rate[PRESSURE_B + 1..PRESSURE_B + AXES]);
        for i in 0..AXES {
            dx[X_SPOOL + i] =
                (spool_set_point(u[i], centre) - self.state.spool[i]) / m.valve_time_constant_s;
        }
        dx[X_HYSTERESIS_A..X_HYSTERESIS_A + AXES]
            .copy_from_slice(&rate[HYSTERESIS_A..HYSTERESIS_A + AXES]);
        dx[X_HYSTERESIS_B..X_HYSTERESIS_B + 3]
            .copy_from_slice(&rate[HYSTERESIS_B + 1..HYSTERESIS_B + AXES]);
        dx
    }

    /// What each state derivative depends on, read off the right-hand side ([`Model::derivative`]
    /// and the spool lag): for derivative k, the knowns it reads, ascending: j < 26 is continuous
    /// state j (layout in the module documentation), 26 + i the valve command of axis i. A superset
    /// where an equation may read a value (the muscle forces are taken to read both chambers and both
    /// Bouc-Wen states of their axis); never less than the equations read (checked against a
    /// finite-difference Jacobian at random states in `fmu-plant/tests/dependencies.rs`).
    /// * q̇_i = v_i: the velocity of axis i;
    /// * v̇ (all axes): M(q)⁻¹ (τ − bias(q, v)) couples every axis: every angle, velocity, pressure and
    ///   Bouc-Wen state (the torques read the muscle forces); no spool, no command;
    /// * Ṗ_a,i, Ṗ_b,i: the axis' angle and velocity (volume and its rate), both chambers, its spool
    ///   (the valve paths) and its Bouc-Wen states (the forces the chamber model reads);
    /// * ẋ_i (spool lag): its spool and its command;
    /// * ż_a,i, ż_b,i (Bouc-Wen): the axis' velocity and the state itself.
    pub fn derivative_dependencies() -> [Vec<usize>; CONTINUOUS_STATES] {
        let valve = |i: usize| CONTINUOUS_STATES + i;
        let pressure_b = |i: usize| (i > 0).then(|| X_PRESSURE_B + i - 1);
        let hysteresis_b = |i: usize| (i > 0).then(|| X_HYSTERESIS_B + i - 1);
        let coupled: Vec<usize> = (X_ANGLE..X_SPOOL)
            .chain(X_HYSTERESIS_A..CONTINUOUS_STATES)
            .collect();
        let chamber = |i: usize| -> Vec<usize> {
            let mut on = vec![X_ANGLE + i, X_VELOCITY + i, X_PRESSURE_A + i, X_SPOOL + i];
            on.extend(pressure_b(i));
            on.push(X_HYSTERESIS_A + i);
            on.extend(hysteresis_b(i));
            on.sort_unstable();
            on
        };
        std::array::from_fn(|k| match k {
            k if k < X_VELOCITY => vec![X_VELOCITY + k],
            k if k < X_PRESSURE_A => coupled.clone(),
            k if k < X_PRESSURE_B => chamber(k - X_PRESSURE_A),
            k if k < X_SPOOL => chamber(k - X_PRESSURE_B + 1),
            k if k < X_HYSTERESIS_A => vec![k, valve(k - X_SPOOL)],
            k if k < X_HYSTERESIS_B => vec![X_VELOCITY + k - X_HYSTERESIS_A, k],
            k => vec![X_VELOCITY + k - X_HYSTERESIS_B + 1, k],
        })
    }

    /// The event indicators at the current state (layout in the module documentation).
    pub fn event_indicators(&self) -> [f64; EVENT_INDICATORS] {
        let p = &self.params;
        let mut z = [0.0; EVENT_INDICATORS];
        for i in 0..AXES {
            let q = self.state.angle[i];
            let (above, below) = (q - p.angle_max_rad[i], p.angle_min_rad[i] - q);
            z[2 * i] = above;
            z[2 * i + 1] = below;
            z[8 + 2 * i] = above - END_STOP_DAMPING_RAMP_RAD;
            z[8 + 2 * i + 1] = below - END_STOP_DAMPING_RAMP_RAD;
            z[16 + i] = self.state.spool[i];
        }
        z
    }

    /// Whether Model Exchange needs the sample instants: a disturbance or the sensor noise is on. With
    /// neither (the datasheet set) nothing is sampled: the readings are the encoder's quantization of
    /// the angle at the current state ([`Plant::read_sensors`]) and there are no time events.
    pub fn needs_sampling(&self) -> bool {
        Disturbances::any_on(&self.params) || self.params.sensor_noise
    }

    /// The sensor readings of the current state, when nothing is sampled (noise off: no draw).
    pub fn read_sensors(&mut self) {
        if !self.params.sensor_noise {
            self.sample_sensors();
        }
    }

    /// The sample at instant `time_s` (a time event of Model Exchange): first the sensor readings of
    /// the state reached (unless `sensors` is false: the first sample, whose readings `new` took),
    /// then, when a disturbance is on, the disturbances held over the next `period_s` for the
    /// commands `valve_u` — in the order and with the draws of one `advance(valve_u, period_s)`
    /// starting at `time_s`, so that Co-Simulation with steps of `period_s` draws the same values.
    pub fn sample(&mut self, valve_u: [f64; AXES], time_s: f64, period_s: f64, sensors: bool) {
        if sensors {
            self.sample_sensors();
        }
        if !Disturbances::any_on(&self.params) {
            return;
        }
        if Disturbances::needs_supply_flow(&self.params) && self.sampled.is_some() {
            let m = self.model();
            let s = &self.state;
            self.disturbances.record_supply_flow(supply_mass_flow(
                &self.params,
                &m.gas,
                m.supply_pa,
                &s.spool,
                &s.pressure_a,
                &s.pressure_b,
            ));
        }
        let mut disturbances = self.disturbances;
        let held = disturbances.step(&self.params, valve_u, time_s, period_s);
        self.disturbances = disturbances;
        if let Some(drifted) = disturbances.drifted_parameters(&self.params) {
            self.model = Some(Model::new(&drifted));
        }
        self.sampled = Some(held);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PlantParameters;

    #[test]
    fn states_round_trip_and_non_finite_is_refused() {
        let mut plant = Plant::new(PlantParameters::default()).unwrap();
        let x = plant.continuous_states();
        let mut moved = x;
        moved[0] += 0.1;
        plant.set_continuous_states(&moved).unwrap();
        assert_eq!(plant.continuous_states(), moved);
        let mut bad = moved;
        bad[9] = f64::NAN;
        let error = plant.set_continuous_states(&bad).unwrap_err();
        assert!(error.to_string().contains("Pa2"), "{error}");
        assert_eq!(plant.continuous_states(), moved);
    }

    #[test]
    fn at_rest_with_the_holding_inputs_the_derivatives_vanish() {
        let plant = Plant::new(PlantParameters::default()).unwrap();
        let dx = plant.state_derivatives(plant.holding_valve_inputs());
        let nominal = Plant::state_nominals();
        for k in 0..CONTINUOUS_STATES {
            assert!(
                (dx[k] / nominal[k]).abs() < 1e-6,
                "{}: {}",
                STATE_NAMES[k],
                dx[k]
            );
        }
    }

    #[test]
    fn the_spool_follows_its_lag_and_the_indicators_see_the_stops() {
        let p = PlantParameters::default();
        let mut plant = Plant::new(p.clone()).unwrap();
        let dx = plant.state_derivatives([10.0; AXES]);
        for i in 0..AXES {
            let want = (1.0 - plant.state.spool[i]) / p.valve_time_constant_s;
            assert!((dx[X_SPOOL + i] - want).abs() <= 1e-12 * want.abs());
        }
        let z = plant.event_indicators();
        assert!(z[..16].iter().all(|z| *z < 0.0), "inside the range: {z:?}");
        let mut x = plant.continuous_states();
        x[2] = p.angle_max_rad[2] + 3e-3; // 0.17°: past the 0.1° damper ramp too
        plant.set_continuous_states(&x).unwrap();
        let z = plant.event_indicators();
        assert!(z[4] > 0.0 && z[5] < 0.0 && z[12] > 0.0);
    }
}
