//! Bad input: every mistake a model author can make is an error naming what it is about,
//! never a panic.

mod common;

use std::collections::BTreeMap;

use liftchain_derive::{Error, Expr, Symbol, Symbols};
use proptest::prelude::*;

fn symbols() -> Symbols {
    Symbols::new()
        .with(&["m", "l"], &["x", "theta"], &["tau"])
        .unwrap()
}

fn parse(text: &str) -> Expr {
    Expr::parse(text, &symbols()).unwrap()
}

fn parse_err(text: &str) -> Error {
    Expr::parse(text, &symbols()).unwrap_err()
}

#[test]
fn invalid_and_conflicting_names() {
    for bad in ["", "1x", "a-b", "_θ", "x y"] {
        assert_eq!(
            Symbol::param(bad).unwrap_err(),
            Error::InvalidName {
                name: bad.to_string()
            }
        );
    }
    // Names are Rust identifiers that start with a letter, non-ASCII ones included.
    assert_eq!(Symbol::coord("θ1").unwrap().name(), "θ1");
    let err = Symbols::new().with(&["m"], &["m"], &[]).unwrap_err();
    assert!(
        matches!(&err, Error::ConflictingSymbol { name, .. } if name == "m"),
        "{err}"
    );
    assert!(err.to_string().contains("a parameter") && err.to_string().contains("a coordinate"));
}

#[test]
fn unknown_symbols_are_named() {
    assert_eq!(
        parse_err("m + q"),
        Error::UnknownSymbol { name: "q".into() }
    );
    assert_eq!(
        parse("m*x").eval(&|_| None).unwrap_err(),
        Error::UnknownSymbol { name: "m".into() }
    );
}

#[test]
fn division_by_identically_zero_expressions() {
    let x = parse("x");
    for zero in [
        "0",
        "x - x",
        "sin(x)^2 + cos(x)^2 - 1",
        "(x + 1)^2 - x^2 - 2*x - 1",
    ] {
        let err = x.div(&parse(zero)).unwrap_err();
        assert!(matches!(err, Error::DivisionByZero { .. }), "{zero}: {err}");
    }
    assert!(matches!(
        parse("sin(x)^2 + cos(x)^2 - 1").pow(-2),
        Err(Error::DivisionByZero { .. })
    ));
    assert!(matches!(
        Expr::rational(1, 0),
        Err(Error::DivisionByZero { .. })
    ));
    let err = parse_err("m/(sin(theta)^2 + cos(theta)^2 - 1)");
    assert!(err.to_string().contains("identically zero"), "{err}");
    // A substitution that makes a denominator zero is caught too.
    let s = symbols().lookup("x", 0).unwrap();
    let err = parse("m/x")
        .subs(&BTreeMap::from([(s, Expr::int(0))]))
        .unwrap_err();
    assert_eq!(
        err,
        Error::DivisionByZero {
            denominator: "0".into()
        }
    );
    // A denominator that only vanishes somewhere is fine.
    assert!(x.div(&parse("x - 1")).is_ok());
}

#[test]
fn roots_and_powers_the_engine_does_not_handle() {
    assert_eq!(
        Expr::int(-4).sqrt().unwrap_err(),
        Error::NegativeSqrt {
            radicand: "-4".into()
        }
    );
    let third = liftchain_derive::Rational::new(1.into(), 3.into());
    let err = parse("x").pow_rational(&third).unwrap_err();
    assert_eq!(
        err,
        Error::UnsupportedPower {
            base: "x".into(),
            exponent: "1/3".into()
        }
    );
    assert!(matches!(
        parse_err("x^(1/3)"),
        Error::UnsupportedPower { .. }
    ));
    assert_eq!(Expr::int(4).sqrt().unwrap(), Expr::int(2));
}

#[test]
fn time_derivatives_of_inputs() {
    let err = parse("tau*sin(theta)").time_derivative().unwrap_err();
    assert_eq!(
        err,
        Error::NoTimeDerivative {
            symbol: "tau".into()
        }
    );
    assert_eq!(
        parse_err("tau'"),
        Error::NoTimeDerivative {
            symbol: "tau".into()
        }
    );
    assert_eq!(
        parse_err("m'"),
        Error::NoTimeDerivative { symbol: "m".into() }
    );
}

#[test]
fn parse_errors_give_a_position() {
    for (text, at) in [
        ("x +", 3),
        ("sin(x", 5),
        ("(x", 2),
        ("x ^ m", 4),
        ("x )", 2),
        ("2 $ x", 2),
    ] {
        let err = parse_err(text);
        assert!(
            matches!(err, Error::Parse { position, .. } if position == at),
            "{text}: {err:?}"
        );
    }
    let err = parse_err("foo(x)");
    assert!(err.to_string().contains("unknown function `foo`"), "{err}");
    let err = parse_err("atan2(x)");
    assert!(err.to_string().contains("takes 2"), "{err}");
}

proptest! {
    #![proptest_config(common::proptest_config(256, 7))]
    /// Arbitrary text never panics the parser: it parses or it is an error.
    #[test]
    fn parser_never_panics(text in "[-+*/^(),.' 0-9mlxthetausincoqr]{0,24}") {
        let _ = Expr::parse(&text, &symbols());
    }
}
