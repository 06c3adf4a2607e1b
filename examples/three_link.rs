//! A three-link press: upper arm, forearm and hand with a wrist joint, the hand's end on the
//! bar's vertical track, and a two-joint muscle (a triceps-long-head-like line from the
//! shoulder girdle to behind the elbow). A command line of its own, from `liftchain::app`:
//!
//! ```sh
//! cargo run --release --example three_link -- simulate --q0-rad=-0.6,1.6,1.5 \
//!     --inputs tau1=45,tau2=-30,f_tri=150 --law wrist-holds --end lockout:theta1,theta2
//! cargo run --example three_link -- equations --format latex
//! cargo run --example three_link -- eval --q-rad=-0.6,1.6,1.5 --qd-rad-s 0,0,0 --inputs tau1=60
//! ```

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

use three_link_press as model;

/// The defaults: illustrative values only (an adult arm with half a 40 kg bar in the hand);
/// the documented, sourced parameters are the two-link press's. `--params FILE.toml` and
/// `--set NAME=VALUE` replace them.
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

/// The wrist's holding torque (N·m per rad, N·m·s per rad): a stand-in for the wrist
/// muscles' co-contraction that keeps the hand at its start angle to the forearm, chosen as
/// if the hand turned about the wrist with the bar in it (i3 = 0.128 kg·m²: a natural period
/// of ~0.3 s, critically damped). Illustrative values, like the defaults. On the track the
/// hand turns about the grip instead, where its inertia is ~4e-4 kg·m² (the bar's mass sits
/// 1 mm from the hand's end): there the damper makes a mode with a time constant of
/// ~0.1 ms, which is what makes the lift stiff (`docs/performance.md`).
pub const WRIST_STIFFNESS: f64 = 50.0;
pub const WRIST_DAMPING: f64 = 5.0;

/// The `--inputs` held constant, but the wrist torque, which adds a spring-damper on the
/// wrist angle φ3 = θ3 − θ2 about its start.
pub fn wrist_holds(base: &[f64], q0: &[f64], _t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
    u.copy_from_slice(base);
    let (phi, phi0, rate) = (q[2] - q[1], q0[2] - q0[1], qd[2] - qd[1]);
    u[2] = base[2] - WRIST_STIFFNESS * (phi - phi0) - WRIST_DAMPING * rate;
}

/// The example's torque laws.
pub const LAWS: [liftchain::app::Law; 1] = [liftchain::app::Law {
    name: "wrist-holds",
    about: "the inputs held constant, the wrist a spring-damper about its start angle",
    inputs: wrist_holds,
    // The damper on the light hand is a fast, heavily damped mode: stiff for DOP853.
    method: liftchain::simulate::Method::Radau5,
}];

fn main() -> std::process::ExitCode {
    liftchain::app::main_with_laws::<model::Model>(params(), &LAWS)
}
