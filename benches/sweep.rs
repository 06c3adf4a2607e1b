//! Sweeps: 10,000 lifts and 200 lifters' thresholds of a drawn population (body mass,
//! stature, grip, torque ratio, and τ1 for the lifts), and 50 lifters' heaviest bars under
//! the capacity law (shoulder strength drawn), on one thread and on two, written to a sink;
//! criterion's throughput is lifters per second.

use std::hint::black_box;
use std::sync::atomic::AtomicBool;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use liftchain::actuation::Activation;
use liftchain::capacity::Press;
use liftchain::params::BENCH_PRESS;
use liftchain::sweep::{self, Dimension, Law, Population, Summary, What};

fn population(law: Law, tau1: bool, draws: u64) -> Population {
    let d = |s: &str| s.parse().unwrap();
    Population {
        scenario: BENCH_PRESS,
        press: Press::Bench,
        law,
        body_mass_kg: d("normal(80, 12.6)"),
        stature_m: d("normal(1.80, 0.0724)"),
        d_m: d("uniform(0.15, 0.35)"),
        tau2_ratio: d("uniform(-0.5, 0)"),
        bar_half_mass_kg: d("50"),
        tau1_nm: tau1.then(|| d("uniform(150, 300)")),
        shoulder_strength: d("uniform(0.7, 1.3)"),
        elbow_strength: Dimension::Fixed(1.0),
        draws,
        seed: 3,
    }
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    for (name, what, p) in [
        (
            "lifts_10000",
            What::Lifts,
            population(Law::Torques, true, 10_000),
        ),
        (
            "thresholds_200",
            What::Thresholds,
            population(Law::Torques, false, 200),
        ),
        // The capacity law's heaviest bar of 50 lifters, activation from rest.
        (
            "capacity_max_bar_50",
            What::Thresholds,
            population(Law::Capacity(Activation::at_level(1.0, true)), false, 50),
        ),
    ] {
        group.throughput(Throughput::Elements(p.draws));
        for threads in [1, 2] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            group.bench_function(format!("{name}_threads_{threads}"), |b| {
                b.iter(|| {
                    let mut summary = Summary::new(&p, what);
                    pool.install(|| {
                        sweep::run(
                            black_box(&p),
                            what,
                            0..p.draws,
                            std::io::sink(),
                            &AtomicBool::new(false),
                            &mut summary,
                            |_| {},
                        )
                        .unwrap()
                        .unwrap()
                    })
                })
            });
        }
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = bench
}
criterion_main!(benches);
