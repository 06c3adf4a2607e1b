//! Fitting the lifter: traces simulated with known constant torques plus seeded noise are
//! fitted back within the uncertainty the fit reports, across many seeds; `liftchain fit`
//! writes what `compare --fit` reads.

use super::support::{fails, json};
use liftchain::actuation::{Constant, torques};
use liftchain::fit::fit_constant;
use liftchain::models::two_link_press::Model;
use liftchain::params::{BENCH_PRESS, Overrides};
use liftchain::simulate::{Options, simulate};

#[test]
fn known_torques_are_fitted_back_within_their_uncertainty() {
    let (s, p) = Overrides::default().apply(&BENCH_PRESS).unwrap();
    let mg = s.bar_half_mass_kg * p.g;
    for (tau1_over_mg, k) in [(0.40, 0.0), (0.30, -0.5), (0.34, -0.25)] {
        let law = Constant(torques::<Model>(tau1_over_mg * mg, k));
        let options = Options {
            sample_dt_s: 0.01,
            ..Options::default()
        };
        let lift = simulate::<Model, _>(&p, s.theta1_0_rad, &law, &options).unwrap();
        assert!(lift.completed());
        let mut within = 0;
        for seed in 0..10 {
            let mut rng = fastrand::Rng::with_seed(seed);
            // ±1 cm/s of noise, as a linear-position transducer's velocity carries.
            let trace: Vec<(f64, f64)> = lift
                .samples
                .iter()
                .map(|x| (x.t_s, x.v_mps + (rng.f64() * 2.0 - 1.0) * 0.01))
                .collect();
            let f = fit_constant(&p, s.theta1_0_rad, mg, &trace).unwrap();
            assert!(f.rms_mps < 0.01, "seed {seed}: rms {}", f.rms_mps);
            let z1 = (f.tau1_over_mg - tau1_over_mg) / f.se_tau1_over_mg;
            let z2 = (f.tau2_ratio - k) / f.se_tau2_ratio;
            assert!(
                z1.abs() < 5.0 && z2.abs() < 5.0,
                "({tau1_over_mg}, {k}) seed {seed}: {f:?}"
            );
            if z1.abs() < 2.0 && z2.abs() < 2.0 {
                within += 1;
            }
            assert!(
                (f.tau1_over_mg - tau1_over_mg).abs() < 0.02,
                "seed {seed}: {f:?}"
            );
        }
        // Most seeds within two standard errors of the truth.
        assert!(
            within >= 7,
            "({tau1_over_mg}, {k}): {within} of 10 within 2 SE"
        );
    }
}

#[test]
fn the_command_writes_a_fit_that_compare_reads() {
    let (s, p) = Overrides::default().apply(&BENCH_PRESS).unwrap();
    let mg = s.bar_half_mass_kg * p.g;
    let law = Constant(torques::<Model>(0.36 * mg, -0.3));
    let options = Options {
        sample_dt_s: 0.01,
        ..Options::default()
    };
    let lift = simulate::<Model, _>(&p, s.theta1_0_rad, &law, &options).unwrap();
    let mut rng = fastrand::Rng::with_seed(21);
    let mut text = String::from("t_ms,v_cmps\n");
    for x in &lift.samples {
        text.push_str(&format!(
            "{},{}\n",
            1000.0 * x.t_s,
            100.0 * x.v_mps + (rng.f64() - 0.5)
        ));
    }
    let dir = tempfile::tempdir().unwrap();
    let trace = dir.path().join("rep.csv");
    std::fs::write(&trace, text).unwrap();
    let fit = dir.path().join("fit.json");
    let v = super::fit_at_100_kg(&trace, &fit);
    let (t, se) = (
        v["constant"]["tau1_over_mg"].as_f64().unwrap(),
        v["constant"]["se_tau1_over_mg"].as_f64().unwrap(),
    );
    assert_eq!(v["law"], "constant");
    assert!(v["capacity"].is_null());
    assert!((t - 0.36).abs() < 5.0 * se && se > 0.0, "{v}");
    assert_eq!(v["overrides"]["bar_half_mass_kg"], 50.0);
    let (trace, fit) = (trace.to_str().unwrap(), fit.to_str().unwrap());
    let cmp = dir.path().join("cmp");
    let compare = [
        "compare",
        "--trace",
        trace,
        "--fit",
        fit,
        "--shuffles",
        "20",
        "--out",
    ];
    let c = json(&[&compare[..], &[cmp.to_str().unwrap()]].concat());
    assert!(c["overall"]["si"].as_f64().unwrap() > 0.98, "{c}");
    // A model flag beside --fit would be ignored: refused instead.
    fails(
        &["compare", "--trace", trace, "--fit", fit, "--g-m-s2", "9"],
        "cannot be used with",
    );
    // The load is --load-kg; a half bar given too is a mistake, named.
    fails(
        &[
            "fit",
            "--trace",
            trace,
            "--load-kg",
            "100",
            "--bar-half-mass-kg",
            "50",
            "--out",
            fit,
        ],
        "the load is --load-kg",
    );
}

#[test]
fn known_capacity_strengths_are_fitted_back() {
    use liftchain::actuation::Activation;
    use liftchain::capacity::Press;
    use liftchain::effort::{Effort, LawKind};
    use liftchain::fit::fit_capacity;
    let (s, p) = Overrides {
        bar_half_mass_kg: Some(35.0),
        ..Overrides::default()
    }
    .apply(&BENCH_PRESS)
    .unwrap();
    let (a, b) = (0.9, 1.15);
    let truth = Effort {
        press: Press::Bench,
        law: LawKind::Capacity,
        activation: Activation::FromRest {
            level: 1.0,
            tau_s: 0.02,
        },
        strength: [a, b],
        rows: None,
    };
    let options = Options {
        sample_dt_s: 0.01,
        ..Options::default()
    };
    let lift = truth.lift(&s, &p, &options).unwrap().lift;
    assert!(lift.completed());
    for seed in 0..4 {
        let mut rng = fastrand::Rng::with_seed(seed);
        let trace: Vec<(f64, f64)> = lift
            .samples
            .iter()
            .map(|x| (x.t_s, x.v_mps + (rng.f64() * 2.0 - 1.0) * 0.01))
            .collect();
        let f = fit_capacity(&s, &p, Press::Bench, &trace).unwrap();
        let z = |got: f64, want: f64, se: f64| (got - want) / se;
        assert!(
            z(f.shoulder_strength, a, f.se_shoulder_strength).abs() < 4.0,
            "seed {seed}: {f:?}"
        );
        assert!(
            z(f.elbow_strength, b, f.se_elbow_strength).abs() < 4.0,
            "seed {seed}: {f:?}"
        );
        assert!(
            (f.shoulder_strength - a).abs() < 0.05 && (f.elbow_strength - b).abs() < 0.1,
            "seed {seed}: {f:?}"
        );
    }
}
