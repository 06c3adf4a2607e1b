//! The runtime's heavy paths: one simulated bench-press lift to its end, the failure and
//! sticking thresholds, and a 100 × 100 statics grid (100 grips, 100 heights each).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use liftchain::actuation::{Constant, torques};
use liftchain::analysis::statics;
use liftchain::analysis::thresholds::simulated_failure_threshold;
use liftchain::analysis::work_energy::WorkEnergy;
use liftchain::models::two_link_press::Model;
use liftchain::params::{BENCH_PRESS, Overrides};
use liftchain::simulate::{self, Method, Options, Setup, simulate_chain, start_on_constraints};

#[path = "../examples/three_link.rs"]
#[allow(dead_code)]
mod example;
use example::three_link_press as three;

fn bench(c: &mut Criterion) {
    let (s, p) = Overrides::default().apply(&BENCH_PRESS).unwrap();
    let theta0 = s.theta1_0_rad;
    let mg = s.bar_half_mass_kg * p.g;
    let lift = WorkEnergy::<Model>::new(&p, theta0).unwrap();
    let mut group = c.benchmark_group("lift");
    // A strong lift (0.4 Mg, τ2 = 0) and the article's near-maximal one (τ2 = −τ1/2, just
    // above the failure threshold: 3.7 s through a long sticking region).
    let near = lift.failure_threshold(-0.5).unwrap() * 1.001;
    let loose = Options {
        rtol: 1e-10,
        atol: 1e-10,
        ..Options::default()
    };
    for (name, tau, k, options) in [
        ("simulate_0.4mg_tau2_0", 0.4 * mg, 0.0, Options::default()),
        (
            "simulate_near_failure_tau2_half",
            near,
            -0.5,
            Options::default(),
        ),
        ("simulate_0.4mg_tau2_0_rtol_1e-10", 0.4 * mg, 0.0, loose),
    ] {
        let law = Constant(torques::<Model>(tau, k));
        let run = simulate::simulate::<Model, _>(&p, theta0, &law, &options).unwrap();
        assert!(run.completed());
        eprintln!(
            "{name}: {} steps, {} evaluations",
            run.steps, run.evaluations
        );
        group.bench_function(name, |b| {
            b.iter(|| {
                simulate::simulate::<Model, _>(black_box(&p), theta0, &law, &options).unwrap()
            })
        });
        // The same lift by the exact route (quadrature of the work–energy balance), which
        // reads no tolerance.
        if options != Options::default() {
            continue;
        }
        let exact = lift.lift(&law.0, &options).unwrap();
        assert_eq!(exact.samples.len(), run.samples.len());
        eprintln!(
            "{name}, exact: {} panels, {} evaluations",
            exact.steps, exact.evaluations
        );
        group.bench_function(name.replace("simulate", "exact"), |b| {
            b.iter(|| lift.lift(black_box(&law.0), &options).unwrap())
        });
    }
    group.bench_function("failure_threshold_exact_tau2_0", |b| {
        b.iter(|| lift.failure_threshold(black_box(0.0)).unwrap())
    });
    group.bench_function("failure_threshold_exact_tau2_half", |b| {
        b.iter(|| lift.failure_threshold(black_box(-0.5)).unwrap())
    });
    group.sample_size(10);
    group.bench_function("sticking_threshold_exact_tau2_0", |b| {
        b.iter(|| lift.sticking_threshold(black_box(0.0)).unwrap())
    });
    for (name, k) in [
        ("failure_threshold_simulated_tau2_0", 0.0),
        ("failure_threshold_simulated_tau2_half", -0.5),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                simulated_failure_threshold::<Model>(
                    &p,
                    theta0,
                    black_box(k),
                    &Options::default(),
                    1e-8,
                )
                .unwrap()
            })
        });
    }
    let at_d = |d: f64| {
        Overrides::default()
            .with_d(d)
            .apply(&BENCH_PRESS)
            .map(|(_, p)| p)
    };
    group.bench_function("critical_grip_tau2_0", |b| {
        b.iter(|| {
            statics::critical_grip::<Model, _>(at_d, theta0, black_box(0.0), (0.05, 0.5)).unwrap()
        })
    });
    // The same strong lift on the general path (KKT dynamics, coordinate partitioning),
    // and the three-link example's press to elbow lockout.
    let general = Setup::lockout::<Model>(0, 1).unwrap();
    let law = Constant(torques::<Model>(0.4 * mg, 0.0));
    let q0 = [theta0, 1.5];
    let run = simulate_chain::<Model, _>(&p, &q0, &law, &general).unwrap();
    assert!(run.completed());
    eprintln!(
        "general path: {} steps, {} evaluations",
        run.steps, run.evaluations
    );
    group.bench_function("simulate_general_0.4mg_tau2_0", |b| {
        b.iter(|| simulate_chain::<Model, _>(black_box(&p), &q0, &law, &general).unwrap())
    });
    let p3 = example::params();
    let (q3, _) = start_on_constraints::<three::Model>(&p3, &[-0.6, 1.6, 1.5], None).unwrap();
    let base = [45.0, -30.0, 0.0, 150.0];
    let law3 = |t: f64, q: &[f64], qd: &[f64], u: &mut [f64]| {
        example::wrist_holds(&base, &q3, t, q, qd, u)
    };
    // The wrist's damper on the light hand is stiff: the implicit Radau5 (the example's
    // choice for this law) beside the explicit DOP853, at the press's tolerance, and Radau5
    // at 1e-9, the loosest at which the lift's energy balance stays within 1e-8 of the work.
    for (method, rtol) in [
        (Method::Radau5, None),
        (Method::Radau5, Some(1e-9)),
        (Method::Dop853, None),
    ] {
        let mut lockout = Setup::lockout::<three::Model>(0, 1).unwrap();
        lockout.options.method = method;
        if let Some(tol) = rtol {
            (lockout.options.rtol, lockout.options.atol) = (tol, tol);
        }
        let run = simulate_chain::<three::Model, _>(&p3, &q3, &law3, &lockout).unwrap();
        assert!(run.completed());
        eprintln!(
            "three links, {method:?}, rtol {:e}: {} steps, {} evaluations, {:.3} s",
            lockout.options.rtol,
            run.steps,
            run.evaluations,
            run.duration_s()
        );
        let tol = rtol.map_or(String::new(), |t| format!("_rtol_{t:e}"));
        let name = format!("simulate_three_link_to_lockout_{method:?}{tol}").to_lowercase();
        group.bench_function(&name, |b| {
            b.iter(|| {
                simulate_chain::<three::Model, _>(black_box(&p3), &q3, &law3, &lockout).unwrap()
            })
        });
    }
    group.finish();

    let grips: Vec<_> = (0..100)
        .map(|i| {
            let d = 0.15 + 0.25 * i as f64 / 99.0;
            Overrides {
                d: Some(d),
                ..Overrides::default()
            }
            .apply(&BENCH_PRESS)
            .unwrap()
            .1
        })
        .collect();
    c.bench_function("statics_grid_100x100", |b| {
        b.iter(|| {
            grips
                .iter()
                .map(|p| {
                    statics::curve::<Model>(black_box(p), theta0, -0.5, 100)
                        .unwrap()
                        .len()
                })
                .sum::<usize>()
        })
    });
}

// No HTML plots: criterion draws them with plotters, whose fonts this workspace embeds only
// for its own figures.
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = bench
}
criterion_main!(benches);
