//! The `pamsim` command line. Arguments are parsed here into typed options; errors are mapped to
//! exit codes in exactly one place, [`exit_code`].

use std::io::Write;
use std::path::{Path, PathBuf};

use clap::{Args, Parser, Subcommand, ValueEnum};
use model_description::{Causality, ModelDescription, VariableType};

use crate::algorithms::AlgorithmKind;
use crate::importer::{Fmu, read_model_description_from_fmu};
use crate::results::{CsvRecorder, InputTable};
use crate::simulation::{
    IlcObserver, MemoryRecorder, Observer, Outcome, ProgressObserver, RunOptions, Simulation, Stop,
    interrupt,
};
use crate::sweep::{
    Shard, SweepOptions, SweepParameter, merge_summaries, run_csv_name, run_sweep_with, shard_line,
    summary_header, summary_line, sweep_fingerprint,
};
use crate::system::{SspWriter, SystemFile};
use crate::{Error, Result};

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
    /// each component FMU); exit 3 if a problem is found.
    Validate { fmu: PathBuf },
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
    Calibrate(crate::calibrate::CalibrateArgs),
    /// Design an excitation that identifies a config's parameters (see docs/calibrate.md).
    Design(crate::calibrate::design::DesignArgs),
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

#[derive(Debug, Args)]
pub struct RunArgs {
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
    /// Record every N-th step.
    #[arg(long, default_value_t = 1)]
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
}

fn key_value(text: &str) -> Result<(String, String)> {
    let (key, value) = text
        .split_once('=')
        .ok_or_else(|| Error::Usage(format!("`{text}` is not name=value")))?;
    Ok((key.trim().to_string(), value.trim().to_string()))
}

impl RunArgs {
    fn options(&self, params: &[String]) -> Result<RunOptions> {
        Ok(RunOptions {
            algorithm: match self.algorithm {
                AlgorithmArg::Jacobi => AlgorithmKind::Jacobi,
                AlgorithmArg::GaussSeidel => AlgorithmKind::GaussSeidel,
            },
            start_time: self.start_time,
            stop_time: self.stop_time,
            step_size: self.step,
            decimation: self.decimate,
            inputs: self.input.as_deref().map(InputTable::read).transpose()?,
            parameters: parameter_set_values(self.parameter_set.as_deref())?
                .into_iter()
                .chain(
                    params
                        .iter()
                        .map(|p| key_value(p))
                        .collect::<Result<Vec<_>>>()?,
                )
                .collect(),
            logging_on: self.fmu_logging,
            progress: !self.no_progress,
        })
    }
}

/// The `component.variable` = value pairs of an `.ssv` file (for `--parameter-set`).
fn parameter_set_values(path: Option<&Path>) -> Result<Vec<(String, String)>> {
    let Some(path) = path else {
        return Ok(Vec::new());
    };
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    Ok(crate::system::read_ssv_text(&text)
        .map_err(|e| Error::Usage(format!("--parameter-set {}: {e}", path.display())))?
        .into_iter()
        .map(|(name, _, value)| (name, value))
        .collect())
}

/// The one mapping from errors to exit codes: 2 usage, 3 validation problems, 4 files and archives,
/// 5 FMU loading, 1 a failed simulation (also one ended by fmi2Discard without
/// `--accept-discard`), 130 interrupted by a signal.
pub fn exit_code(error: &Error) -> i32 {
    match error {
        Error::Usage(_) => 2,
        Error::Validation(_) => 3,
        Error::Io { .. } | Error::Archive { .. } | Error::System(_) => 4,
        Error::ModelDescription { .. } | Error::Library { .. } => 5,
        Error::Discard { .. } | Error::Fmi { .. } | Error::Unsupported { .. } => 1,
        Error::Interrupted => interrupt::EXIT_CODE,
    }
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
            eprintln!("{:<5} {}", record.level(), record.args());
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
    if !(cli.call_timeout.is_finite() && cli.call_timeout >= 0.0) {
        eprintln!(
            "error: --call-timeout {} must be a number of seconds >= 0 (0: no limit)",
            cli.call_timeout
        );
        return 2;
    }
    crate::importer::set_call_timeout(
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
            eprintln!("error: {error}");
            exit_code(&error)
        }
    }
}

fn run_command(command: Command) -> Result<i32> {
    match command {
        Command::Info { fmu } => {
            let description = read_model_description_from_fmu(&fmu)?;
            print!("{}", info_text(&description));
            Ok(0)
        }
        Command::Validate { fmu } => {
            let problems = if is_system_path(&fmu) {
                validate_system(&fmu)
            } else {
                validate_fmu(&fmu)
            };
            if problems.is_empty() {
                println!("{}: no problems found", fmu.display());
                Ok(0)
            } else {
                for problem in &problems {
                    println!("{problem}");
                }
                Err(Error::Validation(format!(
                    "{}: {} problem(s)",
                    fmu.display(),
                    problems.len()
                )))
            }
        }
        Command::Run {
            system,
            run,
            out,
            plot,
            params,
        } => {
            let options = run.options(&params)?;
            let file = SystemFile::open_any(&system)?;
            let mut outputs: Vec<(&str, PathBuf)> = Vec::new();
            if let Some(out) = &out {
                outputs.push(("--out", out.clone()));
            }
            if let Some(plot) = &plot {
                outputs.push(("--plot", plot.clone()));
                outputs.push(("--plot (RMSE figure)", crate::plot::rmse_plot_path(plot)));
            }
            check_outputs(&outputs, &input_paths(&file, run.input.as_deref()))?;
            let mut simulation = Simulation::new(&file, options)?;
            run_and_report(&mut simulation, &run, out.as_deref(), plot.as_deref())
        }
        Command::Sweep(command) => match command.merge {
            Some(SweepSubcommand::Merge { summaries, out }) => {
                check_outputs(&[("--out", out.clone())], &summaries)?;
                let merged = merge_summaries(&summaries)?;
                std::fs::write(&out, merged).map_err(|e| Error::io(&out, e))?;
                println!("wrote {}", out.display());
                Ok(0)
            }
            None => sweep_command(command.run),
        },
        Command::Rig { args } => Ok(
            if rig_emulator::run_cli(&args) == std::process::ExitCode::SUCCESS {
                0
            } else {
                1
            },
        ),
        Command::Calibrate(args) => crate::calibrate::run_cli(&args),
        Command::Design(args) => crate::calibrate::design::run_cli(&args),
        Command::Ssp { command } => match command {
            SspCommand::Create {
                out,
                fmus,
                connect_by_name,
                connect,
                params,
                name,
                description,
                start_time,
                stop_time,
                step,
            } => {
                let default_name = out
                    .file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_else(|| "system".into());
                let mut writer = SspWriter::new(name.as_deref().unwrap_or(&default_name));
                writer.description = description;
                for fmu in &fmus {
                    let (component, path) = key_value(fmu)?;
                    writer.add_fmu(&component, Path::new(&path))?;
                }
                for pair in &connect_by_name {
                    let (a, b) = pair.split_once(':').ok_or_else(|| {
                        Error::Usage(format!("--connect-by-name `{pair}` is not A:B"))
                    })?;
                    let count = writer.connect_by_name(a, b)?;
                    if count == 0 {
                        return Err(Error::Usage(format!(
                            "--connect-by-name {pair}: no output of one matches an input of the other"
                        )));
                    }
                    eprintln!("{pair}: {count} connections by name");
                }
                for connection in &connect {
                    let (start, end) = connection.split_once(':').ok_or_else(|| {
                        Error::Usage(format!("--connect `{connection}` is not A.out:B.in"))
                    })?;
                    let split = |s: &str| {
                        s.split_once('.')
                            .map(|(c, v)| (c.to_string(), v.to_string()))
                            .ok_or_else(|| Error::Usage(format!("`{s}` is not component.variable")))
                    };
                    let ((a, output), (b, input)) = (split(start)?, split(end)?);
                    writer.connect(&a, &output, &b, &input)?;
                }
                for parameter in &params {
                    let (name, value) = key_value(parameter)?;
                    writer.set_parameter(&name, &value)?;
                }
                writer.experiment = crate::system::Experiment {
                    start_time,
                    stop_time,
                    step_size: step,
                };
                writer.write(&out)?;
                println!("wrote {}", out.display());
                Ok(0)
            }
            SspCommand::Show { system } => {
                let file = SystemFile::open(&system)?;
                let system = &file.system;
                println!("system {}", system.name);
                for component in &system.components {
                    println!(
                        "  component {} ({}) {} connectors",
                        component.name,
                        component.source,
                        component.connectors.len()
                    );
                }
                for c in &system.connections {
                    println!(
                        "  {}.{} -> {}.{}",
                        c.start_element.as_deref().unwrap_or("(system)"),
                        c.start_connector,
                        c.end_element.as_deref().unwrap_or("(system)"),
                        c.end_connector
                    );
                }
                for p in &system.parameters {
                    println!(
                        "  parameter {} = {} ({})",
                        p.full_name(),
                        p.value,
                        p.value_type.as_str()
                    );
                }
                println!("  experiment {:?}", system.experiment);
                Ok(0)
            }
        },
    }
}

fn stop_text(stop: &Stop) -> String {
    stop.describe()
}

/// Every file a run reads: the system, its components' FMUs and the input table.
fn input_paths(file: &SystemFile, input: Option<&Path>) -> Vec<PathBuf> {
    let mut inputs = vec![file.path.clone()];
    inputs.extend(
        file.system
            .components
            .iter()
            .map(|c| file.component_path(c)),
    );
    inputs.extend(input.map(Path::to_path_buf));
    inputs
}

fn same_file(a: &Path, b: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (std::fs::metadata(a), std::fs::metadata(b)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

/// The path as it will be opened: absolute, with `.` and `..` resolved through the real parent.
fn resolved(path: &Path) -> PathBuf {
    let absolute = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    match (absolute.parent(), absolute.file_name()) {
        (Some(parent), Some(name)) => std::fs::canonicalize(parent)
            .map(|p| p.join(name))
            .unwrap_or(absolute),
        _ => absolute,
    }
}

/// Checks every output path before anything runs (issue 9 item 9): none is an input or another
/// output, none is a folder, each one's folder exists and takes a new file.
fn check_outputs(outputs: &[(&str, PathBuf)], inputs: &[PathBuf]) -> Result<()> {
    let mut probed: Vec<PathBuf> = Vec::new();
    let mut seen: std::collections::HashMap<PathBuf, &str> = std::collections::HashMap::new();
    for (flag, path) in outputs {
        if let Some(input) = inputs.iter().find(|input| same_file(path, input)) {
            return Err(Error::Usage(format!(
                "{flag} {} is an input of the run ({}); refusing to overwrite it",
                path.display(),
                input.display()
            )));
        }
        if let Some(other) = seen.insert(resolved(path), flag) {
            return Err(Error::Usage(format!(
                "{flag} {} is also the path of {other}",
                path.display()
            )));
        }
        if path.is_dir() {
            return Err(Error::Usage(format!(
                "{flag} {} is a folder, not a file",
                path.display()
            )));
        }
        let parent = match path.parent() {
            Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if !parent.is_dir() {
            return Err(Error::io(
                path,
                std::io::Error::new(
                    std::io::ErrorKind::NotFound,
                    format!("{flag}: the folder {} does not exist", parent.display()),
                ),
            ));
        }
        if path.exists() {
            std::fs::OpenOptions::new()
                .append(true)
                .open(path)
                .map_err(|e| Error::io(path, e))?;
        } else if !probed.contains(&parent) {
            // A probe file, removed at once: the folder takes new files.
            tempfile::Builder::new()
                .prefix(".pamsim-probe-")
                .tempfile_in(&parent)
                .map_err(|e| Error::io(path, e))?;
            probed.push(parent);
        }
    }
    Ok(())
}

/// Runs with the observers the command line asked for (CSV streamed to `--out`, the columns of
/// `--plot` in memory, the ILC summary, the progress bar) and reports the outcome.
fn run_and_report(
    simulation: &mut Simulation,
    run: &RunArgs,
    out: Option<&Path>,
    plot: Option<&Path>,
) -> Result<i32> {
    let mut csv = out.map(CsvRecorder::create).transpose()?;
    let mut plotted = plot
        .map(|_| MemoryRecorder::columns(&crate::plot::columns_needed(&simulation.column_names())));
    let mut ilc = IlcObserver::new();
    let mut progress = ProgressObserver::new(
        simulation.start_time(),
        simulation.stop_time(),
        !run.no_progress,
    );
    let outcome = {
        let mut observers: Vec<&mut dyn Observer> = vec![&mut ilc];
        if progress.is_enabled() {
            observers.push(&mut progress);
        }
        if let Some(csv) = csv.as_mut() {
            observers.push(csv);
        }
        if let Some(plotted) = plotted.as_mut() {
            observers.push(plotted);
        }
        simulation.run_with(&mut observers)
    };
    if let (Some(path), Some(plotted)) = (plot, plotted.as_ref())
        && !plotted.results().is_empty()
    {
        for written in crate::plot::plot_results(plotted.results(), ilc.summary(), path)? {
            println!("wrote {}", written.display());
        }
    }
    // A run that failed before its first trial ended has no table to show (not an empty header).
    if let Some(summary) = ilc.summary().filter(|s| !s.trials.is_empty()) {
        print!("{}", summary.table());
    }
    report_outcome(&outcome, run.accept_discard)
}

fn report_outcome(outcome: &Outcome, accept_discard: bool) -> Result<i32> {
    let mut stdout = std::io::stdout();
    let _ = writeln!(
        stdout,
        "{} steps in {:.3} s, {}",
        outcome.steps,
        outcome.wall_time.as_secs_f64(),
        stop_text(&outcome.stop)
    );
    let warnings = crate::importer::warning_count();
    if warnings > 0 {
        eprintln!("warning: the FMUs reported {warnings} warning(s) (shown above)");
    }
    match &outcome.stop {
        Stop::Finished => Ok(0),
        Stop::Discarded { .. } if accept_discard => {
            eprintln!(
                "warning: {} (accepted: --accept-discard)",
                stop_text(&outcome.stop)
            );
            Ok(0)
        }
        Stop::Discarded { .. } => {
            eprintln!(
                "error: {}; the results end there (--accept-discard accepts a run ended early)",
                stop_text(&outcome.stop)
            );
            Ok(1)
        }
        Stop::Failed { error, .. } => {
            eprintln!("error: {error}");
            Ok(exit_code(error))
        }
        Stop::Interrupted { .. } => {
            eprintln!("error: {}", stop_text(&outcome.stop));
            Ok(interrupt::EXIT_CODE)
        }
    }
}

fn sweep_command(args: SweepArgs) -> Result<i32> {
    let system = args
        .system
        .ok_or_else(|| Error::Usage("sweep: the system is missing".into()))?;
    let options = args.run.options(&args.fixed)?;
    let file = SystemFile::open_any(&system)?;
    let inputs = input_paths(&file, args.run.input.as_deref());
    let total = crate::sweep::combinations(&args.sweep).len();
    let summary_path = args.out_dir.join(match args.shard {
        Some(shard) => shard.summary_name(),
        None => "summary.csv".into(),
    });
    if args.out_dir.is_file() {
        return Err(Error::Usage(format!(
            "--out-dir {} is a file, not a folder",
            args.out_dir.display()
        )));
    }
    std::fs::create_dir_all(&args.out_dir).map_err(|e| Error::io(&args.out_dir, e))?;
    let mut outputs = vec![("summary", summary_path.clone())];
    outputs.extend(
        (1..=total)
            .filter(|n| args.shard.is_none_or(|s| s.contains(*n)))
            .map(|n| ("run CSV", args.out_dir.join(run_csv_name(n)))),
    );
    check_outputs(&outputs, &inputs)?;
    let runs = run_sweep_with(
        &system,
        &options,
        &args.sweep,
        &SweepOptions {
            jobs: args.jobs,
            out_dir: Some(args.out_dir.clone()),
            shard: args.shard,
            progress: !args.run.no_progress,
        },
    )?;
    let mut summary = String::new();
    if let Some(shard) = args.shard {
        let read = |path: &Path| std::fs::read(path).map_err(|e| Error::io(path, e));
        let input = args.run.input.as_deref().map(read).transpose()?;
        let fingerprint =
            sweep_fingerprint(&read(&system)?, input.as_deref(), &options, &args.sweep);
        summary.push_str(&shard_line(shard, total, &fingerprint));
    }
    summary.push_str(&summary_header(&args.sweep));
    let mut failed = 0;
    let mut interrupted = false;
    println!(
        "{:>4}  {:<40} {:>8} {:>10} {:>10}  stop",
        "run", "parameters", "steps", "end time", "wall s"
    );
    for run in &runs {
        summary.push_str(&summary_line(run));
        let label = run
            .parameters
            .iter()
            .map(|(n, v)| format!("{n}={v}"))
            .collect::<Vec<_>>()
            .join(" ");
        match &run.outcome {
            Ok(outcome) => {
                match &outcome.stop {
                    Stop::Finished => {}
                    Stop::Discarded { .. } if args.run.accept_discard => {}
                    Stop::Interrupted { .. } => interrupted = true,
                    _ => failed += 1,
                }
                println!(
                    "{:>4}  {:<40} {:>8} {:>10.4} {:>10.3}  {}",
                    run.number,
                    label,
                    outcome.steps,
                    outcome.end_time,
                    outcome.wall_time.as_secs_f64(),
                    stop_text(&outcome.stop)
                );
                if let Some(ilc) = &outcome.ilc
                    && let Some((trial, rmse)) = ilc.trials.last()
                {
                    println!(
                        "      last finished trial {trial}: RMSE {}",
                        rmse.iter()
                            .map(|v| format!("{v:.4}"))
                            .collect::<Vec<_>>()
                            .join(" ")
                    );
                }
            }
            Err(Error::Interrupted) => interrupted = true,
            Err(error) => {
                failed += 1;
                println!("{:>4}  {:<40} failed: {error}", run.number, label);
            }
        }
    }
    std::fs::write(&summary_path, summary).map_err(|e| Error::io(&summary_path, e))?;
    Ok(if interrupted {
        interrupt::EXIT_CODE
    } else if failed > 0 {
        1
    } else {
        0
    })
}

fn variable_type(value: &VariableType) -> (&'static str, Option<String>) {
    match value {
        VariableType::Real(r) => ("Real", r.unit.clone()),
        VariableType::Integer(_) => ("Integer", None),
        VariableType::Boolean(_) => ("Boolean", None),
        VariableType::String(_) => ("String", None),
        VariableType::Enumeration(e) => ("Enumeration", Some(e.declared_type.clone())),
    }
}

/// The text of `pamsim info`.
pub fn info_text(description: &ModelDescription) -> String {
    let mut text = String::new();
    let mut line = |label: &str, value: &str| text.push_str(&format!("  {label:<22}{value}\n"));
    line("Model name", &description.model_name);
    line("FMI version", &description.fmi_version);
    line("GUID", &description.guid);
    line(
        "Description",
        description.description.as_deref().unwrap_or(""),
    );
    line(
        "Generation tool",
        description.generation_tool.as_deref().unwrap_or(""),
    );
    line(
        "Naming convention",
        description
            .variable_naming_convention
            .as_deref()
            .unwrap_or("flat"),
    );
    match &description.co_simulation {
        Some(cs) => {
            line("Co-Simulation", &cs.model_identifier);
            line(
                "  variable step",
                &cs.can_handle_variable_communication_step_size.to_string(),
            );
            line(
                "  get/set FMU state",
                &cs.can_get_and_set_fmu_state.to_string(),
            );
            line(
                "  serialize FMU state",
                &cs.can_serialize_fmu_state.to_string(),
            );
            line(
                "  once per process",
                &cs.can_be_instantiated_only_once_per_process.to_string(),
            );
        }
        None => line("Co-Simulation", "not supported"),
    }
    if let Some(experiment) = &description.default_experiment {
        let show = |v: Option<f64>| v.map(|v| v.to_string()).unwrap_or_else(|| "-".into());
        line(
            "Default experiment",
            &format!(
                "start {} stop {} step {} tolerance {}",
                show(experiment.start_time),
                show(experiment.stop_time),
                show(experiment.step_size),
                show(experiment.tolerance)
            ),
        );
    }
    line(
        "Log categories",
        &description
            .log_categories
            .iter()
            .map(|c| c.name.clone())
            .collect::<Vec<_>>()
            .join(", "),
    );
    text.push_str(&format!(
        "\nVariables ({}):\n  {:<32} {:<20} {:<12} {:>12} {:<10} {}\n",
        description.model_variables.len(),
        "name",
        "causality",
        "type",
        "start",
        "unit",
        "description"
    ));
    for variable in &description.model_variables {
        let (kind, unit) = variable_type(&variable.value);
        let causality = match variable.causality {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        };
        text.push_str(&format!(
            "  {:<32} {:<20} {:<12} {:>12} {:<10} {}\n",
            variable.name,
            causality,
            kind,
            variable.value.start_string().unwrap_or_default(),
            unit.unwrap_or_default(),
            variable.description.as_deref().unwrap_or("")
        ));
    }
    text
}

/// Whether `path` is an SSP system: named `.ssp` or `.ssd`, or a zip holding SystemStructure.ssd.
fn is_system_path(path: &Path) -> bool {
    let extension = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    match extension.as_deref() {
        Some("ssp" | "ssd") => true,
        Some("fmu") => false,
        _ => crate::importer::archive::open_regular_file(path)
            .ok()
            .and_then(|file| zip::ZipArchive::new(file).ok())
            .is_some_and(|mut zip| zip.by_name("SystemStructure.ssd").is_ok()),
    }
}

/// `pamsim validate SYSTEM.ssp`: the SSP rules (see [`crate::system::check`]), then each component
/// FMU as `validate X.fmu` checks it, its problems prefixed by the component.
pub fn validate_system(path: &Path) -> Vec<String> {
    let file = match SystemFile::open(path) {
        Ok(file) => file,
        Err(Error::Validation(text)) => {
            return text
                .lines()
                .skip(1)
                .map(|line| line.trim().to_string())
                .collect();
        }
        Err(error) => return vec![error.to_string()],
    };
    let mut problems = Vec::new();
    for component in &file.system.components {
        let shown = file.component_display_path(component);
        for problem in validate_fmu(&file.component_path(component)) {
            let problem = problem.replace(
                &file.component_path(component).display().to_string(),
                &shown.display().to_string(),
            );
            problems.push(format!("component `{}`: {problem}", component.name));
        }
    }
    problems
}

/// The project's checks of an FMU: archive, XML (model-description's `validate`) and library.
pub fn validate_fmu(path: &Path) -> Vec<String> {
    let mut problems = Vec::new();
    let description = match crate::importer::read_model_description_from_fmu_unchecked(path) {
        Ok(description) => description,
        Err(error) => return vec![error.to_string()],
    };
    problems.extend(
        description
            .validate()
            .iter()
            .map(|p| format!("modelDescription.xml: {p}")),
    );
    if description.fmi_version != "2.0" {
        problems.push(format!(
            "fmiVersion is {}, not 2.0",
            description.fmi_version
        ));
    }
    if description.guid.trim().is_empty() {
        problems.push("guid is empty".into());
    }
    match &description.co_simulation {
        None => problems.push("no CoSimulation element".into()),
        Some(_) if !problems.is_empty() => {}
        Some(_) => match Fmu::open(path) {
            Err(error) => problems.push(error.to_string()),
            Ok(fmu) => {
                for optional in [
                    "fmi2GetTypesPlatform",
                    "fmi2SetDebugLogging",
                    "fmi2Reset",
                    "fmi2GetFMUstate",
                    "fmi2SetFMUstate",
                    "fmi2FreeFMUstate",
                ] {
                    if !fmu.has_function(optional) {
                        problems.push(format!(
                            "{}.so does not export {optional}",
                            fmu.model_identifier()
                        ));
                    }
                }
                match fmu.instantiate("validate", false) {
                    Ok(instance) => drop(instance),
                    Err(error) => problems.push(format!("fmi2Instantiate failed: {error}")),
                }
            }
        },
    }
    problems
}
