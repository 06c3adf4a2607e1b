//! `liftchain what-if` on the lifter fitted to the shipped synthetic trace (made by the model
//! at 1.01 × its failure threshold with 100 kg): its estimated 1RM is just above 100 kg, a
//! heavier bar fails, a stronger shoulder lifts more, and mistakes are named.

use super::support::{fails, json};

#[test]
fn the_fitted_lifter_answers_what_if() {
    let dir = tempfile::tempdir().unwrap();
    let fit = dir.path().join("fit.json");
    let trace =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/synthetic-bench-trace.csv");
    super::fit_at_100_kg(&trace, &fit);
    let (fit, out) = (fit.to_str().unwrap(), dir.path().to_str().unwrap());
    let run = |extra: &[&str]| json(&[&["what-if", "--fit", fit, "--out", out], extra].concat());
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
    fails(
        &["what-if", "--fit", fit, "--strength-scale", "knee=2"],
        "the joints are shoulder and elbow",
    );
    // A fit made with link 2's mass given holds the fitted bar in it: another bar is refused,
    // and the 1RM, a search over bars, says why there is none.
    let mut with_m2: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(fit).unwrap()).unwrap();
    with_m2["overrides"]["m2_kg"] = serde_json::json!(60.0);
    with_m2["overrides"]["i2_kg_m2"] = serde_json::json!(10.0);
    let fixed = dir.path().join("fit_m2.json");
    std::fs::write(&fixed, with_m2.to_string()).unwrap();
    let fixed = fixed.to_str().unwrap();
    fails(
        &["what-if", "--fit", fixed, "--out", out, "--load-kg", "110"],
        "--load-kg: `m2_kg` (--m2-kg or a --params file) is link 2's mass with the half bar in it",
    );
    let v = json(&["what-if", "--fit", fixed, "--out", out]);
    assert!(v["fitted"]["one_rm_kg"].is_null(), "{v}");
    assert!(
        v["fitted"]["one_rm_note"]
            .as_str()
            .unwrap()
            .contains("the search for the heaviest bar varies the bar"),
        "{v}"
    );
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
    let (fit, out) = (fit.to_str().unwrap(), dir.path().to_str().unwrap());
    let (loads, trace) = (loads.to_str().unwrap(), trace.to_str().unwrap());
    let v = json(&["profile", "--trace", loads, "--fit", fit, "--out", out]);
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
    // A threshold faster than the unloaded bar: no 1RM, said so.
    fails(
        &[
            "profile",
            "--trace",
            loads,
            "--fit",
            fit,
            "--out",
            out,
            "--mvt-mps",
            "5",
        ],
        "reaches this velocity at no positive load",
    );
    // One load only: no profile, said so.
    fails(
        &["profile", "--trace", trace, "--fit", fit, "--out", out],
        "needs reps at two loads or more",
    );
}
