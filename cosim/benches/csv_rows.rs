//! The cost of writing results (issue 12 item 2): one CSV row of the demo's width (230 columns),
//! formatted by zmij into whole-row buffers (pamsim's [`RowWriter`]) against the `{:?}` formatting
//! pamsim used before and ryu in the same buffers (through `csv::Writer` it measured 2x slower than `RowWriter`); and the streamed recorder ([`CsvRecorder`]) writing 10 000 such rows to a
//! real file, flushes included.
//!
//!     cargo bench -p cosim --bench csv_rows

use cosim::results::{CsvRecorder, RowWriter};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::io::Write;

const COLUMNS: usize = 230;
const ROWS: usize = 10_000;

/// Values like the demo's: angles, pressures, forces, voltages, integers.
fn row(k: usize) -> Vec<f64> {
    (0..COLUMNS)
        .map(|c| match c % 4 {
            0 => ((k * 7 + c) as f64 * 1e-3).sin() * 0.7,
            1 => 4.0e5 + (k as f64 * 0.37 + c as f64).cos() * 1.3e5,
            2 => (c % 20) as f64,
            _ => 5.0 + ((k + c) as f64 * 1e-2).sin() * 4.5,
        })
        .collect()
}

fn csv_row(c: &mut Criterion) {
    let rows: Vec<Vec<f64>> = (0..64).map(row).collect();
    let mut group = c.benchmark_group("csv_row");
    group.throughput(Throughput::Elements(COLUMNS as u64));
    group.bench_function("row_writer_230_columns", |b| {
        let mut writer = RowWriter::new(std::io::sink());
        let mut k = 0usize;
        b.iter(|| {
            k = (k + 1) % rows.len();
            writer.row(k as f64 * 0.01, &rows[k]).unwrap();
        });
    });
    group.bench_function("ryu_230_columns_same_buffers", |b| {
        let mut out = std::io::BufWriter::with_capacity(1 << 16, std::io::sink());
        let mut number = ryu::Buffer::new();
        let mut line = Vec::with_capacity(8192);
        let mut k = 0usize;
        b.iter(|| {
            k = (k + 1) % rows.len();
            line.clear();
            line.extend_from_slice(number.format(k as f64 * 0.01).as_bytes());
            for &value in &rows[k] {
                line.push(b',');
                line.extend_from_slice(number.format(value).as_bytes());
            }
            line.push(b'\n');
            out.write_all(&line).unwrap();
        });
    });
    group.bench_function("debug_format_230_columns_before", |b| {
        let mut out = std::io::BufWriter::with_capacity(1 << 16, std::io::sink());
        let mut k = 0usize;
        b.iter(|| {
            k = (k + 1) % rows.len();
            write!(out, "{:?}", k as f64 * 0.01).unwrap();
            for value in &rows[k] {
                write!(out, ",{value:?}").unwrap();
            }
            writeln!(out).unwrap();
        });
    });
    group.finish();
}

fn streamed_recorder(c: &mut Criterion) {
    let rows: Vec<Vec<f64>> = (0..64).map(row).collect();
    let names: Vec<String> = (0..COLUMNS)
        .map(|c| format!("component.variable[{c}]"))
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("streamed.csv");
    let mut group = c.benchmark_group("streamed_recorder");
    group.sample_size(10);
    group.throughput(Throughput::Elements(ROWS as u64));
    group.bench_function("10000_rows_x_230_columns_to_a_file", |b| {
        b.iter(|| {
            let mut recorder = CsvRecorder::create(&path).unwrap();
            recorder.write_header(&names).unwrap();
            for k in 0..ROWS {
                recorder
                    .write_row(k as f64 * 0.01, &rows[k % rows.len()])
                    .unwrap();
            }
            recorder.close().unwrap();
        });
    });
    group.finish();
}

criterion_group!(benches, csv_row, streamed_recorder);
criterion_main!(benches);
