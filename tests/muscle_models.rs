//! Muscles in every model: a one-joint muscle, a two-joint muscle and a point mass, alone, in
//! pairs and all three, on two links with and without `independent` and on three links. Each model
//! compiles, and its generated forward dynamics agree with (a) a numerical Lagrangian route
//! built only from its energies and the muscles' lengths, Qᵢ = −f ∂L/∂θᵢ, and (b) the plain
//! chain under the equivalent joint torques; the reduced forms agree with the KKT dynamics,
//! and the statics hold the chain still together with the tensions.

use liftchain::{ChainModel, OneDofModel};

macro_rules! two_links {
    ($name:ident { $($extra:tt)* }) => {
        liftchain::model! {
            mod $name {
                gravity g;
                link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
                link forearm { angle: theta2, mass: m2, length: l2, com: lc2, inertia: i2 }
                joint shoulder: base -> upper_arm, torque tau1;
                joint elbow: upper_arm -> forearm, torque tau2;
                constraint bar_track: forearm.end.x == d, force rx;
                $($extra)*
            }
        }
    };
}

macro_rules! three_links {
    ($name:ident { $($extra:tt)* }) => {
        liftchain::model! {
            mod $name {
                gravity g;
                link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
                link forearm { angle: theta2, mass: m2, length: l2, com: lc2, inertia: i2 }
                link hand { angle: theta3, mass: m3, length: l3, com: lc3, inertia: i3 }
                joint shoulder: base -> upper_arm, torque tau1;
                joint elbow: upper_arm -> forearm, torque tau2;
                joint wrist: forearm -> hand, torque tau3;
                constraint bar_track: hand.end.x == d, force rx;
                $($extra)*
            }
        }
    };
}

// A brachialis-like one-joint line (upper arm → forearm), a triceps-long-head-like
// two-joint line (shoulder girdle → behind the elbow), and a plate at the forearm's end.
two_links!(plain2 {});
two_links!(one_joint2 { muscle brachialis: upper_arm(0.2, 0.02) -> forearm(0.04, 0.015), tension f1; });
two_links!(two_joint2 { muscle triceps: base(-0.03, -0.02) -> forearm(-0.025, -0.01), tension f2; });
two_links!(mass2 { point_mass plate: forearm.end, mass mp; });
two_links!(muscles2 {
    muscle brachialis: upper_arm(0.2, 0.02) -> forearm(0.04, 0.015), tension f1;
    muscle triceps: base(-0.03, -0.02) -> forearm(-0.025, -0.01), tension f2;
});
two_links!(one_joint_mass2 {
    muscle brachialis: upper_arm(0.2, 0.02) -> forearm(0.04, 0.015), tension f1;
    point_mass plate: forearm.end, mass mp;
});
two_links!(two_joint_mass2 {
    muscle triceps: base(-0.03, -0.02) -> forearm(-0.025, -0.01), tension f2;
    point_mass plate: forearm.end, mass mp;
});
two_links!(all2 {
    muscle brachialis: upper_arm(0.2, 0.02) -> forearm(0.04, 0.015), tension f1;
    muscle triceps: base(-0.03, -0.02) -> forearm(-0.025, -0.01), tension f2;
    point_mass plate: forearm.end, mass mp;
});
two_links!(plain2i { independent theta1; });
two_links!(one_joint2i {
    muscle brachialis: upper_arm(0.2, 0.02) -> forearm(0.04, 0.015), tension f1;
    independent theta1;
});
two_links!(two_joint2i {
    muscle triceps: base(-0.03, -0.02) -> forearm(-0.025, -0.01), tension f2;
    independent theta1;
});
two_links!(mass2i { point_mass plate: forearm.end, mass mp; independent theta1; });
two_links!(all2i {
    muscle brachialis: upper_arm(0.2, 0.02) -> forearm(0.04, 0.015), tension f1;
    muscle triceps: base(-0.03, -0.02) -> forearm(-0.025, -0.01), tension f2;
    point_mass plate: forearm.end, mass mp;
    independent theta1;
});
three_links!(plain3 {});
three_links!(one_joint3 { muscle brachialis: upper_arm(0.2, 0.02) -> forearm(0.04, 0.015), tension f1; });
three_links!(two_joint3 { muscle triceps: base(-0.03, -0.02) -> forearm(-0.025, -0.01), tension f2; });
three_links!(mass3 { point_mass plate: hand.end, mass mp; });
three_links!(muscles3 {
    muscle brachialis: upper_arm(0.2, 0.02) -> forearm(0.04, 0.015), tension f1;
    muscle triceps: base(-0.03, -0.02) -> forearm(-0.025, -0.01), tension f2;
});
three_links!(one_joint_mass3 {
    muscle brachialis: upper_arm(0.2, 0.02) -> forearm(0.04, 0.015), tension f1;
    point_mass plate: hand.end, mass mp;
});
three_links!(two_joint_mass3 {
    muscle triceps: base(-0.03, -0.02) -> forearm(-0.025, -0.01), tension f2;
    point_mass plate: hand.end, mass mp;
});
three_links!(all3 {
    muscle brachialis: upper_arm(0.2, 0.02) -> forearm(0.04, 0.015), tension f1;
    muscle triceps: base(-0.03, -0.02) -> forearm(-0.025, -0.01), tension f2;
    point_mass plate: hand.end, mass mp;
});

/// Illustrative values (an adult arm): the point of the tests is agreement, not realism.
macro_rules! params {
    (2, $m:ident $(, $f:ident : $v:expr)*) => {
        $m::Params {
            g: 9.81, m1: 2.0, l1: 0.30, lc1: 0.13, i1: 2.0 * 0.13 * 0.13 + 0.013,
            m2: 1.5, l2: 0.28, lc2: 0.12, i2: 1.5 * 0.12 * 0.12 + 0.008, d: 0.25,
            $($f: $v,)*
        }
    };
    (3, $m:ident $(, $f:ident : $v:expr)*) => {
        $m::Params {
            g: 9.81, m1: 2.0, l1: 0.30, lc1: 0.13, i1: 2.0 * 0.13 * 0.13 + 0.013,
            m2: 1.5, l2: 0.26, lc2: 0.11, i2: 1.5 * 0.11 * 0.11 + 0.006,
            m3: 0.5, l3: 0.08, lc3: 0.05, i3: 0.5 * 0.05 * 0.05 + 0.0004, d: 0.25,
            $($f: $v,)*
        }
    };
}

/// The inputs by name in `M::INPUTS` order: torques and tensions of one state.
fn inputs<M: ChainModel>(values: &[(&str, f64)]) -> Vec<f64> {
    M::INPUTS
        .iter()
        .map(|n| values.iter().find(|(k, _)| k == n).map_or(0.0, |(_, v)| *v))
        .collect()
}

const TORQUES: [(&str, f64); 3] = [("tau1", 40.0), ("tau2", -18.0), ("tau3", 3.0)];
const TENSIONS: [(&str, f64); 2] = [("f1", 300.0), ("f2", 450.0)];

/// A state on the track: the dependent angle from Newton, the rates from A q̇ = 0.
fn state<M: ChainModel>(p: &M::Params, q: &[f64], qd: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let (mut q, mut qd) = (q.to_vec(), qd.to_vec());
    M::on_constraints(p, &mut q, &mut qd, &[1]).unwrap();
    (q, qd)
}

fn dynamics<M: ChainModel>(
    p: &M::Params,
    q: &[f64],
    qd: &[f64],
    u: &[f64],
) -> (Vec<f64>, Vec<f64>) {
    let (mut qdd, mut lambda) = (vec![0.0; q.len()], vec![0.0; M::REACTIONS.len()]);
    M::forward_dynamics(p, q, qd, u, &mut qdd, &mut lambda).unwrap();
    (qdd, lambda)
}

/// The length of muscle `name` (m), from its ends' positions.
fn length<M: ChainModel>(p: &M::Params, q: &[f64], name: &str) -> f64 {
    let end = |e: &str| {
        let i = M::POINTS
            .iter()
            .position(|x| *x == format!("{name}.{e}"))
            .unwrap();
        let z = vec![0.0; q.len()];
        M::point_kinematics(p, q, &z, &z, i)[0]
    };
    let (a, b) = (end("from"), end("to"));
    (b[0] - a[0]).hypot(b[1] - a[1])
}

/// Central differences of f along the unit vector i, at step h.
fn partial(f: impl Fn(&[f64]) -> f64, x: &[f64], i: usize, h: f64) -> f64 {
    let (mut a, mut b) = (x.to_vec(), x.to_vec());
    a[i] += h;
    b[i] -= h;
    (f(&a) - f(&b)) / (2.0 * h)
}

/// The muscles' generalised forces Qᵢ = −Σ f ∂L/∂θᵢ, by central differences of the lengths.
fn muscle_forces<M: ChainModel>(p: &M::Params, q: &[f64], u: &[f64]) -> Vec<f64> {
    (0..q.len())
        .map(|i| {
            TENSIONS
                .iter()
                .filter(|(n, _)| M::INPUTS.contains(n))
                .map(|&(n, _)| {
                    let muscle = if n == "f1" { "brachialis" } else { "triceps" };
                    let f = u[M::INPUTS.iter().position(|x| *x == n).unwrap()];
                    -f * partial(|q| length::<M>(p, q, muscle), q, i, 1e-6)
                })
                .sum()
        })
        .collect()
}

/// (a): M q̈ + Ṁ q̇ − ∂T/∂q + ∂V/∂q − Q − Aᵀλ, from T, V, the torques' power and the muscles'
/// lengths alone (the generated M, forcing and Newton–Euler terms are not used), relative
/// to the size of its terms.
fn lagrange_residual<M: ChainModel>(p: &M::Params, q: &[f64], qd: &[f64], u: &[f64]) -> f64 {
    let n = q.len();
    let (qdd, lambda) = dynamics::<M>(p, q, qd, u);
    let e =
        |i: usize, s: f64| -> Vec<f64> { (0..n).map(|k| if k == i { s } else { 0.0 }).collect() };
    let t = |q: &[f64], v: &[f64]| M::kinetic_energy(p, q, v);
    // The momentum ∂T/∂q̇ᵢ = (M q̇)ᵢ, exact for a quadratic T.
    let momentum = |q: &[f64], i: usize| {
        let (a, b): (Vec<f64>, Vec<f64>) = (
            qd.iter().zip(e(i, 1.0)).map(|(x, y)| x + y).collect(),
            qd.iter().zip(e(i, 1.0)).map(|(x, y)| x - y).collect(),
        );
        (t(q, &a) - t(q, &b)) / 2.0
    };
    let mass = |i: usize, j: usize| {
        let sum: Vec<f64> = e(i, 1.0)
            .iter()
            .zip(e(j, 1.0))
            .map(|(a, b)| a + b)
            .collect();
        t(q, &sum) - t(q, &e(i, 1.0)) - t(q, &e(j, 1.0))
    };
    let mut a = vec![0.0; M::REACTIONS.len() * n];
    M::constraint_jacobian(p, q, &mut a);
    let torques_only: Vec<f64> = M::INPUTS
        .iter()
        .zip(u)
        .map(|(name, v)| if name.starts_with("tau") { *v } else { 0.0 })
        .collect();
    let muscles = muscle_forces::<M>(p, q, u);
    let h = 1e-6;
    let (mut worst, mut scale) = (0.0f64, 1.0f64);
    for i in 0..n {
        let inertial: f64 = (0..n).map(|j| if i == j { 2.0 * t(q, &e(i, 1.0)) } else { mass(i, j) } * qdd[j]).sum();
        // Ṁ q̇ = d(M q̇)/dt along q̇ at fixed q̇.
        let along = |s: f64| -> Vec<f64> { q.iter().zip(qd).map(|(x, v)| x + s * v).collect() };
        let mdot = (momentum(&along(h), i) - momentum(&along(-h), i)) / (2.0 * h);
        let dt = partial(|x| t(x, qd), q, i, h);
        let dv = partial(|x| M::potential_energy(p, x), q, i, h);
        let torque = M::actuator_power(p, q, &e(i, 1.0), &torques_only);
        let reaction: f64 = (0..lambda.len()).map(|c| a[c * n + i] * lambda[c]).sum();
        let r = inertial + mdot - dt + dv - torque - muscles[i] - reaction;
        worst = worst.max(r.abs());
        scale = scale
            .max(inertial.abs())
            .max(dv.abs())
            .max(torque.abs())
            .max(muscles[i].abs());
    }
    worst / scale
}

/// (b): the plain chain `P` under the joint torques plus the muscles' equivalent joint
/// torques τⱼ = Σ_{k ≥ j} Qₖ (each joint's torque acts on its child and, reversed, on its
/// parent) has the same q̈ and λ.
fn equivalent_torques<M: ChainModel, P: ChainModel>(
    p: &M::Params,
    plain: &P::Params,
    q: &[f64],
    qd: &[f64],
    u: &[f64],
) -> f64 {
    let (qdd, lambda) = dynamics::<M>(p, q, qd, u);
    let muscles = muscle_forces::<M>(p, q, u);
    let n = q.len();
    let up: Vec<f64> = (0..n)
        .map(|j| u[j] + muscles[j..].iter().sum::<f64>())
        .collect();
    let (pdd, plambda) = dynamics::<P>(plain, q, qd, &up);
    // q̈ and λ each against their own scale, so that the reaction's size hides no error in q̈.
    let gap = |a: &[f64], b: &[f64]| {
        let scale = a.iter().fold(1.0f64, |m, x| m.max(x.abs()));
        a.iter()
            .zip(b)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
            / scale
    };
    gap(&qdd, &pdd).max(gap(&lambda, &plambda))
}

/// A few states on the constraints; `q` starts the Newton solve of the dependent angle.
fn states<M: ChainModel>(p: &M::Params, q: &[f64]) -> Vec<(Vec<f64>, Vec<f64>)> {
    [(0.0, 0.0), (0.15, 1.3), (-0.1, -0.7)]
        .iter()
        .map(|&(s, w)| {
            let guess: Vec<f64> = q
                .iter()
                .enumerate()
                .map(|(i, x)| x + if i == 0 { s } else { 0.0 })
                .collect();
            let rates: Vec<f64> = (0..q.len()).map(|i| w * (1.0 - 0.4 * i as f64)).collect();
            state::<M>(p, &guess, &rates)
        })
        .collect()
}

/// Check (a) at a few states: the generated dynamics against the Lagrangian route.
fn lagrange_agrees<M: ChainModel>(p: &M::Params, q: &[f64]) {
    // The tensions are the inputs' last, as many as the muscles declared.
    let declared = TENSIONS
        .iter()
        .filter(|(n, _)| M::INPUTS.contains(n))
        .count();
    assert_eq!(M::TENSIONS, declared, "{}", M::NAME);
    let last = &M::INPUTS[M::INPUTS.len() - M::TENSIONS..];
    assert!(
        last.iter().all(|n| n.starts_with('f')),
        "{}: {last:?}",
        M::NAME
    );
    let u = inputs::<M>(&[TORQUES.as_slice(), TENSIONS.as_slice()].concat());
    for (q, qd) in states::<M>(p, q) {
        let lagrange = lagrange_residual::<M>(p, &q, &qd, &u);
        assert!(
            lagrange <= 1e-8,
            "{}: Lagrange residual {lagrange:e}",
            M::NAME
        );
        sample_agrees::<M>(p, &q, &qd, &u);
    }
}

/// The fused `sample` (one set of sines and cosines) gives what the separate functions do.
fn sample_agrees<M: ChainModel>(p: &M::Params, q: &[f64], qd: &[f64], u: &[f64]) {
    let (qdd, lambda) = dynamics::<M>(p, q, qd, u);
    let n = q.len();
    let mut separate = vec![[0.0; 2]; n];
    M::joint_reactions(p, q, qd, &qdd, u, &lambda, &mut separate);
    let energies = [M::kinetic_energy(p, q, qd), M::potential_energy(p, q)];
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
    for point in 0..M::POINTS.len() {
        let mut fused = vec![[f64::NAN; 2]; n];
        let (kinetic, potential, kinematics) =
            M::sample(p, q, qd, &qdd, u, &lambda, point, &mut fused);
        let fused_energies = [kinetic, potential];
        let pairs = (fused.iter().flatten()).zip(separate.iter().flatten());
        let pairs = pairs.chain(fused_energies.iter().zip(&energies));
        let along = M::point_kinematics(p, q, qd, &qdd, point);
        let pairs = pairs.chain(kinematics.iter().flatten().zip(along.iter().flatten()));
        for (a, b) in pairs {
            assert!(close(*a, *b), "{} point {point}: {a} against {b}", M::NAME);
        }
    }
}

/// Both checks at a few states: (a), and (b) the plain chain `P` under the equivalent torques.
fn chain_agrees<M: ChainModel, P: ChainModel>(p: &M::Params, plain: &P::Params, q: &[f64]) {
    lagrange_agrees::<M>(p, q);
    let u = inputs::<M>(&[TORQUES.as_slice(), TENSIONS.as_slice()].concat());
    for (q, qd) in states::<M>(p, q) {
        let plain_gap = equivalent_torques::<M, P>(p, plain, &q, &qd, &u);
        assert!(
            plain_gap <= 1e-8,
            "{}: plain chain differs by {plain_gap:e}",
            M::NAME
        );
    }
}

/// The reduced forms against the KKT dynamics, and the statics with the tensions.
fn reduced_agrees<M: OneDofModel>(p: &M::Params) {
    let tensions = inputs::<M>(&TENSIONS);
    for theta in [-0.6, -0.3, 0.1] {
        let (mut q, mut qd) = (vec![0.0; 2], vec![0.0; 2]);
        M::consistent_state(p, theta, 1.1, &mut q, &mut qd).unwrap();
        let u = inputs::<M>(&[TORQUES.as_slice(), TENSIONS.as_slice()].concat());
        let (qdd, _) = dynamics::<M>(p, &q, &qd, &u);
        let alpha = M::independent_acceleration(p, &q, &qd, &u);
        let [rates, _] = M::reduced_rates(p, theta, 1.1, &u).unwrap();
        let scale = 1.0 + qdd[0].abs();
        assert!(
            (alpha - qdd[0]).abs() <= 1e-9 * scale && (rates - qdd[0]).abs() <= 1e-9 * scale,
            "{}",
            M::NAME
        );
        // At rest, the static torques with the tensions hold the chain still.
        M::consistent_state(p, theta, 0.0, &mut q, &mut qd).unwrap();
        let k = -0.4;
        let tau = M::static_torque_ratio(p, &q, &tensions, k);
        let mut held = tensions.clone();
        held[M::TORQUE] = tau;
        held[M::OTHER_TORQUE] = k * tau;
        let (rest, _) = dynamics::<M>(p, &q, &qd, &held);
        assert!(
            rest.iter().all(|a| a.abs() <= 1e-9),
            "{}: {rest:?}",
            M::NAME
        );
        let mut alone = tensions.clone();
        alone[M::OTHER_TORQUE] = M::static_other_alone(p, &q, &tensions);
        let (rest, _) = dynamics::<M>(p, &q, &qd, &alone);
        assert!(
            rest.iter().all(|a| a.abs() <= 1e-9),
            "{}: {rest:?}",
            M::NAME
        );
    }
}

const Q2: [f64; 2] = [-0.5, 1.2];
const Q3: [f64; 3] = [-0.5, 1.0, 1.6];

#[test]
fn two_links_with_muscles_and_a_point_mass() {
    let plain = params!(2, plain2);
    lagrange_agrees::<plain2::Model>(&plain, &Q2);
    chain_agrees::<one_joint2::Model, plain2::Model>(&params!(2, one_joint2), &plain, &Q2);
    chain_agrees::<two_joint2::Model, plain2::Model>(&params!(2, two_joint2), &plain, &Q2);
    // A point mass is not a muscle: its plain chain carries it in link 2.
    let (m2, lc2, i2) = (
        1.5 + 4.0,
        (1.5 * 0.12 + 4.0 * 0.28) / 5.5,
        1.5 * 0.12 * 0.12 + 0.008 + 4.0 * 0.28 * 0.28,
    );
    let heavy = plain2::Params {
        m2,
        lc2,
        i2,
        ..plain
    };
    chain_agrees::<mass2::Model, plain2::Model>(&params!(2, mass2, mp: 4.0), &heavy, &Q2);
    chain_agrees::<muscles2::Model, plain2::Model>(&params!(2, muscles2), &plain, &Q2);
    chain_agrees::<one_joint_mass2::Model, plain2::Model>(
        &params!(2, one_joint_mass2, mp: 4.0),
        &heavy,
        &Q2,
    );
    chain_agrees::<two_joint_mass2::Model, plain2::Model>(
        &params!(2, two_joint_mass2, mp: 4.0),
        &heavy,
        &Q2,
    );
    chain_agrees::<all2::Model, plain2::Model>(&params!(2, all2, mp: 4.0), &heavy, &Q2);
}

#[test]
fn two_links_with_independent_have_reduced_forms_with_muscles() {
    let plain = params!(2, plain2i);
    let (m2, lc2, i2) = (
        1.5 + 4.0,
        (1.5 * 0.12 + 4.0 * 0.28) / 5.5,
        1.5 * 0.12 * 0.12 + 0.008 + 4.0 * 0.28 * 0.28,
    );
    let heavy = plain2i::Params {
        m2,
        lc2,
        i2,
        ..plain
    };
    chain_agrees::<one_joint2i::Model, plain2i::Model>(&params!(2, one_joint2i), &plain, &Q2);
    chain_agrees::<two_joint2i::Model, plain2i::Model>(&params!(2, two_joint2i), &plain, &Q2);
    chain_agrees::<mass2i::Model, plain2i::Model>(&params!(2, mass2i, mp: 4.0), &heavy, &Q2);
    chain_agrees::<all2i::Model, plain2i::Model>(&params!(2, all2i, mp: 4.0), &heavy, &Q2);
    reduced_agrees::<plain2i::Model>(&plain);
    reduced_agrees::<one_joint2i::Model>(&params!(2, one_joint2i));
    reduced_agrees::<two_joint2i::Model>(&params!(2, two_joint2i));
    reduced_agrees::<mass2i::Model>(&params!(2, mass2i, mp: 4.0));
    reduced_agrees::<all2i::Model>(&params!(2, all2i, mp: 4.0));
}

#[test]
fn three_links_with_muscles_and_a_point_mass() {
    let plain = params!(3, plain3);
    let (m3, lc3, i3) = (
        0.5 + 4.0,
        (0.5 * 0.05 + 4.0 * 0.08) / 4.5,
        0.5 * 0.05 * 0.05 + 0.0004 + 4.0 * 0.08 * 0.08,
    );
    let heavy = plain3::Params {
        m3,
        lc3,
        i3,
        ..plain
    };
    chain_agrees::<one_joint3::Model, plain3::Model>(&params!(3, one_joint3), &plain, &Q3);
    chain_agrees::<two_joint3::Model, plain3::Model>(&params!(3, two_joint3), &plain, &Q3);
    chain_agrees::<mass3::Model, plain3::Model>(&params!(3, mass3, mp: 4.0), &heavy, &Q3);
    lagrange_agrees::<plain3::Model>(&plain, &Q3);
    chain_agrees::<muscles3::Model, plain3::Model>(&params!(3, muscles3), &plain, &Q3);
    chain_agrees::<one_joint_mass3::Model, plain3::Model>(
        &params!(3, one_joint_mass3, mp: 4.0),
        &heavy,
        &Q3,
    );
    chain_agrees::<two_joint_mass3::Model, plain3::Model>(
        &params!(3, two_joint_mass3, mp: 4.0),
        &heavy,
        &Q3,
    );
    chain_agrees::<all3::Model, plain3::Model>(&params!(3, all3, mp: 4.0), &heavy, &Q3);
}

#[test]
fn a_muscle_attached_beyond_its_link_is_rejected() {
    let mut p = params!(2, one_joint2);
    assert!(p.validate().is_ok());
    // The brachialis's upper-arm end is 0.2 m along: an upper arm of 0.15 m cannot carry it.
    p.l1 = 0.15;
    let e = p.validate().unwrap_err();
    assert!(
        e.to_string().contains("muscle `brachialis`'s `from` end"),
        "{e}"
    );
    assert_eq!(e.name, "l1");
}
