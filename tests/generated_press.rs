//! The functions the macro generated for the two-link press agree with the article's forms
//! (transcribed once, in `derive/tests/transcriptions/`) at 1000 random feasible states.

#[path = "../derive/tests/states/mod.rs"]
mod states;
#[path = "../derive/tests/transcriptions/mod.rs"]
mod transcriptions;

use std::collections::BTreeMap;

use liftchain::models::two_link_press as press;
use liftchain_derive::{Expr, Symbol};
use transcriptions as t;
use transcriptions::s;

/// The generated `Params`, `Coords` and `Inputs` for a transcription state (the article's
/// I1, I2 are the model's i1, i2).
fn generated(
    p: &BTreeMap<Symbol, f64>,
) -> (
    press::Params,
    press::Coords,
    press::Coords,
    press::Coords,
    press::Inputs,
) {
    let v = |n: &str| p[&s(n, 0)];
    let params = press::Params {
        g: v("g"),
        m1: v("m1"),
        l1: v("l1"),
        lc1: v("lc1"),
        i1: v("I1"),
        m2: v("m2"),
        l2: v("l2"),
        lc2: v("lc2"),
        i2: v("I2"),
        d: v("d"),
    };
    let coords = |order| press::Coords::new(p[&s("theta1", order)], p[&s("theta2", order)]);
    (
        params,
        coords(0),
        coords(1),
        coords(2),
        press::Inputs {
            tau1: v("tau1"),
            tau2: v("tau2"),
        },
    )
}

/// Relative to the larger of the two values, with a floor of the given scale.
fn check(name: &str, ours: f64, article: f64, scale: f64, worst: &mut f64) {
    assert!(ours.is_finite(), "{name}: {ours}");
    let rel = (ours - article).abs() / ours.abs().max(article.abs()).max(scale);
    *worst = worst.max(rel);
}

#[test]
fn generated_functions_agree_with_the_article_at_1000_states() {
    let forms: Vec<(&str, Expr)> = vec![
        ("(A1) theta2", t::parse(t::A1_COS).acos()),
        ("(3)", t::parse(t::EQ3)),
        ("(4)", t::parse(t::EQ4)),
        ("(9)", t::parse(t::EQ9)),
        ("(18)", t::parse(t::EQ18)),
        ("(19)", t::parse(t::EQ19)),
        ("(19) ratio", t::eq19_ratio()),
        ("(21)", -t::eq21_minus_tau2()),
        ("(25)", t::parse(t::EQ25)),
        ("(11) x", t::eq11()[0].clone()),
        ("(11) y", t::eq11()[1].clone()),
        ("(24) x", t::eq24()[0].clone()),
        ("(24) y", t::eq24()[1].clone()),
        ("end angle", t::parse(t::END_ANGLE)),
        ("end height", t::parse(t::END_HEIGHT)),
    ];
    let mut worst = vec![0.0f64; forms.len()];
    for state in states::feasible_states(1000) {
        let (p, q, qd, qdd, u) = generated(&state);
        p.validate().unwrap();
        let (q_on, qd_on) = press::consistent_state(&p, q[0], qd[0]).unwrap();
        let qdd_on = press::consistent_accelerations(&p, &q, &qd, qdd[0]);
        let lambda = press::Reactions::new(state[&s("rx", 0)]);
        let reactions = press::joint_reactions(&p, &q, &qd, &qdd, &u, &lambda);
        let k = state[&s("k", 0)];
        let ours = [
            q_on[1],
            qd_on[1],
            qdd_on[1],
            press::reaction(&p, &q, &qd, &qdd, &u),
            press::inverse_dynamics(&p, &q, &qd, &qdd, &u),
            press::static_torque(&p, &q, &u),
            press::static_torque_ratio(&p, &q, &press::Inputs::default(), k),
            press::static_other_alone(&p, &q, &press::Inputs::default()),
            press::endpoint(&p, q[0]).unwrap().y,
            reactions[1].x,
            reactions[1].y,
            reactions[0].x,
            reactions[0].y,
            press::end_angle(&p).unwrap(),
            press::end_height(&p).unwrap(),
        ];
        for (j, ((name, form), value)) in forms.iter().zip(ours).enumerate() {
            let article = form.eval_at(&state).unwrap();
            // Forces and torques are judged against 1 % of the weight they carry; angles,
            // rates and heights against 1e-3 of their unit.
            let kinematic = matches!(
                *name,
                "(A1) theta2" | "(3)" | "(4)" | "(25)" | "end angle" | "end height"
            );
            let scale = if kinematic {
                1e-3
            } else {
                state[&s("m2", 0)] * 9.81 * 0.01
            };
            check(name, value, article, scale, &mut worst[j]);
        }
    }
    for ((name, _), w) in forms.iter().zip(&worst) {
        assert!(*w <= 1e-12, "{name}: relative difference {w:e}");
    }
}

#[test]
fn forward_dynamics_satisfies_the_equation_of_motion() {
    // The KKT solve's q̈ and λ, put back into (18) and (9), give the inputs back.
    for state in states::feasible_states(200) {
        let (p, q, qd, _, u) = generated(&state);
        let (q, qd) = press::consistent_state(&p, q[0], qd[0]).unwrap();
        let (qdd, lambda) = press::forward_dynamics(&p, &q, &qd, &u).unwrap();
        let tau1 = press::inverse_dynamics(&p, &q, &qd, &qdd, &u);
        assert!(
            (tau1 - u.tau1).abs() <= 1e-9 * (1.0 + u.tau1.abs()),
            "{tau1} vs {}",
            u.tau1
        );
        let rx = press::reaction(&p, &q, &qd, &qdd, &u);
        assert!((rx - lambda[0]).abs() <= 1e-9 * (1.0 + rx.abs()));
        // The reduced forward dynamics agrees with the KKT one.
        let alpha = press::independent_acceleration(&p, &q, &qd, &u);
        assert!((alpha - qdd[0]).abs() <= 1e-9 * (1.0 + alpha.abs()));
    }
}

#[test]
fn the_shared_trigonometry_path_is_the_plain_one() {
    // reduced_motion computes each sine and cosine once; it must give what
    // consistent_state and independent_acceleration give, and hand the law that state.
    use liftchain::OneDofModel;
    for state in states::feasible_states(1000) {
        let (p, q0, qd0, _, u0) = generated(&state);
        let (q, qd) = press::consistent_state(&p, q0[0], qd0[0]).unwrap();
        let want = press::independent_acceleration(&p, &q, &qd, &u0);
        let want_power = press::actuator_power(&p, &q, &qd, &u0);
        let (q2, qd2, u2, alpha, power) = press::reduced_motion(&p, q0[0], qd0[0], |a, b| {
            assert_eq!((a, b), (&q, &qd));
            u0
        })
        .unwrap();
        assert_eq!((q2, qd2, u2.tau1, u2.tau2), (q, qd, u0.tau1, u0.tau2));
        assert!(
            (alpha - want).abs() <= 1e-12 * want.abs().max(1.0),
            "{alpha} vs {want}"
        );
        assert!(
            (power - want_power).abs() <= 1e-12 * want_power.abs().max(1.0),
            "{power} vs {want_power}"
        );
        // Through the trait: the state and the law's inputs come back in the slices.
        let (mut a, mut b, mut u) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        let mut law = |_: &[f64], _: &[f64], u: &mut [f64]| u.copy_from_slice(&[u0.tau1, u0.tau2]);
        let through =
            press::Model::reduced_motion(&p, q0[0], qd0[0], &mut a, &mut b, &mut u, &mut law)
                .unwrap();
        assert_eq!(
            (through, a, b, u),
            (
                [alpha, power],
                [q[0], q[1]],
                [qd[0], qd[1]],
                [u0.tau1, u0.tau2]
            )
        );
        // For constant inputs, the path without the dependent angle itself gives the same
        // acceleration and the power of the plain form.
        let (fast, power) = press::reduced_rates(&p, q0[0], qd0[0], &u0).unwrap();
        assert!(
            (fast - want).abs() <= 1e-12 * want.abs().max(1.0),
            "{fast} vs {want}"
        );
        assert!(
            (power - want_power).abs() <= 1e-12 * want_power.abs().max(1.0),
            "{power} vs {want_power}"
        );
        let rates = press::Model::reduced_rates(&p, q0[0], qd0[0], &[u0.tau1, u0.tau2]).unwrap();
        assert_eq!(rates, [fast, power]);
    }
    assert!(matches!(
        press::Model::reduced_rates(&bench_press(), -0.7, 0.0, &[1.0]),
        Err(liftchain::DynamicsError::WrongLength { .. })
    ));
}

/// The bench press's documented parameters.
fn bench_press() -> press::Params {
    liftchain::params::press_params(&liftchain::params::BENCH_PRESS, &liftchain::params::SUBJECT)
        .unwrap()
}

#[test]
fn validate_names_the_value_and_the_rule() {
    assert!(bench_press().validate().is_ok());
    type Spoil = fn(&mut press::Params);
    let cases: [(Spoil, &str, &str); 5] = [
        (|p| p.m1 = -1.0, "m1", "must be positive"),
        (|p| p.l2 = 0.0, "l2", "must be positive"),
        (|p| p.i2 = 1.0, "i2", "at least m2·lc2²"),
        (|p| p.g = f64::NAN, "g", "finite"),
        (|p| p.d = 0.8, "d", "out of reach"),
    ];
    for (spoil, name, rule) in cases {
        let mut p = bench_press();
        spoil(&mut p);
        let e = p.validate().unwrap_err();
        assert_eq!(e.name, name);
        assert!(e.to_string().contains(rule), "{e}");
    }
}

#[test]
fn unreachable_configurations_are_errors_not_nan() {
    let p = bench_press();
    // At θ1 = π the shoulder points away from the track: l1 + d > l2, no elbow angle reaches it.
    let e = press::dependent_angle(&p, std::f64::consts::PI).unwrap_err();
    assert!(
        matches!(
            e,
            liftchain::DynamicsError::Unreachable {
                coordinate: "theta1",
                ..
            }
        ),
        "{e}"
    );
    assert!(press::endpoint(&p, std::f64::consts::PI).is_err());
    assert!(press::consistent_state(&p, f64::NAN, 0.0).is_err());
    let mut far = p;
    far.d = 1.0;
    assert!(press::end_angle(&far).is_err() && press::end_height(&far).is_err());
}

#[test]
fn newton_solve_agrees_with_the_closed_form() {
    let p = bench_press();
    let theta2 = press::dependent_angle(&p, -0.5).unwrap();
    let q = press::solve_dependent(&p, &press::Coords::new(-0.5, theta2 + 0.2), [1]).unwrap();
    assert!((q[1] - theta2).abs() < 1e-12, "{} vs {theta2}", q[1]);
    let (_, qd) = press::consistent_state(&p, -0.5, 0.8).unwrap();
    let v = press::consistent_velocities(&p, &q, &press::Coords::new(0.8, 0.0), [1]).unwrap();
    assert!((v[1] - qd[1]).abs() < 1e-12);
}
