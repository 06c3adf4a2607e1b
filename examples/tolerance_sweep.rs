//! How the simulator's tolerance buys agreement with the exact work–energy curve: for
//! rtol = atol from 1e-13 to 1e-9, the worst bar-velocity error over four bench-press lifts
//! (τ2 = 0 and −τ1/2, each at 1.0005 and 1.2 × the exact failure threshold), relative to
//! the local velocity where it exceeds 1 % of the peak and to the peak below, the steps
//! taken, and the simulated failure threshold's error. Run with
//! `cargo run --release --example tolerance_sweep`.

use liftchain::actuation::{Constant, torques};
use liftchain::analysis::thresholds::simulated_failure_threshold;
use liftchain::analysis::work_energy::WorkEnergy;
use liftchain::models::two_link_press::Model;
use liftchain::params::{BENCH_PRESS, Overrides};
use liftchain::simulate::{self, Options};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (scenario, p) = Overrides::default().apply(&BENCH_PRESS)?;
    let theta0 = scenario.theta1_0_rad;
    let exact = WorkEnergy::<Model>::new(&p, theta0)?;
    println!(
        "| rtol = atol | worst velocity error | steps | failure threshold error (τ2 = 0, −τ1/2) |"
    );
    println!("|---|---|---|---|");
    for tol in [1e-13, 1e-12, 1e-11, 1e-10, 1e-9] {
        let options = Options {
            rtol: tol,
            atol: tol,
            ..Options::default()
        };
        let (mut worst, mut steps, mut thresholds) = (0.0_f64, 0, Vec::new());
        for k in [0.0, -0.5] {
            let failure = exact.failure_threshold(k)?;
            for tau in [failure * 1.0005, failure * 1.2] {
                let law = Constant(torques::<Model>(tau, k));
                let lift = simulate::simulate::<Model, _>(&p, theta0, &law, &options)?;
                steps += lift.steps;
                let peak = lift.samples.iter().map(|s| s.v_mps).fold(0.0, f64::max);
                for s in &lift.samples {
                    let e = exact
                        .at(s.theta_rad, tau, k)?
                        .ok_or("the exact lift stopped")?;
                    let scale = if e.v > 0.01 * peak { e.v } else { peak };
                    worst = worst.max((s.v_mps - e.v).abs() / scale);
                }
            }
            let simulated = simulated_failure_threshold::<Model>(&p, theta0, k, &options, 1e-8)?;
            thresholds.push(format!("{:.1e}", (simulated - failure).abs() / failure));
        }
        println!(
            "| {tol:.0e} | {worst:.1e} | {steps} | {} |",
            thresholds.join(", ")
        );
    }
    Ok(())
}
