//! A plant read back from bytes (an FMU state, fmi2DeSerializeFMUstate) is checked against physical
//! limits before it is used (issue 20, finding 13): a checksum-valid crafted state could otherwise hold
//! a substep of 1e-10 s (one doStep of 10 ms ran 10 s before failing), tolerances the integrator can
//! never meet, pressures of 1e300 Pa or a spool beyond its stops. The limits are those of the model
//! (Table 1 joint ranges, the spool's ±1, the Bouc-Wen bound |z| ≤ 1, the supply pressure) with
//! margins no real run reaches, and what is derived from the parameters must be what they give.

use super::{Plant, StiffnessBound};
use crate::{AXES, PlantError};
use pam_kinematics::JOINT_LIMITS_DEG;

/// How far past a Table 1 limit a restored joint may be (the end stops are compliant), deg.
const ANGLE_MARGIN_DEG: f64 = 20.0;
/// Fastest restored joint velocity, rad/s (the arm moves at a few rad/s).
const MAX_VELOCITY_RAD_S: f64 = 100.0;
/// Largest external torque, N·m.
const MAX_TORQUE_N_M: f64 = 1e4;
/// Latest restored time, s (3·10⁴ years; far beyond, t + h = t).
const MAX_TIME_S: f64 = 1e12;

fn refuse(what: impl Into<String>, value: f64, limit: impl Into<String>) -> PlantError {
    PlantError::ImplausibleState {
        what: what.into(),
        value,
        limit: limit.into(),
    }
}

/// `value` in `lo..=hi`, else an error naming `what` and the range.
fn within(what: &str, value: f64, lo: f64, hi: f64, unit: &str) -> Result<(), PlantError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        let (lo, hi) = (crate::readable(lo), crate::readable(hi));
        Err(refuse(what, value, format!("outside [{lo}, {hi}] {unit}")))
    }
}

impl Plant {
    /// Refuses a plant whose values are beyond physical limits or inconsistent with its parameters,
    /// naming the value and the limit. Called on every deserialized plant (`pam_arm_fmi`).
    pub fn check_restored(&self) -> Result<(), PlantError> {
        self.params
            .validate()
            .map_err(|e| refuse("its parameters", f64::NAN, format!("not valid: {e}")))?;
        self.solver.validate()?;
        within("time", self.time, -MAX_TIME_S, MAX_TIME_S, "s")?;
        self.check_state()?;
        self.check_integrator()?;
        for i in 0..AXES {
            let n = i + 1;
            within(
                &format!("holding_valve_u[{n}]"),
                self.holding_valve_u[i],
                -10.0,
                20.0,
                "V",
            )?;
            let torque = self.external_torque_n_m[i];
            let m = MAX_TORQUE_N_M;
            within(&format!("external_torque[{n}]"), torque, -m, m, "N·m")?;
        }
        self.disturbances.check_restored()
    }

    fn check_state(&self) -> Result<(), PlantError> {
        let s = &self.state;
        // Chamber and sensor pressures are absolute: above vacuum, below twice the supply.
        let p_max = 2.0 * (self.params.supply_pressure_pa + self.params.supply_ripple_amplitude_pa);
        for (i, (lo, hi)) in JOINT_LIMITS_DEG.iter().enumerate() {
            let n = i + 1;
            let (lo, hi) = (
                (lo - ANGLE_MARGIN_DEG).to_radians(),
                (hi + ANGLE_MARGIN_DEG).to_radians(),
            );
            within(
                &format!("joint[{n}].angle"),
                s.angle[i],
                lo,
                hi,
                "rad (Table 1 ± 20 deg)",
            )?;
            within(
                &format!("sensor[{n}].angle"),
                self.sensor_angle[i],
                lo,
                hi,
                "rad",
            )?;
            let v = MAX_VELOCITY_RAD_S;
            within(
                &format!("joint[{n}].velocity"),
                s.velocity[i],
                -v,
                v,
                "rad/s",
            )?;
            for (name, p) in [
                ("muscle a pressure", s.pressure_a[i]),
                ("muscle b pressure", s.pressure_b[i]),
                ("pressure sensor a", self.sensor_pressure_a[i]),
                ("pressure sensor b", self.sensor_pressure_b[i]),
            ] {
                within(
                    &format!("axis {n} {name}"),
                    p,
                    0.0,
                    p_max,
                    "Pa (absolute, to twice the supply)",
                )?;
            }
            within(
                &format!("valve[{n}] spool"),
                s.spool[i],
                -1.0,
                1.0,
                "(its stops)",
            )?;
            let z = 1.0 + 1e-9;
            within(
                &format!("axis {n} hysteresis a"),
                s.hysteresis_a[i],
                -z,
                z,
                "(Bouc-Wen |z| <= 1)",
            )?;
            within(
                &format!("axis {n} hysteresis b"),
                s.hysteresis_b[i],
                -z,
                z,
                "(Bouc-Wen |z| <= 1)",
            )?;
        }
        Ok(())
    }

    fn check_integrator(&self) -> Result<(), PlantError> {
        let derived = StiffnessBound::of(&self.params)
            .stable_step_s()
            .min(self.params.max_substep_s);
        if self.substep_limit_s.to_bits() != derived.to_bits() {
            let limit = format!(
                "not {} s, what its parameters give",
                crate::readable(derived)
            );
            return Err(refuse("substep_limit_s", self.substep_limit_s, limit));
        }
        let control = &self.step_control;
        within(
            "next step",
            control.next_step_s,
            0.0,
            self.solver.max_step_s,
            "s (max_step_s)",
        )?;
        within("previous error norm", control.previous_error, 1e-4, 1.0, "")?;
        if let Some(stiff) = &self.stiff
            && let Some(bad) = stiff.jacobian_values().find(|v| !v.is_finite())
        {
            return Err(refuse("a Jacobian entry", bad, "not finite"));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PlantParameters;

    fn plant() -> Plant {
        let mut plant = Plant::new(PlantParameters::default()).unwrap();
        for _ in 0..20 {
            plant.advance([6.0, 4.0, 5.5, 7.0], 0.01).unwrap();
        }
        plant
    }

    /// The plant through JSON with one field changed (as a crafted FMU state would hold it).
    fn crafted(edit: impl Fn(&mut serde_json::Value)) -> Result<(), PlantError> {
        let mut json = serde_json::to_value(plant()).unwrap();
        edit(&mut json);
        let plant: Plant = serde_json::from_value(json).unwrap();
        plant.check_restored()
    }

    fn message(edit: impl Fn(&mut serde_json::Value)) -> String {
        crafted(edit).unwrap_err().to_string()
    }

    #[test]
    fn a_plant_that_ran_passes() {
        assert!(crafted(|_| {}).is_ok());
    }

    #[test]
    fn each_crafted_value_is_named_with_its_limit() {
        let cases: [(&str, f64, &str); 7] = [
            ("/substep_limit_s", 1e-10, "substep_limit_s = 1e-10 is not "),
            (
                "/time",
                1e300,
                "time = 1e300 is outside [-1000000000000, 1000000000000] s",
            ),
            (
                "/state/pressure_a/1",
                1e300,
                "axis 2 muscle a pressure = 1e300 is outside [0, 1000000] Pa",
            ),
            (
                "/state/spool/0",
                1.5,
                "valve[1] spool = 1.5 is outside [-1, 1]",
            ),
            (
                "/state/velocity/3",
                -1e3,
                "joint[4].velocity = -1000 is outside [-100, 100] rad/s",
            ),
            (
                "/solver/angle_tolerance_rad",
                1e-300,
                "`angle_tolerance_rad` = 1e-300 must be >= 1e-12",
            ),
            (
                "/step_control/previous_error",
                5e-324,
                "previous error norm = 5e-324 is outside [0.0001, 1]",
            ),
        ];
        for (path, value, expected) in cases {
            let text = message(|json| *json.pointer_mut(path).unwrap() = value.into());
            assert!(text.contains(expected), "{path}: {text}");
            assert!(text.len() < 200, "{text}");
        }
    }

    #[test]
    fn angles_beyond_table_1_and_its_margin_are_refused() {
        // Axis 3: -10..20 deg; 20 deg of margin: 45 deg is beyond.
        let text = message(|json| {
            *json.pointer_mut("/state/angle/2").unwrap() = 45f64.to_radians().into()
        });
        assert!(text.contains("joint[3].angle = 0.7853981633974483 is outside [-0.5235987755982988, 0.6981317007977318] rad"), "{text}");
    }
}
