//! PID, LMS-PID, ILC and rehabilitation trajectories for the 4-DOF PAM rehabilitation arm of
//! Chu, Lin & Chen, *Appl. Sci.* 2022, 12, 8419. Pure Rust, no FFI, nothing of FMI: the
//! `pam_arm_controller` FMU wraps [`ArmController`].
//!
//! * [`kinematics`]: pseudo-inverse (Eq. 14), damped least squares and null-space IK on top of
//!   `pam-kinematics` (which owns FK and the Jacobian).
//! * [`trajectory`]: the rehabilitation trajectories (Tables 7, 8) as round trips, the section 3.1 sine,
//!   CSV paths; [`JointPath`].
//! * [`feedback`]: PID (Eq. 40) and LMS-PID (Eqs. 41-43).
//! * [`ilc`]: P-type (Eq. 46) and robust (lead + zero-phase Q) learning.
//! * [`config`], [`controller`]: the FMU-facing configuration, parameter table and controller.
#![forbid(unsafe_code)]

pub mod config;
pub mod controller;
pub mod feedback;
pub mod ilc;
pub mod kinematics;
pub mod trajectory;

pub use config::{
    ConfigError, ControllerConfig, MAX_TRIAL_SAMPLES, MODE_TYPE, Mode, TRAJECTORY_TYPE,
    TrajectoryKind,
};
pub use controller::{ANGLE_INPUT_LIMIT_RAD, ArmController, ControlOutput, usable_angle};
pub use parameter_table::{ParameterSpec, ParameterTable, Source, Variability, short};
pub use trajectory::{JointPath, PathError};

#[cfg(test)]
mod tests;
