//! The shipped example trace, `data/synthetic-bench-trace.csv` — SYNTHETIC, written by
//! `examples/synthetic_trace.rs` from the model (τ2 = 0, τ1 = 1.01 × the simulated failure
//! threshold, ±1 cm/s of noise) — reads as two reps with a sticking region, and `fit` finds
//! the torques that made it.

use liftchain::analysis::thresholds::simulated_failure_threshold;
use liftchain::fit::fit_constant;
use liftchain::models::two_link_press::Model;
use liftchain::params::{BENCH_PRESS, Overrides};
use liftchain::simulate::Options;
use liftchain::trace::{TraceOptions, landmarks, read_trace};

#[test]
fn the_example_trace_reads_and_fits_back_to_what_made_it() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/synthetic-bench-trace.csv");
    let trace = read_trace(&path, &TraceOptions::default()).unwrap();
    assert_eq!(trace.reps.len(), 2);
    for rep in &trace.reps {
        assert!(
            landmarks(&rep.concentric).sticking_min.is_some(),
            "rep {}",
            rep.number
        );
    }
    let (s, p) = Overrides::default().apply(&BENCH_PRESS).unwrap();
    let mg = s.bar_half_mass_kg * p.g;
    let options = Options {
        sample_dt_s: 0.01,
        ..Options::default()
    };
    let truth = 1.01
        * simulated_failure_threshold::<Model>(&p, s.theta1_0_rad, 0.0, &options, 1e-6).unwrap()
        / mg;
    for rep in &trace.reps {
        let f = fit_constant(&p, s.theta1_0_rad, mg, &rep.concentric).unwrap();
        // Within 0.5 % and 0.01: the reported standard errors assume independent residuals,
        // and the integrated height's noise correlates them (docs/cli.md, `fit`).
        assert!(
            (f.tau1_over_mg - truth).abs() < 0.005 * truth,
            "rep {}: {f:?} vs {truth}",
            rep.number
        );
        assert!(f.tau2_ratio.abs() < 0.01, "rep {}: {f:?}", rep.number);
    }
}
