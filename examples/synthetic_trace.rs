//! Writes `data/synthetic-bench-trace.csv`: a SYNTHETIC bar-velocity trace, made by the model,
//! not measured. Two bench-press reps of the article's scenario (50 kg half bar, d = 25 cm)
//! with constant torques τ2 = 0 and τ1 = 1.01 × the simulated failure threshold, each
//! after a second at rest, sampled at 100 Hz in ms and m/s, with ±1 cm/s of uniform noise
//! (seed 2026). For the docs and tests of `trace`, `compare` and `fit`; never data of a lifter.
//!
//! `cargo run --release --example synthetic_trace > data/synthetic-bench-trace.csv`

use liftchain::actuation::{Constant, torques};
use liftchain::analysis::thresholds::simulated_failure_threshold;
use liftchain::models::two_link_press::Model;
use liftchain::params::{BENCH_PRESS, Overrides};
use liftchain::simulate::{Options, simulate};

fn main() {
    let (s, p) = Overrides::default()
        .apply(&BENCH_PRESS)
        .expect("the article's scenario");
    let options = Options {
        sample_dt_s: 0.01,
        ..Options::default()
    };
    let threshold = simulated_failure_threshold::<Model>(&p, s.theta1_0_rad, 0.0, &options, 1e-6)
        .expect("the threshold");
    let law = Constant(torques::<Model>(1.01 * threshold, 0.0));
    let lift = simulate::<Model, _>(&p, s.theta1_0_rad, &law, &options).expect("the lift");
    let mut rng = fastrand::Rng::with_seed(2026);
    let mut noise = || (rng.f64() * 2.0 - 1.0) * 0.01;
    println!("time_ms,velocity_mps");
    let mut t = 0.0;
    for _ in 0..2 {
        for _ in 0..100 {
            println!("{:.0},{:.4}", 1000.0 * t, noise());
            t += 0.01;
        }
        let start = t;
        for x in lift.samples.iter().filter(|x| x.t_s < lift.duration_s()) {
            println!("{:.0},{:.4}", 1000.0 * (start + x.t_s), x.v_mps + noise());
        }
        t = start + (lift.duration_s() / 0.01).ceil() * 0.01;
    }
    for _ in 0..100 {
        println!("{:.0},{:.4}", 1000.0 * t, noise());
        t += 0.01;
    }
    eprintln!(
        "τ1 = {:.5} Mg ({:.2} N·m), τ2 = 0; each rep {:.3} s",
        1.01 * threshold / (s.bar_half_mass_kg * p.g),
        1.01 * threshold,
        lift.duration_s()
    );
}
