//! Pneumatic-muscle arm physics (Chu, Lin & Chen, *Appl. Sci.* 2022, 12, 8419), corrected per PHYSICS.md 2b.
//!
//! A 4-DOF wearable rehabilitation arm driven by 7 Festo fluidic muscles through cables on pulleys: axis 1
//! has one muscle (`a`, pulling toward +q) against a preloaded return spring; axes 2-4 have antagonistic
//! pairs (`a` toward +q, `b` toward −q). One MPYE proportional valve per axis; u > 5 V fills muscle `a`.
//!
//! * [`muscle`]: Tondu-Lopez force, chamber volume consistent with it by virtual work, volume rate.
//! * [`pneumatics`]: ISO 6358 valve flow with laminar regularisation, spool lag, polytropic pressure rate.
//! * [`dynamics`]: M(q), Coriolis and gravity from the shared D-H chain (`pam_kinematics`).
//! * [`hysteresis`]: switchable Bouc-Wen hysteresis on the muscle force (off by default).
//! * [`sensors`]: encoder quantization, pressure-sensor noise from a seeded SplitMix64.
//! * [`disturbances`]: the non-repeatable disturbances of the real arm (valve dead band and hysteresis,
//!   supply ripple and droop, muscle drift, the wearer's torque, reset error), seeded, off by default.
//! * [`Plant`]: the whole arm, integrated by an error-controlled Dormand-Prince 5(4) pair with the spool lag
//!   solved exactly (the former fixed-substep RK4 kept as the reference, [`Integrator::FixedRk4`]).
//!
//! Knows nothing of FMI. See README.md for the equations, the parameter table and the integrator choice.
#![forbid(unsafe_code)]

pub mod disturbances;
pub mod dynamics;
pub mod hysteresis;
pub mod muscle;
mod parameters;
mod plant;
pub mod pneumatics;
pub mod sensors;

pub use parameter_table::{ParameterSpec, ParameterTable, Source, Variability};
pub use parameters::PlantParameters;
pub use plant::{
    CONTINUOUS_STATES, EVENT_INDICATORS, Integrator, IntegratorStats, Plant, PlantOutputs,
    RK4_STABLE_RADIUS, SAMPLE_PERIOD_S, STATE_NAMES, SolverSettings, StepControl, StiffnessBound,
    end_stop_torque, friction_torque, gauge_pressure_for_force, return_spring_force,
};

/// Number of axes (joints) of the arm.
pub const AXES: usize = 4;

/// A parameter that is unknown, out of range or inconsistent with the others.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ParameterError {
    /// No parameter has this name.
    #[error("unknown parameter `{name}`")]
    Unknown { name: String },
    /// NaN or infinite.
    #[error("parameter `{name}` = {value} is not finite")]
    NotFinite { name: String, value: f64 },
    /// A fraction for an Integer or a switch.
    #[error("parameter `{name}` = {value} must be a whole number")]
    NotInteger { name: String, value: f64 },
    /// Outside its accepted range.
    #[error("parameter `{name}` = {} is outside [{min}, {max}]", parameter_table::short(*value))]
    OutOfRange {
        name: String,
        value: f64,
        min: f64,
        max: f64,
    },
    /// In range, but not compatible with other parameters.
    #[error("parameter `{name}` = {value}: {limit}")]
    Inconsistent {
        name: String,
        value: f64,
        limit: String,
    },
    /// May only be set before initialization.
    #[error("parameter `{name}` is structural: it may only be set before the plant is built")]
    Structural { name: String },
    /// The valves cannot hold the initial pose against gravity.
    #[error(
        "axis {axis} cannot be held at its initial angle: gravity torque {torque} N·m is outside the valve's reach [{min}, {max}] N·m"
    )]
    CannotHold {
        axis: usize,
        torque: f64,
        min: f64,
        max: f64,
    },
}

/// A number for a message: the shortest text that reads back the same, in exponent form outside
/// 1e-4..1e15 (`{}` prints 1e300 and 1e-300 with 300 digits), as `fmi2_export::readable` does.
pub fn readable(value: f64) -> String {
    let magnitude = value.abs();
    if value.is_finite() && magnitude != 0.0 && !(1e-4..1e15).contains(&magnitude) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

/// A refused or failed integration step.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlantError {
    /// The step is not finite and positive.
    #[error("step size dt = {} s must be finite and > 0", readable(*.dt))]
    InvalidStep { dt: f64 },
    /// A valve voltage is NaN or infinite (finite voltages outside 0..10 V are clamped by the valve).
    #[error("valve {axis} voltage {value} V is not finite (the valve accepts 0..10 V)")]
    NonFiniteInput { axis: usize, value: f64 },
    /// More than 10⁹ substeps in one call.
    #[error(
        "step size dt = {} s needs more than 1e9 substeps; the longest accepted step is {} s",
        readable(*.dt),
        readable(*.max)
    )]
    StepTooLong { dt: f64, max: f64 },
    /// The state became non-finite (it is left as it was before the call).
    #[error(
        "the state became non-finite during the step starting at t = {} s",
        readable(*.time)
    )]
    Diverged { time: f64 },
    /// The adaptive integrator could not meet its tolerances even with a vanishing step (the state is left
    /// as it was before the call).
    #[error(
        "the integrator's step fell to {} s (limit 1e-14 of the step) in the step starting at t = {} s",
        readable(*.step_s),
        readable(*.time)
    )]
    StepSizeUnderflow { time: f64, step_s: f64 },
    /// An external joint torque is NaN or infinite.
    #[error("external torque on axis {axis} = {value} N·m is not finite")]
    NonFiniteTorque { axis: usize, value: f64 },
    /// A deserialized (restored) plant state holds a value beyond its physical limit (a crafted or
    /// corrupt FMU state with a valid checksum): refused before any step is taken.
    #[error("restored plant state: {what} = {} is {limit}", readable(*.value))]
    ImplausibleState {
        what: String,
        value: f64,
        limit: String,
    },
    /// A continuous state given by a Model Exchange importer is NaN or infinite.
    #[error("continuous state {index} ({name}) = {value} is not finite")]
    NonFiniteState {
        index: usize,
        name: &'static str,
        value: f64,
    },
    /// A solver setting outside its range.
    #[error("solver setting `{name}` = {} {limit}", readable(*.value))]
    InvalidSolverSetting {
        name: &'static str,
        value: f64,
        limit: &'static str,
    },
}
