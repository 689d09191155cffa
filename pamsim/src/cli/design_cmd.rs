//! `pamsim design CONFIG.toml`: the arguments over `calibrate::design`.

use super::*;

/// The arguments of `pamsim design`.
#[derive(Debug, Clone, Args)]
pub struct DesignArgs {
    /// The calibration config with a `[design]` section (see docs/calibrate.md).
    pub config: PathBuf,
    /// Output folder (default `<config stem>-design` beside the config).
    #[arg(long)]
    pub out_dir: Option<PathBuf>,
    /// Candidate designs (overrides design.max_evaluations).
    #[arg(long)]
    pub max_evaluations: Option<usize>,
    /// Parallel runs (overrides optimizer.jobs; 0: all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// D-optimal (log det of the information) or E-optimal (its smallest eigenvalue); overrides
    /// design.criterion.
    #[arg(long, value_enum)]
    pub criterion: Option<DesignCriterion>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DesignCriterion {
    D,
    E,
}

/// `pamsim design`: designs, prints the summary and the files, returns the exit code.
pub(super) fn command(args: DesignArgs) -> Result<i32> {
    let options = calibrate::design::DesignOptions {
        config: args.config,
        out_dir: args.out_dir,
        max_evaluations: args.max_evaluations,
        jobs: args.jobs,
        criterion: args.criterion.map(|c| match c {
            DesignCriterion::D => calibrate::design::Criterion::D,
            DesignCriterion::E => calibrate::design::Criterion::E,
        }),
    };
    let (summary, written) = calibrate::design_report::run(&options)?;
    print!("{summary}");
    for path in &written {
        println!("wrote {}", path.display());
    }
    Ok(0)
}
