//! `liftchain compare`: a "measured" trace made from the model's own lift with seeded noise
//! is found close to that lift (high SI, a small p) and farther from a lift with other
//! torques; the regions are cut at each curve's landmarks; the files are written.

use super::support::{fails, json, run};
use liftchain::similarity::{REGIONS, Settings, compare};
use liftchain::trace::landmarks;

/// A two-humped concentric velocity (m/s) over `duration` s.
fn curve(duration: f64, dip: f64) -> Vec<(f64, f64)> {
    (0..=200)
        .map(|k| {
            let t = duration * k as f64 / 200.0;
            let s = t / duration;
            let bump = |c: f64, w: f64| (-((s - c) / w).powi(2)).exp();
            (
                t,
                (std::f64::consts::PI * s).sin()
                    * (0.5 * bump(0.25, 0.15) + dip * bump(0.75, 0.2) + 0.1),
            )
        })
        .collect()
}

#[test]
fn regions_are_scored_where_both_curves_stick_and_named_where_not() {
    let s = Settings {
        window: 0.2,
        points: 101,
        shuffles: 200,
        seed: 4,
    };
    let model = curve(1.2, 0.45);
    let mut rng = fastrand::Rng::with_seed(2);
    let measured: Vec<(f64, f64)> = curve(1.5, 0.45)
        .iter()
        .map(|&(t, v)| (t, v + (rng.f64() - 0.5) * 0.01))
        .collect();
    let c = compare(&model, landmarks(&model), &measured, &s);
    assert_eq!(
        c.regions.iter().map(|r| r.region).collect::<Vec<_>>(),
        REGIONS
    );
    for r in c.regions.iter().chain([&c.overall]) {
        // The same shape at another pace: close in normalised time.
        assert!(r.si.unwrap() > 0.97, "{}: {:?}", r.region, r.si);
        assert!(
            r.permutation.unwrap().p < 0.05,
            "{}: {:?}",
            r.region,
            r.permutation
        );
    }
    // Another shape: lower SI overall.
    let other = curve(1.2, 0.05);
    let far = compare(&other, landmarks(&other), &measured, &s);
    assert!(far.overall.si.unwrap() < c.overall.si.unwrap());
    // A curve without a dip: its regions are not applicable, the whole lift still scored.
    let flat: Vec<(f64, f64)> = (0..=100)
        .map(|k| {
            (
                k as f64 * 0.01,
                (std::f64::consts::PI * k as f64 / 100.0).sin(),
            )
        })
        .collect();
    let none = compare(&flat, landmarks(&flat), &measured, &s);
    assert!(none.regions.iter().all(|r| r.si.is_none()
        && r.note.as_deref() == Some("not applicable: the model's curve has no sticking region")));
    assert!(none.overall.si.is_some());
}

#[test]
fn the_command_writes_the_report_and_the_figures() {
    // The model's lift near its failure threshold, written as a measured trace with noise.
    let tau = "0.34";
    let csv = run(&[
        "simulate",
        "--tau1-over-mg",
        tau,
        "--tau2-ratio",
        "0",
        "--format",
        "csv",
        "--sample-dt-s",
        "0.01",
    ]);
    let mut rng = fastrand::Rng::with_seed(5);
    let mut trace = String::from("time (s);velocity (m/s)\n");
    for line in csv
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("t_s"))
    {
        let f: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        trace.push_str(&format!(
            "{};{}\n",
            f[0],
            format!("{:.5}", f[2] + (rng.f64() - 0.5) * 0.01).replace('.', ",")
        ));
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("lift.csv");
    std::fs::write(&path, trace).unwrap();
    let out_dir = dir.path().join("cmp");
    let (path, out) = (path.to_str().unwrap(), out_dir.to_str().unwrap());
    let run_compare = |tau1: &str| {
        json(&[
            "compare",
            "--trace",
            path,
            "--tau1-over-mg",
            tau1,
            "--tau2-ratio",
            "0",
            "--shuffles",
            "100",
            "--out",
            out,
        ])
    };
    let same = run_compare(tau);
    let other = run_compare("0.6");
    let si = |v: &serde_json::Value| v["overall"]["si"].as_f64().unwrap();
    assert!(si(&same) > 0.98, "{same}");
    assert!(si(&other) < si(&same));
    for name in [
        "compare.json",
        "compare.md",
        "compare_time.svg",
        "compare_normalised_time.png",
        "compare_height.svg",
    ] {
        assert!(out_dir.join(name).exists(), "{name}");
    }
    let md = std::fs::read_to_string(out_dir.join("compare.md")).unwrap();
    assert!(md.contains("| whole lift |"));
    // A model lift that fails is not compared.
    fails(
        &[
            "compare",
            "--trace",
            path,
            "--tau1-over-mg",
            "0.1",
            "--tau2-ratio",
            "0",
            "--out",
            out,
        ],
        "the model's lift does not complete",
    );
}
