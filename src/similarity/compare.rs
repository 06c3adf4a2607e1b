//! A model's bar-velocity curve beside a measured one, the article's way: each cut at its
//! own landmarks into the pre-sticking, sticking and post-sticking regions, each region
//! resampled and scored by cDTW, SI and the permutation test, and the whole lift too.

use serde::Serialize;

use super::{Permutation, cdtw, permutation_test, resample, similarity};
use crate::numeric::linear::interpolate;
use crate::trace::{Landmarks, landmarks};

/// The comparison's settings: the band as a fraction of `points`, the resampled length, and
/// the permutation test's shuffles and seed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Settings {
    pub window: f64,
    pub points: usize,
    pub shuffles: usize,
    pub seed: u64,
}

impl Settings {
    /// The band's half-width in samples, ⌊window · points⌋.
    pub fn band(&self) -> usize {
        (self.window * self.points as f64).floor() as usize
    }
}

/// One region's score, or why it has none.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Score {
    pub region: &'static str,
    pub distance: Option<f64>,
    pub path_length: Option<usize>,
    pub si: Option<f64>,
    pub permutation: Option<Permutation>,
    pub note: Option<String>,
}

/// The comparison: both curves' landmarks, the three regions' scores and the whole lift's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    pub settings: Settings,
    pub model: Landmarks,
    pub measured: Landmarks,
    pub regions: Vec<Score>,
    pub overall: Score,
}

/// The samples of `curve` between the times `a` and `b`, its values at `a` and `b`
/// interpolated in.
fn cut(curve: &[(f64, f64)], a: f64, b: f64) -> Vec<(f64, f64)> {
    let at = |t: f64| (t, interpolate(curve, t));
    let mut out = vec![at(a)];
    out.extend(curve.iter().copied().filter(|s| s.0 > a && s.0 < b));
    out.push(at(b));
    out
}

/// The article's similarity of two (t, v) series as `region`: both resampled to the
/// settings' points over normalised time, cDTW in the band, SI, and the permutation test
/// where the settings ask for shuffles.
pub fn score(region: &'static str, a: &[(f64, f64)], b: &[(f64, f64)], s: &Settings) -> Score {
    let (ra, rb) = (resample(a, s.points), resample(b, s.points));
    let band = s.band();
    let al = cdtw(&ra, &rb, band);
    Score {
        region,
        distance: Some(al.distance),
        path_length: Some(al.path_length),
        si: Some(similarity(al.distance, s.points)),
        permutation: (s.shuffles > 0).then(|| permutation_test(&ra, &rb, band, s.shuffles, s.seed)),
        note: None,
    }
}

/// The regions' names, in order.
pub const REGIONS: [&str; 3] = ["pre-sticking", "sticking", "post-sticking"];

/// Compares the model's (t, v) curve, with its landmarks (a simulated lift's located events,
/// exact where a noisy curve's are found by prominence), with the measured one, whose
/// landmarks are found by prominence (`trace::landmarks`); each curve from its own start.
pub fn compare(
    model: &[(f64, f64)],
    lm: Landmarks,
    measured: &[(f64, f64)],
    s: &Settings,
) -> Comparison {
    let lx = landmarks(measured);
    let regions = match (lm.sticking_min, lx.sticking_min) {
        (Some(mm), Some(xm)) => {
            let bounds = |l: &Landmarks, min: f64| {
                [
                    (l.start.t_s, l.first_peak.t_s),
                    (l.first_peak.t_s, min),
                    (min, l.end.t_s),
                ]
            };
            bounds(&lm, mm.t_s)
                .iter()
                .zip(bounds(&lx, xm.t_s))
                .zip(REGIONS)
                .map(|((&(a0, a1), (b0, b1)), name)| {
                    if a1 > a0 && b1 > b0 {
                        score(name, &cut(model, a0, a1), &cut(measured, b0, b1), s)
                    } else {
                        not_applicable(name, "the region has no length on one of the curves")
                    }
                })
                .collect()
        }
        (m, x) => {
            let which = match (m, x) {
                (None, None) => "neither curve has a",
                (None, _) => "the model's curve has no",
                _ => "the measured curve has no",
            };
            let why = format!("{which} sticking region");
            REGIONS.iter().map(|r| not_applicable(r, &why)).collect()
        }
    };
    Comparison {
        settings: *s,
        model: lm,
        measured: lx,
        regions,
        overall: score("whole lift", model, measured, s),
    }
}

fn not_applicable(region: &'static str, why: &str) -> Score {
    Score {
        region,
        distance: None,
        path_length: None,
        si: None,
        permutation: None,
        note: Some(format!("not applicable: {why}")),
    }
}
