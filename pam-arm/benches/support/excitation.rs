//! The calibration examples' valve excitation, shared by `benches/plant.rs` and `examples/step_cost.rs`.
use pam_arm::AXES;

const STEP_S: f64 = 0.01;

/// The valve voltages of `examples/calibrate/make-synthetic-log` (its shape, our own draws): per axis a
/// chirp of ±0.8 V from 0.2 to 3 Hz over the first half, then random steps of ±0.3-1 V held 0.4-1.5 s,
/// axis 1 biased by −0.5 V (it rises into its upper stop within 10 s and rests there), 10 ms samples.
pub fn excitation(duration_s: f64, seed: u64) -> Vec<[f64; AXES]> {
    let mut rng = pam_arm::sensors::SplitMix64::new(seed);
    let mut uniform = |lo: f64, hi: f64| lo + (hi - lo) * rng.next_open01();
    let half = duration_s / 2.0;
    let steps: Vec<Vec<(f64, f64, f64)>> = (0..AXES)
        .map(|_| {
            let (mut sequence, mut t) = (Vec::new(), half);
            while t < duration_s {
                let hold = uniform(0.4, 1.5);
                let sign = if uniform(0.0, 1.0) < 0.5 { -1.0 } else { 1.0 };
                sequence.push((t, t + hold, sign * uniform(0.3, 1.0)));
                t += hold;
            }
            sequence
        })
        .collect();
    let bias = [-0.5, 0.0, 0.0, 0.0];
    (0..=(duration_s / STEP_S).round() as usize)
        .map(|k| {
            let t = k as f64 * STEP_S;
            std::array::from_fn(|axis| {
                let u = if t < half {
                    let (f0, f1) = (0.2, 3.0);
                    let phase = std::f64::consts::TAU * (f0 * t + (f1 - f0) * t * t / (2.0 * half))
                        + 1.3 * axis as f64;
                    5.0 + bias[axis] + 0.8 * phase.sin()
                } else {
                    let step = steps[axis]
                        .iter()
                        .find(|(from, to, _)| *from <= t && t < *to);
                    5.0 + bias[axis] + step.map_or(0.0, |s| s.2)
                };
                u.clamp(0.0, 10.0)
            })
        })
        .collect()
}
