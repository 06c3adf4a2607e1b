//! A trace's concentric phases: the upward runs of its velocity, found on a moving average so
//! that one noisy sample at or below zero neither ends a phase nor starts one: each run where
//! the average exceeds an onset speed, out to where it falls to an edge speed on either side
//! (runs closer than the average's width merged); those that raise the bar by less than a
//! minimal rise (a twitch at rest) are not reps.

use serde::Serialize;

/// The (height, velocity) of (t, v) samples, the height integrated by trapezoids from `y0`.
pub fn heights(curve: &[(f64, f64)], y0: f64) -> Vec<(f64, f64)> {
    let mut y = y0;
    let mut out = Vec::with_capacity(curve.len());
    out.extend(curve.first().map(|s| (y0, s.1)));
    for w in curve.windows(2) {
        y += 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0);
        out.push((y, w[1].1));
    }
    out
}

/// How far (t, v) samples raise the bar (m): their velocity integrated by trapezoids.
pub fn rise(curve: &[(f64, f64)]) -> f64 {
    heights(curve, 0.0).last().map_or(0.0, |h| h.0)
}

/// The averaged speed above which the bar is moving up: a phase is the stretch around such a
/// run out to where the average falls to `EDGE_MPS` (±1 cm/s of noise averages to ±0.3 cm/s
/// over five samples).
pub const ONSET_MPS: f64 = 0.02;

/// The averaged speed at a phase's ends: a quarter of the onset, twice the averaged noise of
/// ±1 cm/s, so that noise at rest does not carry the ends into it, and a few milliseconds
/// from where the bar starts or stops at the accelerations of a press.
pub const EDGE_MPS: f64 = 0.005;

/// How phases are found: the moving average's width (s) and the least rise of a rep (m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Phases {
    pub smooth_s: f64,
    pub min_rise_m: f64,
}

/// The defaults: a 50 ms average (five samples at 100 Hz: a one-sample dip to zero at the
/// sticking point is a fifth of it) and a 5 cm rise (a bench press rises 30–60 cm).
pub const PHASES: Phases = Phases {
    smooth_s: 0.05,
    min_rise_m: 0.05,
};

/// The concentric phases of (t, v) samples, in order: each the raw samples strictly inside
/// an averaged run above the onset, between where the average crosses the edge speed
/// (interpolated, with the velocity 0 there), where it rises by at least `min_rise_m`.
pub fn concentric_phases(samples: &[(f64, f64)], p: Phases) -> Vec<Vec<(f64, f64)>> {
    let n = samples.len();
    if n < 2 {
        return Vec::new();
    }
    let dt = (samples[n - 1].0 - samples[0].0) / (n - 1) as f64;
    let half = ((p.smooth_s / dt / 2.0).round() as usize).min(n / 2);
    let smooth: Vec<f64> = (0..n)
        .map(|i| {
            let (a, b) = (i.saturating_sub(half), (i + half).min(n - 1));
            samples[a..=b].iter().map(|s| s.1).sum::<f64>() / (b - a + 1) as f64
        })
        .collect();
    let crossing = |i: usize| {
        // Between samples i and i + 1, where the average crosses the edge speed.
        let f = (smooth[i] - EDGE_MPS) / (smooth[i] - smooth[i + 1]);
        samples[i].0 + f.clamp(0.0, 1.0) * (samples[i + 1].0 - samples[i].0)
    };
    // Runs where the average exceeds the onset speed, each widened to the average's zero
    // crossings around it, and merged where the gap between them is shorter than the average.
    let mut runs: Vec<(usize, usize)> = Vec::new();
    let mut i = 0;
    while i < n {
        if smooth[i] <= ONSET_MPS {
            i += 1;
            continue;
        }
        let (mut a, mut b) = (i, i);
        while b + 1 < n && smooth[b + 1] > ONSET_MPS {
            b += 1;
        }
        while a > 0 && smooth[a - 1] > EDGE_MPS {
            a -= 1;
        }
        while b + 1 < n && smooth[b + 1] > EDGE_MPS {
            b += 1;
        }
        match runs.last_mut() {
            Some(last) if a <= last.1 + 2 * half + 1 => last.1 = last.1.max(b),
            _ => runs.push((a, b)),
        }
        i = i.max(b + 1);
    }
    let mut phases = Vec::new();
    for (start, end) in runs {
        let t0 = if start > 0 {
            crossing(start - 1)
        } else {
            samples[0].0
        };
        let t1 = if end + 1 < n {
            crossing(end)
        } else {
            samples[n - 1].0
        };
        let mut phase = vec![(t0, 0.0)];
        phase.extend(
            samples[start..=end]
                .iter()
                .copied()
                .filter(|s| s.0 > t0 && s.0 < t1),
        );
        phase.push((t1, 0.0));
        if phase.len() >= 3 && rise(&phase) >= p.min_rise_m {
            phases.push(phase);
        }
    }
    phases
}
