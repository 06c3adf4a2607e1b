//! The three-link variant: upper arm, forearm and hand with a wrist joint, the hand's end
//! on the vertical track, and a two-joint muscle. It derives with no special case and
//! passes the same checks as the two-link model.

mod models;

use liftchain_derive::mechanics::{Model, derive};
use liftchain_derive::{Expr, zero_test};

fn wrist_model() -> Model {
    let mut m = models::press();
    m.name = "three_link_press".into();
    m.independent = None;
    m.links.push(models::link("hand", 3));
    m.joints
        .push(models::joint("wrist", "forearm", "hand", "tau3"));
    m.constraints = vec![models::bar_track("hand")];
    m.muscles
        .push(models::muscle("triceps_long", "base", "forearm"));
    m
}

#[test]
fn derives_like_any_chain() {
    let d = derive(&wrist_model()).unwrap();
    assert_eq!(d.coords.len(), 3);
    assert_eq!(d.constraints.len(), 1);
    assert!(
        d.reduced.is_none(),
        "two degrees of freedom have no reduced form"
    );
    // Newton–Euler = Lagrange, row by row.
    for (ne, lagrange) in d
        .newton_euler_residuals()
        .iter()
        .zip(d.lagrange_residuals().unwrap())
    {
        assert!(zero_test(&(ne - &lagrange), &[]).unwrap().is_proven());
    }
    // The constraint row is the hand's end: l1 cos θ1 + l2 cos θ2 + l3 cos θ3 − d.
    let g = &d.constraints[0].residual;
    let want = Expr::parse(
        "l1*cos(theta1) + l2*cos(theta2) + l3*cos(theta3) - d",
        &liftchain_derive::Symbols::new()
            .with(
                &["l1", "l2", "l3", "d"],
                &["theta1", "theta2", "theta3"],
                &[],
            )
            .unwrap(),
    )
    .unwrap();
    assert_eq!(g, &want);
    // M is symmetric; the wrist torque acts on the hand and back on the forearm only.
    for i in 0..3 {
        for j in 0..3 {
            assert_eq!(d.mass_matrix[i][j], d.mass_matrix[j][i]);
        }
    }
    let tau3 = models::input("tau3");
    let on: Vec<Expr> = d.actuation.iter().map(|q| q.diff(&tau3)).collect();
    assert_eq!(on, vec![Expr::int(0), Expr::int(-1), Expr::int(1)]);
}

#[test]
fn asking_for_a_reduced_form_of_two_degrees_of_freedom_is_an_error() {
    let mut m = wrist_model();
    m.independent = Some(liftchain_derive::Symbol::coord("theta1").unwrap());
    let errors = derive(&m).unwrap_err();
    assert_eq!(errors.len(), 1);
    assert!(
        errors[0]
            .message
            .contains("two links and one scalar constraint"),
        "{}",
        errors[0]
    );
}

#[test]
fn energy_balance_holds() {
    // d/dt (T + V) = q̇ · (M q̈ − passive): the same identity the random chains satisfy.
    let d = derive(&wrist_model()).unwrap();
    let rate = (&d.kinetic_energy + &d.potential_energy)
        .time_derivative()
        .unwrap();
    let free = d.unconstrained_residuals();
    let work = Expr::sum(
        d.rates()
            .iter()
            .zip(&free)
            .zip(&d.actuation)
            .map(|((r, f), a)| Expr::symbol(r) * (f + a)),
    );
    assert!(zero_test(&(rate - work), &[]).unwrap().is_proven());
}
