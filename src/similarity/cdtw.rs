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
/// pins the recursion and the tie rule). Keeps two rows: O(N · band) time, O(N) memory.
pub fn cdtw(a: &[f64], b: &[f64], band: usize) -> Alignment {
    let n = a.len();
    assert_eq!(n, b.len(), "cdtw takes two series of one length");
    // Row i holds D and the path length for j in the band; the cells just outside the band
    // are infinite, so that a neighbour outside it is never taken.
    let mut prev_d = vec![f64::INFINITY; n];
    let mut prev_k = vec![0u32; n];
    let mut row_d = vec![f64::INFINITY; n];
    let mut row_k = vec![0u32; n];
    for (i, ai) in a.iter().enumerate() {
        let (lo, hi) = (i.saturating_sub(band), (i + band).min(n - 1));
        row_d[lo.saturating_sub(1)..=(hi + 1).min(n - 1)].fill(f64::INFINITY);
        for j in lo..=hi {
            let cost = (ai - b[j]).abs();
            if i == 0 && j == 0 {
                row_d[0] = cost;
                row_k[0] = 1;
                continue;
            }
            // On ties: the diagonal, then (i − 1, j), then (i, j − 1).
            let (mut best, mut k) = (f64::INFINITY, 0);
            if i > 0 && j > 0 {
                (best, k) = (prev_d[j - 1], prev_k[j - 1]);
            }
            if i > 0 && prev_d[j] < best {
                (best, k) = (prev_d[j], prev_k[j]);
            }
            if j > 0 && row_d[j - 1] < best {
                (best, k) = (row_d[j - 1], row_k[j - 1]);
            }
            row_d[j] = cost + best;
            row_k[j] = k + 1;
        }
        std::mem::swap(&mut prev_d, &mut row_d);
        std::mem::swap(&mut prev_k, &mut row_k);
    }
    Alignment {
        distance: prev_d[n - 1],
        path_length: prev_k[n - 1] as usize,
    }
}

/// SI = N/(D + N).
pub fn similarity(distance: f64, points: usize) -> f64 {
    points as f64 / (distance + points as f64)
}
