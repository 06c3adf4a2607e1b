//! `liftchain what-if` on the lifter fitted to the shipped synthetic trace (made by the model
//! at 1.01 × its failure threshold with 100 kg): its estimated 1RM is just above 100 kg, a
//! heavier bar fails, a stronger shoulder lifts more, and mistakes are named.

use super::liftchain as bin;

#[test]
fn the_fitted_lifter_answers_what_if() {
    let dir = tempfile::tempdir().unwrap();
    let fit = dir.path().join("fit.json");
    let trace =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/synthetic-bench-trace.csv");
    super::fit_at_100_kg(&trace, &fit);
    let run = |extra: &[&str]| -> serde_json::Value {
        let mut args = vec![
            "what-if",
            "--fit",
            fit.to_str().unwrap(),
            "--out",
            dir.path().to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let out = bin().args(&args).output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let v = run(&["--load-kg", "110"]);
    let one_rm = v["fitted"]["one_rm_kg"].as_f64().unwrap();
    assert!((100.0..103.0).contains(&one_rm), "{one_rm}");
    assert_eq!(v["fitted"]["outcome"], "completed");
    assert!(
        v["fitted"]["sticking_region"]["least_velocity_mps"]
            .as_f64()
            .unwrap()
            > 0.0
    );
    assert_eq!(v["changed"]["outcome"], "failed");
    let stronger = run(&["--strength-scale", "shoulder=1.1"]);
    assert!(stronger["changed"]["one_rm_kg"].as_f64().unwrap() > one_rm);
    assert!(dir.path().join("what_if.png").exists());
    let out = bin()
        .args([
            "what-if",
            "--fit",
            fit.to_str().unwrap(),
            "--strength-scale",
            "knee=2",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("the joints are shoulder and elbow"));
}

#[test]
fn the_load_velocity_profile_sits_beside_the_models_heaviest_bar() {
    use liftchain::actuation::Constant;
    use liftchain::models::two_link_press::Model;
    use liftchain::params::{BENCH_PRESS, Overrides};
    use liftchain::simulate::{Options, simulate};
    let dir = tempfile::tempdir().unwrap();
    let fit = dir.path().join("fit.json");
    let trace =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/synthetic-bench-trace.csv");
    let f = super::fit_at_100_kg(&trace, &fit);
    let (tau1, tau2) = (
        f["constant"]["tau1_nm"].as_f64().unwrap(),
        f["constant"]["tau2_nm"].as_f64().unwrap(),
    );
    // The same lifter (torques in N·m) at four loads, one rep each, with a load column.
    let mut text = String::from("rep,load_kg,t_s,v_mps\n");
    for (rep, load) in [60.0, 70.0, 80.0, 90.0].iter().enumerate() {
        let (s, p) = Overrides {
            bar_half_mass_kg: Some(load / 2.0),
            ..Overrides::default()
        }
        .apply(&BENCH_PRESS)
        .unwrap();
        let options = Options {
            sample_dt_s: 0.01,
            ..Options::default()
        };
        let lift = simulate::<Model, _>(&p, s.theta1_0_rad, &Constant(vec![tau1, tau2]), &options)
            .unwrap();
        assert!(lift.completed());
        for x in &lift.samples {
            text.push_str(&format!("{},{load},{},{}\n", rep + 1, x.t_s, x.v_mps));
        }
    }
    let loads = dir.path().join("loads.csv");
    std::fs::write(&loads, text).unwrap();
    let out = bin()
        .args([
            "profile",
            "--trace",
            loads.to_str().unwrap(),
            "--fit",
            fit.to_str().unwrap(),
            "--out",
            dir.path().to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let reps = v["reps"].as_array().unwrap();
    assert_eq!(reps.len(), 4);
    // Heavier, slower; the profile's 1RM lies past the heaviest rep, the model's is ~101 kg.
    assert!(
        reps.windows(2)
            .all(|w| w[1]["mean_velocity_mps"].as_f64() < w[0]["mean_velocity_mps"].as_f64())
    );
    assert!(v["profile"]["slope_mps_per_kg"].as_f64().unwrap() < 0.0);
    assert!(v["one_rm_profile_kg"].as_f64().unwrap() > 90.0);
    assert!(
        (100.0..103.0).contains(&v["one_rm_model_kg"].as_f64().unwrap()),
        "{v}"
    );
    assert!(dir.path().join("profile.svg").exists());
    // One load only: no profile, said so.
    let out = bin()
        .args([
            "profile",
            "--trace",
            trace.to_str().unwrap(),
            "--fit",
            fit.to_str().unwrap(),
            "--out",
            dir.path().to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("needs reps at two loads or more"));
}
