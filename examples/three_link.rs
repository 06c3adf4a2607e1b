//! A three-link press: upper arm, forearm and hand with a wrist joint, the hand's end on the
//! bar's vertical track, and a two-joint muscle (a triceps-long-head-like line from the
//! shoulder girdle to behind the elbow). Prints the derived equations and one simulated step.
//!
//! Run: `cargo run --example three_link`.

liftchain::model! {
    /// Three links and a two-joint muscle; two degrees of freedom (so no reduced form).
    pub mod three_link_press {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
        link forearm { angle: theta2, mass: m2, length: l2, com: lc2, inertia: i2 }
        link hand { angle: theta3, mass: m3, length: l3, com: lc3, inertia: i3 }
        joint shoulder: base -> upper_arm, torque tau1;
        joint elbow: upper_arm -> forearm, torque tau2;
        joint wrist: forearm -> hand, torque tau3;
        muscle triceps_long: base(ox, oy) -> forearm(ia, ib), tension f_tri;
        constraint bar_track: hand.end.x == d, force rx;
    }
}

use liftchain::nalgebra::SVector;
use three_link_press as model;

/// Illustrative values only (an adult arm with half a 40 kg bar in the hand); the
/// documented, sourced parameters are the runtime's.
pub fn params() -> model::Params {
    let (m1, l1, lc1) = (2.0, 0.30, 0.13);
    let (m2, l2, lc2) = (1.2, 0.26, 0.11);
    let (m3, l3, lc3) = (20.4, 0.08, 0.079);
    model::Params {
        g: 9.81,
        m1,
        l1,
        lc1,
        i1: m1 * lc1 * lc1 + 0.013,
        m2,
        l2,
        lc2,
        i2: m2 * lc2 * lc2 + 0.006,
        m3,
        l3,
        lc3,
        i3: m3 * lc3 * lc3 + 0.0004,
        ox: -0.02,
        oy: -0.03,
        ia: -0.025,
        ib: 0.01,
        d: 0.25,
    }
}

/// A start at rest on the track: θ1, θ2 given (upper arm down and out, forearm up), θ3
/// found by the generated Newton solve, from a guess with the hand pointing up.
pub fn start(p: &model::Params) -> (model::Coords, model::Coords) {
    let guess = model::Coords::new(-0.6, 1.6, 1.5);
    let q = model::solve_dependent(p, &guess, [2]).expect("the track is within the hand's reach");
    (q, model::Coords::zeros())
}

/// The state (q, q̇) and the actuator work done so far.
type State = (model::Coords, model::Coords, f64);

fn derivative(p: &model::Params, u: &model::Inputs, s: &State) -> State {
    let (qdd, _) = model::forward_dynamics(p, &s.0, &s.1, u).expect("the state is regular");
    (s.1, qdd, model::actuator_power(p, &s.0, &s.1, u))
}

/// One classical Runge–Kutta step of the generated forward dynamics.
pub fn rk4_step(p: &model::Params, u: &model::Inputs, s: &State, h: f64) -> State {
    let add = |a: &State, k: &State, f: f64| (a.0 + k.0 * f, a.1 + k.1 * f, a.2 + k.2 * f);
    let k1 = derivative(p, u, s);
    let k2 = derivative(p, u, &add(s, &k1, h / 2.0));
    let k3 = derivative(p, u, &add(s, &k2, h / 2.0));
    let k4 = derivative(p, u, &add(s, &k3, h));
    let w = |a: SVector<f64, 3>, b: SVector<f64, 3>, c: SVector<f64, 3>, d: SVector<f64, 3>| {
        (a + b * 2.0 + c * 2.0 + d) * (h / 6.0)
    };
    (
        s.0 + w(k1.0, k2.0, k3.0, k4.0),
        s.1 + w(k1.1, k2.1, k3.1, k4.1),
        s.2 + (k1.2 + 2.0 * k2.2 + 2.0 * k3.2 + k4.2) * h / 6.0,
    )
}

/// Total mechanical energy (J).
pub fn energy(p: &model::Params, q: &model::Coords, qd: &model::Coords) -> f64 {
    model::kinetic_energy(p, q, qd) + model::potential_energy(p, q)
}

/// Pushing torques and a triceps pull.
pub fn inputs() -> model::Inputs {
    model::Inputs {
        tau1: 60.0,
        tau2: -25.0,
        tau3: 14.0,
        f_tri: 150.0,
    }
}

#[allow(dead_code)]
fn main() {
    println!(
        "{} — {} derived equations",
        model::NAME,
        model::EQUATIONS.len()
    );
    for e in model::EQUATIONS {
        println!("  [{} ops, {} shared] {}", e.ops, e.cse_ops, e.text);
    }
    let p = params();
    p.validate().expect("physical parameters");
    let (q, qd) = start(&p);
    let u = inputs();
    let s1 = rk4_step(&p, &u, &(q, qd, 0.0), 1e-3);
    println!(
        "one 1 ms step from rest: q = {:?} rad, q̇ = {:?} rad/s",
        s1.0.as_slice(),
        s1.1.as_slice()
    );
    println!(
        "energy change {:.3e} J, actuator work {:.3e} J",
        energy(&p, &s1.0, &s1.1) - energy(&p, &q, &qd),
        s1.2
    );
}
