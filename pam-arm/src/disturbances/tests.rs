//! Tests of the disturbances: each alone, seeded, in the plant, and the knot processes' statistics.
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
        // The wearer starts at rest (zero torque at t = 0), then pushes.
        assert_eq!(ta[0] == 0.0, k == 0, "step {k}");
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
    let gas = p.gas_constants();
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

// The knot processes (`smooth`): their statistics against the formulas of the module's documentation,
// over long runs, with bounds of four standard errors of each estimator.

/// ρ = e^{−T/τ} between neighbouring knots.
fn knot_rho() -> f64 {
    (-1.0 / KNOTS_PER_CORRELATION_TIME).exp()
}

/// The standard error of the mean of x(t)·x(t + mT) over n knots of a unit Gaussian AR(1) sequence
/// of correlation ρ: Var = (1/n) Σ_j (ρ^{2|j|} + ρ^{|j+m|} ρ^{|j−m|}) (Bartlett).
fn product_mean_standard_error(rho: f64, m: i64, n: usize) -> f64 {
    let sum: f64 = (-2000_i64..=2000)
        .map(|j| rho.powi((2 * j.abs()) as i32) + rho.powi(((j + m).abs() + (j - m).abs()) as i32))
        .sum();
    (sum / n as f64).sqrt()
}

use smooth::weights as weights_of;

/// The correlation of x(t_k + sT) and x(t_k + sT + lag·T) by the formula: wᵀ C w′ / √(v v′), C the
/// AR(1) covariance of the knots the two cubics use.
fn correlation_formula(s: f64, lag: f64, rho: f64) -> f64 {
    let (w1, later) = (weights_of(s), s + lag);
    let shift = later.floor();
    let w2 = weights_of(later - shift);
    let cov = |a: i64, b: i64| rho.powi((a - b).abs() as i32);
    let form = |u: &[f64; 4], v: &[f64; 4], offset: i64| -> f64 {
        (0..4)
            .flat_map(|a| (0..4).map(move |b| (a, b)))
            .map(|(a, b)| u[a] * v[b] * cov(a as i64, b as i64 + offset))
            .sum()
    };
    form(&w1, &w2, shift as i64) / (form(&w1, &w1, 0) * form(&w2, &w2, 0)).sqrt()
}

/// Phases at which the long runs sample each knot interval.
const PHASES: [f64; 4] = [0.0, 0.25, 0.5, 0.75];

/// Over `knots` knot intervals of a stationary 5-channel process (τ = 1 s), the mean of x(t)x(t + lag T)
/// at each phase of `PHASES`, all channels pooled.
fn measured_products(knots: usize, lag: f64) -> [f64; 4] {
    let tau = 1.0;
    let start = KnotNoise::new(5, tau, 0.0, true, SplitMix64::new(77));
    let (mut a, mut b) = (start, start);
    let period = tau / KNOTS_PER_CORRELATION_TIME;
    let mut sums = [0.0; 4];
    for k in 0..knots {
        for (p, s) in PHASES.iter().enumerate() {
            let t = (k as f64 + s) * period;
            a.advance_to(t, tau);
            b.advance_to(t + lag * period, tau);
            let (x, y) = (a.window().value(t), b.window().value(t + lag * period));
            sums[p] += (0..5).map(|c| x[c] * y[c]).sum::<f64>();
        }
    }
    sums.map(|sum| sum / (5 * knots) as f64)
}

#[test]
fn knot_noise_has_the_variance_at_every_instant() {
    // Variance 1 at every phase between the knots (the cubic alone would have v(½) = 0.971 there).
    let knots = 800_000;
    let rho = knot_rho();
    let bound = 4.0 * product_mean_standard_error(rho, 0, 5 * knots);
    let cubic_alone = {
        let w = weights_of(0.5);
        (0..4)
            .flat_map(|a| (0..4).map(move |b| (a, b)))
            .map(|(a, b)| w[a] * w[b] * rho.powi((a as i32 - b as i32).abs()))
            .sum::<f64>()
    };
    assert!(
        1.0 - cubic_alone > 3.0 * bound,
        "the test tells the two apart"
    );
    for (phase, variance) in PHASES.iter().zip(measured_products(knots, 0.0)) {
        assert!(
            (variance - 1.0).abs() < bound,
            "phase {phase}: variance {variance}, bound {bound}"
        );
    }
}

#[test]
fn knot_noise_is_the_ornstein_uhlenbeck_sequence_at_the_knots() {
    // At the knots: correlation ρ^m = e^{−mT/τ} at lag mT, the former process's autocorrelation.
    let knots = 400_000;
    let rho = knot_rho();
    for m in [1_i64, 2, 8, 16] {
        let measured = measured_products(knots, m as f64)[0];
        let bound = 4.0 * product_mean_standard_error(rho, m, 5 * knots);
        let want = (-(m as f64) / KNOTS_PER_CORRELATION_TIME).exp();
        assert!(
            (measured - want).abs() < bound,
            "lag {m} T: {measured} vs e^(-lag/tau) = {want}, bound {bound}"
        );
    }
}

#[test]
fn knot_noise_autocorrelation_between_knots_follows_the_formula() {
    // Between knots the correlation is the formula's (the cubic's), measured; the formula lies within
    // 0.031 of e^{−|Δt|/τ} at every lag and its integral (the correlation time) is within 2 % of τ.
    let knots = 200_000;
    let rho = knot_rho();
    for lag in [0.5, 1.25, 3.5] {
        let measured = measured_products(knots, lag);
        let bound = 4.0 * product_mean_standard_error(rho, 0, 5 * knots);
        for (phase, value) in PHASES.iter().zip(measured) {
            let want = correlation_formula(*phase, lag, rho);
            assert!(
                (value - want).abs() < bound,
                "lag {lag} T, phase {phase}: {value} vs formula {want}, bound {bound}"
            );
        }
    }
    let phases = 64;
    let averaged = |lag: f64| {
        (0..phases)
            .map(|p| correlation_formula((p as f64 + 0.5) / phases as f64, lag, rho))
            .sum::<f64>()
            / phases as f64
    };
    let lags: Vec<f64> = (0..=12 * 8 * 8).map(|k| k as f64 / 8.0).collect();
    let mut integral = 0.0;
    for pair in lags.windows(2) {
        integral += 0.5 * (averaged(pair[0]) + averaged(pair[1])) * (pair[1] - pair[0]);
    }
    let worst = lags
        .iter()
        .map(|&lag| (averaged(lag) - (-lag / KNOTS_PER_CORRELATION_TIME).exp()).abs())
        .fold(0.0, f64::max);
    let correlation_time = integral / KNOTS_PER_CORRELATION_TIME;
    assert!(
        worst < 0.031,
        "largest deviation from e^(-lag/tau): {worst}"
    );
    assert!(
        (correlation_time - 1.0).abs() < 0.02,
        "correlation time {correlation_time} tau"
    );
}

#[test]
fn knot_noise_path_is_continuous_with_its_slope_at_the_knots() {
    // C¹ at a knot: value and one-sided slopes agree (by differences of 1e-7 T on each side).
    let tau = 1.0;
    let mut noise = KnotNoise::new(2, tau, 0.0, true, SplitMix64::new(5));
    let period = tau / KNOTS_PER_CORRELATION_TIME;
    for k in 1..50 {
        let knot = k as f64 * period;
        let h = 1e-7 * period;
        noise.advance_to(knot - 2.0 * h, tau);
        let before = noise.window().value(knot - h)[0];
        let at_left = noise.window().value(knot)[0];
        noise.advance_to(knot, tau);
        let at_right = noise.window().value(knot)[0];
        let after = noise.window().value(knot + h)[0];
        assert!(
            (at_left - at_right).abs() < 1e-12,
            "knot {k}: {at_left} vs {at_right}"
        );
        let (left, right) = ((at_left - before) / h, (after - at_right) / h);
        assert!(
            (left - right).abs() < 1e-4 * (1.0 + left.abs()),
            "knot {k}: slopes {left} vs {right}"
        );
    }
}

#[test]
fn knot_noise_reaches_a_far_time_at_once_and_a_bad_window_is_refused() {
    let mut noise = KnotNoise::new(1, 1.0, 0.0, false, SplitMix64::new(3));
    noise.advance_to(1.0e9, 1.0);
    let w = noise.window();
    assert!(w.start_s <= 1.0e9 && 1.0e9 < w.end_s(), "{w:?}");
    assert!(w.value(1.0e9)[0].is_finite());
    // A restored state whose knot period could never move the window on is refused, naming it.
    let d = Disturbances::new(&with(|p| p.wearer_torque_std_n_m = 1.0));
    assert!(d.check_restored().is_ok());
    let mut json = serde_json::to_value(d).unwrap();
    json["wearer_noise"]["window"]["period_s"] = serde_json::json!(0.0);
    let bad: Disturbances = serde_json::from_value(json).unwrap();
    let error = bad.check_restored().unwrap_err().to_string();
    assert!(error.contains("knot period"), "{error}");
}

#[test]
fn the_wearer_acts_once_with_its_path_through_the_call() {
    // Over a few calls the plant with the wearer on follows the same plant without it whose external
    // torque is held at the wearer's value at each call's start (the former model), up to the
    // torque's change within a call; a torque added twice would double the deflection instead.
    let p = with(|p| {
        p.wearer_torque_std_n_m = 2.0;
        p.wearer_bandwidth_hz = 1.0;
    });
    let quiet = PlantParameters {
        wearer_torque_std_n_m: 0.0,
        ..p.clone()
    };
    let mut pushed = Plant::new(p).unwrap();
    let mut held = Plant::new(quiet.clone()).unwrap();
    let mut still = Plant::new(quiet).unwrap();
    let u = pushed.holding_valve_inputs();
    for _ in 0..50 {
        let mut ahead = pushed.clone();
        ahead.advance(u, 0.01).unwrap();
        held.set_external_torque(ahead.disturbances().interaction_torque_n_m())
            .unwrap();
        for plant in [&mut pushed, &mut held, &mut still] {
            plant.advance(u, 0.01).unwrap();
        }
    }
    let (a, b, c) = (
        pushed.outputs().joint_angle_rad,
        held.outputs().joint_angle_rad,
        still.outputs().joint_angle_rad,
    );
    for i in 0..AXES {
        let deflection = (b[i] - c[i]).abs();
        assert!(deflection > 1e-5, "axis {}: no deflection", i + 1);
        assert!(
            (a[i] - b[i]).abs() < 0.2 * deflection,
            "axis {}: {} vs held {} (deflection {deflection})",
            i + 1,
            a[i],
            b[i]
        );
    }
}
