//! Input tables: signals read from a CSV for the unconnected inputs of a run (`--input`).

use std::path::{Path, PathBuf};

use super::Results;
use crate::{Error, Result};

/// Input signals read from a CSV (first column time, others `component.variable`). Reals are
/// interpolated linearly, other types hold the last value; before the first and after the last
/// sample the end values are held.
#[derive(Debug, Clone)]
pub struct InputTable {
    table: Results,
    /// The file it was read from (for messages).
    path: PathBuf,
}

impl InputTable {
    pub fn read(path: &Path) -> Result<InputTable> {
        let table = Results::read_csv(path)?;
        let time = table.time();
        if let Some(k) = time.windows(2).position(|w| w[1] < w[0]) {
            return Err(Error::Usage(format!(
                "{}: line {}: time {} is before the previous row's {}: time must not decrease",
                path.display(),
                k + 3,
                crate::algorithms::num(time[k + 1]),
                crate::algorithms::num(time[k])
            )));
        }
        for row in 0..table.len() {
            if let Some(k) = table.row(row).iter().position(|v| !v.is_finite()) {
                return Err(Error::Usage(format!(
                    "{}: line {}, column {}: {} is not a finite number",
                    path.display(),
                    row + 2,
                    k + 1,
                    table.row(row)[k]
                )));
            }
        }
        Ok(InputTable {
            table,
            path: path.to_path_buf(),
        })
    }

    pub fn from_results(table: Results) -> InputTable {
        Self::from_results_at(table, "(input table)")
    }

    /// A table made in memory from a file's columns, named by `origin` in messages (calibration's
    /// replayed columns of a measured log).
    pub fn from_results_at(table: Results, origin: impl Into<PathBuf>) -> InputTable {
        InputTable {
            table,
            path: origin.into(),
        }
    }

    /// The file the table was read from (`(input table)` for one made in memory).
    pub fn path(&self) -> &Path {
        &self.path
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
