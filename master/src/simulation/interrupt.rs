//! Ctrl-C, SIGTERM and SIGHUP: the run stops at the next step boundary, its results are flushed and
//! pamsim's temporary folder is removed, on every exit path.
//!
//! The command line calls [`install`]: from then on every archive is extracted below one private
//! folder of the process ([`temp_root`]), and the first signal asks the loop to stop
//! ([`requested`], checked once per communication step). If the process has not exited
//! [`GRACE`] after the signal (an FMU call that does not return), the handler removes the folder
//! itself and exits with 130.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// How long the loop has to stop by itself after a signal.
pub const GRACE: Duration = Duration::from_secs(3);

/// The exit code of an interrupted run (128 + SIGINT, as shells report Ctrl-C).
pub const EXIT_CODE: i32 = 130;

static REQUESTED: AtomicBool = AtomicBool::new(false);
static ROOT: OnceLock<PathBuf> = OnceLock::new();

/// Whether a signal asked the run to stop.
pub fn requested() -> bool {
    REQUESTED.load(Ordering::Relaxed)
}

/// Asks every running simulation of the process to stop at its next step (what a signal does).
pub fn request() {
    REQUESTED.store(true, Ordering::Relaxed);
}

/// Where archives are extracted: the process's private folder once [`install`] ran, else the
/// system's temporary folder.
pub fn temp_root() -> PathBuf {
    ROOT.get().cloned().unwrap_or_else(std::env::temp_dir)
}

/// The process's private temporary folder and the signal handler; the folder is removed when the
/// guard drops (normal exit) or by the handler (signal).
#[derive(Debug)]
pub struct Guard {
    _dir: Option<tempfile::TempDir>,
}

/// Creates the private folder (`$TMPDIR/pamsim-XXXXXX`) and installs the handler. Only the first
/// call in a process does anything; later calls return an empty guard.
pub fn install() -> std::io::Result<Guard> {
    if ROOT.get().is_some() {
        return Ok(Guard { _dir: None });
    }
    let dir = tempfile::Builder::new().prefix("pamsim-").tempdir()?;
    if ROOT.set(dir.path().to_path_buf()).is_err() {
        return Ok(Guard { _dir: None });
    }
    let root = dir.path().to_path_buf();
    // An error here (a handler already set by the host program) leaves the default behaviour.
    let _ = ctrlc::set_handler(move || {
        if requested() {
            // A second signal: do not wait.
            remove_and_exit(&root);
        }
        request();
        std::thread::sleep(GRACE);
        remove_and_exit(&root);
    });
    Ok(Guard { _dir: Some(dir) })
}

/// Removes the process's private folder (if [`install`] made one) with everything below it: for an
/// exit that skips the destructors (the importer's call watchdog, a signal).
pub fn remove_temp_root() {
    if let Some(root) = ROOT.get() {
        let _ = std::fs::remove_dir_all(root);
    }
}

fn remove_and_exit(root: &Path) -> ! {
    let _ = std::fs::remove_dir_all(root);
    eprintln!("pamsim: interrupted; temporary files removed");
    std::process::exit(EXIT_CODE)
}
