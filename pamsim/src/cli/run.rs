//! `pamsim run SYSTEM`: one run, its CSV, plots and RMSE table, the exit code of its outcome.

use super::*;

impl RunArgs {
    pub(super) fn options(&self, params: &[String]) -> Result<RunOptions> {
        // Every FMU this process opens from here on: refused on warnings too with --strict.
        fmi_import::set_strict(self.strict);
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
            parameter_set: parameter_set(self.parameter_set.as_deref())?,
            parameters: params
                .iter()
                .map(|p| key_value(p))
                .collect::<Result<Vec<_>>>()?,
            logging_on: self.fmu_logging,
            progress: !self.no_progress,
            mode: match self.mode {
                ModeArg::Cs => fmi_import::Mode::CoSimulation,
                ModeArg::Me => fmi_import::Mode::ModelExchange,
            },
            model_exchange: self.model_exchange()?,
        })
    }

    fn model_exchange(&self) -> Result<fmi_import::MeSettings> {
        let settings = fmi_import::MeSettings {
            method: match self.solver {
                SolverArg::Dopri5 => ode::Method::DormandPrince,
                SolverArg::Rosenbrock => ode::Method::Rosenbrock,
            },
            tolerance: self.tolerance,
            ..fmi_import::MeSettings::default()
        };
        settings.validate()?;
        Ok(settings)
    }
}

/// The parameters of an `.ssv` file (for `--parameter-set`): a regular file under the size limit,
/// read strictly (`ssp::read_ssv`; issue 20 findings 2, 3 and 10).
fn parameter_set(path: Option<&Path>) -> Result<Vec<ssp::SsvParameter>> {
    let Some(path) = path else {
        return Ok(Vec::new());
    };
    let text = fmi_import::archive::read_user_text(path, fmi_import::archive::USER_FILE_LIMIT)?;
    ssp::read_ssv(&text)
        .map_err(|e| Error::Usage(format!("--parameter-set {}: {e}", path.display())))
}

pub(super) fn command(
    system: &Path,
    run: &RunArgs,
    out: Option<&Path>,
    plot: Option<&Path>,
    params: &[String],
) -> Result<i32> {
    let options = run.options(params)?;
    let file = SystemFile::open_any(system)?;
    let mut outputs: Vec<(&str, PathBuf)> = Vec::new();
    if let Some(out) = &out {
        outputs.push(("--out", out.to_path_buf()));
    }
    if let Some(plot) = &plot {
        outputs.push(("--plot", plot.to_path_buf()));
        outputs.push(("--plot (RMSE figure)", plot::rmse_plot_path(plot)));
    }
    check_outputs(&outputs)?;
    let mut simulation = Simulation::new(&file, options)?;
    run_and_report(&mut simulation, run, out, plot)
}

/// The outcome in one line, numbers short (issue 20 finding 16).
pub(super) fn stop_text(stop: &Stop) -> String {
    model_description::text::compact_numbers(&stop.describe())
}

/// Checks every output path before anything runs (issue 9 item 9): none is another output, none
/// is a folder, each one's folder exists and takes a new file. (That no input is an output is the
/// one rule for a user's file, `fmi_import::user_file`, with the outputs declared by `paths`.)
pub(super) fn check_outputs(outputs: &[(&str, PathBuf)]) -> Result<()> {
    let mut probed: Vec<PathBuf> = Vec::new();
    let mut seen: std::collections::HashMap<PathBuf, &str> = std::collections::HashMap::new();
    for (flag, path) in outputs {
        if let Some(other) = seen.insert(fmi_import::user_file::resolved(path), flag) {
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
    let mut plotted =
        plot.map(|_| MemoryRecorder::columns(&plot::columns_needed(&simulation.column_names())));
    let mut ilc = IlcObserver::new();
    let mut nonfinite = cosim::nonfinite::NonFiniteObserver::new();
    let mut progress = ProgressObserver::new(
        simulation.start_time(),
        simulation.stop_time(),
        !run.no_progress,
    );
    let outcome = {
        let mut observers: Vec<&mut dyn Observer> = vec![&mut ilc, &mut nonfinite];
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
        for written in plot::plot_results(plotted.results(), ilc.summary(), path)? {
            println!("wrote {}", written.display());
        }
    }
    // A run that failed before its first trial ended has no table to show (not an empty header).
    if let Some(summary) = ilc.summary().filter(|s| !s.trials.is_empty()) {
        print!("{}", summary.table());
    }
    let code = report_outcome(&outcome, run.accept_discard)?;
    // NaN or infinite outputs (issue 20 finding 18): a warning, an error with --strict.
    match nonfinite.summary() {
        Some(summary) if run.strict && code == 0 => {
            eprintln!("error: {summary} (--strict)");
            Ok(1)
        }
        Some(summary) => {
            eprintln!("warning: {summary}");
            Ok(code)
        }
        None => Ok(code),
    }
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
    let warnings = fmi_import::warning_count();
    if warnings > 0 {
        eprintln!("warning: the FMUs reported {warnings} warning(s) (shown above)");
    }
    match &outcome.stop {
        Stop::Finished => Ok(0),
        Stop::Ended { .. } => {
            eprintln!("{}", stop_text(&outcome.stop));
            Ok(0)
        }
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
        // Ctrl-C while a step waited (a rig that does not answer): the step's failure is the
        // interruption's (issue 20 finding 15), exit 130.
        Stop::Failed {
            error,
            last_good_time,
        } if cosim::interrupt::requested() => {
            eprintln!(
                "error: interrupted at t = {} (the step under way failed: {})",
                model_description::text::readable(*last_good_time),
                model_description::text::compact_numbers(&error.to_string())
            );
            Ok(interrupt::EXIT_CODE)
        }
        Stop::Failed { error, .. } => {
            eprintln!(
                "error: {}",
                model_description::text::compact_numbers(&error.to_string())
            );
            Ok(cosim_exit_code(error))
        }
        Stop::Interrupted { .. } => {
            eprintln!("error: {}", stop_text(&outcome.stop));
            Ok(interrupt::EXIT_CODE)
        }
    }
}
