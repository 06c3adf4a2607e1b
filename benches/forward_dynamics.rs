//! The generated forward dynamics of the two-link press against a hand-written closed form
//! of the article's (18) solved for θ̈1, in the same run. The closed form lives here only, as
//! the reference the generated code must match in speed.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use liftchain::models::two_link_press as press;
use liftchain::params;

/// (18) with (3) and (4) substituted, solved for θ̈1 by hand: θ̈1 = (τ1 − B)/A, from the
/// sines and cosines of θ1 and θ2 and the rate θ̇1.
fn closed_form_trig(
    p: &press::Params,
    (s1, c1): (f64, f64),
    (s2, c2): (f64, f64),
    w1: f64,
    u: &press::Inputs,
) -> f64 {
    let (c21, s21) = (c2 * c1 + s2 * s1, s2 * c1 - c2 * s1);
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

/// From a consistent state.
fn closed_form(p: &press::Params, q: &press::Coords, qd: &press::Coords, u: &press::Inputs) -> f64 {
    closed_form_trig(p, q[0].sin_cos(), q[1].sin_cos(), qd[0], u)
}

/// From θ1 and θ̇1 alone: cos θ2 from the track, d = l1 cos θ1 + l2 cos θ2, elbow up.
fn closed_form_from_angle(p: &press::Params, theta: f64, omega: f64, u: &press::Inputs) -> f64 {
    let (s1, c1) = theta.sin_cos();
    let c2 = (p.d - p.l1 * c1) / p.l2;
    closed_form_trig(p, (s1, c1), ((1.0 - c2 * c2).sqrt(), c2), omega, u)
}

fn bench(c: &mut Criterion) {
    let p = params::press_params(&params::BENCH_PRESS, &params::SUBJECT).unwrap();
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
    let (_, _, _, from_angle, _) = press::reduced_motion(&p, q[0], qd[0], |_, _| u).unwrap();
    let by_hand_from_angle = closed_form_from_angle(&p, q[0], qd[0], &u);
    assert!((from_angle - by_hand_from_angle).abs() <= 1e-12 * by_hand_from_angle.abs().max(1.0));
    let (rates_alpha, _) = press::reduced_rates(&p, q[0], qd[0], &u).unwrap();
    assert!((rates_alpha - by_hand_from_angle).abs() <= 1e-12 * by_hand_from_angle.abs().max(1.0));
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
    // From the independent angle and rate alone, the simulator's right-hand side. The
    // generated one also returns the state, θ2 included (an inverse cosine the hand-written one skips).
    group.bench_function("hand_written_from_angle", |b| {
        b.iter(|| {
            closed_form_from_angle(
                black_box(&p),
                black_box(q[0]),
                black_box(qd[0]),
                black_box(&u),
            )
        })
    });
    group.bench_function("generated_reduced_motion", |b| {
        b.iter(|| press::reduced_motion(black_box(&p), black_box(q[0]), black_box(qd[0]), |_, _| u))
    });
    group.bench_function("generated_reduced_rates", |b| {
        b.iter(|| {
            press::reduced_rates(
                black_box(&p),
                black_box(q[0]),
                black_box(qd[0]),
                black_box(&u),
            )
        })
    });
    group.bench_function("generated_consistent_state_then_reduced", |b| {
        b.iter(|| {
            let (q, qd) =
                press::consistent_state(black_box(&p), black_box(q[0]), black_box(qd[0])).unwrap();
            press::independent_acceleration(&p, &q, &qd, black_box(&u))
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
