//! The zero test on known identities, non-identities, and side relations such as the
//! barbell-track constraint cos θ2 = (d − l1 cos θ1)/l2.

use liftchain_derive::{Expr, Relation, Symbols, Verdict, equal, zero_test};

fn symbols() -> Symbols {
    Symbols::new()
        .with(
            &["l1", "l2", "d", "k"],
            &["a", "b", "x", "theta1", "theta2"],
            &["tau"],
        )
        .unwrap()
}

fn parse(text: &str) -> Expr {
    Expr::parse(text, &symbols()).unwrap()
}

fn verdict(text: &str, relations: &[Relation]) -> Verdict {
    zero_test(&parse(text), relations).unwrap()
}

fn track() -> Relation {
    Relation::new(&parse("cos(theta2)"), &parse("(d - l1*cos(theta1))/l2")).unwrap()
}

#[test]
fn proves_trigonometric_identities() {
    for identity in [
        "sin(a - b) - (sin(a)*cos(b) - cos(a)*sin(b))",
        "cos(a + b) - (cos(a)*cos(b) - sin(a)*sin(b))",
        "(1 - cos(x)^2)/sin(x) - sin(x)",
        "sin(2*x) - 2*sin(x)*cos(x)",
        "cos(3*x) - (4*cos(x)^3 - 3*cos(x))",
        "cos(x/2)^2 - (1 + cos(x))/2",
        "sin(x)^4 - cos(x)^4 - (sin(x)^2 - cos(x)^2)",
        "sin(a + b)*sin(a - b) - (sin(a)^2 - sin(b)^2)",
        "1/(1 - sin(x)) + 1/(1 + sin(x)) - 2/cos(x)^2",
        "sqrt(8) - 2*sqrt(2)",
        "sqrt(10) - sqrt(2)*sqrt(5)",
        "(sqrt(x^2 + 1) - 1)*(sqrt(x^2 + 1) + 1) - x^2",
        "sin(x + 1) - (sin(x)*cos(1) + cos(x)*sin(1))",
    ] {
        assert_eq!(verdict(identity, &[]), Verdict::Proven, "{identity}");
    }
}

#[test]
fn refuses_non_identities() {
    for non_identity in [
        "sin(x) - x",
        "sin(a + b) - (sin(a) + sin(b))",
        "cos(2*x) - 2*cos(x)",
        "sin(x)^2 + cos(x)^2 - 1 + 1/10^6",
        "sqrt(x^2 + 1) - x - 1",
    ] {
        let v = verdict(non_identity, &[]);
        let Verdict::NonZero { point, value } = &v else {
            panic!("{non_identity}: {v:?}")
        };
        // The point really is a counterexample.
        let again = parse(non_identity).eval_at(point).unwrap();
        assert!(
            again.abs() > 1e-9 && (again - value).abs() < 1e-12,
            "{non_identity}: {v:?}"
        );
    }
}

#[test]
fn branch_identities_are_reported_as_numerical_not_proven() {
    // √(x²) = x only where x ≥ 0: no proof, and the numeric part sees the other branch.
    assert!(matches!(
        verdict("sqrt(x^2) - x", &[]),
        Verdict::NonZero { .. }
    ));
    // √(l1²) = l1 for the positive parameters sampled: numerically zero, never "proven".
    let v = verdict("sqrt(l1^2) - l1", &[]);
    assert!(
        matches!(v, Verdict::NumericallyZero { points, .. } if points > 0),
        "{v:?}"
    );
    assert!(!v.is_proven());
}

#[test]
fn uses_the_track_constraint_as_a_side_relation() {
    let rel = [track()];
    // (1): the constraint itself.
    assert_eq!(
        verdict("l1*cos(theta1) + l2*cos(theta2) - d", &rel),
        Verdict::Proven
    );
    // (A1): sin²θ2 in terms of θ1.
    assert_eq!(
        verdict("sin(theta2)^2 - (1 - (d/l2 - l1/l2*cos(theta1))^2)", &rel),
        Verdict::Proven
    );
    // cos(θ2 − θ1) expanded, with cos θ2 eliminated on one side only.
    assert_eq!(
        verdict(
            "cos(theta2 - theta1) - (cos(theta1)*(d - l1*cos(theta1))/l2 + sin(theta1)*sin(theta2))",
            &rel
        ),
        Verdict::Proven
    );
    // Without the relation the same expression is not zero.
    assert!(matches!(
        verdict("l1*cos(theta1) + l2*cos(theta2) - d", &[]),
        Verdict::NonZero { .. }
    ));
    // A wrong constraint form is refused, at a point that satisfies the relation.
    let v = verdict("l1*cos(theta1) + l2*cos(theta2) + d", &rel);
    assert!(matches!(v, Verdict::NonZero { .. }), "{v:?}");
}

#[test]
fn chains_relations_on_derivatives() {
    // Differentiating the constraint gives θ̇2; with θ̇2 as a relation, d/dt of the constraint vanishes.
    let syms = symbols();
    let constraint = parse("l1*cos(theta1) + l2*cos(theta2) - d");
    let theta2_dot = Expr::symbol(&syms.lookup("theta2", 1).unwrap());
    let rate = parse("-l1*sin(theta1)*theta1'/(l2*sin(theta2))");
    let rel = [track(), Relation::new(&theta2_dot, &rate).unwrap()];
    assert_eq!(
        zero_test(&constraint.time_derivative().unwrap(), &rel).unwrap(),
        Verdict::Proven
    );
    // A sign error in θ̇2 is caught.
    let wrong = [track(), Relation::new(&theta2_dot, &-rate).unwrap()];
    assert!(matches!(
        zero_test(&constraint.time_derivative().unwrap(), &wrong).unwrap(),
        Verdict::NonZero { .. }
    ));
}

#[test]
fn uses_sine_and_cosine_relations_together_when_consistent() {
    let s = Relation::new(
        &parse("sin(theta2)"),
        &parse("sqrt(1 - (d/l2 - l1/l2*cos(theta1))^2)"),
    )
    .unwrap();
    let rel = [track(), s];
    // (25): y = l1 sin θ1 + l2 sin θ2 with the positive root.
    assert_eq!(
        zero_test(
            &(parse("l1*sin(theta1) + l2*sin(theta2)")
                - parse("l1*sin(theta1) + l2*sqrt(1 - (d/l2 - l1/l2*cos(theta1))^2)")),
            &rel
        )
        .unwrap(),
        Verdict::Proven
    );
    // Inconsistent sine and cosine relations are an error, not a premise.
    let bad = [
        track(),
        Relation::new(&parse("sin(theta2)"), &parse("d/l2")).unwrap(),
    ];
    let err = zero_test(&parse("sin(theta2) - d/l2"), &bad).unwrap_err();
    assert!(err.to_string().contains("sin(theta2)"), "{err}");
}

#[test]
fn equal_compares_two_forms() {
    assert!(
        equal(&parse("(a + b)^2"), &parse("a^2 + 2*a*b + b^2"), &[])
            .unwrap()
            .is_proven()
    );
    assert!(
        !equal(&parse("(a + b)^2"), &parse("a^2 + b^2"), &[])
            .unwrap()
            .is_proven()
    );
}

#[test]
fn relations_that_conflict_are_errors_naming_the_symbol() {
    let twice = [track(), track()];
    let err = zero_test(&parse("theta2"), &twice).unwrap_err();
    assert!(err.to_string().contains("cos(theta2)"), "{err}");
    let circular = Relation::new(&parse("theta1"), &parse("theta1 + 1")).unwrap_err();
    assert!(circular.to_string().contains("theta1"), "{circular}");
    let bad_lhs = Relation::new(&parse("sin(2*theta1)"), &parse("d")).unwrap_err();
    assert!(bad_lhs.to_string().contains("sin(2*theta1)"), "{bad_lhs}");
}
