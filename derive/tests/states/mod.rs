//! Random states of the article's press that satisfy its constraint, shared by the tests
//! that compare derived or generated forms with the transcriptions.
#![allow(dead_code)]

use std::collections::BTreeMap;

use liftchain_derive::Symbol;

use super::transcriptions as t;
use super::transcriptions::s;

/// A random state of the press that satisfies the constraint and its derivatives: lengths
/// and masses of human size (link 2 carrying half a bar), θ1 where the track is reachable
/// with the elbow above it, θ̇2 and θ̈2 from (3) and (4).
pub fn feasible_states(count: usize) -> Vec<BTreeMap<Symbol, f64>> {
    let mut rng = fastrand::Rng::with_seed(2025);
    let (eq3, eq4) = (t::parse(t::EQ3), t::parse(t::EQ4));
    let mut out = Vec::with_capacity(count);
    while out.len() < count {
        let mut p = BTreeMap::new();
        let mut set = |n: &str, v: f64| {
            p.insert(s(n, 0), v);
        };
        let (l1, l2) = (0.25 + 0.1 * rng.f64(), 0.3 + 0.15 * rng.f64());
        let (m1, m2) = (1.5 + 1.5 * rng.f64(), 20.0 + 40.0 * rng.f64());
        let (lc1, lc2) = (l1 * (0.4 + 0.2 * rng.f64()), l2 * (0.5 + 0.4 * rng.f64()));
        for (n, v) in [
            ("l1", l1),
            ("l2", l2),
            ("m1", m1),
            ("m2", m2),
            ("lc1", lc1),
            ("lc2", lc2),
        ] {
            set(n, v);
        }
        set("I1", m1 * lc1 * lc1 + 0.05 * rng.f64());
        set("I2", m2 * lc2 * lc2 + 0.05 * rng.f64());
        set("g", 9.81);
        let d = (0.02 + 0.88 * rng.f64()) * (l1 + l2);
        set("d", d);
        set("k", -rng.f64());
        let theta1 = std::f64::consts::PI * (rng.f64() - 0.5);
        let cos2 = (d - l1 * theta1.cos()) / l2;
        if cos2.abs() > 0.999 {
            continue;
        }
        set("theta1", theta1);
        set("theta2", cos2.acos());
        for (n, v) in [("tau1", 200.0), ("tau2", 200.0), ("rx", 200.0)] {
            set(n, v * (rng.f64() - 0.5));
        }
        p.insert(s("theta1", 1), 6.0 * (rng.f64() - 0.5));
        p.insert(s("theta1", 2), 20.0 * (rng.f64() - 0.5));
        let rate = eq3.eval_at(&p).unwrap();
        p.insert(s("theta2", 1), rate);
        let acc = eq4.eval_at(&p).unwrap();
        p.insert(s("theta2", 2), acc);
        out.push(p);
    }
    out
}
