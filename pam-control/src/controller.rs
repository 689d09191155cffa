//! The top-level controller of the four joints, wrapped by the `pam_arm_controller` FMU.

use pam_kinematics::JOINTS;

use crate::config::{ConfigError, ControllerConfig, Mode, TrajectoryKind};
use crate::feedback::{
    AxisContext, AxisController, DerivativeSettings, LmsGains, LmsPid, Pid, PidGains, VoltageLimits,
};
use crate::ilc::{IlcMemory, IlcSettings};
use crate::trajectory::{self, JointPath};

/// The largest angle the controller takes as a measurement or an external reference, rad (one turn;
/// the joints move within Table 1's −10..100°). A finite input beyond it is saturated to ±this limit, so
/// the error in degrees and everything computed from it stay finite (issue 9 item 6: an input of 1e308
/// made the valve command NaN for good).
pub const ANGLE_INPUT_LIMIT_RAD: f64 = std::f64::consts::TAU;

/// An angle input as the controller uses it: `None` if it is not finite (no control action from it),
/// otherwise saturated to ±[`ANGLE_INPUT_LIMIT_RAD`].
pub fn usable_angle(angle_rad: f64) -> Option<f64> {
    angle_rad
        .is_finite()
        .then(|| angle_rad.clamp(-ANGLE_INPUT_LIMIT_RAD, ANGLE_INPUT_LIMIT_RAD))
}

/// The feedback law of one axis.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum AxisFeedback {
    Pid(Pid),
    LmsPid(LmsPid),
}

/// One control period's result.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlOutput {
    /// Valve voltages, V (clamped to u_min..u_max).
    pub valve_u: [f64; JOINTS],
    /// Reference in use at this step, rad.
    pub reference_rad: [f64; JOINTS],
    /// reference − measured, rad.
    pub error_rad: [f64; JOINTS],
}

/// PID, LMS-PID or ILC on the four joints with the planned reference and the trial bookkeeping.
///
/// Timing: `step` is called once per communication step with the angle measured at the start of that
/// step; the first call uses sample 0 of the path, every call advances by one sample, and a trial ends
/// after `path().len()` calls. The whole state is serde-serializable, so a saved and restored controller
/// continues bit for bit (with a format that round-trips f64 exactly, e.g. bincode).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct ArmController {
    config: ControllerConfig,
    path: JointPath,
    axes: [AxisFeedback; JOINTS],
    ilc: Option<IlcMemory>,
    /// Sample index within the trial in progress.
    sample_in_trial: usize,
    /// Number of finished trials.
    finished_trials: u32,
    squared_error_sum_deg2: [f64; JOINTS],
    rmse_history_deg: Vec<[f64; JOINTS]>,
}

impl ArmController {
    /// Validates the configuration and plans the trajectory (IK) once.
    pub fn new(config: ControllerConfig) -> Result<ArmController, ConfigError> {
        config.validate()?;
        let ts = config.sample_period_s;
        let path = match config.trajectory {
            TrajectoryKind::Rehabilitation1 => trajectory::rehabilitation_1(ts)?,
            TrajectoryKind::Rehabilitation2 => trajectory::rehabilitation_2(ts)?,
            TrajectoryKind::Sine => trajectory::sine(
                config.sine_axis,
                config.sine_frequency_hz,
                config.sine_amplitude_rad,
                config.sine_offset_rad,
                config.hold_angles_rad,
                ts,
            )?,
            TrajectoryKind::File => {
                let file = config.trajectory_file.as_ref().ok_or_else(|| {
                    ConfigError::Inconsistent("trajectory File needs trajectory_file".into())
                })?;
                trajectory::read_csv(file, config.hold_angles_rad, ts)?
            }
            TrajectoryKind::External => {
                let n = config.external_trial_samples()?;
                JointPath {
                    sample_period_s: ts,
                    samples: vec![config.hold_angles_rad; n],
                }
            }
        };
        let axes = std::array::from_fn(|i| {
            if config.mode == Mode::LmsPid && config.lms_axes[i] {
                // Table 5: the LMS-PID starts from W = 0.
                AxisFeedback::LmsPid(LmsPid::with_weights([0.0; 3]))
            } else {
                AxisFeedback::Pid(Pid::default())
            }
        });
        let ilc = (config.mode == Mode::Ilc).then(|| IlcMemory::new(path.len()));
        Ok(ArmController {
            config,
            path,
            axes,
            ilc,
            sample_in_trial: 0,
            finished_trials: 0,
            squared_error_sum_deg2: [0.0; JOINTS],
            rmse_history_deg: Vec::new(),
        })
    }

    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// Changes a tunable parameter during the run; structural ones are refused (nothing changes).
    /// Gains, convergence factors and learning rates act from the next step; ILC settings at the next
    /// end-of-trial update.
    pub fn set_tunable(&mut self, name: &str, value: f64) -> Result<(), ConfigError> {
        match ControllerConfig::is_structural(name) {
            None => Err(ConfigError::UnknownParameter(name.to_owned())),
            Some(true) => Err(ConfigError::Structural(name.to_owned())),
            Some(false) => self.config.set(name, value),
        }
    }

    /// One control period. `measured_rad` is the joint angle at the start of the step; a non-finite
    /// measurement is treated as zero error on that axis (no control action, nothing learned from it) and
    /// a finite one beyond ±[`ANGLE_INPUT_LIMIT_RAD`] is saturated there, so the state never becomes NaN
    /// or infinite. `external_reference_rad` is read only with `TrajectoryKind::External`, with the same
    /// treatment. The valve commands are always finite and inside u_min..u_max.
    pub fn step(
        &mut self,
        measured_rad: [f64; JOINTS],
        external_reference_rad: [f64; JOINTS],
    ) -> ControlOutput {
        let k = self.sample_in_trial;
        let planned = self.path.at(k);
        let reference_rad = if self.config.trajectory == TrajectoryKind::External {
            // A reference that cannot be used holds the nominal posture of that axis.
            std::array::from_fn(|i| usable_angle(external_reference_rad[i]).unwrap_or(planned[i]))
        } else {
            planned
        };
        let error_rad: [f64; JOINTS] = std::array::from_fn(|i| {
            usable_angle(measured_rad[i]).map_or(0.0, |q| reference_rad[i] - q)
        });
        let error_deg = error_rad.map(f64::to_degrees);
        let feedforward = self
            .ilc
            .as_ref()
            .map_or([0.0; JOINTS], |ilc| ilc.feedforward(k));
        let limits = VoltageLimits {
            u_min_v: self.config.u_min_v,
            u_max_v: self.config.u_max_v,
        };
        let derivative = DerivativeSettings {
            per_sample: self.config.derivative_per_sample,
            cutoff_hz: self.config.derivative_cutoff_hz,
        };
        let c = &self.config;
        let valve_u: [f64; JOINTS] = std::array::from_fn(|i| {
            let context = AxisContext {
                bias_v: c.valve_centre_v + feedforward[i],
                limits: &limits,
                derivative: &derivative,
                sample_period_s: c.sample_period_s,
            };
            match &mut self.axes[i] {
                AxisFeedback::Pid(pid) => pid.control(
                    error_deg[i],
                    &PidGains {
                        kp: c.kp[i],
                        ki: c.ki[i],
                        kd: c.kd[i],
                    },
                    &context,
                ),
                AxisFeedback::LmsPid(lms) => {
                    let gains = LmsGains {
                        eta: [c.eta_p[i], c.eta_i[i], c.eta_d[i]],
                        w_max: c.lms_w_max,
                        leakage: c.lms_leakage,
                    };
                    lms.control(error_deg[i], &gains, &context)
                }
            }
        });
        // Belt and braces: a command that is not finite (it cannot be, with finite errors) is centred.
        let valve_u = valve_u.map(|u| {
            if u.is_finite() {
                u
            } else {
                self.config.valve_centre_v
            }
        });
        if let Some(ilc) = &mut self.ilc {
            ilc.record(k, error_deg);
        }
        for (sum, e) in self.squared_error_sum_deg2.iter_mut().zip(error_deg) {
            *sum += e * e;
        }
        self.sample_in_trial += 1;
        if self.sample_in_trial == self.path.len() {
            self.finish_trial();
        }
        ControlOutput {
            valve_u,
            reference_rad,
            error_rad,
        }
    }

    fn finish_trial(&mut self) {
        let n = self.path.len() as f64;
        let rmse = self.squared_error_sum_deg2.map(|s| (s / n).sqrt());
        self.rmse_history_deg.push(rmse);
        self.squared_error_sum_deg2 = [0.0; JOINTS];
        self.sample_in_trial = 0;
        self.finished_trials += 1;
        if let Some(ilc) = &mut self.ilc {
            let c = &self.config;
            ilc.learn(
                &IlcSettings {
                    learning_rate: c.learning_rate,
                    robust: c.ilc_robust,
                    lead_samples: c.lead_samples as usize,
                    q_cutoff_hz: c.q_cutoff_hz,
                    sample_period_s: c.sample_period_s,
                    feedforward_limit_v: c.feedforward_limit_v,
                    max_learning_trials: c.max_learning_trials,
                    safeguard_tolerance: c.ilc_safeguard_tolerance,
                },
                rmse,
            );
        }
    }

    /// 1-based number of the trial in progress.
    pub fn trial(&self) -> u32 {
        self.finished_trials + 1
    }

    /// Sample index within the trial in progress (0-based).
    pub fn sample_in_trial(&self) -> usize {
        self.sample_in_trial
    }

    /// Per-axis RMSE (deg) of the last finished trial; 0 before the first trial has ended.
    pub fn last_trial_rmse_deg(&self) -> [f64; JOINTS] {
        self.rmse_history_deg
            .last()
            .copied()
            .unwrap_or([0.0; JOINTS])
    }

    /// Per-axis RMSE (deg) of every finished trial, in order.
    pub fn rmse_history_deg(&self) -> &[[f64; JOINTS]] {
        &self.rmse_history_deg
    }

    /// (W_p, W_i, W_d) per axis; axes without LMS report their fixed PID gains (K_p, K_i, K_d).
    pub fn lms_weights(&self) -> [[f64; 3]; JOINTS] {
        std::array::from_fn(|i| match &self.axes[i] {
            AxisFeedback::LmsPid(lms) => lms.weights,
            AxisFeedback::Pid(_) => [self.config.kp[i], self.config.ki[i], self.config.kd[i]],
        })
    }

    /// The learned ILC feed-forward per sample (V), if the mode is ILC.
    pub fn ilc_feedforward_v(&self) -> Option<&[[f64; JOINTS]]> {
        self.ilc.as_ref().map(|m| m.feedforward_v.as_slice())
    }

    /// The planned reference path (for `External`: the hold posture, one trial long).
    pub fn path(&self) -> &JointPath {
        &self.path
    }

    /// The first sample of the path, rad: where the plant should start, at rest.
    pub fn initial_angles_rad(&self) -> [f64; JOINTS] {
        self.path.at(0)
    }
}
