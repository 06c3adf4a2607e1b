//! The command line, run as a user runs it: outputs, and the error paths (exit code 2, one
//! message naming the value and what to do).

use assert_cmd::Command;

fn liftchain() -> Command {
    Command::cargo_bin("liftchain").unwrap()
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = liftchain().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn fails(args: &[&str], needle: &str) {
    let out = liftchain().args(args).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(needle), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn params_gives_every_field_in_si_units() {
    let v = json(&["params", "--scenario", "bench-press", "--format", "json"]);
    for key in [
        "l1", "l2", "lc1", "lc2", "m1", "m2", "i1", "i2", "M", "g", "d", "theta1_0",
    ] {
        assert!(v[key].as_f64().is_some_and(f64::is_finite), "{key}: {v}");
    }
    assert_eq!(v["d"], 0.25);
    assert_eq!(v["M"], 50.0);
    assert!((v["theta1_0"].as_f64().unwrap() + std::f64::consts::FRAC_PI_4).abs() < 1e-15);
    // Link 2 includes M.
    assert!(v["m2"].as_f64().unwrap() > 50.0);
    let o = json(&["params", "--scenario", "overhead-press"]);
    assert_eq!(o["M"], 33.3);
    assert_eq!(o["l1"], v["l1"], "one arm for both lifts");
}

#[test]
fn flags_override_the_scenario() {
    let v = json(&[
        "params",
        "--scenario",
        "bench-press",
        "--d",
        "0.3",
        "--bar-half-mass-kg",
        "40",
    ]);
    assert_eq!(v["d"], 0.3);
    assert_eq!(v["M"], 40.0);
    let n = json(&[
        "params",
        "--scenario",
        "bench-press",
        "--theta1-0-deg",
        "-50",
    ]);
    assert!((n["theta1_0"].as_f64().unwrap() + 50f64.to_radians()).abs() < 1e-15);
}

#[test]
fn bad_input_is_exit_code_2_with_a_message() {
    fails(
        &["params", "--scenario", "squat"],
        "unknown scenario `squat`; use `bench-press` or `overhead-press`",
    );
    fails(
        &["params", "--scenario", "bench-press", "--d", "0.9"],
        "parameter `d` = 0.9",
    );
    fails(
        &["params", "--scenario", "bench-press", "--d", "NaN"],
        "--d must be a finite number",
    );
    fails(
        &[
            "params",
            "--scenario",
            "bench-press",
            "--theta1-0-deg",
            "70",
        ],
        "at or past full extension",
    );
    fails(
        &[
            "params",
            "--scenario",
            "bench-press",
            "--theta1-0-deg",
            "170",
        ],
        "--theta1-0-deg 170.000",
    );
    fails(
        &[
            "params",
            "--scenario",
            "bench-press",
            "--body-mass-kg",
            "-3",
        ],
        "must both be positive",
    );
    fails(&["paper"], "not built yet");
}

#[test]
fn thresholds_order_as_they_must() {
    let t = |k: &str, kind: &str| {
        json(&[
            "threshold",
            "--scenario",
            "bench-press",
            "--tau2-ratio",
            k,
            "--kind",
            kind,
            "--format",
            "json",
        ])["tau1_over_mg"]
            .as_f64()
            .unwrap()
    };
    let (fail, stick) = (t("0", "failure"), t("0", "sticking"));
    assert!(fail > 0.0 && stick > fail, "{fail} {stick}");
    // Sharing the work with the elbow lowers the shoulder torque needed.
    assert!(t("-0.5", "failure") < fail);
    fails(
        &[
            "threshold",
            "--scenario",
            "bench-press",
            "--tau2-ratio",
            "0",
            "--kind",
            "fast",
        ],
        "invalid value 'fast'",
    );
    fails(
        &[
            "threshold",
            "--scenario",
            "bench-press",
            "--tau2-ratio",
            "inf",
            "--kind",
            "failure",
        ],
        "--tau2-ratio must be a finite number",
    );
}

#[test]
fn every_subcommand_has_help() {
    for sub in ["paper", "params", "threshold"] {
        let out = liftchain().args([sub, "--help"]).output().unwrap();
        assert!(out.status.success());
        assert!(String::from_utf8_lossy(&out.stdout).contains("Usage"));
    }
}
