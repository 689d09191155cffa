//! The CSV log of every evaluation (`evaluations.csv`): written as the search goes, read back by
//! `--resume`, which refuses a log of another problem and rows `calibrate` cannot have written.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::{Error, Result};

/// One row of the evaluation log.
#[derive(Debug, Clone, PartialEq)]
pub struct LoggedEvaluation {
    pub evaluation: usize,
    pub phase: String,
    pub cost: f64,
    pub values: Vec<f64>,
    pub seconds: f64,
    pub note: String,
}

/// The CSV log of every evaluation: `evaluation,phase,cost,<parameter names>,seconds,note`.
pub struct EvaluationLog {
    path: PathBuf,
    file: std::fs::File,
}

fn log_header(names: &[String]) -> String {
    let mut header = String::from("evaluation,phase,cost");
    for name in names {
        header.push_str(&format!(",\"{name}\""));
    }
    header.push_str(",seconds,note");
    header
}

impl EvaluationLog {
    /// Creates the log (or, with `resume`, reads it and appends). Returns the rows read.
    pub fn open(
        path: &Path,
        names: &[String],
        resume: bool,
        problem: &str,
    ) -> Result<(EvaluationLog, Vec<LoggedEvaluation>)> {
        let header = log_header(names);
        let first_line = format!("# pamsim calibrate log, problem {problem}");
        let mut rows = Vec::new();
        if resume && path.exists() {
            // The one rule for a user's file: regular (a FIFO is refused, not waited on), size-limited.
            let text =
                fmi_import::archive::read_user_text(path, fmi_import::archive::USER_FILE_LIMIT)?;
            let mut lines = text.lines();
            let stamp = lines.next().unwrap_or("");
            if stamp != first_line {
                return Err(Error::Usage(format!(
                    "--resume: {} is the log of another problem (line 1 `{}`, this one's is `{first_line}`): the config, its bounds or the measured data differ; start without --resume or in another --out-dir",
                    path.display(),
                    stamp.chars().take(80).collect::<String>()
                )));
            }
            let found = lines.next().unwrap_or("");
            if found != header {
                return Err(Error::Usage(format!(
                    "--resume: {} has the header `{found}`, expected `{header}` (the config's parameters changed?)",
                    path.display()
                )));
            }
            for (number, line) in lines.enumerate() {
                if line.trim().is_empty() {
                    continue;
                }
                let row = parse_row(line, names.len()).ok_or_else(|| {
                    Error::Usage(format!(
                        "--resume: {} line {}: expected {} comma-separated fields",
                        path.display(),
                        number + 3,
                        names.len() + 5
                    ))
                })?;
                check_logged(path, number + 3, &row, names)?;
                rows.push(row);
            }
            let file = std::fs::OpenOptions::new()
                .append(true)
                .open(path)
                .map_err(|e| Error::io(path, e))?;
            return Ok((
                EvaluationLog {
                    path: path.to_path_buf(),
                    file,
                },
                rows,
            ));
        }
        let mut file = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
        writeln!(file, "{first_line}\n{header}").map_err(|e| Error::io(path, e))?;
        Ok((
            EvaluationLog {
                path: path.to_path_buf(),
                file,
            },
            rows,
        ))
    }

    pub fn append(&mut self, row: &LoggedEvaluation) -> Result<()> {
        let mut line = format!("{},{},{:?}", row.evaluation, row.phase, row.cost);
        for value in &row.values {
            line.push_str(&format!(",{value:?}"));
        }
        line.push_str(&format!(
            ",{:.3},\"{}\"",
            row.seconds,
            row.note.replace(['"', '\n'], "'")
        ));
        writeln!(self.file, "{line}").map_err(|e| Error::io(&self.path, e))
    }
}

/// A logged row as `calibrate` writes it (finding 17: a NaN or negative cost steered `--resume`):
/// a cost `>= 0` (inf for a failed run) in column 3, finite parameter values.
fn check_logged(path: &Path, line: usize, row: &LoggedEvaluation, names: &[String]) -> Result<()> {
    if row.cost.is_nan() || row.cost < 0.0 {
        return Err(Error::Usage(format!(
            "--resume: {} line {line}, column 3 (cost): {} is not a cost (>= 0, inf for a failed run)",
            path.display(),
            row.cost
        )));
    }
    if let Some(j) = row.values.iter().position(|v| !v.is_finite()) {
        return Err(Error::Usage(format!(
            "--resume: {} line {line}, column {} (`{}`): {} is not a finite value",
            path.display(),
            j + 4,
            names[j],
            row.values[j]
        )));
    }
    Ok(())
}

fn parse_row(line: &str, parameters: usize) -> Option<LoggedEvaluation> {
    let mut fields = line.splitn(parameters + 5, ',');
    let evaluation = fields.next()?.trim().parse().ok()?;
    let phase = fields.next()?.trim().to_string();
    let cost = fields.next()?.trim().parse().ok()?;
    let values = (0..parameters)
        .map(|_| fields.next()?.trim().parse().ok())
        .collect::<Option<Vec<f64>>>()?;
    let seconds = fields.next()?.trim().parse().ok()?;
    let note = fields.next()?.trim().trim_matches('"').to_string();
    Some(LoggedEvaluation {
        evaluation,
        phase,
        cost,
        values,
        seconds,
        note,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_rows_round_trip() {
        let row = LoggedEvaluation {
            evaluation: 3,
            phase: "lhs".into(),
            cost: 1.25,
            values: vec![0.1, 2e-9],
            seconds: 0.5,
            note: "failed, at t = 1".into(),
        };
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("log.csv");
        let names = vec!["a.b".to_string(), "a.c".to_string()];
        let (mut log, rows) = EvaluationLog::open(&path, &names, false, "p1").unwrap();
        assert!(rows.is_empty());
        log.append(&row).unwrap();
        drop(log);
        let (_, rows) = EvaluationLog::open(&path, &names, true, "p1").unwrap();
        // Issue 20 finding 4: a log of another problem (bounds, config or data changed) is refused.
        let other = EvaluationLog::open(&path, &names, true, "p2")
            .err()
            .unwrap()
            .to_string();
        assert!(other.contains("the log of another problem"), "{other}");
        assert_eq!(rows, vec![row]);
        let error = EvaluationLog::open(&path, &names[..1], true, "p1")
            .err()
            .unwrap()
            .to_string();
        assert!(error.contains("header"), "{error}");
    }
}
