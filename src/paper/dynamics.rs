//! Figures 5 and 6 and their rows: the bar velocity of lifts around the thresholds against
//! height and time, the thresholds and extrema beside the article's, and the validation rows
//! of Fig. 7.

use super::PaperError;
use super::press::{Lifts, Press, Thresholds};
use super::rows::{HEIGHT_CM, Row, THRESHOLD, Tolerance, VELOCITY, claim, compare, ours_only};
use crate::analysis::thresholds::simulated_failure_threshold;
use crate::article;
use crate::models::two_link_press::Model;
use crate::plot::{Chart, Corner, Series};
use crate::simulate::{Lift, Options, Sample};

/// The two charts of one press and ratio, titled with their file names (`fig5a`, …).
pub(super) fn figures(
    press: &Press,
    label: &str,
    lifts: &Lifts,
    names: &[&str],
) -> Result<[Chart; 2], PaperError> {
    let mut by_height = Vec::new();
    let mut by_time = Vec::new();
    let mut events_h = Vec::new();
    let mut events_t = Vec::new();
    for (tau, what, lift) in &lifts.all {
        let name = format!("τ1 = {tau:.4} Mg ({what})");
        by_height.push(Series::line(
            &name,
            lift.samples
                .iter()
                .map(|s| (100.0 * s.y_m, s.v_mps))
                .collect(),
        ));
        by_time.push(Series::line(
            &name,
            lift.samples.iter().map(|s| (s.t_s, s.v_mps)).collect(),
        ));
        for e in [lift.first_peak(), lift.sticking_min()]
            .into_iter()
            .flatten()
        {
            events_h.push((100.0 * e.y_m, e.v_mps));
            events_t.push((e.t_s, e.v_mps));
        }
    }
    by_height.push(Series::markers("first peak, sticking minimum", events_h));
    by_time.push(Series::markers("first peak, sticking minimum", events_t));
    let id = |i: usize| names[i].trim_start_matches("fig");
    Ok([
        Chart::fit(
            &format!(
                "Fig. {} — {}, {label}: bar velocity against height",
                id(0),
                press.name
            ),
            "y_P (cm), bar height above the shoulder",
            "bar velocity (m/s)",
            by_height,
        )?,
        Chart::fit(
            &format!(
                "Fig. {} — {}, {label}: bar velocity against time",
                id(1),
                press.name
            ),
            "t (s)",
            "bar velocity (m/s)",
            by_time,
        )?
        .with_legend(Corner::UpperRight),
    ])
}

/// The bench press's rows for one ratio: its thresholds and the near-failure lift's extrema
/// against the article's.
pub(super) fn bench_rows(
    press: &Press,
    k: f64,
    t: &Thresholds,
    lifts: &Lifts,
) -> Result<Vec<Row>, PaperError> {
    let section = "dynamics, bench press (Fig. 5)";
    let lift = lifts.near_failure();
    let (peak, min) = (lift.first_peak(), lift.sticking_min());
    let mut rows = Vec::new();
    let just_above = "the lift at 1.001 × our failure threshold, events located by the simulator";
    if k == 0.0 {
        rows.push(compare(
            section,
            "τ2 = 0: sticking threshold τ1* (monotonic velocity above)",
            "Mg",
            article::STICKING_THRESHOLD_MG,
            t.sticking,
            THRESHOLD,
            "velocity rising to its last peak (it falls to zero at lockout); see docs/reproduction.md",
        ));
        rows.push(compare(
            section,
            "τ2 = 0: failure threshold",
            "Mg",
            article::FAILURE_THRESHOLD_MG,
            t.failure,
            THRESHOLD,
            "exact work–energy route",
        ));
        let sim = simulated_failure_threshold::<Model>(
            &press.p,
            press.theta0(),
            0.0,
            &Options::default(),
            1e-8,
        )
        .map_err(|source| PaperError::SimulatedThreshold {
            press: press.name,
            source,
        })?;
        rows.push(compare(
            section,
            "τ2 = 0: failure threshold, simulated",
            "Mg",
            article::FAILURE_THRESHOLD_MG,
            sim / press.mg,
            THRESHOLD,
            "bisection on the simulated outcome; agrees with the exact route",
        ));
        rows.extend(extremum_rows(
            section,
            "τ2 = 0",
            peak,
            min,
            &article::EXTREMA,
            just_above,
        ));
    } else {
        // The article's maximal load completes in its model, so its failure threshold is at
        // most that; its "transition" lies above, where the
        // dip disappears. The other reading (transition = failure) is shown, not judged.
        rows.push(compare(
            section,
            "τ2 = −τ1/2: maximal load, read as the failure threshold",
            "Mg",
            article::MAXIMAL_LOAD_ASSISTED_MG,
            t.failure,
            THRESHOLD,
            "exact work–energy route; the article's validation lift, which completes there",
        ));
        rows.push(compare(
            section,
            "τ2 = −τ1/2: transition, read as the sticking threshold τ1*",
            "Mg",
            article::TRANSITION_ASSISTED_MG,
            t.sticking,
            THRESHOLD,
            &format!(
                "above it the velocity rises to its last peak; over the failure threshold: article {:.3}, ours {:.3}",
                article::TRANSITION_ASSISTED_MG / article::MAXIMAL_LOAD_ASSISTED_MG,
                t.sticking / t.failure
            ),
        ));
        rows.push(compare(
            section,
            "τ2 = −τ1/2: transition, read as the failure threshold",
            "Mg",
            article::TRANSITION_ASSISTED_MG,
            t.failure,
            Tolerance::None,
            &format!(
                "the other reading; not judged, as it would make the article's own maximal load {} fail",
                article::MAXIMAL_LOAD_ASSISTED_MG
            ),
        ));
        rows.extend(extremum_rows(
            section,
            "τ2 = −τ1/2",
            peak,
            min,
            &article::EXTREMA_ASSISTED,
            just_above,
        ));
    }
    Ok(rows)
}

/// The rows for the first peak (velocity and height) and the sticking minimum (height),
/// against the article's.
fn extremum_rows(
    section: &'static str,
    label: &str,
    peak: Option<Sample>,
    min: Option<Sample>,
    target: &article::Extrema,
    note: &str,
) -> Vec<Row> {
    let mut rows = Vec::new();
    match peak {
        Some(pk) => {
            rows.push(compare(
                section,
                &format!("{label}: first velocity peak, velocity"),
                "m/s",
                target.peak_mps,
                pk.v_mps,
                VELOCITY,
                note,
            ));
            rows.push(compare(
                section,
                &format!("{label}: first velocity peak, height"),
                "cm",
                target.peak_cm,
                100.0 * pk.y_m,
                HEIGHT_CM,
                note,
            ));
        }
        None => rows.push(claim(
            section,
            &format!("{label}: a first velocity peak"),
            false,
            "the lift has none",
        )),
    }
    match min {
        Some(m) => rows.push(compare(
            section,
            &format!("{label}: sticking minimum, height"),
            "cm",
            target.minimum_cm,
            100.0 * m.y_m,
            HEIGHT_CM,
            note,
        )),
        None => rows.push(claim(
            section,
            &format!("{label}: a sticking minimum"),
            false,
            "the lift has none",
        )),
    }
    rows
}

/// The overhead press's rows: ours alone, as the article prints no numbers for it.
pub(super) fn overhead_rows(k: f64, label: &str, t: &Thresholds, lifts: &Lifts) -> Vec<Row> {
    let section = "dynamics, overhead press (Fig. 6; the article prints no numbers)";
    let lift = lifts.near_failure();
    let mut rows = vec![
        ours_only(
            section,
            &format!("{label}: failure threshold"),
            "Mg",
            t.failure,
            "",
        ),
        ours_only(
            section,
            &format!("{label}: sticking threshold τ1*"),
            "Mg",
            t.sticking,
            "",
        ),
    ];
    let describe = |s: Option<Sample>| {
        s.map_or("none".to_string(), |s| {
            format!(
                "{:.3} m/s at {:.1} cm, t = {:.3} s",
                s.v_mps,
                100.0 * s.y_m,
                s.t_s
            )
        })
    };
    rows.push(ours_only(
        section,
        &format!("{label}: extrema at 1.001 × the failure threshold (k = {k:.3})"),
        "",
        f64::NAN,
        &format!(
            "first peak {}; sticking minimum {}",
            describe(lift.first_peak()),
            describe(lift.sticking_min())
        ),
    ));
    rows
}

/// The article's validation load, and the claim about the elbow's effect on the sticking
/// region, from the bench press's near-threshold lifts `a` (τ2 = 0) and `b` (its second
/// ratio, whose thresholds are `t5`).
pub(super) fn validation_rows(
    press: &Press,
    a: &Lift,
    t5: &Thresholds,
    b: &Lift,
) -> Result<Vec<Row>, PaperError> {
    let mut rows = Vec::new();
    let section = "dynamics, bench press (Fig. 5)";
    if let (Some(pa), Some(ma), Some(pb), Some(mb)) = (
        a.first_peak(),
        a.sticking_min(),
        b.first_peak(),
        b.sticking_min(),
    ) {
        let earlier = pb.y_m < pa.y_m && mb.y_m < ma.y_m;
        let shallower = (pb.v_mps - mb.v_mps) < (pa.v_mps - ma.v_mps);
        let longer = (mb.t_s - pb.t_s) > (ma.t_s - pa.t_s);
        rows.push(claim(
            section,
            "with τ2 the sticking region moves earlier, gets shallower, takes longer",
            earlier && shallower && longer,
            &format!(
                "peak→minimum {:.1}→{:.1} cm vs {:.1}→{:.1} cm; drop {:.3} vs {:.3} m/s; {:.2} s vs {:.2} s (τ2 = −τ1/2 vs τ2 = 0)",
                100.0 * pb.y_m,
                100.0 * mb.y_m,
                100.0 * pa.y_m,
                100.0 * ma.y_m,
                pb.v_mps - mb.v_mps,
                pa.v_mps - ma.v_mps,
                mb.t_s - pb.t_s,
                ma.t_s - pa.t_s
            ),
        ));
    }
    let load = article::MAXIMAL_LOAD_ASSISTED_MG;
    let v = press.simulate(load, press.k)?;
    let start = press.exact()?.start_torque(press.k) / press.mg;
    rows.push(ours_only(
        "validation (Fig. 7)",
        &format!("τ2 = −τ1/2: our lift at the article's validation load τ1 = {load} Mg"),
        "",
        f64::NAN,
        &format!(
            "{} (bar at {:.1} cm, t = {:.2} s); our start torque is {start:.5} Mg and our failure threshold {:.5} Mg, so the model needs {:.2} % more torque than that load to finish",
            v.outcome.as_str(),
            100.0 * v.end.y_m,
            v.end.t_s,
            t5.failure,
            100.0 * (t5.failure - load) / load
        ),
    ));
    Ok(rows)
}

/// The article's cDTW similarity medians (Fig. 7), which need measured curves we do not have.
pub(super) fn similarity_rows() -> Vec<Row> {
    article::SIMILARITY_MEDIANS
        .iter()
        .map(|&(phase, median)| Row {
            section: "validation (Fig. 7)",
            quantity: format!("cDTW similarity to measured 1RM curves, {phase}, median"),
            unit: "",
            article: Some(median),
            ours: None,
            difference: None,
            tolerance: Tolerance::None,
            within: None,
            note: "not reproduced: no openly licensed measured 1RM bar-velocity trace is available here; `liftchain compare` computes these for a trace of your own".into(),
        })
        .collect()
}
