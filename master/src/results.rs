//! Simulation results and their CSV form: a `time` column and one column per variable, named
//! `component.variable`, header names quoted, values as shortest round-trip decimals (Booleans 0/1).
//! FMPy's `fmpy.util.read_csv` reads these files.

use std::io::{BufRead, Write};
use std::path::Path;

use crate::{Error, Result};

#[derive(Debug, Clone, PartialEq, Default)]
pub struct Results {
    /// Column names after `time`.
    pub names: Vec<String>,
    /// Row-major values, `1 + names.len()` per row (time first).
    pub values: Vec<f64>,
}

impl Results {
    pub fn new(names: Vec<String>) -> Results {
        Results {
            names,
            values: Vec::new(),
        }
    }

    pub fn width(&self) -> usize {
        self.names.len() + 1
    }

    pub fn len(&self) -> usize {
        self.values.len() / self.width()
    }

    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    pub fn push_row(&mut self, time: f64, row: &[f64]) {
        debug_assert_eq!(row.len(), self.names.len());
        self.values.push(time);
        self.values.extend_from_slice(row);
    }

    pub fn row(&self, index: usize) -> &[f64] {
        let width = self.width();
        &self.values[index * width..(index + 1) * width]
    }

    pub fn time(&self) -> Vec<f64> {
        (0..self.len()).map(|i| self.row(i)[0]).collect()
    }

    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// The values of one column (not `time`).
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let index = self.column_index(name)? + 1;
        Some((0..self.len()).map(|i| self.row(i)[index]).collect())
    }

    pub fn last_time(&self) -> Option<f64> {
        (!self.is_empty()).then(|| self.row(self.len() - 1)[0])
    }

    pub fn write_csv(&self, path: &Path) -> Result<()> {
        let file = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
        let mut out = std::io::BufWriter::new(file);
        self.write_csv_to(&mut out)
            .map_err(|e| Error::io(path, e))?;
        out.flush().map_err(|e| Error::io(path, e))
    }

    pub fn write_csv_to(&self, out: &mut dyn Write) -> std::io::Result<()> {
        write!(out, "\"time\"")?;
        for name in &self.names {
            write!(out, ",\"{}\"", name.replace('"', "'"))?;
        }
        writeln!(out)?;
        for index in 0..self.len() {
            for (column, value) in self.row(index).iter().enumerate() {
                if column > 0 {
                    write!(out, ",")?;
                }
                write!(out, "{value:?}")?;
            }
            writeln!(out)?;
        }
        Ok(())
    }

    /// Reads a CSV with a header of (optionally quoted) names and numeric values; the first column is time.
    pub fn read_csv(path: &Path) -> Result<Results> {
        // A regular file only (a FIFO would block the read forever, issue 9 item 4).
        let file = crate::importer::archive::open_regular_file(path)?;
        let mut lines = std::io::BufReader::new(file).lines();
        let bad = |reason: String| Error::Usage(format!("{}: {reason}", path.display()));
        let header = lines
            .next()
            .ok_or_else(|| bad("empty file".into()))?
            .map_err(|e| Error::io(path, e))?;
        let names: Vec<String> = header
            .split(',')
            .map(|n| n.trim().trim_matches('"').to_string())
            .collect();
        if names.is_empty() {
            return Err(bad("no columns".into()));
        }
        let mut results = Results::new(names[1..].to_vec());
        for (number, line) in lines.enumerate() {
            let line = line.map_err(|e| Error::io(path, e))?;
            if line.trim().is_empty() {
                continue;
            }
            let row: Vec<f64> = line
                .split(',')
                .map(|v| {
                    v.trim()
                        .parse::<f64>()
                        .map_err(|_| bad(format!("line {}: `{v}` is not a number", number + 2)))
                })
                .collect::<Result<_>>()?;
            if row.len() != names.len() {
                return Err(bad(format!(
                    "line {}: {} values for {} columns",
                    number + 2,
                    row.len(),
                    names.len()
                )));
            }
            results.push_row(row[0], &row[1..]);
        }
        Ok(results)
    }
}

/// Input signals read from a CSV (first column time, others `component.variable`). Reals are
/// interpolated linearly, other types hold the last value; before the first and after the last
/// sample the end values are held.
#[derive(Debug, Clone)]
pub struct InputTable {
    table: Results,
}

impl InputTable {
    pub fn read(path: &Path) -> Result<InputTable> {
        let table = Results::read_csv(path)?;
        let time = table.time();
        if time.windows(2).any(|w| w[1] < w[0]) {
            return Err(Error::Usage(format!(
                "{}: time must not decrease",
                path.display()
            )));
        }
        Ok(InputTable { table })
    }

    pub fn from_results(table: Results) -> InputTable {
        InputTable { table }
    }

    pub fn names(&self) -> &[String] {
        &self.table.names
    }

    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.table.column_index(name)
    }

    /// The value of column `index` at `time`.
    pub fn value(&self, index: usize, time: f64, interpolate: bool) -> f64 {
        let n = self.table.len();
        if n == 0 {
            return 0.0;
        }
        let t = |i: usize| self.table.row(i)[0];
        let v = |i: usize| self.table.row(i)[index + 1];
        if time <= t(0) {
            return v(0);
        }
        if time >= t(n - 1) {
            return v(n - 1);
        }
        // Last sample with t <= time.
        let (mut low, mut high) = (0, n - 1);
        while high - low > 1 {
            let middle = (low + high) / 2;
            if t(middle) <= time {
                low = middle
            } else {
                high = middle
            }
        }
        if !interpolate || t(high) == t(low) {
            return v(low);
        }
        let w = (time - t(low)) / (t(high) - t(low));
        v(low) + w * (v(high) - v(low))
    }
}
