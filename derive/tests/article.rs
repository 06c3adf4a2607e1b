//! The article's equations, derived from the two-link press description, proven equal to
//! the transcriptions of `transcriptions/` by the exact zero test, and compared with them
//! numerically at 1000 random feasible states.

mod models;
mod states;
mod transcriptions;

use std::collections::BTreeMap;

use liftchain_derive::mechanics::{Derivation, derive};
use liftchain_derive::{Expr, Symbol, Verdict, View, zero_test};
use transcriptions as t;
use transcriptions::s;

fn press() -> Derivation {
    derive(&models::press()).unwrap()
}

fn derived(d: &Derivation, name: &str) -> Expr {
    d.equations()
        .into_iter()
        .find(|e| e.name == name)
        .unwrap_or_else(|| panic!("no equation `{name}`"))
        .rhs
}

/// The size of the values a sum adds up, so a relative error means something near zero.
fn scale(e: &Expr, p: &BTreeMap<Symbol, f64>) -> f64 {
    let v = e.eval_at(p).unwrap().abs();
    match e.view() {
        View::Add { terms, .. } => terms
            .iter()
            .map(|t| t.eval_at(p).unwrap().abs())
            .fold(v, f64::max),
        _ => v,
    }
}

/// The largest relative difference over 1000 feasible states; fails above 1e-12.
fn numerically_equal(name: &str, derived: &Expr, transcribed: &Expr) {
    let mut worst = 0.0f64;
    for p in states::feasible_states(1000) {
        let (a, b) = (
            derived.eval_at(&p).unwrap(),
            transcribed.eval_at(&p).unwrap(),
        );
        assert!(a.is_finite() && b.is_finite(), "{name}: {a} vs {b}");
        let rel = (a - b).abs()
            / scale(transcribed, &p)
                .max(scale(derived, &p))
                .max(f64::MIN_POSITIVE);
        worst = worst.max(rel);
    }
    assert!(worst <= 1e-12, "{name}: relative difference {worst:e}");
}

fn proven(name: &str, derived: &Expr, transcribed: &Expr) {
    let v = zero_test(&(derived - transcribed), &[]).unwrap();
    assert_eq!(
        v,
        Verdict::Proven,
        "{name}: derived {derived}\n  article {transcribed}"
    );
    numerically_equal(name, derived, transcribed);
}

macro_rules! article_equation {
    ($test:ident, $name:literal, $transcription:expr) => {
        #[test]
        fn $test() {
            let d = press();
            proven($name, &derived(&d, $name), &$transcription);
        }
    };
}

article_equation!(eq1_constraint, "constraint[rx].residual", t::parse(t::EQ1));
article_equation!(a1_cos, "dependent_cos", t::parse(t::A1_COS));
article_equation!(a1_sin, "dependent_sin", t::parse(t::A1_SIN));
article_equation!(eq2_ratio, "ratio", t::parse(t::EQ2));
article_equation!(eq3_rate, "rate", t::parse(t::EQ3));
article_equation!(eq4_acceleration, "acceleration", t::parse(t::EQ4));
article_equation!(eq7_moment, "moment[forearm].proximal", t::parse(t::EQ7));
article_equation!(eq8_elbow_torque, "link_torque", t::parse(t::EQ8));
article_equation!(eq9_reaction, "reaction", t::parse(t::EQ9));
article_equation!(eq11_x, "reaction[elbow].x", t::eq11()[0]);
article_equation!(eq11_y, "reaction[elbow].y", t::eq11()[1]);
article_equation!(
    eq14_moment,
    "moment[forearm].about_parent",
    t::parse(t::EQ14)
);
article_equation!(eq18_motion, "eom_torque", t::parse(t::EQ18));
article_equation!(eq19_statics, "static_torque", t::parse(t::EQ19));
article_equation!(
    eq20_shoulder_alone,
    "static_torque_alone",
    t::parse(t::EQ20)
);
article_equation!(
    eq21_elbow_alone,
    "static_other_alone",
    -t::eq21_minus_tau2()
);
article_equation!(eq19_fixed_ratio, "static_torque_ratio", t::eq19_ratio());
article_equation!(eq24_x, "reaction[shoulder].x", t::eq24()[0]);
article_equation!(eq24_y, "reaction[shoulder].y", t::eq24()[1]);
article_equation!(eq25_height, "endpoint_y", t::parse(t::EQ25));
article_equation!(end_angle, "end_angle", t::parse(t::END_ANGLE));

#[test]
fn a1_angle_differences_are_the_engine_expansions() {
    for (lhs, rhs) in [
        ("sin(theta2 - theta1)", t::A1_SIN_DIFF),
        ("cos(theta2 - theta1)", t::A1_COS_DIFF),
    ] {
        assert_eq!(
            zero_test(&(t::parse(lhs) - t::parse(rhs)), &[]).unwrap(),
            Verdict::Proven
        );
    }
}

#[test]
fn end_height_holds_for_positive_lengths() {
    // √((l1 + l2)² − d²) = (l1 + l2)·√(1 − d²/(l1 + l2)²) only where l1 + l2 > 0, which no
    // polynomial identity knows: the exact part cannot prove it, and must say so.
    let d = press();
    let (ours, article) = (derived(&d, "end_height"), t::parse(t::END_HEIGHT));
    let v = zero_test(&(&ours - &article), &[]).unwrap();
    assert!(matches!(v, Verdict::NumericallyZero { .. }), "{v:?}");
    numerically_equal("end_height", &ours, &article);
}

#[test]
fn the_reaction_drops_out_of_the_reduced_equation() {
    let d = press();
    let r = d.reduced.as_ref().unwrap();
    assert!(!r.eom_residual.contains(&s("rx", 0)), "{}", r.eom_residual);
    assert!(!r.eom_torque.contains(&s("rx", 0)));
}

#[test]
fn the_constraint_relations_hold_along_the_motion() {
    // With cos θ2 from (A1), the constraint and its first two time derivatives vanish.
    let d = press();
    let r = d.reduced.as_ref().unwrap();
    let g = &d.constraints[0].residual;
    let relations = &r.relations;
    assert!(zero_test(g, relations).unwrap().is_proven());
    let g1 = g.time_derivative().unwrap();
    assert!(zero_test(&g1, relations).unwrap().is_proven());
    assert!(
        zero_test(&g1.time_derivative().unwrap(), relations)
            .unwrap()
            .is_proven()
    );
}
