//! The command line, run as a user runs it: outputs, and the error paths (exit code 2, one
//! message naming the value and what to do).

use liftchain::article;

mod support;
use support::{fails, json, liftchain};

#[test]
fn params_gives_every_field_in_si_units() {
    let v = json(&["params", "--scenario", "bench-press", "--format", "json"]);
    for key in [
        "l1", "l2", "lc1", "lc2", "m1", "m2", "i1", "i2", "M", "g", "d", "theta1_0",
    ] {
        assert!(v[key].as_f64().is_some_and(f64::is_finite), "{key}: {v}");
    }
    let (bench, overhead) = (article::BENCH_PRESS, article::OVERHEAD_PRESS);
    assert_eq!(v["d"], bench.d_cm / 100.0);
    assert_eq!(v["M"], bench.bar_half_mass_kg);
    assert!((v["theta1_0"].as_f64().unwrap() + std::f64::consts::FRAC_PI_4).abs() < 1e-15);
    // Link 2 includes M.
    assert!(v["m2"].as_f64().unwrap() > bench.bar_half_mass_kg);
    let o = json(&["params", "--scenario", "overhead-press"]);
    assert_eq!(o["M"], overhead.bar_half_mass_kg);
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
        "[possible values: bench-press, overhead-press]",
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
        "the body mass must be between 20 and 300 kg",
    );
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
    // An elbow flexor share that works against the lift: no positive threshold.
    fails(
        &[
            "threshold",
            "--scenario",
            "bench-press",
            "--tau2-ratio",
            "2",
            "--kind",
            "sticking",
        ],
        "no threshold for --tau2-ratio 2",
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
    fails(
        &["statics", "--scenario", "bench-press", "--tau2-ratio", "2"],
        "no static equilibrium holds the bar at some height",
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
    // Off the track; past full extension (1.17 rad), and the same posture a turn below,
    // where the elbow would bend backwards to keep the hand on the track.
    for (theta1, needle) in [
        ("3", "--theta1-rad 3"),
        ("1.3", "past full extension"),
        ("-4.9832", "past full extension"),
    ] {
        fails(
            &[
                "eval",
                "--theta1-rad",
                theta1,
                "--omega1-rad-s",
                "0",
                "--alpha1-rad-s2",
                "0",
                "--tau2-nm",
                "0",
            ],
            needle,
        );
    }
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
        "simulate",
        "max-lift",
        "threshold",
        "critical-grip",
        "statics",
        "eval",
        "equations",
        "cdtw",
        "trace",
        "compare",
        "fit",
        "what-if",
        "profile",
        "sweep",
    ] {
        let out = liftchain().args([sub, "--help"]).output().unwrap();
        assert!(out.status.success());
        let help = String::from_utf8_lossy(&out.stdout);
        assert!(help.contains("Usage"));
        // The bar's mass is max-lift's answer, never its input; simulate takes it.
        match sub {
            "max-lift" => assert!(!help.contains("--bar-half-mass-kg"), "{help}"),
            "simulate" => assert!(help.contains("--bar-half-mass-kg"), "{help}"),
            _ => {}
        }
    }
}

fn simulate(extra: &[&str]) -> serde_json::Value {
    let mut args = vec!["simulate", "--scenario", "bench-press"];
    args.extend_from_slice(extra);
    json(&args)
}

#[test]
fn simulate_reports_the_outcome_events_and_samples() {
    let v = simulate(&["--tau1-over-mg", "0.32", "--tau2-ratio", "0"]);
    assert_eq!(v["completed"], true);
    assert_eq!(v["outcome"], "completed");
    let duration = v["duration_s"].as_f64().unwrap();
    let (peak, min, end) = (&v["first_peak"], &v["sticking_min"], &v["end"]);
    for point in [peak, min, end] {
        for key in ["t_s", "y_m", "v_mps"] {
            assert!(
                point[key].as_f64().is_some_and(f64::is_finite),
                "{key}: {point}"
            );
        }
    }
    // Peak, then the minimum, lower and higher up; the end at full extension, 59 cm.
    assert!(peak["t_s"].as_f64() < min["t_s"].as_f64());
    assert!(peak["v_mps"].as_f64() > min["v_mps"].as_f64());
    assert!((end["y_m"].as_f64().unwrap() - 0.59).abs() < 1e-9);
    assert_eq!(end["t_s"].as_f64().unwrap(), duration);
    let samples = v["samples"].as_array().unwrap();
    assert!(samples.len() as f64 >= duration / 0.005);
    assert!(
        samples
            .windows(2)
            .all(|w| w[0]["t_s"].as_f64() < w[1]["t_s"].as_f64())
    );
    assert_eq!(v["phases"].as_array().unwrap().len(), 3);

    // Strong: no sticking region. Weak: the bar stops. Weaker: it never leaves the chest.
    let strong = simulate(&["--tau1-over-mg", "0.5", "--tau2-ratio", "0"]);
    assert!(strong["first_peak"].is_null() && strong["sticking_min"].is_null());
    let weak = simulate(&["--tau1-over-mg", "0.3", "--tau2-ratio", "0"]);
    assert_eq!(
        (weak["completed"].clone(), weak["outcome"].clone()),
        (false.into(), "failed".into())
    );
    assert!(weak["end"]["y_m"].as_f64().unwrap() < 0.59);
    assert!(weak["end"]["v_mps"].as_f64().unwrap().abs() < 1e-9);
    let none = simulate(&["--tau1-over-mg", "0.2", "--tau2-ratio", "0"]);
    assert_eq!(none["outcome"], "does-not-start");
    assert_eq!(none["duration_s"], 0.0);

    // τ2 given on its own equals the same torque as a ratio.
    let ratio = simulate(&["--tau1-over-mg", "0.3", "--tau2-ratio", "-0.5"]);
    let own = simulate(&["--tau1-over-mg", "0.3", "--tau2-over-mg", "-0.15"]);
    assert_eq!(ratio["tau2_nm"], own["tau2_nm"]);
    assert_eq!(ratio["duration_s"], own["duration_s"]);
}

#[test]
fn simulate_writes_csv_and_rejects_bad_torques() {
    let out = liftchain()
        .args([
            "simulate",
            "--scenario",
            "overhead-press",
            "--tau1-over-mg",
            "0.4",
            "--tau2-ratio",
            "0",
            "--format",
            "csv",
        ])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    // The outcome and the events as comments, then the table.
    assert!(
        text.starts_with("# outcome: completed, duration_s: "),
        "{text}"
    );
    assert!(text.contains("\n# final_peak: t_s "), "{text}");
    let table = text.split_once("\nt_s,y_m,v_mps\n").unwrap().1;
    assert!(table.starts_with("0,"));
    assert!(table.lines().count() > 50);
    let base = ["simulate", "--scenario", "bench-press", "--tau1-over-mg"];
    let with = |rest: &[&'static str]| [&base[..], rest].concat();
    let cases: [(&[&'static str], &str); 6] = [
        (
            &["nan", "--tau2-ratio", "0"],
            "--tau1-over-mg must be a finite number",
        ),
        (&["0.3"], "--tau2-ratio"),
        (
            &["0.3", "--tau2-ratio", "0", "--tau2-over-mg", "0.1"],
            "cannot be used with",
        ),
        (
            &["0.3", "--tau2-ratio", "0", "--sample-dt-s", "0"],
            "--sample-dt-s 0: must be a positive finite number",
        ),
        (
            &["0.3", "--tau2-ratio", "0", "--sample-dt-s", "1e-9"],
            "--sample-dt-s 1e-9: must be at least 1e-6 of max_duration_s: 6e-5 s for the default 60 s",
        ),
        (
            &["0.3", "--tau2-ratio", "0", "--d", "0.7"],
            "parameter `d` = 0.7",
        ),
    ];
    for (rest, needle) in cases {
        fails(&with(rest), needle);
    }
}

#[test]
fn a_parameter_file_overrides_the_scenario_and_flags_override_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("arm.toml");
    std::fs::write(&file, "d = 0.30\nbar_half_mass_kg = 40\nl1_m = 0.33\n").unwrap();
    let path = file.to_str().unwrap();
    let v = json(&["params", "--scenario", "bench-press", "--params", path]);
    assert_eq!(
        (v["d"].clone(), v["M"].clone(), v["l1"].clone()),
        (0.3.into(), 40.0.into(), 0.33.into())
    );
    let w = json(&[
        "params",
        "--scenario",
        "bench-press",
        "--params",
        path,
        "--d",
        "0.2",
    ]);
    assert_eq!(w["d"], 0.2);
    assert_eq!(w["M"], 40.0);

    for (contents, needle) in [
        ("d = 0.30\nbar_mass = 40\n", "unknown field `bar_mass`"),
        ("d = [0.30\n", "is not valid: TOML parse error"),
        ("d = \"wide\"\n", "is not valid"),
        ("m2_kg = -5\n", "`m2_kg` (--m2-kg) = -5: a link mass"),
    ] {
        std::fs::write(&file, contents).unwrap();
        fails(
            &["params", "--scenario", "bench-press", "--params", path],
            needle,
        );
    }
    fails(
        &[
            "params",
            "--scenario",
            "bench-press",
            "--params",
            "/no/such/file.toml",
        ],
        "cannot read the parameter file /no/such/file.toml",
    );
    // Files that are not files are refused before reading: a FIFO would block, a device
    // would be read until memory runs out, a folder is not a file.
    let fifo = dir.path().join("fifo.toml");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    let mut not_files = vec!["/dev/zero".to_string(), dir.path().display().to_string()];
    if made.is_ok_and(|s| s.success()) {
        not_files.push(fifo.display().to_string());
    }
    for f in &not_files {
        fails(
            &["params", "--scenario", "bench-press", "--params", f],
            "is not a regular file",
        );
    }
    let big = dir.path().join("big.toml");
    std::fs::write(&big, "# padding\n".repeat(200_000)).unwrap();
    fails(
        &[
            "params",
            "--scenario",
            "bench-press",
            "--params",
            big.to_str().unwrap(),
        ],
        "more than the 1048576",
    );
}

#[test]
fn paper_writes_every_figure_and_the_report() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("paper");
    let run = liftchain()
        .args(["paper", "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let figures = [
        "fig2a", "fig2b", "fig3a", "fig3b", "fig3c", "fig3d", "fig4", "fig5a", "fig5b", "fig5c",
        "fig5d", "fig6a", "fig6b", "fig6c", "fig6d",
    ];
    // Beyond the article: the full-effort lifts of both presses.
    let beyond = [
        "beyond_bench_velocity_time",
        "beyond_bench_velocity_height",
        "beyond_bench_capacity_shoulder",
        "beyond_bench_capacity_elbow",
        "beyond_overhead_velocity_time",
        "beyond_overhead_velocity_height",
        "beyond_overhead_capacity_shoulder",
        "beyond_overhead_capacity_elbow",
    ];
    let said = String::from_utf8_lossy(&run.stdout);
    assert!(
        said.starts_with(&format!(
            "wrote {} figures (SVG and PNG)",
            figures.len() + beyond.len()
        )),
        "{said}"
    );
    for name in beyond {
        let svg = std::fs::read_to_string(out.join(format!("{name}.svg"))).unwrap();
        assert!(svg.contains("(cm)") || svg.contains("(s)"), "{name}.svg");
        assert!(
            svg.matches("<polyline").count() >= 2,
            "{name}.svg has no curves"
        );
        assert!(
            std::fs::read(out.join(format!("{name}.png")))
                .unwrap()
                .len()
                > 20_000
        );
    }
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("## beyond the article: full-effort lifts\n\nThe article holds"));
    for law in [
        "bench press, constant",
        "bench press, capacity",
        "overhead press, capacity",
        "overhead press, hill",
    ] {
        assert!(
            md.contains(&format!("| {law}: maximal half bar | kg |")),
            "no row for {law}"
        );
    }
    for name in figures {
        let png = std::fs::read(out.join(format!("{name}.png"))).unwrap();
        assert!(
            png.starts_with(b"\x89PNG") && png.len() > 20_000,
            "{name}.png: {} bytes",
            png.len()
        );
        let svg = std::fs::read_to_string(out.join(format!("{name}.svg"))).unwrap();
        // Axes labelled with units, a legend, and drawn curves.
        assert!(
            svg.contains("(cm)") || svg.contains("(m)") || svg.contains("(s)"),
            "{name}.svg"
        );
        assert!(
            svg.matches("<polyline").count() >= 2,
            "{name}.svg has no curves"
        );
        let title = format!("Fig. {} —", &name[3..]);
        assert!(svg.contains(&title), "{name}.svg is not titled {title}");
    }
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    let rows = report["rows"].as_array().unwrap();
    // Every reported number of the article has its row.
    let numbers = article::numbers();
    assert_eq!(numbers.len(), 26);
    for article in numbers {
        assert!(
            rows.iter().any(|r| r["article"]
                .as_f64()
                .is_some_and(|a| (a - article).abs() < 1e-9)),
            "no row for the article's {article}"
        );
    }
    // The verdicts follow from the numbers.
    for r in rows {
        let (Some(d), Some(a)) = (r["difference"].as_f64(), r["article"].as_f64()) else {
            continue;
        };
        let within = &r["within"];
        if let Some(f) = r["tolerance"]["relative"].as_f64() {
            assert_eq!(within.as_bool(), Some(d.abs() <= f * a.abs()), "{r}");
        } else if let Some(t) = r["tolerance"]["absolute"].as_f64() {
            assert_eq!(within.as_bool(), Some(d.abs() <= t + 1e-12), "{r}");
        } else {
            assert!(within.is_null(), "{r}");
        }
    }
    // Every file was written whole and renamed into place: no temporary is left.
    for entry in std::fs::read_dir(&out).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        assert!(
            !name.starts_with('.') && !name.contains(".partial."),
            "{name} left behind"
        );
    }
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        md.contains(&format!(
            "| critical grip d*, τ2 = 0 | cm | {:.4} |",
            article::CRITICAL_GRIP_CM
        )),
        "{md}"
    );

    // An output folder that cannot be made is an error, not a panic.
    let blocker = dir.path().join("file");
    std::fs::write(&blocker, "").unwrap();
    fails(
        &["paper", "--out", blocker.join("x").to_str().unwrap()],
        "cannot create the output folder",
    );
}

#[test]
fn negative_numbers_and_infinities_are_values_that_the_range_check_names() {
    fails(
        &["params", "--scenario", "bench-press", "--d", "-inf"],
        "`d` (--d) = -inf: must be a finite number",
    );
    fails(
        &[
            "simulate",
            "--scenario",
            "bench-press",
            "--tau1-over-mg",
            "0.4",
            "--tau2-ratio",
            "0",
            "--sample-dt-s",
            "-1",
        ],
        "--sample-dt-s -1: must be a positive finite number",
    );
    fails(
        &[
            "threshold",
            "--scenario",
            "bench-press",
            "--tau2-ratio",
            "-inf",
            "--kind",
            "failure",
        ],
        "--tau2-ratio must be a finite number, not -inf",
    );
}

#[test]
fn values_without_physical_meaning_are_errors_not_results() {
    // A bar of 1e308 kg, gravity of 1e308 m/s², a torque of 1e23 Mg, an angle of 1e23 rad:
    // each named, with its range, in a short number form.
    for (args, needle) in [
        (
            vec![
                "threshold",
                "--scenario",
                "bench-press",
                "--tau2-ratio",
                "0",
                "--kind",
                "failure",
                "--bar-half-mass-kg",
                "1e308",
            ],
            "= 1e308: half the loaded bar must be between",
        ),
        (
            vec![
                "threshold",
                "--scenario",
                "bench-press",
                "--tau2-ratio",
                "0",
                "--kind",
                "failure",
                "--g-m-s2",
                "1e308",
            ],
            "gravity must be between",
        ),
        (
            vec![
                "statics",
                "--scenario",
                "bench-press",
                "--tau2-ratio",
                "0",
                "--bar-half-mass-kg",
                "1e-308",
            ],
            "= 1e-308: half the loaded bar",
        ),
        (
            vec![
                "simulate",
                "--scenario",
                "bench-press",
                "--tau1-over-mg",
                "1e23",
                "--tau2-ratio",
                "0",
            ],
            "--tau1-over-mg 1e23: τ1 / (M g) must be between -10 and 10",
        ),
        (
            vec![
                "eval",
                "--scenario",
                "bench-press",
                "--theta1-rad",
                "1e23",
                "--omega1-rad-s",
                "0",
                "--alpha1-rad-s2",
                "0",
                "--tau2-nm",
                "0",
            ],
            "--theta1-rad 1e23",
        ),
        (
            vec![
                "eval",
                "--scenario",
                "bench-press",
                "--theta1-rad",
                "-0.5",
                "--omega1-rad-s",
                "1e308",
                "--alpha1-rad-s2",
                "0",
                "--tau2-nm",
                "0",
            ],
            "--omega1-rad-s 1e308: θ̇1 (rad/s) must be between",
        ),
        (
            vec![
                "critical-grip",
                "--scenario",
                "bench-press",
                "--tau2-ratio",
                "0",
                "--d",
                "0.3",
            ],
            "--d (or `d` in the parameter file) has no effect here",
        ),
    ] {
        fails(&args, needle);
    }
    // A grip at d = l1 − l2, where the arm folds flat onto the track: the integration
    // stalls, and the message says where and why in the arm's terms, not the solver's.
    let p = json(&["params"]);
    let d = p["l1"].as_f64().unwrap() - p["l2"].as_f64().unwrap();
    let d = format!("{d}");
    let args = [
        "simulate",
        "--tau1-over-mg",
        "0.5",
        "--tau2-ratio",
        "0",
        "--d",
        &d,
    ];
    fails(&args, "the integration stalled at t = ");
    fails(&args, &format!("here d = {d} m, l1 − l2 = {d} m"));
    // An angle and that angle plus turns are one start: −405° is −45°.
    let a = json(&[
        "params",
        "--scenario",
        "bench-press",
        "--theta1-0-deg",
        "-405",
    ]);
    let b = json(&[
        "params",
        "--scenario",
        "bench-press",
        "--theta1-0-deg",
        "-45",
    ]);
    assert!((a["theta1_0"].as_f64().unwrap() - b["theta1_0"].as_f64().unwrap()).abs() < 1e-12);
    // Output that cannot be written is not success.
    let full = std::fs::OpenOptions::new().write(true).open("/dev/full");
    if let Ok(full) = full {
        let status = std::process::Command::new(assert_cmd::cargo::cargo_bin("liftchain"))
            .args(["params", "--scenario", "bench-press"])
            .stdout(full)
            .stderr(std::process::Stdio::null())
            .status()
            .unwrap();
        assert_eq!(status.code(), Some(2));
    }
}

/// Whether a file is complete: an SVG ends its root element, a PNG has its end chunk.
fn complete(path: &std::path::Path) -> bool {
    let bytes = std::fs::read(path).unwrap();
    match path.extension().and_then(|e| e.to_str()) {
        Some("svg") => String::from_utf8_lossy(&bytes)
            .trim_end()
            .ends_with("</svg>"),
        Some("png") => bytes.len() > 12 && &bytes[bytes.len() - 8..bytes.len() - 4] == b"IEND",
        _ => true,
    }
}

#[test]
fn a_full_disk_leaves_whole_files_or_none() {
    // A real full disk, where the test may mount a 64 kB tmpfs (root on Linux); else skipped.
    let dir = tempfile::tempdir().unwrap();
    let mounted = std::process::Command::new("mount")
        .args(["-t", "tmpfs", "-o", "size=64k", "tmpfs"])
        .arg(dir.path())
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !mounted {
        // CI runs as root, where mounting must work: only elsewhere is the test skipped (the
        // writer that fails part-way, in `files`, runs everywhere).
        let root = std::process::Command::new("id")
            .arg("-u")
            .output()
            .is_ok_and(|o| o.stdout.trim_ascii() == b"0");
        assert!(
            !(root && std::env::var_os("CI").is_some()),
            "CI as root must be able to mount a tmpfs"
        );
        eprintln!("skipped: cannot mount a tmpfs here");
        return;
    }
    let out = dir.path().join("paper");
    let run = liftchain()
        .args(["paper", "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    // Read before the tmpfs goes.
    let files: Vec<(String, bool)> = std::fs::read_dir(&out)
        .map(|r| {
            r.map(|e| {
                let path = e.unwrap().path();
                let name = path.file_name().unwrap().to_string_lossy().into_owned();
                (name, complete(&path))
            })
            .collect()
        })
        .unwrap_or_default();
    let _ = std::process::Command::new("umount")
        .arg(dir.path())
        .status();
    assert_eq!(run.status.code(), Some(2), "a full disk is an error");
    assert!(String::from_utf8_lossy(&run.stderr).contains("No space left"));
    for (name, whole) in &files {
        assert!(
            !name.contains(".partial."),
            "{name}: a temporary left behind"
        );
        assert!(whole, "{name}: a partial file");
    }
}

#[test]
fn a_newcomer_needs_no_flag_that_has_a_sensible_default() {
    // The bench press and τ2 = 0 unless told otherwise.
    let t = json(&["threshold", "--kind", "failure"]);
    let explicit = json(&[
        "threshold",
        "--scenario",
        "bench-press",
        "--tau2-ratio",
        "0",
        "--kind",
        "failure",
    ]);
    assert_eq!(t, explicit);
    let help = liftchain().args(["eval", "--help"]).output().unwrap();
    let help = String::from_utf8_lossy(&help.stdout);
    for needle in ["θ̇1 (rad/s)", "y_p (m)", "rx (9, N)"] {
        assert!(help.contains(needle), "eval --help lacks {needle}: {help}");
    }
}
