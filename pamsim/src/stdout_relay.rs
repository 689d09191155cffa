//! A closed stdout never panics pamsim (issue 20 finding 9: `pamsim ssp show X | head -1` panicked
//! on the broken pipe): when stdout is a pipe or a socket, pamsim's fd 1 becomes a pipe of its own
//! that a thread copies to the real stdout. Once the reader has gone (EPIPE), the thread drops the
//! rest, so no `print!` anywhere in the process (any subcommand, any thread) sees the error: the
//! command does all its work (its files are written) and exits with its own code, 0 when it
//! succeeded (as ripgrep does), never 101 or 141. A terminal or a file keeps fd 1 as it is.

use std::fs::File;
use std::io::{Read, Write};
use std::os::unix::fs::FileTypeExt;

/// The relay thread; [`Relay::finish`] delivers what is left before the process exits.
#[derive(Debug)]
pub struct Relay {
    thread: std::thread::JoinHandle<()>,
}

/// Puts the relay between pamsim and a pipe or socket on stdout; `None` (nothing changed) for a
/// terminal, a file, or when a call fails.
pub fn install() -> Option<Relay> {
    let original = File::from(nix::unistd::dup(std::io::stdout()).ok()?);
    let kind = original.metadata().ok()?.file_type();
    if !(kind.is_fifo() || kind.is_socket()) {
        return None;
    }
    let (read, write) = nix::unistd::pipe().ok()?;
    nix::unistd::dup2_stdout(&write).ok()?;
    drop(write);
    let thread = std::thread::Builder::new()
        .name("stdout".into())
        .spawn(move || copy(File::from(read), original))
        .ok()?;
    Some(Relay { thread })
}

/// Copies until pamsim's end closes; after the first failed write only drains.
fn copy(mut from: File, mut to: File) {
    let mut buffer = [0u8; 8192];
    let mut open = true;
    loop {
        match from.read(&mut buffer) {
            Ok(0) => break,
            Ok(n) => {
                open = open && to.write_all(&buffer[..n]).is_ok();
            }
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(_) => break,
        }
    }
}

impl Relay {
    /// Flushes stdout, closes pamsim's end of the relay (fd 1 then points to /dev/null) and waits
    /// until everything is delivered (or dropped, the reader gone).
    pub fn finish(self) {
        let _ = std::io::stdout().flush();
        if let Ok(null) = File::options().write(true).open("/dev/null") {
            let _ = nix::unistd::dup2_stdout(&null);
        }
        let _ = self.thread.join();
    }
}
