//! The joint-capacity law on the article's press: the torques it writes follow the curves
//! with the article's signs, its lifts balance energy and work, the bar leaves its support
//! when the joints first lift it, and the maximal load is a true boundary that no stronger
//! joint lowers.

use liftchain::actuation::{ACTIVATION_TIME_CONSTANT_S, Activation, TorqueLaw};
use liftchain::capacity::{
    ACTIVE_REACH_SIGMAS, Capacity, CapacityFile, GYMNAST_ELBOW_EXTENSION,
    GYMNAST_SHOULDER_HORIZONTAL_ADDUCTION, Press, uncovered,
};
use liftchain::effort::{Effort, EffortError, LawKind, max_lift};
use liftchain::models::two_link_press::{Model, Params};
use liftchain::params::{BENCH_PRESS, OVERHEAD_PRESS, Overrides, Scenario};
use liftchain::simulate::{Options, Setup, SimulationError, simulate, simulate_chain};
use liftchain::{ChainModel, OneDofModel};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

fn at(base: &Scenario, kg: f64) -> (Scenario, Params) {
    Overrides {
        bar_half_mass_kg: Some(kg),
        ..Overrides::default()
    }
    .apply(base)
    .unwrap()
}

fn effort(press: Press, activation: Activation, strength: [f64; 2]) -> Effort {
    Effort {
        press,
        law: LawKind::Capacity,
        activation,
        strength,
        rows: None,
    }
}

/// Half bar (kg) of the maximal lift.
fn max_kg(base: &Scenario, e: &Effort, options: &Options) -> f64 {
    max_lift(base, &Overrides::default(), |s, p| {
        e.lift(s, p, options).map(|x| x.lift)
    })
    .unwrap()
    .bar_half_mass_kg
}

#[test]
fn the_law_writes_each_joints_capacity_with_the_articles_signs() {
    let law = Capacity::press(Press::Bench, Activation::Held(0.8), [1.0, 1.0]).unwrap();
    // Upper arm level with the shoulder (horizontal abduction 90°), elbow flexed 100°.
    let (theta1, flexion) = (0.0, 100f64.to_radians());
    let q = [theta1, theta1 + flexion];
    let mut u = [0.0; 2];
    // Both joints still: the isometric capacity, written out from the source's definitions.
    law.inputs(0.0, &q, &[0.0, 0.0], &mut u);
    let sh = GYMNAST_SHOULDER_HORIZONTAL_ADDUCTION;
    let gauss = |phi: f64, opt: f64, w: f64| (-(phi - opt).powi(2) / (2.0 * w * w)).exp();
    let shoulder =
        sh.tau_max_nm * 0.8 * gauss(std::f64::consts::FRAC_PI_2, sh.angle_opt_rad, sh.width_rad);
    // π/2 is a hair below the printed 1.5708 where the passive torque starts: none.
    assert!(
        (u[0] - shoulder).abs() < 1e-9 * shoulder,
        "{} vs {shoulder}",
        u[0]
    );
    let el = GYMNAST_ELBOW_EXTENSION;
    let elbow = el.tau_max_nm * 0.8 * gauss(flexion, el.angle_opt_rad, el.width_rad);
    assert!(
        u[1] < 0.0,
        "the elbow's capacity is an extensor torque, τ2 < 0"
    );
    assert!(
        (u[1] + elbow).abs() < 1e-12 * elbow,
        "{} vs {}",
        u[1],
        -elbow
    );
    // Moving with the torque (the arm rising, the elbow extending) is concentric: weaker.
    // Against it, eccentric: stronger.
    let mut moving = [0.0; 2];
    law.inputs(0.0, &q, &[2.0, 2.0 - 3.0], &mut moving);
    assert!(moving[0] < u[0] && moving[1] > u[1], "{moving:?} vs {u:?}");
    law.inputs(0.0, &q, &[-2.0, -2.0 + 3.0], &mut moving);
    assert!(moving[0] > u[0] && moving[1] < u[1], "{moving:?} vs {u:?}");
    // Past ω_max concentric, only the passive torque is left (none here).
    law.inputs(0.0, &q, &[sh.omega_max_rad_s * 1.01, 0.0], &mut moving);
    assert!(moving[0].abs() < 1e-3, "{}", moving[0]);
}

/// The passive curve as docs/parameters.md writes it, on its own.
fn passive(phi: f64, zero: f64, one: f64) -> f64 {
    let (c, x) = (4.335_336_800_382_286f64, (phi - zero) / (one - zero));
    if x <= 0.0 {
        0.0
    } else if x >= 1.0 {
        1.0
    } else {
        ((c * x).exp() - c * x - 1.0) / (c.exp() - c - 1.0)
    }
}

#[test]
fn a_passive_curve_rises_either_way_round() {
    // Shoulder flexion's passive torque rises as φ falls past its zero angle (its one-norm
    // angle lies below it), elbow extension's as φ rises: at no activation the capacity is
    // the passive torque alone, the same curve read from each side.
    for row in [
        liftchain::capacity::GYMNAST_SHOULDER_FLEXION,
        GYMNAST_ELBOW_EXTENSION,
    ] {
        let c = row.curves().unwrap();
        let (zero, one) = (row.passive_zero_rad, row.passive_one_rad);
        for x in [0.1, 0.5, 0.9, 1.3] {
            let phi = zero + x * (one - zero);
            let want = row.tau_max_nm * passive(phi, zero, one);
            let got = row.torque(&c, phi, 0.0, 0.0);
            assert!(
                (got - want).abs() <= 1e-12 * row.tau_max_nm && got > 0.0,
                "{} at x = {x}: {got} vs {want}",
                row.source
            );
        }
        // On the zero angle's other side: none.
        assert_eq!(row.torque(&c, zero - 0.2 * (one - zero), 0.0, 0.0), 0.0);
    }
}

#[test]
fn each_press_maps_its_shoulder_angle_its_own_way() {
    // θ1 = −0.3 rad, the elbow flexed 2.3 rad: the bench's shoulder at 90° + 17.2° of
    // horizontal abduction (its passive torque rising), the overhead press's at 90° − 17.2°
    // of flexion; the elbow past where its extensors' passive torque starts (120°).
    let q = [-0.3, -0.3 + 2.3];
    let gauss = |phi: f64, opt: f64, w: f64| (-(phi - opt).powi(2) / (2.0 * w * w)).exp();
    let el = GYMNAST_ELBOW_EXTENSION;
    let elbow = el.tau_max_nm
        * (gauss(2.3, el.angle_opt_rad, el.width_rad)
            + passive(2.3, el.passive_zero_rad, el.passive_one_rad));
    for (press, row, phi) in [
        (
            Press::Bench,
            GYMNAST_SHOULDER_HORIZONTAL_ADDUCTION,
            std::f64::consts::FRAC_PI_2 + 0.3,
        ),
        (
            Press::Overhead,
            liftchain::capacity::GYMNAST_SHOULDER_FLEXION,
            std::f64::consts::FRAC_PI_2 - 0.3,
        ),
    ] {
        let law = Capacity::press(press, Activation::Held(1.0), [1.0, 1.0]).unwrap();
        let mut u = [0.0; 2];
        law.inputs(0.0, &q, &[0.0, 0.0], &mut u);
        let shoulder = row.tau_max_nm
            * (gauss(phi, row.angle_opt_rad, row.width_rad)
                + passive(phi, row.passive_zero_rad, row.passive_one_rad));
        assert!(
            (u[0] - shoulder).abs() < 1e-9 * shoulder,
            "{press:?}: {} vs {shoulder}",
            u[0]
        );
        assert!(
            (u[1] + elbow).abs() < 1e-9 * elbow,
            "{press:?}: {} vs {}",
            u[1],
            -elbow
        );
    }
    // The bench's shoulder has a passive share here, the overhead's none: the two differ.
    let sh = GYMNAST_SHOULDER_HORIZONTAL_ADDUCTION;
    let phi = std::f64::consts::FRAC_PI_2 + 0.3;
    assert!(passive(phi, sh.passive_zero_rad, sh.passive_one_rad) > 0.05);
}

#[test]
fn bad_parameters_are_named() {
    let bench = Capacity::press(Press::Bench, Activation::Held(1.0), [1.0, 1.0]).unwrap();
    let mut joints: Vec<_> = bench.joints().cloned().collect();
    joints[0].capacity.tau_max_nm = 0.0;
    let e = Capacity::new::<Model>(joints.clone(), Activation::Held(1.0)).unwrap_err();
    assert!(
        e.to_string()
            .contains("tau_max_nm must be a positive number of N·m, not 0"),
        "{e}"
    );
    joints[0].capacity.tau_max_nm = 100.0;
    joints[1].capacity.omega_max_rad_s = -1.0;
    let e = Capacity::new::<Model>(joints.clone(), Activation::Held(1.0)).unwrap_err();
    assert!(
        e.to_string()
            .contains("omega_max_rad_s must be a positive number"),
        "{e}"
    );
    joints[1].capacity.omega_max_rad_s = 10.0;
    joints[1].capacity.tv_at_half_omega_max = 0.6;
    let e = Capacity::new::<Model>(joints.clone(), Activation::Held(1.0)).unwrap_err();
    assert!(e.to_string().contains("no torque–velocity curve"), "{e}");
    // The map from the model's coordinates: an index it does not have, a NaN sign.
    joints[1].capacity.tv_at_half_omega_max = 0.2;
    joints[1].terms[0].0 = 7;
    let e = Capacity::new::<Model>(joints.clone(), Activation::Held(1.0)).unwrap_err();
    assert!(
        e.to_string()
            .contains("reads coordinate 7, but the model has 2"),
        "{e}"
    );
    joints[1].terms[0].0 = 1;
    joints[1].torque_sign = f64::NAN;
    let e = Capacity::new::<Model>(joints.clone(), Activation::Held(1.0)).unwrap_err();
    assert!(
        e.to_string()
            .contains("finite coefficients, signs and offset"),
        "{e}"
    );
    joints[1].torque_sign = -1.0;
    assert!(Capacity::new::<Model>(joints, Activation::Held(1.0)).is_ok());
    let e = Capacity::press(Press::Bench, Activation::Held(1.01), [1.0, 1.0]).unwrap_err();
    assert!(e.to_string().contains("in [0, 1], not 1.01"), "{e}");
    let e = Capacity::press(Press::Bench, Activation::Held(1.0), [1.0, 0.0]).unwrap_err();
    assert!(
        e.to_string()
            .contains("the elbow strength scale must be a positive finite factor, not 0"),
        "{e}"
    );
}

#[test]
fn a_capacity_lift_balances_energy_and_work() {
    for (base, press) in [
        (BENCH_PRESS, Press::Bench),
        (OVERHEAD_PRESS, Press::Overhead),
    ] {
        let (s, p) = at(&base, 30.0);
        let e = effort(
            press,
            Activation::FromRest {
                level: 1.0,
                tau_s: ACTIVATION_TIME_CONSTANT_S,
            },
            [1.0, 1.0],
        );
        let lift = e.lift(&s, &p, &Options::default()).unwrap().lift;
        assert!(lift.completed(), "{press:?}: {:?}", lift.outcome);
        let energy = |theta: f64, omega: f64| {
            let (q, qd) = Model::state_at(&p, theta, omega).unwrap();
            Model::kinetic_energy(&p, &q, &qd) + Model::potential_energy(&p, &q)
        };
        // At every sample and at the end, within 1e-8 of the lift's whole work.
        let start = energy(lift.samples[0].theta_rad, lift.samples[0].omega_rad_s);
        let total = lift.end.work_j;
        assert!(total > 0.0);
        let states = lift
            .samples
            .iter()
            .map(|x| (x.theta_rad, x.omega_rad_s, x.work_j));
        let end = (lift.end.theta_rad, lift.end.omega_rad_s, lift.end.work_j);
        for (theta, omega, work) in states.chain([end]) {
            let gained = energy(theta, omega) - start;
            assert!(
                (gained - work).abs() <= 1e-8 * total,
                "{press:?} at θ1 = {theta}: energy gained {gained} J, work {work} J"
            );
        }
    }
}

/// A law's inputs alone, its switches hidden: every evaluation on the branches its state
/// falls on, as an integrator without switch handling sees the law.
struct Plain<'a>(&'a Capacity);

impl TorqueLaw for Plain<'_> {
    fn inputs(&self, t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        self.0.inputs(t, q, qd, u)
    }
}

/// The bench press at `kg` and its capacity law lifting off there.
fn bench_at(kg: f64, activation: Activation) -> (Scenario, Params, Capacity) {
    let (s, p) = at(&BENCH_PRESS, kg);
    let law = effort(Press::Bench, activation, [1.0, 1.0])
        .capacity()
        .unwrap()
        .lifting_off::<Model>(&p, s.theta1_0_rad)
        .unwrap();
    (s, p, law)
}

/// The point of holding the branches: the solver no longer shrinks its steps at each join.
fn fewer_evaluations(held: usize, plain: usize, what: &str) {
    assert!(
        (held as f64) < 0.8 * plain as f64,
        "{what}: {held} right-hand sides held, {plain} plain"
    );
}

#[test]
fn holding_the_capacity_curves_branches_between_switches_follows_the_plain_law() {
    // The bench press's lift at 30 kg crosses four of the curves' joins: the shoulder's
    // passive torque leaves its hold at τ_max and then ends, the elbow's passive torque
    // ends, and the elbow outruns ω_max (f_V reaches 0) before lockout. At 49.8 kg the bar
    // stops where both joints' velocity curves switch to their eccentric branches (w = 0
    // with θ̇ = 0 on the reduced path): the failure is the stop, not a later one.
    let options = Options::default();
    for (kg, activation) in [
        (30.0, Activation::Held(1.0)),
        (30.0, Activation::at_level(1.0, true)),
        (49.8, Activation::Held(1.0)),
    ] {
        let (s, p, law) = bench_at(kg, activation);
        assert_eq!(law.switches(), 10);
        let held = simulate::<Model, _>(&p, s.theta1_0_rad, &law, &options).unwrap();
        let plain = simulate::<Model, _>(&p, s.theta1_0_rad, &Plain(&law), &options).unwrap();
        assert_eq!(held.outcome, plain.outcome, "{kg} kg, {activation:?}");
        assert_eq!(held.completed(), kg < 40.0);
        let (a, b) = (held.duration_s(), plain.duration_s());
        assert!((a - b).abs() <= 1e-9 * b, "{activation:?}: {a} s vs {b} s");
        // Either integration's bar velocity moves by up to ~2e-8 of its peak from one
        // tolerance to the next at the default 1e-13 (both ways alike).
        let peak = plain.samples.iter().map(|x| x.v_mps).fold(0.0, f64::max);
        assert_eq!(held.samples.len(), plain.samples.len());
        for (x, y) in held.samples.iter().zip(&plain.samples) {
            assert!(
                (x.v_mps - y.v_mps).abs() <= 1e-7 * peak,
                "{activation:?}, t {} s: {} vs {} m/s",
                x.t_s,
                x.v_mps,
                y.v_mps
            );
        }
        if held.completed() {
            fewer_evaluations(
                held.evaluations,
                plain.evaluations,
                &format!("{activation:?}"),
            );
        }
    }
}

#[test]
fn the_general_path_holds_the_branches_too() {
    // The same lift through the general simulator (the press as any chain, ending at elbow
    // lockout): its branches held and not, and against the one-degree-of-freedom path.
    let (s, p, law) = bench_at(30.0, Activation::Held(1.0));
    let (q0, _) = Model::state_at(&p, s.theta1_0_rad, 0.0).unwrap();
    let setup = Setup::lockout::<Model>(0, 1).unwrap();
    let held = simulate_chain::<Model, _>(&p, &q0, &law, &setup).unwrap();
    let plain = simulate_chain::<Model, _>(&p, &q0, &Plain(&law), &setup).unwrap();
    let reduced = simulate::<Model, _>(&p, s.theta1_0_rad, &law, &Options::default()).unwrap();
    assert!(held.completed() && plain.completed() && reduced.completed());
    let (a, b, c) = (held.end.t_s, plain.end.t_s, reduced.duration_s());
    assert!((a - b).abs() <= 1e-9 * b, "held {a} s, plain {b} s");
    assert!((a - c).abs() <= 1e-9 * c, "general {a} s, one-DOF {c} s");
    fewer_evaluations(held.evaluations, plain.evaluations, "general path");
}

#[test]
fn a_lift_from_rest_starts_whatever_the_rounding_at_lift_off() {
    // The overhead press from rest with these strengths: at 16 kg the lift's first instant,
    // its activation recomputed from the lift-off time, found the bar balanced to rounding
    // (−4e-15 rad/s²) and did not start, though 15 kg and 17 kg complete; max-lift then cut
    // its answer off at 16 kg.
    let strength = [1.110_959_651_061_966_6, 0.837_898_084_252_413_9];
    let e = effort(Press::Overhead, Activation::at_level(1.0, true), strength);
    for kg in [15.0, 16.0, 17.0] {
        let (s, p) = at(&OVERHEAD_PRESS, kg);
        let lift = e.lift(&s, &p, &Options::default()).unwrap().lift;
        assert!(lift.completed(), "{kg} kg: {:?}", lift.outcome);
    }
}

#[test]
fn with_activation_dynamics_the_bar_leaves_when_the_joints_first_lift_it() {
    let (s, p) = at(&OVERHEAD_PRESS, 30.0);
    let activation = Activation::FromRest {
        level: 1.0,
        tau_s: ACTIVATION_TIME_CONSTANT_S,
    };
    let law = Capacity::press(Press::Overhead, activation, [1.0, 1.0])
        .unwrap()
        .lifting_off::<Model>(&p, s.theta1_0_rad)
        .unwrap();
    assert!(
        law.clock().lead_s > 0.0,
        "the overhead press at 30 kg needs some activation first"
    );
    let (q, qd) = Model::state_at(&p, s.theta1_0_rad, 0.0).unwrap();
    let bar_acceleration = |act: f64| {
        let mut u = [0.0; 2];
        for (j, x) in law.joint_inputs(act, &q, &qd) {
            u[j.input] = x;
        }
        let alpha = Model::independent_acceleration(&p, &q, &qd, &u);
        Model::endpoint_acceleration(&p, &q, &qd, alpha)[1]
    };
    // The lift starts 1e-9 of it above the least activation that lifts the bar.
    let s0 = law.clock().at(0.0);
    assert!(bar_acceleration(s0) > 0.0);
    assert!(bar_acceleration(s0 * (1.0 - 0.5e-9)) > 0.0);
    assert!(
        bar_acceleration(s0 * (1.0 - 2e-9)) < 0.0,
        "a lower activation lifts it too"
    );
    // The lead is the rise's time to that activation.
    assert!((activation.time_to(s0) - law.clock().lead_s).abs() < 1e-15);
    let lift = simulate::<Model, _>(&p, s.theta1_0_rad, &law, &Options::default()).unwrap();
    assert!(lift.completed());
}

#[test]
fn the_maximal_load_is_a_true_boundary() {
    let options = Options {
        sample_dt_s: 0.05,
        ..Options::default()
    };
    let cases = [
        (
            BENCH_PRESS,
            effort(Press::Bench, Activation::Held(1.0), [1.0, 1.0]),
        ),
        (
            OVERHEAD_PRESS,
            effort(
                Press::Overhead,
                Activation::FromRest {
                    level: 0.9,
                    tau_s: ACTIVATION_TIME_CONSTANT_S,
                },
                [1.0, 1.0],
            ),
        ),
        (
            BENCH_PRESS,
            Effort {
                law: LawKind::Constant,
                ..effort(Press::Bench, Activation::Held(1.0), [1.0, 1.0])
            },
        ),
    ];
    for (base, e) in cases {
        let m = max_kg(&base, &e, &options);
        let completes = |kg: f64| {
            let (s, p) = at(&base, kg);
            e.lift(&s, &p, &options).unwrap().lift.completed()
        };
        assert!(completes(m), "{e:?}: the found {m} kg does not complete");
        assert!(
            !completes(m * 1.001),
            "{e:?}: {m} kg + 0.1 % still completes"
        );
    }
}

proptest! {
    // 24 cases, of a fixed seed: the same on every run (each case two bisections).
    #![proptest_config(ProptestConfig {
        cases: 24,
        rng_seed: RngSeed::Fixed(20261214),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]
    /// Raising a joint's strength factor or the activation level, for either press, the
    /// capacity law (activation held or rising from rest) or the constant law, never lowers
    /// the maximal load (within the bisection's 0.05 %).
    #[test]
    fn raising_a_capacity_never_lowers_the_maximal_load(
        strength in [0.6..1.4f64, 0.6..1.4f64],
        level in 0.5..1.0f64,
        raise in 0..3usize,
        by in 0.02..0.3f64,
        overhead: bool,
        from_rest: bool,
        constant: bool,
    ) {
        let options = Options { sample_dt_s: 0.05, ..Options::default() };
        let (press, base) = if overhead {
            (Press::Overhead, OVERHEAD_PRESS)
        } else {
            (Press::Bench, BENCH_PRESS)
        };
        let law = if constant { LawKind::Constant } else { LawKind::Capacity };
        let lifter = |strength: [f64; 2], level: f64| Effort {
            press,
            law,
            activation: Activation::at_level(level, from_rest && !constant),
            strength,
            rows: None,
        };
        let (mut raised, mut raised_level) = (strength, level);
        match raise {
            2 => raised_level = (level + by).min(1.0),
            joint => raised[joint] += by,
        }
        let before = max_kg(&base, &lifter(strength, level), &options);
        let after = max_kg(&base, &lifter(raised, raised_level), &options);
        prop_assert!(
            after >= before * (1.0 - 1e-3),
            "{press:?} {law:?}, from rest {from_rest}: strength {strength:?} → {raised:?}, activation {level} → {raised_level} lowered the maximal load {before} → {after} kg"
        );
    }
}

#[test]
fn the_angles_the_source_does_not_cover_are_named() {
    let (s, p) = at(&BENCH_PRESS, 30.0);
    let law = Capacity::press(Press::Bench, Activation::Held(1.0), [1.0, 1.0]).unwrap();
    let (q, _) = Model::state_at(&p, s.theta1_0_rad, 0.0).unwrap();
    // The bench's start, θ1 = −45°: horizontal abduction 135°, past the passive curve's 130°.
    let w = uncovered(&law, [q.as_slice()].into_iter(), true);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].starts_with("shoulder: the anatomical angle reaches 135.0°")
            && w[0].ends_with(
                "its passive curve ends at 130.0° (the passive torque held at τ_max beyond)"
            ),
        "{}",
        w[0]
    );
    // Inside the active curve's range: nothing for a law that leaves the passive curve out.
    assert!(uncovered(&law, [q.as_slice()].into_iter(), false).is_empty());
    let (q, _) = Model::state_at(&p, 0.3, 0.0).unwrap();
    assert!(uncovered(&law, [q.as_slice()].into_iter(), true).is_empty());
    // An angle past the active curve's reach is named either way.
    let shoulder = law.joints().next().unwrap();
    let c = &shoulder.capacity;
    let far = c.angle_opt_rad + 1.01 * ACTIVE_REACH_SIGMAS * c.width_rad;
    // φ = π/2 − θ1 for the bench's shoulder.
    let q = [std::f64::consts::FRAC_PI_2 - far, 1.0];
    for with_passive in [true, false] {
        let w = uncovered(&law, [&q[..]].into_iter(), with_passive);
        assert!(
            w[0].starts_with("shoulder: the anatomical angle reaches"),
            "{w:?}"
        );
        let (low, high) = c.active_range_rad();
        let range = format!(
            "its active curve spans {:.1}° to {:.1}°",
            low.to_degrees(),
            high.to_degrees()
        );
        assert!(w[0].contains(&range), "{}", w[0]);
        // Past the passive curve's end too (φ grows towards it): named where the law uses it.
        assert!(!c.passive_covers(far));
        assert_eq!(
            w[0].contains("passive curve ends"),
            with_passive,
            "{}",
            w[0]
        );
    }
    // The overhead press's shoulder (flexion) has its passive curve run towards smaller
    // angles: an angle past its end on that side is left, one on the far side of its zero is not.
    let overhead = Capacity::press(Press::Overhead, Activation::Held(1.0), [1.0, 1.0]).unwrap();
    let c = &overhead.joints().next().unwrap().capacity;
    assert!(c.passive_one_rad < c.passive_zero_rad, "{c:?}");
    assert!(!c.passive_covers(c.passive_one_rad - 0.01));
    assert!(c.passive_covers(c.passive_zero_rad + 0.01));
}

#[test]
fn a_capacity_file_changes_only_the_values_it_gives() {
    let parse = |text: &str| -> CapacityFile { toml::from_str(text).unwrap() };
    // No values: the source's rows as they are, names and all.
    let rows = parse("").rows(Press::Overhead, "f.toml").unwrap();
    assert_eq!(rows, Press::Overhead.source_rows());
    assert_eq!(rows[0].source, "gymnast ShoulderFlexion");
    // One value: that value, the row's others, and a name that says which file changed it.
    let rows = parse("[elbow]\nangle_opt_rad = 1.2\n")
        .rows(Press::Bench, "f.toml")
        .unwrap();
    let mut want = GYMNAST_ELBOW_EXTENSION;
    want.angle_opt_rad = 1.2;
    want.source = "gymnast ElbowExtension as f.toml changes it".into();
    assert_eq!(rows, [GYMNAST_SHOULDER_HORIZONTAL_ADDUCTION, want.clone()]);
    // A name of one's own, and the law's capacity follows the changed peak angle.
    let rows = parse("[elbow]\nsource = \"lab test 2026\"\nangle_opt_rad = 1.2\n")
        .rows(Press::Bench, "f.toml")
        .unwrap();
    assert_eq!(rows[1].source, "lab test 2026");
    let own = Capacity::press_with(Press::Bench, rows, Activation::Held(1.0), [1.0, 1.0]).unwrap();
    let gymnast = Capacity::press(Press::Bench, Activation::Held(1.0), [1.0, 1.0]).unwrap();
    // Elbow flexion 1.2 rad (θ1 = 0.3, θ2 = 1.5): the own row is at its peak there.
    let q = [0.3, 1.5];
    let elbow = |law: &Capacity| law.active_isometric(1.0, &q).nth(1).unwrap().1;
    assert!(
        (elbow(&own) + want.tau_max_nm).abs() < 1e-9,
        "{}",
        elbow(&own)
    );
    assert!(
        elbow(&gymnast) > elbow(&own),
        "{} {}",
        elbow(&gymnast),
        elbow(&own)
    );
    // A value no curve can take is named with its row.
    let e = parse("[shoulder]\nwidth_rad = -1\n")
        .rows(Press::Bench, "f.toml")
        .unwrap_err();
    assert!(
        e.to_string().starts_with(
            "f.toml [shoulder]: gymnast ShoulderHorizontalAdduction as f.toml changes it: width_rad (the active curve's width) must be a positive number"
        ),
        "{e}"
    );
}

#[test]
fn a_lift_longer_than_the_longest_duration_does_not_complete() {
    // Near its maximal load the capacity lift creeps through the sticking region for
    // seconds; with at most 2 s a lift, the heaviest bar is the heaviest lifted within 2 s.
    let lifter = effort(Press::Bench, Activation::Held(1.0), [1.0, 1.0]);
    let short = Options {
        max_duration_s: 2.0,
        sample_dt_s: 0.05,
        ..Options::default()
    };
    let found = max_lift(&BENCH_PRESS, &Overrides::default(), |s, p| {
        lifter.lift(s, p, &short).map(|x| x.lift)
    })
    .unwrap();
    assert!(found.lift.completed() && found.lift.duration_s() <= 2.0);
    let lift_at = |kg: f64, options: &Options| {
        let (s, p) = at(&BENCH_PRESS, kg);
        lifter.lift(&s, &p, options).map(|x| x.lift)
    };
    // The next heavier bar is too slow for 2 s, yet lifts given the default minute.
    let slower = lift_at(found.fails_from_kg, &short).unwrap_err();
    assert!(
        matches!(slower, EffortError::Simulation(SimulationError::TooLong(t)) if t == 2.0),
        "{slower:?}"
    );
    let unhurried = lift_at(found.fails_from_kg, &Options::default()).unwrap();
    assert!(unhurried.completed() && unhurried.duration_s() > 2.0);
    // A lift too short for even the lightest bar to finish: no maximal lift, and why.
    let shortest = Options {
        max_duration_s: 0.05,
        ..short
    };
    let e = max_lift(&BENCH_PRESS, &Overrides::default(), |s, p| {
        lifter.lift(s, p, &shortest).map(|x| x.lift)
    })
    .unwrap_err();
    assert!(
        e.to_string()
            .contains("does not complete (still rising at the longest duration)"),
        "{e}"
    );
    let by_the_minute = max_kg(&BENCH_PRESS, &lifter, &Options::default());
    assert!(
        by_the_minute > found.bar_half_mass_kg,
        "{by_the_minute} {}",
        found.bar_half_mass_kg
    );
}
