//! The one rule for every file a user names to be read (issue 9 item 4, issue 20 finding 10): an
//! archive (`.fmu`, `.ssp`), a system or parameter file, an input or measured CSV, a calibration
//! config or log, a shard summary. Every such read opens the file here, with [`open`] (streamed)
//! or [`read`] / [`read_text`] (whole), and is refused, never waited on, when the path
//!
//! - is not a regular file: a FIFO (opened with `O_NONBLOCK`, so it cannot block), a device such
//!   as `/dev/zero`, a socket or a folder; the message says which;
//! - is larger than the caller's limit ([`USER_FILE_LIMIT`] for text, [`ARCHIVE_FILE_LIMIT`] for
//!   archives); the message names the size and the limit;
//! - is an output of the same command: the command declares its outputs before it reads anything
//!   ([`declare_outputs`]); a path equal to one (after `.`, `..` and links are resolved) or the
//!   same file (device and inode: a hard link) is refused, so nothing the command writes can
//!   overwrite what it reads. [`check_not_output`] refuses such a path before it is opened.

use std::collections::HashMap;
use std::fs;
use std::io::Read;
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use crate::Error;

/// The size limit of a user's text file (parameter set, config, log, summary, CSV): 256 MiB.
pub const USER_FILE_LIMIT: u64 = 256 << 20;

/// The size limit of an archive file (`.fmu`, `.ssp`): 4 GiB (what it expands to is limited by
/// [`crate::ExtractLimits`]).
pub const ARCHIVE_FILE_LIMIT: u64 = 4 << 30;

/// The outputs declared by the running command: (what, path as given), found by resolved path
/// and by device and inode (for the files that existed at declaration). Looked up in constant
/// time: a sweep declares one CSV per run and opens FMUs for every run.
#[derive(Debug, Default)]
struct Outputs {
    declared: Vec<(String, PathBuf)>,
    by_path: HashMap<PathBuf, usize>,
    by_id: HashMap<(u64, u64), usize>,
}

static OUTPUTS: Mutex<Option<Outputs>> = Mutex::new(None);

/// Declares files the running command will write (`(what, path)`, e.g. `("--out", "x.csv")`):
/// from now on reading any of them is refused. Call before reading any input.
pub fn declare_outputs<'a>(outputs: impl IntoIterator<Item = (&'a str, &'a Path)>) {
    let mut guard = lock();
    let table = guard.get_or_insert_with(Outputs::default);
    for (what, path) in outputs {
        let k = table.declared.len();
        table.declared.push((what.to_string(), path.to_path_buf()));
        table.by_path.insert(resolved(path), k);
        if let Ok(m) = fs::metadata(path) {
            table.by_id.insert((m.dev(), m.ino()), k);
        }
    }
}

/// Forgets every declared output (a library caller that runs several commands in one process).
pub fn clear_outputs() {
    *lock() = None;
}

fn lock() -> std::sync::MutexGuard<'static, Option<Outputs>> {
    OUTPUTS.lock().unwrap_or_else(|e| e.into_inner())
}

/// The path as it will be opened: absolute, with `.`, `..` and links resolved (through its folder
/// when the file itself does not exist).
pub fn resolved(path: &Path) -> PathBuf {
    if let Ok(real) = fs::canonicalize(path) {
        return real;
    }
    let absolute = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    match (absolute.parent(), absolute.file_name()) {
        (Some(parent), Some(name)) => fs::canonicalize(parent)
            .map(|p| p.join(name))
            .unwrap_or(absolute),
        _ => absolute,
    }
}

fn refuse(path: &Path, kind: std::io::ErrorKind, text: String) -> Error {
    Error::io(path, std::io::Error::new(kind, text))
}

/// Whether `a` and `b` are one file by this rule: the same path after `.`, `..` and links are
/// resolved, or the same device and inode (a hard link). What [`check_not_output`] applies to the
/// declared outputs, for a caller that compares two paths of its own.
pub fn same_file(a: &Path, b: &Path) -> bool {
    let id = |p: &Path| fs::metadata(p).ok().map(|m| (m.dev(), m.ino()));
    resolved(a) == resolved(b) || id(a).is_some_and(|x| id(b) == Some(x))
}

/// The declared output (what, path) that `path` (with device and inode `id`, when known) is.
fn output_at(path: &Path, id: Option<(u64, u64)>) -> Option<(String, PathBuf)> {
    let guard = lock();
    let table = guard.as_ref().filter(|t| !t.declared.is_empty())?;
    let k = id
        .and_then(|id| table.by_id.get(&id))
        .or_else(|| table.by_path.get(&resolved(path)))?;
    Some(table.declared[*k].clone())
}

/// Refuses `path` if it is an output of the running command ([`declare_outputs`]).
pub fn check_not_output(path: &Path) -> Result<(), Error> {
    let id = fs::metadata(path).ok().map(|m| (m.dev(), m.ino()));
    match output_at(path, id) {
        Some((what, given)) => Err(refuse(
            path,
            std::io::ErrorKind::InvalidInput,
            format!(
                "is also the output {what} {} of this command; refusing to read a file it would overwrite",
                given.display()
            ),
        )),
        None => Ok(()),
    }
}

/// What a file that is not a regular file is, for a message.
fn kind_of(kind: fs::FileType) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    if kind.is_dir() {
        "a directory"
    } else if kind.is_fifo() {
        "a FIFO (named pipe)"
    } else if kind.is_char_device() || kind.is_block_device() {
        "a device"
    } else if kind.is_socket() {
        "a socket"
    } else {
        "something else"
    }
}

/// Opens `path` for reading by the one rule (see the module): a regular file of at most `limit`
/// bytes that is no output of the running command.
pub fn open(path: &Path, limit: u64) -> Result<fs::File, Error> {
    use std::os::unix::fs::OpenOptionsExt;
    let not_regular = |kind: fs::FileType| {
        refuse(
            path,
            std::io::ErrorKind::InvalidInput,
            format!("is {}, not a regular file", kind_of(kind)),
        )
    };
    let metadata = fs::metadata(path).map_err(|e| Error::io(path, e))?;
    if !metadata.is_file() {
        return Err(not_regular(metadata.file_type()));
    }
    let file = fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)
        .map_err(|e| Error::io(path, e))?;
    // The path may have been replaced between the two looks: decide on the opened file.
    let opened = file.metadata().map_err(|e| Error::io(path, e))?;
    if !opened.is_file() {
        return Err(not_regular(opened.file_type()));
    }
    if opened.len() > limit {
        return Err(too_large(path, opened.len(), limit));
    }
    if output_at(path, Some((opened.dev(), opened.ino()))).is_some() {
        check_not_output(path)?;
    }
    Ok(file)
}

fn too_large(path: &Path, size: u64, limit: u64) -> Error {
    refuse(
        path,
        std::io::ErrorKind::InvalidInput,
        format!(
            "is {} bytes, larger than the limit of {limit} bytes ({} MiB)",
            if size > limit {
                size.to_string()
            } else {
                format!("more than {limit}")
            },
            limit >> 20
        ),
    )
}

/// [`open`], read whole (a file that grows past `limit` while read is refused too).
pub fn read(path: &Path, limit: u64) -> Result<Vec<u8>, Error> {
    let file = open(path, limit)?;
    let mut bytes = Vec::new();
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| Error::io(path, e))?;
    if bytes.len() as u64 > limit {
        return Err(too_large(path, limit, limit));
    }
    Ok(bytes)
}

/// [`read`] as UTF-8 text.
pub fn read_text(path: &Path, limit: u64) -> Result<String, Error> {
    String::from_utf8(read(path, limit)?).map_err(|e| {
        refuse(
            path,
            std::io::ErrorKind::InvalidData,
            format!("is not UTF-8 text (byte {})", e.utf8_error().valid_up_to()),
        )
    })
}

/// Refuses an XML text with a document type declaration (issue 20 finding 18: entities, "billion
/// laughs"): the FMI and SSP files declare none, and their readers expand no entities.
pub fn refuse_doctype(xml: &str) -> Result<(), String> {
    // Before the root element only (a `<!DOCTYPE` in a comment or text comes after it).
    let root = (xml.match_indices('<').map(|(at, _)| at))
        .find(|&at| !matches!(xml.as_bytes().get(at + 1), Some(b'?' | b'!')))
        .unwrap_or(xml.len());
    let prolog = &xml[..root];
    if prolog.contains("<!DOCTYPE") {
        return Err("a <!DOCTYPE> declaration (DTD, entities) is not allowed".into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rule_refuses_fifos_devices_folders_large_files_and_outputs() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("fifo");
        assert!(
            std::process::Command::new("mkfifo")
                .arg(&fifo)
                .status()
                .unwrap()
                .success()
        );
        let message = |path: &Path, limit| read(path, limit).unwrap_err().to_string();
        assert!(message(&fifo, 10).contains("is a FIFO (named pipe), not a regular file"));
        assert!(message(Path::new("/dev/zero"), 10).contains("is a device"));
        assert!(message(dir.path(), 10).contains("is a directory"));
        let big = dir.path().join("big.txt");
        fs::write(&big, "0123456789a").unwrap();
        assert!(
            message(&big, 10).contains("is 11 bytes, larger than the limit of 10 bytes"),
            "{}",
            message(&big, 10)
        );
        assert_eq!(read(&big, 11).unwrap().len(), 11);
        // An output of the command: by its path (through `..`), and through a hard link.
        let out = dir.path().join("out.csv");
        fs::write(&out, "x").unwrap();
        let link = dir.path().join("link.csv");
        fs::hard_link(&out, &link).unwrap();
        declare_outputs([("--out", out.as_path())]);
        let climbing = dir.path().join("sub/../out.csv");
        fs::create_dir(dir.path().join("sub")).unwrap();
        for input in [&out, &climbing, &link] {
            let text = message(input, 100);
            assert!(
                text.contains(&format!("is also the output --out {}", out.display())),
                "{text}"
            );
        }
        assert!(read(&big, 11).is_ok(), "other files are read");
        clear_outputs();
        assert!(read(&out, 100).is_ok());
    }
}
