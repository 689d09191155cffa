//! The plant: state, equations of motion of the whole arm, integrator, outputs.

mod equilibrium;
mod exchange;
mod integrator;
mod laws;
mod model;
mod restore;
mod rosenbrock;

use crate::disturbances::{Disturbances, Held, supply_mass_flow};
use crate::dynamics::{kinetic_energy, potential_energy};
use crate::muscle::{
    MAX_STRETCH, MuscleConstants, chamber_volume, pneumatic_force, rest_volume_m3,
};
use crate::pneumatics::{
    iso6358_flow_function, spool_set_point, static_chamber_pressure, valve_path_conductances,
};
use crate::sensors::{SplitMix64, encoder_reading};
use crate::{AXES, ParameterError, PlantError, PlantParameters};
pub use equilibrium::gauge_pressure_for_force;
use equilibrium::{equilibrium_axis, model_with_drift};
pub use exchange::{CONTINUOUS_STATES, EVENT_INDICATORS, SAMPLE_PERIOD_S, STATE_NAMES};
use integrator::{HeldInputs, SpoolLag, advance_adaptive, advance_fixed_rk4, advance_stiff};
pub use integrator::{Integrator, IntegratorStats, SolverSettings, StepControl, StiffMemory};
pub use laws::{StiffnessBound, end_stop_torque, friction_torque, return_spring_force};
use model::{
    ANGLE, AxisForces, HYSTERESIS_A, HYSTERESIS_B, Model, PRESSURE_A, PRESSURE_B, VELOCITY, Vector,
};
use pam_kinematics::forward_kinematics;
use serde::{Deserialize, Serialize};

/// Radius of the disc |hλ| ≤ R (Re λ ≤ 0) inside the classical RK4 stability region (the region reaches
/// 2.785 on the negative real axis and 2.828 on the imaginary axis; its boundary stays outside 2.5 in the
/// closed left half-plane, checked in `tests::rk4_region_contains_disc`).
pub const RK4_STABLE_RADIUS: f64 = 2.5;

/// Width of the progressive engagement of the end-stop damping, rad (0.1°): the damping grows linearly with
/// the penetration over this width, so the stop torque is continuous at contact.
pub(crate) const END_STOP_DAMPING_RAMP_RAD: f64 = 0.1 * std::f64::consts::PI / 180.0;

/// The continuous state of the arm (the integrator's vector).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    /// Joint angles q, rad.
    angle: [f64; AXES],
    /// Joint velocities q̇, rad/s.
    velocity: [f64; AXES],
    /// Absolute pressure of muscle a, Pa.
    pressure_a: [f64; AXES],
    /// Absolute pressure of muscle b, Pa (axis 1: no muscle b, held at atmosphere).
    pressure_b: [f64; AXES],
    /// Spool positions x ∈ [−1, 1].
    spool: [f64; AXES],
    /// Bouc-Wen states of muscles a and b.
    hysteresis_a: [f64; AXES],
    hysteresis_b: [f64; AXES],
}

impl State {
    fn fields(&self) -> [&[f64; AXES]; 7] {
        [
            &self.angle,
            &self.velocity,
            &self.pressure_a,
            &self.pressure_b,
            &self.spool,
            &self.hysteresis_a,
            &self.hysteresis_b,
        ]
    }

    fn is_finite(&self) -> bool {
        self.fields()
            .iter()
            .all(|f| f.iter().all(|v| v.is_finite()))
    }

    /// The integrated part (everything but the spools), in the layout of `model`.
    fn vector(&self) -> Vector {
        let mut y = [0.0; model::N];
        for (offset, part) in [
            (ANGLE, &self.angle),
            (VELOCITY, &self.velocity),
            (PRESSURE_A, &self.pressure_a),
            (PRESSURE_B, &self.pressure_b),
            (HYSTERESIS_A, &self.hysteresis_a),
            (HYSTERESIS_B, &self.hysteresis_b),
        ] {
            y[offset..offset + AXES].copy_from_slice(part);
        }
        y
    }

    fn from_vector(y: &Vector, spool: [f64; AXES]) -> State {
        let part = |offset: usize| std::array::from_fn(|i| y[offset + i]);
        State {
            angle: part(ANGLE),
            velocity: part(VELOCITY),
            pressure_a: part(PRESSURE_A),
            pressure_b: part(PRESSURE_B),
            spool,
            hysteresis_a: part(HYSTERESIS_A),
            hysteresis_b: part(HYSTERESIS_B),
        }
    }

    /// The muscle side of axis `i`.
    fn axis_forces(&self, m: &Model, i: usize) -> AxisForces {
        m.axis_forces(
            i,
            self.angle[i],
            (self.pressure_a[i], self.pressure_b[i]),
            (self.hysteresis_a[i], self.hysteresis_b[i]),
        )
    }
}

/// What the plant shows to the outside at the current time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantOutputs {
    /// Joint angles q, rad.
    pub joint_angle_rad: [f64; AXES],
    /// Joint velocities q̇, rad/s.
    pub joint_velocity_rad_s: [f64; AXES],
    /// Absolute pressure of muscle a (pulls toward +q), Pa (true value).
    pub pressure_a_pa: [f64; AXES],
    /// Absolute pressure of muscle b (pulls toward −q), Pa (true value); axis 1 has no b: atmospheric.
    pub pressure_b_pa: [f64; AXES],
    /// Cable tension of muscle a, N.
    pub force_a_n: [f64; AXES],
    /// Cable tension of muscle b, N; axis 1: 0 (its return-spring force is not a muscle).
    pub force_b_n: [f64; AXES],
    /// Encoder readings (quantized to one count), rad.
    pub sensor_angle_rad: [f64; AXES],
    /// Tip of the forearm in the world frame, m (`pam_kinematics::forward_kinematics`).
    pub tip_m: [f64; 3],
    /// Pressure-sensor reading of muscle a (with noise when `sensor_noise` is on), Pa absolute.
    pub sensor_pressure_a_pa: [f64; AXES],
    /// Pressure-sensor reading of muscle b (axis 1: atmospheric), Pa absolute.
    pub sensor_pressure_b_pa: [f64; AXES],
}

/// The arm: its parameters and whole state (time, angles, velocities, pressures, spools, hysteresis, PRNG).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Plant {
    params: PlantParameters,
    time: f64,
    state: State,
    rng: SplitMix64,
    sensor_pressure_a: [f64; AXES],
    sensor_pressure_b: [f64; AXES],
    sensor_angle: [f64; AXES],
    holding_valve_u: [f64; AXES],
    substep_limit_s: f64,
    solver: SolverSettings,
    step_control: StepControl,
    /// The Jacobian of the Rosenbrock-W steps taken while a joint rests in an end stop (README
    /// "Integrator"); None outside contact. Saved: it shapes the steps.
    stiff: Option<StiffMemory>,
    /// External joint torque added to the right-hand side (disturbances), N·m; held until changed.
    external_torque_n_m: [f64; AXES],
    /// The non-repeatable disturbances (`crate::disturbances`), saved with the state.
    disturbances: Disturbances,
    /// Model Exchange: what the disturbances hold since the last sample (`exchange`); None before
    /// the first sample and in Co-Simulation, where `advance` draws them per call.
    sampled: Option<Held>,
    /// The constants of the equations, derived from `params` (not saved). Whatever changes `params` must
    /// call [`parameters_changed`](Self::parameters_changed), or this and `end_rate` go stale.
    #[serde(skip)]
    model: Option<Model>,
    #[serde(skip)]
    stats: IntegratorStats,
    /// ẏ at the current state from the last adaptive step (first same as last), with what the right-hand
    /// side saw there; reused only when the next call's model and external torque are the same bits, else
    /// recomputed (the same bits either way).
    #[serde(skip)]
    end_rate: Option<(Vector, RateKey)>,
}

/// What, besides the state, the right-hand side at the end of a step depended on and a disturbance may
/// change from one `advance` to the next: the supply pressure and the external torque (bits). (With the
/// drift on, the model's constants are rebuilt every call and the end rate is not kept at all.)
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct RateKey {
    supply_bits: u64,
    external_bits: [u64; AXES],
}

impl RateKey {
    fn of(model: &Model, external: &[f64; AXES]) -> Self {
        Self {
            supply_bits: model.supply_pa.to_bits(),
            external_bits: external.map(f64::to_bits),
        }
    }
}

impl Plant {
    /// The same plant integrated by the reference RK4 ([`Integrator::FixedRk4`]) in substeps of h/`divisor`,
    /// h being the default substep limit of [`substep_limit_s`](Self::substep_limit_s): the accuracy
    /// reference of the tests, the benchmark and `examples/step_cost.rs`.
    pub fn reference(params: &PlantParameters, divisor: f64) -> Result<Plant, ParameterError> {
        let h = Plant::new(params.clone())?.substep_limit_s();
        let mut plant = Plant::new(PlantParameters {
            max_substep_s: h / divisor,
            ..params.clone()
        })?;
        // What set_solver_settings does, for settings that are valid by construction.
        plant.solver = SolverSettings {
            integrator: Integrator::FixedRk4,
            ..SolverSettings::default()
        };
        plant.step_control = StepControl::default();
        plant.stiff = None;
        plant.end_rate = None;
        Ok(plant)
    }

    /// The arm at rest at `initial_angles_rad`, in static equilibrium.
    ///
    /// Each axis gets the one spool position x (valve voltage u = u_w + 5 V·x) whose leak-and-flow
    /// equilibrium pressures hold the gravity torque there: for a chamber at rest, Ṗ = 0 fixes P(x) between
    /// atmosphere and supply (with symmetric leakage, x = 0 gives the co-contraction base pressure of both
    /// muscles, about 5.4 bar absolute); x is then found by bisection so that r(F_a − F_b) (axis 1:
    /// r(F_a − F_spring)) equals the gravity torque. Holding [`holding_valve_inputs`](Self::holding_valve_inputs)
    /// keeps the arm exactly at rest. With zero leakage a centred valve seals both chambers, so the initial
    /// pressures are a base of half the supply gauge pressure plus ± the differential that holds gravity
    /// (axis 1: the pressure that balances spring and gravity), and the holding input is u_w.
    pub fn new(params: PlantParameters) -> Result<Plant, ParameterError> {
        params.validate()?;
        let disturbances = Disturbances::new(&params);
        let m = model_with_drift(&params, &disturbances);
        let q0 = disturbances.initial_angles_rad(&params);
        let gravity = crate::dynamics::gravity_torques(&q0, &m.masses);
        let mut state = State {
            angle: q0,
            velocity: [0.0; AXES],
            pressure_a: [m.atmosphere_pa; AXES],
            pressure_b: [m.atmosphere_pa; AXES],
            spool: [0.0; AXES],
            hysteresis_a: [0.0; AXES],
            hysteresis_b: [0.0; AXES],
        };
        let mut holding_valve_u = [params.valve_centre_voltage; AXES];
        for i in 0..AXES {
            let (spool, pa, pb) = equilibrium_axis(&m, &params, &state, i, gravity[i])?;
            state.spool[i] = spool;
            state.pressure_a[i] = pa;
            state.pressure_b[i] = pb;
            holding_valve_u[i] = params.valve_centre_voltage + 5.0 * spool;
        }
        let mut disturbances = disturbances;
        let holding_valve_u = disturbances.hold(&params, holding_valve_u);
        let substep_limit_s = StiffnessBound::of(&params)
            .stable_step_s()
            .min(params.max_substep_s);
        let mut plant = Plant {
            rng: SplitMix64::new(params.noise_seed),
            params,
            time: 0.0,
            state,
            sensor_pressure_a: [0.0; AXES],
            sensor_pressure_b: [0.0; AXES],
            sensor_angle: [0.0; AXES],
            holding_valve_u,
            substep_limit_s,
            solver: SolverSettings::default(),
            step_control: StepControl::default(),
            stiff: None,
            external_torque_n_m: [0.0; AXES],
            disturbances,
            sampled: None,
            model: Some(m),
            stats: IntegratorStats::default(),
            end_rate: None,
        };
        plant.sample_sensors();
        Ok(plant)
    }

    /// The parameters the plant was built with (or last tuned to).
    pub fn parameters(&self) -> &PlantParameters {
        &self.params
    }

    /// Change a tunable (non-structural) parameter during the simulation, by its `describe()` name.
    /// Structural parameters are refused; on error nothing changes.
    pub fn set_parameter(&mut self, name: &str, value: f64) -> Result<(), ParameterError> {
        match PlantParameters::is_structural(name) {
            None => {
                return Err(ParameterError::Unknown {
                    name: name.to_string(),
                });
            }
            Some(true) => {
                return Err(ParameterError::Structural {
                    name: name.to_string(),
                });
            }
            Some(false) => {}
        }
        let mut params = self.params.clone();
        params.set(name, value)?;
        params.validate()?;
        self.substep_limit_s = StiffnessBound::of(&params)
            .stable_step_s()
            .min(params.max_substep_s);
        self.params = params;
        self.parameters_changed();
        Ok(())
    }

    /// Rebuilds what is derived from the parameters (the equations' constants) and drops the cached
    /// first stage of the next step. To be called after any change of `params` (e.g. a disturbance that
    /// moves the supply pressure once per `advance`).
    fn parameters_changed(&mut self) {
        self.model = Some(model_with_drift(&self.params, &self.disturbances));
        self.stiff = None;
        self.end_rate = None;
    }

    /// The integrator and its tolerances.
    pub fn solver_settings(&self) -> &SolverSettings {
        &self.solver
    }

    /// Choose the integrator and its tolerances (e.g. [`Integrator::FixedRk4`] as a reference). Invalid
    /// settings are refused with nothing changed. The step controller's memory is cleared.
    pub fn set_solver_settings(&mut self, settings: SolverSettings) -> Result<(), PlantError> {
        settings.validate()?;
        self.solver = settings;
        self.step_control = StepControl::default();
        self.stiff = None;
        self.end_rate = None;
        Ok(())
    }

    /// Work counters of the adaptive integrator (evaluations, accepted and rejected steps) since the plant
    /// was built or restored.
    pub fn integrator_stats(&self) -> IntegratorStats {
        self.stats
    }

    /// The step-size controller's memory (the step it proposes next, the last error norm).
    pub fn step_control(&self) -> StepControl {
        self.step_control
    }

    /// Set the external joint torque, N·m per axis (a disturbance acting on the joints, added to the
    /// muscle, friction and end-stop torques). It acts from the next [`advance`](Self::advance) on, constant
    /// over each call, until it is set again; zero by default. A non-finite value is refused with nothing
    /// changed.
    pub fn set_external_torque(&mut self, torque_n_m: [f64; AXES]) -> Result<(), PlantError> {
        if let Some(axis) = torque_n_m.iter().position(|t| !t.is_finite()) {
            return Err(PlantError::NonFiniteTorque {
                axis: axis + 1,
                value: torque_n_m[axis],
            });
        }
        if torque_n_m.map(f64::to_bits) != self.external_torque_n_m.map(f64::to_bits) {
            self.end_rate = None;
        }
        self.external_torque_n_m = torque_n_m;
        Ok(())
    }

    /// The external joint torque in effect, N·m.
    pub fn external_torque(&self) -> [f64; AXES] {
        self.external_torque_n_m
    }

    /// The model constants (cached; rebuilt after deserialization).
    fn model(&self) -> Model {
        self.model
            .unwrap_or_else(|| model_with_drift(&self.params, &self.disturbances))
    }

    /// The state of the non-repeatable disturbances (wearer's torque, drift, ...).
    pub fn disturbances(&self) -> &Disturbances {
        &self.disturbances
    }

    /// The valve voltages that hold the initial state at rest (computed by [`new`](Self::new)), V.
    pub fn holding_valve_inputs(&self) -> [f64; AXES] {
        self.holding_valve_u
    }

    /// The substep of the reference integrator [`Integrator::FixedRk4`], s (at most `max_substep_s`, and
    /// within the RK4 stability bound of [`StiffnessBound`]). The adaptive integrator chooses its own.
    pub fn substep_limit_s(&self) -> f64 {
        self.substep_limit_s
    }

    /// Advance by `dt` seconds with the valve voltages `valve_u` held constant (zero-order hold).
    ///
    /// Voltages are clamped to 0..10 V by the valve (its input stage saturates); a non-finite voltage or a
    /// `dt` that is not finite and positive is refused with nothing changed. The spool lag is solved exactly
    /// and the rest of the state by the error-controlled Dormand-Prince 5(4) pair, or by the Rosenbrock-W
    /// method ROS34PW2 while a joint rests in an end stop (README "Integrator"), or
    /// by the reference RK4 in substeps of [`substep_limit_s`](Self::substep_limit_s) when
    /// [`Integrator::FixedRk4`] is chosen. The external torque of
    /// [`set_external_torque`](Self::set_external_torque) acts throughout. Deterministic: the same state
    /// and inputs give the same result bit for bit. On an error the state is left as before the call.
    pub fn advance(&mut self, valve_u: [f64; AXES], dt: f64) -> Result<(), PlantError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(PlantError::InvalidStep { dt });
        }
        if let Some(axis) = valve_u.iter().position(|u| !u.is_finite()) {
            return Err(PlantError::NonFiniteInput {
                axis: axis + 1,
                value: valve_u[axis],
            });
        }
        // The disturbances held over this call (README "Disturbances"); all off: the inputs unchanged.
        let mut disturbances = self.disturbances;
        let (held, varying) = disturbances.step_varying(&self.params, valve_u, self.time, dt);
        // With the drift on, the constants are those of the undrifted parameters and the drift is an
        // offset of the right-hand side (`Model::with_offsets`), as the ripple and the wearer's torque.
        let drifting = disturbances.drifted_parameters(&self.params).is_some();
        let reusable = varying.is_none();
        let model = match self.model {
            Some(m) if !drifting => m,
            _ if drifting => Model::new(&self.params),
            _ => *self.model.insert(Model::new(&self.params)),
        };
        let mut m = model;
        let base = m.drift_base();
        m.supply_pa += held.supply_offset_pa;
        let varying = varying.as_ref().map(|v| (v, base));
        // The wearer's torque: followed through the call by the right-hand side when it varies
        // (`Varying`), else the held value (0 when off).
        let wearer = if varying.is_some() {
            [0.0; AXES]
        } else {
            held.interaction_torque_n_m
        };
        let external: [f64; AXES] =
            std::array::from_fn(|i| self.external_torque_n_m[i] + wearer[i]);
        let spool = SpoolLag {
            start: self.state.spool,
            set_point: held
                .valve_u
                .map(|u| spool_set_point(u, self.params.valve_centre_voltage)),
            time_constant_s: m.valve_time_constant_s,
        };
        let y = self.state.vector();
        let key = RateKey::of(&m, &external);
        let start_rate = self
            .end_rate
            .as_ref()
            .filter(|(_, k)| reusable && *k == key)
            .map(|(rate, _)| rate);
        let mut stiff = None;
        let (y, spool_end, control, end_rate) = match self.solver.integrator {
            Integrator::Adaptive if m.in_contact(&y) && self.step_control.wants_stiff() => {
                // A joint rests in an end stop at the start of the call and the steps are long (not a
                // strike): linearly implicit steps with the kept Jacobian (README "Integrator").
                let mut control = self.step_control;
                self.stats.stiff_calls += 1;
                // Taken, not cloned (a Jacobian and its LU, 9 kB); put back as it was on an error.
                stiff = self.stiff.take();
                let result = advance_stiff(
                    &m,
                    &self.solver,
                    (&mut control, &mut self.stats, &mut stiff),
                    &y,
                    start_rate,
                    &HeldInputs {
                        spool,
                        external_n_m: external,
                        varying,
                    },
                    dt,
                );
                let y = match result {
                    Ok(y) => y,
                    Err(step_s) => {
                        self.stiff = stiff;
                        return Err(PlantError::StepSizeUnderflow {
                            time: self.time,
                            step_s,
                        });
                    }
                };
                control.after_stiff();
                (y, spool.at(dt), control, None)
            }
            Integrator::Adaptive => {
                let mut control = self.step_control;
                control.after_explicit(m.in_contact(&y));
                let (y, rate) = advance_adaptive(
                    &m,
                    &self.solver,
                    (&mut control, &mut self.stats),
                    &y,
                    start_rate,
                    &HeldInputs {
                        spool,
                        external_n_m: external,
                        varying,
                    },
                    dt,
                )
                .map_err(|step_s| PlantError::StepSizeUnderflow {
                    time: self.time,
                    step_s,
                })?;
                (y, spool.at(dt), control, reusable.then_some((rate, key)))
            }
            Integrator::FixedRk4 => {
                let steps = (dt / self.substep_limit_s).ceil().max(1.0);
                if steps > 1.0e9 {
                    return Err(PlantError::StepTooLong {
                        dt,
                        max: 1.0e9 * self.substep_limit_s,
                    });
                }
                let inputs = HeldInputs {
                    spool,
                    external_n_m: external,
                    varying,
                };
                let (y, spool_end) = advance_fixed_rk4(&m, &y, &inputs, dt, steps as u64);
                (y, spool_end, self.step_control, None)
            }
        };
        let s = State::from_vector(&y, spool_end);
        if !s.is_finite() {
            // (Unreachable for the error-controlled integrators: a step with a non-finite value is
            // rejected. Their memory is kept as it is.)
            self.stiff = stiff;
            return Err(PlantError::Diverged { time: self.time });
        }
        if Disturbances::needs_supply_flow(&self.params) {
            disturbances.record_supply_flow(supply_mass_flow(
                &self.params,
                &model.gas,
                model.supply_pa,
                &s.spool,
                &s.pressure_a,
                &s.pressure_b,
            ));
        }
        self.disturbances = disturbances;
        // Drifting: the constants at the new drift are rebuilt when asked for (`model()`).
        self.model = (!drifting).then_some(model);
        self.state = s;
        self.step_control = control;
        self.stiff = stiff;
        self.end_rate = end_rate;
        self.time += dt;
        self.sample_sensors();
        Ok(())
    }

    fn sample_sensors(&mut self) {
        let atmosphere = self.params.atmospheric_pressure_pa;
        let std = self.params.pressure_noise_std_pa;
        for i in 0..AXES {
            self.sensor_pressure_a[i] = self.state.pressure_a[i];
            self.sensor_pressure_b[i] = if i == 0 {
                atmosphere
            } else {
                self.state.pressure_b[i]
            };
            if self.params.sensor_noise {
                self.sensor_pressure_a[i] += std * self.rng.next_standard_normal();
                if i > 0 {
                    self.sensor_pressure_b[i] += std * self.rng.next_standard_normal();
                }
            }
        }
        // Encoder: the angle it sees (with the coupling jitter when noise is on), quantized to counts.
        for i in 0..AXES {
            let jitter = if self.params.sensor_noise {
                self.params.angle_noise_std_rad * self.rng.next_standard_normal()
            } else {
                0.0
            };
            self.sensor_angle[i] = encoder_reading(
                self.state.angle[i] + jitter,
                self.params.encoder_counts_per_rev,
            );
        }
    }

    /// The outputs at the current time.
    pub fn outputs(&self) -> PlantOutputs {
        let m = self.model();
        let s = &self.state;
        let forces: [AxisForces; AXES] = std::array::from_fn(|i| s.axis_forces(&m, i));
        let tip = forward_kinematics(&s.angle);
        PlantOutputs {
            joint_angle_rad: s.angle,
            joint_velocity_rad_s: s.velocity,
            pressure_a_pa: s.pressure_a,
            pressure_b_pa: std::array::from_fn(|i| {
                if i == 0 {
                    m.atmosphere_pa
                } else {
                    s.pressure_b[i]
                }
            }),
            force_a_n: forces.map(|f| f.a.tension_n),
            force_b_n: forces.map(|f| f.b.tension_n),
            sensor_angle_rad: self.sensor_angle,
            tip_m: [tip.x, tip.y, tip.z],
            sensor_pressure_a_pa: self.sensor_pressure_a,
            sensor_pressure_b_pa: self.sensor_pressure_b,
        }
    }

    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Kinetic plus gravitational energy of the arm (links and loads), J.
    pub fn mechanical_energy(&self) -> f64 {
        let m = self.model();
        kinetic_energy(&self.state.angle, &self.state.velocity, &m.masses)
            + potential_energy(&self.state.angle, &m.masses)
    }

    /// Energy stored in the elastic elements, J: the gas of each chamber along its polytrope
    /// (U = PV/(α−1) + P_atm V, so that −dU/dV = P − P_atm), the axis-1 spring, the muscles' passive stretch
    /// and the end stops. With sealed chambers and no hysteresis, `mechanical_energy() + stored_energy()`
    /// can only fall (friction); the tests check that.
    pub fn stored_energy(&self) -> f64 {
        let m = self.model();
        let p = &self.params;
        let s = &self.state;
        let alpha = p.polytropic_volume;
        let gas = |pressure: f64, volume: f64| {
            let polytrope = if (alpha - 1.0).abs() < 1e-9 {
                -pressure * volume * volume.ln()
            } else {
                pressure * volume / (alpha - 1.0)
            };
            polytrope + m.atmosphere_pa * volume
        };
        let mut energy = 0.0;
        for i in 0..AXES {
            let f = s.axis_forces(&m, i);
            let length = p.muscle_length_m[i];
            let passive =
                |kappa: f64| 0.5 * p.muscle_passive_stiffness_n * length * kappa.min(0.0).powi(2);
            energy += gas(
                s.pressure_a[i],
                chamber_volume(&m.muscle, length, p.muscle_dead_volume_m3, f.a.contraction),
            );
            energy += passive(f.a.contraction);
            if i > 0 {
                energy += gas(
                    s.pressure_b[i],
                    chamber_volume(&m.muscle, length, p.muscle_dead_volume_m3, f.b.contraction),
                );
                energy += passive(f.b.contraction);
            } else {
                let travel = p.pulley_radius_m[0] * (s.angle[0] - p.angle_min_rad[0]);
                energy +=
                    p.spring_preload_n * travel + 0.5 * p.spring_stiffness_n_m * travel * travel;
            }
            let depth = (s.angle[i] - p.angle_max_rad[i])
                .max(p.angle_min_rad[i] - s.angle[i])
                .max(0.0);
            energy += 0.5 * p.end_stop_stiffness_n_m_rad * depth * depth;
        }
        energy
    }
}

#[cfg(test)]
mod tests;
