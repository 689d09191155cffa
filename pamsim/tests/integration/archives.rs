//! Malicious archives are refused without writing outside the temporary folder.

use std::io::Write;
use std::path::Path;

use fmi_import::Error;
use fmi_import::archive::{ExtractLimits, extract_into};

use crate::support::write_zip;

fn entries_under(dir: &Path) -> Vec<String> {
    let mut found = Vec::new();
    for entry in walk(dir) {
        found.push(entry.strip_prefix(dir).unwrap().display().to_string());
    }
    found
}

fn walk(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() && !path.is_symlink() {
            out.extend(walk(&path));
        }
        out.push(path);
    }
    out
}

/// Extracts into `sandbox/dest` and checks that nothing at all appeared in `sandbox` besides `dest`.
fn refused(archive: &Path, sandbox: &Path, limits: ExtractLimits) -> String {
    let destination = sandbox.join("dest");
    std::fs::create_dir(&destination).unwrap();
    let error = extract_into(archive, &destination, limits).unwrap_err();
    assert!(matches!(error, Error::Archive { .. }), "{error:?}");
    let mut outside = entries_under(sandbox);
    outside.retain(|e| !e.starts_with("dest") && !e.ends_with(".zip"));
    assert!(
        outside.is_empty(),
        "written outside the destination: {outside:?}"
    );
    error.to_string()
}

#[test]
fn entry_climbing_out_with_dot_dot_is_refused() {
    let sandbox = tempfile::tempdir().unwrap();
    let archive = sandbox.path().join("evil.zip");
    write_zip(
        &archive,
        &[
            ("modelDescription.xml", b"<x/>".to_vec()),
            ("../evil", b"owned".to_vec()),
        ],
    );
    let message = refused(&archive, sandbox.path(), ExtractLimits::default());
    assert!(message.contains("climbs out"), "{message}");
    assert!(!sandbox.path().join("evil").exists());
    assert!(
        entries_under(&sandbox.path().join("dest")).is_empty(),
        "nothing extracted at all"
    );
}

#[test]
fn absolute_entry_is_refused() {
    let sandbox = tempfile::tempdir().unwrap();
    let target = sandbox.path().join("absolute-evil");
    let archive = sandbox.path().join("evil.zip");
    write_zip(&archive, &[(target.to_str().unwrap(), b"owned".to_vec())]);
    let message = refused(&archive, sandbox.path(), ExtractLimits::default());
    assert!(message.contains("absolute"), "{message}");
    assert!(!target.exists());
}

#[test]
fn symlink_entry_is_refused() {
    let sandbox = tempfile::tempdir().unwrap();
    let archive = sandbox.path().join("link.zip");
    {
        let file = std::fs::File::create(&archive).unwrap();
        let mut zip = zip::ZipWriter::new(file);
        let options = zip::write::SimpleFileOptions::default();
        zip.add_symlink("resources/link", "/etc/passwd", options)
            .unwrap();
        zip.start_file("resources/link/x", options).unwrap();
        zip.write_all(b"through the link").unwrap();
        zip.finish().unwrap();
    }
    let message = refused(&archive, sandbox.path(), ExtractLimits::default());
    assert!(message.contains("link"), "{message}");
}

#[test]
fn archive_expanding_past_the_limit_is_refused() {
    let sandbox = tempfile::tempdir().unwrap();
    let archive = sandbox.path().join("bomb.zip");
    // 8 MiB of zeros compress to a few kB; the limit is 1 MiB.
    write_zip(
        &archive,
        &[
            ("modelDescription.xml", b"<x/>".to_vec()),
            ("resources/huge.bin", vec![0u8; 8 << 20]),
        ],
    );
    assert!(std::fs::metadata(&archive).unwrap().len() < 100_000);
    let limits = ExtractLimits {
        max_total_bytes: 1 << 20,
        ..ExtractLimits::default()
    };
    let message = refused(&archive, sandbox.path(), limits);
    assert!(message.contains("size limit"), "{message}");
}

#[test]
fn fmu_open_refuses_a_traversal_archive() {
    let sandbox = tempfile::tempdir().unwrap();
    let archive = sandbox.path().join("evil.fmu");
    write_zip(&archive, &[("a/../../evil", b"owned".to_vec())]);
    let error = fmi_import::Fmu::open(&archive).unwrap_err();
    assert!(matches!(error, Error::Archive { .. }), "{error:?}");
    assert!(!sandbox.path().join("evil").exists());
}
