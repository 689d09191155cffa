//! The demo in-process (issue 12 item 2): the 20 ILC trials of `dist/rehab-ilc.ssp` (600 s at
//! 0.01 s), Jacobi, as `scripts/demo` runs them: once with nothing recorded but the ILC summary,
//! once with every row streamed to a CSV. Extraction and loading are outside the measurement
//! (each sample is the run's own wall time). Skipped when `dist/` is not built.
//!
//!     scripts/build-fmus && cargo bench -p pamsim --bench demo

use criterion::{Criterion, criterion_group, criterion_main};
use pamsim::results::CsvRecorder;
use pamsim::simulation::{IlcObserver, Observer, RunOptions, Simulation, Stop};
use pamsim::system::SystemFile;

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
    for streamed in [false, true] {
        let name = if streamed {
            "20_trials_csv_streamed"
        } else {
            "20_trials_ilc_summary_only"
        };
        group.bench_function(name, |b| {
            b.iter_custom(|iterations| {
                let mut total = std::time::Duration::ZERO;
                for _ in 0..iterations {
                    let mut simulation = Simulation::new(&file, RunOptions::default()).unwrap();
                    let mut ilc = IlcObserver::new();
                    let outcome = if streamed {
                        let mut recorder = CsvRecorder::create(&csv).unwrap();
                        simulation.run_with(&mut [&mut ilc as &mut dyn Observer, &mut recorder])
                    } else {
                        simulation.run_with(&mut [&mut ilc as &mut dyn Observer])
                    };
                    assert!(matches!(outcome.stop, Stop::Finished), "{:?}", outcome.stop);
                    assert_eq!(ilc.summary().map(|s| s.trials.len()), Some(20));
                    total += outcome.wall_time;
                }
                total
            })
        });
    }
    group.finish();
}

criterion_group!(benches, demo);
criterion_main!(benches);
