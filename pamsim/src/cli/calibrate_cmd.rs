//! `pamsim calibrate CONFIG.toml`: the arguments and the printed table over the `calibrate` crate.

use super::*;

/// The arguments of `pamsim calibrate`.
#[derive(Debug, Clone, Args)]
pub struct CalibrateArgs {
    /// The calibration config (TOML; see docs/calibrate.md).
    pub config: PathBuf,
    /// Output folder (default: the config's `output`, else `<config stem>-calibration` beside it).
    #[arg(long)]
    pub out_dir: Option<PathBuf>,
    /// Replace an experiment's measured file: `NAME=FILE.csv` (repeat).
    #[arg(long = "data")]
    pub data: Vec<String>,
    /// Continue from the output folder's evaluations.csv.
    #[arg(long)]
    pub resume: bool,
    /// Wall-time budget in seconds (overrides the config's optimizer.time_budget).
    #[arg(long)]
    pub time_budget: Option<f64>,
    /// Most evaluations (overrides optimizer.max_evaluations).
    #[arg(long)]
    pub max_evaluations: Option<usize>,
    /// Parallel runs (overrides optimizer.jobs; 0: all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// No progress bar (it is shown only when stderr is a terminal anyway).
    #[arg(long)]
    pub no_progress: bool,
    /// Identifiability before the fit: the Fisher information of the experiments at the start
    /// point (and `--check-points` points across the bounds); no fit (see docs/calibrate.md).
    #[arg(long)]
    pub check: bool,
    /// `--check`: Latin-hypercube points across the bounds besides the start point.
    #[arg(long, default_value_t = 0)]
    pub check_points: usize,
    /// `--check`: identifiable means the expected 95 % half-width within this fraction of the value.
    #[arg(long, default_value_t = 0.05)]
    pub check_tolerance: f64,
}

/// `pamsim calibrate`: runs, prints the fitted table, returns the exit code.
pub(super) fn command(args: CalibrateArgs) -> Result<i32> {
    let options = calibrate::CalibrateOptions {
        config: args.config,
        out_dir: args.out_dir,
        data: args.data,
        resume: args.resume,
        time_budget: args.time_budget,
        max_evaluations: args.max_evaluations,
        jobs: args.jobs,
        no_progress: args.no_progress,
    };
    if args.check {
        let (check, written) =
            calibrate::run_check(&options, args.check_points, args.check_tolerance)?;
        print!("{}", calibrate::check::table(&check));
        for path in &written {
            println!("wrote {}", path.display());
        }
        return Ok(0);
    }
    let calibration = calibrate::calibrate(&options)?;
    print!("{}", calibrate::summary_table(&calibration));
    for path in &calibration.written {
        println!("wrote {}", path.display());
    }
    Ok(0)
}
