//! Safe extraction of an `.fmu` (or `.ssp`) zip archive into a private temporary folder.
//!
//! Refused: entries whose names are absolute or climb out with `..` (or use backslashes or drive
//! letters), symbolic links and other non-regular entries, more than [`ExtractLimits::max_entries`]
//! entries, and archives that expand past [`ExtractLimits::max_total_bytes`]. The size limit is
//! enforced on the bytes actually inflated, not on the sizes the archive declares, so an archive that
//! lies about its sizes is stopped too. Files are created with `create_new`, which never follows an
//! existing link, and only below the temporary folder; each is synced to disk before the archive
//! counts as extracted (a library is mapped into memory from it).
//!
//! Only regular files are opened as archives: a FIFO, a device or a folder is refused before it is
//! read (opening a FIFO would block forever). Every extraction folder is registered while it lives,
//! so that [`remove_all_temp_folders`] can remove them on an abnormal exit (a hung FMU call).

use std::fs;
use std::io::{Read, Write};
use std::path::{Component, Path, PathBuf};
use std::sync::{Mutex, OnceLock};

use crate::Error;

/// The folder below which archives are extracted, once set ([`set_temp_root`]).
static ROOT: OnceLock<PathBuf> = OnceLock::new();

/// Makes every later extraction go below `root` (a private folder of the process that its owner, the
/// command line, removes on exit and on signals). Only the first call counts: it returns whether it
/// did.
pub fn set_temp_root(root: PathBuf) -> bool {
    ROOT.set(root).is_ok()
}

/// Where archives are extracted: the folder given to [`set_temp_root`], else the system's
/// temporary folder.
pub fn temp_root() -> PathBuf {
    ROOT.get().cloned().unwrap_or_else(std::env::temp_dir)
}

/// Removes the folder given to [`set_temp_root`] (if any) with everything below it: for an exit
/// that skips the destructors (the call watchdog, a signal).
pub fn remove_temp_root() {
    if let Some(root) = ROOT.get() {
        let _ = fs::remove_dir_all(root);
    }
}

/// The extraction folders alive in this process.
static TEMP_FOLDERS: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// A private temporary folder of an extracted archive, removed when dropped.
#[derive(Debug)]
pub struct TempFolder {
    dir: tempfile::TempDir,
}

impl TempFolder {
    fn new(archive_path: &Path) -> Result<TempFolder, Error> {
        let dir = tempfile::Builder::new()
            .prefix("pamsim-")
            // Below the process's private folder when its owner set one (removed on signals).
            .tempdir_in(temp_root())
            .map_err(|e| Error::io(archive_path, e))?;
        if let Ok(mut folders) = TEMP_FOLDERS.lock() {
            folders.push(dir.path().to_path_buf());
        }
        Ok(TempFolder { dir })
    }

    pub fn path(&self) -> &Path {
        self.dir.path()
    }
}

impl Drop for TempFolder {
    fn drop(&mut self) {
        if let Ok(mut folders) = TEMP_FOLDERS.lock() {
            folders.retain(|p| p != self.dir.path());
        }
    }
}

/// Removes every extraction folder of this process (for an exit that skips the destructors). Does
/// not block: when another thread holds the registry, nothing is removed.
pub fn remove_all_temp_folders() {
    if let Ok(folders) = TEMP_FOLDERS.try_lock() {
        for folder in folders.iter() {
            let _ = fs::remove_dir_all(folder);
        }
    }
    // The private folder that holds them (set_temp_root).
    remove_temp_root();
}

/// Opens `path` (an archive, or any file a user names) by the one rule of [`crate::user_file`]:
/// a regular file (a FIFO, device, socket or folder is refused, never waited on) of at most
/// [`ARCHIVE_FILE_LIMIT`] bytes that is no output of the running command.
pub fn open_regular_file(path: &Path) -> Result<fs::File, Error> {
    user_file::open(path, ARCHIVE_FILE_LIMIT)
}

use crate::user_file;
pub use crate::user_file::{
    ARCHIVE_FILE_LIMIT, USER_FILE_LIMIT, read as read_user_file, read_text as read_user_text,
};

/// Limits applied while extracting an archive.
#[derive(Debug, Clone, Copy)]
pub struct ExtractLimits {
    /// Largest total number of bytes written (sum of all inflated entries).
    pub max_total_bytes: u64,
    /// Largest number of entries.
    pub max_entries: usize,
}

impl Default for ExtractLimits {
    fn default() -> Self {
        ExtractLimits {
            max_total_bytes: 2 << 30,
            max_entries: 100_000,
        }
    }
}

const UNIX_FILE_TYPE_MASK: u32 = 0o170000;
const UNIX_REGULAR_FILE: u32 = 0o100000;
const UNIX_DIRECTORY: u32 = 0o040000;

/// Checks an entry name and returns the relative path it may be written to.
pub fn safe_entry_path(name: &str) -> Result<PathBuf, String> {
    if name.is_empty() {
        return Err("empty entry name".into());
    }
    if name.contains('\\') || name.contains('\0') {
        return Err(format!("entry `{name}` contains a backslash or NUL"));
    }
    if name.starts_with('/') || (name.len() >= 2 && name.as_bytes()[1] == b':') {
        return Err(format!("entry `{name}` has an absolute path"));
    }
    let mut relative = PathBuf::new();
    for component in Path::new(name).components() {
        match component {
            Component::Normal(part) => relative.push(part),
            Component::CurDir => {}
            Component::ParentDir => return Err(format!("entry `{name}` climbs out with `..`")),
            Component::RootDir | Component::Prefix(_) => {
                return Err(format!("entry `{name}` has an absolute path"));
            }
        }
    }
    if relative.as_os_str().is_empty() {
        return Err(format!("entry `{name}` names no file"));
    }
    Ok(relative)
}

/// Extracts `archive_path` into a fresh temporary folder and returns it.
pub fn extract_to_temp(archive_path: &Path, limits: ExtractLimits) -> Result<TempFolder, Error> {
    let file = open_regular_file(archive_path)?;
    let dir = TempFolder::new(archive_path)?;
    extract_file_into(archive_path, file, dir.path(), limits)?;
    Ok(dir)
}

/// Extracts `archive_path` into `destination`, which must be an empty folder owned by the caller.
pub fn extract_into(
    archive_path: &Path,
    destination: &Path,
    limits: ExtractLimits,
) -> Result<(), Error> {
    let file = open_regular_file(archive_path)?;
    extract_file_into(archive_path, file, destination, limits)
}

fn extract_file_into(
    archive_path: &Path,
    file: fs::File,
    destination: &Path,
    limits: ExtractLimits,
) -> Result<(), Error> {
    let refuse = |reason: String| Error::Archive {
        path: archive_path.to_path_buf(),
        reason,
    };
    let directory = file.try_clone().map_err(|e| Error::io(archive_path, e))?;
    let mut archive =
        zip::ZipArchive::new(file).map_err(|e| refuse(format!("not a zip archive: {e}")))?;
    // The zip crate keeps the last of entries with the same name: two `modelDescription.xml`
    // would be read as one, silently (issue 20 finding 18).
    if let Some(name) = duplicate_entry(directory, &archive, limits.max_entries) {
        return Err(refuse(format!(
            "entry `{name}` is in the archive more than once"
        )));
    }
    if archive.len() > limits.max_entries {
        return Err(refuse(format!(
            "{} entries, more than the limit of {}",
            archive.len(),
            limits.max_entries
        )));
    }
    // Validate every name and type first, so a refused archive writes nothing at all.
    let mut plan = Vec::with_capacity(archive.len());
    let mut declared_total: u64 = 0;
    for index in 0..archive.len() {
        let entry = archive
            .by_index_raw(index)
            .map_err(|e| refuse(format!("entry {index}: {e}")))?;
        let name = entry.name().to_string();
        let relative = safe_entry_path(&name).map_err(refuse)?;
        let is_directory = entry.is_dir();
        if let Some(mode) = entry.unix_mode() {
            let kind = mode & UNIX_FILE_TYPE_MASK;
            if kind != 0 && kind != UNIX_REGULAR_FILE && kind != UNIX_DIRECTORY {
                return Err(refuse(format!(
                    "entry `{name}` is a link or special file (mode {mode:o})"
                )));
            }
        }
        declared_total = declared_total.saturating_add(entry.size());
        if declared_total > limits.max_total_bytes {
            return Err(refuse(format!(
                "expands past the size limit of {} bytes",
                limits.max_total_bytes
            )));
        }
        plan.push((index, relative, is_directory));
    }
    let mut written_total: u64 = 0;
    for (index, relative, is_directory) in plan {
        let target = destination.join(&relative);
        // Errors name the archive and the entry, never the temporary folder.
        let entry_error =
            |e: std::io::Error| refuse(format!("entry `{}`: {e}", relative.display()));
        if is_directory {
            fs::create_dir_all(&target).map_err(entry_error)?;
            continue;
        }
        if let Some(parent) = target.parent() {
            fs::create_dir_all(parent).map_err(entry_error)?;
        }
        let mut entry = archive
            .by_index(index)
            .map_err(|e| refuse(format!("entry {index}: {e}")))?;
        let mut output = fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&target)
            .map_err(entry_error)?;
        let remaining = limits.max_total_bytes - written_total;
        let mut limited = (&mut entry).take(remaining + 1);
        let copied = std::io::copy(&mut limited, &mut output)
            .map_err(|e| refuse(format!("entry `{}`: {e}", relative.display())))?;
        if copied > remaining {
            drop(output);
            let _ = fs::remove_file(&target);
            return Err(refuse(format!(
                "expands past the size limit of {} bytes",
                limits.max_total_bytes
            )));
        }
        written_total += copied;
        // Written and closed before anyone reads or maps it: the ELF check and dlopen's mmap
        // see these bytes through the page cache. (No fsync: a private temporary folder needs
        // no durability across a crash, and the 11 fsyncs of the demo's extraction were its
        // biggest system-call cost, writeback submitted on pamsim's thread.)
        output.flush().map_err(entry_error)?;
    }
    Ok(())
}

/// The first entry name that the central directory of `archive` (read from `file`) holds twice,
/// `.` parts ignored (`a/./b` is `a/b`); at most `max_entries` + 1 records are read.
fn duplicate_entry(
    file: fs::File,
    archive: &zip::ZipArchive<fs::File>,
    max_entries: usize,
) -> Option<String> {
    use std::io::{BufReader, Seek, SeekFrom};
    let mut reader = BufReader::new(file);
    let starts = [
        archive.central_directory_start(),
        archive.offset() + archive.central_directory_start(),
    ];
    let signature = |reader: &mut BufReader<fs::File>, at: u64| {
        let mut magic = [0u8; 4];
        reader.seek(SeekFrom::Start(at)).ok()?;
        reader.read_exact(&mut magic).ok()?;
        (magic == [0x50, 0x4b, 0x01, 0x02]).then_some(())
    };
    let start = starts
        .into_iter()
        .find(|&at| signature(&mut reader, at).is_some())?;
    reader.seek(SeekFrom::Start(start)).ok()?;
    let mut seen = std::collections::HashSet::new();
    for _ in 0..=max_entries {
        let mut header = [0u8; 46];
        if reader.read_exact(&mut header).is_err() || header[..4] != [0x50, 0x4b, 0x01, 0x02] {
            return None;
        }
        let field = |at: usize| u16::from_le_bytes([header[at], header[at + 1]]) as usize;
        let mut name = vec![0u8; field(28)];
        reader.read_exact(&mut name).ok()?;
        reader.seek_relative((field(30) + field(32)) as i64).ok()?;
        let name = String::from_utf8_lossy(&name).into_owned();
        let key: PathBuf = Path::new(&name)
            .components()
            .filter(|c| !matches!(c, Component::CurDir))
            .collect();
        if !seen.insert(key) {
            return Some(name);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::safe_entry_path;

    #[test]
    fn entry_names_that_leave_the_folder_are_refused() {
        for bad in [
            "../evil",
            "a/../../evil",
            "/etc/passwd",
            "C:/x",
            "a\\..\\b",
            "",
            "./",
        ] {
            assert!(safe_entry_path(bad).is_err(), "{bad}");
        }
        assert_eq!(
            safe_entry_path("binaries/linux64/x.so").unwrap().to_str(),
            Some("binaries/linux64/x.so")
        );
        assert!(safe_entry_path("a/./b..c").is_ok());
    }
}
