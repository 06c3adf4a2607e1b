//! The generated forward dynamics of the two-link press against a hand-written closed form
//! of the article's (18) solved for θ̈1, in the same run. The closed form lives here only, as
//! the reference the generated code must match in speed.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use liftchain::models::two_link_press as press;
use liftchain::parameters;

/// (18) with (3) and (4) substituted, solved for θ̈1 by hand: θ̈1 = (τ1 − B)/A.
fn closed_form(p: &press::Params, q: &press::Coords, qd: &press::Coords, u: &press::Inputs) -> f64 {
    let (s1, c1) = q[0].sin_cos();
    let (s2, c2) = q[1].sin_cos();
    let (s21, c21) = (q[1] - q[0]).sin_cos();
    let w1 = qd[0];
    let r = p.l1 * s1 / (p.l2 * s2);
    let w2 = -r * w1;
    // θ̈2 = −r θ̈1 + h, from (4).
    let h = -(p.l1 * c1 / (p.l2 * s2)) * w1 * w1 - r * r * c2 / s2 * w1 * w1;
    let a = p.i1 + p.m2 * p.l1 * p.l1 - 2.0 * r * p.m2 * p.l1 * p.lc2 * c21 + r * r * p.i2;
    let b = u.tau2 * (1.0 + r)
        + p.g * (p.m1 * p.lc1 + p.m2 * p.l1) * c1
        + p.m2 * p.l1 * p.lc2 * (h * c21 - w2 * w2 * s21)
        - r * (p.m2 * p.g * p.lc2 * c2 + p.i2 * h + p.m2 * p.lc2 * p.l1 * w1 * w1 * s21);
    (u.tau1 - b) / a
}

fn bench(c: &mut Criterion) {
    let p = parameters::press_params(&parameters::BENCH_PRESS, &parameters::SUBJECT).unwrap();
    let (q, qd) = press::consistent_state(&p, -0.6, 1.2).unwrap();
    let u = press::Inputs {
        tau1: 180.0,
        tau2: -90.0,
    };
    let generated = press::independent_acceleration(&p, &q, &qd, &u);
    let by_hand = closed_form(&p, &q, &qd, &u);
    assert!(
        (generated - by_hand).abs() <= 1e-12 * by_hand.abs().max(1.0),
        "{generated} vs {by_hand}"
    );
    let mut group = c.benchmark_group("forward_dynamics");
    group.bench_function("hand_written_closed_form", |b| {
        b.iter(|| closed_form(black_box(&p), black_box(&q), black_box(&qd), black_box(&u)))
    });
    group.bench_function("generated_reduced", |b| {
        b.iter(|| {
            press::independent_acceleration(
                black_box(&p),
                black_box(&q),
                black_box(&qd),
                black_box(&u),
            )
        })
    });
    group.bench_function("generated_kkt", |b| {
        b.iter(|| {
            press::forward_dynamics(black_box(&p), black_box(&q), black_box(&qd), black_box(&u))
        })
    });
    group.finish();
}

// No HTML plots: criterion draws them with plotters, whose fonts this workspace embeds only
// for its own figures.
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = bench
}
criterion_main!(benches);
