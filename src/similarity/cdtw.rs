//! Resampling to normalised time, and constrained dynamic time warping in a band.

/// `points` values of the series (t, v) at normalised times k/(points − 1) of its span, by
/// linear interpolation; the times must increase strictly (the reader checks).
pub fn resample(series: &[(f64, f64)], points: usize) -> Vec<f64> {
    let (t0, t1) = (series[0].0, series[series.len() - 1].0);
    let mut out = Vec::with_capacity(points);
    let mut k = 0;
    for n in 0..points {
        let t = if n + 1 == points {
            t1
        } else {
            t0 + (t1 - t0) * n as f64 / (points - 1) as f64
        };
        while k + 2 < series.len() && series[k + 1].0 <= t {
            k += 1;
        }
        let ((ta, va), (tb, vb)) = (series[k], series[k + 1]);
        let f = ((t - ta) / (tb - ta)).clamp(0.0, 1.0);
        out.push(va + f * (vb - va));
    }
    out
}

/// The cDTW distance and the length of its path (cells).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Alignment {
    pub distance: f64,
    pub path_length: usize,
}

/// cDTW of two series of equal length N in the band |i − j| ≤ `band` (`similarity`'s module
/// pins the recursion and the tie rule). Keeps two rows of the band: O(N · band) time,
/// O(N) memory.
pub fn cdtw(a: &[f64], b: &[f64], band: usize) -> Alignment {
    let n = a.len();
    assert_eq!(n, b.len(), "cdtw takes two series of one length");
    // Row i holds (D, path length) for j in [0, n); cells outside the band are infinite.
    let far = (f64::INFINITY, 0usize);
    let mut prev = vec![far; n];
    let mut row = vec![far; n];
    for (i, ai) in a.iter().enumerate() {
        row.fill(far);
        let (lo, hi) = (i.saturating_sub(band), (i + band).min(n - 1));
        for j in lo..=hi {
            let cost = (ai - b[j]).abs();
            if i == 0 && j == 0 {
                row[j] = (cost, 1);
                continue;
            }
            // On ties: the diagonal, then (i − 1, j), then (i, j − 1).
            let mut best = far;
            for cand in [
                (i > 0 && j > 0).then(|| prev[j - 1]),
                (i > 0).then(|| prev[j]),
                (j > 0).then(|| row[j - 1]),
            ]
            .into_iter()
            .flatten()
            {
                if cand.0 < best.0 {
                    best = cand;
                }
            }
            row[j] = (cost + best.0, best.1 + 1);
        }
        std::mem::swap(&mut prev, &mut row);
    }
    let (distance, path_length) = prev[n - 1];
    Alignment {
        distance,
        path_length,
    }
}

/// SI = N/(D + N).
pub fn similarity(distance: f64, points: usize) -> f64 {
    points as f64 / (distance + points as f64)
}
