//! `liftchain max-lift` and `simulate --law`, run as a user runs them: the fields printed,
//! and the mistakes (exit code 2, one message naming the value and what to do).

use crate::support::{fails, run};

/// The number after `key` in a CSV comment line, up to the next comma or space.
fn number_after(line: &str, key: &str) -> f64 {
    let at = line.find(key).unwrap_or_else(|| panic!("{key} in {line}")) + key.len();
    line[at..]
        .split([',', ' '])
        .next()
        .unwrap()
        .parse()
        .unwrap()
}

#[test]
fn max_lift_prints_the_heaviest_bar_and_its_lift() {
    let v: serde_json::Value = serde_json::from_str(&run(&[
        "max-lift",
        "--scenario",
        "overhead-press",
        "--activation-dynamics",
        "--sample-dt-s",
        "0.02",
    ]))
    .unwrap();
    let m = v["bar_half_mass_kg"].as_f64().unwrap();
    let fails_from = v["fails_from_kg"].as_f64().unwrap();
    assert!(
        m > 0.5 && fails_from > m && fails_from <= m * 1.0005,
        "{m} {fails_from}"
    );
    assert_eq!(v["outcome"], "completed");
    assert_eq!(v["law"], "capacity");
    let duration = v["duration_s"].as_f64().unwrap();
    let samples = v["samples"].as_array().unwrap();
    let rise = v["end"]["y_m"].as_f64().unwrap() - samples[0]["y_m"].as_f64().unwrap();
    assert!((v["mean_velocity_mps"].as_f64().unwrap() - rise / duration).abs() < 1e-12);
    for landmark in ["first_peak", "sticking_min"] {
        let l = &v[landmark];
        assert!(
            l.is_null() || (l["t_s"].is_f64() && l["y_m"].is_f64() && l["v_mps"].is_f64()),
            "{l}"
        );
    }
    assert!(v["phases"].is_null() || v["phases"].as_array().unwrap().len() == 3);
    // Each sample carries the capacity's torques: a shoulder mover, an elbow extensor.
    assert!(samples.iter().all(|x| x["tau1_nm"].as_f64().unwrap() > 0.0));
    assert!(samples.iter().all(|x| x["tau2_nm"].as_f64().unwrap() < 0.0));
    assert!(v["activation"]["lead_s"].as_f64().unwrap() > 0.0);
    // The overhead press's start flexes the elbow past the source's passive curve.
    assert!(
        v["warnings"][0].as_str().unwrap().starts_with("elbow:"),
        "{}",
        v["warnings"]
    );
    // A stronger elbow lifts more.
    let stronger: serde_json::Value = serde_json::from_str(&run(&[
        "max-lift",
        "--scenario",
        "overhead-press",
        "--activation-dynamics",
        "--sample-dt-s",
        "0.02",
        "--elbow-strength",
        "1.2",
    ]))
    .unwrap();
    assert!(stronger["bar_half_mass_kg"].as_f64().unwrap() > m);
}

#[test]
fn max_lift_writes_csv_with_its_load_first() {
    let csv = run(&[
        "max-lift",
        "--law",
        "constant",
        "--format",
        "csv",
        "--sample-dt-s",
        "0.05",
    ]);
    let mut lines = csv.lines();
    assert!(lines.next().unwrap().starts_with("# bar_half_mass_kg: "));
    // The bench's start is past the shoulder's passive curve, which the constant law leaves
    // out: no warning (the capacity law's lift warns of it).
    assert!(!csv.contains("# warning:"), "{csv}");
    assert!(csv.lines().any(|l| l == "t_s,y_m,v_mps,tau1_nm,tau2_nm"));
    // Constant torques: every row the same pair.
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("t_s"))
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert!(rows.len() > 10);
    assert!(
        rows.iter()
            .all(|r| r[3] == rows[0][3] && r[4] == rows[0][4])
    );
    // The law's line names them: the table's pair.
    let law = csv.lines().nth(1).unwrap();
    assert!(law.starts_with("# law: constant, "), "{law}");
    assert_eq!(
        [number_after(law, "tau1_nm "), number_after(law, "tau2_nm ")],
        [rows[0][3], rows[0][4]]
    );
}

#[test]
fn max_lift_csv_heads_its_table_with_what_its_json_says() {
    let args = [
        "max-lift",
        "--scenario",
        "overhead-press",
        "--sample-dt-s",
        "0.05",
    ];
    let v: serde_json::Value = serde_json::from_str(&run(&args)).unwrap();
    let csv = run(&[&args[..], &["--format", "csv"]].concat());
    let head: Vec<&str> = csv.lines().take_while(|l| l.starts_with('#')).collect();
    for key in ["bar_half_mass_kg", "fails_from_kg", "mean_velocity_mps"] {
        assert_eq!(
            number_after(head[0], &format!("{key}: ")),
            v[key].as_f64().unwrap(),
            "{key}"
        );
    }
    // The lifter's law, activation and strength.
    let law = head[1];
    assert!(
        law.starts_with("# law: capacity, activation: level 1, dynamics false"),
        "{law}"
    );
    let a = &v["activation"];
    assert_eq!(
        number_after(law, "at_start "),
        a["at_start"].as_f64().unwrap()
    );
    assert_eq!(number_after(law, "lead_s "), a["lead_s"].as_f64().unwrap());
    assert_eq!(
        number_after(law, "shoulder "),
        v["strength"]["shoulder"].as_f64().unwrap()
    );
    assert_eq!(
        number_after(law, "elbow "),
        v["strength"]["elbow"].as_f64().unwrap()
    );
    assert!(
        !law.contains("tau1_nm"),
        "the capacity law has no constant torques: {law}"
    );
    // The phases, each with its start and end times, duration and rise.
    let phases = v["phases"].as_array().expect("this lift sticks");
    let lines: Vec<&&str> = head.iter().filter(|l| l.starts_with("# phase ")).collect();
    assert_eq!(lines.len(), phases.len(), "{head:?}");
    for (line, ph) in lines.iter().zip(phases) {
        let name = ph["name"].as_str().unwrap();
        assert!(line.starts_with(&format!("# phase {name}: ")), "{line}");
        assert_eq!(
            number_after(line, "t_s "),
            ph["start"]["t_s"].as_f64().unwrap()
        );
        assert_eq!(
            number_after(line, " to "),
            ph["end"]["t_s"].as_f64().unwrap()
        );
        assert_eq!(
            number_after(line, "duration_s "),
            ph["duration_s"].as_f64().unwrap()
        );
        assert_eq!(
            number_after(line, "rise_m "),
            ph["rise_m"].as_f64().unwrap()
        );
    }
}

#[test]
fn simulate_takes_the_capacity_law() {
    let v: serde_json::Value = serde_json::from_str(&run(&[
        "simulate",
        "--law",
        "capacity",
        "--bar-half-mass-kg",
        "30",
        "--sample-dt-s",
        "0.02",
    ]))
    .unwrap();
    assert_eq!(v["outcome"], "completed");
    assert!(v["tau1_nm"].is_null());
    // Heavier than the maximal lift: it fails, and says so in the outcome, not an error.
    let v: serde_json::Value = serde_json::from_str(&run(&[
        "simulate",
        "--law",
        "capacity",
        "--bar-half-mass-kg",
        "150",
    ]))
    .unwrap();
    assert_ne!(v["outcome"], "completed");
}

#[test]
fn simulate_takes_elastic_tendons() {
    // Stronger shoulder muscles than the source's, so that the bar moves.
    let lift = [
        "simulate",
        "--scenario",
        "overhead-press",
        "--law",
        "hill-elastic",
        "--shoulder-strength",
        "3",
        "--activation-dynamics",
        "--bar-half-mass-kg",
        "0.5",
    ];
    let v: serde_json::Value = serde_json::from_str(&run(&lift)).unwrap();
    assert_eq!(v["law"], "hill-elastic");
    assert!(v["duration_s"].as_f64().unwrap() > 0.1, "{}", v["outcome"]);
    // The same lifter through rigid tendons is another lift (docs/parameters.md).
    let rigid = [&lift[..4], &["hill"], &lift[5..]].concat();
    let r: serde_json::Value = serde_json::from_str(&run(&rigid)).unwrap();
    let peak = |v: &serde_json::Value| v["first_peak"]["v_mps"].as_f64().unwrap();
    assert!(peak(&v) < 0.9 * peak(&r), "{} vs {}", peak(&v), peak(&r));
    // Below the fibres' least activation, the lift says so.
    let idle = [&lift[..], &["--activation", "0.005"]].concat();
    let w: serde_json::Value = serde_json::from_str(&run(&idle)).unwrap();
    let warnings = w["warnings"].to_string();
    assert!(
        warnings.contains("elastic tendons' fibres work at 0.01"),
        "{warnings}"
    );
    fails(
        &["simulate", "--law", "hill-elastic", "--tau1-over-mg", "1"],
        "--law hill-elastic sets the torques itself",
    );
}

#[test]
fn mistakes_are_named() {
    fails(
        &["max-lift", "--activation", "1.5"],
        "--activation 1.5: an activation level must be between 0 and 1",
    );
    fails(&["max-lift", "--activation", "-0.1"], "between 0 and 1");
    fails(
        &["max-lift", "--law", "hill-type"],
        "invalid value 'hill-type' for '--law",
    );
    fails(
        &["max-lift", "--bar-half-mass-kg", "40"],
        "the bar's mass is what max-lift finds",
    );
    fails(
        &["max-lift", "--shoulder-strength", "0"],
        "--shoulder-strength 0: a factor on τ_max must be between 0.001 and 10",
    );
    fails(
        &["max-lift", "--law", "constant", "--activation-dynamics"],
        "--activation-dynamics applies to --law capacity",
    );
    fails(
        &[
            "max-lift",
            "--elbow-strength",
            "0.001",
            "--shoulder-strength",
            "0.001",
        ],
        "no maximal lift: even a half bar of 0.5 kg does not complete",
    );
    fails(
        &["max-lift", "--m2-kg", "3"],
        "`m2_kg` (--m2-kg or a --params file) is link 2's mass with the half bar in it, and the search for the heaviest bar varies the bar",
    );
    fails(
        &["max-lift", "--i2-kg-m2", "5.15"],
        "`i2_kg_m2` (--i2-kg-m2 or a --params file) is link 2's inertia",
    );
    fails(
        &[
            "simulate",
            "--law",
            "capacity",
            "--bar-half-mass-kg",
            "100",
            "--m2-kg",
            "3",
        ],
        "m2 = 3 kg is link 2 with the half bar at the hand, so it cannot be lighter than the half bar's 100 kg",
    );
    fails(&["simulate"], "give the torques");
    fails(
        &["simulate", "--activation", "0.5"],
        "go with a full-effort law: give --law capacity, constant, hill or hill-elastic",
    );
    fails(
        &["simulate", "--law", "capacity", "--tau1-over-mg", "1"],
        "--law capacity sets the torques itself",
    );
    fails(
        &["simulate", "--tau1-over-mg", "1"],
        "needs the elbow's torque too",
    );
    fails(
        &["simulate", "--tau2-ratio", "-0.5"],
        "go with --tau1-over-mg",
    );
    fails(
        &[
            "simulate",
            "--tau1-over-mg",
            "1",
            "--tau2-ratio",
            "-0.5",
            "--activation",
            "0.5",
        ],
        "do not apply",
    );
}

#[test]
fn a_capacity_file_gives_the_lifter_own_rows() {
    let dir = tempfile::tempdir().unwrap();
    let file = |name: &str, text: &str| {
        let path = dir.path().join(name);
        std::fs::write(&path, text).unwrap();
        path.to_str().unwrap().to_string()
    };
    let args = |extra: &[&'static str]| {
        let bench = [
            "max-lift",
            "--scenario",
            "bench-press",
            "--sample-dt-s",
            "0.05",
        ];
        [&bench[..], extra].concat()
    };
    let max_kg = |extra: &[&str]| -> (f64, serde_json::Value) {
        let mut a = args(&[]);
        a.extend_from_slice(extra);
        let v: serde_json::Value = serde_json::from_str(&run(&a)).unwrap();
        (v["bar_half_mass_kg"].as_f64().unwrap(), v)
    };
    // A shoulder τ_max 1.2 times the source's row is the row at a strength factor of 1.2.
    let own = file(
        "own.toml",
        "# a dynamometer's peak\n[shoulder]\ntau_max_nm = 154.1952\n",
    );
    let (by_file, v) = max_kg(&["--capacity-file", &own]);
    // The output records the rows the law read, and its warnings name the changed row.
    let changed = "gymnast ShoulderHorizontalAdduction as own.toml changes it";
    let shoulder = &v["capacity_rows"]["shoulder"];
    assert_eq!(shoulder["tau_max_nm"], 154.1952, "{shoulder}");
    assert_eq!(shoulder["source"], changed, "{shoulder}");
    assert_eq!(
        v["capacity_rows"]["elbow"]["source"],
        "gymnast ElbowExtension"
    );
    let warning = v["warnings"][0].as_str().unwrap();
    assert!(
        warning.contains(&format!("outside what {changed} covers")),
        "{warning}"
    );
    let mut csv_args = args(&["--format", "csv"]);
    csv_args.extend_from_slice(&["--capacity-file", &own]);
    let csv = run(&csv_args);
    let law = csv.lines().nth(1).unwrap();
    assert!(
        law.ends_with(&format!(
            ", rows: shoulder {changed}, elbow gymnast ElbowExtension"
        )),
        "{law}"
    );
    let (by_factor, _) = max_kg(&["--shoulder-strength", "1.2"]);
    let (source, warned) = max_kg(&[]);
    assert!(by_file > source * 1.05, "{by_file} {source}");
    assert!(
        (by_file - by_factor).abs() < 1e-9 * by_factor,
        "{by_file} {by_factor}"
    );
    // The constant law reads the same row.
    let (constant, _) = max_kg(&["--law", "constant", "--capacity-file", &own]);
    let (constant_factor, _) = max_kg(&["--law", "constant", "--shoulder-strength", "1.2"]);
    assert!(
        (constant - constant_factor).abs() < 1e-9 * constant,
        "{constant} {constant_factor}"
    );
    // A passive curve ending past the bench's start (135°): its warning goes.
    assert!(
        warned["warnings"][0]
            .as_str()
            .unwrap()
            .starts_with("shoulder:"),
        "{warned}"
    );
    let longer = file("longer.toml", "[shoulder]\npassive_one_rad = 2.5\n");
    let (_, quiet) = max_kg(&["--capacity-file", &longer]);
    assert_eq!(quiet["warnings"], serde_json::json!([]), "{quiet}");

    let bad = file("bad.toml", "[shoulder]\ntau_max_nm = 0.0\n");
    fails(
        &["max-lift", "--capacity-file", &bad],
        "bad.toml [shoulder]: gymnast ShoulderHorizontalAdduction as bad.toml changes it: tau_max_nm must be a positive number of N·m, not 0",
    );
    let slow = file("slow.toml", "[elbow]\nomega_max_rad_s = -3\n");
    fails(
        &["simulate", "--law", "capacity", "--capacity-file", &slow],
        "slow.toml [elbow]: gymnast ElbowExtension as slow.toml changes it: omega_max_rad_s must be a positive number of rad/s, not -3",
    );
    let typo = file("typo.toml", "[shoulder]\ntau_max = 100.0\n");
    fails(
        &["max-lift", "--capacity-file", &typo],
        "unknown field `tau_max`, expected one of `source`, `tau_max_nm`",
    );
    let wrist = file("wrist.toml", "[wrist]\ntau_max_nm = 10.0\n");
    fails(
        &["max-lift", "--capacity-file", &wrist],
        "unknown field `wrist`",
    );
    fails(
        &["max-lift", "--capacity-file", "no-such-file.toml"],
        "cannot read the capacity file no-such-file.toml",
    );
    fails(
        &[
            "max-lift",
            "--scenario",
            "overhead-press",
            "--law",
            "hill",
            "--capacity-file",
            &own,
        ],
        "--capacity-file applies to --law capacity and constant",
    );
    fails(
        &[
            "simulate",
            "--tau1-over-mg",
            "0.5",
            "--tau2-ratio",
            "-0.5",
            "--capacity-file",
            &own,
        ],
        "with torques given they do not apply",
    );
}

#[test]
fn an_activation_of_minus_zero_is_zero() {
    let v: serde_json::Value = serde_json::from_str(&run(&[
        "simulate",
        "--law",
        "capacity",
        "--activation=-0",
        "--bar-half-mass-kg",
        "1",
        "--sample-dt-s",
        "0.1",
    ]))
    .unwrap();
    let level = v["activation"]["level"].as_f64().unwrap();
    assert!(
        level == 0.0 && level.is_sign_positive(),
        "{}",
        v["activation"]
    );
}
