//! The printed forms of reference expressions (text, LaTeX, Rust), as reviewed snapshots,
//! and the determinism of every printer.

use liftchain_derive::{Expr, Program, Symbol, Symbols};

fn symbols() -> Symbols {
    Symbols::new()
        .with(
            &["m1", "m2", "l1", "l2", "lc1", "lc2", "I1", "I2", "g", "d"],
            &["theta1", "theta2"],
            &["tau2"],
        )
        .unwrap()
}

fn s(name: &str, order: u8) -> Expr {
    Expr::symbol(&symbols().lookup(name, order).unwrap())
}

/// The article's θ̈2 (4), built through the API rather than parsed.
fn theta2_ddot() -> Expr {
    let (l1, l2) = (s("l1", 0), s("l2", 0));
    let (t1, t2) = (s("theta1", 0), s("theta2", 0));
    let (w1, a1) = (s("theta1", 1), s("theta1", 2));
    let ratio = (&l1 * t1.sin()).div(&(&l2 * t2.sin())).unwrap();
    let second = (&l1 * t1.cos()).div(&(&l2 * t2.sin())).unwrap();
    let third = ((&l1 * t1.sin()).pow(2).unwrap() * &l2 * t2.cos())
        .div(&(&l2 * t2.sin()).pow(3).unwrap())
        .unwrap();
    -(ratio * a1) - second * w1.pow(2).unwrap() - third * s("theta1", 1).pow(2).unwrap()
}

/// The article's y_P (25) with θ2 eliminated.
fn bar_height() -> Expr {
    let (l1, l2, d) = (s("l1", 0), s("l2", 0), s("d", 0));
    let c2 = (&d - &l1 * s("theta1", 0).cos()).div(&l2).unwrap();
    &l1 * s("theta1", 0).sin() + &l2 * (1 - c2.pow(2).unwrap()).sqrt().unwrap()
}

/// The kinetic energy of a free two-link chain with inertias about the proximal joints, and
/// its time derivative: a mechanics-sized expression.
fn kinetic_energy() -> Expr {
    let (t1, t2, w1, w2) = (
        s("theta1", 0),
        s("theta2", 0),
        s("theta1", 1),
        s("theta2", 1),
    );
    let half = Expr::rational(1, 2).unwrap();
    &half * s("I1", 0) * w1.pow(2).unwrap()
        + &half * s("I2", 0) * w2.pow(2).unwrap()
        + &half * s("m2", 0) * s("l1", 0).pow(2).unwrap() * w1.pow(2).unwrap()
        + s("m2", 0) * s("l1", 0) * s("lc2", 0) * &w1 * &w2 * (&t2 - &t1).cos()
}

fn references() -> Vec<(&'static str, Expr)> {
    vec![
        ("theta2_ddot", theta2_ddot()),
        ("bar_height", bar_height()),
        ("kinetic_energy", kinetic_energy()),
        (
            "kinetic_energy_rate",
            kinetic_energy().time_derivative().unwrap(),
        ),
        (
            "roots_and_signs",
            (Expr::int(8).sqrt().unwrap() - s("d", 0))
                .div(&(s("theta1", 0) - s("theta2", 0)).sin())
                .unwrap(),
        ),
    ]
}

#[test]
fn text_and_latex_snapshots() {
    for (name, e) in references() {
        insta::assert_snapshot!(format!("{name}_text"), e.to_string());
        insta::assert_snapshot!(format!("{name}_latex"), e.to_latex());
        assert_eq!(
            Expr::parse(&e.to_string(), &symbols()).unwrap(),
            e,
            "{name} re-reads"
        );
    }
}

#[test]
fn rust_snapshot_shares_subexpressions() {
    let refs = references();
    let outputs: Vec<(&str, &Expr)> = refs.iter().map(|(n, e)| (*n, e)).collect();
    let program = Program::new(outputs).unwrap();
    let code = program.to_rust(&|s: &Symbol| format!("p.{}", s.ident()));
    insta::assert_snapshot!("references_rust", code.block());
    // No sine or cosine of one angle is computed twice.
    let text = code.block();
    for call in [
        "p.theta1.sin()",
        "p.theta1.cos()",
        "p.theta2.sin()",
        "p.theta2.cos()",
    ] {
        assert!(
            text.matches(call).count() <= 1,
            "{call} repeated in\n{text}"
        );
    }
}

/// Builds a sum of products in the given term order, with the factors of each term reversed
/// when `flip` is set.
fn build_in_order(order: &[usize], flip: bool) -> (String, String, String) {
    let terms = [
        vec![s("m2", 0), s("g", 0), s("lc2", 0), s("theta2", 0).cos()],
        vec![s("tau2", 0), s("l1", 0), s("theta1", 0).sin()],
        vec![s("I2", 0), s("theta2", 2)],
        vec![
            Expr::int(-3),
            s("m1", 0),
            (s("theta2", 0) - s("theta1", 0)).sin(),
        ],
    ];
    let sum = Expr::sum(order.iter().map(|&i| {
        let mut f = terms[i].clone();
        if flip {
            f.reverse();
        }
        f.into_iter().fold(Expr::int(1), |acc, x| acc * x)
    }));
    let e = sum.div(&(s("l2", 0) * s("theta2", 0).sin())).unwrap();
    let rust = Program::new([("e", &e)])
        .unwrap()
        .to_rust(&|s: &Symbol| s.ident())
        .block();
    (e.to_string(), e.to_latex(), rust)
}

#[test]
fn output_does_not_depend_on_construction_order_or_interning_history() {
    let first = build_in_order(&[0, 1, 2, 3], false);
    // Another thread has a fresh interner; filling it with other expressions first changes
    // every address and hash-set layout, and the terms arrive in another order.
    let second = std::thread::spawn(|| {
        let noise: Vec<Expr> = (0..500)
            .map(|k| s("d", 0).pow(k % 7 + 1).unwrap() * Expr::int(k))
            .collect();
        drop(noise);
        build_in_order(&[3, 1, 0, 2], true)
    })
    .join()
    .unwrap();
    assert_eq!(first, second);
}
