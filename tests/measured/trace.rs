//! Measured bar traces: the Savitzky–Golay differentiator against the exact derivative of a
//! known signal with seeded noise; files in the separators, decimal marks, units and rep
//! layouts a velocity-based-training export comes in, read back to the signal that made
//! them; landmarks found by prominence on noisy curves; and the mistakes, named.

use super::liftchain;
use liftchain::trace::{SavitzkyGolay, TraceOptions, landmarks, read_trace};

/// A concentric phase's velocity (m/s) at t ∈ [0, 1.2] s: a first peak near 0.25 s, a
/// sticking dip near 0.6 s, a second rise, and zero at both ends.
fn lift_velocity(t: f64) -> f64 {
    let s = t / 1.2;
    let bump = |c: f64, w: f64| (-((s - c) / w).powi(2)).exp();
    (std::f64::consts::PI * s).sin() * (0.55 * bump(0.2, 0.16) + 0.4 * bump(0.75, 0.2) + 0.12)
}

/// Uniform noise in ±a, from a seeded generator.
fn noise(rng: &mut fastrand::Rng, a: f64) -> f64 {
    (rng.f64() * 2.0 - 1.0) * a
}

#[test]
fn the_differentiator_recovers_a_known_derivative_through_noise() {
    let dt = 0.01;
    let y = |t: f64| 0.3 * (2.0 * std::f64::consts::PI * 0.8 * t).sin() + 0.1 * t * t;
    let dy = |t: f64| {
        0.3 * 2.0 * std::f64::consts::PI * 0.8 * (2.0 * std::f64::consts::PI * 0.8 * t).cos()
            + 0.2 * t
    };
    let times: Vec<f64> = (0..300).map(|k| k as f64 * dt).collect();
    let sg = SavitzkyGolay::for_spacing(0.1, dt, 2);
    assert_eq!((sg.window, sg.order), (11, 2));
    let rms = |est: &[f64]| {
        (est.iter()
            .zip(&times)
            .map(|(e, &t)| (e - dy(t)).powi(2))
            .sum::<f64>()
            / est.len() as f64)
            .sqrt()
    };
    let clean: Vec<f64> = times.iter().map(|&t| y(t)).collect();
    let exact = rms(&sg.derivative(&clean, dt).unwrap());
    assert!(exact < 0.02, "bias without noise: {exact} m/s");
    // ±1 mm of noise, many seeds: the error stays at a few cm/s, where a two-point
    // difference's is ten times that.
    for seed in 0..20 {
        let mut rng = fastrand::Rng::with_seed(seed);
        let noisy: Vec<f64> = clean.iter().map(|y| y + noise(&mut rng, 0.001)).collect();
        let err = rms(&sg.derivative(&noisy, dt).unwrap());
        let naive: Vec<f64> = noisy.windows(2).map(|w| (w[1] - w[0]) / dt).collect();
        let naive_err = (naive
            .iter()
            .zip(&times)
            .map(|(e, &t)| (e - dy(t + dt / 2.0)).powi(2))
            .sum::<f64>()
            / naive.len() as f64)
            .sqrt();
        assert!(err < 0.04, "seed {seed}: {err} m/s");
        assert!(
            err < naive_err / 3.0,
            "seed {seed}: {err} vs two-point {naive_err}"
        );
    }
}

fn write(dir: &tempfile::TempDir, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.path().join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn a_semicolon_export_with_decimal_commas_splits_into_reps_at_rests() {
    // Two reps at 50 Hz in ms and cm/s, each a second of rest, an eccentric dip and the
    // concentric phase, separated by rests; noise of ±0.5 cm/s.
    let mut rng = fastrand::Rng::with_seed(3);
    let mut text = String::from("Zeit (ms);Velocity (cm/s)\n");
    let mut t: f64 = 0.0;
    let mut truth_starts = Vec::new();
    for _ in 0..2 {
        for _ in 0..50 {
            text.push_str(&format!(
                "{};{}\n",
                (t * 1000.0).round(),
                format!("{:.2}", noise(&mut rng, 0.5)).replace('.', ",")
            ));
            t += 0.02;
        }
        for k in 0..40 {
            let v = -40.0 * (std::f64::consts::PI * k as f64 / 40.0).sin();
            text.push_str(&format!(
                "{};{}\n",
                (t * 1000.0).round(),
                format!("{v:.2}").replace('.', ",")
            ));
            t += 0.02;
        }
        truth_starts.push(t);
        for k in 0..=60 {
            let v = 100.0 * lift_velocity(k as f64 * 0.02);
            text.push_str(&format!(
                "{};{}\n",
                (t * 1000.0).round(),
                format!("{:.2}", v + noise(&mut rng, 0.5)).replace('.', ",")
            ));
            t += 0.02;
        }
    }
    for _ in 0..50 {
        text.push_str(&format!("{};0\n", (t * 1000.0).round()));
        t += 0.02;
    }
    let dir = tempfile::tempdir().unwrap();
    let path = write(&dir, "vbt.csv", &text);
    let options = TraceOptions {
        time_column: Some("Zeit (ms)".into()),
        ..TraceOptions::default()
    };
    let trace = read_trace(&path, &options).unwrap();
    assert_eq!((trace.delimiter, trace.decimal_comma), (';', true));
    assert_eq!(
        trace.reps.len(),
        2,
        "{:?}",
        trace.reps.iter().map(|r| r.start_s).collect::<Vec<_>>()
    );
    for (rep, start) in trace.reps.iter().zip(&truth_starts) {
        assert!(
            (rep.start_s - start).abs() <= 0.02,
            "{} vs {start}",
            rep.start_s
        );
        assert!(
            (rep.duration_s() - 1.2).abs() <= 0.04,
            "{}",
            rep.duration_s()
        );
        let truth = (0..=1200)
            .map(|k| lift_velocity(k as f64 * 1e-3))
            .fold(0.0, f64::max);
        assert!(
            (rep.peak_mps() - truth).abs() < 0.01,
            "{} vs {truth}",
            rep.peak_mps()
        );
        let l = landmarks(&rep.concentric);
        let min = l.sticking_min.expect("the lift has a sticking region");
        assert!((0.5..0.8).contains(&min.t_s), "{}", min.t_s);
        assert!(
            (0.1..0.4).contains(&l.first_peak.t_s),
            "{}",
            l.first_peak.t_s
        );
    }
}

#[test]
fn a_position_trace_with_a_rep_column_is_differentiated() {
    // Positions in mm at 100 Hz, two reps in a rep column, ±0.5 mm of noise.
    let mut rng = fastrand::Rng::with_seed(8);
    let mut text = String::from("rep,t_s,bar position (mm)\n");
    for rep in 1..=2 {
        let mut y = 0.0;
        for k in 0..=120 {
            let t = k as f64 * 0.01;
            text.push_str(&format!(
                "{rep},{:.2},{:.3}\n",
                5.0 * rep as f64 + t,
                1000.0 * y + noise(&mut rng, 0.5)
            ));
            y += 0.01 * lift_velocity(t + 0.005);
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let path = write(&dir, "pos.csv", &text);
    let trace = read_trace(&path, &TraceOptions::default()).unwrap();
    assert_eq!(trace.rep_column.as_deref(), Some("rep"));
    assert_eq!(trace.differentiator.unwrap().window, 11);
    assert_eq!(
        trace.reps.iter().map(|r| r.number).collect::<Vec<_>>(),
        [1, 2]
    );
    for rep in &trace.reps {
        // The velocity where the true one is well above zero, within a few cm/s.
        for &(t, v) in &rep.concentric {
            let truth = lift_velocity(t + rep.start_s - 5.0 * rep.number as f64);
            if truth > 0.1 {
                assert!(
                    (v - truth).abs() < 0.05,
                    "rep {} at {t}: {v} vs {truth}",
                    rep.number
                );
            }
        }
    }
}

#[test]
fn grinders_touch_and_go_reps_and_twitches_are_read_as_lifted() {
    // Three reps at 100 Hz with ±1 cm/s of noise: a grinder whose sticking minimum is 1 cm/s
    // (the noise takes single samples below zero there), then two touch-and-go reps with a
    // 0.3 s pause at the bottom, and a 3 cm/s twitch during the rest between.
    let mut rng = fastrand::Rng::with_seed(4);
    let mut text = String::from("t_s,v_mps\n");
    let mut t: f64 = 0.0;
    let mut push = |t: &mut f64, v: f64, rng: &mut fastrand::Rng| {
        text.push_str(&format!("{:.2},{:.4}\n", t, v + noise(rng, 0.01)));
        *t += 0.01;
    };
    let grinder = |s: f64| {
        let bump = |c: f64, w: f64| (-((s - c) / w).powi(2)).exp();
        (std::f64::consts::PI * s).sin() * (0.45 * bump(0.2, 0.12) + 0.5 * bump(0.8, 0.15))
            + 0.01 * (std::f64::consts::PI * s).sin()
    };
    for _ in 0..50 {
        push(&mut t, 0.0, &mut rng);
    }
    for k in 0..=200 {
        push(&mut t, grinder(k as f64 / 200.0), &mut rng);
    }
    for k in 0..100 {
        push(
            &mut t,
            if (40..43).contains(&k) { 0.03 } else { 0.0 },
            &mut rng,
        );
    }
    for _ in 0..2 {
        for k in 0..=80 {
            push(
                &mut t,
                -0.5 * (std::f64::consts::PI * k as f64 / 80.0).sin(),
                &mut rng,
            );
        }
        for _ in 0..30 {
            push(&mut t, 0.0, &mut rng);
        }
        for k in 0..=100 {
            push(
                &mut t,
                0.6 * (std::f64::consts::PI * k as f64 / 100.0).sin(),
                &mut rng,
            );
        }
    }
    for _ in 0..50 {
        push(&mut t, 0.0, &mut rng);
    }
    let dir = tempfile::tempdir().unwrap();
    let path = write(&dir, "set.csv", &text);
    let trace = read_trace(&path, &TraceOptions::default()).unwrap();
    let durations: Vec<f64> = trace.reps.iter().map(|r| r.duration_s()).collect();
    assert_eq!(trace.reps.len(), 3, "{durations:?}");
    // The grinder is whole (2 s, less the few hundredths at each end where it moves slower
    // than the 5 mm/s edge), and its sticking region is found.
    assert!((durations[0] - 2.0).abs() < 0.1, "{durations:?}");
    assert!(landmarks(&trace.reps[0].concentric).sticking_min.is_some());
    for d in &durations[1..] {
        assert!((d - 1.0).abs() < 0.05, "{durations:?}");
    }
}

#[test]
fn a_curve_without_a_dip_has_no_sticking_region() {
    let mut rng = fastrand::Rng::with_seed(1);
    let curve: Vec<(f64, f64)> = (0..=100)
        .map(|k| {
            let t = k as f64 * 0.01;
            (
                t,
                (std::f64::consts::PI * t).sin() * 0.6 + noise(&mut rng, 0.01),
            )
        })
        .collect();
    let l = landmarks(&curve);
    assert!(l.sticking_min.is_none(), "{l:?}");
    assert!((l.first_peak.t_s - 0.5).abs() < 0.1);
}

#[test]
fn the_command_reads_a_trace_feeds_cdtw_and_names_mistakes() {
    let dir = tempfile::tempdir().unwrap();
    let mut text = String::from("t_s\tv_mps\n");
    for k in 0..=60 {
        text.push_str(&format!(
            "{}\t{}\n",
            k as f64 * 0.02,
            format!("{:.4}", lift_velocity(k as f64 * 0.02)).replace('.', ",")
        ));
    }
    let path = write(&dir, "tab.tsv", &text);
    let p = path.to_str().unwrap();
    let out = liftchain().args(["trace", "--file", p]).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["delimiter"], "\t");
    assert_eq!(v["reps"][0]["sticking_region"], "found");
    // One rep's concentric phase as CSV, compared with itself: SI 1.
    let out = liftchain()
        .args(["trace", "--file", p, "--rep", "1", "--format", "csv"])
        .output()
        .unwrap();
    let rep = write(&dir, "rep.csv", &String::from_utf8(out.stdout).unwrap());
    let r = rep.to_str().unwrap();
    let out = liftchain()
        .args(["cdtw", "--a", r, "--b", r])
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["si"], 1.0);
    let fails = |file: &str, extra: &[&str], needle: &str| {
        let mut args = vec!["trace", "--file", file];
        args.extend_from_slice(extra);
        let out = liftchain().args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    };
    let no_unit = write(&dir, "no_unit.csv", "time,velocity\n0,0\n1,1\n");
    fails(
        no_unit.to_str().unwrap(),
        &[],
        "the time column `time` carries no unit",
    );
    fails(
        no_unit.to_str().unwrap(),
        &["--time-unit", "s"],
        "the value column `velocity` carries no unit",
    );
    fails(
        no_unit.to_str().unwrap(),
        &["--time-unit", "s", "--value-unit", "cm"],
        "is a Velocity by its name or --quantity, but its unit cm is a Position's",
    );
    fails(
        no_unit.to_str().unwrap(),
        &["--value-column", "speed"],
        "--value-column `speed` is not a column; the header has time, velocity",
    );
    let down = write(&dir, "down.csv", "t_s,v_mps\n0,0\n0.1,-0.2\n0.2,0\n");
    fails(
        down.to_str().unwrap(),
        &[],
        "no repetition raises the bar by 0.05 m or more",
    );
    let uneven = write(
        &dir,
        "uneven.csv",
        "t_s,y_m\n0,0\n0.01,0.001\n0.03,0.002\n0.04,0.003\n0.05,0.004\n",
    );
    fails(uneven.to_str().unwrap(), &[], "must be sampled evenly");
    let bad = write(&dir, "bad.csv", "t_s,v_mps\n0,0\n0.1,fast\n");
    fails(
        bad.to_str().unwrap(),
        &[],
        "line 3: `fast` in column `v_mps` is not a finite number",
    );
    // Values no bar reaches: a unit or a sentinel, named with the line, in exponent form.
    let fast = write(&dir, "fast.csv", "t_s,v_mps\n0,0\n0.1,0.5\n0.2,1e300\n");
    fails(
        fast.to_str().unwrap(),
        &[],
        "line 4: `1e300` in column `v_mps` is 1e300 m/s, beyond the 20 m/s",
    );
    let far = write(&dir, "far.csv", "t_s,y_mm\n0,0\n0.1,50\n0.2,12000\n");
    fails(far.to_str().unwrap(), &[], "is 12 m, beyond the 10 m");
    let late = write(&dir, "late.csv", "t_s,v_mps\n0,0\n1e300,0.5\n");
    fails(
        late.to_str().unwrap(),
        &[],
        "is 1e300 s after the first time, beyond the 86400 s",
    );
    // A clock's times (seconds since 1970) are read: the span is what is bounded.
    let mut clock = String::from("timestamp (s),v_mps\n");
    for k in 0..=100 {
        let t = k as f64 * 0.01;
        clock.push_str(&format!("{},{}\n", 1.7e9 + t, lift_velocity(t)));
    }
    let clock = write(&dir, "clock.csv", &clock);
    let read = read_trace(&clock, &TraceOptions::default()).unwrap();
    assert_eq!(read.reps.len(), 1);
    fails(p, &["--rep", "4"], "--rep 4: the trace's reps are 1");
    let empty = write(&dir, "empty.csv", "");
    fails(empty.to_str().unwrap(), &[], "the file is empty");
    let header = write(&dir, "header.csv", "t_s,v_mps\n");
    fails(
        header.to_str().unwrap(),
        &[],
        "the file has a header but no samples",
    );
    let one = write(&dir, "one.csv", "t_s,v_mps\n0,0.3\n");
    fails(one.to_str().unwrap(), &[], "rep 1 has one sample");
    let huge = write(&dir, "huge.csv", &"t_s,v_mps\n".repeat(120_000));
    fails(
        huge.to_str().unwrap(),
        &[],
        "more than the 1048576 it may have",
    );
    fails(p, &["--window-s", "0"], "--window-s 0: must be positive");
}
