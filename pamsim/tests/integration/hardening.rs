//! Regression tests of issue 9 against `pamsim` as a process and the importer: nothing a user or a
//! hostile file does crashes, hangs or silently corrupts. Every crafted archive is built here.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use ssp::SspWriter;

use crate::support::{out_dir, test_fmu, unique_path, write_zip};

/// What a `pamsim` run left: exit code (None: killed by a signal), stdout, stderr.
pub(crate) struct Outcome {
    pub code: Option<i32>,
    pub stdout: String,
    pub stderr: String,
}

/// Runs pamsim with TMPDIR set to `tmp` (when given), killing it after `limit` (a hang fails the
/// test instead of hanging it).
pub(crate) fn pamsim_within(args: &[&str], tmp: Option<&Path>, limit: Duration) -> Outcome {
    let mut command = Command::new(env!("CARGO_BIN_EXE_pamsim"));
    command
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    if let Some(tmp) = tmp {
        command.env("TMPDIR", tmp);
    }
    let mut child = command.spawn().unwrap();
    let began = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if began.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("pamsim {args:?} did not finish within {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut stdout = String::new();
    let mut stderr = String::new();
    child
        .stdout
        .take()
        .unwrap()
        .read_to_string(&mut stdout)
        .unwrap();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    Outcome {
        code: status.code(),
        stdout,
        stderr,
    }
}

/// `pamsim ARGS` with a minute to finish.
pub(crate) fn pamsim(args: &[&str]) -> Outcome {
    pamsim_within(args, None, Duration::from_secs(60))
}

fn unique(name: &str) -> PathBuf {
    unique_path("hardening", name)
}

/// The entries of a zip as (name, bytes).
pub(crate) fn read_zip(path: &Path) -> Vec<(String, Vec<u8>)> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    (0..zip.len())
        .map(|i| {
            let mut entry = zip.by_index(i).unwrap();
            let mut bytes = Vec::new();
            entry.read_to_end(&mut bytes).unwrap();
            (entry.name().to_string(), bytes)
        })
        .collect()
}

/// A copy of the archive at `from` with `change` applied to its entries.
pub(crate) fn rewrite_zip(
    from: &Path,
    to: &Path,
    change: impl Fn(&str, Vec<u8>) -> Option<Vec<u8>>,
) {
    let entries: Vec<(String, Vec<u8>)> = read_zip(from)
        .into_iter()
        .filter_map(|(name, bytes)| change(&name, bytes).map(|b| (name, b)))
        .collect();
    let borrowed: Vec<(&str, Vec<u8>)> = entries
        .iter()
        .map(|(n, b)| (n.as_str(), b.clone()))
        .collect();
    write_zip(to, &borrowed);
}

/// Whether a message names one of pamsim's extraction folders (`$TMPDIR/pamsim-XXXX`).
pub(crate) fn names_a_temporary_folder(text: &str) -> bool {
    let without_test_files = text.replace(&out_dir().display().to_string(), "");
    without_test_files.contains(&std::env::temp_dir().join("pamsim-").display().to_string())
}

fn assert_exits_cleanly(outcome: &Outcome, code: i32, needle: &str) {
    assert_eq!(
        outcome.code,
        Some(code),
        "exit code (None is a signal); stderr: {}",
        outcome.stderr
    );
    assert!(
        outcome.stderr.contains(needle),
        "stderr lacks {needle:?}: {}",
        outcome.stderr
    );
}

/// Issue 9 item 2: a truncated shared library inside an FMU was a SIGBUS (exit 135) in validate and
/// run; now an error naming the FMU and the entry.
#[test]
fn a_truncated_library_is_an_error_not_a_sigbus() {
    let good = test_fmu("gain");
    let library = read_zip(&good)
        .into_iter()
        .find(|(name, _)| name.ends_with(".so"))
        .unwrap()
        .1;
    let mut cuts = vec![2048, library.len() / 2, library.len() - 1];
    if library.len() > 65_536 {
        cuts.push(65_536);
    }
    for cut in cuts {
        let fmu = unique(&format!("truncated-{cut}.fmu"));
        rewrite_zip(&good, &fmu, |name, bytes| {
            Some(if name.ends_with(".so") {
                bytes[..cut].to_vec()
            } else {
                bytes
            })
        });
        let fmu = fmu.to_str().unwrap();
        let run = pamsim(&["run", fmu, "--stop-time", "0.1"]);
        assert_exits_cleanly(&run, 5, "binaries/linux64/gain.so");
        assert!(run.stderr.contains("ELF"), "{}", run.stderr);
        assert!(run.stderr.contains(fmu), "names the FMU: {}", run.stderr);
        assert!(!names_a_temporary_folder(&run.stderr), "{}", run.stderr);
        let validate = pamsim(&["validate", fmu]);
        assert_eq!(validate.code, Some(3), "{}", validate.stderr);
        assert!(validate.stdout.contains("gain.so"), "{}", validate.stdout);
    }
    assert!(fmi_import::check_elf(&library).is_ok());
}

/// Issue 9 item 3: 40 000 attributes on one element took 13 s in `pamsim info`; now refused at
/// once with the limit.
#[test]
fn info_refuses_an_element_with_too_many_attributes() {
    let good = test_fmu("gain");
    let fmu = unique("attributes.fmu");
    let many: String = (0..40_000).map(|i| format!(" a{i}=\"x\"")).collect();
    rewrite_zip(&good, &fmu, |name, bytes| {
        Some(if name == "modelDescription.xml" {
            String::from_utf8(bytes)
                .unwrap()
                .replacen(
                    "<fmiModelDescription",
                    &format!("<fmiModelDescription{many}"),
                    1,
                )
                .into_bytes()
        } else {
            bytes
        })
    });
    let info = pamsim_within(
        &["info", fmu.to_str().unwrap()],
        None,
        Duration::from_secs(10),
    );
    assert_exits_cleanly(&info, 5, "more than the limit of 256");
}

/// Issue 9 items 4 and 12: `pamsim info` on a FIFO hung; on a folder it said "not a zip archive:
/// i/o error".
#[test]
fn info_on_a_fifo_or_a_folder_says_what_it_is() {
    let fifo = unique("pipe.fmu");
    let status = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(status.success());
    let info = pamsim_within(
        &["info", fifo.to_str().unwrap()],
        None,
        Duration::from_secs(10),
    );
    assert_exits_cleanly(&info, 4, "is a FIFO (named pipe), not a regular file");
    let gain = test_fmu("gain");
    let input = pamsim_within(
        &[
            "run",
            gain.to_str().unwrap(),
            "--input",
            fifo.to_str().unwrap(),
        ],
        None,
        Duration::from_secs(10),
    );
    assert_exits_cleanly(&input, 4, "FIFO");
    let run = pamsim_within(
        &["run", fifo.to_str().unwrap()],
        None,
        Duration::from_secs(10),
    );
    assert_exits_cleanly(&run, 4, "FIFO");
    let ssp = unique("pipe.ssp");
    Command::new("mkfifo").arg(&ssp).status().unwrap();
    let run = pamsim_within(
        &["run", ssp.to_str().unwrap()],
        None,
        Duration::from_secs(10),
    );
    assert_exits_cleanly(&run, 4, "FIFO");
    let folder = unique("folder");
    std::fs::create_dir_all(&folder).unwrap();
    let info = pamsim(&["info", folder.to_str().unwrap()]);
    assert_exits_cleanly(&info, 4, "is a directory");
}

/// Issue 9 item 4: a hung FMU call hung pamsim; now the watchdog names the call and the instance,
/// removes the temporary folder and exits 1.
#[test]
fn a_hung_fmu_call_is_reported_and_the_temporary_folder_removed() {
    let tmp = unique("tmp-watchdog");
    std::fs::create_dir_all(&tmp).unwrap();
    let fmu = test_fmu("sleep");
    let run = pamsim_within(
        &[
            "run",
            fmu.to_str().unwrap(),
            "--call-timeout",
            "0.5",
            "--no-progress",
        ],
        Some(&tmp),
        Duration::from_secs(20),
    );
    assert_exits_cleanly(&run, 1, "fmi2DoStep did not return within 0.5 s");
    assert!(run.stderr.contains("instance `sleep`"), "{}", run.stderr);
    assert!(run.stderr.contains("sleep.fmu"), "{}", run.stderr);
    let left: Vec<_> = std::fs::read_dir(&tmp).unwrap().collect();
    assert!(left.is_empty(), "left in TMPDIR: {left:?}");
    let bad = pamsim(&["run", fmu.to_str().unwrap(), "--call-timeout=-1"]);
    assert_exits_cleanly(&bad, 2, "--call-timeout -1");
}

/// Issue 12 item 4: `pamsim -vvv` traces every FMI call with its arguments and status.
#[test]
fn very_verbose_traces_every_fmi_call() {
    let fmu = test_fmu("gain");
    let run = pamsim(&[
        "-vvv",
        "run",
        fmu.to_str().unwrap(),
        "--stop-time",
        "0.2",
        "--step",
        "0.1",
    ]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    for needle in [
        "[gain] fmi2Instantiate(instanceName=\"gain\"",
        "[gain] fmi2SetupExperiment(tolerance=None, startTime=0.0, stopTime=None) -> fmi2OK",
        "[gain] fmi2DoStep(currentCommunicationPoint=0.1, communicationStepSize=0.1, noSetFMUStatePriorToCurrentPoint=true) -> fmi2OK",
        "[gain] fmi2GetReal(vr=[3], value=[",
        "[gain] fmi2FreeInstance() -> void",
    ] {
        assert!(
            run.stderr.contains(needle),
            "no {needle:?} in {}",
            run.stderr
        );
    }
    let quiet = pamsim(&["-vv", "run", fmu.to_str().unwrap(), "--stop-time", "0.2"]);
    assert!(!quiet.stderr.contains("fmi2DoStep("), "{}", quiet.stderr);
}

/// Issue 9 item 10: warnings go to stderr without -v, a repeated message once, and a count at the
/// end of the run.
#[test]
fn fmu_warnings_are_shown_and_counted() {
    let fmu = test_fmu("warn");
    let run = pamsim(&[
        "run",
        fmu.to_str().unwrap(),
        "--stop-time",
        "1",
        "--step",
        "0.1",
    ]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(
        run.stderr.contains("the sensor is noisy at t=0"),
        "{}",
        run.stderr
    );
    assert!(
        run.stderr.contains("fmi2DoStep returned fmi2Warning"),
        "{}",
        run.stderr
    );
    assert!(
        run.stderr.contains("the FMUs reported 10 warning(s)"),
        "{}",
        run.stderr
    );
}

/// A modelDescription with an error: `validate` found it, `info` and `run` accepted it (issue 9
/// item 7). Since issue 16 an error is what makes a correct run impossible (here an Outputs index
/// out of range); two Real variables sharing a value reference are aliases, legal by FMI 2.0
/// section 2.2.7 (a warning at most, the FMU runs).
#[test]
fn info_and_run_apply_the_model_description_validation() {
    let good = test_fmu("gain");
    let broken = |file: &str, from: &'static str, to: &'static str| {
        let fmu = unique(file);
        rewrite_zip(&good, &fmu, |name, bytes| {
            Some(if name == "modelDescription.xml" {
                String::from_utf8(bytes)
                    .unwrap()
                    .replace(from, to)
                    .into_bytes()
            } else {
                bytes
            })
        });
        fmu
    };
    let fmu = broken(
        "bad-index.fmu",
        "<Unknown index=\"3\" dependencies=\"2\"/>",
        "<Unknown index=\"9\" dependencies=\"2\"/>",
    );
    for command in ["info", "run"] {
        let outcome = pamsim(&[command, fmu.to_str().unwrap()]);
        assert_exits_cleanly(&outcome, 3, "modelDescription.xml");
        assert!(
            outcome
                .stderr
                .contains("error: ModelStructure/Outputs: index 9 is outside 1..=3"),
            "{}",
            outcome.stderr
        );
    }
    let alias = broken(
        "alias.fmu",
        "name=\"y\" valueReference=\"3\"",
        "name=\"y\" valueReference=\"2\"",
    );
    let outcome = pamsim(&["run", alias.to_str().unwrap()]);
    assert_eq!(outcome.code, Some(0), "{}", outcome.stderr);
}

/// A good two-component SSP (gain -> integrator -> gain) to break.
pub(crate) fn good_ssp() -> PathBuf {
    let path = unique("good.ssp");
    let mut writer = SspWriter::new("loop");
    writer
        .add_fmu("integrator", &test_fmu("integrator"))
        .unwrap();
    writer.add_fmu("gain", &test_fmu("gain")).unwrap();
    writer.connect("integrator", "y", "gain", "u").unwrap();
    writer.connect("gain", "y", "integrator", "u").unwrap();
    writer.set_parameter("gain.k", "-1").unwrap();
    writer.experiment.stop_time = Some(0.5);
    writer.experiment.step_size = Some(0.1);
    writer.write(&path).unwrap();
    path
}

pub(crate) fn ssd_of(ssp: &Path) -> String {
    String::from_utf8(
        read_zip(ssp)
            .into_iter()
            .find(|(n, _)| n == "SystemStructure.ssd")
            .unwrap()
            .1,
    )
    .unwrap()
}

pub(crate) fn with_ssd(ssp: &Path, name: &str, ssd: &str) -> PathBuf {
    let out = unique(name);
    rewrite_zip(ssp, &out, |entry, bytes| {
        Some(if entry == "SystemStructure.ssd" {
            ssd.as_bytes().to_vec()
        } else {
            bytes
        })
    });
    out
}

/// Issue 9 item 7: broken SSP systems ran with exit 0 and nothing on stderr. Each is refused with
/// exit 3 and one message per problem, by `run` and by `validate`.
#[test]
fn broken_ssp_systems_are_refused_with_one_message_per_problem() {
    let good = good_ssp();
    let ssd = ssd_of(&good);
    let ok = pamsim(&["run", good.to_str().unwrap()]);
    assert_eq!(ok.code, Some(0), "{}", ok.stderr);
    let validate = pamsim(&["validate", good.to_str().unwrap()]);
    assert_eq!(
        validate.code,
        Some(0),
        "{}{}",
        validate.stdout,
        validate.stderr
    );
    let connection = |start: &str, sc: &str, end: &str, ec: &str| {
        format!(
            "<ssd:Connection startElement=\"{start}\" startConnector=\"{sc}\" endElement=\"{end}\" endConnector=\"{ec}\"/>"
        )
    };
    let add_connection =
        |text: &str| ssd.replace("</ssd:Connections>", &format!("{text}</ssd:Connections>"));
    assert!(ssd.contains("</ssd:Connections>"), "{ssd}");
    let gain_source = "resources/gain.fmu";
    assert!(ssd.contains(gain_source), "{ssd}");
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "dangling",
            add_connection(&connection("gain", "nothing", "integrator", "u")),
            "declares no connector `nothing`",
        ),
        (
            "duplicate",
            ssd.replace("name=\"integrator\"", "name=\"gain\"")
                .replace("Element=\"integrator\"", "Element=\"gain\""),
            "component name `gain` is used more than once",
        ),
        (
            "fan-in",
            add_connection(&connection("integrator", "y", "integrator", "u")),
            "integrator.u is the end of 2 connections",
        ),
        (
            "input-input",
            add_connection(&connection("gain", "u", "integrator", "u")),
            "`gain.u` is a connector of kind input, which cannot be the start",
        ),
        (
            "output-output",
            ssd.replace(
                &connection("gain", "y", "integrator", "u"),
                &connection("gain", "y", "integrator", "y"),
            ),
            "`integrator.y` is a connector of kind output, which cannot be the end",
        ),
        (
            "stop-soon",
            ssd.replacen("stopTime=\"0.5\"", "stopTime=\"soon\"", 1),
            "stopTime=\"soon\" is not a finite number",
        ),
        (
            "absolute-source",
            ssd.replace(gain_source, &test_fmu("gain").display().to_string()),
            "is an absolute path; sources must be inside the .ssp",
        ),
        (
            "file-uri-source",
            ssd.replace(
                gain_source,
                &format!("file://{}", test_fmu("gain").display()),
            ),
            "is a URI",
        ),
        (
            "climbing-source",
            ssd.replace(gain_source, "../gain.fmu"),
            "leaves the archive",
        ),
    ];
    for (name, text, needle) in cases {
        assert_ne!(text, ssd, "case {name} changed nothing");
        let broken = with_ssd(&good, &format!("{name}.ssp"), &text);
        let run = pamsim(&["run", broken.to_str().unwrap()]);
        assert_exits_cleanly(&run, 3, needle);
        let validate = pamsim(&["validate", broken.to_str().unwrap()]);
        assert_eq!(validate.code, Some(3), "{name}: {}", validate.stderr);
        assert!(
            validate.stdout.contains(needle),
            "{name}: {}",
            validate.stdout
        );
    }
}

/// A connector declared Boolean for a Real variable, and an Integer parameter given 2.5: refused
/// with the types (issue 9 item 7).
#[test]
fn mistyped_connectors_and_values_are_refused() {
    let good = good_ssp();
    let ssd = ssd_of(&good);
    let start = ssd.find("name=\"u\"").expect("a connector u");
    let real_at = start + ssd[start..].find("<ssc:Real").expect("its type");
    let mut mistyped = ssd.clone();
    mistyped.replace_range(real_at..real_at + "<ssc:Real".len(), "<ssc:Boolean");
    let broken = with_ssd(&good, "mistyped.ssp", &mistyped);
    let run = pamsim(&["run", broken.to_str().unwrap()]);
    assert_exits_cleanly(
        &run,
        3,
        "is declared Boolean but the FMU's variable is Real",
    );

    let feedthrough = unique("feedthrough.ssp");
    let mut writer = SspWriter::new("f");
    writer.add_fmu("f", &test_fmu("feedthrough")).unwrap();
    writer.write(&feedthrough).unwrap();
    let run = pamsim(&[
        "run",
        feedthrough.to_str().unwrap(),
        "--param",
        "f.integer_in=2",
        "--stop-time",
        "0.1",
    ]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let ssv = "<?xml version=\"1.0\" encoding=\"UTF-8\"?><ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"p\"><ssv:Parameters><ssv:Parameter name=\"f.integer_in\"><ssv:Real value=\"2.5\"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>";
    let with_value = unique("integer-2.5.ssp");
    let ssd = ssd_of(&feedthrough);
    let ssd = if ssd.contains("ParameterBinding") {
        ssd
    } else {
        ssd.replace(
            "</ssd:Elements>",
            "</ssd:Elements><ssd:ParameterBindings><ssd:ParameterBinding source=\"resources/parameters.ssv\"/></ssd:ParameterBindings>",
        )
    };
    let mut entries: Vec<(String, Vec<u8>)> = read_zip(&feedthrough)
        .into_iter()
        .filter(|(n, _)| n != "resources/parameters.ssv" && n != "SystemStructure.ssd")
        .collect();
    entries.push(("SystemStructure.ssd".into(), ssd.into_bytes()));
    entries.push(("resources/parameters.ssv".into(), ssv.as_bytes().to_vec()));
    let borrowed: Vec<(&str, Vec<u8>)> = entries
        .iter()
        .map(|(n, b)| (n.as_str(), b.clone()))
        .collect();
    write_zip(&with_value, &borrowed);
    let run = pamsim(&["run", with_value.to_str().unwrap()]);
    assert_exits_cleanly(&run, 3, "parameter `f.integer_in` = `2.5`");
    assert!(run.stderr.contains("not an integer"), "{}", run.stderr);
}

/// Issue 9 item 12: an error in a component of an .ssp names the .ssp and the entry, not the
/// temporary folder it was extracted to.
#[test]
fn errors_in_an_ssp_component_name_the_ssp_and_entry() {
    let good = good_ssp();
    let broken = unique("no-library.ssp");
    rewrite_zip(&good, &broken, |name, bytes| {
        if name == "resources/gain.fmu" {
            let inner = unique("gain-inner.fmu");
            std::fs::write(&inner, &bytes).unwrap();
            let stripped = unique("gain-stripped.fmu");
            rewrite_zip(&inner, &stripped, |n, b| (!n.ends_with(".so")).then_some(b));
            Some(std::fs::read(stripped).unwrap())
        } else {
            Some(bytes)
        }
    });
    let run = pamsim(&["run", broken.to_str().unwrap()]);
    assert_exits_cleanly(&run, 5, &format!("{}:resources/gain.fmu", broken.display()));
    assert!(!names_a_temporary_folder(&run.stderr), "{}", run.stderr);
}

/// Issue 9 item 11: the importer's safe `set_fmu_state` accepted a state of another instance
/// (undefined behaviour in C); now refused, and states never freed go with their instance.
#[test]
fn a_state_of_another_instance_is_refused_by_the_importer() {
    let fmu = fmi_import::Fmu::open(test_fmu("gain")).unwrap();
    let mut a = fmu.instantiate("a", false).unwrap();
    let mut b = fmu.instantiate("b", false).unwrap();
    for instance in [&mut a, &mut b] {
        instance.setup_experiment(None, 0.0, None).unwrap();
        instance.enter_initialization_mode().unwrap();
        instance.exit_initialization_mode().unwrap();
    }
    let state = a.get_fmu_state().unwrap();
    let error = b.set_fmu_state(&state).unwrap_err();
    assert!(
        error.to_string().contains("not saved by this instance"),
        "{error}"
    );
    a.set_fmu_state(&state).unwrap();
    let error = b.free_fmu_state(state).unwrap_err();
    assert!(
        error.to_string().contains("not saved by this instance"),
        "{error}"
    );
    let _kept = a.get_fmu_state().unwrap();
    drop(a);
    drop(b);
}
