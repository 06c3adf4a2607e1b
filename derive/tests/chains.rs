//! Property tests on random chains of 2 to 6 links — with or without the tip on a vertical
//! track, with random point masses and muscles spanning one or more joints: the mass
//! matrix is symmetric and positive definite, Newton–Euler agrees with Lagrange, and the
//! energy balance holds with the constraint force doing no work.

mod common;
mod models;

use std::collections::BTreeMap;

use liftchain_derive::mechanics::{Derivation, Model, PointMass, derive};
use liftchain_derive::{Expr, Relation, Symbol, SymbolKind, Verdict, zero_test};
use proptest::prelude::*;

/// A chain description drawn at random.
#[derive(Debug, Clone)]
struct Spec {
    n: usize,
    track: bool,
    point_mass: Option<usize>,
    /// (from body, to body) pairs; body 0 is the base.
    muscles: Vec<(usize, usize)>,
}

fn spec() -> impl Strategy<Value = Spec> {
    (2usize..=6).prop_flat_map(|n| {
        let muscle = (0..n, 1..=n).prop_filter("two bodies", |(a, b)| a != b);
        (
            Just(n),
            any::<bool>(),
            proptest::option::of(1..=n),
            proptest::collection::vec(muscle, 0..=2),
        )
            .prop_map(|(n, track, point_mass, muscles)| Spec {
                n,
                track,
                point_mass,
                muscles,
            })
    })
}

fn body(i: usize) -> String {
    if i == 0 {
        "base".into()
    } else {
        format!("link{i}")
    }
}

fn build(spec: &Spec) -> Model {
    let mut m = models::chain(spec.n, spec.track);
    if let Some(k) = spec.point_mass {
        m.point_masses.push(PointMass {
            name: "bar".into(),
            link: body(k),
            mass: Expr::symbol(&models::param("mbar")),
        });
    }
    for (k, (a, b)) in spec.muscles.iter().enumerate() {
        m.muscles
            .push(models::muscle(&format!("mus{k}"), &body(*a), &body(*b)));
    }
    m
}

/// Random values for every symbol: physical masses, lengths and inertias (I ≥ m·lc²).
fn point(d: &Derivation, seed: u64) -> BTreeMap<Symbol, f64> {
    let mut rng = fastrand::Rng::with_seed(seed);
    let mut symbols = std::collections::BTreeSet::new();
    for row in &d.mass_matrix {
        row.iter().for_each(|e| symbols.extend(e.symbols()));
    }
    for e in d
        .passive
        .iter()
        .chain(&d.actuation)
        .chain([&d.kinetic_energy, &d.potential_energy])
    {
        symbols.extend(e.symbols());
    }
    let mut p = BTreeMap::new();
    for s in &symbols {
        let v = match s.kind() {
            SymbolKind::Param => 0.2 + rng.f64(),
            SymbolKind::Coord { .. } => 2.0 * rng.f64() - 1.0,
            SymbolKind::Input => 10.0 * (rng.f64() - 0.5),
        };
        p.insert(s.clone(), v);
    }
    for i in 1..=d.coords.len() {
        let (m, lc) = (
            p[&models::param(&format!("m{i}"))],
            p[&models::param(&format!("lc{i}"))],
        );
        p.insert(
            models::param(&format!("I{i}")),
            m * lc * lc + 0.1 * rng.f64(),
        );
    }
    p
}

/// Cholesky succeeds exactly when a symmetric matrix is positive definite.
fn positive_definite(a: &[Vec<f64>]) -> bool {
    let n = a.len();
    let mut l = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in 0..=i {
            let s: f64 = (0..j).map(|k| l[i][k] * l[j][k]).sum();
            if i == j {
                let d = a[i][i] - s;
                if d <= 0.0 {
                    return false;
                }
                l[i][i] = d.sqrt();
            } else {
                l[i][j] = (a[i][j] - s) / l[j][j];
            }
        }
    }
    true
}

proptest! {
    #![proptest_config(common::proptest_config(16, 0x6368_6169))]

    #[test]
    fn mass_matrix_is_symmetric_and_positive_definite(spec in spec(), seed in any::<u64>()) {
        let d = derive(&build(&spec)).unwrap();
        let n = d.coords.len();
        for i in 0..n {
            for j in 0..i {
                prop_assert_eq!(&d.mass_matrix[i][j], &d.mass_matrix[j][i]);
            }
        }
        let p = point(&d, seed);
        let m: Vec<Vec<f64>> = d.mass_matrix.iter().map(|r| r.iter().map(|e| e.eval_at(&p).unwrap()).collect()).collect();
        prop_assert!(positive_definite(&m), "{m:?}");
    }

    #[test]
    fn newton_euler_agrees_with_lagrange(spec in spec()) {
        let d = derive(&build(&spec)).unwrap();
        let lagrange = d.lagrange_residuals().unwrap();
        for (i, (ne, assembled)) in d.newton_euler_residuals().iter().zip(d.residuals()).enumerate() {
            prop_assert_eq!(zero_test(&(ne - &lagrange[i]), &[]).unwrap(), Verdict::Proven, "row {}", i);
            prop_assert_eq!(zero_test(&(ne - &assembled), &[]).unwrap(), Verdict::Proven, "row {} assembled", i);
        }
    }

    #[test]
    fn energy_balance_and_workless_constraints(spec in spec()) {
        let d = derive(&build(&spec)).unwrap();
        let rates = d.rates();
        // d/dt (T + V) = q̇ · (M q̈ − passive), an identity in q, q̇, q̈.
        let energy_rate = (&d.kinetic_energy + &d.potential_energy).time_derivative().unwrap();
        let free = d.unconstrained_residuals();
        let work = Expr::sum(rates.iter().zip(&free).zip(&d.actuation).map(|((r, f), a)| Expr::symbol(r) * (f + a)));
        prop_assert!(zero_test(&(&energy_rate - &work), &[]).unwrap().is_proven());
        // On a motion, M q̈ − passive = actuation + Aᵀλ: so d/dt (T + V) = P + λ A q̇, and
        // A q̇ = 0 along the track: the reaction does no work.
        for c in &d.constraints {
            let n = rates.len();
            let tip_rate = Expr::sum((0..n - 1).map(|i| -(&c.jacobian[i] * Expr::symbol(&rates[i]))))
                .div(&c.jacobian[n - 1])
                .unwrap();
            let along = [Relation::new(&Expr::symbol(&rates[n - 1]), &tip_rate).unwrap()];
            let constraint_power = Expr::symbol(&c.force) * Expr::sum(c.jacobian.iter().zip(&rates).map(|(a, r)| a * Expr::symbol(r)));
            prop_assert!(zero_test(&constraint_power, &along).unwrap().is_proven());
            prop_assert!(!zero_test(&constraint_power, &[]).unwrap().is_proven());
        }
    }
}
