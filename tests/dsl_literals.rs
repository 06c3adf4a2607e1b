//! Numbers where a parameter goes, and non-ASCII names: a model written with number literals
//! (`0.3`, `6.3e-2`, `-0.02`, `-1e-2`) and the angles `θ1`, `θ2` derives the same equations as
//! the one with those values as parameters, and evaluates the same at the same states.

// `θ` is the only Greek letter here, and rustc warns that it could be confused with another
// script's letter; it is the model's angle on purpose.
#![allow(mixed_script_confusables)]

liftchain::model! {
    /// Every mass, length, inertia, coordinate and locus written as a number.
    mod literal {
        gravity 9.81;
        link upper_arm { angle: θ1, mass: 2.1, length: 0.3, com: 0.15, inertia: 6.3e-2 }
        link forearm { angle: θ2, mass: 1.5, length: 0.28, com: 0.12, inertia: 2.5e-2 }
        joint shoulder: base -> upper_arm, torque tau1;
        joint elbow: upper_arm -> forearm, torque tau2;
        muscle triceps: base(-0.03, -0.02) -> forearm(-0.025, -1e-2), tension f2;
        point_mass plate: forearm.end, mass 20;
        constraint bar_track: forearm.end.x == 0.1, force rx;
        independent θ1;
    }
}

liftchain::model! {
    /// The same model with every value a parameter.
    mod symbolic {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
        link forearm { angle: theta2, mass: m2, length: l2, com: lc2, inertia: i2 }
        joint shoulder: base -> upper_arm, torque tau1;
        joint elbow: upper_arm -> forearm, torque tau2;
        muscle triceps: base(ax, ay) -> forearm(bx, by), tension f2;
        point_mass plate: forearm.end, mass mp;
        constraint bar_track: forearm.end.x == d, force rx;
        independent theta1;
    }
}

/// The values the literal model writes, as the symbolic model's parameters.
fn params() -> symbolic::Params {
    symbolic::Params {
        g: 9.81,
        m1: 2.1,
        l1: 0.3,
        lc1: 0.15,
        i1: 0.063,
        m2: 1.5,
        l2: 0.28,
        lc2: 0.12,
        i2: 0.025,
        ax: -0.03,
        ay: -0.02,
        bx: -0.025,
        by: -0.01,
        mp: 20.0,
        d: 0.1,
    }
}

fn close(what: &str, a: f64, b: f64) {
    assert!(
        (a - b).abs() <= 1e-12 * (1.0 + b.abs()),
        "{what}: literal {a} != symbolic {b}"
    );
}

#[test]
fn numbers_are_constants_not_parameters() {
    assert!(literal::PARAMS.is_empty(), "{:?}", literal::PARAMS);
    assert_eq!(literal::COORDINATES, ["θ1", "θ2"]);
    assert_eq!(symbolic::PARAMS.len(), 15);
    literal::Params {}.validate().unwrap();
    params().validate().unwrap();
}

#[test]
fn a_model_of_literals_evaluates_as_the_model_of_parameters() {
    let (lp, sp) = (literal::Params {}, params());
    let lu = literal::Inputs {
        tau1: 40.0,
        tau2: -25.0,
        f2: 150.0,
    };
    let su = symbolic::Inputs {
        tau1: 40.0,
        tau2: -25.0,
        f2: 150.0,
    };
    for theta in [-1.2, -0.7, -0.2, 0.4] {
        let (lq, lqd) = literal::consistent_state(&lp, theta, 0.8).unwrap();
        let (sq, sqd) = symbolic::consistent_state(&sp, theta, 0.8).unwrap();
        for i in 0..2 {
            close("q", lq[i], sq[i]);
            close("qd", lqd[i], sqd[i]);
        }
        let (lm, sm) = (
            literal::mass_matrix(&lp, &lq),
            symbolic::mass_matrix(&sp, &sq),
        );
        for (a, b) in lm.iter().zip(sm.iter()) {
            close("M", *a, *b);
        }
        let (lf, sf) = (
            literal::forcing(&lp, &lq, &lqd, &lu),
            symbolic::forcing(&sp, &sq, &sqd, &su),
        );
        for i in 0..2 {
            close("forcing", lf[i], sf[i]);
        }
        let (lqdd, ll) = literal::forward_dynamics(&lp, &lq, &lqd, &lu).unwrap();
        let (sqdd, sl) = symbolic::forward_dynamics(&sp, &sq, &sqd, &su).unwrap();
        close("qdd1", lqdd[0], sqdd[0]);
        close("qdd2", lqdd[1], sqdd[1]);
        close("lambda", ll[0], sl[0]);
        close(
            "reduced",
            literal::independent_acceleration(&lp, &lq, &lqd, &lu),
            symbolic::independent_acceleration(&sp, &sq, &sqd, &su),
        );
        close(
            "T",
            literal::kinetic_energy(&lp, &lq, &lqd),
            symbolic::kinetic_energy(&sp, &sq, &sqd),
        );
        close(
            "V",
            literal::potential_energy(&lp, &lq),
            symbolic::potential_energy(&sp, &sq),
        );
    }
    close(
        "end angle",
        literal::end_angle(&lp).unwrap(),
        symbolic::end_angle(&sp).unwrap(),
    );
}
