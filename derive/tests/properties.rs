//! Property tests over random expressions: every form the engine produces (canonical,
//! printed and re-parsed, lowered to a CSE'd program) has the value of the expression it
//! came from; derivatives match finite differences; the zero test proves rewrites equal
//! and never proves a non-zero expression zero.

mod common;

use std::collections::BTreeMap;

use liftchain_derive::{Expr, Program, Symbol, Symbols, Verdict, zero_test};
use proptest::prelude::*;

/// A plain expression tree, evaluated directly: the reference the engine is checked against.
#[derive(Debug, Clone)]
enum Raw {
    Int(i32),
    Var(usize),
    Add(Box<Raw>, Box<Raw>),
    Sub(Box<Raw>, Box<Raw>),
    Mul(Box<Raw>, Box<Raw>),
    Neg(Box<Raw>),
    /// p/q · e
    Scale(i32, i32, Box<Raw>),
    Powi(Box<Raw>, u8),
    /// e / (1 + f²): a division whose denominator cannot vanish.
    DivPos(Box<Raw>, Box<Raw>),
    /// √(1 + e²)
    SqrtPos(Box<Raw>),
    Sin(Box<Raw>),
    Cos(Box<Raw>),
}

const NAMES: [&str; 5] = ["a", "b", "x", "y", "z"];

fn symbols() -> Symbols {
    Symbols::new()
        .with(&["a", "b"], &["x", "y", "z"], &[])
        .unwrap()
}

fn sym(i: usize) -> Symbol {
    symbols().lookup(NAMES[i], 0).unwrap()
}

impl Raw {
    /// The value and a bound on the magnitudes summed on the way, so that rounding can be judged.
    fn eval(&self, v: &[f64; 5]) -> (f64, f64) {
        match self {
            Raw::Int(n) => (*n as f64, (*n as f64).abs()),
            Raw::Var(i) => (v[*i], v[*i].abs()),
            Raw::Add(a, b) | Raw::Sub(a, b) => {
                let ((x, mx), (y, my)) = (a.eval(v), b.eval(v));
                (
                    if matches!(self, Raw::Add(..)) {
                        x + y
                    } else {
                        x - y
                    },
                    mx + my,
                )
            }
            Raw::Mul(a, b) => {
                let ((x, mx), (y, my)) = (a.eval(v), b.eval(v));
                (x * y, mx * my)
            }
            Raw::Neg(a) => {
                let (x, m) = a.eval(v);
                (-x, m)
            }
            Raw::Scale(p, q, a) => {
                let (x, m) = a.eval(v);
                let k = *p as f64 / *q as f64;
                (k * x, k.abs() * m)
            }
            Raw::Powi(a, n) => {
                let (x, m) = a.eval(v);
                (x.powi(*n as i32), m.powi(*n as i32))
            }
            Raw::DivPos(a, b) => {
                let ((x, mx), (y, my)) = (a.eval(v), b.eval(v));
                let d = 1.0 + y * y;
                (x / d, mx + (mx * (1.0 + my * my)) / d)
            }
            Raw::SqrtPos(a) => {
                let (x, m) = a.eval(v);
                ((1.0 + x * x).sqrt(), 1.0 + m)
            }
            Raw::Sin(a) => (a.eval(v).0.sin(), 1.0),
            Raw::Cos(a) => (a.eval(v).0.cos(), 1.0),
        }
    }

    /// The same tree built through the engine's constructors.
    fn build(&self) -> Expr {
        match self {
            Raw::Int(n) => Expr::int(*n as i64),
            Raw::Var(i) => Expr::symbol(&sym(*i)),
            Raw::Add(a, b) => a.build() + b.build(),
            Raw::Sub(a, b) => a.build() - b.build(),
            Raw::Mul(a, b) => a.build() * b.build(),
            Raw::Neg(a) => -a.build(),
            Raw::Scale(p, q, a) => Expr::rational(*p as i64, *q as i64).unwrap() * a.build(),
            Raw::Powi(a, n) => a.build().pow(*n as i64).unwrap(),
            Raw::DivPos(a, b) => a.build().div(&(1 + b.build().pow(2).unwrap())).unwrap(),
            Raw::SqrtPos(a) => (1 + a.build().pow(2).unwrap()).sqrt().unwrap(),
            Raw::Sin(a) => a.build().sin(),
            Raw::Cos(a) => a.build().cos(),
        }
    }
}

fn raw() -> impl Strategy<Value = Raw> {
    let leaf = prop_oneof![
        (-3i32..=3).prop_map(Raw::Int),
        (0usize..5).prop_map(Raw::Var)
    ];
    leaf.prop_recursive(4, 24, 2, |inner| {
        let b = || inner.clone().prop_map(Box::new);
        prop_oneof![
            (b(), b()).prop_map(|(x, y)| Raw::Add(x, y)),
            (b(), b()).prop_map(|(x, y)| Raw::Sub(x, y)),
            (b(), b()).prop_map(|(x, y)| Raw::Mul(x, y)),
            b().prop_map(Raw::Neg),
            (-3i32..=3, 1i32..=3, b()).prop_map(|(p, q, x)| Raw::Scale(p, q, x)),
            (b(), 0u8..=3).prop_map(|(x, n)| Raw::Powi(x, n)),
            (b(), b()).prop_map(|(x, y)| Raw::DivPos(x, y)),
            b().prop_map(Raw::SqrtPos),
            b().prop_map(Raw::Sin),
            b().prop_map(Raw::Cos),
        ]
    })
}

fn point() -> impl Strategy<Value = [f64; 5]> {
    (
        0.5f64..2.0,
        0.5f64..2.0,
        -2.0f64..2.0,
        -2.0f64..2.0,
        -2.0f64..2.0,
    )
        .prop_map(|(a, b, x, y, z)| [a, b, x, y, z])
}

fn env(v: &[f64; 5]) -> BTreeMap<Symbol, f64> {
    (0..5).map(|i| (sym(i), v[i])).collect()
}

fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + scale + a.abs())
}

proptest! {
    #![proptest_config(common::proptest_config(300, 0x6c69_6674))]

    #[test]
    fn canonical_form_keeps_the_value(r in raw(), v in point()) {
        let (want, scale) = r.eval(&v);
        prop_assume!(scale < 1e8);
        let got = r.build().eval_at(&env(&v)).unwrap();
        prop_assert!(close(got, want, scale), "{} = {got}, raw {want}", r.build());
    }

    #[test]
    fn text_form_parses_back_to_the_same_expression(r in raw(), v in point()) {
        let e = r.build();
        let back = Expr::parse(&e.to_string(), &symbols()).unwrap();
        prop_assert_eq!(&back, &e, "{} re-read as {}", e, back);
        let (a, b) = (e.eval_at(&env(&v)).unwrap(), back.eval_at(&env(&v)).unwrap());
        prop_assert!(a == b || (a.is_nan() && b.is_nan()));
    }

    #[test]
    fn cse_program_keeps_the_value(r in raw(), s in raw(), v in point()) {
        let (e, f) = (r.build(), s.build());
        let both = &e * &f + e.sin();
        let program = Program::new([("e", &e), ("f", &f), ("both", &both)]).unwrap();
        let got = program.eval_at(&env(&v)).unwrap();
        for (g, x) in got.iter().zip([&e, &f, &both]) {
            let want = x.eval_at(&env(&v)).unwrap();
            let (_, scale) = r.eval(&v);
            let (_, scale2) = s.eval(&v);
            prop_assume!(scale * scale2 < 1e8);
            prop_assert!(close(*g, want, scale * (1.0 + scale2)), "program {g} vs {want} for {x}");
        }
        prop_assert!(program.op_count() <= program.tree_op_count());
    }

    #[test]
    fn derivatives_match_central_differences(r in raw(), v in point(), i in 0usize..5) {
        let e = r.build();
        let d = e.diff(&sym(i)).eval_at(&env(&v)).unwrap();
        // The five-point stencil (truncation error O(h⁴)) at two step sizes: where they
        // disagree the function oscillates too fast for differences to judge, and the case is skipped.
        let stencil = |h: f64| {
            let at = |k: f64| {
                let mut w = v;
                w[i] += k * h;
                r.eval(&w)
            };
            let (f2, f1, b1, b2) = (at(2.0), at(1.0), at(-1.0), at(-2.0));
            let scale = [f2.1, f1.1, b1.1, b2.1].into_iter().fold(0.0, f64::max);
            ((-f2.0 + 8.0 * f1.0 - 8.0 * b1.0 + b2.0) / (12.0 * h), scale)
        };
        let h = 1e-3 * (1.0 + v[i].abs());
        let ((coarse, scale), (fine, _)) = (stencil(h), stencil(h / 2.0));
        let tol = 1e-5 * (1.0 + scale + fine.abs());
        prop_assume!(scale < 1e5 && (coarse - fine).abs() <= tol);
        prop_assert!((d - fine).abs() <= tol, "d/d{} {e} = {d}, differences {fine}", NAMES[i]);
    }

    #[test]
    fn zero_test_proves_rewrites_and_refuses_non_identities(r in raw()) {
        let e = r.build();
        let x = Expr::symbol(&sym(2));
        // e·(sin²x + cos²x) and the expansion of e are e in another form.
        let pythagoras = x.sin().pow(2).unwrap() + x.cos().pow(2).unwrap();
        let same = e.expand() * pythagoras;
        prop_assert_eq!(zero_test(&(&same - &e), &[]).unwrap(), Verdict::Proven, "{} vs {}", same, e);
        // Adding something that never vanishes must not be proven zero.
        let never_zero = &same - &e + x.pow(2).unwrap() + 1;
        let verdict = zero_test(&never_zero, &[]).unwrap();
        prop_assert!(matches!(verdict, Verdict::NonZero { .. }), "{never_zero}: {verdict:?}");
    }
}
