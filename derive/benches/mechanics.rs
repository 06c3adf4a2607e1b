//! The mechanics derivation for chains of N = 2 … 8 links with the tip on a vertical track,
//! and for the article's press: time to derive, and the CSE'd operation count of the
//! equations of motion (mass matrix, forcing terms, constraint rows).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use liftchain_derive::Program;
use liftchain_derive::mechanics::{Derivation, derive};

#[path = "../tests/models/mod.rs"]
mod models;

/// The CSE'd and tree operation counts of M, the forcing terms and the constraint rows.
fn op_counts(d: &Derivation) -> (u64, u64) {
    let mut outputs = Vec::new();
    for (i, row) in d.mass_matrix.iter().enumerate() {
        for (j, m) in row.iter().enumerate().filter(|(j, _)| *j >= i) {
            outputs.push((format!("m{i}{j}"), m.clone()));
        }
    }
    for (i, (p, a)) in d.passive.iter().zip(&d.actuation).enumerate() {
        outputs.push((format!("f{i}"), p + a));
    }
    for (k, c) in d.constraints.iter().enumerate() {
        for (i, a) in c.jacobian.iter().enumerate() {
            outputs.push((format!("a{k}{i}"), a.clone()));
        }
        outputs.push((format!("b{k}"), c.velocity_term.clone()));
    }
    let program = Program::new(outputs.iter().map(|(n, e)| (n.as_str(), e))).unwrap();
    (program.op_count(), program.tree_op_count())
}

fn bench(c: &mut Criterion) {
    let press = models::press();
    c.bench_function("derive/press", |b| {
        b.iter(|| black_box(derive(black_box(&press)).unwrap()))
    });
    for n in 2..=8 {
        let model = models::chain(n, true);
        let (cse, tree) = op_counts(&derive(&model).unwrap());
        eprintln!("N = {n}: equations of motion {cse} ops with CSE ({tree} as trees)");
        c.bench_function(&format!("derive/chain_{n}"), |b| {
            b.iter(|| black_box(derive(black_box(&model)).unwrap()))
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
