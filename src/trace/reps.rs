//! A trace's repetitions and each one's concentric phase: reps from a rep column, or split
//! where the bar rests; the concentric phase, the upward stretch around the rep's fastest
//! upward velocity, from the zero crossing before it to the one after.

use serde::Serialize;

/// When the bar rests between reps: slower than `speed_mps` for at least `duration_s`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Rest {
    pub speed_mps: f64,
    pub duration_s: f64,
}

/// The default rest: under 2 cm/s for half a second.
pub const REST: Rest = Rest {
    speed_mps: 0.02,
    duration_s: 0.5,
};

/// The index ranges of the moving stretches between rests of (t, v) samples.
pub fn split_at_rests(samples: &[(f64, f64)], rest: Rest) -> Vec<std::ops::Range<usize>> {
    let mut reps = Vec::new();
    let mut still_from: Option<usize> = None;
    let mut start: Option<usize> = None;
    for (i, &(t, v)) in samples.iter().enumerate() {
        if v.abs() < rest.speed_mps {
            let from = *still_from.get_or_insert(i);
            if let Some(s) = start {
                if t - samples[from].0 >= rest.duration_s {
                    reps.push(s..from + 1);
                    start = None;
                }
            }
        } else {
            still_from = None;
            start.get_or_insert(i.saturating_sub(1));
        }
    }
    if let Some(s) = start {
        reps.push(s..samples.len());
    }
    reps
}

/// The concentric phase of one rep's (t, v) samples: from the upward zero crossing before the
/// fastest upward sample to the downward one after it (each interpolated linearly; the rep's
/// ends where the velocity does not cross), as samples with the crossings added. `None`
/// where the bar never moves up.
pub fn concentric(samples: &[(f64, f64)]) -> Option<Vec<(f64, f64)>> {
    let (peak, _) = samples
        .iter()
        .enumerate()
        .filter(|(_, s)| s.1 > 0.0)
        .max_by(|a, b| a.1.1.total_cmp(&b.1.1))?;
    let mut lo = peak;
    while lo > 0 && samples[lo - 1].1 > 0.0 {
        lo -= 1;
    }
    let mut hi = peak;
    while hi + 1 < samples.len() && samples[hi + 1].1 > 0.0 {
        hi += 1;
    }
    let crossing = |a: (f64, f64), b: (f64, f64)| {
        let f = a.1 / (a.1 - b.1);
        (a.0 + f * (b.0 - a.0), 0.0)
    };
    let mut out = Vec::with_capacity(hi - lo + 3);
    if lo > 0 {
        out.push(crossing(samples[lo - 1], samples[lo]));
    }
    out.extend_from_slice(&samples[lo..=hi]);
    if hi + 1 < samples.len() {
        out.push(crossing(samples[hi], samples[hi + 1]));
    }
    // A crossing that coincides with a sample is not a new time.
    out.dedup_by(|b, a| b.0 <= a.0);
    (out.len() >= 2).then_some(out)
}
