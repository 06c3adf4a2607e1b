//! The landmarks of a bar-velocity curve and its three regions, found by prominence so that
//! noise does not make a sticking region: the sticking minimum is the interior minimum with
//! the deepest dip below the lower of the two highest velocities on either side of it, if
//! that dip is at least `DIP` of the curve's peak; the first peak is the highest velocity
//! before it.

use serde::Serialize;

/// The least dip of a sticking minimum, as a fraction of the curve's peak velocity: 5 %,
/// deeper than the noise of a bar-velocity device (about 1–2 % of a 1RM lift's peak) and
/// shallower than the dips the article reports (a third of the peak or more).
pub const DIP: f64 = 0.05;

/// One instant of the curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Point {
    pub t_s: f64,
    pub v_mps: f64,
}

/// A curve's landmarks; without a sticking region the minimum is `None` and the first peak
/// is the curve's highest velocity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Landmarks {
    pub start: Point,
    pub first_peak: Point,
    pub sticking_min: Option<Point>,
    pub end: Point,
    /// The sticking minimum's dip below the first peak, over the first peak's velocity
    /// for a simulated lift's events, over the curve's peak for one found by prominence (0
    /// without one).
    pub dip: f64,
}

/// The landmarks of (t, v) samples (at least two).
pub fn landmarks(curve: &[(f64, f64)]) -> Landmarks {
    let point = |i: usize| Point {
        t_s: curve[i].0,
        v_mps: curve[i].1,
    };
    let n = curve.len();
    let peak = curve.iter().map(|s| s.1).fold(f64::NEG_INFINITY, f64::max);
    // The highest velocity up to each sample, and from each sample on.
    let mut before = vec![f64::NEG_INFINITY; n];
    let mut after = vec![f64::NEG_INFINITY; n];
    for i in 0..n {
        before[i] = curve[i].1.max(if i > 0 {
            before[i - 1]
        } else {
            f64::NEG_INFINITY
        });
    }
    for i in (0..n).rev() {
        after[i] = curve[i].1.max(if i + 1 < n {
            after[i + 1]
        } else {
            f64::NEG_INFINITY
        });
    }
    let deepest = (1..n.saturating_sub(1))
        .map(|i| (i, before[i - 1].min(after[i + 1]) - curve[i].1))
        .max_by(|a, b| a.1.total_cmp(&b.1));
    let argmax = |range: std::ops::Range<usize>| {
        range
            .max_by(|&a, &b| curve[a].1.total_cmp(&curve[b].1))
            .unwrap_or(0)
    };
    match deepest {
        Some((m, dip)) if peak > 0.0 && dip >= DIP * peak => Landmarks {
            start: point(0),
            first_peak: point(argmax(0..m)),
            sticking_min: Some(point(m)),
            end: point(n - 1),
            dip: dip / peak,
        },
        _ => Landmarks {
            start: point(0),
            first_peak: point(argmax(0..n)),
            sticking_min: None,
            end: point(n - 1),
            dip: 0.0,
        },
    }
}
