//! NaN and infinite outputs (issue 20 finding 18: recorded with exit 0 and no word): an observer
//! that warns once per output variable, with its name, the value and the time it was first seen,
//! and sums them up at the end. The values are recorded as they are.

use model_description::{BaseType, Causality};

use crate::Result;
use crate::simulation::{Column, Observer, Row};

/// Watches every Real output of a run for NaN and infinite values.
#[derive(Debug, Default)]
pub struct NonFiniteObserver {
    /// (column index, name) of the Real outputs.
    watched: Vec<(usize, String)>,
    /// (name, first time, value) of the outputs seen not finite, in the order seen.
    seen: Vec<(String, f64, f64)>,
}

impl NonFiniteObserver {
    pub fn new() -> NonFiniteObserver {
        NonFiniteObserver::default()
    }

    /// (name, first time, value) of every output that was not finite.
    pub fn seen(&self) -> &[(String, f64, f64)] {
        &self.seen
    }

    /// One line for the end of the run, `None` when every output stayed finite.
    pub fn summary(&self) -> Option<String> {
        (!self.seen.is_empty()).then(|| {
            let names: Vec<String> = (self.seen.iter())
                .map(|(name, time, value)| {
                    format!("{name} ({value} at t = {})", crate::algorithms::num(*time))
                })
                .collect();
            format!(
                "{} output(s) were NaN or infinite, recorded as they were: {}",
                self.seen.len(),
                names.join(", ")
            )
        })
    }
}

impl Observer for NonFiniteObserver {
    fn start(&mut self, columns: &[Column]) -> Result<()> {
        self.watched = (columns.iter().enumerate())
            .filter(|(_, c)| c.base_type == BaseType::Real && c.causality == Causality::Output)
            .map(|(k, c)| (k, c.name.clone()))
            .collect();
        Ok(())
    }

    fn step(&mut self, row: &Row<'_>) -> Result<()> {
        let mut k = 0;
        while k < self.watched.len() {
            let value = row.get(self.watched[k].0);
            if value.is_finite() {
                k += 1;
                continue;
            }
            // Once per variable: it is watched no longer.
            let (_, name) = self.watched.remove(k);
            log::warn!(
                "{name} is {value} at t = {} (recorded as it is)",
                crate::algorithms::num(row.time())
            );
            self.seen.push((name, row.time(), value));
        }
        Ok(())
    }
}
