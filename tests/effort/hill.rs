//! Hill-type muscles: the De Groote et al. 2016 curves against SymPy's implementation
//! (tests/data/degroote2016.csv, written by tests/data/degroote2016.py), the rigid tendon's
//! fibre kinematics, the elastic tendon's force rate against SymPy's tendon-force-explicit
//! musculotendon (tests/data/degroote2016_tendon.csv) and its isometric balance, and the Hill
//! press's muscles on its generated lines: their pull on the chain is −F ∂L/∂q of their path
//! lengths, their lengthening speeds are the lengths' rates, and a lift under them, with
//! rigid or elastic tendons, balances energy and work.

use liftchain::actuation::Activation;
use liftchain::hill::{HillMuscle, Tendon, curves, press};
use liftchain::models::hill_press::{self, Model};
use liftchain::params::{OVERHEAD_PRESS, Overrides};
use liftchain::simulate::{End, Method, Options, Setup, UserEvent, simulate, simulate_chain};
use liftchain::{ChainModel, OneDofModel};

#[test]
fn the_curves_agree_with_sympy() {
    let table = include_str!("../data/degroote2016.csv");
    let mut counts = std::collections::BTreeMap::new();
    for row in table.lines().skip(1) {
        let f: Vec<&str> = row.split(',').collect();
        let (x, want): (f64, f64) = (f[1].parse().unwrap(), f[2].parse().unwrap());
        let got = match f[0] {
            "fl_active" => curves::active_length(x),
            "fl_passive" => curves::passive_length(x),
            "fv" => curves::velocity(x),
            "fv_inverse" => curves::velocity_inverse(x),
            "fl_tendon" => curves::tendon_length(x),
            "fl_tendon_inverse" => curves::tendon_length_inverse(x),
            other => panic!("unknown curve {other}"),
        };
        assert!(
            (got - want).abs() <= 1e-12 * want.abs().max(1.0),
            "{} at {x}: {got} vs SymPy's {want}",
            f[0]
        );
        *counts.entry(f[0]).or_insert(0) += 1;
    }
    assert_eq!(counts.len(), 6);
    assert!(counts.values().all(|&n| n == 61), "{counts:?}");
}

#[test]
fn the_rigid_tendon_fibre_follows_the_unit() {
    let m = press::TRICEPS_LONG;
    // At the unit's length for the optimal fibre, l̃ = 1 and α = α_opt.
    let at_optimum = m.tendon_slack_m + m.optimal_fibre_m * m.pennation_rad.cos();
    let f = m.fibre(at_optimum, 0.0).unwrap();
    assert!((f.length - 1.0).abs() < 1e-14, "{}", f.length);
    assert!((f.cos_pennation - m.pennation_rad.cos()).abs() < 1e-14);
    // The fibre's speed is its length's rate: a finite difference of l̃ along a motion.
    let (l, v, h) = (at_optimum + 0.01, -0.3, 1e-7);
    let rate = (m.fibre(l + v * h, 0.0).unwrap().length - m.fibre(l - v * h, 0.0).unwrap().length)
        / (2.0 * h)
        * m.optimal_fibre_m;
    let speed = m.fibre(l, v).unwrap().velocity * m.max_velocity_per_s * m.optimal_fibre_m;
    assert!((rate - speed).abs() < 1e-7, "{rate} vs {speed}");
    // Shorter than its tendon: slack, no force; stretched and passive: a positive pull.
    assert_eq!(m.tension(m.tendon_slack_m * 0.99, 0.0, 1.0), 0.0);
    assert!(m.tension(at_optimum * 1.2, 0.0, 0.0) > 0.0);
    // Shortening fast enough, only the passive force is left.
    let fast = m.tension(
        at_optimum,
        -1.2 * m.max_velocity_per_s * m.optimal_fibre_m,
        1.0,
    );
    assert!(fast < 0.05 * m.max_force_n, "{fast}");
}

fn hill_press_at(kg: f64) -> (f64, hill_press::Params) {
    let (s, p) = Overrides {
        bar_half_mass_kg: Some(kg),
        ..Overrides::default()
    }
    .apply(&OVERHEAD_PRESS)
    .unwrap();
    (s.theta1_0_rad, press::params(&p))
}

#[test]
fn the_muscles_pull_through_minus_f_dl_dq_and_their_speeds_are_the_lengths_rates() {
    let (_, p) = hill_press_at(20.0);
    let law = press::law(p.l1, Activation::Held(0.7), [1.0, 1.0], Tendon::Rigid).unwrap();
    let mut rng = fastrand::Rng::with_seed(7);
    for _ in 0..200 {
        // Any posture (on the track or not) and rates: the geometry alone.
        let q = [rng.f64() * 2.5 - 1.2, rng.f64() * 2.5 - 0.5];
        let q = [q[0], q[0] + (q[1] - q[0]).clamp(0.0, 2.8)];
        let qd = [rng.f64() * 4.0 - 2.0, rng.f64() * 4.0 - 2.0];
        let mut u = vec![0.0; Model::INPUTS.len()];
        law.write(&p, 0.7, &q, &qd, &mut u);
        let (mut with, mut without) = ([0.0; 2], [0.0; 2]);
        Model::forcing(&p, &q, &qd, &u, &mut with);
        Model::forcing(&p, &q, &qd, &vec![0.0; u.len()], &mut without);
        let lengths = law.lengths(&p, &q, &qd);
        let h = 1e-7;
        let mut expected = [0.0; 2];
        for i in 0..2 {
            let (mut up, mut down) = (q, q);
            up[i] += h;
            down[i] -= h;
            let (lu, ld) = (law.lengths(&p, &up, &qd), law.lengths(&p, &down, &qd));
            for (k, m) in law.muscles().enumerate() {
                let f = m.muscle.tension(lengths[k].0, lengths[k].1, 0.7);
                expected[i] -= f * (lu[k].0 - ld[k].0) / (2.0 * h);
            }
        }
        for i in 0..2 {
            let got = with[i] - without[i];
            assert!(
                (got - expected[i]).abs() < 1e-5 * expected[i].abs().max(1.0),
                "q {q:?}: generalised force {i}: {got} vs −F ∂L/∂q {}",
                expected[i]
            );
        }
        // L̇ = ∂L/∂q · q̇.
        let (ahead, behind) = (
            law.lengths(&p, &[q[0] + h * qd[0], q[1] + h * qd[1]], &qd),
            law.lengths(&p, &[q[0] - h * qd[0], q[1] - h * qd[1]], &qd),
        );
        for k in 0..lengths.len() {
            let rate = (ahead[k].0 - behind[k].0) / (2.0 * h);
            assert!(
                (rate - lengths[k].1).abs() < 1e-6,
                "muscle {k}: {rate} vs {}",
                lengths[k].1
            );
        }
    }
}

#[test]
fn the_path_lengths_are_continuous_over_the_joints_ranges() {
    // A sweep of both joints in steps of 0.001 rad: no length jumps by more than its rate
    // allows (the longest moment arm is a few centimetres: 1e-4 m per step at most).
    let (_, p) = hill_press_at(20.0);
    let law = press::law(p.l1, Activation::Held(1.0), [1.0, 1.0], Tendon::Rigid).unwrap();
    let qd = [0.0, 0.0];
    for shoulder in [-1.2, -0.5, 0.3, 1.2] {
        let mut last: Option<Vec<(f64, f64)>> = None;
        for k in 0..=3000 {
            let flexion = -0.2 + 3.2 * k as f64 / 3000.0;
            let q = [shoulder, shoulder + flexion];
            let now = law.lengths(&p, &q, &qd);
            if let Some(before) = &last {
                for (m, (a, b)) in before.iter().zip(&now).enumerate() {
                    assert!(
                        (a.0 - b.0).abs() < 1e-4,
                        "muscle {m} jumps {} m at flexion {flexion}",
                        b.0 - a.0
                    );
                }
            }
            last = Some(now);
        }
    }
}

/// The Hill law of the press with stronger shoulder muscles than the source's, so that the
/// bar moves (docs/parameters.md: the source's cannot start the article's overhead press),
/// the activation rising from rest, the lift starting where the bar leaves its support.
fn strong_shoulder(
    p: &hill_press::Params,
    theta0: f64,
    tendon: Tendon,
) -> liftchain::hill::Hill<Model> {
    let rising = Activation::FromRest {
        level: 1.0,
        tau_s: 0.015,
    };
    press::law(p.l1, rising, [3.0, 1.0], tendon)
        .unwrap()
        .lifting_off(p, theta0)
        .unwrap()
}

#[test]
fn a_hill_lift_balances_energy_and_work_with_either_tendon() {
    let (theta0, p) = hill_press_at(0.5);
    let energy = |theta: f64, omega: f64| {
        let (q, qd) = Model::state_at(&p, theta, omega).unwrap();
        Model::kinetic_energy(&p, &q, &qd) + Model::potential_energy(&p, &q)
    };
    for tendon in [Tendon::Rigid, Tendon::Elastic] {
        let law = strong_shoulder(&p, theta0, tendon);
        let lift = simulate::<Model, _>(&p, theta0, &law.on(&p), &Options::default()).unwrap();
        assert!(lift.duration_s() > 0.1, "{tendon:?}: {:?}", lift.outcome);
        let e0 = energy(lift.samples[0].theta_rad, 0.0);
        let work = lift.end.work_j;
        assert!(work > 0.0);
        for s in lift.samples.iter().chain([&lift.end]) {
            let balance = energy(s.theta_rad, s.omega_rad_s) - e0 - s.work_j;
            assert!(
                balance.abs() <= 1e-8 * work,
                "{tendon:?}, t {}: energy − work {balance} J of {work} J",
                s.t_s
            );
        }
    }
}

#[test]
fn radau5_and_dop853_integrate_the_stiff_tendons_alike() {
    let (theta0, p) = hill_press_at(0.5);
    let law = strong_shoulder(&p, theta0, Tendon::Elastic);
    let radau = Options {
        method: Method::Radau5,
        ..Options::default()
    };
    let implicit = simulate::<Model, _>(&p, theta0, &law.on(&p), &radau).unwrap();
    let explicit = simulate::<Model, _>(&p, theta0, &law.on(&p), &Options::default()).unwrap();
    assert!((implicit.duration_s() - explicit.duration_s()).abs() <= 1e-9);
    assert_eq!(implicit.samples.len(), explicit.samples.len());
    for (a, b) in implicit.samples.iter().zip(&explicit.samples) {
        assert!(
            (a.v_mps - b.v_mps).abs() <= 1e-8,
            "t {}: {} vs {}",
            a.t_s,
            a.v_mps,
            b.v_mps
        );
        for (fa, fb) in a.law_states.iter().zip(&b.law_states) {
            assert!((fa - fb).abs() <= 1e-7, "t {}: {fa} vs {fb}", a.t_s);
        }
    }
    // The implicit method is not held by the tendons' stiffness.
    assert!(implicit.evaluations * 2 < explicit.evaluations);
}

#[test]
fn a_tendon_far_shorter_than_its_fibre_pulls_as_a_rigid_one() {
    // With the tendon 10⁴ times shorter (the unit shortened by as much, so that the fibre is
    // the same), its stretch is negligible: the force at which it holds still in a moving
    // unit is the rigid tendon's tension there — f_V⁻¹ against f_V, two routes.
    for m in [
        press::DELTOID_ANTERIOR,
        press::PECTORALIS_CLAVICULAR,
        press::TRICEPS_LONG,
    ] {
        let short = HillMuscle {
            tendon_slack_m: m.tendon_slack_m * 1e-4,
            ..m
        };
        for (stretch, speed, a) in [
            (1.0, 0.0, 1.0),
            (0.9, -0.3, 0.5),
            (1.2, 0.2, 0.8),
            (1.1, -0.8, 1.0),
        ] {
            let l = m.tendon_slack_m + stretch * m.optimal_fibre_m * m.pennation_rad.cos();
            let rigid = m.tension(l, speed, a) / m.max_force_n;
            let l_short = l - m.tendon_slack_m + short.tendon_slack_m;
            let rate = |f: f64| Ok::<_, ()>(short.tendon_force_rate(l_short, speed, a, f));
            let (lo, hi) = (0.5 * rigid, 1.5 * rigid);
            let still = liftchain::numeric::search::illinois(
                rate,
                (lo, hi),
                (rate(lo).unwrap(), rate(hi).unwrap()),
                1e-14,
            )
            .unwrap()
            .expect("a bracketed force");
            assert!(
                (still - rigid).abs() <= 1e-3 * rigid,
                "{} at {stretch}, {speed} m/s, a {a}: {still} vs rigid {rigid}",
                m.name
            );
        }
    }
}

/// The press's five muscles, by the source's name.
fn source_muscle(name: &str) -> HillMuscle {
    [
        press::DELTOID_ANTERIOR,
        press::PECTORALIS_CLAVICULAR,
        press::TRICEPS_LONG,
        press::TRICEPS_LATERAL,
        press::TRICEPS_MEDIAL,
    ]
    .into_iter()
    .find(|m| m.name == name)
    .unwrap_or_else(|| panic!("no muscle {name}"))
}

#[test]
fn the_elastic_tendons_force_rate_agrees_with_sympy() {
    let table = include_str!("../data/degroote2016_tendon.csv");
    let mut rows = 0;
    for row in table.lines().skip(1) {
        let f: Vec<&str> = row.split(',').collect();
        let x: Vec<f64> = f[1..].iter().map(|v| v.parse().unwrap()).collect();
        let m = source_muscle(f[0]);
        // The fixture's parameters are the press's.
        assert_eq!(
            [
                m.max_force_n,
                m.optimal_fibre_m,
                m.tendon_slack_m,
                m.pennation_rad
            ],
            [x[0], x[1], x[2], x[3]],
            "{}",
            f[0]
        );
        let (length, speed, a, force, want) = (x[4], x[5], x[6], x[7], x[8]);
        let got = m.tendon_force_rate(length, speed, a, force);
        assert!(
            (got - want).abs() <= 1e-9 * want.abs().max(1.0),
            "{} at l {length}, v {speed}, a {a}, F {force}: {got} vs SymPy's {want}",
            f[0]
        );
        rows += 1;
    }
    assert_eq!(rows, 200);
}

#[test]
fn the_isometric_balance_is_the_rigid_tendon_stretched_to_its_force() {
    for m in [
        press::DELTOID_ANTERIOR,
        press::TRICEPS_LONG,
        press::TRICEPS_MEDIAL,
    ] {
        for stretch in [0.9, 1.0, 1.2, 1.4] {
            for a in [0.05, 0.3, 1.0] {
                let l = m.tendon_slack_m + stretch * m.optimal_fibre_m * m.pennation_rad.cos();
                let f = m.isometric_tendon_force(l, a).unwrap();
                // At rest the tendon force holds still.
                let rate = m.tendon_force_rate(l, 0.0, a, f);
                assert!(rate.abs() < 1e-9, "{} {stretch} {a}: {rate}", m.name);
                // A rigid tendon as long as the stretched one carries the same force.
                let stretched = HillMuscle {
                    tendon_slack_m: m.tendon_slack_m * curves::tendon_length_inverse(f),
                    ..m
                };
                let rigid = stretched.tension(l, 0.0, a);
                assert!(
                    (rigid - f * m.max_force_n).abs() <= 1e-9 * m.max_force_n,
                    "{} {stretch} {a}: {rigid} N vs {} N",
                    m.name,
                    f * m.max_force_n
                );
            }
        }
        // A unit too short for any fibre behind its tendon has no balance.
        assert!(
            m.isometric_tendon_force(0.1 * m.tendon_slack_m, 1.0)
                .is_none()
        );
    }
}

#[test]
fn the_general_path_integrates_the_elastic_tendons_as_the_one_dof_path() {
    let (theta0, p) = hill_press_at(0.5);
    let law = strong_shoulder(&p, theta0, Tendon::Elastic);
    let on = law.on(&p);
    let one_dof = simulate::<Model, _>(&p, theta0, &on, &Options::default()).unwrap();
    let (q0, _) = Model::state_at(&p, theta0, 0.0).unwrap();
    let mut setup = Setup::new(
        liftchain::simulate::constrained_point::<Model>().unwrap(),
        End::Height(one_dof.end.y_m + 1.0),
    );
    setup.events.push(UserEvent {
        name: "at the one-DOF end".into(),
        function: Box::new(|t, _, _| t - one_dof.end.t_s),
        ends: Some(liftchain::simulate::Outcome::Completed),
    });
    let general = simulate_chain::<Model, _>(&p, &q0, &on, &setup).unwrap();
    assert_eq!(one_dof.samples.len(), general.samples.len());
    for (a, b) in one_dof.samples.iter().zip(&general.samples) {
        assert!((a.t_s - b.t_s).abs() < 1e-12);
        assert!(
            (a.theta_rad - b.q_rad[0]).abs() < 1e-8,
            "t {}: {} vs {}",
            a.t_s,
            a.theta_rad,
            b.q_rad[0]
        );
        assert!((a.work_j - b.work_j).abs() < 1e-8 * one_dof.end.work_j.abs());
        for (fa, fb) in a.law_states.iter().zip(&b.law_states) {
            assert!((fa - fb).abs() <= 1e-6, "t {}: {fa} vs {fb}", a.t_s);
        }
    }
}

#[test]
fn the_source_muscles_cannot_start_the_articles_overhead_press() {
    // The finding docs/parameters.md reports: at the start (shoulder flexed 30°, elbow 161°)
    // the long head's shoulder extension outweighs the deltoid and the pectoralis, and the
    // triceps' straight paths have little moment arm at the elbow.
    let (theta0, p) = hill_press_at(0.5);
    let law = press::law(p.l1, Activation::Held(1.0), [1.0, 1.0], Tendon::Rigid).unwrap();
    let lift = simulate::<Model, _>(&p, theta0, &law.on(&p), &Options::default()).unwrap();
    assert_eq!(lift.outcome, liftchain::simulate::Outcome::DoesNotStart);
}

#[test]
fn an_elastic_lifts_reported_torques_are_its_tendons_pull() {
    // The joint torques max-lift and simulate print at each sample are the muscles' pull
    // through the integrated tendon forces: over the lift they do its work (trapezoids
    // over samples 2 ms apart), which the tendons' isometric balance at each posture does
    // not.
    let (s, p) = Overrides {
        bar_half_mass_kg: Some(0.5),
        ..Overrides::default()
    }
    .apply(&OVERHEAD_PRESS)
    .unwrap();
    let effort = liftchain::effort::Effort {
        press: liftchain::capacity::Press::Overhead,
        law: liftchain::effort::LawKind::HillElastic,
        activation: Activation::FromRest {
            level: 1.0,
            tau_s: 0.015,
        },
        strength: [3.0, 1.0],
        rows: None,
    };
    let options = Options {
        sample_dt_s: 0.002,
        ..Options::default()
    };
    let e = effort.lift(&s, &p, &options).unwrap();
    let samples: Vec<_> = e.lift.samples.iter().collect();
    let power = |x: &liftchain::simulate::Sample, torques: [f64; 2]| {
        let (_, qd) = liftchain::models::two_link_press::Model::state_at(
            &e.params,
            x.theta_rad,
            x.omega_rad_s,
        )
        .unwrap();
        // τ1 on the shoulder's θ1, τ2 on the elbow's θ2 − θ1.
        torques[0] * qd[0] + torques[1] * (qd[1] - qd[0])
    };
    let work_of = |torques: &dyn Fn(&liftchain::simulate::Sample) -> [f64; 2]| {
        samples
            .windows(2)
            .map(|w| {
                0.5 * (w[1].t_s - w[0].t_s)
                    * (power(w[0], torques(w[0])) + power(w[1], torques(w[1])))
            })
            .sum::<f64>()
    };
    let work = samples.last().unwrap().work_j;
    let reported = work_of(&|x| e.torques_nm(x).unwrap());
    // The same torques with each tendon at its isometric balance at the sample's posture.
    let liftchain::effort::EffortLaw::Hill { law, params } = &e.law else {
        panic!("a Hill law");
    };
    let balanced = work_of(&|x| {
        let (q, _) = Model::state_at(params, x.theta_rad, 0.0).unwrap();
        let mut at_balance = x.clone();
        law.balanced_tendons(
            params,
            law.clock().at(x.t_s),
            &q,
            &mut at_balance.law_states,
        )
        .unwrap();
        e.torques_nm(&at_balance).unwrap()
    });
    // A sample without the tendons' states is not this lift's.
    let stateless = liftchain::simulate::Sample {
        law_states: vec![],
        ..samples[1].clone()
    };
    assert!(e.torques_nm(&stateless).is_err());
    assert!(
        (reported - work).abs() <= 1e-4 * work,
        "{reported} J vs {work} J"
    );
    assert!(
        (balanced - work).abs() > 0.1 * work,
        "{balanced} J vs {work} J"
    );
}
