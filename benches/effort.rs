//! Full-effort lifts: one bench-press lift under the capacity law beside a constant-torque
//! lift of the same duration (0.51 s), with activation held and rising from rest; a Hill
//! lift with rigid and with elastic tendons (by Radau5, as `Effort::lift` takes them); and
//! `max-lift`'s bisection for the capacity and constant laws.

use std::hint::black_box;

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, criterion_group, criterion_main};
use liftchain::actuation::{Activation, Constant, torques};
use liftchain::capacity::Press;
use liftchain::effort::{Effort, LawKind, max_lift};
use liftchain::models::two_link_press::{Model, Params};
use liftchain::params::{BENCH_PRESS, OVERHEAD_PRESS, Overrides, Scenario};
use liftchain::simulate::{Options, simulate};

fn effort(law: LawKind, activation: Activation) -> Effort {
    Effort {
        press: Press::Bench,
        law,
        activation,
        strength: [1.0, 1.0],
        rows: None,
    }
}

/// One full-effort lift of the scenario at the default options, its steps printed, benched.
fn bench_lift(
    group: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    e: &Effort,
    (s, p): (&Scenario, &Params),
) {
    let options = Options::default();
    let run = e.lift(s, p, &options).unwrap().lift;
    eprintln!(
        "{name}: {:.3} s, {} steps, {} evaluations",
        run.duration_s(),
        run.steps,
        run.evaluations
    );
    group.bench_function(name, |b| {
        b.iter(|| e.lift(black_box(s), p, &options).unwrap())
    });
}

fn bench(c: &mut Criterion) {
    let options = Options::default();
    let mut group = c.benchmark_group("effort");
    // The constant-torque lift of benches/lifts.rs: 0.4 Mg, τ2 = 0, at the article's 50 kg.
    let (s, p) = Overrides::default().apply(&BENCH_PRESS).unwrap();
    let constant = Constant(torques::<Model>(0.4 * s.bar_half_mass_kg * p.g, 0.0));
    let run = simulate::<Model, _>(&p, s.theta1_0_rad, &constant, &options).unwrap();
    eprintln!(
        "constant 0.4 Mg: {:.3} s, {} steps, {} evaluations",
        run.duration_s(),
        run.steps,
        run.evaluations
    );
    group.bench_function("lift_constant_0.4mg", |b| {
        b.iter(|| simulate::<Model, _>(black_box(&p), s.theta1_0_rad, &constant, &options).unwrap())
    });
    // The capacity law at 30 kg, which takes as long.
    let (s30, p30) = Overrides {
        bar_half_mass_kg: Some(30.0),
        ..Overrides::default()
    }
    .apply(&BENCH_PRESS)
    .unwrap();
    for (name, activation) in [
        ("lift_capacity_30kg_held", Activation::Held(1.0)),
        (
            "lift_capacity_30kg_from_rest",
            Activation::at_level(1.0, true),
        ),
    ] {
        bench_lift(
            &mut group,
            name,
            &effort(LawKind::Capacity, activation),
            (&s30, &p30),
        );
    }
    // The Hill press with rigid and with elastic tendons: the strong-shoulder lift of
    // tests/effort/hill.rs (shoulder muscles at 3 F₀, from rest, half a kilogram overhead),
    // which fails after ~0.34 s (the source's muscles cannot start the press).
    let (s_oh, p_oh) = Overrides {
        bar_half_mass_kg: Some(0.5),
        ..Overrides::default()
    }
    .apply(&OVERHEAD_PRESS)
    .unwrap();
    let rising = Activation::at_level(1.0, true);
    // The elastic tendons' lift is Radau5's (`Effort::lift` takes it for them).
    for (name, law) in [
        ("lift_hill_rigid", LawKind::Hill),
        ("lift_hill_elastic_radau5", LawKind::HillElastic),
    ] {
        let e = Effort {
            press: Press::Overhead,
            strength: [3.0, 1.0],
            ..effort(law, rising)
        };
        bench_lift(&mut group, name, &e, (&s_oh, &p_oh));
    }
    group.sample_size(20);
    for (name, law, activation) in [
        (
            "max_lift_capacity_from_rest",
            LawKind::Capacity,
            Activation::at_level(1.0, true),
        ),
        (
            "max_lift_constant",
            LawKind::Constant,
            Activation::Held(1.0),
        ),
    ] {
        let e = effort(law, activation);
        // As the command line runs it: 5 ms samples.
        let lift_at = |s: &_, p: &_| e.lift(s, p, &options).map(|x| x.lift);
        let m = max_lift(&BENCH_PRESS, &Overrides::default(), lift_at).unwrap();
        eprintln!("{name}: {:.3} kg", m.bar_half_mass_kg);
        group.bench_function(name, |b| {
            b.iter(|| max_lift(black_box(&BENCH_PRESS), &Overrides::default(), lift_at).unwrap())
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = bench
}
criterion_main!(benches);
