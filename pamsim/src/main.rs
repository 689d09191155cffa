//! `pamsim`: see `pamsim --help` and the crate README.
use std::process::ExitCode;

mod cli;
mod error;
mod interrupt;
mod stdout_relay;

fn main() -> ExitCode {
    // A closed stdout must not panic any print (issue 20 finding 9).
    let relay = stdout_relay::install();
    let code = run();
    if let Some(relay) = relay {
        relay.finish();
    }
    code
}

fn run() -> ExitCode {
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
