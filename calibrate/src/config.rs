//! The calibration config (TOML), read with serde and checked so that every error names the key
//! (or the file and column) and says what was expected.
//!
//! ```toml
//! system = "../../dist/pam_arm_plant.fmu"   # .fmu, .ssp or .ssd; relative to this file
//! output = "synthetic-calibration"          # optional default for --out-dir
//!
//! [optimizer]                                # all optional
//! lhs_samples = 12          # Latin-hypercube points before the local search (0: start point only)
//! max_evaluations = 200     # runs of the whole experiment set, all phases together
//! time_budget = 600         # seconds of wall time (also --time-budget)
//! seed = 1
//! jobs = 0                  # parallel runs; 0: all cores
//!
//! [[parameters]]
//! name = "pam_arm_plant.axis[2].viscous_friction"   # component.variable
//! lower = 0.05
//! upper = 0.8
//! start = 0.2               # optional; default the middle (geometric middle with log = true)
//! log = true                # optional; search in log(value)
//!
//! [[experiments]]
//! name = "excitation"
//! input = "excitation-input.csv"          # optional: values of unconnected inputs
//! measured = "excitation-measured.csv"    # needed by [[experiments.signals]]; --data NAME=FILE
//! stop_time = 60.0                        # optional: the system's own otherwise
//! step = 0.01
//! parameters = { "pam_arm_plant.sensor_noise" = false }   # fixed overrides of this experiment
//! replay = { "pam_arm_plant.valve[1].u" = "controller.valve[1].u" }  # inputs from measured columns
//! algorithm = "gauss-seidel"              # optional: jacobi (default) or gauss-seidel
//!
//! [[experiments.signals]]                 # time-series residuals on the communication grid
//! model = "pam_arm_plant.joint[2].angle"
//! measured = "pam_arm_plant.sensor[2].angle"   # optional, default `model`
//! scale = 1e-3              # residual = weight * (model - measured) / scale
//! weight = 1.0
//! window = [1.0, 60.0]      # optional time window (s)
//!
//! [[experiments.targets]]                 # scalar targets computed from the run
//! kind = "ilc_min_rmse"     # ilc_rmse, ilc_min_rmse, ilc_best_trial, rmse, max_error, rise_time
//! axis = 1
//! target = 0.24
//! tolerance = 0.05          # residual = (value - target) / tolerance
//! ```

/// The longest time budget, in seconds (about 31 years; issue 20 finding 9: `inf` panicked).
pub const MAX_TIME_BUDGET: f64 = 1e9;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::{Error, Result};

mod check;

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    pub system: PathBuf,
    #[serde(default)]
    pub output: Option<PathBuf>,
    #[serde(default)]
    pub optimizer: OptimizerConfig,
    pub parameters: Vec<FitParameter>,
    pub experiments: Vec<ExperimentConfig>,
    /// `[intervals]`: which intervals are profiled (see `intervals.rs`).
    #[serde(default)]
    pub intervals: super::intervals::IntervalConfig,
    /// `[design]`: read by `pamsim design` (see `design.rs`).
    #[serde(default)]
    pub design: Option<toml::Table>,
    /// The folder relative paths are resolved in (the config file's folder); not read from TOML.
    #[serde(skip)]
    pub base: PathBuf,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OptimizerConfig {
    #[serde(default = "default_lhs_samples")]
    pub lhs_samples: usize,
    #[serde(default = "default_max_evaluations")]
    pub max_evaluations: usize,
    #[serde(default)]
    pub time_budget: Option<f64>,
    #[serde(default = "default_seed")]
    pub seed: u64,
    #[serde(default)]
    pub jobs: usize,
    /// Step of the finite-difference Jacobian in the optimizer's bounded coordinates (about the
    /// relative change of a parameter). 1e-3: smaller steps meet the adaptive plant integrator's
    /// error control and give a Jacobian too rough for the local search (measured on synthetic.toml:
    /// 1e-4 stalled at cost 3.6 with axis 3's viscous friction 70 % off; 1e-3 recovers all to 1e-4).
    #[serde(default = "default_difference_step")]
    pub difference_step: f64,
    /// Relative tolerance of the local search (cost and parameter changes).
    #[serde(default = "default_tolerance")]
    pub tolerance: f64,
}

fn default_lhs_samples() -> usize {
    12
}
fn default_max_evaluations() -> usize {
    300
}
fn default_seed() -> u64 {
    1
}
fn default_difference_step() -> f64 {
    1e-3
}
fn default_tolerance() -> f64 {
    1e-8
}

impl Default for OptimizerConfig {
    fn default() -> Self {
        OptimizerConfig {
            lhs_samples: default_lhs_samples(),
            max_evaluations: default_max_evaluations(),
            time_budget: None,
            seed: default_seed(),
            jobs: 0,
            difference_step: default_difference_step(),
            tolerance: default_tolerance(),
        }
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitParameter {
    pub name: String,
    pub lower: f64,
    pub upper: f64,
    #[serde(default)]
    pub start: Option<f64>,
    #[serde(default)]
    pub log: bool,
}

impl FitParameter {
    /// The start value: given, else the (geometric, with `log`) middle of the bounds.
    pub fn start_value(&self) -> f64 {
        self.start.unwrap_or(if self.log {
            (self.lower * self.upper).sqrt()
        } else {
            0.5 * (self.lower + self.upper)
        })
    }

    /// Position of `value` in [0, 1] between the bounds (in log space with `log`).
    pub fn to_unit(&self, value: f64) -> f64 {
        if self.log {
            (value.ln() - self.lower.ln()) / (self.upper.ln() - self.lower.ln())
        } else {
            (value - self.lower) / (self.upper - self.lower)
        }
    }

    /// The value at position `unit` in [0, 1] between the bounds.
    pub fn from_unit(&self, unit: f64) -> f64 {
        let unit = unit.clamp(0.0, 1.0);
        if self.log {
            (self.lower.ln() + unit * (self.upper.ln() - self.lower.ln())).exp()
        } else {
            self.lower + unit * (self.upper - self.lower)
        }
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExperimentConfig {
    pub name: String,
    #[serde(default)]
    pub input: Option<PathBuf>,
    #[serde(default)]
    pub measured: Option<PathBuf>,
    /// Inputs of the system driven by columns of the measured file (`input = "measured column"`):
    /// a logged closed-loop run replayed open loop (the model driven by the recorded commands).
    #[serde(default)]
    pub replay: BTreeMap<String, String>,
    #[serde(default)]
    pub start_time: Option<f64>,
    #[serde(default)]
    pub stop_time: Option<f64>,
    #[serde(default)]
    pub step: Option<f64>,
    #[serde(default)]
    pub parameters: BTreeMap<String, toml::Value>,
    /// The master algorithm of this experiment's runs (default: pamsim's, Jacobi).
    #[serde(default)]
    pub algorithm: Option<AlgorithmName>,
    #[serde(default)]
    pub signals: Vec<SignalConfig>,
    #[serde(default)]
    pub targets: Vec<TargetConfig>,
}

/// `algorithm = "jacobi" | "gauss-seidel"` of an experiment (pamsim run's `--algorithm`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AlgorithmName {
    Jacobi,
    GaussSeidel,
}

impl AlgorithmName {
    pub fn algorithm(self) -> cosim::algorithms::AlgorithmKind {
        match self {
            Self::Jacobi => cosim::algorithms::AlgorithmKind::Jacobi,
            Self::GaussSeidel => cosim::algorithms::AlgorithmKind::GaussSeidel,
        }
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SignalConfig {
    pub model: String,
    #[serde(default)]
    pub measured: Option<String>,
    #[serde(default = "one")]
    pub weight: f64,
    #[serde(default = "one")]
    pub scale: f64,
    #[serde(default)]
    pub window: Option<[f64; 2]>,
}

fn one() -> f64 {
    1.0
}

impl SignalConfig {
    pub fn measured_column(&self) -> &str {
        self.measured.as_deref().unwrap_or(&self.model)
    }
}

/// What a scalar target computes from a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TargetKind {
    /// RMSE of axis `axis` in ILC trial `trial` (the controller's `rmse[i]` at the trial's end; deg for rad).
    IlcRmse,
    /// The smallest RMSE of axis `axis` over all finished trials.
    IlcMinRmse,
    /// The trial where that smallest RMSE occurs (soft target: give it a wide tolerance).
    IlcBestTrial,
    /// RMSE of `reference - actual` over the window (times `factor`).
    Rmse,
    /// Largest |reference - actual| over the window (times `factor`).
    MaxError,
    /// Time from the window start until `actual` first covers `fraction` of its change over the window.
    RiseTime,
}

impl TargetKind {
    pub fn as_str(self) -> &'static str {
        match self {
            TargetKind::IlcRmse => "ilc_rmse",
            TargetKind::IlcMinRmse => "ilc_min_rmse",
            TargetKind::IlcBestTrial => "ilc_best_trial",
            TargetKind::Rmse => "rmse",
            TargetKind::MaxError => "max_error",
            TargetKind::RiseTime => "rise_time",
        }
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TargetConfig {
    #[serde(default)]
    pub name: Option<String>,
    pub kind: TargetKind,
    pub target: f64,
    pub tolerance: f64,
    #[serde(default)]
    pub axis: Option<usize>,
    #[serde(default)]
    pub trial: Option<i32>,
    #[serde(default)]
    pub reference: Option<String>,
    #[serde(default)]
    pub actual: Option<String>,
    #[serde(default)]
    pub window: Option<[f64; 2]>,
    /// Factor applied to rmse / max_error values (e.g. 57.29577951308232 for rad -> deg).
    #[serde(default = "one")]
    pub factor: f64,
    /// Fraction of the change for rise_time (default 0.9).
    #[serde(default)]
    pub fraction: Option<f64>,
}

impl TargetConfig {
    pub fn label(&self) -> String {
        if let Some(name) = &self.name {
            return name.clone();
        }
        match self.kind {
            TargetKind::IlcRmse => format!(
                "ilc_rmse axis {} trial {}",
                self.axis.unwrap_or(0),
                self.trial.unwrap_or(0)
            ),
            TargetKind::IlcMinRmse | TargetKind::IlcBestTrial => {
                format!("{} axis {}", self.kind.as_str(), self.axis.unwrap_or(0))
            }
            _ => format!(
                "{} {}",
                self.kind.as_str(),
                self.actual.as_deref().unwrap_or("")
            ),
        }
    }
}

impl Config {
    /// Parses TOML text; relative paths are resolved against `base`.
    pub fn parse(text: &str, base: &Path) -> Result<Config> {
        let mut config: Config =
            toml::from_str(text).map_err(|e| Error::Usage(format!("calibration config: {e}")))?;
        config.base = base.to_path_buf();
        config.check()?;
        Ok(config)
    }

    pub fn read(path: &Path) -> Result<Config> {
        // The one rule for a user's file: regular (a FIFO is refused, not waited on), size-limited.
        let text = fmi_import::archive::read_user_text(path, fmi_import::archive::USER_FILE_LIMIT)?;
        let base = path
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_else(|| PathBuf::from("."));
        Config::parse(&text, &base).map_err(|e| match e {
            Error::Usage(message) => Error::Usage(format!("{}: {message}", path.display())),
            other => other,
        })
    }

    /// A path of the config resolved against its folder.
    pub fn resolve(&self, path: &Path) -> PathBuf {
        if path.is_absolute() {
            path.to_path_buf()
        } else {
            self.base.join(path)
        }
    }

    /// The experiment names, for messages (`a, b`).
    pub fn experiment_list(&self) -> String {
        (self.experiments.iter())
            .map(|e| e.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// Names of the fitted parameters in config order.
    pub fn parameter_names(&self) -> Vec<String> {
        self.parameters.iter().map(|p| p.name.clone()).collect()
    }
}

/// A TOML value as the text pamsim's parameter overrides take.
pub fn parameter_text(value: &toml::Value) -> std::result::Result<String, String> {
    match value {
        toml::Value::String(s) => Ok(s.clone()),
        toml::Value::Integer(i) => Ok(i.to_string()),
        toml::Value::Float(f) => Ok(format!("{f:?}")),
        toml::Value::Boolean(b) => Ok(b.to_string()),
        other => Err(format!(
            "expected a number, boolean or string, got {}",
            other.type_str()
        )),
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A minimal config (also the base of `design.rs`'s tests).
    pub(crate) const MINIMAL: &str = r#"
system = "plant.fmu"
[[parameters]]
name = "plant.k"
lower = 1.0
upper = 4.0
[[experiments]]
name = "step"
measured = "step.csv"
[[experiments.signals]]
model = "plant.y"
"#;

    fn error_of(text: &str) -> String {
        Config::parse(text, Path::new("/base"))
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn a_minimal_config_reads_with_defaults() {
        let config = Config::parse(MINIMAL, Path::new("/base")).unwrap();
        assert_eq!(config.parameters[0].start_value(), 2.5);
        assert_eq!(config.optimizer.lhs_samples, 12);
        assert_eq!(
            config.resolve(&config.experiments[0].measured.clone().unwrap()),
            PathBuf::from("/base/step.csv")
        );
        assert_eq!(
            config.experiments[0].signals[0].measured_column(),
            "plant.y"
        );
    }

    #[test]
    fn an_experiment_names_its_master_algorithm() {
        let config = Config::parse(MINIMAL, Path::new("/base")).unwrap();
        assert_eq!(config.experiments[0].algorithm, None);
        let text = MINIMAL.replace(
            "name = \"step\"\n",
            "name = \"step\"\nalgorithm = \"gauss-seidel\"\n",
        );
        let config = Config::parse(&text, Path::new("/base")).unwrap();
        assert_eq!(
            config.experiments[0]
                .algorithm
                .map(AlgorithmName::algorithm),
            Some(cosim::algorithms::AlgorithmKind::GaussSeidel)
        );
        let error = error_of(&text.replace("gauss-seidel", "newton"));
        assert!(
            error.contains("newton") && error.contains("gauss-seidel"),
            "{error}"
        );
    }

    /// Issue 20 finding 9: `optimizer.time_budget = inf` (or 1e300) panicked converting to a Duration.
    #[test]
    fn bug9_a_time_budget_beyond_the_limit_is_refused() {
        for budget in ["inf", "1e300", "nan", "0.0"] {
            let error = error_of(&format!("{MINIMAL}\n[optimizer]\ntime_budget = {budget}\n"));
            assert!(error.contains("optimizer.time_budget"), "{budget}: {error}");
            assert!(error.contains("seconds <= 1e9"), "{budget}: {error}");
        }
    }

    #[test]
    fn a_misspelt_key_is_named() {
        let error = error_of(&MINIMAL.replace("upper = 4.0", "uper = 4.0"));
        assert!(error.contains("uper"), "{error}");
    }

    #[test]
    fn bounds_and_start_errors_name_the_parameter_and_the_limit() {
        let error = error_of(&MINIMAL.replace("upper = 4.0", "upper = 0.5"));
        assert!(
            error.contains("plant.k") && error.contains("lower < upper"),
            "{error}"
        );
        let error = error_of(&MINIMAL.replace("upper = 4.0", "upper = 4.0\nstart = 9.0"));
        assert!(error.contains(".start") && error.contains("[1, 4]") && error.contains('9'));
        let error = error_of(&MINIMAL.replace("lower = 1.0", "lower = -1.0\nlog = true"));
        assert!(
            error.contains("lower > 0") && error.contains("-1"),
            "{error}"
        );
    }

    #[test]
    fn signals_without_a_measured_file_are_refused() {
        let error = error_of(&MINIMAL.replace("measured = \"step.csv\"\n", ""));
        assert!(
            error.contains("measured") && error.contains("--data"),
            "{error}"
        );
    }

    #[test]
    fn target_errors_name_the_missing_key() {
        let text = MINIMAL.replace(
            "[[experiments.signals]]\nmodel = \"plant.y\"\n",
            "[[experiments.targets]]\nkind = \"ilc_rmse\"\naxis = 1\ntarget = 0.3\ntolerance = 0.1\n",
        );
        let error = error_of(&text);
        assert!(error.contains(".trial"), "{error}");
        let error = error_of(&text.replace("ilc_rmse", "rmse_of_everything"));
        assert!(error.contains("rmse_of_everything"), "{error}");
        let error = error_of(&text.replace("tolerance = 0.1", "tolerance = 0.0"));
        assert!(
            error.contains("tolerance") && error.contains("got 0"),
            "{error}"
        );
    }

    #[test]
    fn unit_coordinates_round_trip_in_log_space() {
        let p = FitParameter {
            name: "a.b".into(),
            lower: 1e-3,
            upper: 1e-1,
            start: None,
            log: true,
        };
        assert!((p.start_value() - 1e-2).abs() < 1e-15);
        assert!((p.to_unit(1e-2) - 0.5).abs() < 1e-12);
        assert!((p.from_unit(p.to_unit(0.037)) - 0.037).abs() < 1e-15);
    }
}
