//! The engine on a mechanics-sized problem: the Lagrangian of a free planar chain of N links
//! (absolute angles, inertias about proximal joints), its equations of motion by
//! differentiation, and their emission as Rust with shared subexpressions.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use liftchain_derive::{Expr, Program, Symbol, Symbols};

struct Chain {
    symbols: Symbols,
    n: usize,
}

impl Chain {
    fn new(n: usize) -> Chain {
        let mut params = vec!["g".to_string()];
        let mut coords = Vec::new();
        for i in 1..=n {
            params.extend([
                format!("m{i}"),
                format!("l{i}"),
                format!("lc{i}"),
                format!("I{i}"),
            ]);
            coords.push(format!("theta{i}"));
        }
        let p: Vec<&str> = params.iter().map(String::as_str).collect();
        let c: Vec<&str> = coords.iter().map(String::as_str).collect();
        Chain {
            symbols: Symbols::new().with(&p, &c, &[]).unwrap(),
            n,
        }
    }

    fn s(&self, name: &str, order: u8) -> Expr {
        Expr::symbol(&self.symbols.lookup(name, order).unwrap())
    }

    fn coord(&self, i: usize, order: u8) -> Symbol {
        self.symbols.lookup(&format!("theta{i}"), order).unwrap()
    }

    /// L = T − V, with T = Σ ½ m v_C² + ½ (I − m lc²) ω² written from the joint velocities.
    fn lagrangian(&self) -> Expr {
        let half = Expr::rational(1, 2).unwrap();
        let (mut vx, mut vy, mut y) = (Expr::int(0), Expr::int(0), Expr::int(0));
        let mut terms = Vec::new();
        for i in 1..=self.n {
            let (th, w) = (
                self.s(&format!("theta{i}"), 0),
                self.s(&format!("theta{i}"), 1),
            );
            let (m, l, lc, inertia) = (
                self.s(&format!("m{i}"), 0),
                self.s(&format!("l{i}"), 0),
                self.s(&format!("lc{i}"), 0),
                self.s(&format!("I{i}"), 0),
            );
            let cvx = &vx - &lc * th.sin() * &w;
            let cvy = &vy + &lc * th.cos() * &w;
            let cy = &y + &lc * th.sin();
            let rot = &inertia - &m * lc.pow(2).unwrap();
            terms.push(
                &half * &m * (cvx.pow(2).unwrap() + cvy.pow(2).unwrap())
                    + &half * rot * w.pow(2).unwrap(),
            );
            terms.push(-(&m * self.s("g", 0) * cy));
            vx = vx - &l * th.sin() * &w;
            vy = vy + &l * th.cos() * &w;
            y = y + &l * th.sin();
        }
        Expr::sum(terms).expand()
    }

    /// d/dt ∂L/∂θ̇ᵢ − ∂L/∂θᵢ for every link.
    fn equations(&self, lagrangian: &Expr) -> Vec<Expr> {
        (1..=self.n)
            .map(|i| {
                lagrangian
                    .diff(&self.coord(i, 1))
                    .time_derivative()
                    .unwrap()
                    - lagrangian.diff(&self.coord(i, 0))
            })
            .collect()
    }
}

fn bench(c: &mut Criterion) {
    for n in [2, 4] {
        let chain = Chain::new(n);
        let lagrangian = chain.lagrangian();
        let equations = chain.equations(&lagrangian);
        let named: Vec<(String, Expr)> = equations
            .iter()
            .enumerate()
            .map(|(i, e)| (format!("eom{i}"), e.clone()))
            .collect();
        let outputs = || named.iter().map(|(n, e)| (n.as_str(), e));
        let program = Program::new(outputs()).unwrap();
        eprintln!(
            "N = {n}: Lagrangian {} ops; equations {} ops as trees, {} once shared",
            lagrangian.op_count(),
            program.tree_op_count(),
            program.op_count()
        );
        c.bench_function(&format!("simplify/lagrangian_n{n}"), |b| {
            b.iter(|| black_box(chain.lagrangian()))
        });
        c.bench_function(&format!("differentiate/equations_n{n}"), |b| {
            b.iter(|| black_box(chain.equations(black_box(&lagrangian))))
        });
        c.bench_function(&format!("emit/rust_n{n}"), |b| {
            b.iter(|| {
                black_box(
                    Program::new(outputs())
                        .unwrap()
                        .to_rust(&|s: &Symbol| s.ident()),
                )
            })
        });
    }
}

// No HTML plots: criterion draws them with plotters, whose fonts this workspace embeds only
// for its own figures.
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = bench
}
criterion_main!(benches);
