//! `pamsim`: see `pamsim --help` and the crate README.
use std::process::ExitCode;

mod cli;
mod error;
mod interrupt;

fn main() -> ExitCode {
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    // `pamsim rig ARGS...` goes to the rig emulator as it is, with its own exit codes.
    if args.get(1).is_some_and(|a| a == "rig") {
        let rest: Vec<String> = args[2..]
            .iter()
            .map(|a| a.to_string_lossy().into_owned())
            .collect();
        return rig_emulator::run_cli(&rest);
    }
    ExitCode::from(u8::try_from(cli::main_with_args(args)).unwrap_or(1))
}
