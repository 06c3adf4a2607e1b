//! The three-link example's generated dynamics over a short simulated motion: the change of
//! mechanical energy equals the work of the torques and the muscle (the track does none),
//! and the hand stays on the track.

#[path = "../examples/three_link.rs"]
#[allow(dead_code)]
mod example;

use example::three_link_press as model;

#[test]
fn energy_balance_over_a_short_motion() {
    let p = example::params();
    p.validate().unwrap();
    let (q0, qd0) = example::start(&p);
    let u = example::inputs();
    let mut s = (q0, qd0, 0.0);
    for _ in 0..500 {
        s = example::rk4_step(&p, &u, &s, 1e-4);
    }
    let gained = example::energy(&p, &s.0, &s.1) - example::energy(&p, &q0, &qd0);
    let work = s.2;
    assert!(work.abs() > 1.0, "the motion does real work: {work} J");
    assert!(
        (gained - work).abs() <= 1e-6 * work.abs(),
        "ΔE = {gained} J, W = {work} J"
    );
    let drift = model::constraint_residual(&p, &s.0)[0];
    assert!(drift.abs() < 1e-8, "the hand left the track by {drift} m");
}
