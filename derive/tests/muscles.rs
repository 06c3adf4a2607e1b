//! Muscles against torque generators: a single-joint muscle moments one joint, a two-joint
//! muscle both, and unlike a torque generator a muscle changes the joint reactions — by
//! exactly its two end forces, applied by hand here.

mod models;

use liftchain_derive::mechanics::{Derivation, Model, derive};
use liftchain_derive::{Expr, Symbol, zero_test};

fn press_with(muscle: (&str, &str, &str)) -> (Derivation, Symbol) {
    let mut m: Model = models::press();
    m.muscles.push(models::muscle(muscle.0, muscle.1, muscle.2));
    let tension = models::input(&format!("f_{}", muscle.0));
    (derive(&m).unwrap(), tension)
}

/// The muscle's share of the moment balance of the subchain from joint j on (Σ_{i ≥ j} Q_i).
fn subchain_moment(d: &Derivation, tension: &Symbol, j: usize) -> Expr {
    Expr::sum(d.actuation[j..].iter().map(|q| q.diff(tension)))
}

fn proven_zero(e: &Expr) -> bool {
    zero_test(e, &[]).unwrap().is_proven()
}

#[test]
fn a_single_joint_muscle_moments_only_its_joint() {
    // Brachialis-like: upper arm → forearm, spanning the elbow only.
    let (d, f) = press_with(("brachialis", "upper_arm", "forearm"));
    assert!(
        proven_zero(&subchain_moment(&d, &f, 0)),
        "no moment about the shoulder: {}",
        subchain_moment(&d, &f, 0)
    );
    assert!(!proven_zero(&subchain_moment(&d, &f, 1)));
    // A shoulder muscle (base → upper arm) moments the shoulder only.
    let (d, f) = press_with(("deltoid", "base", "upper_arm"));
    assert!(!proven_zero(&subchain_moment(&d, &f, 0)));
    assert!(proven_zero(&subchain_moment(&d, &f, 1)));
}

#[test]
fn a_two_joint_muscle_moments_both_joints() {
    // Triceps-long-head-like: base → forearm, spanning shoulder and elbow.
    let (d, f) = press_with(("triceps_long", "base", "forearm"));
    for j in 0..2 {
        assert!(!proven_zero(&subchain_moment(&d, &f, j)), "joint {j}");
    }
}

/// The muscle's force on each end, F·(P_other − P_this)/|P_other − P_this|, from the
/// attachment points' positions.
fn end_forces(d: &Derivation, name: &str, tension: &Symbol) -> ([Expr; 2], [Expr; 2]) {
    let pos = |end: &str| {
        d.points
            .iter()
            .find(|p| p.name == format!("{name}.{end}"))
            .unwrap()
            .position
            .clone()
    };
    let (a, b) = (pos("from"), pos("to"));
    let dx = &b[0] - &a[0];
    let dy = &b[1] - &a[1];
    let length = (dx.pow(2).unwrap() + dy.pow(2).unwrap()).sqrt().unwrap();
    let f = Expr::symbol(tension).div(&length).unwrap();
    ([&f * &dx, &f * &dy], [-(&f * &dx), -(&f * &dy)])
}

#[test]
fn muscles_change_joint_reactions_by_their_end_forces() {
    let plain = derive(&models::press()).unwrap();
    // Φ on a link = Σ m(a − g) − outside forces; a muscle end on the subchain from a body
    // outside it is one more outside force, subtracted. Accelerations are symbols here, so
    // the comparison is of the force terms alone.
    for (name, from, to, changes) in [
        ("brachialis", "upper_arm", "forearm", [false, true]),
        ("triceps_long", "base", "forearm", [true, true]),
        ("deltoid", "base", "upper_arm", [true, false]),
    ] {
        let (d, f) = press_with((name, from, to));
        let (on_from, on_to) = end_forces(&d, name, &f);
        let body = |b: &str| match b {
            "base" => 0,
            "upper_arm" => 1,
            _ => 2,
        };
        for (j, &expect_change) in changes.iter().enumerate() {
            // Which ends act on links j.. from outside.
            let inside = |b: &str| body(b) > j;
            let mut by_hand = plain.joint_reactions[j].force.clone();
            for (end, force, other) in [(from, &on_from, to), (to, &on_to, from)] {
                if inside(end) && !inside(other) {
                    by_hand = [&by_hand[0] - &force[0], &by_hand[1] - &force[1]];
                }
            }
            for (axis, (derived, hand)) in
                d.joint_reactions[j].force.iter().zip(&by_hand).enumerate()
            {
                assert!(
                    proven_zero(&(derived - hand)),
                    "{name}, joint {j}, axis {axis}"
                );
                let changed = !proven_zero(&derived.diff(&f));
                assert_eq!(
                    changed, expect_change,
                    "{name} changes reaction {j}: {derived}"
                );
            }
        }
    }
}

#[test]
fn torque_generators_leave_the_reactions_alone() {
    // The article's point: a joint torque is internal to the chain's force balance.
    let d = derive(&models::press()).unwrap();
    for r in &d.joint_reactions {
        for axis in &r.force {
            for tau in ["tau1", "tau2"] {
                assert!(
                    axis.diff(&models::input(tau)).is_zero(),
                    "{} depends on {tau}",
                    r.joint
                );
            }
        }
    }
}

#[test]
fn the_audit_table_names_each_muscle_length_once() {
    // A two-joint muscle on a three-link chain: its length is one row, and every other row
    // that uses it reads `ell_NAME`; put back, each row is the derivation's own expression.
    let mut m: Model = models::chain(3, true);
    m.muscles.push(models::muscle("triceps", "base", "link2"));
    let d = derive(&m).unwrap();
    let rows = d.equations();
    let (muscle, length) = &d.muscle_lengths[0];
    let first = &rows[0];
    assert_eq!(first.name, format!("muscle_length[{muscle}]"));
    assert_eq!(&first.rhs, length);
    let ell = Symbol::param(&format!("ell_{muscle}")).unwrap();
    let mut named = 0;
    for row in &rows[1..] {
        let inline = row.rhs.subs1(&ell, length).unwrap();
        assert!(
            !inline.contains(&ell) && !row.text().contains("sqrt("),
            "{}: {}",
            row.name,
            row.text()
        );
        named += usize::from(row.rhs.contains(&ell));
        if let Some(i) = row
            .name
            .strip_prefix("actuation[")
            .and_then(|r| r.strip_suffix(']'))
        {
            let i: usize = i.parse().unwrap();
            assert!(proven_zero(&(&inline - &d.actuation[i])), "{}", row.name);
        }
    }
    // The actuation of each coordinate the muscle spans, and the power.
    assert!(named >= 3, "{named} rows name the length");
    assert!(
        first.latex().starts_with("\\ell_{triceps} = \\sqrt"),
        "{}",
        first.latex()
    );
}

#[test]
fn the_point_names_known_before_deriving_are_the_derivations() {
    // The macro sizes `POINTS` from `Model::point_names` before deriving (so that a model
    // with a mistake still has them); the derivation records the same names in that order.
    let mut with_muscle: Model = models::chain(3, true);
    with_muscle
        .muscles
        .push(models::muscle("triceps", "base", "link2"));
    for m in [models::press(), models::chain(2, false), with_muscle] {
        let derived: Vec<String> = derive(&m)
            .unwrap()
            .points
            .iter()
            .map(|p| p.name.clone())
            .collect();
        assert_eq!(derived, m.point_names(), "{}", m.name);
    }
}
