//! The controller's configuration and its typed parameter table (names, kinds, units, ranges, defaults,
//! fixed or tunable, sources), built once. The table is the one source of truth: `get`, `set`,
//! `validate`, the `pam_arm_controller` FMU and the C API (`pam-control-ffi`) all read it.
//!
//! Enumerations (`mode`, `trajectory`) count from 1 as the FMU's items do (`mode = 3` is ILC), in the
//! FMU, in the C API and here.

use std::path::PathBuf;
use std::sync::LazyLock;

pub use parameter_table::Kind;
use parameter_table::{
    Columns, EnumerationType, ParameterSpec, ParameterTable, Source, TableBuilder, TableError,
    ValueError, Variability, flag,
};

use pam_kinematics::{JOINT_LIMITS_DEG, JOINTS};

use crate::trajectory::{PathError, REHABILITATION_1_INITIAL_DEG};

#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Mode {
    /// Eq. 40 with fixed gains.
    Pid,
    /// Eqs. 41-43 on the axes with `lms_axes[i]`, fixed PID on the others.
    LmsPid,
    /// PID feedback (gains as for `Pid`) plus the learned ILC feed-forward.
    Ilc,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum TrajectoryKind {
    /// The reference comes in at every step; the trial period is `external_period_s`.
    External,
    /// Section 3.1 sine on one axis, the others held at `hold_angles_rad`.
    Sine,
    /// Table 7 as a round trip (2 × 1500 samples).
    Rehabilitation1,
    /// Table 8 as a round trip (circle forward, then backward).
    Rehabilitation2,
    /// A CSV file, see [`crate::trajectory::parse_csv`].
    File,
}

impl Mode {
    /// In the order of [`MODE_TYPE`]'s items (item number = position + 1).
    pub const ALL: [Mode; 3] = [Mode::Pid, Mode::LmsPid, Mode::Ilc];

    /// The 1-based item number of the FMU's `Mode` Enumeration.
    pub fn item(&self) -> f64 {
        (Mode::ALL.iter().position(|m| m == self).unwrap_or(0) + 1) as f64
    }
}

impl TrajectoryKind {
    /// In the order of [`TRAJECTORY_TYPE`]'s items (item number = position + 1).
    pub const ALL: [TrajectoryKind; 5] = [
        TrajectoryKind::External,
        TrajectoryKind::Sine,
        TrajectoryKind::Rehabilitation1,
        TrajectoryKind::Rehabilitation2,
        TrajectoryKind::File,
    ];

    /// The 1-based item number of the FMU's `Trajectory` Enumeration.
    pub fn item(&self) -> f64 {
        (TrajectoryKind::ALL
            .iter()
            .position(|t| t == self)
            .unwrap_or(0)
            + 1) as f64
    }
}

/// The controller modes as the FMU's Enumeration `Mode`.
pub static MODE_TYPE: EnumerationType = EnumerationType {
    name: "Mode",
    description: "controller of the four joints",
    items: &[
        ("pid", "PID of Eq. 40 with fixed gains"),
        ("lms_pid", "LMS-adaptive PID of Eqs. 41-43 (Widrow-Hoff)"),
        (
            "ilc",
            "iterative learning control (Eq. 46, or its robust form) on top of the PID",
        ),
    ],
};

/// The references as the FMU's Enumeration `Trajectory`.
pub static TRAJECTORY_TYPE: EnumerationType = EnumerationType {
    name: "Trajectory",
    description: "reference of the joints",
    items: &[
        ("external", "external_reference[i].angle inputs"),
        ("sine", "the 0.066 Hz sine of section 3.1 on one axis"),
        (
            "rehabilitation_1",
            "Table 7, as a round trip planned by inverse kinematics",
        ),
        (
            "rehabilitation_2",
            "Table 8, circle forward then backward, planned by inverse kinematics",
        ),
        (
            "file",
            "a joint or Cartesian path read from trajectory_file",
        ),
    ],
};

/// The most samples one trial may hold: 10⁷ (4 axes × 8 bytes × 10⁷ = 320 MB for the path, as much
/// again for the ILC memory). A trial is period / sample_period samples.
pub const MAX_TRIAL_SAMPLES: usize = 10_000_000;

/// Table 9 internal controller gains (load case; the paper uses the same for no load).
pub const TABLE9_KP: [f64; JOINTS] = [0.055, 0.485, 0.65, 0.365];
pub const TABLE9_KI: [f64; JOINTS] = [0.003, 0.01, 0.02, 0.015];
pub const TABLE9_KD: [f64; JOINTS] = [0.0045, 0.015, 0.016, 0.006];
pub const TABLE9_LEARNING_RATE: [f64; JOINTS] = [0.2, 0.1, 0.2, 0.1];
/// Default K_p: Table 9 except axis 1. On the pam-arm plant axis 1 (one PAM against a spring) needs
/// about 1 V/deg: with Table 9's 0.055 V/deg the valve's centre leakage drives it 25° off the reference
/// (PID RMSE 11.5° in trial 1), with 1.0 the PID RMSE is 1.3°, near the paper's 1.11° before learning.
pub const DEFAULT_KP: [f64; JOINTS] = [1.0, 0.485, 0.65, 0.365];
/// Default K_i: Table 9 except axis 1 (0.05 instead of 0.003, to remove the leakage offset within a trial).
pub const DEFAULT_KI: [f64; JOINTS] = [0.05, 0.01, 0.02, 0.015];
/// Table 5 convergence factors.
pub const TABLE5_ETA: f64 = 2e-6;

#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ControllerConfig {
    pub mode: Mode,
    pub trajectory: TrajectoryKind,
    /// CSV path file, required when `trajectory == File`.
    pub trajectory_file: Option<PathBuf>,
    /// Communication step Ts, s.
    pub sample_period_s: f64,
    /// PID gains per axis (Eq. 40): V/deg, V/(deg·s), V/deg per sample (or V·s/deg, see
    /// `derivative_per_sample`).
    pub kp: [f64; JOINTS],
    pub ki: [f64; JOINTS],
    pub kd: [f64; JOINTS],
    /// LMS convergence factors per axis (Table 5), (V/deg)/deg² per sample.
    pub eta_p: [f64; JOINTS],
    pub eta_i: [f64; JOINTS],
    pub eta_d: [f64; JOINTS],
    /// ILC learning rate L per axis (Table 9), V/deg.
    pub learning_rate: [f64; JOINTS],
    /// Robust ILC (lead + zero-phase Q) instead of the paper's P-type.
    pub ilc_robust: bool,
    /// Phase lead δ of the robust ILC, samples.
    pub lead_samples: u32,
    /// Cut-off of the robust ILC's Q filter, Hz.
    pub q_cutoff_hz: f64,
    /// Learning updates after which the feed-forward is frozen.
    pub max_learning_trials: u32,
    /// u_w of Eqs. 40/41, V.
    pub valve_centre_v: f64,
    pub u_min_v: f64,
    pub u_max_v: f64,
    /// Derivative as per-sample difference (true) or per-second derivative (false).
    pub derivative_per_sample: bool,
    /// 1-based axis of the sine.
    pub sine_axis: usize,
    pub sine_frequency_hz: f64,
    pub sine_amplitude_rad: f64,
    pub sine_offset_rad: f64,
    /// Cut-off of the derivative low-pass, Hz.
    pub derivative_cutoff_hz: f64,
    /// Axes that adapt in `Mode::LmsPid` (the others run the fixed PID).
    pub lms_axes: [bool; JOINTS],
    /// Box limits of the LMS weights (W_p, W_i, W_d); the lower limit is 0.
    pub lms_w_max: [f64; 3],
    /// LMS leakage σ per sample.
    pub lms_leakage: f64,
    /// Posture held by the axes that the sine does not move, and the nominal path of `External`
    /// (and the IK seed of Cartesian CSV files), rad.
    pub hold_angles_rad: [f64; JOINTS],
    /// Trial period when the reference is external, s.
    pub external_period_s: f64,
    /// Bound on the ILC feed-forward, ± V.
    pub feedforward_limit_v: f64,
    /// Robust ILC: relative RMSE growth that rejects a trial (feed-forward restored, L halved).
    pub ilc_safeguard_tolerance: f64,
}

impl Default for ControllerConfig {
    /// Robust ILC on rehabilitation trajectory 1 with the Table 9 gains and learning rates.
    fn default() -> Self {
        ControllerConfig {
            mode: Mode::Ilc,
            trajectory: TrajectoryKind::Rehabilitation1,
            trajectory_file: None,
            sample_period_s: 0.01,
            kp: DEFAULT_KP,
            ki: DEFAULT_KI,
            kd: TABLE9_KD,
            eta_p: [TABLE5_ETA; JOINTS],
            eta_i: [TABLE5_ETA; JOINTS],
            eta_d: [TABLE5_ETA; JOINTS],
            learning_rate: TABLE9_LEARNING_RATE,
            ilc_robust: true,
            lead_samples: 10,
            q_cutoff_hz: 2.0,
            max_learning_trials: 20,
            valve_centre_v: 5.0,
            u_min_v: 0.0,
            u_max_v: 10.0,
            derivative_per_sample: true,
            sine_axis: 4,
            sine_frequency_hz: 0.066,
            sine_amplitude_rad: 30f64.to_radians(),
            sine_offset_rad: 50f64.to_radians(),
            derivative_cutoff_hz: 10.0,
            lms_axes: [true; JOINTS],
            lms_w_max: [2.0, 1.0, 1.0],
            lms_leakage: 0.0,
            hold_angles_rad: pam_kinematics::deg_to_rad(&REHABILITATION_1_INITIAL_DEG),
            external_period_s: 30.0,
            feedforward_limit_v: 5.0,
            ilc_safeguard_tolerance: 0.05,
        }
    }
}

/// Why a configuration or a parameter change was refused.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum ConfigError {
    #[error("unknown parameter `{0}`")]
    UnknownParameter(String),
    #[error("parameter `{name}` = {value} is not finite")]
    NotFinite { name: String, value: f64 },
    #[error("parameter `{name}` = {} is outside {min}..={max} {unit}", parameter_table::short(*value))]
    OutOfRange {
        name: String,
        value: f64,
        min: f64,
        max: f64,
        unit: &'static str,
    },
    #[error("parameter `{name}` = {value} must be an integer")]
    NotInteger { name: String, value: f64 },
    #[error("parameter `{0}` is a String: set it as text")]
    NotNumeric(String),
    #[error("parameter `{0}` is structural: it is fixed after initialization")]
    Structural(String),
    #[error("inconsistent configuration: {0}")]
    Inconsistent(String),
    #[error("trajectory: {0}")]
    Path(#[from] PathError),
}

static TABLE: LazyLock<ParameterTable<ControllerConfig>> = LazyLock::new(build_table);

/// The parameter table, in the order of the FMU's parameters.
fn build_table() -> ParameterTable<ControllerConfig> {
    let mut b = TableBuilder::new(ControllerConfig::default(), JOINTS);
    b.text(
        "trajectory_file",
        "CSV path (absolute, or relative to the FMU's resources/ folder) when trajectory = file",
        Source::Setting,
        |c| {
            c.trajectory_file
                .as_ref()
                .map(|p| p.display().to_string())
                .unwrap_or_default()
        },
        |c, text| c.trajectory_file = (!text.is_empty()).then(|| PathBuf::from(text)),
    );
    b.scalar(
        "mode",
        fixed_setting(Columns::enumeration(&MODE_TYPE)),
        &format!(
            "controller: {} (Eq. 40; Eqs. 41-43; Eq. 46 on the PID)",
            MODE_TYPE.numbered_items()
        ),
        |c| c.mode.item(),
        |c, v| c.mode = Mode::ALL[v as usize - 1].clone(),
    );
    b.scalar(
        "trajectory",
        fixed_setting(Columns::enumeration(&TRAJECTORY_TYPE)),
        &format!(
            "reference: {} (rehabilitation 1: Table 7, rehabilitation 2: Table 8)",
            TRAJECTORY_TYPE.numbered_items()
        ),
        |c| c.trajectory.item(),
        |c, v| c.trajectory = TrajectoryKind::ALL[v as usize - 1].clone(),
    );
    b.scalar(
        "sample_period",
        fixed_setting(real("s", 1e-4, 1.0)),
        "communication step Ts at which the controller is stepped",
        |c| c.sample_period_s,
        |c, v| c.sample_period_s = v,
    );
    b.scalar(
        "external.period",
        fixed_setting(real("s", 1e-3, 1e5)),
        "trial period when the reference is external (at most 1e7 samples of sample_period)",
        |c| c.external_period_s,
        |c, v| c.external_period_s = v,
    );
    // One block of rows per axis, axis by axis, as the FMU has always listed them.
    for axis in 0..JOINTS {
        axis_rows(&mut b, axis);
    }
    ilc_and_valve_rows(&mut b);
    pid_lms_and_sine_rows(&mut b);
    // Axis 1's K_p and K_i defaults are not Table 9's (see DEFAULT_KP).
    b.override_source("axis[1].kp", Source::Estimate);
    b.override_source("axis[1].ki", Source::Estimate);
    b.build()
}

/// The learning (`ilc.*`) and valve (`valve.*`) rows, in table order.
fn ilc_and_valve_rows(b: &mut TableBuilder<ControllerConfig>) {
    b.scalar(
        "ilc.robust",
        tunable_setting(Columns::boolean()),
        "1: robust ILC u = Q[u + L e(t + lead)]; 0: P-type ILC of Eq. 46",
        |c| flag(c.ilc_robust),
        |c, v| c.ilc_robust = v != 0.0,
    );
    b.scalar(
        "ilc.lead",
        tunable_setting(Columns::integer(0.0, 1000.0)),
        "phase lead of the robust ILC update, samples",
        |c| f64::from(c.lead_samples),
        |c, v| c.lead_samples = v as u32,
    );
    b.scalar(
        "ilc.q_cutoff",
        tunable_setting(real("Hz", 0.01, 500.0)),
        "cut-off of the zero-phase Butterworth Q filter of the robust ILC (below 1/(2 Ts))",
        |c| c.q_cutoff_hz,
        |c, v| c.q_cutoff_hz = v,
    );
    b.scalar(
        "ilc.max_trials",
        tunable_setting(Columns::integer(0.0, 1e6)),
        "learning updates after which the ILC feed-forward is frozen",
        |c| f64::from(c.max_learning_trials),
        |c, v| c.max_learning_trials = v as u32,
    );
    b.scalar(
        "ilc.feedforward_limit",
        tunable_setting(real("V", 0.0, 10.0)),
        "bound on the magnitude of the learned feed-forward",
        |c| c.feedforward_limit_v,
        |c, v| c.feedforward_limit_v = v,
    );
    b.scalar(
        "ilc.safeguard_tolerance",
        tunable_setting(real("", 0.0, 1e6)),
        "robust ILC: a trial whose RMSE exceeds the last accepted one by this fraction is rejected (feed-forward restored, that axis's L halved)",
        |c| c.ilc_safeguard_tolerance,
        |c, v| c.ilc_safeguard_tolerance = v,
    );
    b.scalar(
        "valve.centre",
        real("V", 0.0, 10.0).tunable().source(Source::Paper),
        "u_w: valve voltage of the closed centre (Eqs. 40/41)",
        |c| c.valve_centre_v,
        |c, v| c.valve_centre_v = v,
    );
    b.scalar(
        "valve.u_min",
        real("V", 0.0, 10.0).tunable().source(Source::Datasheet),
        "lower clamp of the valve voltage",
        |c| c.u_min_v,
        |c, v| c.u_min_v = v,
    );
    b.scalar(
        "valve.u_max",
        real("V", 0.0, 10.0).tunable().source(Source::Datasheet),
        "upper clamp of the valve voltage",
        |c| c.u_max_v,
        |c, v| c.u_max_v = v,
    );
}

/// The PID (`pid.*`), LMS (`lms.*`) and sine-trajectory (`sine.*`) rows, in table order.
fn pid_lms_and_sine_rows(b: &mut TableBuilder<ControllerConfig>) {
    b.scalar(
        "pid.derivative_per_sample",
        fixed_setting(Columns::boolean()),
        "1: derivative term is the per-sample difference e_k - e_(k-1); 0: (e_k - e_(k-1))/Ts",
        |c| flag(c.derivative_per_sample),
        |c, v| c.derivative_per_sample = v != 0.0,
    );
    b.scalar(
        "pid.derivative_cutoff",
        tunable_setting(real("Hz", 0.01, 1e4)),
        "cut-off of the first-order low-pass on the derivative",
        |c| c.derivative_cutoff_hz,
        |c, v| c.derivative_cutoff_hz = v,
    );
    b.scalar(
        "lms.w_max_p",
        tunable_setting(real("V/deg", 0.0, 100.0)),
        "upper box limit of the LMS weight W_p",
        |c| c.lms_w_max[0],
        |c, v| c.lms_w_max[0] = v,
    );
    b.scalar(
        "lms.w_max_i",
        tunable_setting(real("V/(deg.s)", 0.0, 1000.0)),
        "upper box limit of the LMS weight W_i",
        |c| c.lms_w_max[1],
        |c, v| c.lms_w_max[1] = v,
    );
    b.scalar(
        "lms.w_max_d",
        tunable_setting(real("V/deg", 0.0, 100.0)),
        "upper box limit of the LMS weight W_d",
        |c| c.lms_w_max[2],
        |c, v| c.lms_w_max[2] = v,
    );
    b.scalar(
        "lms.leakage",
        tunable_setting(real("", 0.0, 1.0)),
        "LMS leakage per sample: W <- (1 - leakage) W + eta e X",
        |c| c.lms_leakage,
        |c, v| c.lms_leakage = v,
    );
    b.scalar(
        "sine.axis",
        fixed_setting(Columns::integer(1.0, 4.0)),
        "axis (1..4) moved by the sine trajectory",
        |c| c.sine_axis as f64,
        |c, v| c.sine_axis = v as usize,
    );
    b.scalar(
        "sine.frequency",
        real("Hz", 1e-3, 10.0).source(Source::Paper),
        "sine frequency (section 3.1: 0.066 Hz), rounded to a whole number of samples per period",
        |c| c.sine_frequency_hz,
        |c, v| c.sine_frequency_hz = v,
    );
    b.scalar(
        "sine.amplitude",
        fixed_setting(real("rad", 0.0, std::f64::consts::PI)),
        "sine amplitude: q = offset - amplitude cos(2 pi f t)",
        |c| c.sine_amplitude_rad,
        |c, v| c.sine_amplitude_rad = v,
    );
    b.scalar(
        "sine.offset",
        fixed_setting(real("rad", -std::f64::consts::PI, std::f64::consts::PI)),
        "sine centre angle",
        |c| c.sine_offset_rad,
        |c, v| c.sine_offset_rad = v,
    );
}

fn real(unit: &'static str, min: f64, max: f64) -> Columns {
    Columns::real(unit, min, max)
}

/// A fixed row whose source is a setting of the controller.
fn fixed_setting(row: Columns) -> Columns {
    row.source(Source::Setting)
}

/// A tunable row whose source is a setting of the controller.
fn tunable_setting(row: Columns) -> Columns {
    row.tunable().source(Source::Setting)
}

/// The rows of one axis (0-based `axis`): gains, LMS factors, learning rate, LMS switch, hold angle.
fn axis_rows(b: &mut TableBuilder<ControllerConfig>, axis: usize) {
    // Each per-axis row is declared for one axis at a time so that the FMU keeps its axis-major order.
    macro_rules! row {
        ($name:literal, $row:expr, $description:literal, $field:ident) => {
            row!($name, $row, $description, |c, i| c.$field[i], |c, i, v| c
                .$field[i] =
                v)
        };
        ($name:literal, $row:expr, $description:literal, $get:expr, $set:expr) => {
            b.one_axis(
                concat!("axis[{axis}].", $name),
                $row,
                $description,
                $get,
                $set,
                axis,
            )
        };
    }
    let (lo, hi) = JOINT_LIMITS_DEG[axis];
    let gain = |unit, max| {
        Columns::real(unit, 0.0, max)
            .tunable()
            .source(Source::Paper)
    };
    row!(
        "kp",
        gain("V/deg", 100.0),
        "proportional gain K_p of axis {axis} (Eq. 40, Table 9)",
        kp
    );
    row!(
        "ki",
        gain("V/(deg.s)", 1000.0),
        "integral gain K_i of axis {axis} (Eq. 40, Table 9)",
        ki
    );
    row!(
        "kd",
        gain("V/deg", 100.0),
        "derivative gain K_d of axis {axis} (Eq. 40, Table 9); V/deg per sample, or V.s/deg when pid.derivative_per_sample = 0",
        kd
    );
    row!(
        "eta_p",
        gain("V/deg3", 1.0),
        "LMS convergence factor of W_p, axis {axis} (Table 5)",
        eta_p
    );
    row!(
        "eta_i",
        gain("V/(deg3.s)", 1.0),
        "LMS convergence factor of W_i, axis {axis} (Table 5)",
        eta_i
    );
    row!(
        "eta_d",
        gain("V/deg3", 1.0),
        "LMS convergence factor of W_d, axis {axis} (Table 5)",
        eta_d
    );
    row!(
        "learning_rate",
        gain("V/deg", 10.0),
        "ILC learning rate L of axis {axis} (Eq. 46, Table 9)",
        learning_rate
    );
    row!(
        "lms_enabled",
        Columns::boolean().source(Source::Setting),
        "1: axis {axis} adapts its gains in LMS-PID mode; 0: it runs the fixed PID",
        |c, i| flag(c.lms_axes[i]),
        |c, i, v| c.lms_axes[i] = v != 0.0
    );
    row!(
        "hold_angle",
        Columns::real("rad", lo.to_radians(), hi.to_radians()).source(Source::Paper),
        "angle at which the sine trajectory holds axis {axis} when it is not the sine axis; nominal posture for external references and IK seed for Cartesian files",
        hold_angles_rad
    );
}

fn config_error(e: TableError) -> ConfigError {
    match e {
        TableError::Unknown(name) => ConfigError::UnknownParameter(name),
        TableError::NotNumeric(name) => ConfigError::NotNumeric(name),
        TableError::NotText(name) => ConfigError::UnknownParameter(name),
        TableError::Value(e) => value_error(e),
    }
}

fn value_error(e: ValueError) -> ConfigError {
    match e {
        ValueError::NotFinite { name, value } => ConfigError::NotFinite { name, value },
        ValueError::OutOfRange {
            name,
            value,
            min,
            max,
            unit,
        } => ConfigError::OutOfRange {
            name,
            value,
            min,
            max,
            unit,
        },
        ValueError::NotInteger { name, value } => ConfigError::NotInteger { name, value },
    }
}

impl ControllerConfig {
    /// The typed parameter table (built once), in the order of the FMU's parameters.
    pub fn table() -> &'static ParameterTable<ControllerConfig> {
        &TABLE
    }

    /// The spec of the parameter named `name`.
    pub fn spec(name: &str) -> Option<&'static ParameterSpec> {
        TABLE.spec(name)
    }

    /// The value of a parameter by its structured name (booleans as 0/1, enumerations as their 1-based
    /// item number); `None` for an unknown name or the String `trajectory_file`.
    pub fn get(&self, name: &str) -> Option<f64> {
        TABLE.get(self, name)
    }

    /// Sets a parameter by name after checking its range; a change that makes the configuration
    /// inconsistent is refused and leaves the configuration unchanged.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ConfigError> {
        let mut candidate = self.clone();
        TABLE
            .set(&mut candidate, name, value)
            .map_err(config_error)?;
        candidate.validate()?;
        *self = candidate;
        Ok(())
    }

    /// Sets a String parameter (`trajectory_file`) by name.
    pub fn set_text(&mut self, name: &str, text: &str) -> Result<(), ConfigError> {
        TABLE.set_text(self, name, text).map_err(config_error)
    }

    /// Whether `name` is structural (`None` for an unknown name).
    pub fn is_structural(name: &str) -> Option<bool> {
        TABLE
            .spec(name)
            .map(|s| s.variability == Variability::Fixed)
    }

    /// The number of samples of one trial of the external reference: external.period / sample_period,
    /// rounded, at least 1; an error naming both values and the limit above [`MAX_TRIAL_SAMPLES`].
    pub fn external_trial_samples(&self) -> Result<usize, ConfigError> {
        trial_samples(
            "external.period",
            self.external_period_s,
            self.sample_period_s,
        )
    }

    /// Checks every parameter against its range and the cross-conditions between them.
    pub fn validate(&self) -> Result<(), ConfigError> {
        TABLE.check_all(self).map_err(value_error)?;
        let inconsistent = |m: String| Err(ConfigError::Inconsistent(m));
        if !(self.u_min_v < self.valve_centre_v && self.valve_centre_v < self.u_max_v) {
            return inconsistent(format!(
                "valve.u_min {} < valve.centre {} < valve.u_max {} does not hold",
                self.u_min_v, self.valve_centre_v, self.u_max_v
            ));
        }
        if self.q_cutoff_hz >= 0.5 / self.sample_period_s {
            return inconsistent(format!(
                "ilc.q_cutoff {} Hz is not below the Nyquist frequency {} Hz",
                self.q_cutoff_hz,
                0.5 / self.sample_period_s
            ));
        }
        if self.trajectory == TrajectoryKind::External {
            self.external_trial_samples()?;
        }
        if self.trajectory == TrajectoryKind::File && self.trajectory_file.is_none() {
            return inconsistent("trajectory File needs trajectory_file".into());
        }
        Ok(())
    }
}

/// The samples of one trial of `period_s` at `sample_period_s` (rounded, at least 1), refused above
/// [`MAX_TRIAL_SAMPLES`] with the values and the limit named (issue 9 item 1: 1e5 s at 1e-4 s asked for
/// 10⁹ samples, a 32 GB allocation that aborted the host).
pub fn trial_samples(
    what: &str,
    period_s: f64,
    sample_period_s: f64,
) -> Result<usize, ConfigError> {
    let samples = (period_s / sample_period_s).round().max(1.0);
    if samples.is_nan() || samples > MAX_TRIAL_SAMPLES as f64 {
        return Err(ConfigError::Inconsistent(format!(
            "{what} = {} s at sample_period = {} s gives {} samples per trial; a trial may hold at most {MAX_TRIAL_SAMPLES} samples",
            parameter_table::short(period_s),
            parameter_table::short(sample_period_s),
            parameter_table::short(samples)
        )));
    }
    Ok(samples as usize)
}
