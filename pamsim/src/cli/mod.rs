//! The `pamsim` command line: the arguments (clap) and the dispatch, one module per subcommand.
//! Errors are mapped to exit codes in exactly one place, [`crate::error::exit_code`].

mod calibrate_cmd;
mod design_cmd;
mod info;
mod paths;
mod run;
mod ssp_cmd;
mod sweep;
mod validate;

pub use calibrate_cmd::CalibrateArgs;

use std::io::Write;
use std::path::{Path, PathBuf};

use clap::{Args, Parser, Subcommand, ValueEnum};
use model_description::{Causality, ModelDescription, VariableType};

use cosim::algorithms::AlgorithmKind;
use cosim::results::{CsvRecorder, InputTable};
use cosim::simulation::{
    IlcObserver, MemoryRecorder, Observer, Outcome, ProgressObserver, RunOptions, Simulation, Stop,
};
use cosim::sweep::{
    Shard, SweepOptions, SweepParameter, merge_summaries, run_csv_name, run_sweep_with, shard_line,
    summary_header, summary_line, sweep_fingerprint,
};
use fmi_import::Fmu;
use ssp::{SspWriter, SystemFile};

use crate::error::{Error, Result, cosim_exit_code, exit_code};
use crate::interrupt;

/// The default of `--call-timeout`: 60 s (the rig FMU waits up to its 60 s `rig.timeout`).
pub const DEFAULT_CALL_TIMEOUT_S: f64 = 60.0;

#[derive(Debug, Parser)]
#[command(
    name = "pamsim",
    version,
    about = "FMI 2.0 Co-Simulation master: FMUs, SSP systems, experiments"
)]
pub struct Cli {
    /// More log output (-v: FMU info messages, -vv: debug, -vvv: every FMI call with its arguments
    /// and status).
    #[arg(short, long, action = clap::ArgAction::Count, global = true)]
    pub verbose: u8,
    /// Time limit of one FMU call in seconds (0: none). A call that does not return in time is
    /// reported with the FMU, instance and function; pamsim then removes its temporary folders and
    /// exits with code 1.
    #[arg(long, global = true, value_name = "SECONDS", default_value_t = DEFAULT_CALL_TIMEOUT_S)]
    pub call_timeout: f64,
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Show what an FMU is: model, capabilities, default experiment, variables (like `fmpy info`).
    Info { fmu: PathBuf },
    /// Check an FMU's archive, model description and library, or an SSP system (its SSP rules and
    /// each component FMU): errors and warnings, each naming its rule and section; exit 3 on an
    /// error.
    Validate {
        fmu: PathBuf,
        /// Refuse (exit 3) on warnings too.
        #[arg(long)]
        strict: bool,
    },
    /// Run a system (.ssp, .ssd or a single .fmu).
    Run {
        system: PathBuf,
        #[command(flatten)]
        run: RunArgs,
        /// Results CSV.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Results plot (PNG).
        #[arg(long)]
        plot: Option<PathBuf>,
        /// Parameter `component.variable=value` (repeat).
        #[arg(long = "param")]
        params: Vec<String>,
    },
    /// Run a system once per parameter combination, in parallel; one CSV per run and a summary.
    /// `pamsim sweep merge` joins the summaries of the shards of a sweep.
    #[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
    Sweep(Box<SweepCommand>),
    /// The emulated PAM arm rig (a DCP 1.0 slave with the plant physics); `pamsim rig --help`.
    #[command(disable_help_flag = true)]
    Rig {
        /// Arguments of the rig emulator (see `pamsim rig --help`).
        #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
        args: Vec<String>,
    },
    /// Fit parameters of a system to measured logs and targets (see docs/calibrate.md).
    Calibrate(CalibrateArgs),
    /// Design an excitation that identifies a config's parameters (see docs/calibrate.md).
    Design(design_cmd::DesignArgs),
    /// SSP files.
    Ssp {
        #[command(subcommand)]
        command: SspCommand,
    },
}

#[derive(Debug, Args)]
pub struct SweepCommand {
    #[command(subcommand)]
    pub merge: Option<SweepSubcommand>,
    #[command(flatten)]
    pub run: SweepArgs,
}

#[derive(Debug, Subcommand)]
pub enum SweepSubcommand {
    /// Join the shard summaries (`summary-I-of-N.csv`, any order) of one sweep into the summary the
    /// unsharded sweep writes; checks that every shard and every run is there exactly once.
    Merge {
        /// The shard summaries.
        #[arg(required = true)]
        summaries: Vec<PathBuf>,
        /// The merged summary (e.g. DIR/summary.csv).
        #[arg(long)]
        out: PathBuf,
        /// Merge even when runs did not finish (`interrupted`, `not run`); by default they are
        /// refused and named.
        #[arg(long)]
        allow_incomplete: bool,
    },
}

#[derive(Debug, Args)]
pub struct SweepArgs {
    /// The system (.ssp, .ssd or .fmu).
    #[arg(required = true)]
    pub system: Option<PathBuf>,
    /// Sweep dimension `component.variable=v1,v2,...` (several: all combinations).
    #[arg(long = "param", required = true)]
    pub sweep: Vec<SweepParameter>,
    #[command(flatten)]
    pub run: RunArgs,
    /// Fixed parameter `component.variable=value` for every run.
    #[arg(long = "set")]
    pub fixed: Vec<String>,
    /// Folder for run-NNN.csv and summary.csv (summary-I-of-N.csv for a shard).
    #[arg(long, default_value = "sweep")]
    pub out_dir: PathBuf,
    /// Parallel runs (0: all cores).
    #[arg(long, default_value_t = 0)]
    pub jobs: usize,
    /// Run only shard I of N (runs n with (n - 1) mod N = I - 1), e.g. `--shard 2/8`.
    #[arg(long)]
    pub shard: Option<Shard>,
}

#[derive(Debug, Subcommand)]
pub enum SspCommand {
    /// Write an .ssp from FMUs, connections and parameter values.
    Create {
        out: PathBuf,
        /// Component `name=path/to.fmu` (repeat).
        #[arg(long = "fmu", required = true)]
        fmus: Vec<String>,
        /// Connect every output of A to the same-named input of B and back: `A:B`.
        #[arg(long = "connect-by-name")]
        connect_by_name: Vec<String>,
        /// One connection `A.output:B.input` (component names have no dots).
        #[arg(long = "connect")]
        connect: Vec<String>,
        /// Parameter `component.variable=value`.
        #[arg(long = "param")]
        params: Vec<String>,
        /// The system's name (written as an identifier, e.g. `rehab-ilc` as `rehab_ilc`).
        #[arg(long)]
        name: Option<String>,
        /// A human-readable description of the system (default: the name).
        #[arg(long)]
        description: Option<String>,
        #[arg(long)]
        start_time: Option<f64>,
        #[arg(long)]
        stop_time: Option<f64>,
        #[arg(long)]
        step: Option<f64>,
    },
    /// Print an SSP's components, connections and parameters.
    Show { system: PathBuf },
}

#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum AlgorithmArg {
    Jacobi,
    GaussSeidel,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ModeArg {
    /// Co-Simulation: the FMU integrates itself.
    Cs,
    /// Model Exchange: pamsim integrates the FMU (see --solver, --tolerance).
    Me,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum SolverArg {
    /// Dormand-Prince 5(4), explicit: non-stiff models.
    Dopri5,
    /// Rosenbrock 2(3) (Shampine-Reichelt), linearly implicit, L-stable: stiff models.
    Rosenbrock,
}

#[derive(Debug, Args)]
pub struct RunArgs {
    /// The interface of FMUs that offer both Co-Simulation and Model Exchange.
    #[arg(long, value_enum, default_value = "cs")]
    pub mode: ModeArg,
    /// Model Exchange: the solver's relative tolerance (absolute: this times each state's nominal).
    #[arg(long, default_value_t = 1e-6)]
    pub tolerance: f64,
    /// Model Exchange: the solver.
    #[arg(long, value_enum, default_value = "dopri5")]
    pub solver: SolverArg,
    #[arg(long)]
    pub start_time: Option<f64>,
    #[arg(long)]
    pub stop_time: Option<f64>,
    /// Communication step size.
    #[arg(long)]
    pub step: Option<f64>,
    #[arg(long, value_enum, default_value = "jacobi")]
    pub algorithm: AlgorithmArg,
    /// CSV with values for unconnected inputs (`time`, `component.variable`, ...).
    #[arg(long)]
    pub input: Option<PathBuf>,
    /// SSP parameter set (`.ssv`, names `component.variable`) applied before the `--param`s.
    #[arg(long)]
    pub parameter_set: Option<PathBuf>,
    /// Record every N-th step (N >= 1; issue 20 finding 18: 0 acted as 1).
    #[arg(long, default_value_t = 1, value_parser = parse_decimate)]
    pub decimate: usize,
    /// Turn on the FMUs' own logging (fmi2Instantiate loggingOn).
    #[arg(long)]
    pub fmu_logging: bool,
    #[arg(long)]
    pub no_progress: bool,
    /// Accept a run that a component ended early with fmi2Discard (exit 0 with a warning instead
    /// of exit 1).
    #[arg(long)]
    pub accept_discard: bool,
    /// Refuse an FMU whose model description breaks any rule of the standard (warnings too), not
    /// only those that make a correct run impossible.
    #[arg(long)]
    pub strict: bool,
}

fn key_value(text: &str) -> Result<(String, String)> {
    let (key, value) = text
        .split_once('=')
        .ok_or_else(|| Error::Usage(format!("`{text}` is not name=value")))?;
    Ok((key.trim().to_string(), value.trim().to_string()))
}

struct StderrLogger {
    level: log::LevelFilter,
}

impl log::Log for StderrLogger {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        metadata.level() <= self.level
    }
    fn log(&self, record: &log::Record) {
        if self.enabled(record.metadata()) {
            let text = model_description::text::compact_numbers(&record.args().to_string());
            eprintln!("{:<5} {text}", record.level());
        }
    }
    fn flush(&self) {}
}

/// Parses the arguments, runs the command and returns the exit code.
pub fn main_with_args(args: impl IntoIterator<Item = std::ffi::OsString>) -> i32 {
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(error) => {
            let _ = error.print();
            return if error.use_stderr() { 2 } else { 0 };
        }
    };
    let level = match cli.verbose {
        0 => log::LevelFilter::Warn,
        1 => log::LevelFilter::Info,
        2 => log::LevelFilter::Debug,
        _ => log::LevelFilter::Trace,
    };
    let _ = log::set_logger(Box::leak(Box::new(StderrLogger { level })))
        .map(|_| log::set_max_level(level));
    // At most 1e9 s (issue 20 finding 9: 1e20 panicked converting to a Duration).
    if !(cli.call_timeout.is_finite() && (0.0..=1e9).contains(&cli.call_timeout)) {
        eprintln!(
            "error: --call-timeout {:e} must be a number of seconds from 0 to 1e9 (0: no limit)",
            cli.call_timeout
        );
        return 2;
    }
    fmi_import::set_call_timeout(
        (cli.call_timeout > 0.0).then(|| std::time::Duration::from_secs_f64(cli.call_timeout)),
    );
    // Every archive is extracted below one private folder, removed on exit and on signals.
    let _temporary = match interrupt::install() {
        Ok(guard) => guard,
        Err(error) => {
            eprintln!("error: cannot create a temporary folder: {error}");
            return 4;
        }
    };
    match run_command(cli.command) {
        Ok(code) => code,
        Err(error) => {
            // Numbers short: no 300-digit number in any message (issue 20 finding 16).
            eprintln!(
                "error: {}",
                model_description::text::compact_numbers(&error.to_string())
            );
            exit_code(&error)
        }
    }
}

fn run_command(command: Command) -> Result<i32> {
    // Outputs declared and the named inputs checked against them before anything is read.
    paths::guard(&command)?;
    match command {
        Command::Info { fmu } => info::command(&fmu),
        Command::Validate { fmu, strict } => validate::command(&fmu, strict),
        Command::Run {
            system,
            run,
            out,
            plot,
            params,
        } => run::command(&system, &run, out.as_deref(), plot.as_deref(), &params),
        Command::Sweep(command) => sweep::command(*command),
        Command::Rig { args } => Ok(
            if rig_emulator::run_cli(&args) == std::process::ExitCode::SUCCESS {
                0
            } else {
                1
            },
        ),
        Command::Calibrate(args) => calibrate_cmd::command(args),
        Command::Design(args) => design_cmd::command(args),
        Command::Ssp { command } => ssp_cmd::command(command),
    }
}

/// `--decimate N`: a whole number of steps, at least 1.
fn parse_decimate(text: &str) -> std::result::Result<usize, String> {
    match text.parse::<usize>() {
        Ok(0) => Err("0: record every N-th step needs N >= 1".into()),
        Ok(n) => Ok(n),
        Err(_) => Err(format!("`{text}` is not a whole number >= 1")),
    }
}
