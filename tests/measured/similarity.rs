//! The article's similarity: cDTW against a second, brute-force implementation (every cell
//! of the matrix, then the path traced back from the end), the resampling against exact
//! values, SI at its defining points, the permutation test's determinism, and `liftchain
//! cdtw` as a user runs it.

use super::liftchain;
use liftchain::similarity::{cdtw, permutation_test, resample, similarity};

/// The full matrix D(i, j) of the pinned recursion, cells outside the band infinite, and the
/// path traced back from (N − 1, N − 1) taking on ties the diagonal, then (i − 1, j), then
/// (i, j − 1).
fn brute_force(a: &[f64], b: &[f64], band: usize) -> (f64, usize) {
    let n = a.len();
    let mut d = vec![vec![f64::INFINITY; n]; n];
    for i in 0..n {
        for j in 0..n {
            if i.abs_diff(j) > band {
                continue;
            }
            let cost = (a[i] - b[j]).abs();
            let before = if i == 0 && j == 0 {
                0.0
            } else {
                let at = |i: Option<usize>, j: Option<usize>| match (i, j) {
                    (Some(i), Some(j)) => d[i][j],
                    _ => f64::INFINITY,
                };
                at(i.checked_sub(1), j.checked_sub(1))
                    .min(at(i.checked_sub(1), Some(j)))
                    .min(at(Some(i), j.checked_sub(1)))
            };
            d[i][j] = cost + before;
        }
    }
    let (mut i, mut j, mut cells) = (n - 1, n - 1, 1);
    while (i, j) != (0, 0) {
        let diag = if i > 0 && j > 0 {
            d[i - 1][j - 1]
        } else {
            f64::INFINITY
        };
        let up = if i > 0 { d[i - 1][j] } else { f64::INFINITY };
        let left = if j > 0 { d[i][j - 1] } else { f64::INFINITY };
        if diag <= up && diag <= left {
            (i, j) = (i - 1, j - 1);
        } else if up <= left {
            i -= 1;
        } else {
            j -= 1;
        }
        cells += 1;
    }
    (d[n - 1][n - 1], cells)
}

#[test]
fn cdtw_agrees_with_the_brute_force_programme() {
    let mut rng = fastrand::Rng::with_seed(11);
    for case in 0..300 {
        let n = 2 + rng.usize(0..40);
        // Some cases on a coarse grid of values, so that ties between paths happen.
        let value = |rng: &mut fastrand::Rng| {
            if case % 3 == 0 {
                rng.usize(0..4) as f64
            } else {
                rng.f64() * 2.0 - 0.5
            }
        };
        let a: Vec<f64> = (0..n).map(|_| value(&mut rng)).collect();
        let b: Vec<f64> = (0..n).map(|_| value(&mut rng)).collect();
        let band = rng.usize(0..n);
        let got = cdtw(&a, &b, band);
        let (distance, cells) = brute_force(&a, &b, band);
        assert!(
            (got.distance - distance).abs() <= 1e-12 * distance.max(1.0),
            "case {case}: {} vs {distance}",
            got.distance
        );
        assert_eq!(got.path_length, cells, "case {case}: n {n}, band {band}");
        // The distance is symmetric.
        assert!((cdtw(&b, &a, band).distance - distance).abs() <= 1e-12 * distance.max(1.0));
    }
}

#[test]
fn the_definitions_hold_at_their_defining_points() {
    let a: Vec<f64> = (0..101).map(|k| (k as f64 / 100.0 * 3.0).sin()).collect();
    let same = cdtw(&a, &a, 20);
    assert_eq!((same.distance, same.path_length), (0.0, 101));
    assert_eq!(similarity(same.distance, 101), 1.0);
    // A band of zero is the diagonal: the sum of the differences.
    let b: Vec<f64> = a.iter().map(|x| x + 0.1).collect();
    let diagonal = cdtw(&a, &b, 0);
    assert!((diagonal.distance - 10.1).abs() < 1e-9);
    assert_eq!(diagonal.path_length, 101);
    // Wider bands never cost more.
    assert!(cdtw(&a, &b, 20).distance <= diagonal.distance);
    assert!((similarity(101.0, 101) - 0.5).abs() < 1e-15);
}

#[test]
fn resampling_follows_a_linear_signal_exactly() {
    // Irregular samples of v = 3 − 2t: any point of the normalised grid is exact.
    let times = [0.2, 0.25, 0.7, 0.71, 1.4, 2.0];
    let series: Vec<(f64, f64)> = times.iter().map(|&t| (t, 3.0 - 2.0 * t)).collect();
    let r = resample(&series, 19);
    for (k, v) in r.iter().enumerate() {
        let t = 0.2 + 1.8 * k as f64 / 18.0;
        assert!((v - (3.0 - 2.0 * t)).abs() < 1e-12, "{k}: {v}");
    }
    assert_eq!((r[0], r[18]), (series[0].1, series[5].1));
}

#[test]
fn the_permutation_test_is_seeded_and_counts_shuffles_at_least_as_similar() {
    let a: Vec<f64> = (0..60).map(|k| (k as f64 / 10.0).sin()).collect();
    let near: Vec<f64> = a.iter().map(|x| x * 0.95 + 0.01).collect();
    let t1 = permutation_test(&a, &near, 12, 200, 5);
    assert_eq!(t1, permutation_test(&a, &near, 12, 200, 5));
    assert!(
        t1.p < 0.01,
        "a near copy is more similar than its shuffles: p {}",
        t1.p
    );
    assert_eq!(t1.p, t1.at_least as f64 / 200.0);
    // A constant series is its own shuffle: every shuffle is as similar (p = 1).
    let flat = vec![0.3; 60];
    assert_eq!(permutation_test(&a, &flat, 12, 50, 1).p, 1.0);
}

#[test]
fn the_command_prints_distance_path_and_si_and_names_mistakes() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let a = write(
        "a.csv",
        "t_s,v_mps\n0,0\n0.5,0.6\n1.0,0.2\n1.5,0.4\n2.0,0\n",
    );
    let b = write(
        "b.csv",
        "time, value\n0.0, 0.0\n0.3, 0.5\n1.0, 0.3\n2.0, 0.1\n",
    );
    let run = |extra: &[&str]| -> serde_json::Value {
        let mut args = vec!["cdtw", "--a", &a, "--b", &b];
        args.extend_from_slice(extra);
        let out = liftchain().args(&args).output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let v = run(&[]);
    let (d, k, si) = (
        v["distance"].as_f64().unwrap(),
        v["path_length"].as_u64().unwrap(),
        v["si"].as_f64().unwrap(),
    );
    assert!((si - 101.0 / (d + 101.0)).abs() < 1e-15);
    assert!((101..=201).contains(&k), "{k}");
    let v = run(&[
        "--points",
        "51",
        "--window",
        "0.1",
        "--shuffles",
        "100",
        "--seed",
        "9",
    ]);
    assert_eq!(v["shuffles"], 100);
    assert_eq!(v["seed"], 9);
    let p = v["p"].as_f64().unwrap();
    assert!((0.0..=1.0).contains(&p));
    let fails = |args: &[&str], needle: &str| {
        let out = liftchain().args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    };
    let back = write("back.csv", "t,v\n0,0\n1,1\n0.5,2\n");
    let text = write("text.csv", "t,v\n0,0\n1,fast\n");
    let three = write("three.csv", "t,v,w\n0,0,0\n1,1,1\n");
    let one = write("one.csv", "t,v\n0,0\n");
    fails(
        &["cdtw", "--a", &a, "--b", &back],
        "line 4: the time 0.5 does not follow 1: times must increase",
    );
    fails(
        &["cdtw", "--a", &a, "--b", &text],
        "line 3: the value `fast` is not a finite number",
    );
    fails(
        &["cdtw", "--a", &three, "--b", &b],
        "the header has 3 columns",
    );
    fails(
        &["cdtw", "--a", &one, "--b", &b],
        "1 rows: a series needs at least two",
    );
    fails(
        &["cdtw", "--a", "/no/such.csv", "--b", &b],
        "cannot read the series file /no/such.csv",
    );
    fails(
        &["cdtw", "--a", &a, "--b", &b, "--window", "-0.1"],
        "--window -0.1: the band's half-width",
    );
    fails(
        &["cdtw", "--a", &a, "--b", &b, "--points", "1"],
        "--points 1: resample to between 2 and",
    );
    fails(
        &["cdtw", "--a", &a, "--b", &b, "--window", "nan"],
        "--window must be a finite number",
    );
}
