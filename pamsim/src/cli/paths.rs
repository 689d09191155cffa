//! Every path a user gives on the command line, command by command (issue 20 finding 10): what the
//! command writes is declared to the one rule for a user's file ([`fmi_import::user_file`]) before
//! anything is read, so that no input (given here, or named inside a file: an `.ssd`'s FMUs, a
//! config's measured data) can be one of the command's outputs, by path or by inode; the inputs
//! named on the command line are checked at once, before anything is read or written. Every read
//! itself goes through the rule (regular file, size limit, not an output).
//!
//! | command | inputs (read by the rule) | outputs (declared here) |
//! |---|---|---|
//! | `info`, `validate` | FMU or system | - |
//! | `run` | system, `--input`, `--parameter-set` | `--out`, `--plot` (+ its RMSE figure) |
//! | `sweep` | system, `--input`, `--parameter-set` | summary, run CSVs of `--out-dir` |
//! | `sweep merge` | the summaries | `--out` |
//! | `ssp create` | the `--fmu` files | the `.ssp` |
//! | `ssp show` | system | - |
//! | `calibrate`, `design` | config, `--data`, the config's files and `--resume` log | checked by the calibrate crate (`calibrate::paths`, with the rule's `same_file`), which knows the output folder |
//! | `rig` | `--parameter-set` | `--dcpx` (declared by `rig_emulator::run_cli`) |

use super::*;

/// (flag, path) of every output `command` writes that is known from its arguments.
fn outputs(command: &Command) -> Vec<(&'static str, PathBuf)> {
    let mut outputs = Vec::new();
    match command {
        Command::Run { out, plot, .. } => {
            outputs.extend(out.iter().map(|o| ("--out", o.clone())));
            if let Some(plot) = plot {
                outputs.push(("--plot", plot.clone()));
                outputs.push(("--plot (RMSE figure)", plot::rmse_plot_path(plot)));
            }
        }
        Command::Sweep(sweep) => match &sweep.merge {
            Some(SweepSubcommand::Merge { out, .. }) => outputs.push(("--out", out.clone())),
            None => {
                let args = &sweep.run;
                outputs.push((
                    "summary",
                    args.out_dir.join(match args.shard {
                        Some(shard) => shard.summary_name(),
                        None => "summary.csv".into(),
                    }),
                ));
                let total = cosim::sweep::combinations(&args.sweep).len();
                outputs.extend(
                    (1..=total)
                        .filter(|n| args.shard.is_none_or(|s| s.contains(*n)))
                        .map(|n| ("run CSV", args.out_dir.join(run_csv_name(n)))),
                );
            }
        },
        Command::Ssp {
            command: SspCommand::Create { out, .. },
        } => outputs.push(("`ssp create` OUT", out.clone())),
        _ => {}
    }
    outputs
}

/// (flag, path) of every input file named on the command line.
fn inputs(command: &Command) -> Vec<(&'static str, PathBuf)> {
    let run_inputs = |run: &RunArgs| {
        (run.input.iter().map(|p| ("--input", p.clone())))
            .chain(
                run.parameter_set
                    .iter()
                    .map(|p| ("--parameter-set", p.clone())),
            )
            .collect::<Vec<_>>()
    };
    let mut inputs = Vec::new();
    match command {
        Command::Info { fmu } | Command::Validate { fmu, .. } => inputs.push(("FMU", fmu.clone())),
        Command::Run { system, run, .. } => {
            inputs.push(("system", system.clone()));
            inputs.extend(run_inputs(run));
        }
        Command::Sweep(sweep) => match &sweep.merge {
            Some(SweepSubcommand::Merge { summaries, .. }) => {
                inputs.extend(summaries.iter().map(|s| ("summary", s.clone())));
            }
            None => {
                inputs.extend(sweep.run.system.iter().map(|s| ("system", s.clone())));
                inputs.extend(run_inputs(&sweep.run.run));
            }
        },
        Command::Ssp { command } => match command {
            SspCommand::Create { fmus, .. } => inputs.extend(
                (fmus.iter())
                    .filter_map(|f| f.split_once('='))
                    .map(|(_, path)| ("--fmu", PathBuf::from(path.trim()))),
            ),
            SspCommand::Show { system } => inputs.push(("system", system.clone())),
        },
        Command::Calibrate(args) => {
            inputs.push(("config", args.config.clone()));
            inputs.extend(
                (args.data.iter())
                    .filter_map(|d| d.split_once('='))
                    .map(|(_, path)| ("--data", PathBuf::from(path.trim()))),
            );
        }
        Command::Design(args) => inputs.push(("config", args.config.clone())),
        Command::Rig { .. } => {}
    }
    inputs
}

/// Declares `command`'s outputs to the rule and refuses (usage, exit 2) an input named on the
/// command line that is one of them, before anything is read or written.
pub(super) fn guard(command: &Command) -> Result<()> {
    let outputs = outputs(command);
    fmi_import::user_file::clear_outputs();
    fmi_import::user_file::declare_outputs(outputs.iter().map(|(what, p)| (*what, p.as_path())));
    for (flag, path) in inputs(command) {
        fmi_import::user_file::check_not_output(&path)
            .map_err(|e| Error::Usage(format!("{flag} {e}")))?;
    }
    Ok(())
}
