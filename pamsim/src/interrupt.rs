//! Ctrl-C, SIGTERM and SIGHUP: the run stops at the next step boundary, its results are flushed and
//! pamsim's temporary folder is removed, on every exit path.
//!
//! [`install`] makes one private folder of the process and hands it to the importer
//! ([`fmi_import::set_temp_root`]): from then on every archive is extracted below it. The first
//! signal raises the engine's stop flag ([`cosim::interrupt::request`], checked once per
//! communication step). If the process has not exited [`GRACE`] after the signal (an FMU call that
//! does not return), the handler removes the folder itself and exits with 130.

use std::path::Path;
use std::time::Duration;

/// How long the loop has to stop by itself after a signal.
pub const GRACE: Duration = Duration::from_secs(3);

/// The exit code of an interrupted run (128 + SIGINT, as shells report Ctrl-C).
pub const EXIT_CODE: i32 = 130;

/// The process's private temporary folder and the signal handler; the folder is removed when the
/// guard drops (normal exit) or by the handler (signal).
#[derive(Debug)]
pub struct Guard {
    _dir: Option<tempfile::TempDir>,
}

/// Creates the private folder (`$TMPDIR/pamsim-XXXXXX`) and installs the handler. Only the first
/// call in a process does anything; later calls return an empty guard.
pub fn install() -> std::io::Result<Guard> {
    let dir = tempfile::Builder::new().prefix("pamsim-").tempdir()?;
    if !fmi_import::set_temp_root(dir.path().to_path_buf()) {
        return Ok(Guard { _dir: None });
    }
    let root = dir.path().to_path_buf();
    // An error here (a handler already set by the host program) leaves the default behaviour.
    let _ = ctrlc::set_handler(move || {
        if cosim::interrupt::requested() {
            // A second signal: do not wait.
            remove_and_exit(&root);
        }
        cosim::interrupt::request();
        std::thread::sleep(GRACE);
        remove_and_exit(&root);
    });
    Ok(Guard { _dir: Some(dir) })
}

fn remove_and_exit(root: &Path) -> ! {
    let _ = std::fs::remove_dir_all(root);
    eprintln!("pamsim: interrupted; temporary files removed");
    std::process::exit(EXIT_CODE)
}
