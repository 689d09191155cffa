//! Non-repeatable disturbances of the real arm (issue 11 item 3): what makes one trial differ from the
//! next on the rig, and so what sets the real arm's learning floor. Each is a parameter of the plant's
//! table, seeded (`disturbance.seed`), and **off** in the default (datasheet) set; with all of them off the
//! plant computes exactly the bits it computed without this module.
//!
//! | disturbance | equation | parameters | source |
//! |---|---|---|---|
//! | valve spool dead band | d = clamp(u, 0, 10) − u_w; D(d) = sign(d)·max(\|d\| − b_i, 0), b_i = s_b,i b | `valve.dead_band` b, V; `axis[i].valve_dead_band_scale` s_b,i (1) | \[E]: the MPYE's spool overlap, different from valve to valve; no spool motion for \|u − u_w\| < b_i |
//! | valve hysteresis (play) | y_k = clamp(y_{k−1}, D − w/2, D + w/2); u_eff = u_w + y_k | `valve.hysteresis` w, V (loop width) | \[E]: the MPYE datasheet's hysteresis (≤ 0.4 % FS) and a worn spool |
//! | supply ripple and droop | P_s,k = P_s + A sin(2π f t_k + φ) − R ṁ_{k−1}, clamped to [P_atm, P_s + A] | `supply.ripple_amplitude` A, `supply.ripple_frequency` f, `supply.droop_resistance` R; φ seeded | \[E]: compressor and regulator ripple, line resistance; ṁ_{k−1} is the supply mass flow at the end of the previous `advance` |
//! | drift of the muscles | x_{k+1} = x_k e^{−T/τ} + σ √(1 − e^{−2T/τ}) ξ_k (Ornstein-Uhlenbeck, exact) at knots T = τ/8 apart, a smooth band-limited path between them (`smooth`), started from its stationary law | `drift.temperature_std` σ_T (K), `drift.contraction_std` σ_κ, `drift.time_constant` τ | \[E]: warm-up of the air and muscles (the gas temperature T + x_T) and creep of the rest contraction (κ_mid,i + x_κ,i, per axis) between trials |
//! | the wearer's arm | the same process per axis i with τ = 1/(2π f_c) and σ_i = s_τ,i σ_τ, started at rest (zero torque), a smooth function of time (`smooth`) | `wearer.torque_std` σ_τ (N·m), `wearer.bandwidth` f_c (Hz), `axis[i].wearer_torque_scale` s_τ,i (1) | \[E]: a relaxed human arm resists and helps at 0.1-1 Hz, a few N·m, more at some joints than at others |
//! | valve-to-valve spread (repeatable, per axis) | C_max,i = s_v,i C_max, C_leak,i = s_v,i C_leak in every path of valve i (ISO 6358, Eq. 34-35 as replaced in `pneumatics`) | `axis[i].valve_flow_scale` s_v,i (1) | \[E]: valves of one type differ by ±10-20 % in flow, tubing length and fittings by more |
//! | start-of-trial reset error | q₀,i + σ_q ξ_i at instantiate/reset, clamped inside the joint limits | `reset.angle_error_std` σ_q (rad) | \[E]: the arm is never put back exactly where it was |
//!
//! The valve disturbances and the supply's ripple and droop are applied once per
//! [`Plant::advance`](crate::Plant::advance) call (held over the call; the ripple is deterministic and
//! followed continuously it drives the chambers' stiff laminar mode near the supply pressure, which the
//! explicit steps resolve less accurately: tried, 2·10⁻⁶ rad from the reference on the valve step);
//! the drift and the wearer's torque are smooth functions of time that the right-hand side evaluates
//! where the integrator asks ([`Varying`]; issue 19 item 5: held per call, their jumps cost 40
//! right-hand sides per 10 ms instead of 7). Model Exchange samples them
//! at its sample instants and holds them ([`Disturbances::step`]). The state is kept here and saved
//! with the plant, so an FMU state restores it bit for bit. Each disturbance draws from its own stream
//! of the seed, so switching one on or off leaves the others' sequences as they were, and the knot
//! processes draw per knot, not per call: the paths do not depend on the communication step.

use serde::{Deserialize, Serialize};

use crate::pneumatics::{GasConstants, valve_mass_flow, valve_path_conductances};
use crate::sensors::SplitMix64;
use crate::{AXES, PlantParameters};

mod smooth;
use smooth::window_at;
pub use smooth::{KNOTS_PER_CORRELATION_TIME, KnotNoise, Window};

/// Stream constants: each disturbance's generator is seeded with `seed ^ STREAM[k]`.
const STREAM_RESET: u64 = 0x5245_5345_5445_5252; // "RESETERR"
const STREAM_RIPPLE: u64 = 0x5249_5050_4C45_5048; // "RIPPLEPH"
const STREAM_DRIFT: u64 = 0x4452_4946_5453_5452; // "DRIFTSTR"
const STREAM_WEARER: u64 = 0x5745_4152_4552_5451; // "WEARERTQ"

/// The disturbance parameters of a [`PlantParameters`] (a view, for readability).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Levels {
    dead_band_v: f64,
    hysteresis_v: f64,
    ripple_pa: f64,
    droop_pa_s_kg: f64,
    temperature_std_k: f64,
    contraction_std: f64,
    wearer_std_n_m: f64,
}

impl Levels {
    fn of(p: &PlantParameters) -> Levels {
        Levels {
            dead_band_v: p.valve_dead_band_v,
            hysteresis_v: p.valve_hysteresis_v,
            ripple_pa: p.supply_ripple_amplitude_pa,
            droop_pa_s_kg: p.supply_droop_resistance_pa_s_kg,
            temperature_std_k: p.drift_temperature_std_k,
            contraction_std: p.drift_contraction_std,
            wearer_std_n_m: p.wearer_torque_std_n_m,
        }
    }

    fn valve(&self) -> bool {
        self.dead_band_v > 0.0 || self.hysteresis_v > 0.0
    }

    fn supply(&self) -> bool {
        self.ripple_pa > 0.0 || self.droop_pa_s_kg > 0.0
    }

    fn drift(&self) -> bool {
        self.temperature_std_k > 0.0 || self.contraction_std > 0.0
    }
}

/// What the disturbances hold over one `advance` call (or, in Model Exchange, over one sample
/// period).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Held {
    /// The valve commands the spools follow, V (the commands themselves when the valve disturbances are
    /// off).
    pub valve_u: [f64; AXES],
    /// Added to the absolute supply pressure, Pa (0 when off).
    pub supply_offset_pa: f64,
    /// The wearer's interaction torque, N·m per axis (0 when off).
    pub interaction_torque_n_m: [f64; AXES],
}

/// The state of every disturbance (saved with the plant).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Disturbances {
    /// Output of the valve play operator, y = u_eff − u_w, V.
    play_v: [f64; AXES],
    /// Supply mass flow at the end of the last `advance`, kg/s.
    supply_flow_kg_s: f64,
    /// Phase φ of the supply ripple, rad.
    ripple_phase_rad: f64,
    /// Drift of the gas temperature at the start of the last step, K.
    drift_temperature_k: f64,
    /// Drift of the rest contraction of each axis at the start of the last step.
    drift_contraction: [f64; AXES],
    /// The wearer's torque at the start of the last step, N·m.
    wearer_torque_n_m: [f64; AXES],
    /// Offset of the initial angles drawn at instantiate/reset, rad.
    reset_offset_rad: [f64; AXES],
    /// The drift's unit-variance knot process: channel 0 the gas temperature, 1-4 the contractions.
    drift_noise: KnotNoise,
    /// The wearer's unit-variance knot process, one channel per axis.
    wearer_noise: KnotNoise,
}

/// The disturbances that vary within an `advance` call, as smooth functions of the time since its start
/// (issue 19 item 5; `smooth`): evaluated by the right-hand side ([`Varying::at`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Varying {
    /// Plant time at the start of the call, s.
    t0_s: f64,
    /// σ_τ s_τ,i per axis, N·m, and the windows covering the call (empty: the wearer off).
    wearer_std_n_m: [f64; AXES],
    wearer: Vec<Window>,
    /// σ_T (K) and σ_κ, and the windows covering the call (empty: the drift off).
    drift_std: (f64, f64),
    drift: Vec<Window>,
}

/// What the varying disturbances add at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Offsets {
    /// Added to the joint torques, N·m.
    pub torque_n_m: [f64; AXES],
    /// The drift of the gas temperature (K) and of the rest contractions (None: off).
    pub drift: Option<(f64, [f64; AXES])>,
}

impl Varying {
    /// The offsets at `t` seconds after the start of the call.
    pub fn at(&self, t: f64) -> Offsets {
        let time = self.t0_s + t;
        let mut torque_n_m = [0.0; AXES];
        if !self.wearer.is_empty() {
            let x = window_at(&self.wearer, time).value(time);
            torque_n_m = std::array::from_fn(|i| self.wearer_std_n_m[i] * x[i]);
        }
        let drift = (!self.drift.is_empty()).then(|| {
            let x = window_at(&self.drift, time).value(time);
            let (temperature, contraction) = self.drift_std;
            (
                temperature * x[0],
                std::array::from_fn(|i| contraction * x[1 + i]),
            )
        });
        Offsets { torque_n_m, drift }
    }

    /// The knot instants inside (0, dt) after the start of the call, s: the path's second derivative
    /// jumps there, so the integrator ends a step on each.
    pub fn knots_within(&self, dt: f64) -> impl Iterator<Item = f64> + '_ {
        self.wearer
            .iter()
            .chain(&self.drift)
            .map(move |w| w.start_s - self.t0_s)
            .filter(move |&t| t > 0.0 && t < dt)
    }
}

impl Disturbances {
    /// A restored state's disturbances within physical limits (`plant/restore.rs`), naming the
    /// value and the limit.
    pub(crate) fn check_restored(&self) -> Result<(), crate::PlantError> {
        let pi = std::f64::consts::PI;
        let mut values = vec![
            ("supply_flow_kg_s", self.supply_flow_kg_s, -1e3, 1e3),
            ("ripple_phase_rad", self.ripple_phase_rad, -1e12, 1e12),
            (
                "drift_temperature_k",
                self.drift_temperature_k,
                -200.0,
                200.0,
            ),
        ];
        for i in 0..AXES {
            values.push(("play_v", self.play_v[i], -10.0, 10.0));
            values.push(("drift_contraction", self.drift_contraction[i], -1.0, 1.0));
            values.push(("wearer_torque_n_m", self.wearer_torque_n_m[i], -1e4, 1e4));
            values.push(("reset_offset_rad", self.reset_offset_rad[i], -pi, pi));
        }
        for x in self.drift_noise.values().chain(self.wearer_noise.values()) {
            values.push(("knot", x, -1e3, 1e3));
        }
        for noise in [&self.drift_noise, &self.wearer_noise] {
            let (start_s, period_s) = noise.timing();
            values.push(("knot window start", start_s, -1e15, 1e15));
            values.push(("knot period", period_s, 1e-6, 1e7));
        }
        match values
            .into_iter()
            .find(|(_, v, lo, hi)| !(v.is_finite() && v >= lo && v <= hi))
        {
            None => Ok(()),
            Some((name, value, lo, hi)) => Err(crate::PlantError::ImplausibleState {
                what: format!("disturbance {name}"),
                value,
                limit: format!("outside [{}, {}]", crate::readable(lo), crate::readable(hi)),
            }),
        }
    }
}

/// τ = 1/(2π f_c) of the wearer's torque, s.
fn wearer_time_constant_s(p: &PlantParameters) -> f64 {
    1.0 / (std::f64::consts::TAU * p.wearer_bandwidth_hz)
}

/// The dead zone of the spool: D(d) = sign(d)·max(|d| − b, 0), V.
pub fn dead_zone(offset_v: f64, band_v: f64) -> f64 {
    offset_v.signum() * (offset_v.abs() - band_v).max(0.0)
}

/// The play (backlash) operator of width `width_v`: the output follows the input only once it is more
/// than w/2 away, V.
pub fn play(previous_v: f64, input_v: f64, width_v: f64) -> f64 {
    previous_v.clamp(input_v - 0.5 * width_v, input_v + 0.5 * width_v)
}

/// The mass flow the supply delivers into the chambers at these spool positions and pressures, kg/s
/// (the filling paths only; leakage included; flow back into the supply is not counted).
pub fn supply_mass_flow(
    p: &PlantParameters,
    gas: &GasConstants,
    supply_pa: f64,
    spool: &[f64; AXES],
    pressure_a_pa: &[f64; AXES],
    pressure_b_pa: &[f64; AXES],
) -> f64 {
    (0..AXES)
        .map(|i| {
            let (fill_a, fill_b) = valve_path_conductances(
                spool[i],
                p.valve_sonic_conductance * p.valve_flow_scale[i],
                p.valve_leakage_conductance * p.valve_flow_scale[i],
            );
            let into_a = valve_mass_flow(fill_a, supply_pa, pressure_a_pa[i], gas).max(0.0);
            let into_b = if i == 0 {
                0.0
            } else {
                valve_mass_flow(fill_b, supply_pa, pressure_b_pa[i], gas).max(0.0)
            };
            into_a + into_b
        })
        .sum()
}

impl Disturbances {
    /// The disturbances at instantiate/reset: the reset error and the ripple phase drawn, the drift
    /// started from its stationary law, the wearer at rest (zero torque).
    pub fn new(p: &PlantParameters) -> Disturbances {
        let seed = p.disturbance_seed;
        let mut reset = SplitMix64::new(seed ^ STREAM_RESET);
        let reset_offset_rad =
            std::array::from_fn(|_| p.reset_angle_error_std_rad * reset.next_standard_normal());
        let ripple_phase_rad =
            std::f64::consts::TAU * SplitMix64::new(seed ^ STREAM_RIPPLE).next_open01();
        let drift_noise = KnotNoise::new(
            1 + AXES,
            p.drift_time_constant_s,
            0.0,
            true,
            SplitMix64::new(seed ^ STREAM_DRIFT),
        );
        let wearer_noise = KnotNoise::new(
            AXES,
            wearer_time_constant_s(p),
            0.0,
            false,
            SplitMix64::new(seed ^ STREAM_WEARER),
        );
        let mut disturbances = Disturbances {
            play_v: [0.0; AXES],
            supply_flow_kg_s: 0.0,
            ripple_phase_rad,
            drift_temperature_k: 0.0,
            drift_contraction: [0.0; AXES],
            wearer_torque_n_m: [0.0; AXES],
            reset_offset_rad,
            drift_noise,
            wearer_noise,
        };
        disturbances.sample_processes(p, 0.0);
        disturbances
    }

    /// The drift and the wearer's torque at `time_s` (the knot processes moved on to it), kept as the
    /// values of this step.
    fn sample_processes(&mut self, p: &PlantParameters, time_s: f64) {
        let levels = Levels::of(p);
        if levels.drift() {
            self.drift_noise.advance_to(time_s, p.drift_time_constant_s);
            let x = self.drift_noise.window().value(time_s);
            self.drift_temperature_k = p.drift_temperature_std_k * x[0];
            self.drift_contraction = std::array::from_fn(|i| p.drift_contraction_std * x[1 + i]);
        }
        if levels.wearer_std_n_m > 0.0 {
            self.wearer_noise
                .advance_to(time_s, wearer_time_constant_s(p));
            let x = self.wearer_noise.window().value(time_s);
            self.wearer_torque_n_m =
                std::array::from_fn(|i| p.wearer_torque_std_n_m * p.wearer_torque_scale[i] * x[i]);
        }
    }

    /// [`step`](Self::step) for Co-Simulation: also the drift and the wearer's torque over the whole
    /// call as smooth functions of time (None: both off, everything held).
    pub fn step_varying(
        &mut self,
        p: &PlantParameters,
        valve_u: [f64; AXES],
        time_s: f64,
        dt: f64,
    ) -> (Held, Option<Varying>) {
        let held = self.step(p, valve_u, time_s, dt);
        let levels = Levels::of(p);
        if !(levels.drift() || levels.wearer_std_n_m > 0.0) {
            return (held, None);
        }
        let mut varying = Varying {
            t0_s: time_s,
            wearer_std_n_m: std::array::from_fn(|i| {
                p.wearer_torque_std_n_m * p.wearer_torque_scale[i]
            }),
            wearer: Vec::new(),
            drift_std: (p.drift_temperature_std_k, p.drift_contraction_std),
            drift: Vec::new(),
        };
        if levels.wearer_std_n_m > 0.0 {
            self.wearer_noise
                .cover(time_s, dt, wearer_time_constant_s(p), &mut varying.wearer);
        }
        if levels.drift() {
            self.drift_noise
                .cover(time_s, dt, p.drift_time_constant_s, &mut varying.drift);
        }
        (held, Some(varying))
    }

    /// The initial angles with the reset error: q₀ + offset, kept inside the joint limits, rad (exactly
    /// `initial_angles_rad` when `reset.angle_error_std` = 0).
    pub fn initial_angles_rad(&self, p: &PlantParameters) -> [f64; AXES] {
        std::array::from_fn(|i| {
            let q0 = p.initial_angles_rad[i];
            if p.reset_angle_error_std_rad == 0.0 {
                q0
            } else {
                (q0 + self.reset_offset_rad[i]).clamp(p.angle_min_rad[i], p.angle_max_rad[i])
            }
        })
    }

    /// The command that makes the spools follow `effective_u` (the inverse of the dead zone), and the
    /// play state that holds it; used for the holding inputs of the initial equilibrium.
    pub fn hold(&mut self, p: &PlantParameters, effective_u: [f64; AXES]) -> [f64; AXES] {
        if !Levels::of(p).valve() {
            return effective_u;
        }
        let centre = p.valve_centre_voltage;
        std::array::from_fn(|i| {
            let y = effective_u[i] - centre;
            self.play_v[i] = y;
            if y == 0.0 {
                centre
            } else {
                centre + y.signum() * (y.abs() + p.valve_dead_band_v * p.valve_dead_band_scale[i])
            }
        })
    }

    /// Advances the disturbance state over one `advance(valve_u, dt)` starting at `time_s`, and returns
    /// what is held over it: the valve and droop disturbances, and the ripple, drift and wearer's torque
    /// at `time_s` (Model Exchange holds these over its sample period; Co-Simulation follows them
    /// through the call, [`step_varying`](Self::step_varying)). `dt` is not used: the processes move by
    /// time, not by calls. Call it on a copy and keep the copy only if the step succeeds.
    pub fn step(
        &mut self,
        p: &PlantParameters,
        valve_u: [f64; AXES],
        time_s: f64,
        _dt: f64,
    ) -> Held {
        let levels = Levels::of(p);
        let mut held = Held {
            valve_u,
            supply_offset_pa: 0.0,
            interaction_torque_n_m: [0.0; AXES],
        };
        if levels.valve() {
            let centre = p.valve_centre_voltage;
            for (i, u) in held.valve_u.iter_mut().enumerate() {
                let band = p.valve_dead_band_v * p.valve_dead_band_scale[i];
                let input = dead_zone(u.clamp(0.0, 10.0) - centre, band);
                self.play_v[i] = play(self.play_v[i], input, p.valve_hysteresis_v);
                *u = centre + self.play_v[i];
            }
        }
        if levels.supply() {
            let ripple = p.supply_ripple_amplitude_pa
                * (std::f64::consts::TAU * p.supply_ripple_frequency_hz * time_s
                    + self.ripple_phase_rad)
                    .sin();
            let droop = p.supply_droop_resistance_pa_s_kg * self.supply_flow_kg_s;
            // The absolute supply stays between atmosphere and its ripple crest.
            held.supply_offset_pa =
                (ripple - droop).clamp(-p.supply_pressure_pa, p.supply_ripple_amplitude_pa);
        }
        self.sample_processes(p, time_s);
        if levels.wearer_std_n_m > 0.0 {
            held.interaction_torque_n_m = self.wearer_torque_n_m;
        }
        held
    }

    /// Whether any disturbance is on (all off: [`Disturbances::step`] returns the inputs unchanged).
    pub fn any_on(p: &PlantParameters) -> bool {
        let levels = Levels::of(p);
        levels.valve() || levels.supply() || levels.drift() || levels.wearer_std_n_m > 0.0
    }

    /// Whether the valve disturbances (dead band, play) shape the commands the spools follow.
    pub fn shapes_valve(p: &PlantParameters) -> bool {
        Levels::of(p).valve()
    }

    /// Records the supply mass flow at the end of a step (the droop of the next step), kg/s.
    pub fn record_supply_flow(&mut self, flow_kg_s: f64) {
        self.supply_flow_kg_s = flow_kg_s;
    }

    /// Whether the supply needs the flow of each step (droop on).
    pub fn needs_supply_flow(p: &PlantParameters) -> bool {
        p.supply_droop_resistance_pa_s_kg > 0.0
    }

    /// The parameters the equations use while the muscles drift (gas temperature and rest contractions
    /// moved, kept inside their table ranges), or `None` when the drift is off.
    pub fn drifted_parameters(&self, p: &PlantParameters) -> Option<PlantParameters> {
        if !Levels::of(p).drift() {
            return None;
        }
        let mut drifted = p.clone();
        drifted.gas_temperature_k =
            (p.gas_temperature_k + self.drift_temperature_k).clamp(250.0, 350.0);
        for i in 0..AXES {
            drifted.mid_range_contraction[i] =
                (p.mid_range_contraction[i] + self.drift_contraction[i]).clamp(0.0, 0.25);
        }
        Some(drifted)
    }

    /// The wearer's torque in effect, N·m.
    pub fn interaction_torque_n_m(&self) -> [f64; AXES] {
        self.wearer_torque_n_m
    }

    /// The drift of the gas temperature (K) and of the rest contractions.
    pub fn drift(&self) -> (f64, [f64; AXES]) {
        (self.drift_temperature_k, self.drift_contraction)
    }
}

#[cfg(test)]
mod tests;
