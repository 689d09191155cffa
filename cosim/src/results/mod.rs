//! Simulation results and their CSV form: a `time` column and one column per variable, named
//! `component.variable`, header names quoted, values as shortest round-trip decimals (Booleans 0/1).
//! FMPy's `fmpy.util.read_csv` reads these files. [`CsvRecorder`] streams a run's rows to such a
//! file as they are produced; [`Results`] holds rows in memory (tests, in-process callers).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::simulation::{Column, Observer, Stop};
use crate::{Error, Result};

mod input;
pub use input::InputTable;

#[derive(Debug, Clone, PartialEq, Default)]
pub struct Results {
    /// Column names after `time`.
    pub names: Vec<String>,
    /// Row-major values, `1 + names.len()` per row (time first).
    pub values: Vec<f64>,
}

impl Results {
    pub fn new(names: Vec<String>) -> Results {
        Results {
            names,
            values: Vec::new(),
        }
    }

    pub fn width(&self) -> usize {
        self.names.len() + 1
    }

    pub fn len(&self) -> usize {
        self.values.len() / self.width()
    }

    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    pub fn push_row(&mut self, time: f64, row: &[f64]) {
        debug_assert_eq!(row.len(), self.names.len());
        self.values.push(time);
        self.values.extend_from_slice(row);
    }

    pub fn row(&self, index: usize) -> &[f64] {
        let width = self.width();
        &self.values[index * width..(index + 1) * width]
    }

    pub fn time(&self) -> Vec<f64> {
        (0..self.len()).map(|i| self.row(i)[0]).collect()
    }

    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// The values of one column (not `time`).
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let index = self.column_index(name)? + 1;
        Some((0..self.len()).map(|i| self.row(i)[index]).collect())
    }

    pub fn last_time(&self) -> Option<f64> {
        (!self.is_empty()).then(|| self.row(self.len() - 1)[0])
    }

    pub fn write_csv(&self, path: &Path) -> Result<()> {
        let mut recorder = CsvRecorder::create(path)?;
        recorder.write_header(&self.names)?;
        for index in 0..self.len() {
            let row = self.row(index);
            recorder.write_row(row[0], &row[1..])?;
        }
        recorder.close()
    }

    pub fn write_csv_to(&self, out: &mut dyn Write) -> std::io::Result<()> {
        let mut writer = RowWriter::new(out);
        writer.header(&self.names)?;
        for index in 0..self.len() {
            let row = self.row(index);
            writer.row(row[0], &row[1..])?;
        }
        writer.flush()
    }

    /// Reads a CSV with a header of (optionally quoted) names and numeric values; the first column is time.
    pub fn read_csv(path: &Path) -> Result<Results> {
        Results::read_csv_columns(path, None)
    }

    /// Reads only the named columns (and time) of a results CSV, in the order asked; a name that is
    /// not in the file is an error. `None` reads every column.
    pub fn read_csv_columns(path: &Path, columns: Option<&[String]>) -> Result<Results> {
        let bad = |reason: String| Error::Usage(format!("{}: {reason}", path.display()));
        // A regular file only (a FIFO would block the read forever, issue 9 item 4).
        let file = fmi_import::archive::open_regular_file(path)?;
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .trim(csv::Trim::All)
            .from_reader(std::io::BufReader::new(file));
        let header = reader.headers().map_err(|e| csv_error(path, e))?.clone();
        let names: Vec<String> = header
            .iter()
            .map(|n| n.trim_matches('"').to_string())
            .collect();
        if names.is_empty() || names.iter().all(|n| n.is_empty()) {
            return Err(bad("empty file".into()));
        }
        let picked: Vec<usize> = match columns {
            None => (1..names.len()).collect(),
            Some(wanted) => wanted
                .iter()
                .map(|name| {
                    names[1..]
                        .iter()
                        .position(|n| n == name)
                        .map(|k| k + 1)
                        .ok_or_else(|| bad(format!("no column `{name}`")))
                })
                .collect::<Result<_>>()?,
        };
        let mut results = Results::new(picked.iter().map(|&k| names[k].clone()).collect());
        let mut record = csv::StringRecord::new();
        let mut row = Vec::with_capacity(picked.len());
        let mut line = 1;
        loop {
            match reader.read_record(&mut record) {
                Ok(false) => break,
                Ok(true) => {}
                Err(error) => return Err(csv_error(path, error)),
            }
            line += 1;
            if record.len() == 1 && record[0].is_empty() {
                continue;
            }
            if record.len() != names.len() {
                return Err(bad(format!(
                    "line {line}: {} values for {} columns",
                    record.len(),
                    names.len()
                )));
            }
            let number = |k: usize| {
                record[k]
                    .parse::<f64>()
                    .map_err(|_| bad(format!("line {line}: `{}` is not a number", &record[k])))
            };
            row.clear();
            for &k in &picked {
                row.push(number(k)?);
            }
            results.push_row(number(0)?, &row);
        }
        Ok(results)
    }
}

fn csv_error(path: &Path, error: csv::Error) -> Error {
    match error.into_kind() {
        csv::ErrorKind::Io(source) => Error::io(path, source),
        csv::ErrorKind::UnequalLengths {
            pos,
            expected_len,
            len,
        } => Error::Usage(format!(
            "{}: line {}: {len} values for {expected_len} columns",
            path.display(),
            pos.map(|p| p.line()).unwrap_or(0)
        )),
        other => Error::Usage(format!("{}: {other:?}", path.display())),
    }
}

/// The one place rows become CSV text: a header of quoted names (`"time","c.v",...`, a `"` in a
/// name becomes `'`), then per row the time and every value as the shortest decimal that reads
/// back to the same `f64` (zmij, the successor of ryu; `NaN`, `inf`, `-inf` for the others),
/// comma-separated.
///
/// Rows are formatted into a 64 KiB buffer that goes to the writer only whole, so the file always
/// ends with a complete row, whenever the process stops. (Numbers need no quoting; writing the
/// bytes directly measured twice as fast as `csv::Writer`'s per-field path, `benches/csv_rows.rs`.
/// Files are read back with the `csv` crate.)
///
/// Each column keeps the bits of its previous value and their text: a value whose bits did not
/// change since the previous row (parameters, held inputs, integers, saturated signals) is copied,
/// not formatted again. The output is the same bytes as formatting every value.
pub struct RowWriter<W: Write> {
    out: W,
    /// Text not written yet: `buffer[..used]`; the rest is room for the next row (zeros or
    /// stale text, overwritten before use), so a field is stored as whole fixed-size chunks.
    buffer: Vec<u8>,
    used: usize,
    number: zmij::Buffer,
    /// Per column: the bits of the previous row's value, its text after the comma (`,0.25`) and
    /// the text's length (0: no previous value).
    previous: Vec<(u64, u8, [u8; FIELD])>,
}

/// A comma and the longest text zmij writes for an `f64` (`-1.2345678901234567e-308`, 24
/// bytes), rounded up: a cached field is copied as these fixed 32 bytes and the row goes on
/// after its own length, which measured faster than a `memmove` call of the field's length.
const FIELD: usize = 32;

/// `a[..text.len()] = text` and `b[..text.len()] = text` (`text` at most 24 bytes, a formatted
/// `f64`) as two overlapping fixed-size copies (16, 8 or 4 bytes each; byte by byte below 4),
/// each chunk loaded once for both stores. A `memmove` call per formatted value was 4 % of the
/// demo's process samples in `perf`, and copying the cached text right after storing it stalled
/// on the store.
#[inline]
fn copy_field_twice(a: &mut [u8], b: &mut [u8], text: &[u8]) {
    #[inline(always)]
    fn chunk<const N: usize>(a: &mut [u8], b: &mut [u8], text: &[u8]) {
        let n = text.len();
        let head: [u8; N] = text[..N].try_into().expect("N <= len");
        let tail: [u8; N] = text[n - N..].try_into().expect("N <= len");
        a[..N].copy_from_slice(&head);
        a[n - N..n].copy_from_slice(&tail);
        b[..N].copy_from_slice(&head);
        b[n - N..n].copy_from_slice(&tail);
    }
    match text.len() {
        16.. => chunk::<16>(a, b, text),
        8.. => chunk::<8>(a, b, text),
        4.. => chunk::<4>(a, b, text),
        _ => {
            for ((x, y), t) in a.iter_mut().zip(b.iter_mut()).zip(text) {
                *x = *t;
                *y = *t;
            }
        }
    }
}

impl<W: Write> std::fmt::Debug for RowWriter<W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("RowWriter")
    }
}

const ROW_BUFFER: usize = 1 << 16;

impl<W: Write> RowWriter<W> {
    pub fn new(out: W) -> RowWriter<W> {
        RowWriter {
            out,
            buffer: vec![0; 2 * ROW_BUFFER],
            used: 0,
            number: zmij::Buffer::new(),
            previous: Vec::new(),
        }
    }

    /// Room for `bytes` more after the used part.
    fn room(&mut self, bytes: usize) {
        if self.buffer.len() < self.used + bytes {
            self.buffer.resize(self.used + bytes, 0);
        }
    }

    fn append(&mut self, text: &[u8]) {
        self.room(text.len());
        self.buffer[self.used..self.used + text.len()].copy_from_slice(text);
        self.used += text.len();
    }

    pub fn header(&mut self, names: &[String]) -> std::io::Result<()> {
        self.append(b"\"time\"");
        for name in names {
            self.append(b",\"");
            self.append(name.replace('"', "'").as_bytes());
            self.append(b"\"");
        }
        self.append(b"\n");
        self.spill()
    }

    pub fn row(&mut self, time: f64, values: &[f64]) -> std::io::Result<()> {
        if self.previous.len() != values.len() {
            self.previous.clear();
            self.previous.resize(values.len(), (0, 0, [b','; FIELD]));
        }
        self.room(FIELD * (values.len() + 1) + 1);
        let RowWriter {
            buffer,
            used,
            number,
            previous,
            ..
        } = self;
        let mut at = *used;
        let formatted = number.format(time).as_bytes();
        buffer[at..at + formatted.len()].copy_from_slice(formatted);
        at += formatted.len();
        for (&value, (bits, len, text)) in values.iter().zip(previous.iter_mut()) {
            let field = &mut buffer[at..at + FIELD];
            if *len == 0 || *bits != value.to_bits() {
                let formatted = number.format(value).as_bytes();
                field[0] = b',';
                copy_field_twice(&mut field[1..], &mut text[1..], formatted);
                *len = (formatted.len() + 1) as u8;
                *bits = value.to_bits();
            } else {
                field.copy_from_slice(text);
            }
            at += *len as usize;
        }
        buffer[at] = b'\n';
        *used = at + 1;
        self.spill()
    }

    /// Writes the buffer out once it holds 64 KiB (whole rows only).
    fn spill(&mut self) -> std::io::Result<()> {
        if self.used >= ROW_BUFFER {
            self.out.write_all(&self.buffer[..self.used])?;
            self.used = 0;
        }
        Ok(())
    }

    pub fn flush(&mut self) -> std::io::Result<()> {
        if self.used > 0 {
            self.out.write_all(&self.buffer[..self.used])?;
            self.used = 0;
        }
        self.out.flush()
    }
}

impl<W: Write> Drop for RowWriter<W> {
    fn drop(&mut self) {
        let _ = self.flush();
    }
}

/// Streams the recorded rows of a run to a CSV file as they are produced: the file is created
/// (and so checked) before the run; rows are handed in batches to a writer thread, which formats
/// them ([`RowWriter`]) while the simulation goes on, so on two cores the CSV costs the run little
/// wall time. A batch leaves after 256 rows, or with the next row once the writer thread has
/// waited [`CsvRecorder::FLUSH_EVERY`] for one (it raises a flag: no clock read per row), and the
/// thread flushes the file at least that often and at the end: an interrupted run leaves a
/// complete, readable file with every row up to the stop. Memory is bounded (at most four batches
/// in flight) and does not grow with the run.
pub struct CsvRecorder {
    path: PathBuf,
    sender: Option<std::sync::mpsc::SyncSender<Message>>,
    recycled: std::sync::mpsc::Receiver<Vec<f64>>,
    writer: Option<std::thread::JoinHandle<std::io::Result<()>>>,
    batch: Vec<f64>,
    batch_rows: usize,
    /// Raised by the writer thread after [`CsvRecorder::FLUSH_EVERY`] without a message: the
    /// next row sends the batch.
    due: std::sync::Arc<std::sync::atomic::AtomicBool>,
    rows: u64,
}

enum Message {
    Header(Vec<String>),
    Rows(Vec<f64>, usize),
    Flush,
}

const BATCH_ROWS: usize = 256;

impl std::fmt::Debug for CsvRecorder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CsvRecorder")
            .field("path", &self.path)
            .field("rows", &self.rows)
            .finish()
    }
}

fn write_messages(
    file: std::fs::File,
    messages: std::sync::mpsc::Receiver<Message>,
    recycle: std::sync::mpsc::Sender<Vec<f64>>,
    due: std::sync::Arc<std::sync::atomic::AtomicBool>,
) -> std::io::Result<()> {
    let mut writer = RowWriter::new(file);
    let mut last_flush = Instant::now();
    loop {
        let message = match messages.recv_timeout(CsvRecorder::FLUSH_EVERY) {
            Ok(message) => message,
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
                due.store(true, std::sync::atomic::Ordering::Relaxed);
                continue;
            }
            Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => break,
        };
        match message {
            Message::Header(names) => {
                writer.header(&names)?;
                writer.flush()?;
                last_flush = Instant::now();
            }
            Message::Rows(batch, rows) => {
                if let Some(width) = batch.len().checked_div(rows) {
                    for row in batch.chunks_exact(width) {
                        writer.row(row[0], &row[1..])?;
                    }
                }
                let _ = recycle.send(batch);
                if last_flush.elapsed() >= CsvRecorder::FLUSH_EVERY {
                    writer.flush()?;
                    last_flush = Instant::now();
                }
            }
            Message::Flush => {
                writer.flush()?;
                last_flush = Instant::now();
            }
        }
    }
    writer.flush()
}

impl CsvRecorder {
    pub const FLUSH_EVERY: Duration = Duration::from_millis(500);

    /// Creates (truncates) the file and starts its writer thread.
    pub fn create(path: &Path) -> Result<CsvRecorder> {
        let file = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
        let (sender, messages) = std::sync::mpsc::sync_channel(4);
        let (recycle, recycled) = std::sync::mpsc::channel();
        let due = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let flag = std::sync::Arc::clone(&due);
        let writer = std::thread::Builder::new()
            .name("pamsim-csv".into())
            .spawn(move || write_messages(file, messages, recycle, flag))
            .map_err(|e| Error::io(path, e))?;
        Ok(CsvRecorder {
            path: path.to_path_buf(),
            sender: Some(sender),
            recycled,
            writer: Some(writer),
            batch: Vec::new(),
            batch_rows: 0,
            due,
            rows: 0,
        })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Rows recorded so far.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// The writer thread stopped (an I/O error): collect its error.
    fn writer_error(&mut self) -> Error {
        self.sender = None;
        let error = match self.writer.take().map(|w| w.join()) {
            Some(Ok(Err(error))) => error,
            Some(Err(_)) => std::io::Error::other("the CSV writer thread panicked"),
            _ => std::io::Error::other("the CSV writer thread stopped"),
        };
        Error::io(&self.path, error)
    }

    fn send(&mut self, message: Message) -> Result<()> {
        let sent = match &self.sender {
            Some(sender) => sender.send(message).is_ok(),
            None => false,
        };
        if sent {
            Ok(())
        } else {
            Err(self.writer_error())
        }
    }

    fn send_batch(&mut self) -> Result<()> {
        // A fresh batch (none recycled yet) starts at the full size, not grown by reallocations.
        let capacity = self.batch.capacity();
        let fresh = self
            .recycled
            .try_recv()
            .unwrap_or_else(|_| Vec::with_capacity(capacity));
        let batch = std::mem::replace(&mut self.batch, fresh);
        let rows = std::mem::take(&mut self.batch_rows);
        self.due.store(false, std::sync::atomic::Ordering::Relaxed);
        if rows == 0 {
            return Ok(());
        }
        self.send(Message::Rows(batch, rows))
    }

    pub fn write_header(&mut self, names: &[String]) -> Result<()> {
        self.send(Message::Header(names.to_vec()))
    }

    pub fn write_row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        if self.batch_rows == 0 {
            self.batch.clear();
        }
        self.batch.push(time);
        self.batch.extend_from_slice(values);
        self.batch_rows += 1;
        self.rows += 1;
        if self.batch_rows >= BATCH_ROWS || self.due.load(std::sync::atomic::Ordering::Relaxed) {
            self.send_batch()?;
        }
        Ok(())
    }

    /// Hands every row recorded so far to the writer and asks it to flush the file.
    pub fn flush(&mut self) -> Result<()> {
        self.send_batch()?;
        self.send(Message::Flush)
    }

    /// Writes every row, flushes and closes the file, and waits for the writer.
    pub fn close(mut self) -> Result<()> {
        self.finish_writing()
    }

    fn finish_writing(&mut self) -> Result<()> {
        if self.writer.is_none() {
            return Ok(());
        }
        self.send_batch()?;
        self.sender = None;
        match self.writer.take().map(|w| w.join()) {
            Some(Ok(Ok(()))) | None => Ok(()),
            Some(Ok(Err(error))) => Err(Error::io(&self.path, error)),
            Some(Err(_)) => Err(Error::io(
                &self.path,
                std::io::Error::other("the CSV writer thread panicked"),
            )),
        }
    }
}

impl Drop for CsvRecorder {
    fn drop(&mut self) {
        let _ = self.finish_writing();
    }
}

impl Observer for CsvRecorder {
    fn start(&mut self, columns: &[Column]) -> Result<()> {
        let names: Vec<String> = columns.iter().map(|c| c.name.clone()).collect();
        self.write_header(&names)
    }

    fn record(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.write_row(time, values)
    }

    /// Every row written and the file flushed and closed (errors reported here).
    fn finish(&mut self, _stop: &Stop) -> Result<()> {
        self.finish_writing()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_read_back_bit_for_bit() {
        let values = [
            0.1,
            1e-7,
            -1.5e-300,
            1e20,
            3.0,
            0.30000000000000004,
            f64::MAX,
            f64::MIN_POSITIVE,
            -0.0,
            123456.789,
        ];
        let mut results = Results::new(values.iter().map(|v| format!("c.v{v}")).collect());
        results.push_row(0.0, &values);
        results.push_row(f64::NAN, &values);
        let path = tempfile::NamedTempFile::new().unwrap();
        results.write_csv(path.path()).unwrap();
        let back = Results::read_csv(path.path()).unwrap();
        assert_eq!(back.names, results.names);
        assert_eq!(back.row(0), results.row(0));
        assert!(back.row(1)[0].is_nan());
        assert_eq!(
            back.row(1)[1..]
                .iter()
                .map(|v| v.to_bits())
                .collect::<Vec<_>>(),
            values.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
        );
        let text = std::fs::read_to_string(path.path()).unwrap();
        assert!(text.starts_with("\"time\",\"c.v0.1\""), "{text}");
        assert!(
            text.lines().nth(1).unwrap().starts_with("0.0,0.1,"),
            "{text}"
        );
    }

    /// A slow run's rows reach the file while it runs: once the writer thread has waited
    /// `FLUSH_EVERY` for a batch, the next row sends the rows held so far and the file is flushed.
    #[test]
    fn a_slow_run_streams_its_rows_before_the_end() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("slow.csv");
        let mut recorder = CsvRecorder::create(&path).unwrap();
        recorder.write_header(&["c.x".to_string()]).unwrap();
        recorder.write_row(0.0, &[1.0]).unwrap();
        std::thread::sleep(CsvRecorder::FLUSH_EVERY + Duration::from_millis(150));
        recorder.write_row(1.0, &[2.0]).unwrap();
        let mut text = String::new();
        for _ in 0..50 {
            std::thread::sleep(Duration::from_millis(20));
            text = std::fs::read_to_string(&path).unwrap();
            if text.lines().count() == 3 {
                break;
            }
        }
        assert_eq!(text, "\"time\",\"c.x\"\n0.0,1.0\n1.0,2.0\n");
        recorder.close().unwrap();
    }

    #[test]
    fn copy_field_twice_copies_every_length_a_number_can_have() {
        let source: Vec<u8> = (b'a'..=b'z').collect();
        for n in 0..=24 {
            let (mut a, mut b) = ([b'#'; FIELD - 1], [b'%'; FIELD - 1]);
            copy_field_twice(&mut a, &mut b, &source[..n]);
            assert_eq!(&a[..n], &source[..n], "length {n}");
            assert_eq!(&b[..n], &source[..n], "length {n}");
            assert!(a[n..].iter().all(|&x| x == b'#'), "length {n}");
            assert!(b[n..].iter().all(|&x| x == b'%'), "length {n}");
        }
    }

    /// The per-column cache of the previous row's text writes the same bytes as formatting every
    /// value: values that stay, change, flip sign (`0.0` / `-0.0`: equal, different bits), NaN,
    /// and a change of width.
    #[test]
    fn cached_columns_write_the_same_bytes_as_formatting_each_value() {
        let rows: [&[f64]; 6] = [
            &[0.0, 1.5, f64::NAN, 3.0, -1.2345678901234567e-308],
            &[-0.0, 1.5, f64::NAN, 4.0, -1.2345678901234567e-308],
            &[0.0, 1.5000000000000002, f64::INFINITY, 4.0, 1e300],
            &[0.0, 1.5000000000000002, f64::NEG_INFINITY, 4.0, 1e300],
            &[7.0, 2.0],
            &[7.0, 2.0, 0.1],
        ];
        let mut cached = RowWriter::new(Vec::new());
        let mut expected = Vec::new();
        let mut number = zmij::Buffer::new();
        for (k, row) in rows.iter().enumerate() {
            cached.row(k as f64, row).unwrap();
            expected.extend_from_slice(number.format(k as f64).as_bytes());
            for &value in row.iter() {
                expected.push(b',');
                expected.extend_from_slice(number.format(value).as_bytes());
            }
            expected.push(b'\n');
        }
        cached.flush().unwrap();
        assert_eq!(
            String::from_utf8(cached.out.clone()).unwrap(),
            String::from_utf8(expected).unwrap()
        );
        assert!(
            String::from_utf8(cached.out.clone())
                .unwrap()
                .contains("\n1.0,-0.0,1.5,NaN,4.0,")
        );
    }
}
