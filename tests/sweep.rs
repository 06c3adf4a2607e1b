//! `liftchain sweep` as a user runs it: the rows and their determinism across threads and
//! shards, a lifter that cannot lift as a row with its reason, every mistake refused before
//! any work, and Ctrl-C leaving a complete CSV.

use std::path::Path;
use std::process::Stdio;
use std::time::Duration;

mod support;
use support::liftchain;

/// Runs a sweep into `out`; returns its summary.
fn sweep(args: &[&str], out: &Path) -> serde_json::Value {
    let o = liftchain()
        .arg("sweep")
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

/// Runs a sweep into `out` that must be refused; returns its message.
fn refused(args: &[&str], out: &Path) -> String {
    let out = out.to_str().unwrap();
    support::refused(&[&["sweep"], args, &["--out", out]].concat())
}

const THRESHOLDS: &[&str] = &[
    "--what",
    "thresholds",
    "--stature-m",
    "grid(1.7, 1.9, 3)",
    "--d",
    "grid(0.2, 0.3, 2)",
    "--body-mass-kg",
    "normal(80, 12.6)",
    "--draws",
    "3",
    "--seed",
    "11",
];

#[test]
fn a_threshold_sweep_is_the_same_for_any_threads_and_shards() {
    let dir = tempfile::tempdir().unwrap();
    let path = |name: &str| dir.path().join(name);
    let figures = path("figs");
    let with_figures = ["--threads", "1", "--figures", figures.to_str().unwrap()];
    let whole = sweep(&[THRESHOLDS, &with_figures].concat(), &path("one.csv"));
    assert_eq!(whole["lifters"], 18);
    assert_eq!(whole["with_reasons"], 0);
    sweep(
        &[THRESHOLDS, &["--threads", "2"]].concat(),
        &path("two.csv"),
    );
    let one = std::fs::read_to_string(path("one.csv")).unwrap();
    assert_eq!(one, std::fs::read_to_string(path("two.csv")).unwrap());
    let lines: Vec<&str> = one.lines().collect();
    assert_eq!(lines.len(), 19);
    let header: Vec<&str> = lines[0].split(',').collect();
    for column in [
        "failure_threshold_nm",
        "sticking_threshold_nm",
        "d_star_m",
        "sticking_min_v_mps",
    ] {
        assert!(header.contains(&column), "{column}");
    }
    // Every lifter's sticking threshold lies above its failure threshold.
    let at = |row: &str, name: &str| -> f64 {
        let i = header.iter().position(|h| *h == name).unwrap();
        row.split(',').nth(i).unwrap().parse().unwrap()
    };
    for row in &lines[1..] {
        assert!(
            at(row, "sticking_threshold_nm") > at(row, "failure_threshold_nm"),
            "{row}"
        );
    }
    // Three shards, in order and without their headers after the first, are the whole.
    let mut joined = String::new();
    for k in 1..=3 {
        let name = format!("shard{k}.csv");
        let s = sweep(
            &[THRESHOLDS, &["--shard", &format!("{k}/3")]].concat(),
            &path(&name),
        );
        assert_eq!(s["lifters"], 6);
        let text = std::fs::read_to_string(path(&name)).unwrap();
        let skip = if k == 1 {
            0
        } else {
            text.find('\n').unwrap() + 1
        };
        joined.push_str(&text[skip..]);
    }
    assert_eq!(joined, one);
    for figure in [
        "failure-threshold-by-grip.png",
        "sticking-threshold-by-stature.svg",
        "critical-grip-by-stature.png",
    ] {
        assert!(path("figs").join(figure).is_file(), "{figure}");
    }
    // Another seed draws other body masses.
    let reseeded: Vec<&str> = THRESHOLDS
        .iter()
        .map(|a| if *a == "11" { "12" } else { a })
        .collect();
    sweep(&reseeded, &path("other.csv"));
    assert_ne!(one, std::fs::read_to_string(path("other.csv")).unwrap());
}

#[test]
fn a_lifter_who_cannot_lift_is_a_row_with_its_reason() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("lifts.csv");
    // A grip of 0.9 m: the start posture cannot reach the track.
    let s = sweep(
        &[
            "--what",
            "lifts",
            "--tau1-nm",
            "grid(100, 300, 3)",
            "--d",
            "grid(0.25, 0.9, 2)",
        ],
        &out,
    );
    assert_eq!(s["lifters"], 6);
    assert_eq!(s["with_reasons"], 3);
    let text = std::fs::read_to_string(&out).unwrap();
    let rows: Vec<&str> = text.lines().skip(1).collect();
    // The torque runs fastest: at 0.25 m a weak torque does not start, a strong one
    // completes; at 0.9 m every row says why it has no lift.
    assert!(rows[0].contains(",does-not-start,"), "{}", rows[0]);
    assert!(rows[2].contains(",completed,"), "{}", rows[2]);
    for row in &rows[3..] {
        assert!(row.contains("out of reach"), "{row}");
    }
    // A torque given in units of Mg by mistake, repeated draws of one lifter, and figures of
    // nothing varied: done as asked, each with a warning.
    let weak = dir.path().join("weak.csv");
    let figures = dir.path().join("none");
    let s = sweep(
        &[
            "--what",
            "lifts",
            "--tau1-nm",
            "0.4",
            "--draws",
            "3",
            "--figures",
            figures.to_str().unwrap(),
        ],
        &weak,
    );
    let warnings = s["warnings"].to_string();
    for needle in [
        "each lifter is repeated 3 times",
        "no figures",
        "--tau1-nm is in N·m",
    ] {
        assert!(warnings.contains(needle), "{needle}: {warnings}");
    }
    assert_eq!(s["outcomes"]["does-not-start"], 3);
    // A normal's tail beyond the admissible torques: rows with their reason.
    let tails = dir.path().join("tails.csv");
    let s = sweep(
        &[
            "--what",
            "lifts",
            "--tau1-nm",
            "normal(100, 3000)",
            "--draws",
            "20",
        ],
        &tails,
    );
    assert!(s["with_reasons"].as_u64().unwrap() > 0, "{s}");
    let text = std::fs::read_to_string(&tails).unwrap();
    assert!(text.contains("tau1_nm drawn as -"), "{text}");
}

#[test]
fn mistakes_are_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("never.csv");
    let cases: &[(&[&str], &str)] = &[
        (
            &["--what", "thresholds", "--d", "grid(0.3, 0.2, 3)"],
            "inverted",
        ),
        (
            &["--what", "thresholds", "--stature-m", "uniform(1.8, 1.8)"],
            "empty",
        ),
        (
            &["--what", "thresholds", "--body-mass-kg", "normal(80, 0)"],
            "standard deviation",
        ),
        (
            &["--what", "thresholds", "--body-mass-kg", "normal(900, 5)"],
            "mean is out of range",
        ),
        (&["--what", "thresholds", "--shard", "3/2"], "1 ≤ K ≤ N"),
        (&["--what", "thresholds", "--shard", "0/0"], "1 ≤ K ≤ N"),
        (&["--what", "lifts"], "needs --tau1-nm"),
        (&["--what", "thresholds", "--tau1-nm", "100"], "no effect"),
        (
            &["--what", "thresholds", "--threads", "0"],
            "give 1 to 1024",
        ),
        (
            &["--what", "thresholds", "--threads", "100000"],
            "give 1 to 1024",
        ),
        (
            &["--what", "thresholds", "--d", "grid(0.2, 0.3, 1)"],
            "give 0.2 alone",
        ),
        (&["--what", "thresholds", "--draws", "0"], "at least 1"),
        (&["--tau1-nm", "100"], "--what is needed"),
    ];
    for (args, needle) in cases {
        let err = refused(args, &out);
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} wrote its output");
    }
    let err = refused(
        &["--what", "thresholds"],
        Path::new("/nonexistent/folder/rows.csv"),
    );
    assert!(
        err.contains("cannot write /nonexistent/folder/rows.csv"),
        "{err}"
    );
    // A config file's unknown key and bad dimensions.
    let config = dir.path().join("sweep.toml");
    let with_config = ["--config", config.to_str().unwrap()];
    for (text, needles) in [
        (
            "what = \"thresholds\"\nstature = 1.8\n",
            &["unknown field `stature`"][..],
        ),
        (
            "what = \"thresholds\"\nd = \"grid(0.2, 0.3)\"\n",
            &["`d` in the config file", "takes 3 values"][..],
        ),
        (
            "what = \"thresholds\"\nd = true\n",
            &["a number, or text such as"][..],
        ),
    ] {
        std::fs::write(&config, text).unwrap();
        let err = refused(&with_config, &out);
        assert!(needles.iter().all(|n| err.contains(n)), "{text}: {err}");
        assert!(!out.exists());
    }
    // A figures folder that cannot be made leaves an existing CSV as it was.
    let keep = dir.path().join("keep.csv");
    std::fs::write(&keep, "earlier rows\n").unwrap();
    let err = refused(
        &["--what", "thresholds", "--figures", "/proc/no/figures"],
        &keep,
    );
    assert!(
        err.contains("cannot write figures into /proc/no/figures"),
        "{err}"
    );
    assert_eq!(std::fs::read_to_string(&keep).unwrap(), "earlier rows\n");
    // The same file, mended, describes a sweep that the flags then override.
    std::fs::write(
        &config,
        "what = \"thresholds\"\nd = \"grid(0.2, 0.3, 2)\"\ndraws = 2\n",
    )
    .unwrap();
    let s = sweep(
        &["--config", config.to_str().unwrap(), "--draws", "1"],
        &out,
    );
    assert_eq!(s["lifters"], 2);
}

#[test]
fn ctrl_c_leaves_a_complete_csv_of_the_lifters_done() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rows.csv");
    let bin = assert_cmd::cargo::cargo_bin("liftchain");
    let child = std::process::Command::new(bin)
        .args([
            "sweep",
            "--what",
            "lifts",
            "--tau1-nm",
            "uniform(150, 300)",
            "--draws",
            "1000000",
        ])
        .arg("--out")
        .arg(&out)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Until the first chunk is written.
    for _ in 0..600 {
        if std::fs::read_to_string(&out).is_ok_and(|t| t.lines().count() > 1) {
            break;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let interrupted = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(interrupted.success());
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("interrupted") && err.contains("complete rows"),
        "{err}"
    );
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.ends_with('\n'));
    let lines: Vec<&str> = text.lines().collect();
    let fields = lines[0].split(',').count();
    assert!(lines.len() > 1 && lines.len() < 1_000_001);
    // Whole rows, numbered from 0 without a gap.
    for (i, row) in lines[1..].iter().enumerate() {
        assert_eq!(row.split(',').count(), fields, "{row}");
        assert!(row.starts_with(&format!("{i},")), "{row}");
    }
}

#[test]
fn the_capacity_law_s_rows_are_its_lifts_and_heaviest_bars() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("bars.csv");
    let s = sweep(
        &[
            "--what",
            "thresholds",
            "--law",
            "capacity",
            "--shoulder-strength",
            "grid(0.8, 1.2, 2)",
        ],
        &out,
    );
    assert_eq!(
        (s["lifters"].as_u64(), s["with_reasons"].as_u64()),
        (Some(2), Some(0))
    );
    let text = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let header: Vec<&str> = lines[0].split(',').collect();
    assert!(!header.contains(&"tau2_ratio") && !header.contains(&"bar_half_mass_kg"));
    let at = |row: &str, name: &str| -> String {
        let i = header.iter().position(|h| *h == name).unwrap();
        row.split(',').nth(i).unwrap().to_string()
    };
    let bars: Vec<f64> = lines[1..]
        .iter()
        .map(|r| at(r, "max_bar_half_mass_kg").parse().unwrap())
        .collect();
    // A stronger shoulder never presses less.
    assert!(bars[1] > bars[0], "{bars:?}");
    // The project's own subject (80 kg, 1.80 m) is `max-lift`'s lifter: the same bar.
    let o = liftchain()
        .args([
            "max-lift",
            "--law",
            "capacity",
            "--shoulder-strength",
            "1.2",
            "--sample-dt-s",
            "60",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let m: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(m["bar_half_mass_kg"].as_f64(), Some(bars[1]));
    // Lifts at full effort with the activation rising from rest, at two loads.
    let lifts = dir.path().join("lifts.csv");
    let s = sweep(
        &[
            "--what",
            "lifts",
            "--law",
            "capacity",
            "--activation-dynamics",
            "--bar-half-mass-kg",
            "grid(20, 80, 2)",
        ],
        &lifts,
    );
    assert_eq!(s["lifters"], 2);
    let text = std::fs::read_to_string(&lifts).unwrap();
    assert!(
        text.lines().nth(1).unwrap().contains(",completed,"),
        "{text}"
    );
    assert!(
        !text.lines().nth(2).unwrap().contains(",completed,"),
        "{text}"
    );
    // The other law's values are refused.
    for (args, needle) in [
        (
            &["--law", "capacity", "--tau2-ratio", "-0.5"][..],
            "--tau2-ratio has no effect",
        ),
        (
            &["--law", "capacity", "--bar-half-mass-kg", "40"][..],
            "--bar-half-mass-kg has no effect",
        ),
        (&["--shoulder-strength", "1.2"][..], "give --law capacity"),
        (
            &["--law", "capacity", "--elbow-strength", "0"][..],
            "strength factor must lie in",
        ),
    ] {
        let err = refused(
            &[&["--what", "thresholds"], args].concat(),
            &dir.path().join("never.csv"),
        );
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}
