//! Figure 2 and the scenario rows: the arm along the lift, and the inputs and bar range as
//! used beside the article's.

use super::PaperError;
use super::press::Press;
use super::rows::{Row, Tolerance, compare};
use crate::models::two_link_press as press;
use crate::plot::{Chart, Corner, Series};

/// The scenario's inputs as used (grip, start angle, load), then the bar heights at the
/// start and at full extension that the article reports.
pub(super) fn ranges(press: &Press) -> Result<Vec<Row>, PaperError> {
    let r = &press.reported;
    let inputs = [
        ("grip d", "cm", r.d_cm, 100.0 * press.p.d),
        (
            "start angle θ1(0)",
            "°",
            r.theta1_0_deg,
            press.theta0().to_degrees(),
        ),
        (
            "half the loaded bar, M",
            "kg",
            r.bar_half_mass_kg,
            press.scenario.bar_half_mass_kg,
        ),
    ];
    let mut rows: Vec<Row> = inputs
        .into_iter()
        .map(|(what, unit, article, ours)| {
            compare(
                "scenarios",
                &format!("{}: {what}", press.name),
                unit,
                article,
                ours,
                Tolerance::Absolute(1e-9),
                "an input, used as given",
            )
        })
        .collect();
    let y0 = press::endpoint(&press.p, press.theta0()).map(|x| x.y);
    let y1 = press::end_height(&press.p);
    let note = "an input of the article, printed to the centimetre; the bench press's range sets l1 and l2";
    for (what, article, ours) in [("start", r.start_cm, y0), ("full extension", r.end_cm, y1)] {
        let ours = ours.map_err(PaperError::at(format!(
            "{}: bar height at {what}",
            press.name
        )))?;
        rows.push(compare(
            "scenarios",
            &format!("{}: bar height at {what}", press.name),
            "cm",
            article,
            100.0 * ours,
            Tolerance::Absolute(0.5),
            note,
        ));
    }
    Ok(rows)
}

/// Figure 2: the arm at four instants of the lift, the bar's track and the shoulder.
pub(super) fn figure(press: &Press, id: &str) -> Result<Chart, PaperError> {
    let p = &press.p;
    let end =
        press::end_angle(p).map_err(PaperError::at(format!("{}: full extension", press.name)))?;
    let mut series = Vec::new();
    for (i, f) in [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0].into_iter().enumerate() {
        let theta = press.theta0() + f * (end - press.theta0());
        let hand = press::endpoint(p, theta).map_err(PaperError::at(format!(
            "{}: the hand at θ1 = {theta} rad",
            press.name
        )))?;
        let elbow = (p.l1 * theta.cos(), p.l1 * theta.sin());
        let label = match i {
            0 => format!("start, θ1 = {:.0}°", theta.to_degrees()),
            3 => format!("full extension, θ1 = {:.1}°", theta.to_degrees()),
            _ => format!("θ1 = {:.1}°", theta.to_degrees()),
        };
        series.push(Series::line(
            label,
            vec![(0.0, 0.0), elbow, (hand.x, hand.y)],
        ));
    }
    series.push(Series::guide(
        format!("bar track, d = {:.0} cm", 100.0 * p.d),
        vec![(p.d, -0.3), (p.d, 0.75)],
    ));
    series.push(Series::markers("shoulder J1", vec![(0.0, 0.0)]));
    Ok(Chart {
        title: format!(
            "Fig. {id} — {}: two links, hand on a vertical track",
            press.name
        ),
        x_label: "x (m), horizontal from the shoulder".into(),
        y_label: "y (m), bar height above the shoulder".into(),
        x_range: -0.4..0.75,
        y_range: -0.35..0.8,
        series,
        size: (760, 760),
        legend: Corner::UpperLeft,
    })
}
