//! `pamsim sweep`: a parameter sweep (or one shard of it), and `pamsim sweep merge`.

use super::*;
use run::{check_outputs, stop_text};

pub(super) fn command(command: SweepCommand) -> Result<i32> {
    match command.merge {
        Some(SweepSubcommand::Merge {
            summaries,
            out,
            allow_incomplete,
        }) => {
            check_outputs(&[("--out", out.clone())])?;
            let merged = merge_summaries(&summaries, allow_incomplete)?;
            std::fs::write(&out, merged).map_err(|e| Error::io(&out, e))?;
            println!("wrote {}", out.display());
            Ok(0)
        }
        None => sweep_command(command.run),
    }
}

fn sweep_command(args: SweepArgs) -> Result<i32> {
    let system = args
        .system
        .ok_or_else(|| Error::Usage("sweep: the system is missing".into()))?;
    let options = args.run.options(&args.fixed)?;
    // The system is checked before anything is written.
    SystemFile::open_any(&system)?;
    let total = cosim::sweep::combinations(&args.sweep).len();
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
    check_outputs(&outputs)?;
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
        let read = |path: &Path| {
            fmi_import::user_file::read(path, fmi_import::user_file::ARCHIVE_FILE_LIMIT)
        };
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
                    Stop::Finished | Stop::Ended { .. } => {}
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
            Err(cosim::Error::Interrupted) => interrupted = true,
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
