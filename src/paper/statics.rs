//! Figures 3 and 4 and their rows: the statics along the lift, and the critical grip against
//! the elbow's share of the torque.

use indicatif::ProgressBar;

use super::PaperError;
use super::press::Press;
use super::rows::{GRIP_CM, Row, Tolerance, claim, compare};
use crate::analysis::statics;
use crate::article;
use crate::models::two_link_press::{self as press, Model};
use crate::plot::{Chart, Corner, Series};

/// The grips of the statics figures (m), up to where the start θ1(0) = −45° puts the bar
/// near the shoulder line and the statics become singular (d ≈ 45 cm).
pub(super) const GRIPS: [f64; 6] = [0.15, 0.20, 0.25, 0.30, 0.35, 0.40];

/// τ1,eq/Mg against y_P for each grip (τ2 = kτ1), in cm.
fn static_series(
    press: &Press,
    k: f64,
    pick: impl Fn(&statics::StaticPoint) -> f64,
) -> Result<Vec<Series>, PaperError> {
    GRIPS
        .iter()
        .map(|&d| {
            let p = press.at_d(d)?;
            let c = statics::curve::<Model>(&p, press.theta0(), k, 400)
                .map_err(PaperError::at(format!("statics at d = {d} m")))?;
            Ok(Series::line(
                format!("d = {:.0} cm", 100.0 * d),
                c.iter()
                    .map(|s| (100.0 * s.y, pick(s) / press.mg))
                    .collect(),
            ))
        })
        .collect()
}

/// The interior local maxima of τ1,eq/Mg on a fine curve, as (y cm, value).
fn local_maxima(press: &Press, p: &press::Params, k: f64) -> Result<Vec<(f64, f64)>, PaperError> {
    let c = statics::curve::<Model>(p, press.theta0(), k, 4001)
        .map_err(PaperError::at(format!("statics at d = {} m, k = {k}", p.d)))?;
    Ok(statics::interior_maxima(&c)
        .map(|pt| (100.0 * pt.y, pt.tau1 / press.mg))
        .collect())
}

/// Figure 3 and its rows: τ1,eq and τ2,eq along the lift for each grip and ratio.
pub(super) fn figures(press: &Press) -> Result<(Vec<Chart>, Vec<Row>), PaperError> {
    let y = "y_P (cm), bar height above the shoulder";
    let a = Chart::fit(
        "Fig. 3a — bench press statics, τ2 = 0",
        y,
        "τ1,eq / Mg",
        static_series(press, 0.0, |s| s.tau1)?,
    )?
    .with_legend(Corner::LowerLeft);
    let b = Chart::fit(
        "Fig. 3b — bench press statics, τ2 = −τ1/2",
        y,
        "τ1,eq / Mg",
        static_series(press, press.k, |s| s.tau1)?,
    )?
    .with_legend(Corner::LowerLeft);
    let c = Chart::fit(
        "Fig. 3c — bench press statics, τ1 = 0",
        y,
        "τ2,eq / Mg (negative: elbow extensor)",
        static_series(press, 0.0, |s| s.tau2_alone)?,
    )?
    .with_legend(Corner::LowerRight);
    // 3d: both ratios at the scenario's grip, with their local maxima.
    let p = &press.p;
    let mut series = Vec::new();
    let mut maxima = Vec::new();
    for (k, label) in [(0.0, "τ2 = 0"), (press.k, "τ2 = −τ1/2")] {
        let curve = statics::curve::<Model>(p, press.theta0(), k, 400)
            .map_err(PaperError::at(format!("statics at d = {} m, k = {k}", p.d)))?;
        series.push(Series::line(
            label,
            curve
                .iter()
                .map(|s| (100.0 * s.y, s.tau1 / press.mg))
                .collect(),
        ));
        maxima.push(local_maxima(press, p, k)?);
    }
    series.push(Series::markers(
        "local maxima",
        maxima.iter().flatten().copied().collect(),
    ));
    let d = Chart::fit(
        "Fig. 3d — bench press statics at d = 25 cm: both torque ratios",
        y,
        "τ1,eq / Mg",
        series,
    )?
    .with_legend(Corner::LowerLeft);

    let mut rows = Vec::new();
    let section = "statics (Figs. 3, 4)";
    match (maxima[0].first(), maxima[1].first()) {
        (Some(m0), Some(m5)) => rows.push(compare(
            section,
            "local maximum of τ1,eq with τ2 = −τ1/2, lower than with τ2 = 0 by (d = 25 cm)",
            "%",
            article::MAXIMUM_DROP_PERCENT,
            100.0 * (1.0 - m5.1 / m0.1),
            Tolerance::None,
            "the article says \"about 40 %\" without a tolerance; not judged",
        )),
        _ => rows.push(claim(
            section,
            "τ1,eq has a local maximum at d = 25 cm for both ratios",
            false,
            "one of the two curves has no local maximum",
        )),
    }
    // |τ2,eq| with τ1 = 0 (an extensor torque, negative) falls with y_P at every grip.
    let falls = GRIPS.iter().all(|&d| {
        press.at_d(d).is_ok_and(|p| {
            statics::curve::<Model>(&p, press.theta0(), 0.0, 2001).is_ok_and(|c| {
                c.windows(2)
                    .all(|w| w[1].tau2_alone.abs() < w[0].tau2_alone.abs())
            })
        })
    });
    rows.push(claim(
        section,
        "τ2,eq (τ1 = 0) falls monotonically with y_P for every d",
        falls,
        "its magnitude: τ2,eq is an extensor torque (negative) that shrinks towards lockout; checked at 2001 heights for d = 15–40 cm",
    ));
    Ok((vec![a, b, c, d], rows))
}

/// Figure 4 and the d* rows: d* against the elbow's share of the static torque.
pub(super) fn critical_grips(
    press: &Press,
    bar: &ProgressBar,
) -> Result<(Chart, Vec<Row>), PaperError> {
    let grip = |k: f64| {
        statics::critical_grip::<Model, _>(|d| press.at_d(d), press.theta0(), k, statics::GRIPS)
    };
    let section = "statics (Figs. 3, 4)";
    let d0 = grip(0.0)?;
    let d5 = grip(press.k)?;
    let mut rows = vec![
        compare(
            section,
            "critical grip d*, τ2 = 0",
            "cm",
            article::CRITICAL_GRIP_CM,
            100.0 * d0,
            GRIP_CM,
            "below d*, τ1,eq has a local maximum on the way up",
        ),
        compare(
            section,
            "critical grip d*, τ2 = −τ1/2",
            "cm",
            article::CRITICAL_GRIP_ASSISTED_CM,
            100.0 * d5,
            GRIP_CM,
            "",
        ),
    ];
    // Above d* τ1,eq falls all the way up; below it rises to a local maximum first.
    let sides = (15..=45)
        .map(|cm| 0.01 * cm as f64)
        .filter(|d| (d - d0).abs() > 0.005)
        .filter_map(|d| press.at_d(d).ok().map(|p| (d, p)))
        .map(|(d, p)| {
            let at = || PaperError::at(format!("statics at d = {d} m"));
            let c = statics::curve::<Model>(&p, press.theta0(), 0.0, 2001).map_err(at())?;
            let falls = c.windows(2).all(|w| w[1].tau1 < w[0].tau1);
            let peaks =
                statics::has_local_maximum::<Model>(&p, press.theta0(), 0.0).map_err(at())?;
            Ok(if d > d0 { falls } else { peaks && !falls })
        })
        .collect::<Result<Vec<bool>, PaperError>>()?;
    rows.push(claim(
        section,
        "τ2 = 0: above d*, τ1,eq falls monotonically with y_P; below d*, it has a local maximum",
        sides.len() > 10 && sides.iter().all(|ok| *ok),
        &format!(
            "checked at {} grips from 15 to 45 cm, each side of our d*",
            sides.len()
        ),
    ));
    let mut points = Vec::new();
    let shares: Vec<f64> = (0..=12).map(|i| 5.0 * i as f64).collect();
    bar.inc_length(shares.len() as u64);
    for &share in &shares {
        // %τ2 = 100 |τ2| / (|τ1| + |τ2|) with τ2 = kτ1, k ≤ 0.
        let k = -share / (100.0 - share);
        if let Ok(d) = grip(k) {
            points.push((share, 100.0 * d));
        }
        bar.inc(1);
    }
    let falls = points.windows(2).all(|w| w[1].1 < w[0].1);
    rows.push(claim(
        section,
        "d* decreases as the elbow's share %τ2 grows",
        falls && points.len() > 2,
        &format!(
            "{} shares of 0–60 % with a critical grip between 5 and 50 cm",
            points.len()
        ),
    ));
    let chart = Chart::fit(
        "Fig. 4 — bench press: critical grip against the elbow's share",
        "%τ2 = 100 |τ2| / (|τ1| + |τ2|)",
        "d* (cm)",
        vec![
            Series::line("d*", points.clone()),
            Series::markers("computed", points),
        ],
    )?
    .with_legend(Corner::UpperRight);
    Ok((chart, rows))
}
