//! What a calibration reads and what it writes, and the rule that it never writes over what it
//! reads (issue 20 finding 4: a measured file in the output folder under an output's name,
//! `fitted.ssv` or `evaluations.csv`, was overwritten by the calibration reading it). Checked
//! before anything is written, with the criterion of pamsim's one rule for every path a user
//! gives ([`fmi_import::user_file`]).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::config::Config;
use super::experiment::measured_path;
use crate::{Error, Result};
use fmi_import::user_file;

/// Every file a calibration of `config` reads: the config, the system, the measured and the input
/// files (after `--data`).
pub(crate) fn inputs(
    config_path: &Path,
    config: &Config,
    data: &BTreeMap<String, PathBuf>,
) -> Vec<(String, PathBuf)> {
    let mut inputs = vec![
        ("the config".to_string(), config_path.to_path_buf()),
        ("the system".to_string(), config.resolve(&config.system)),
    ];
    for e in &config.experiments {
        if let Some(path) = measured_path(config, e, data) {
            inputs.push((format!("experiment `{}`'s measured file", e.name), path));
        }
        if let Some(path) = &e.input {
            inputs.push((
                format!("experiment `{}`'s input file", e.name),
                config.resolve(path),
            ));
        }
    }
    inputs
}

/// The files `pamsim calibrate` (and `--check`) may write in `out`.
pub(crate) fn outputs(out: &Path, config: &Config) -> Vec<PathBuf> {
    let mut names: Vec<String> = [
        "evaluations.csv",
        "fitted.ssv",
        "parameters.csv",
        "correlations.csv",
        "report.md",
        "objective.png",
        "profiles.csv",
        "identifiability.md",
        "identifiability.csv",
    ]
    .map(String::from)
    .to_vec();
    names.extend(
        config
            .experiments
            .iter()
            .map(|e| format!("fit-{}.png", super::report::file_safe(&e.name))),
    );
    names.into_iter().map(|name| out.join(name)).collect()
}

/// Refuses when an output is one of the inputs, naming both: the same file by the one rule for a
/// user's file ([`fmi_import::user_file::same_file`]: the same path after `.`, `..` and links, or
/// the same device and inode). Checked here, not through the process-wide table of declared
/// outputs, because calibrate is also a library: a caller may well read `fitted.ssv` next.
pub(crate) fn refuse_overwrite(outputs: &[PathBuf], inputs: &[(String, PathBuf)]) -> Result<()> {
    for output in outputs {
        if let Some((what, input)) = inputs
            .iter()
            .find(|(_, input)| user_file::same_file(output, input))
        {
            return Err(Error::Usage(format!(
                "the output {} is {what} ({}): refusing to overwrite an input (move it out of the output folder or choose another --out-dir)",
                output.display(),
                input.display()
            )));
        }
    }
    Ok(())
}

/// `pamsim design`'s outputs in `out` against every file of `config` but the designed experiment's
/// (number `index`) own input file: `design` writes the new excitation there on purpose (the
/// workflow's next step records with it).
pub(crate) fn refuse_design_overwrite(
    config_path: &Path,
    config: &Config,
    index: usize,
    out: &Path,
) -> Result<()> {
    let outputs = ["design-input.csv", "design.md", "design.png"].map(|name| out.join(name));
    let designed = config.experiments[index].input.as_ref();
    let designed = designed.map(|p| config.resolve(p));
    let mut inputs = self::inputs(config_path, config, &BTreeMap::new());
    inputs.retain(|(_, path)| Some(path) != designed.as_ref());
    refuse_overwrite(&outputs, &inputs)
}
