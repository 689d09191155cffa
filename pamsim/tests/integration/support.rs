//! Builds the C test FMUs (with the system `cc`) and zips them into `.fmu` files, once per binary.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, OnceLock};

static BUILD_LOCK: Mutex<()> = Mutex::new(());

pub fn out_dir() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("pamsim-test-fmus");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A fresh path in [`out_dir`] for a test file: `PREFIX-PID-SERIAL-NAME`, unique across the tests
/// of this binary.
pub fn unique_path(prefix: &str, name: &str) -> PathBuf {
    static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let serial = COUNTER.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    out_dir().join(format!("{prefix}-{}-{serial}-{name}", std::process::id()))
}

fn source_dir() -> PathBuf {
    // From pamsim's tests and from cosim's benches (both top-level folders of the workspace).
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../pamsim/tests/c")
}

/// The Model Exchange test models, built from `tests/c/me_fmu.c`.
const MODEL_EXCHANGE: &[&str] = &["bouncingball", "vanderpol", "timer"];

/// The FMI 3.0 test models and their sources (`ring3.c`: FMI 3.0 twins of gain and integrator).
const FMI3: &[(&str, &str)] = &[
    ("types3", "types3.c"),
    ("bouncingball3", "bouncingball3.c"),
    ("gain3", "ring3.c"),
    ("integrator3", "ring3.c"),
];

fn fmi3_source(model: &str) -> Option<&'static str> {
    FMI3.iter()
        .find(|(m, _)| *m == model)
        .map(|(_, source)| *source)
}

/// Compiles `tests/c/test_fmu.c` (or `me_fmu.c` for the Model Exchange models, the source of
/// [`FMI3`] for the FMI 3.0 ones) for `model` (lower case, e.g. "gain") into an `.so`.
pub fn build_library(model: &str, out: &Path) {
    let source = if MODEL_EXCHANGE.contains(&model) {
        "me_fmu.c"
    } else {
        fmi3_source(model).unwrap_or("test_fmu.c")
    };
    let status = std::process::Command::new("cc")
        .args(["-shared", "-fPIC", "-O2", "-Wall"])
        .arg(format!("-DMODEL_{}", model.to_uppercase()))
        .arg("-I")
        .arg(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../fmi-import/c")) // the FMI 2.0 declarations, shared with the logger shim
        .arg(source_dir().join(source))
        .arg("-o")
        .arg(out)
        .status()
        .expect("cc runs");
    assert!(status.success(), "compiling test FMU {model}");
}

/// Writes a zip with the given (name, bytes) entries.
pub fn write_zip(path: &Path, entries: &[(&str, Vec<u8>)]) {
    let file = std::fs::File::create(path).unwrap();
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in entries {
        zip.start_file(*name, options).unwrap();
        zip.write_all(bytes).unwrap();
    }
    zip.finish().unwrap();
}

/// The `.fmu` of a test model, built on first use.
pub fn test_fmu(model: &str) -> PathBuf {
    static BUILT: OnceLock<Mutex<std::collections::HashSet<String>>> = OnceLock::new();
    let fmu = out_dir().join(format!("{model}.fmu"));
    let _guard = BUILD_LOCK.lock().unwrap_or_else(|e| e.into_inner());
    let built = BUILT.get_or_init(Default::default);
    if built.lock().unwrap().contains(model) {
        return fmu;
    }
    let library = out_dir().join(format!("{model}.so"));
    build_library(model, &library);
    let xml = std::fs::read(source_dir().join(format!("{model}.xml"))).unwrap();
    let platform = if fmi3_source(model).is_some() {
        "x86_64-linux"
    } else {
        "linux64"
    };
    let mut entries = vec![
        ("modelDescription.xml", xml),
        (
            Box::leak(format!("binaries/{platform}/{model}.so").into_boxed_str()) as &str,
            std::fs::read(&library).unwrap(),
        ),
    ];
    if model == "resource" {
        entries.push(("resources/data.txt", b"42.5\n".to_vec()));
    }
    let temporary = out_dir().join(format!("{model}.fmu.partial"));
    write_zip(&temporary, &entries);
    std::fs::rename(&temporary, &fmu).unwrap();
    built.lock().unwrap().insert(model.to_string());
    fmu
}

/// A test logger that keeps every record, installed once for the binary.
pub struct CaptureLogger {
    pub records: Mutex<Vec<String>>,
}

impl log::Log for CaptureLogger {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        self.records.lock().unwrap().push(format!(
            "{} {} {}",
            record.level(),
            record.target(),
            record.args()
        ));
    }
    fn flush(&self) {}
}

pub fn capture_logger() -> &'static CaptureLogger {
    static LOGGER: OnceLock<&'static CaptureLogger> = OnceLock::new();
    LOGGER.get_or_init(|| {
        let logger: &'static CaptureLogger = Box::leak(Box::new(CaptureLogger {
            records: Mutex::new(Vec::new()),
        }));
        log::set_logger(logger).expect("only this test binary sets a logger");
        log::set_max_level(log::LevelFilter::Trace);
        logger
    })
}
