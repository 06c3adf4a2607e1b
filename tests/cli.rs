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
        "`d` (--d) = NaN: must be a finite number",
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
        "`theta1_0_deg` = 170.000",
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
fn critical_grip_falls_with_the_elbow_share() {
    let d = |k: &str| {
        json(&[
            "critical-grip",
            "--scenario",
            "bench-press",
            "--tau2-ratio",
            k,
        ])["d_star_m"]
            .as_f64()
            .unwrap()
    };
    let (d0, d5) = (d("0"), d("-0.5"));
    assert!(d0 > d5 && d5 > 0.05 && d0 < 0.5, "{d0} {d5}");
}

#[test]
fn statics_gives_the_curve_in_json_and_csv() {
    let v = json(&[
        "statics",
        "--scenario",
        "bench-press",
        "--tau2-ratio",
        "-0.5",
        "--points",
        "11",
    ]);
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 11);
    for r in rows {
        let (t1, t2) = (
            r["tau1_eq_over_mg"].as_f64().unwrap(),
            r["tau2_eq_over_mg"].as_f64().unwrap(),
        );
        assert!((t2 + 0.5 * t1).abs() < 1e-12, "τ2 = −τ1/2: {r}");
    }
    assert!((rows[0]["y_m"].as_f64().unwrap() - 0.09).abs() < 1e-9);
    let out = liftchain()
        .args([
            "statics",
            "--scenario",
            "bench-press",
            "--tau2-ratio",
            "0",
            "--points",
            "5",
            "--format",
            "csv",
        ])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().count(), 6);
    assert!(text.starts_with("y_m,theta1_rad,tau1_eq_over_mg"));
    fails(
        &[
            "statics",
            "--scenario",
            "bench-press",
            "--tau2-ratio",
            "0",
            "--points",
            "1",
        ],
        "--points 1",
    );
}

#[test]
fn eval_gives_the_state_and_the_forces() {
    let args = [
        "eval",
        "--scenario",
        "bench-press",
        "--theta1-rad",
        "-0.5",
        "--omega1-rad-s",
        "1",
        "--alpha1-rad-s2",
        "0.5",
        "--tau2-nm",
        "-40",
    ];
    let v = json(&args);
    for key in ["theta2", "omega2", "alpha2", "y_p", "rx", "tau1", "tau1_eq"] {
        assert!(v[key].as_f64().is_some_and(f64::is_finite), "{key}: {v}");
    }
    for key in ["phi21", "phi10"] {
        assert_eq!(v[key].as_array().unwrap().len(), 2);
    }
    // At rest, (18) is (19).
    let rest = json(&[
        "eval",
        "--scenario",
        "bench-press",
        "--theta1-rad",
        "-0.5",
        "--omega1-rad-s",
        "0",
        "--alpha1-rad-s2",
        "0",
        "--tau2-nm",
        "-40",
    ]);
    assert!((rest["tau1"].as_f64().unwrap() - rest["tau1_eq"].as_f64().unwrap()).abs() < 1e-9);
    fails(
        &[
            "eval",
            "--scenario",
            "bench-press",
            "--theta1-rad",
            "3",
            "--omega1-rad-s",
            "0",
            "--alpha1-rad-s2",
            "0",
            "--tau2-nm",
            "0",
        ],
        "--theta1-rad 3",
    );
}

#[test]
fn equations_print_the_audit_table() {
    let out = liftchain()
        .args(["equations", "--format", "latex"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("(18) eom_torque: \\tau_{1} = "), "{text}");
    fails(
        &["equations", "--model", "squat_rack"],
        "unknown model `squat_rack`",
    );
}

#[test]
fn every_subcommand_has_help() {
    for sub in [
        "paper",
        "params",
        "threshold",
        "critical-grip",
        "statics",
        "eval",
        "equations",
    ] {
        let out = liftchain().args([sub, "--help"]).output().unwrap();
        assert!(out.status.success());
        assert!(String::from_utf8_lossy(&out.stdout).contains("Usage"));
    }
}
