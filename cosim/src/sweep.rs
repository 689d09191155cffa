//! Parameter sweeps: the same system run once per parameter combination, in parallel on a rayon
//! pool, each run with its own extracted FMUs and instances; sharded across machines with
//! [`Shard`] and joined again with [`merge_summaries`].
//!
//! The summary (`summary.csv`) is deterministic (no wall times, run CSVs named relative to it),
//! so the shards of a sweep merged are byte for byte the summary of the unsharded sweep.

use std::path::{Path, PathBuf};

use rayon::prelude::*;

use crate::results::{CsvRecorder, Results};
use crate::simulation::{
    IlcObserver, IlcSummary, MemoryRecorder, Observer, RunOptions, RunResult, Simulation, Stop,
    interrupt,
};
use crate::{Error, Result};
use ssp::SystemFile;

/// One sweep dimension: `component.variable` and its values (as text).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepParameter {
    pub name: String,
    pub values: Vec<String>,
}

impl SweepParameter {
    /// Parses `name=v1,v2,...`.
    pub fn parse(text: &str) -> Result<SweepParameter> {
        let (name, values) = text
            .split_once('=')
            .ok_or_else(|| Error::Usage(format!("`{text}` is not name=v1,v2,...")))?;
        let values: Vec<String> = values
            .split(',')
            .map(|v| v.trim().to_string())
            .filter(|v| !v.is_empty())
            .collect();
        if name.trim().is_empty() || values.is_empty() {
            return Err(Error::Usage(format!("`{text}` is not name=v1,v2,...")));
        }
        Ok(SweepParameter {
            name: name.trim().to_string(),
            values,
        })
    }
}

impl std::str::FromStr for SweepParameter {
    type Err = Error;
    fn from_str(text: &str) -> Result<SweepParameter> {
        SweepParameter::parse(text)
    }
}

/// One run's parameter values: (`component.variable`, value text).
pub type Combination = Vec<(String, String)>;

/// All combinations (cartesian product, first parameter slowest).
pub fn combinations(parameters: &[SweepParameter]) -> Vec<Vec<(String, String)>> {
    let mut all = vec![Vec::new()];
    for parameter in parameters {
        let mut next = Vec::new();
        for prefix in &all {
            for value in &parameter.values {
                let mut combination: Vec<(String, String)> = prefix.clone();
                combination.push((parameter.name.clone(), value.clone()));
                next.push(combination);
            }
        }
        all = next;
    }
    all
}

/// Shard `index` of `count` (both from 1): the runs whose number `n` (from 1) has
/// `(n - 1) % count == index - 1`. Deterministic, and the shards cover every run exactly once.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// Whether run `number` (from 1) is in this shard.
    pub fn contains(&self, number: usize) -> bool {
        (number - 1) % self.count == self.index - 1
    }

    /// The summary's file name for this shard: `summary-I-of-N.csv`.
    pub fn summary_name(&self) -> String {
        format!("summary-{}-of-{}.csv", self.index, self.count)
    }
}

impl std::str::FromStr for Shard {
    type Err = String;
    /// `I/N` with 1 <= I <= N.
    fn from_str(text: &str) -> std::result::Result<Shard, String> {
        let (index, count) = text
            .split_once('/')
            .ok_or_else(|| format!("`{text}` is not I/N (e.g. 2/8)"))?;
        let index: usize = index
            .trim()
            .parse()
            .map_err(|_| format!("`{index}` in `{text}` is not a whole number"))?;
        let count: usize = count
            .trim()
            .parse()
            .map_err(|_| format!("`{count}` in `{text}` is not a whole number"))?;
        if count == 0 || index == 0 || index > count {
            return Err(format!(
                "shard {index}/{count}: I must be from 1 to N and N at least 1"
            ));
        }
        Ok(Shard { index, count })
    }
}

/// How a sweep runs.
#[derive(Debug, Clone, Default)]
pub struct SweepOptions {
    /// Parallel runs (0: all cores).
    pub jobs: usize,
    /// Stream each run's rows to `DIR/run-NNN.csv`; `None` keeps them in memory.
    pub out_dir: Option<PathBuf>,
    /// Only this shard's runs.
    pub shard: Option<Shard>,
    /// A progress bar of finished runs on stderr (when it is a terminal).
    pub progress: bool,
}

/// One run of a sweep and how it went.
#[derive(Debug)]
pub struct SweepRun {
    /// The run's number in the whole sweep (from 1), also its CSV's: `run-NNN.csv`.
    pub number: usize,
    pub parameters: Vec<(String, String)>,
    /// The CSV the rows went to (with [`SweepOptions::out_dir`]).
    pub csv: Option<PathBuf>,
    pub outcome: Result<SweepOutcome>,
}

/// What a finished (or discarded, failed, interrupted) run of a sweep gave.
#[derive(Debug)]
pub struct SweepOutcome {
    pub stop: Stop,
    pub steps: u64,
    pub end_time: f64,
    pub wall_time: std::time::Duration,
    pub ilc: Option<IlcSummary>,
    /// The rows, when they were kept in memory (no `out_dir`).
    pub results: Option<Results>,
}

/// The file name of run `number`'s CSV.
pub fn run_csv_name(number: usize) -> String {
    format!("run-{number:03}.csv")
}

fn run_one(
    path: &Path,
    base: &RunOptions,
    parameters: &[(String, String)],
    csv: Option<&Path>,
) -> Result<SweepOutcome> {
    if interrupt::requested() {
        return Err(Error::Interrupted);
    }
    let mut options = base.clone();
    options.progress = false;
    options.parameters.extend(parameters.iter().cloned());
    let file = SystemFile::open_any(path)?;
    let mut simulation = Simulation::new(&file, options)?;
    let mut ilc = IlcObserver::new();
    // The rows go to the run's CSV, or stay in memory when the sweep has no folder.
    let (mut streamed, mut kept) = match csv {
        Some(csv) => (Some(CsvRecorder::create(csv)?), None),
        None => (None, Some(MemoryRecorder::all())),
    };
    let recorder: &mut dyn Observer = match (&mut streamed, &mut kept) {
        (Some(csv), _) => csv,
        (None, Some(memory)) => memory,
        (None, None) => unreachable!("one recorder is always made"),
    };
    let outcome = simulation.run_with(&mut [recorder, &mut ilc]);
    Ok(SweepOutcome {
        stop: outcome.stop,
        steps: outcome.steps,
        end_time: outcome.end_time,
        wall_time: outcome.wall_time,
        ilc: ilc.into_summary(),
        results: kept.map(MemoryRecorder::into_results),
    })
}

fn pool(jobs: usize, runs: usize) -> Result<rayon::ThreadPool> {
    let jobs = if jobs == 0 {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    } else {
        jobs
    }
    .min(runs)
    .max(1);
    rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .thread_name(|k| format!("pamsim-sweep-{k}"))
        .build()
        .map_err(|e| Error::System(format!("cannot start {jobs} sweep threads: {e}")))
}

/// Runs the sweep's runs (this shard's only, with `options.shard`), in run order.
pub fn run_sweep_with(
    path: &Path,
    base: &RunOptions,
    parameters: &[SweepParameter],
    options: &SweepOptions,
) -> Result<Vec<SweepRun>> {
    let runs: Vec<(usize, Vec<(String, String)>)> = combinations(parameters)
        .into_iter()
        .enumerate()
        .map(|(k, combination)| (k + 1, combination))
        .filter(|(number, _)| options.shard.is_none_or(|s| s.contains(*number)))
        .collect();
    let bar = if options.progress {
        indicatif::ProgressBar::new(runs.len() as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "[{bar:40}] {pos}/{len} runs, {elapsed}, ~{eta} left",
        )
        .expect("a valid template")
        .progress_chars("#>."),
    );
    let pool = pool(options.jobs, runs.len())?;
    let done = pool.install(|| {
        runs.into_par_iter()
            .map(|(number, combination)| {
                let csv = options
                    .out_dir
                    .as_ref()
                    .map(|dir| dir.join(run_csv_name(number)));
                let outcome = run_one(path, base, &combination, csv.as_deref());
                bar.inc(1);
                SweepRun {
                    number,
                    parameters: combination,
                    csv,
                    outcome,
                }
            })
            .collect::<Vec<_>>()
    });
    bar.finish_and_clear();
    Ok(done)
}

/// Runs every combination with the rows in memory; results in combination order. `jobs` 0 means
/// all cores.
pub fn run_sweep(
    path: &Path,
    base: &RunOptions,
    parameters: &[SweepParameter],
    jobs: usize,
) -> Vec<(Combination, Result<RunResult>)> {
    let options = SweepOptions {
        jobs,
        ..SweepOptions::default()
    };
    match run_sweep_with(path, base, parameters, &options) {
        Ok(runs) => runs
            .into_iter()
            .map(|run| {
                // A failed run is reported in its stop (Ok), as before; Err only when it did not start.
                let outcome = run.outcome.map(|o| RunResult {
                    results: o.results.unwrap_or_default(),
                    stop: o.stop,
                    steps: o.steps,
                    ilc: o.ilc,
                    wall_time: o.wall_time,
                });
                (run.parameters, outcome)
            })
            .collect(),
        Err(error) => {
            let message = error.to_string();
            combinations(parameters)
                .into_iter()
                .map(|c| (c, Err(Error::System(message.clone()))))
                .collect()
        }
    }
}

fn quoted(text: &str) -> String {
    format!("\"{}\"", text.replace('"', "'"))
}

/// The summary's header: `run,<parameter names>,steps,end_time,stop,csv`.
pub fn summary_header(parameters: &[SweepParameter]) -> String {
    let mut header = String::from("run");
    for parameter in parameters {
        header.push(',');
        header.push_str(&quoted(&parameter.name));
    }
    header.push_str(",steps,end_time,stop,csv\n");
    header
}

/// One run's summary line (deterministic: no wall time; the CSV by file name).
pub fn summary_line(run: &SweepRun) -> String {
    let values = run
        .parameters
        .iter()
        .map(|(_, v)| quoted(v))
        .collect::<Vec<_>>()
        .join(",");
    let csv = run
        .csv
        .as_ref()
        .and_then(|p| p.file_name())
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    match &run.outcome {
        Ok(outcome) => format!(
            "{},{values},{},{},{},{csv}\n",
            run.number,
            outcome.steps,
            zmij::Buffer::new().format(outcome.end_time),
            quoted(&outcome.stop.describe()),
        ),
        // A run that did not run has no CSV: the line names none (issue 20 finding 5).
        Err(error) => format!(
            "{},{values},,,{},\n",
            run.number,
            quoted(&format!("not run: {error}"))
        ),
    }
}

/// What makes two shards parts of one sweep: a SHA-256 (first 16 hex digits) of the system file's
/// bytes, the input CSV's bytes, every run option that changes a result (algorithm, start, stop and
/// step time, decimation, the `--set` and parameter-set values in order) and the swept parameters.
/// Paths, jobs, progress and the shard itself are left out, so every shard of one command computes
/// the same fingerprint on any machine.
pub fn sweep_fingerprint(
    system: &[u8],
    input: Option<&[u8]>,
    options: &RunOptions,
    parameters: &[SweepParameter],
) -> String {
    use sha2::{Digest, Sha256};
    let mut hash = Sha256::new();
    let mut field = |name: &str, bytes: &[u8]| {
        hash.update(name.as_bytes());
        hash.update((bytes.len() as u64).to_le_bytes());
        hash.update(bytes);
    };
    field("system", system);
    field("input", input.unwrap_or(b"-"));
    field("algorithm", format!("{:?}", options.algorithm).as_bytes());
    for (name, time) in [
        ("start", options.start_time),
        ("stop", options.stop_time),
        ("step", options.step_size),
    ] {
        field(name, &time.map_or(u64::MAX, f64::to_bits).to_le_bytes());
    }
    field("decimation", &(options.decimation as u64).to_le_bytes());
    for (name, value) in &options.parameters {
        field("set", name.as_bytes());
        field("=", value.as_bytes());
    }
    for parameter in &options.parameter_set {
        field("parameter-set", parameter.name.as_bytes());
        field(parameter.value_type.as_str(), parameter.value.as_bytes());
        if let Some(unit) = &parameter.unit {
            field("unit", format!("{unit:?}").as_bytes());
        }
    }
    for parameter in parameters {
        field("sweep", parameter.name.as_bytes());
        for value in &parameter.values {
            field("value", value.as_bytes());
        }
    }
    let digest = hash.finalize();
    digest[..8].iter().map(|b| format!("{b:02x}")).collect()
}

/// The first line of a shard's summary: which shard, how many runs the whole sweep has and the
/// sweep's [`sweep_fingerprint`].
pub fn shard_line(shard: Shard, total_runs: usize, fingerprint: &str) -> String {
    format!(
        "# pamsim sweep shard {}/{} of {total_runs} runs, sweep {fingerprint}\n",
        shard.index, shard.count
    )
}

fn parse_shard_line(line: &str) -> Option<(Shard, usize, String)> {
    let rest = line.strip_prefix("# pamsim sweep shard ")?;
    let (shard, rest) = rest.split_once(" of ")?;
    let (runs, fingerprint) = rest.split_once(" runs, sweep ")?;
    let fingerprint = fingerprint.trim();
    if fingerprint.is_empty() || !fingerprint.bytes().all(|b| b.is_ascii_hexdigit()) {
        return None;
    }
    Some((
        shard.parse().ok()?,
        runs.trim().parse().ok()?,
        fingerprint.to_string(),
    ))
}

/// Joins shard summaries (any order) into the summary of the unsharded sweep: checks that they
/// are the shards 1..N of one sweep (same N, same number of runs, same header), that every run
/// appears exactly once, and returns the header and the lines in run order. A run that did not
/// finish (its `stop` is `interrupted…` or `not run…`) is refused, naming the file, the line and the
/// run, unless `allow_incomplete` (issue 20 finding 5: an incomplete study looked complete).
pub fn merge_summaries(summaries: &[PathBuf], allow_incomplete: bool) -> Result<String> {
    if summaries.is_empty() {
        return Err(Error::Usage("sweep merge: no shard summaries given".into()));
    }
    let mut header: Option<(String, PathBuf)> = None;
    let mut plan: Option<(usize, usize)> = None;
    let mut sweep: Option<(String, PathBuf)> = None;
    let mut seen_shards = Vec::new();
    let mut lines: Vec<(usize, String, PathBuf)> = Vec::new();
    for path in summaries {
        let text = read_summary(path)?;
        let bad = |reason: String| Error::Usage(format!("{}: {reason}", path.display()));
        let mut rows = text.split_inclusive('\n');
        let first = rows.next().unwrap_or("");
        let (shard, total, fingerprint) = parse_shard_line(first.trim_end()).ok_or_else(|| {
            bad(
                "not a shard summary (its first line is not `# pamsim sweep shard I/N of R runs, sweep F`)"
                    .into(),
            )
        })?;
        match &sweep {
            None => sweep = Some((fingerprint, path.clone())),
            Some((expected, from)) if *expected != fingerprint => {
                return Err(bad(format!(
                    "shard {}/{} is of another sweep than {} (sweep {fingerprint}, not {expected}): \
                     the system file, the input CSV, a run option or a --set differs",
                    shard.index,
                    shard.count,
                    from.display()
                )));
            }
            Some(_) => {}
        }
        match plan {
            None => plan = Some((shard.count, total)),
            Some((count, runs)) if count != shard.count || runs != total => {
                return Err(bad(format!(
                    "shard {}/{} of {total} runs does not belong to a sweep of {count} shards and {runs} runs",
                    shard.index, shard.count
                )));
            }
            Some(_) => {}
        }
        if seen_shards.contains(&shard.index) {
            return Err(bad(format!(
                "shard {}/{} given twice",
                shard.index, shard.count
            )));
        }
        seen_shards.push(shard.index);
        let this_header = rows.next().ok_or_else(|| bad("no header line".into()))?;
        match &header {
            None => header = Some((this_header.to_string(), path.clone())),
            Some((expected, from)) if expected != this_header => {
                return Err(bad(format!(
                    "its header differs from that of {}",
                    from.display()
                )));
            }
            Some(_) => {}
        }
        for (k, row) in rows.enumerate() {
            if row.trim().is_empty() {
                continue;
            }
            if !allow_incomplete && let Some(stop) = unfinished(row) {
                return Err(bad(format!(
                    "line {}: run {} did not finish ({stop}); rerun its shard, or merge with \
                     --allow-incomplete",
                    k + 3,
                    row.split(',').next().unwrap_or("?")
                )));
            }
            let number: usize = row
                .split(',')
                .next()
                .and_then(|n| n.parse().ok())
                .ok_or_else(|| {
                    bad(format!(
                        "line `{}` does not start with a run number",
                        row.trim_end()
                    ))
                })?;
            if !shard.contains(number) || number > total {
                return Err(bad(format!(
                    "run {number} is not in shard {}/{} of {total} runs",
                    shard.index, shard.count
                )));
            }
            let mut row = row.to_string();
            if !row.ends_with('\n') {
                row.push('\n');
            }
            lines.push((number, row, path.clone()));
        }
    }
    let (count, total) = plan.expect("at least one summary was read");
    let missing_shards: Vec<String> = (1..=count)
        .filter(|k| !seen_shards.contains(k))
        .map(|k| format!("{k}/{count}"))
        .collect();
    if !missing_shards.is_empty() {
        return Err(Error::Usage(format!(
            "sweep merge: shard(s) {} missing",
            missing_shards.join(", ")
        )));
    }
    lines.sort_by_key(|(number, _, _)| *number);
    for pair in lines.windows(2) {
        if pair[0].0 == pair[1].0 {
            return Err(Error::Usage(format!(
                "sweep merge: run {} appears in {} and {}",
                pair[0].0,
                pair[0].2.display(),
                pair[1].2.display()
            )));
        }
    }
    let present: Vec<usize> = lines.iter().map(|(n, _, _)| *n).collect();
    let missing: Vec<String> = (1..=total)
        .filter(|n| present.binary_search(n).is_err())
        .map(|n| n.to_string())
        .collect();
    if !missing.is_empty() {
        return Err(Error::Usage(format!(
            "sweep merge: run(s) {} missing from the shard summaries",
            missing.join(", ")
        )));
    }
    let mut merged = header.map(|(h, _)| h).unwrap_or_default();
    for (_, line, _) in lines {
        merged.push_str(&line);
    }
    Ok(merged)
}

/// The `stop` field of a summary line (the last but one) when it says the run did not finish.
fn unfinished(row: &str) -> Option<String> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .from_reader(row.as_bytes());
    let record = reader.records().next()?.ok()?;
    let stop = record.get(record.len().checked_sub(2)?)?;
    (stop.starts_with("interrupted") || stop.starts_with("not run")).then(|| stop.to_string())
}

/// A shard summary's text (the one rule of `read_user_file`).
fn read_summary(path: &Path) -> Result<String> {
    Ok(fmi_import::archive::read_user_text(
        path,
        fmi_import::archive::USER_FILE_LIMIT,
    )?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fingerprint_sees_what_changes_a_result_and_nothing_else() {
        let sweep = vec![SweepParameter::parse("gain.k=1,2").unwrap()];
        let options = RunOptions {
            stop_time: Some(1.0),
            parameters: vec![("integrator.x0".into(), "1".into())],
            ..RunOptions::default()
        };
        let base = sweep_fingerprint(b"ssp", None, &options, &sweep);
        assert_eq!(base.len(), 16);
        let quiet = RunOptions {
            progress: !options.progress,
            logging_on: !options.logging_on,
            ..options.clone()
        };
        assert_eq!(sweep_fingerprint(b"ssp", None, &quiet, &sweep), base);
        let changed = [
            sweep_fingerprint(b"ssq", None, &options, &sweep),
            sweep_fingerprint(b"ssp", Some(b""), &options, &sweep),
            sweep_fingerprint(
                b"ssp",
                None,
                &RunOptions {
                    stop_time: Some(2.0),
                    ..options.clone()
                },
                &sweep,
            ),
            sweep_fingerprint(
                b"ssp",
                None,
                &RunOptions {
                    parameters: vec![("integrator.x0".into(), "2".into())],
                    ..options.clone()
                },
                &sweep,
            ),
            sweep_fingerprint(
                b"ssp",
                None,
                &options,
                &[SweepParameter::parse("gain.k=1,3").unwrap()],
            ),
        ];
        for (k, fingerprint) in changed.iter().enumerate() {
            assert_ne!(*fingerprint, base, "change {k}");
        }
        let line = shard_line("2/3".parse().unwrap(), 8, &base);
        let (shard, runs, fingerprint) = parse_shard_line(line.trim_end()).unwrap();
        assert_eq!((shard.index, shard.count, runs), (2, 3, 8));
        assert_eq!(fingerprint, base);
        assert!(parse_shard_line("# pamsim sweep shard 2/3 of 8 runs").is_none());
    }
}
