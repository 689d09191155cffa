//! Regression tests of issue 20's remaining findings (engineer h20r) against `pamsim` as a
//! process: the one rule for a user's file (10), closed stdout (9), signals during a rig run (15),
//! messages (16), the rig's `--allow` (17), smaller refusals (18). Each test names its finding.

use std::path::{Path, PathBuf};
use std::time::Duration;

use crate::hardening::{Outcome, pamsim_within};
use crate::support::{out_dir, test_fmu};

fn pamsim(args: &[&str]) -> Outcome {
    pamsim_within(args, None, Duration::from_secs(30))
}

fn unique(name: &str) -> PathBuf {
    static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let serial = COUNTER.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    out_dir().join(format!("review3-{}-{serial}-{name}", std::process::id()))
}

fn s(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// Every command line that reads a user's file `X`, with `dir` for its outputs.
fn readers(x: &str, fmu: &str, dir: &str) -> Vec<Vec<String>> {
    let out = format!("{dir}/out.csv");
    let component = format!("a={x}");
    let lines: Vec<Vec<&str>> = vec![
        vec!["info", x],
        vec!["validate", x],
        vec!["run", x, "--out", &out],
        vec!["run", fmu, "--input", x, "--out", &out],
        vec!["run", fmu, "--parameter-set", x, "--out", &out],
        vec![
            "sweep",
            fmu,
            "--param",
            "integrator.x0=1,2",
            "--parameter-set",
            x,
            "--out-dir",
            dir,
        ],
        vec!["sweep", "merge", x, "--out", &out],
        vec!["ssp", "show", x],
        vec!["ssp", "create", &out, "--fmu", &component],
        vec!["rig", "--parameter-set", x, "--bind", "127.0.0.1:0"],
        vec!["calibrate", x],
        vec!["design", x],
    ];
    (lines.into_iter())
        .map(|l| l.into_iter().map(String::from).collect())
        .collect()
}

/// Finding 10: a FIFO as `--parameter-set` (run and rig), the calibrate config or the `--resume`
/// log blocked forever. Every path a user gives goes through one rule: a FIFO, a folder, a device
/// and a file above the size limit are refused at once by every command, the message naming what
/// the path is or the limit.
#[test]
fn bug10_every_input_path_is_a_regular_file_under_the_size_limit() {
    let fmu = test_fmu("integrator");
    let dir = unique("rule");
    std::fs::create_dir_all(&dir).unwrap();
    let fifo = dir.join("fifo");
    assert!(
        std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let folder = dir.join("folder");
    std::fs::create_dir_all(&folder).unwrap();
    // Sparse: 5 GiB on paper, nothing on disk; above the text (256 MiB) and archive (4 GiB) limits.
    let big = dir.join("big");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(5 << 30)
        .unwrap();
    for (path, needle) in [
        (fifo.as_path(), "is a FIFO (named pipe), not a regular file"),
        (folder.as_path(), "is a directory, not a regular file"),
        (Path::new("/dev/zero"), "is a device, not a regular file"),
        (big.as_path(), "bytes, larger than the limit of"),
    ] {
        for line in readers(s(path), s(&fmu), s(&dir)) {
            let args: Vec<&str> = line.iter().map(String::as_str).collect();
            let run = pamsim_within(&args, None, Duration::from_secs(20));
            assert!(
                matches!(run.code, Some(2..=5)),
                "{args:?}: exit {:?}: {}",
                run.code,
                run.stderr
            );
            // `validate` lists its findings on stdout.
            let said = format!("{}{}", run.stdout, run.stderr);
            assert!(said.contains(needle), "{args:?}: {said}");
        }
    }
}

/// Finding 10 (not an output): an input that is an output of the same command, by path (through
/// `..`) or by inode (a hard link), is refused before anything is written: the input is intact.
#[test]
fn bug10_an_input_that_is_an_output_of_the_same_command_is_refused_before_writing() {
    let fmu = test_fmu("integrator");
    let dir = unique("same");
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    let keep = "time,integrator.u\n0,1\n1,1\n";
    let file = dir.join("data.csv");
    let link = dir.join("link.csv");
    let climbing = format!("{}/sub/../data.csv", s(&dir));
    let d = s(&dir);
    let f = s(&file);
    let component = format!("b={f}");
    let cases: Vec<Vec<&str>> = vec![
        vec!["run", s(&fmu), "--input", f, "--out", f],
        vec!["run", s(&fmu), "--input", s(&link), "--out", f],
        vec!["run", s(&fmu), "--parameter-set", &climbing, "--out", f],
        vec!["run", s(&fmu), "--input", f, "--plot", f],
        vec!["run", f, "--out", f],
        vec!["sweep", "merge", f, "--out", &climbing],
        vec!["ssp", "create", f, "--fmu", "a=x.fmu", "--fmu", &component],
        vec!["rig", "--parameter-set", f, "--dcpx", s(&link)],
    ];
    for args in cases {
        std::fs::write(&file, keep).unwrap();
        let _ = std::fs::remove_file(&link);
        std::fs::hard_link(&file, &link).unwrap();
        let run = pamsim(&args);
        assert_eq!(run.code, Some(2), "{args:?}: {}", run.stderr);
        assert!(
            run.stderr.contains("is also the output"),
            "{args:?}: {}",
            run.stderr
        );
        assert_eq!(std::fs::read_to_string(&file).unwrap(), keep, "{args:?}");
    }
    // A sweep's input named like one of its run CSVs, in its output folder.
    let run_csv = dir.join("run-002.csv");
    std::fs::write(&run_csv, keep).unwrap();
    let run = pamsim(&[
        "sweep",
        s(&fmu),
        "--param",
        "integrator.x0=1,2",
        "--input",
        s(&run_csv),
        "--out-dir",
        d,
    ]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(
        run.stderr.contains("is also the output run CSV"),
        "{}",
        run.stderr
    );
    assert_eq!(std::fs::read_to_string(&run_csv).unwrap(), keep);
}

/// Runs pamsim with its stdout a pipe whose reader has already gone; (exit code, stderr).
fn with_closed_stdout(args: &[&str]) -> (Option<i32>, String) {
    use std::io::Read;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_pamsim"))
        .args(args)
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let mut stderr = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    (child.wait().unwrap().code(), stderr)
}

/// Finding 9: `pamsim ssp show X | head -1` panicked on the broken pipe (exit 101 with a
/// backtrace). Every printing subcommand with a closed stdout exits 0 quietly and still writes its
/// files.
#[test]
fn bug9_a_closed_stdout_is_not_a_panic() {
    let fmu = test_fmu("integrator");
    let dir = unique("closed");
    std::fs::create_dir_all(&dir).unwrap();
    let ssp = dir.join("one.ssp");
    let out = dir.join("out.csv");
    let sweep = dir.join("sweep");
    let component = format!("integrator={}", s(&fmu));
    for (args, written) in [
        (
            vec!["ssp", "create", s(&ssp), "--fmu", &component],
            Some(&ssp),
        ),
        (vec!["ssp", "show", s(&ssp)], None),
        (vec!["info", s(&fmu)], None),
        (vec!["validate", s(&ssp)], None),
        (vec!["--help"], None),
        (
            vec!["run", s(&ssp), "--out", s(&out), "--no-progress"],
            Some(&out),
        ),
        (
            vec![
                "sweep",
                s(&fmu),
                "--param",
                "integrator.x0=1,2",
                "--out-dir",
                s(&sweep),
                "--no-progress",
            ],
            None,
        ),
    ] {
        let (code, stderr) = with_closed_stdout(&args);
        assert_eq!(code, Some(0), "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        if let Some(path) = written {
            assert!(path.is_file(), "{args:?} wrote {}", path.display());
        }
    }
    assert!(sweep.join("summary.csv").is_file(), "the sweep's summary");
}

/// Finding 15: `pamsim rig` ended by Ctrl-C or SIGTERM died of the signal (no word, 143 for
/// SIGTERM). It ends its session (valves centred), says "interrupted at t = ..." and exits 130.
/// (The DCP master's socket waits retried on EINTR are pinned by dcp/tests/interrupt.rs.)
#[test]
fn bug15_the_rig_ended_by_a_signal_says_so_and_exits_130() {
    for signal in ["-INT", "-TERM"] {
        let (mut rig, _) = start_rig(&["--bind", "127.0.0.1:0"]);
        let (status, stderr) = signal_and_wait(&mut rig, signal);
        assert_eq!(status.code(), Some(130), "{signal}: {stderr}");
        assert!(
            stderr.contains("pamsim rig: interrupted at t = 0 s"),
            "{signal}: {stderr}"
        );
    }
}

/// A change of a zip's entries: `None` drops the entry.
type EntryChange = dyn Fn(&str, Vec<u8>) -> Option<Vec<u8>>;

/// Finding 16: a temporary path in a message (`.../pamsim-jxeojp/.../parameters.ssv: No such
/// file`). Whatever is missing or broken inside an `.ssp`, `run`, `validate` and `ssp show` name
/// the `.ssp` and the entry as the user knows them, never pamsim's extraction folder.
#[test]
fn bug16_no_temporary_path_in_any_message_about_an_ssp() {
    use crate::hardening::{good_ssp, names_a_temporary_folder, rewrite_zip};
    let good = good_ssp();
    let broken = |name: &str, change: &EntryChange| {
        let path = unique(name);
        rewrite_zip(&good, &path, change);
        path
    };
    let cases = [
        (
            broken("no-ssv.ssp", &|n, b| {
                (n != "resources/parameters.ssv").then_some(b)
            }),
            "resources/parameters.ssv",
        ),
        (
            broken("bad-ssv.ssp", &|n, b| {
                Some(if n == "resources/parameters.ssv" {
                    b"<x/>".to_vec()
                } else {
                    b
                })
            }),
            "resources/parameters.ssv",
        ),
        (
            broken("no-fmu.ssp", &|n, b| {
                (n != "resources/gain.fmu").then_some(b)
            }),
            "resources/gain.fmu",
        ),
        (
            broken("cut-fmu.ssp", &|n, b| {
                Some(if n == "resources/gain.fmu" {
                    b[..200].to_vec()
                } else {
                    b
                })
            }),
            "resources/gain.fmu",
        ),
        (
            broken("no-ssd.ssp", &|n, b| {
                (n != "SystemStructure.ssd").then_some(b)
            }),
            "SystemStructure.ssd",
        ),
    ];
    for (ssp, entry) in &cases {
        for command in [
            vec!["run", s(ssp), "--no-progress"],
            vec!["validate", s(ssp)],
            vec!["ssp", "show", s(ssp)],
        ] {
            let run = pamsim(&command);
            let said = format!("{}{}", run.stdout, run.stderr);
            assert!(matches!(run.code, Some(2..=5)), "{command:?}: {said}");
            assert!(!names_a_temporary_folder(&said), "{command:?}: {said}");
            assert!(said.contains(s(ssp)), "{command:?} names the .ssp: {said}");
            assert!(said.contains(entry), "{command:?} names {entry}: {said}");
        }
    }
}

/// Sends `signal` (`-INT`, `-TERM`) to `child` and waits (at most 10 s) for it to end; its exit
/// status and stderr.
fn signal_and_wait(
    child: &mut std::process::Child,
    signal: &str,
) -> (std::process::ExitStatus, String) {
    use std::io::Read;
    let sent = std::process::Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());
    let began = std::time::Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        assert!(began.elapsed() < Duration::from_secs(10), "{signal}: hangs");
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut stderr = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    (status, stderr)
}

/// Starts `pamsim rig ARGS`; the child and its control address.
fn start_rig(args: &[&str]) -> (std::process::Child, std::net::SocketAddr) {
    use std::io::BufRead;
    let mut rig = std::process::Command::new(env!("CARGO_BIN_EXE_pamsim"))
        .arg("rig")
        .args(args)
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut line = String::new();
    std::io::BufReader::new(rig.stdout.take().unwrap())
        .read_line(&mut line)
        .unwrap();
    let address = line
        .strip_prefix("listening on ")
        .unwrap_or_else(|| panic!("{line}"))
        .trim()
        .parse()
        .unwrap();
    (rig, address)
}

/// Finding 17 (the rig part): the emulator refusing a master that `--allow` excludes logged nothing,
/// and the master timed out asking whether the rig was running. The rig says which address it
/// refused under which rule; the master's error says the rig refused it.
#[test]
fn bug17_a_master_that_allow_excludes_is_told_and_the_rig_logs_it() {
    let (mut rig, address) = start_rig(&["--bind", "127.0.0.1:0", "--allow", "10.0.0.2"]);
    let mut config =
        dcp::master::MasterConfig::new(address, rig_emulator::default_uuid(), vec![], vec![]);
    config.timeout = Duration::from_secs(2);
    let mut master = dcp::master::DcpMaster::new(config).unwrap();
    let local = master.local_addr();
    let error = master.register().unwrap_err().to_string();
    assert!(
        error.contains(&format!("refused STC_register from this master ({local})"))
            && error.contains("--allow"),
        "{error}"
    );
    std::thread::sleep(Duration::from_millis(300));
    let (status, stderr) = signal_and_wait(&mut rig, "-INT");
    assert_eq!(status.code(), Some(130), "{stderr}");
    assert!(
        stderr.contains(&format!("pamsim rig: refused the master at {local}"))
            && stderr.contains("--allow 10.0.0.2 admits any port of that IP address, no other"),
        "{stderr}"
    );
    assert_eq!(
        stderr.matches("refused the master").count(),
        1,
        "once: {stderr}"
    );
}

const LAUGHS: &str = "<!DOCTYPE lolz [<!ENTITY lol \"lol\"><!ENTITY lol2 \"&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;\">]>";

/// Finding 18: an SSD `version="2.0"` and a DOCTYPE with entities (billion laughs) in an SSD, an
/// SSV or a modelDescription were accepted. Each is refused, naming the version or the declaration.
#[test]
fn bug18_foreign_versions_and_doctypes_are_refused() {
    use crate::hardening::{good_ssp, read_zip, ssd_of, with_ssd};
    use crate::support::write_zip;
    let good = good_ssp();
    let ssd = ssd_of(&good);
    let v2 = with_ssd(&good, "v2.ssp", &{
        let root = ssd.find("SystemStructureDescription").unwrap();
        let (head, rest) = ssd.split_at(root);
        format!(
            "{head}{}",
            rest.replacen("version=\"1.0\"", "version=\"2.0\"", 1)
        )
    });
    let run = pamsim(&["run", s(&v2)]);
    assert_eq!(run.code, Some(4), "{}", run.stderr);
    assert!(
        run.stderr
            .contains("version=\"2.0\": this reader reads SSP 1.0"),
        "{}",
        run.stderr
    );
    let xml_head = ssd.find("?>").map_or(0, |k| k + 2);
    let mut bomb = ssd.clone();
    bomb.insert_str(xml_head, LAUGHS);
    let bomb = with_ssd(&good, "laughs.ssp", &bomb);
    let run = pamsim(&["run", s(&bomb)]);
    assert_eq!(run.code, Some(4), "{}", run.stderr);
    assert!(
        run.stderr.contains("<!DOCTYPE> declaration"),
        "{}",
        run.stderr
    );
    // An .ssv parameter set with one.
    let set = unique("laughs.ssv");
    std::fs::write(&set, format!("<?xml version=\"1.0\"?>{LAUGHS}<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"p\"><ssv:Parameters><ssv:Parameter name=\"integrator.x0\"><ssv:Real value=\"1\"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>")).unwrap();
    let fmu = test_fmu("integrator");
    let run = pamsim(&["run", s(&fmu), "--parameter-set", s(&set)]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(
        run.stderr.contains("<!DOCTYPE> declaration"),
        "{}",
        run.stderr
    );
    // A modelDescription with one.
    let entries = read_zip(&fmu);
    let with_doctype: Vec<(&str, Vec<u8>)> = (entries.iter())
        .map(|(name, bytes)| {
            let mut bytes = bytes.clone();
            if name == "modelDescription.xml" {
                let text = String::from_utf8(bytes).unwrap();
                let at = text.find("?>").map_or(0, |k| k + 2);
                bytes = format!("{}{LAUGHS}{}", &text[..at], &text[at..]).into_bytes();
            }
            (name.as_str(), bytes)
        })
        .collect();
    let laughing = unique("laughs.fmu");
    write_zip(&laughing, &with_doctype);
    let info = pamsim(&["info", s(&laughing)]);
    assert!(matches!(info.code, Some(3..=5)), "{}", info.stderr);
    assert!(info.stderr.contains("DOCTYPE"), "{}", info.stderr);
}

/// Finding 18: an entry named twice in an FMU or SSP archive (the zip crate keeps the last) was
/// accepted; refused naming the entry.
#[test]
fn bug18_an_entry_named_twice_in_an_archive_is_refused() {
    use crate::hardening::{good_ssp, read_zip};
    use crate::support::write_zip;
    let (fmu, good) = (test_fmu("integrator"), good_ssp());
    for (archive, twice) in [
        (&fmu, "modelDescription.xml"),
        (&good, "SystemStructure.ssd"),
    ] {
        let mut entries: Vec<(&str, Vec<u8>)> = Vec::new();
        let original = read_zip(archive);
        for (name, bytes) in &original {
            entries.push((name.as_str(), bytes.clone()));
        }
        let copy = original.iter().find(|(n, _)| n == twice).unwrap();
        // The zip writer refuses a name twice: write a twin of the same length, then rename it.
        let twin = format!("{}X", &twice[..twice.len() - 1]);
        entries.push((&twin, copy.1.clone()));
        let doubled = unique("twice.zip");
        write_zip(&doubled, &entries);
        let mut bytes = std::fs::read(&doubled).unwrap();
        let (from, to) = (twin.as_bytes(), twice.as_bytes());
        let mut at = 0;
        while let Some(k) = bytes[at..].windows(from.len()).position(|w| w == from) {
            bytes[at + k..at + k + to.len()].copy_from_slice(to);
            at += k + 1;
        }
        std::fs::write(&doubled, bytes).unwrap();
        let run = pamsim(&["run", s(&doubled)]);
        assert_eq!(run.code, Some(4), "{twice}: {}", run.stderr);
        assert!(
            run.stderr
                .contains(&format!("entry `{twice}` is in the archive more than once")),
            "{}",
            run.stderr
        );
    }
}

/// Finding 18: NaN or infinite outputs were recorded with exit 0 and no word. Each variable is
/// warned about once (name, value, time) and the run's summary says so; exit 0 (1 with --strict).
#[test]
fn bug18_non_finite_outputs_are_warned_about_once() {
    let fmu = test_fmu("gain");
    let table = unique("huge.csv");
    std::fs::write(&table, "time,gain.u\n0,1e200\n1,1e200\n").unwrap();
    let out = unique("inf.csv");
    let mut args = vec![
        "run",
        s(&fmu),
        "--input",
        s(&table),
        "--param",
        "gain.k=1e200",
        "--stop-time",
        "0.5",
        "--step",
        "0.1",
        "--out",
        s(&out),
        "--no-progress",
    ];
    let run = pamsim(&args);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert_eq!(
        run.stderr.matches("gain.y is inf at t = 0.1").count(),
        1,
        "{}",
        run.stderr
    );
    assert!(
        run.stderr
            .contains("warning: 1 output(s) were NaN or infinite, recorded as they were: gain.y (inf at t = 0.1)"),
        "{}",
        run.stderr
    );
    assert!(std::fs::read_to_string(&out).unwrap().contains(",inf,"));
    args.push("--strict");
    let run = pamsim(&args);
    assert_eq!(run.code, Some(1), "{}", run.stderr);
}
