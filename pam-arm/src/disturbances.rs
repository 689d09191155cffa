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
//! | drift of the muscles | x_{k+1} = x_k e^{−Δt/τ} + σ √(1 − e^{−2Δt/τ}) ξ_k (Ornstein-Uhlenbeck, exact), started from its stationary law | `drift.temperature_std` σ_T (K), `drift.contraction_std` σ_κ, `drift.time_constant` τ | \[E]: warm-up of the air and muscles (the gas temperature T + x_T) and creep of the rest contraction (κ_mid,i + x_κ,i, per axis) between trials |
//! | the wearer's arm | τ_i,k+1 = τ_i,k e^{−2π f_c Δt} + s_τ,i σ_τ √(1 − e^{−4π f_c Δt}) ξ_k per axis i, held over each `advance` | `wearer.torque_std` σ_τ (N·m), `wearer.bandwidth` f_c (Hz), `axis[i].wearer_torque_scale` s_τ,i (1) | \[E]: a relaxed human arm resists and helps at 0.1-1 Hz, a few N·m, more at some joints than at others |
//! | valve-to-valve spread (repeatable, per axis) | C_max,i = s_v,i C_max, C_leak,i = s_v,i C_leak in every path of valve i (ISO 6358, Eq. 34-35 as replaced in `pneumatics`) | `axis[i].valve_flow_scale` s_v,i (1) | \[E]: valves of one type differ by ±10-20 % in flow, tubing length and fittings by more |
//! | start-of-trial reset error | q₀,i + σ_q ξ_i at instantiate/reset, clamped inside the joint limits | `reset.angle_error_std` σ_q (rad) | \[E]: the arm is never put back exactly where it was |
//!
//! Everything is applied once per [`Plant::advance`](crate::Plant::advance) call (piecewise constant over
//! the call) from a state kept here and saved with the plant, so an FMU state restores it bit for bit.
//! Each disturbance draws from its own stream of the seed, so switching one on or off leaves the others'
//! sequences as they were.

use serde::{Deserialize, Serialize};

use crate::pneumatics::{GasConstants, valve_mass_flow, valve_path_conductances};
use crate::sensors::SplitMix64;
use crate::{AXES, PlantParameters};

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
    /// Drift of the gas temperature, K.
    drift_temperature_k: f64,
    /// Drift of the rest contraction of each axis.
    drift_contraction: [f64; AXES],
    /// The wearer's torque in effect, N·m.
    wearer_torque_n_m: [f64; AXES],
    /// Offset of the initial angles drawn at instantiate/reset, rad.
    reset_offset_rad: [f64; AXES],
    drift_rng: SplitMix64,
    wearer_rng: SplitMix64,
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

/// x e^{−Δt/τ} + σ √(1 − e^{−2Δt/τ}) ξ: one exact step of an Ornstein-Uhlenbeck process of stationary
/// standard deviation σ and correlation time τ.
fn ornstein_uhlenbeck(
    x: f64,
    std: f64,
    time_constant_s: f64,
    dt: f64,
    rng: &mut SplitMix64,
) -> f64 {
    let decay = (-dt / time_constant_s).exp();
    x * decay + std * (1.0 - decay * decay).sqrt() * rng.next_standard_normal()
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
        let mut drift_rng = SplitMix64::new(seed ^ STREAM_DRIFT);
        let mut drift_temperature_k = 0.0;
        let mut drift_contraction = [0.0; AXES];
        if Levels::of(p).drift() {
            drift_temperature_k = p.drift_temperature_std_k * drift_rng.next_standard_normal();
            drift_contraction =
                std::array::from_fn(|_| p.drift_contraction_std * drift_rng.next_standard_normal());
        }
        Disturbances {
            play_v: [0.0; AXES],
            supply_flow_kg_s: 0.0,
            ripple_phase_rad,
            drift_temperature_k,
            drift_contraction,
            wearer_torque_n_m: [0.0; AXES],
            reset_offset_rad,
            drift_rng,
            wearer_rng: SplitMix64::new(seed ^ STREAM_WEARER),
        }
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
    /// what is held over it. Call it on a copy and keep the copy only if the step succeeds.
    pub fn step(
        &mut self,
        p: &PlantParameters,
        valve_u: [f64; AXES],
        time_s: f64,
        dt: f64,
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
        if levels.drift() {
            let tau = p.drift_time_constant_s;
            self.drift_temperature_k = ornstein_uhlenbeck(
                self.drift_temperature_k,
                p.drift_temperature_std_k,
                tau,
                dt,
                &mut self.drift_rng,
            );
            for x in &mut self.drift_contraction {
                *x = ornstein_uhlenbeck(*x, p.drift_contraction_std, tau, dt, &mut self.drift_rng);
            }
        }
        if levels.wearer_std_n_m > 0.0 {
            let tau = 1.0 / (std::f64::consts::TAU * p.wearer_bandwidth_hz);
            for (t, scale) in self.wearer_torque_n_m.iter_mut().zip(p.wearer_torque_scale) {
                let std = p.wearer_torque_std_n_m * scale;
                *t = ornstein_uhlenbeck(*t, std, tau, dt, &mut self.wearer_rng);
            }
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
mod tests {
    use super::*;

    fn with(f: impl FnOnce(&mut PlantParameters)) -> PlantParameters {
        let mut p = PlantParameters::default();
        f(&mut p);
        p
    }

    #[test]
    fn all_off_by_default_and_the_commands_pass_untouched() {
        let p = PlantParameters::default();
        let mut d = Disturbances::new(&p);
        let u = [5.3, 4.9, 7.123456789, 0.1];
        let held = d.step(&p, u, 0.0, 0.01);
        assert_eq!(held.valve_u.map(f64::to_bits), u.map(f64::to_bits));
        assert_eq!(held.supply_offset_pa, 0.0);
        assert_eq!(held.interaction_torque_n_m, [0.0; AXES]);
        assert_eq!(d.initial_angles_rad(&p), p.initial_angles_rad);
        assert!(d.drifted_parameters(&p).is_none());
    }

    #[test]
    fn dead_band_no_spool_command_inside_the_band() {
        let p = with(|p| p.valve_dead_band_v = 0.4);
        let mut d = Disturbances::new(&p);
        for u in [5.0, 5.39, 4.61, 5.2, 4.8] {
            let held = d.step(&p, [u; AXES], 0.0, 0.01);
            assert_eq!(held.valve_u, [5.0; AXES], "u = {u}");
        }
        // Beyond the band the spool sees the excess: 5.9 V → 5.5 V, 3.0 V → 3.4 V.
        let held = d.step(&p, [5.9, 3.0, 5.9, 3.0], 0.0, 0.01);
        for (got, want) in held.valve_u.iter().zip([5.5, 3.4, 5.5, 3.4]) {
            assert!((got - want).abs() < 1e-12, "{got} vs {want}");
        }
    }

    #[test]
    fn dead_band_scale_sets_each_valve_its_own_band() {
        let p = with(|p| {
            p.valve_dead_band_v = 0.4;
            p.valve_dead_band_scale = [0.0, 1.0, 2.0, 0.5];
        });
        let mut d = Disturbances::new(&p);
        // 5.6 V: 0.6 V off centre; bands 0, 0.4, 0.8, 0.2 V leave 0.6, 0.2, 0, 0.4 V.
        let held = d.step(&p, [5.6; AXES], 0.0, 0.01);
        for (got, want) in held.valve_u.iter().zip([5.6, 5.2, 5.0, 5.4]) {
            assert!((got - want).abs() < 1e-12, "{got} vs {want}");
        }
    }

    #[test]
    fn wearer_torque_scale_scales_each_joint_of_the_same_draws() {
        let one = with(|p| p.wearer_torque_std_n_m = 0.5);
        let scaled = PlantParameters {
            wearer_torque_scale: [0.0, 1.0, 2.0, 0.25],
            ..one.clone()
        };
        let (mut a, mut b) = (Disturbances::new(&one), Disturbances::new(&scaled));
        for k in 0..500 {
            let t = k as f64 * 0.01;
            let ta = a.step(&one, [5.0; AXES], t, 0.01).interaction_torque_n_m;
            let tb = b.step(&scaled, [5.0; AXES], t, 0.01).interaction_torque_n_m;
            for i in 0..AXES {
                let want = ta[i] * scaled.wearer_torque_scale[i];
                assert!(
                    (tb[i] - want).abs() <= 1e-12 * ta[i].abs().max(1e-3),
                    "step {k} axis {}: {} vs {want}",
                    i + 1,
                    tb[i]
                );
            }
            assert_ne!(ta[0], 0.0);
        }
    }

    #[test]
    fn hysteresis_loop_has_the_width_of_the_parameter() {
        let width = 0.3;
        let p = with(|p| p.valve_hysteresis_v = width);
        let mut d = Disturbances::new(&p);
        // Ramp 5 → 8 → 2 → 8 V in 1 mV steps; record the input at which the output first passes 5.5 V
        // going down and going up: they differ by the loop width.
        let ramp: Vec<f64> = (0..=3000)
            .map(|k| 5.0 + k as f64 * 1e-3)
            .chain((0..=6000).map(|k| 8.0 - k as f64 * 1e-3))
            .chain((0..=6000).map(|k| 2.0 + k as f64 * 1e-3))
            .collect();
        let mut down = None;
        let mut up = None;
        let mut last = f64::NAN;
        for (k, &u) in ramp.iter().enumerate() {
            let y = d.step(&p, [u; AXES], 0.0, 0.01).valve_u[0];
            if k > 3000 && k <= 9001 && down.is_none() && y <= 5.5 && last > 5.5 {
                down = Some(u);
            }
            if k > 9001 && up.is_none() && y >= 5.5 && last < 5.5 {
                up = Some(u);
            }
            last = y;
        }
        let (down, up) = (down.unwrap(), up.unwrap());
        assert!(
            ((up - down) - width).abs() < 2.5e-3,
            "loop width {} (up {up}, down {down})",
            up - down
        );
    }

    #[test]
    fn supply_ripple_has_the_amplitude_of_the_parameter() {
        let p = with(|p| {
            p.supply_ripple_amplitude_pa = 2.0e4;
            p.supply_ripple_frequency_hz = 3.0;
        });
        let mut d = Disturbances::new(&p);
        let offsets: Vec<f64> = (0..10_000)
            .map(|k| {
                d.step(&p, [5.0; AXES], k as f64 * 1e-3, 1e-3)
                    .supply_offset_pa
            })
            .collect();
        let max = offsets.iter().cloned().fold(f64::MIN, f64::max);
        let min = offsets.iter().cloned().fold(f64::MAX, f64::min);
        assert!(
            (max - 2.0e4).abs() < 5.0 && (min + 2.0e4).abs() < 5.0,
            "{min}..{max}"
        );
    }

    #[test]
    fn droop_follows_the_previous_flow() {
        let p = with(|p| p.supply_droop_resistance_pa_s_kg = 2.0e7);
        let mut d = Disturbances::new(&p);
        assert_eq!(d.step(&p, [5.0; AXES], 0.0, 0.01).supply_offset_pa, 0.0);
        d.record_supply_flow(2.5e-3);
        let offset = d.step(&p, [5.0; AXES], 0.01, 0.01).supply_offset_pa;
        assert!((offset + 5.0e4).abs() < 1e-6, "{offset}");
        // A full-open filling path from 6 bar into atmosphere draws grams per second.
        let gas = crate::pneumatics::GasConstants {
            gas_constant: p.gas_constant_j_kg_k,
            temperature_k: p.gas_temperature_k,
            alpha_in: p.polytropic_in,
            alpha_out: p.polytropic_out,
            alpha: p.polytropic_volume,
            reference_density: p.reference_density_kg_m3,
            reference_temperature_k: p.reference_temperature_k,
            critical_ratio: p.valve_critical_ratio,
            laminar_ratio: p.valve_laminar_ratio,
        };
        let atm = [p.atmospheric_pressure_pa; AXES];
        let open = supply_mass_flow(
            &p,
            &gas,
            p.supply_pressure_absolute_pa(),
            &[1.0, 0.0, 0.0, 0.0],
            &atm,
            &atm,
        );
        assert!(open > 1e-3 && open < 1e-2, "{open} kg/s");
    }

    fn trace(p: &PlantParameters) -> Vec<u64> {
        let mut d = Disturbances::new(p);
        let mut out: Vec<u64> = d.initial_angles_rad(p).map(f64::to_bits).to_vec();
        for k in 0..200 {
            let held = d.step(p, [5.0; AXES], k as f64 * 0.01, 0.01);
            out.extend(held.interaction_torque_n_m.map(f64::to_bits));
            out.push(held.supply_offset_pa.to_bits());
            let (t, c) = d.drift();
            out.push(t.to_bits());
            out.extend(c.map(f64::to_bits));
        }
        out
    }

    fn everything_on(seed: u64) -> PlantParameters {
        with(|p| {
            p.disturbance_seed = seed;
            p.supply_ripple_amplitude_pa = 1.0e4;
            p.drift_temperature_std_k = 2.0;
            p.drift_contraction_std = 0.002;
            p.wearer_torque_std_n_m = 0.5;
            p.reset_angle_error_std_rad = 0.01;
        })
    }

    #[test]
    fn seeded_is_repeatable_and_another_seed_differs() {
        assert_eq!(trace(&everything_on(7)), trace(&everything_on(7)));
        let (a, b) = (trace(&everything_on(7)), trace(&everything_on(8)));
        // Every part differs: reset offsets, torques, ripple, drift.
        assert_ne!(a[..AXES], b[..AXES]);
        assert_ne!(a, b);
    }

    #[test]
    fn wearer_torque_and_drift_have_their_stationary_spread() {
        let p = with(|p| {
            p.wearer_torque_std_n_m = 2.0;
            p.wearer_bandwidth_hz = 1.0;
            p.drift_temperature_std_k = 3.0;
            p.drift_time_constant_s = 1.0;
        });
        let mut d = Disturbances::new(&p);
        let (mut torque, mut temperature) = (0.0, 0.0);
        let n = 200_000;
        for k in 0..n {
            let held = d.step(&p, [5.0; AXES], k as f64 * 0.01, 0.01);
            torque += held.interaction_torque_n_m[2].powi(2);
            temperature += d.drift().0.powi(2);
        }
        let torque_std = (torque / n as f64).sqrt();
        let temperature_std = (temperature / n as f64).sqrt();
        assert!((torque_std - 2.0).abs() < 0.1, "{torque_std}");
        assert!((temperature_std - 3.0).abs() < 0.3, "{temperature_std}");
    }

    #[test]
    fn reset_error_stays_inside_the_joint_limits() {
        let p = with(|p| {
            p.reset_angle_error_std_rad = 0.05;
            p.initial_angles_rad[3] = p.angle_min_rad[3];
        });
        for seed in 0..50 {
            let p = PlantParameters {
                disturbance_seed: seed,
                ..p.clone()
            };
            let q = Disturbances::new(&p).initial_angles_rad(&p);
            for (i, angle) in q.iter().enumerate().take(AXES) {
                assert!(*angle >= p.angle_min_rad[i] && *angle <= p.angle_max_rad[i]);
            }
        }
    }

    // The disturbances in the plant.
    use crate::Plant;

    fn run(p: &PlantParameters, u: impl Fn(usize) -> [f64; AXES], steps: usize) -> Vec<u64> {
        let mut plant = Plant::new(p.clone()).unwrap();
        let mut bits = Vec::new();
        for k in 0..steps {
            plant.advance(u(k), 0.01).unwrap();
            let out = plant.outputs();
            bits.extend(out.joint_angle_rad.map(f64::to_bits));
            bits.extend(out.pressure_a_pa.map(f64::to_bits));
            bits.extend(out.pressure_b_pa.map(f64::to_bits));
        }
        bits
    }

    fn step_input(hold: [f64; AXES]) -> impl Fn(usize) -> [f64; AXES] {
        move |k| {
            let mut u = hold;
            if k >= 5 {
                u[2] += 1.0;
                u[3] -= 0.8;
            }
            u
        }
    }

    #[test]
    fn all_off_the_seed_and_the_shapes_change_no_bit() {
        let p = PlantParameters::default();
        let hold = Plant::new(p.clone()).unwrap().holding_valve_inputs();
        let moved = with(|q| {
            q.disturbance_seed = 99;
            q.supply_ripple_frequency_hz = 17.0;
            q.drift_time_constant_s = 5.0;
            q.wearer_bandwidth_hz = 3.0;
        });
        assert_eq!(
            Plant::new(moved.clone()).unwrap().holding_valve_inputs(),
            hold
        );
        assert_eq!(
            run(&p, step_input(hold), 30),
            run(&moved, step_input(hold), 30)
        );
    }

    #[test]
    fn valve_flow_scale_fills_its_muscle_faster_and_keeps_the_arm_at_rest() {
        let p = PlantParameters::default();
        let scaled = with(|q| q.valve_flow_scale = [1.0, 0.2, 3.0, 1.0]);
        // At the holding command the arm rests with any scale: the static chamber pressure of a path
        // pair depends only on the ratio of its conductances.
        let mut plant = Plant::new(scaled.clone()).unwrap();
        let hold = plant.holding_valve_inputs();
        let start = plant.outputs().joint_angle_rad;
        for _ in 0..50 {
            plant.advance(hold, 0.01).unwrap();
        }
        for (i, (q, q0)) in plant
            .outputs()
            .joint_angle_rad
            .iter()
            .zip(start)
            .enumerate()
        {
            assert!((q - q0).abs() < 1e-4, "axis {}: {q0} -> {q}", i + 1);
        }
        // One valve opened for 2 ms: the pressure rise of its muscle follows its scale.
        let rise = |params: &PlantParameters, axis: usize| {
            let mut plant = Plant::new(params.clone()).unwrap();
            let mut u = plant.holding_valve_inputs();
            let before = plant.outputs().pressure_a_pa[axis];
            u[axis] = 8.0;
            plant.advance(u, 0.002).unwrap();
            plant.outputs().pressure_a_pa[axis] - before
        };
        for (axis, scale) in [(1, 0.2), (2, 3.0)] {
            let ratio = rise(&scaled, axis) / rise(&p, axis);
            assert!(
                (ratio / scale - 1.0).abs() < 0.15,
                "axis {}: pressure rise ratio {ratio}, scale {scale}",
                axis + 1
            );
        }
    }

    #[test]
    fn dead_band_holds_the_spool_in_the_plant() {
        // Without leakage the holding command is the centre and a centred spool seals the chambers.
        let sealed = with(|p| p.valve_leakage_conductance = 0.0);
        let banded = PlantParameters {
            valve_dead_band_v: 0.5,
            ..sealed.clone()
        };
        let hold = Plant::new(banded.clone()).unwrap().holding_valve_inputs();
        assert_eq!(hold, [5.0; AXES]);
        let inside = |_: usize| [5.45, 4.55, 5.3, 4.7];
        let centred = |_: usize| [5.0; AXES];
        assert_eq!(run(&banded, inside, 20), run(&banded, centred, 20));
        assert_ne!(run(&sealed, inside, 20), run(&sealed, centred, 20));
    }

    #[test]
    fn every_disturbance_acts_and_a_saved_plant_continues_bit_for_bit() {
        let p = PlantParameters::default();
        let hold = Plant::new(p.clone()).unwrap().holding_valve_inputs();
        let quiet = run(&p, step_input(hold), 20);
        let on: [fn(&mut PlantParameters); 6] = [
            |p| p.valve_hysteresis_v = 0.3,
            |p| p.supply_ripple_amplitude_pa = 3.0e4,
            |p| p.supply_droop_resistance_pa_s_kg = 2.0e7,
            |p| p.drift_contraction_std = 0.003,
            |p| p.wearer_torque_std_n_m = 1.0,
            |p| p.reset_angle_error_std_rad = 0.01,
        ];
        for (k, switch) in on.iter().enumerate() {
            let disturbed = with(switch);
            let hold = Plant::new(disturbed.clone())
                .unwrap()
                .holding_valve_inputs();
            assert_ne!(
                run(&disturbed, step_input(hold), 20),
                quiet,
                "disturbance {k}"
            );
        }
        let all = with(|p| on.iter().for_each(|switch| switch(p)));
        let mut plant = Plant::new(all).unwrap();
        let hold = plant.holding_valve_inputs();
        for k in 0..10 {
            plant.advance(step_input(hold)(k), 0.01).unwrap();
        }
        let saved = serde_json::to_string(&plant).unwrap();
        let mut restored: Plant = serde_json::from_str(&saved).unwrap();
        for k in 10..30 {
            plant.advance(step_input(hold)(k), 0.01).unwrap();
            restored.advance(step_input(hold)(k), 0.01).unwrap();
            assert_eq!(
                format!("{:?}", plant.outputs()),
                format!("{:?}", restored.outputs()),
                "step {k}"
            );
        }
        assert_ne!(plant.disturbances().interaction_torque_n_m(), [0.0; AXES]);
    }

    #[test]
    fn the_reset_error_moves_the_start_and_the_arm_rests_there() {
        let p = with(|p| p.reset_angle_error_std_rad = 0.01);
        let mut plant = Plant::new(p.clone()).unwrap();
        let start = plant.outputs().joint_angle_rad;
        assert_ne!(start, p.initial_angles_rad);
        let hold = plant.holding_valve_inputs();
        for _ in 0..50 {
            plant.advance(hold, 0.01).unwrap();
        }
        let moved = plant.outputs().joint_angle_rad;
        for i in 0..AXES {
            assert!(
                (moved[i] - start[i]).abs() < 1e-4,
                "axis {}: {} -> {}",
                i + 1,
                start[i],
                moved[i]
            );
        }
    }
}
