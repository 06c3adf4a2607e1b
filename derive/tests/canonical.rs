//! The canonical form, read as strings: what each input becomes.

use liftchain_derive::{Expr, Symbols};

fn symbols() -> Symbols {
    Symbols::new()
        .with(&["a", "b", "c", "l"], &["x", "y"], &["tau"])
        .unwrap()
}

fn canon(text: &str) -> String {
    Expr::parse(text, &symbols()).unwrap().to_string()
}

#[test]
fn rewrites() {
    for (input, want) in [
        ("x + x + x", "3*x"),
        ("2*x - x - x", "0"),
        ("1/2 + 1/3", "5/6"),
        ("x*x*x/x", "x^2"),
        ("x^2*x^(-1/2)", "x^(3/2)"),
        ("sqrt(x)*sqrt(x)", "x"),
        ("3*(a + b) - 3*a", "3*b"),
        ("-(a - b)", "b - a"),
        ("x*(2*a + 2)", "2*x*(a + 1)"),
        ("x*(b - a)", "-x*(a - b)"),
        ("(2*a + 2)^2", "4*(a + 1)^2"),
        ("(a + 1)^2/(2*a + 2)", "a/2 + 1/2"),
        ("(a*b)^2", "a^2*b^2"),
        ("(a^2)^3", "a^6"),
        ("sqrt(8)", "2*sqrt(2)"),
        ("sqrt(1/2)", "sqrt(2)/2"),
        ("sqrt(2)*sqrt(3)", "sqrt(6)"),
        ("sqrt(4*a)", "2*sqrt(a)"),
        ("sin(-x)", "-sin(x)"),
        ("cos(-x)", "cos(x)"),
        ("sin(y - x)", "-sin(x - y)"),
        ("cos(y - x)", "cos(x - y)"),
        ("sin(0) + cos(0)", "1"),
        ("acos(1)", "0"),
        ("0.25*x", "x/4"),
        ("1.5e-3*x", "3*x/2000"),
        ("2E2 + 1e+1", "210"),
        ("x^0", "1"),
        ("0*(a + b)/x", "0"),
    ] {
        assert_eq!(canon(input), want, "{input}");
    }
}

#[test]
fn products_of_sums_are_not_expanded() {
    // (x + 1)(x + 2)…(x + 20) stays a product of 20 sums; expanded it would hold 21 terms
    // of degree up to 20. Only `expand` multiplies it out.
    let symbols = symbols();
    let x = Expr::symbol(&symbols.lookup("x", 0).unwrap());
    let product = (1..=20).fold(Expr::int(1), |acc, k| acc * (&x + k));
    assert_eq!(product.op_count(), 20 + 19);
    let expanded = product.expand();
    assert!(
        matches!(expanded.view(), liftchain_derive::View::Add { terms, .. } if terms.len() == 20)
    );
    assert!(
        liftchain_derive::equal(&product, &expanded, &[])
            .unwrap()
            .is_proven()
    );
}

#[test]
fn equal_expressions_are_one_node() {
    let a = Expr::parse("sin(x)*a + b", &symbols()).unwrap();
    let b = Expr::parse("b + a*sin(x)", &symbols()).unwrap();
    assert_eq!(a, b);
    assert_ne!(a, Expr::parse("b + a*sin(y)", &symbols()).unwrap());
}

#[test]
fn sines_and_cosines_of_angle_combinations_expand_in_given_values() {
    use liftchain_derive::Symbol;
    use std::collections::BTreeMap;
    let sy = symbols();
    let (x, y) = (sy.lookup("x", 0).unwrap(), sy.lookup("y", 0).unwrap());
    let local = |n: &str| Expr::symbol(&Symbol::placeholder(n));
    let angles = [
        (x.clone(), local("sx"), local("cx")),
        (y.clone(), local("sy"), local("cy")),
    ];
    let e = Expr::parse(
        "a*sin(x - y) + cos(2*x)*sin(y) - cos(x + 2*y) + sin(x + l)",
        &sy,
    )
    .unwrap();
    let r = e.with_trig(&angles).unwrap();
    // Only the sine of a combination with a parameter in it is left.
    let text = r.to_string();
    assert_eq!(
        text.matches("sin(").count() + text.matches("cos(").count(),
        1,
        "{text}"
    );
    assert!(text.contains("sin(l + x)"), "{text}");
    let mut rng = fastrand::Rng::with_seed(7);
    for _ in 0..200 {
        let (xv, yv, av, lv) = (
            rng.f64() * 6.0 - 3.0,
            rng.f64() * 6.0 - 3.0,
            rng.f64(),
            rng.f64(),
        );
        let mut at = BTreeMap::new();
        for (name, v) in [("a", av), ("l", lv)] {
            at.insert(sy.lookup(name, 0).unwrap(), v);
        }
        at.insert(x.clone(), xv);
        at.insert(y.clone(), yv);
        for (name, v) in [
            ("sx", xv.sin()),
            ("cx", xv.cos()),
            ("sy", yv.sin()),
            ("cy", yv.cos()),
        ] {
            at.insert(Symbol::placeholder(name), v);
        }
        let (want, got) = (e.eval_at(&at).unwrap(), r.eval_at(&at).unwrap());
        assert!(
            (want - got).abs() <= 1e-12 * (1.0 + want.abs()),
            "{want} vs {got}"
        );
    }
}
