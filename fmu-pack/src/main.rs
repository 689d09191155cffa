//! `fmu-pack`: writes an FMI 2.0 or FMI 3.0 `.fmu` archive.
//!
//! ```text
//! fmu-pack --model-description MD.xml --binary libfmu_plant.so --out dist/pam_arm_plant.fmu
//!          [--readme README.md]... [--resources DIR] [--fmi3-model-description MD3.xml]
//! ```
//! With `--fmi3-model-description` the archive is FMI 3.0: that description at the root and the
//! binary under `binaries/x86_64-linux/`; the FMI 2.0 description of the same table is still checked
//! and documents the variables.
//! Layout: `modelDescription.xml` at the root, `binaries/linux64/<modelIdentifier>.so` (no `lib`
//! prefix), `documentation/index.html` (variables, units, the model's README with its equations) and
//! `resources/` when a folder is given. The description is validated before anything is written.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;

/// Packs a built FMU shared library and its modelDescription.xml into an FMI 2.0 .fmu archive:
/// modelDescription.xml at the root, binaries/linux64/<modelIdentifier>.so, documentation/index.html
/// and resources/. The description is validated before anything is written.
#[derive(Debug, Parser)]
#[command(name = "fmu-pack", version)]
struct Args {
    /// The FMU's modelDescription.xml
    #[arg(long, value_name = "MD.xml")]
    model_description: PathBuf,
    /// The built shared library (stored as binaries/linux64/<modelIdentifier>.so)
    #[arg(long, value_name = "LIB.so")]
    binary: PathBuf,
    /// The archive to write
    #[arg(long, value_name = "OUT.fmu")]
    out: PathBuf,
    /// A Markdown file for documentation/index.html (repeatable)
    #[arg(long, value_name = "README.md")]
    readme: Vec<PathBuf>,
    /// A folder copied to resources/
    #[arg(long, value_name = "DIR")]
    resources: Option<PathBuf>,
    /// Write an FMI 3.0 archive with this modelDescription.xml (binaries/x86_64-linux/)
    #[arg(long, value_name = "MD3.xml")]
    fmi3_model_description: Option<PathBuf>,
}

impl From<Args> for fmu_pack::Package {
    fn from(a: Args) -> Self {
        fmu_pack::Package {
            model_description: a.model_description,
            binary: a.binary,
            out: a.out,
            readme: a.readme,
            resources: a.resources,
            fmi3_model_description: a.fmi3_model_description,
        }
    }
}

fn main() -> ExitCode {
    let package: fmu_pack::Package = match Args::try_parse() {
        Ok(args) => args.into(),
        Err(e) => {
            // Help and version go to stdout with exit 0; usage errors to stderr with exit 2.
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    match fmu_pack::pack(&package) {
        Ok(summary) => {
            println!("{summary}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmu-pack: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_flag_reaches_the_package() {
        let a = Args::try_parse_from([
            "fmu-pack",
            "--model-description",
            "md.xml",
            "--binary",
            "lib.so",
            "--out",
            "x.fmu",
            "--readme",
            "a.md",
            "--readme",
            "b.md",
            "--resources",
            "res",
        ])
        .unwrap();
        let p: fmu_pack::Package = a.into();
        assert_eq!(p.model_description, PathBuf::from("md.xml"));
        assert_eq!(p.binary, PathBuf::from("lib.so"));
        assert_eq!(p.out, PathBuf::from("x.fmu"));
        assert_eq!(p.readme, [PathBuf::from("a.md"), PathBuf::from("b.md")]);
        assert_eq!(p.resources, Some(PathBuf::from("res")));
    }

    #[test]
    fn a_missing_or_unknown_flag_is_named() {
        let e = Args::try_parse_from(["fmu-pack", "--binary", "lib.so", "--out", "x.fmu"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("--model-description"), "{e}");
        let e = Args::try_parse_from(["fmu-pack", "--frobnicate"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("--frobnicate"), "{e}");
        let e = Args::try_parse_from(["fmu-pack", "--out"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("--out"), "{e}");
    }
}
