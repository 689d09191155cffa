//! The demo in-process (issue 12 item 2): the 20 ILC trials of `dist/rehab-ilc.ssp` (600 s at
//! 0.01 s), Jacobi, as `scripts/demo` runs them: once with nothing recorded but the ILC summary,
//! once with every row streamed to a CSV. Extraction and loading are outside the measurement.
//! `wall/...` samples are the run's own wall time; `cpu/...` samples the CPU time (user + system)
//! of the process during the run (the FMUs run on the bench's thread, the CSV is formatted on the
//! recorder's writer thread), the steadier number on a shared machine.
//! Skipped when `dist/` is not built.
//!
//!     scripts/build-fmus && cargo bench -p cosim --bench demo

use cosim::results::CsvRecorder;
use cosim::simulation::{IlcObserver, Observer, RunOptions, Simulation, Stop};
use criterion::{Criterion, criterion_group, criterion_main};
use ssp::SystemFile;

fn demo(c: &mut Criterion) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../dist/rehab-ilc.ssp");
    if !path.is_file() {
        eprintln!(
            "SKIPPED: {} is not built (scripts/build-fmus)",
            path.display()
        );
        return;
    }
    let file = SystemFile::open(&path).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("rehab-ilc.csv");
    let mut group = c.benchmark_group("demo");
    group.sample_size(10);
    for (clock, streamed) in [("cpu", false), ("cpu", true), ("wall", true)] {
        let name = if streamed {
            format!("{clock}/20_trials_csv_streamed")
        } else {
            format!("{clock}/20_trials_ilc_summary_only")
        };
        group.bench_function(name, |b| {
            b.iter_custom(|iterations| {
                let mut total = std::time::Duration::ZERO;
                for _ in 0..iterations {
                    let mut simulation = Simulation::new(&file, RunOptions::default()).unwrap();
                    let mut ilc = IlcObserver::new();
                    let cpu = cpu_time::ProcessTime::now();
                    let outcome = if streamed {
                        let mut recorder = CsvRecorder::create(&csv).unwrap();
                        simulation.run_with(&mut [&mut ilc as &mut dyn Observer, &mut recorder])
                    } else {
                        simulation.run_with(&mut [&mut ilc as &mut dyn Observer])
                    };
                    let cpu = cpu.elapsed();
                    assert!(matches!(outcome.stop, Stop::Finished), "{:?}", outcome.stop);
                    assert_eq!(ilc.summary().map(|s| s.trials.len()), Some(20));
                    total += if clock == "cpu" {
                        cpu
                    } else {
                        outcome.wall_time
                    };
                }
                total
            })
        });
    }
    group.finish();
}

criterion_group!(benches, demo);
criterion_main!(benches);
