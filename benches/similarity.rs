//! Measured-lift analysis: cDTW of two 101-sample regions, the 1000-shuffle permutation test
//! over three regions, and the constant-torque fit of the shipped synthetic rep.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use liftchain::fit::fit_constant;
use liftchain::params::{BENCH_PRESS, Overrides};
use liftchain::similarity::{cdtw, permutation_test};
use liftchain::trace::{TraceOptions, read_trace};

fn bench(c: &mut Criterion) {
    let a: Vec<f64> = (0..101).map(|k| (k as f64 / 100.0 * 3.0).sin()).collect();
    let b: Vec<f64> = (0..101)
        .map(|k| (k as f64 / 100.0 * 3.2).sin() * 0.9)
        .collect();
    c.bench_function("cdtw_101_band_20", |bench| {
        bench.iter(|| cdtw(black_box(&a), black_box(&b), 20))
    });
    let mut group = c.benchmark_group("similarity");
    group.sample_size(10);
    group.bench_function("permutation_1000_shuffles_3_regions", |bench| {
        bench.iter(|| {
            (0..3u64)
                .map(|seed| permutation_test(black_box(&a), &b, 20, 1000, seed).at_least)
                .sum::<usize>()
        })
    });
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/synthetic-bench-trace.csv");
    let trace = read_trace(&path, &TraceOptions::default()).unwrap();
    let (s, p) = Overrides::default().apply(&BENCH_PRESS).unwrap();
    let mg = s.bar_half_mass_kg * p.g;
    group.bench_function("fit_constant_synthetic_rep", |bench| {
        bench.iter(|| {
            fit_constant(black_box(&p), s.theta1_0_rad, mg, &trace.reps[0].concentric).unwrap()
        })
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = bench
}
criterion_main!(benches);
