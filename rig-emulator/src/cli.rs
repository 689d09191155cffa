//! The command line of `pamsim rig` / `pam-rig`, parsed by clap (derive). Every value is checked where
//! it is parsed, and a refusal names the flag, the value and what was expected.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use clap::Parser;
use dcp::{AllowedMaster, OpMode, Uuid};

use crate::{DEFAULT_PORT, Emulator, EmulatorHandle, EmulatorOptions, apply_parameter_set};

/// A DCP 1.0 slave over UDP with the pam-arm plant physics behind it: the emulated rig that
/// pam_arm_rig.fmu talks to. Prints `listening on ADDR` when ready, runs until killed (or --duration).
#[derive(Debug, Parser)]
#[command(name = "pamsim rig", disable_version_flag = true)]
struct RigArgs {
    /// Control address (port 0 = any free port)
    #[arg(long, value_name = "ADDR:PORT", default_value_t = SocketAddr::from(([127, 0, 0, 1], DEFAULT_PORT)))]
    bind: SocketAddr,
    /// nrt = lock-step, srt = soft real time on its own clock, both
    #[arg(long, value_enum, default_value = "both")]
    mode: Mode,
    /// Drop each sent datagram with probability P (tests)
    #[arg(long, value_name = "P", default_value_t = 0.0, value_parser = probability, allow_negative_numbers = true)]
    drop: f64,
    /// With --delay-ms: delay a datagram with probability P (reordering)
    #[arg(long, value_name = "P", default_value_t = 0.0, value_parser = probability, allow_negative_numbers = true, requires = "delay_ms")]
    delay: f64,
    /// The longest delay of --delay, ms
    #[arg(long, value_name = "MAX", default_value_t = 0)]
    delay_ms: u64,
    /// Send a datagram twice with probability P
    #[arg(long, value_name = "P", default_value_t = 0.0, value_parser = probability, allow_negative_numbers = true)]
    duplicate: f64,
    /// Seed of the fault injection
    #[arg(long, value_name = "N", default_value_t = 1)]
    seed: u64,
    /// Write the slave description (.dcpx) there
    #[arg(long, value_name = "FILE")]
    dcpx: Option<PathBuf>,
    /// Master silence that centres the valves and errors the slave (0 = off); after twice as long
    /// the rig forgets that master, in any state
    #[arg(long, value_name = "N", default_value_t = 2000)]
    watchdog_ms: u64,
    /// How long each intermediate DCP state lasts (PREPARING, COMPUTING, ...), ms
    #[arg(long, value_name = "N", default_value_t = 2.0, value_parser = transition_ms, allow_negative_numbers = true)]
    transition_ms: f64,
    /// Talk only to the master at ADDR (IP or IP:PORT); DCP has no authentication
    #[arg(long, value_name = "ADDR", value_parser = allowed_master)]
    allow: Option<AllowedMaster>,
    /// The slave's UUID
    #[arg(long, value_name = "UUID", value_parser = uuid)]
    uuid: Option<Uuid>,
    /// Load on the upper arm, kg
    #[arg(long, value_name = "KG", allow_negative_numbers = true)]
    load_upper_arm: Option<f64>,
    /// Load on the forearm, kg
    #[arg(long, value_name = "KG", allow_negative_numbers = true)]
    load_forearm: Option<f64>,
    /// Plant parameters from an SSP parameter set (.ssv): the hidden arm; names as in the plant
    /// FMU, optionally prefixed by a component (`plant.valve.time_constant`). Applied before
    /// --load-upper-arm and --load-forearm
    #[arg(long, value_name = "FILE.ssv")]
    parameter_set: Option<PathBuf>,
    /// Stop after S seconds (default: run until killed)
    #[arg(long, value_name = "S", value_parser = duration_s, allow_negative_numbers = true)]
    duration: Option<f64>,
}

#[derive(Debug, Clone, Copy, clap::ValueEnum)]
enum Mode {
    Nrt,
    Srt,
    Both,
}

/// A number in `range`; a refusal names the value and says what the range means (`limit`).
fn number_in(text: &str, range: std::ops::RangeInclusive<f64>, limit: &str) -> Result<f64, String> {
    let value: f64 = text
        .parse()
        .map_err(|_| format!("`{text}` is not a number"))?;
    if range.contains(&value) {
        Ok(value)
    } else {
        Err(format!("{value} is not {limit}"))
    }
}

fn probability(text: &str) -> Result<f64, String> {
    number_in(text, 0.0..=1.0, "a probability in 0..=1")
}

fn transition_ms(text: &str) -> Result<f64, String> {
    number_in(text, 0.0..=10_000.0, "a time in 0..=10000 ms")
}

fn duration_s(text: &str) -> Result<f64, String> {
    // Finite: Duration::from_secs_f64 refuses more than about 5.8e11 years.
    number_in(text, 0.0..=1e15, "a time >= 0 s (at most 1e15 s)")
}

fn allowed_master(text: &str) -> Result<AllowedMaster, String> {
    AllowedMaster::parse(text).ok_or_else(|| format!("`{text}` is not IP or IP:PORT"))
}

fn uuid(text: &str) -> Result<Uuid, String> {
    Uuid::parse(text).ok_or_else(|| format!("`{text}` is not a UUID"))
}

/// Parsed command line of `pamsim rig`.
#[derive(Debug, Clone)]
pub struct CliOptions {
    /// The emulator.
    pub emulator: EmulatorOptions,
    /// Stop after this long (None: run until killed).
    pub duration: Option<Duration>,
}

impl RigArgs {
    fn options(self) -> Result<CliOptions, String> {
        let mut o = EmulatorOptions {
            bind: self.bind,
            op_modes: match self.mode {
                Mode::Nrt => vec![OpMode::NRT],
                Mode::Srt => vec![OpMode::SRT],
                Mode::Both => vec![OpMode::NRT, OpMode::SRT],
            },
            watchdog: (self.watchdog_ms > 0).then(|| Duration::from_millis(self.watchdog_ms)),
            transition: Duration::from_secs_f64(self.transition_ms / 1000.0),
            allow: self.allow,
            dcpx: self.dcpx,
            ..Default::default()
        };
        if let Some(uuid) = self.uuid {
            o.uuid = uuid;
        }
        o.faults.drop = self.drop;
        o.faults.delay = self.delay;
        o.faults.max_delay = Duration::from_millis(self.delay_ms);
        o.faults.duplicate = self.duplicate;
        o.faults.seed = self.seed;
        if o.faults.delay > 0.0 && o.faults.max_delay.is_zero() {
            return Err(format!(
                "--delay {} needs --delay-ms MAX > 0 (the longest delay)",
                o.faults.delay
            ));
        }
        if let Some(path) = &self.parameter_set {
            apply_parameter_set(&mut o.plant, path)?;
        }
        if let Some(kg) = self.load_upper_arm {
            o.plant.load_upper_arm_kg = kg;
        }
        if let Some(kg) = self.load_forearm {
            o.plant.load_forearm_kg = kg;
        }
        o.plant.validate().map_err(|e| format!("plant: {e}"))?;
        Ok(CliOptions {
            emulator: o,
            duration: self.duration.map(Duration::from_secs_f64),
        })
    }
}

/// Parses the arguments of `pamsim rig` (without the `rig`). `--help` comes back as an error whose
/// text is the help; [`run_cli`] prints it to stdout and exits 0.
pub fn parse_args(args: &[String]) -> Result<CliOptions, String> {
    let parsed = RigArgs::try_parse_from(
        std::iter::once("pamsim rig").chain(args.iter().map(String::as_str)),
    )
    .map_err(|e| e.to_string())?;
    parsed.options()
}

/// `pamsim rig ARGS...`: exit 0 after --duration, 2 on a usage error, 1 when the slave cannot start.
pub fn run_cli(args: &[String]) -> ExitCode {
    let parsed = match RigArgs::try_parse_from(
        std::iter::once("pamsim rig").chain(args.iter().map(String::as_str)),
    ) {
        Ok(parsed) => parsed,
        Err(e) => {
            // clap prints help to stdout (exit 0) and usage errors to stderr (exit 2).
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    // The one rule for a user's file: the parameter set must not be the `.dcpx` this run writes.
    fmi_import::user_file::declare_outputs(parsed.dcpx.iter().map(|p| ("--dcpx", p.as_path())));
    let options = match parsed.options() {
        Ok(o) => o,
        Err(message) => {
            eprintln!(
                "pamsim rig: {}",
                model_description::text::compact_numbers(&message)
            );
            return ExitCode::from(2);
        }
    };
    let dcpx = options.emulator.dcpx.clone();
    let allow = options.emulator.allow;
    // Before the address is printed: a signal from then on ends the session cleanly.
    let signals = signals();
    let handle = match Emulator::start(options.emulator) {
        Ok(h) => h,
        Err(e) => {
            eprintln!("pamsim rig: {e}");
            return ExitCode::from(1);
        }
    };
    println!("listening on {}", handle.local_addr());
    if let Some(path) = dcpx {
        println!("wrote {}", path.display());
    }
    // Line-buffered stdout may sit in a pipe: flush so that a parent sees the address now.
    use std::io::Write;
    let _ = std::io::stdout().flush();
    if wait_for_signal(signals, options.duration, &handle, allow) {
        let status = handle.status();
        drop(handle);
        eprintln!(
            "pamsim rig: interrupted at t = {} s of session {} (valves centred)",
            model_description::text::readable(status.time_s),
            status.sessions
        );
        return ExitCode::from(INTERRUPTED);
    }
    drop(handle);
    ExitCode::SUCCESS
}

/// The exit code of `pamsim rig` ended by Ctrl-C, SIGTERM or SIGHUP (as `pamsim run`'s).
pub const INTERRUPTED: u8 = 130;

/// The signals (Ctrl-C, SIGTERM, SIGHUP) as a channel; `None` when the host program has its own
/// handler (then its behaviour stands).
fn signals() -> Option<std::sync::mpsc::Receiver<()>> {
    let (signal, signalled) = std::sync::mpsc::channel();
    ctrlc::set_handler(move || {
        let _ = signal.send(());
    })
    .ok()
    .map(|()| signalled)
}

/// Waits `duration` (`None`: for ever); whether a signal ended the wait. Meanwhile says once
/// which master address the `--allow` rule refused (issue 20 finding 17).
fn wait_for_signal(
    signals: Option<std::sync::mpsc::Receiver<()>>,
    duration: Option<Duration>,
    handle: &EmulatorHandle,
    allow: Option<AllowedMaster>,
) -> bool {
    let end = duration.map(|d| std::time::Instant::now() + d);
    let mut reported = None;
    loop {
        let left = end.map(|e| e.saturating_duration_since(std::time::Instant::now()));
        if left == Some(Duration::ZERO) {
            return false;
        }
        let slice = left.map_or(REPORT_INTERVAL, |l| l.min(REPORT_INTERVAL));
        match &signals {
            Some(signalled) if signalled.recv_timeout(slice).is_ok() => return true,
            Some(_) => {}
            None => std::thread::sleep(slice),
        }
        if let (Some(allow), Some(stats)) = (allow, handle.stats())
            && stats.last_not_allowed.is_some()
            && stats.last_not_allowed != reported
        {
            reported = stats.last_not_allowed;
            let rule = match allow {
                AllowedMaster::Ip(_) => "any port of that IP address, no other",
                AllowedMaster::Socket(_) => "that address and port, no other",
            };
            eprintln!(
                "pamsim rig: refused the master at {} ({} datagram(s) refused so far): --allow {allow} admits {rule}",
                reported.expect("checked above"),
                stats.not_allowed
            );
        }
    }
}

/// How often the wait looks at the slave's refusals.
const REPORT_INTERVAL: Duration = Duration::from_millis(100);

#[cfg(test)]
mod tests {
    use super::*;

    fn args(line: &str) -> Vec<String> {
        line.split(' ').map(String::from).collect()
    }

    #[test]
    fn defaults_are_the_documented_ones() {
        let o = parse_args(&[]).unwrap();
        assert_eq!(
            o.emulator.bind,
            SocketAddr::from(([127, 0, 0, 1], DEFAULT_PORT))
        );
        assert_eq!(o.emulator.op_modes, vec![OpMode::NRT, OpMode::SRT]);
        assert_eq!(o.emulator.faults.seed, 1);
        assert_eq!(o.emulator.watchdog, Some(Duration::from_secs(2)));
        assert_eq!(o.emulator.transition, dcp::DEFAULT_TRANSITION);
        assert_eq!(o.emulator.uuid, crate::default_uuid());
        assert_eq!(o.duration, None);
    }

    #[test]
    fn cli_arguments() {
        let o = parse_args(&args("--bind 127.0.0.1:0 --mode nrt --drop 0.05 --delay-ms 5 --delay 0.05 --duplicate 0.02 --seed 7 --watchdog-ms 300 --load-forearm 1.5 --duration 0.25")).unwrap();
        assert_eq!(o.emulator.op_modes, vec![OpMode::NRT]);
        assert_eq!(o.emulator.faults.seed, 7);
        assert_eq!(o.emulator.faults.max_delay, Duration::from_millis(5));
        assert_eq!(o.emulator.watchdog, Some(Duration::from_millis(300)));
        assert_eq!(o.emulator.plant.load_forearm_kg, 1.5);
        assert_eq!(o.emulator.transition, dcp::DEFAULT_TRANSITION);
        assert_eq!(o.emulator.allow, None);
        assert_eq!(o.duration, Some(Duration::from_millis(250)));
        let o = parse_args(&args(
            "--transition-ms 7.5 --allow 10.0.0.2 --watchdog-ms 0",
        ))
        .unwrap();
        assert_eq!(o.emulator.transition, Duration::from_micros(7500));
        assert_eq!(o.emulator.watchdog, None);
        assert_eq!(
            o.emulator.allow,
            Some(AllowedMaster::Ip("10.0.0.2".parse().unwrap()))
        );
        let o = parse_args(&args("--allow 10.0.0.2:4000")).unwrap();
        assert_eq!(
            o.emulator.allow,
            Some(AllowedMaster::Socket("10.0.0.2:4000".parse().unwrap()))
        );
    }

    #[test]
    fn a_refusal_names_the_flag_the_value_and_the_limit() {
        for (line, expected) in [
            (
                "--allow rig.local",
                ["--allow", "rig.local", "IP or IP:PORT"],
            ),
            (
                "--transition-ms -1",
                ["--transition-ms", "-1", "0..=10000 ms"],
            ),
            ("--drop 2", ["--drop", "2", "probability in 0..=1"]),
            ("--duration -3", ["--duration", "-3", ">= 0 s"]),
            ("--mode fast", ["--mode", "fast", "nrt"]),
            ("--bind localhost", ["--bind", "localhost", "ADDR:PORT"]),
            ("--uuid 12", ["--uuid", "12", "not a UUID"]),
            ("--delay 0.1", ["--delay", "--delay-ms", ""]),
            (
                "--delay 0.1 --delay-ms 0",
                ["--delay", "0.1", "--delay-ms MAX > 0"],
            ),
            ("--load-forearm -1", ["load", "-1", ""]),
            ("--what", ["--what", "", ""]),
        ] {
            let error = parse_args(&args(line)).unwrap_err();
            for part in expected {
                assert!(error.contains(part), "`{line}`: `{part}` not in {error}");
            }
        }
    }

    #[test]
    fn help_is_not_an_error_of_the_user() {
        let e = RigArgs::try_parse_from(["pamsim rig", "--help"]).unwrap_err();
        assert!(!e.use_stderr());
        let help = e.to_string();
        for flag in [
            "--bind",
            "--parameter-set",
            "--transition-ms",
            "--allow",
            "--duration",
        ] {
            assert!(help.contains(flag), "{flag} missing from the help:\n{help}");
        }
    }
}
