//! The initial state: each axis at rest in static equilibrium (`Plant::new`), and the inverse force law.
use super::*;

/// The equations' constants: from the parameters, drifted while the muscle drift is on.
pub(super) fn model_with_drift(params: &PlantParameters, disturbances: &Disturbances) -> Model {
    match disturbances.drifted_parameters(params) {
        Some(drifted) => Model::new(&drifted),
        None => Model::new(params),
    }
}

/// The spool position and pressures (absolute) that hold axis `i` at rest against `gravity_torque`.
pub(super) fn equilibrium_axis(
    m: &Model,
    p: &PlantParameters,
    s: &State,
    i: usize,
    gravity_torque: f64,
) -> Result<(f64, f64, f64), ParameterError> {
    let torque_at = |pa: f64, pb: f64| {
        let mut trial = *s;
        trial.pressure_a[i] = pa;
        trial.pressure_b[i] = pb;
        trial.axis_forces(m, i).torque
    };
    let (supply, atmosphere) = (m.supply_pa, m.atmosphere_pa);
    let cannot_hold = |min: f64, max: f64| ParameterError::CannotHold {
        axis: i + 1,
        torque: gravity_torque,
        min,
        max,
    };
    if p.valve_leakage_conductance == 0.0 {
        // Sealed chambers at a centred valve: base pressure plus the holding differential.
        let base = atmosphere + 0.5 * p.supply_pressure_pa;
        let pressures = |d: f64| {
            if i == 0 {
                (atmosphere + d, atmosphere)
            } else {
                (base + d, base - d)
            }
        };
        let (lo, hi) = if i == 0 {
            (0.0, p.supply_pressure_pa)
        } else {
            (-0.5 * p.supply_pressure_pa, 0.5 * p.supply_pressure_pa)
        };
        let torque = |d: f64| {
            let (pa, pb) = pressures(d);
            torque_at(pa, pb)
        };
        let d = bisect(torque, lo, hi, gravity_torque)
            .ok_or_else(|| cannot_hold(torque(lo), torque(hi)))?;
        let (pa, pb) = pressures(d);
        return Ok((0.0, pa, pb));
    }
    let pressures = |x: f64| {
        let (fill_a, fill_b) =
            valve_path_conductances(x, p.valve_sonic_conductance, p.valve_leakage_conductance);
        let pa = static_chamber_pressure(fill_a, fill_b, supply, atmosphere, &m.gas)
            .unwrap_or(atmosphere);
        let pb = if i == 0 {
            atmosphere
        } else {
            static_chamber_pressure(fill_b, fill_a, supply, atmosphere, &m.gas)
                .unwrap_or(atmosphere)
        };
        (pa, pb)
    };
    let torque = |x: f64| {
        let (pa, pb) = pressures(x);
        torque_at(pa, pb)
    };
    let x = bisect(torque, -1.0, 1.0, gravity_torque)
        .ok_or_else(|| cannot_hold(torque(-1.0), torque(1.0)))?;
    let (pa, pb) = pressures(x);
    Ok((x, pa, pb))
}

/// The x in [lo, hi] with f(x) = target for f non-decreasing, by bisection; None if target is outside.
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64, target: f64) -> Option<f64> {
    if f(lo) > target || f(hi) < target {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid) < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// The gauge pressure a muscle needs for tension `force_n` at `contraction` (inverse of the force law), Pa.
pub fn gauge_pressure_for_force(muscle: &MuscleConstants, force_n: f64, contraction: f64) -> f64 {
    force_n / pneumatic_force(muscle, 1.0, contraction)
}
