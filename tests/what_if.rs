//! `liftchain what-if` on the lifter fitted to the shipped synthetic trace (made by the model
//! at 1.01 × its failure threshold with 100 kg): its estimated 1RM is just above 100 kg, a
//! heavier bar fails, a stronger shoulder lifts more, and mistakes are named.

use assert_cmd::Command;

fn bin() -> Command {
    Command::cargo_bin("liftchain").unwrap()
}

#[test]
fn the_fitted_lifter_answers_what_if() {
    let dir = tempfile::tempdir().unwrap();
    let fit = dir.path().join("fit.json");
    let trace =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/synthetic-bench-trace.csv");
    let out = bin()
        .args([
            "fit",
            "--trace",
            trace.to_str().unwrap(),
            "--load-kg",
            "100",
            "--out",
            fit.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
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
