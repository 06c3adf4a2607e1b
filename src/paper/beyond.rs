//! Beyond the article: full-effort lifts of each press under the constant, capacity and
//! Hill laws at their maximal loads, and why the capacity law's maximal lift sticks — each
//! joint's capacity along the lift beside the torque the statics ask of it.

use super::PaperError;
use super::press::Press;
use super::rows::{Row, Tolerance};
use crate::actuation::{Activation, TorqueLaw};
use crate::capacity::Press as Kind;
use crate::effort::{Effort, EffortLaw, EffortLift, LawKind, MaxLiftError, max_lift};
use crate::model::OneDofModel;
use crate::models::two_link_press::{self as model, Model};
use crate::params::Overrides;
use crate::plot::{Chart, Corner, Series};
use crate::simulate::{Instant, Options, Sample};

pub(super) const SECTION: &str = "beyond the article: full-effort lifts";

/// The section's paragraph in `report.md`.
pub(super) const INTRO: &str = "The article holds τ1 and τ2 constant. These rows and the \
`beyond_*` figures drive the same arm at full effort instead, from rest: `constant` holds each \
joint at its active isometric capacity at the start posture (passive torque left out); `capacity` follows each joint's \
torque–angle–velocity capacity (rbdl's gymnast set: shoulder horizontal adduction for the \
bench, shoulder flexion for the overhead press, elbow extension for both), with the activation \
rising from rest (τ_a = 15 ms); `hill` pulls the overhead press with five Hill-type line \
muscles (De Groote et al. 2016 curves, the Wu shoulder model's paths). Each maximal load is \
found by bisection on the bar's mass (`liftchain max-lift`). The parameters are published \
ones, not fitted to the article (docs/parameters.md, which also says where the sources do \
not cover the presses' postures).";

/// A law's maximal lift, or why it has none.
struct Maximal {
    law: LawKind,
    found: Result<(f64, EffortLift), String>,
}

fn effort(kind: Kind, law: LawKind) -> Effort {
    // The constant law holds its torques from the start; the others rise from rest.
    let activation = Activation::at_level(1.0, law != LawKind::Constant);
    Effort {
        press: kind,
        law,
        activation,
        strength: [1.0, 1.0],
        rows: None,
    }
}

fn maximal(press: &Press, kind: Kind, law: LawKind) -> Result<Maximal, PaperError> {
    let e = effort(kind, law);
    let options = Options {
        sample_dt_s: 0.01,
        ..Options::default()
    };
    let lift_at = |s: &_, p: &_| e.lift(s, p, &options);
    let found = match max_lift(&press.scenario, &Overrides::default(), lift_at) {
        Ok(m) => Ok((m.bar_half_mass_kg, m.lift)),
        Err(weak @ MaxLiftError::TooWeak { .. }) => Err(weak.to_string()),
        Err(source) => {
            return Err(PaperError::Effort {
                press: press.name,
                source: Box::new(source),
            });
        }
    };
    Ok(Maximal { law, found })
}

/// The law's name as the command line spells it.
fn name(law: LawKind) -> String {
    use clap::ValueEnum as _;
    law.to_possible_value()
        .map_or_else(String::new, |v| v.get_name().to_string())
}

/// The rows of one law's maximal lift.
fn rows(press: &Press, m: &Maximal) -> Vec<Row> {
    let law = name(m.law);
    let row = |quantity: String, unit: &'static str, ours: Option<f64>, note: String| Row {
        section: SECTION,
        quantity,
        unit,
        article: None,
        ours,
        difference: None,
        tolerance: Tolerance::None,
        within: None,
        note,
    };
    match &m.found {
        Err(why) => vec![row(
            format!("{}, {law}: maximal half bar", press.name),
            "kg",
            None,
            format!("none: {why} (docs/parameters.md says why for the Hill press)"),
        )],
        Ok((kg, e)) => {
            let lift = &e.lift;
            let warnings = e.warnings().join("; ");
            let landmark = |what: &str, at: Option<crate::simulate::Sample>| {
                let note = match &at {
                    Some(x) => format!("at {:.1} cm, {:.3} m/s", 100.0 * x.y_m(), x.v_mps()),
                    None => "none: the bar's velocity has no such extremum".into(),
                };
                row(
                    format!("{}, {law}: {what} time", press.name),
                    "s",
                    at.map(|x| x.t_s()),
                    note,
                )
            };
            vec![
                row(
                    format!("{}, {law}: maximal half bar", press.name),
                    "kg",
                    Some(*kg),
                    if warnings.is_empty() {
                        "0.05 % heavier fails".into()
                    } else {
                        format!("0.05 % heavier fails; {warnings}")
                    },
                ),
                row(
                    format!("{}, {law}: duration", press.name),
                    "s",
                    Some(lift.duration_s()),
                    String::new(),
                ),
                row(
                    format!("{}, {law}: mean velocity", press.name),
                    "m/s",
                    lift.mean_velocity_mps(),
                    "rise over duration".into(),
                ),
                landmark("first peak", lift.first_peak()),
                landmark("sticking minimum", lift.sticking_min()),
            ]
        }
    }
}

/// The bar velocity of each law's maximal lift against time and against height.
fn velocity_charts(press: &Press, all: &[Maximal]) -> Result<[Chart; 2], PaperError> {
    let curves = |x: fn(&crate::simulate::Sample) -> f64, scale: f64| -> Vec<Series> {
        all.iter()
            .filter_map(|m| {
                let (kg, e) = m.found.as_ref().ok()?;
                Some(Series::line(
                    format!("{} ({:.1} kg)", name(m.law), kg),
                    e.lift
                        .samples
                        .iter()
                        .map(|s| (scale * x(s), s.v_mps))
                        .collect(),
                ))
            })
            .collect()
    };
    let missing: Vec<String> = all
        .iter()
        .filter(|m| m.found.is_err())
        .map(|m| name(m.law))
        .collect();
    let title = |against: &str| {
        let mut t = format!(
            "{}: maximal lifts at full effort, against {against}",
            press.name
        );
        if !missing.is_empty() {
            t.push_str(&format!(" ({}: no load completes)", missing.join(", ")));
        }
        t
    };
    let by_time = Chart::fit(
        &title("time"),
        "t (s)",
        "bar velocity (m/s)",
        curves(|s| s.t_s, 1.0),
    )?;
    let by_height = Chart::fit(
        &title("bar height"),
        "y_P (cm)",
        "bar velocity (m/s)",
        curves(|s| s.y_m, 100.0),
    )?;
    Ok([
        by_time.with_legend(Corner::UpperRight),
        by_height.with_legend(Corner::UpperLeft),
    ])
}

/// For the capacity law's maximal lift, each joint's capacity at the lift's speed (what it
/// delivers), its isometric capacity, and the static torque it must deliver to hold the bar
/// with the other joint at its torque; the sticking region marked.
fn sticking_charts(press: &Press, e: &EffortLift) -> Result<[Chart; 2], PaperError> {
    let EffortLaw::Capacity(law) = &e.law else {
        unreachable!("called with the capacity law's lift")
    };
    let p = &e.params;
    let mut delivered = [vec![], vec![]];
    let mut isometric = [vec![], vec![]];
    let mut demand = [vec![], vec![]];
    for x in &e.lift.samples {
        let (q, qd) = Model::state_at(p, x.theta_rad, x.omega_rad_s)
            .map_err(PaperError::at("a maximal lift's sample"))?;
        let mut u = [0.0; 2];
        law.inputs(x.t_s, &q, &qd, &mut u);
        let mut iso = [0.0; 2];
        for (j, v) in law.joint_inputs(law.clock().at(x.t_s), &q, &[0.0, 0.0]) {
            iso[j.input] = v;
        }
        let coords = model::Coords::from_column_slice(&q);
        let hold =
            |tau2: f64| model::static_torque(p, &coords, &model::Inputs::from_slice(&[0.0, tau2]));
        // τ1 to hold the bar with the elbow at its torque; τ2 with the shoulder at its:
        // (19) is linear in τ2.
        let (g, slope) = (hold(0.0), hold(1.0) - hold(0.0));
        // Where the elbow's torque does not enter the statics (a singular posture), it has
        // no demand to draw.
        if slope == 0.0 {
            continue;
        }
        let needed = [hold(u[1]), (u[0] - g) / slope];
        let y = 100.0 * x.y_m;
        for j in 0..2 {
            // The elbow's torques as extensor magnitudes (τ2 < 0).
            let sign = if j == 0 { 1.0 } else { -1.0 };
            delivered[j].push((y, sign * u[j]));
            isometric[j].push((y, sign * iso[j]));
            demand[j].push((y, sign * needed[j]));
        }
    }
    let height = |s: Option<Sample>| s.map(|s| 100.0 * s.y_m);
    let marks = (height(e.lift.first_peak()), height(e.lift.sticking_min()));
    let chart = |j: usize, joint: &str, unit: &str, legend| -> Result<Chart, PaperError> {
        let mut series = vec![
            Series::line(
                "capacity at the lift's speed (delivered)",
                delivered[j].clone(),
            ),
            Series::line("isometric capacity", isometric[j].clone()),
            Series::line(
                "static demand, the other joint at its torque",
                demand[j].clone(),
            ),
        ];
        let all = series.iter().flat_map(|s| s.points.iter().map(|p| p.1));
        let (lo, hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
        // The sticking region as one bracket, up at the first peak's height, across the top
        // and down at the sticking minimum's; or whichever of the two the lift has.
        let region = match marks {
            (Some(a), Some(b)) => Some((
                "sticking region, first velocity peak to sticking minimum",
                vec![(a, lo), (a, hi), (b, hi), (b, lo)],
            )),
            (Some(a), None) => Some(("first velocity peak", vec![(a, lo), (a, hi)])),
            (None, Some(b)) => Some(("sticking minimum", vec![(b, lo), (b, hi)])),
            (None, None) => None,
        };
        if let Some((label, points)) = region {
            series.push(Series::guide(label, points));
        }
        Ok(Chart::fit(
            &format!("{}: {joint} at the capacity law's maximal lift", press.name),
            "y_P (cm)",
            unit,
            series,
        )?
        .with_legend(legend))
    };
    Ok([
        chart(0, "shoulder", "τ1 (N·m)", Corner::LowerLeft)?,
        chart(1, "elbow", "−τ2, extensor (N·m)", Corner::LowerRight)?,
    ])
}

/// A figure to draw: its file stem and chart.
pub(super) type Figure = (String, Chart);

/// The section's figures and rows for one press.
pub(super) fn press_figures(
    press: &Press,
    kind: Kind,
) -> Result<(Vec<Figure>, Vec<Row>), PaperError> {
    let mut laws = vec![LawKind::Constant, LawKind::Capacity];
    if kind == Kind::Overhead {
        laws.push(LawKind::Hill);
    }
    let all = laws
        .into_iter()
        .map(|l| maximal(press, kind, l))
        .collect::<Result<Vec<_>, _>>()?;
    let stem = match kind {
        Kind::Bench => "beyond_bench",
        Kind::Overhead => "beyond_overhead",
    };
    let mut figures = Vec::new();
    let [t, y] = velocity_charts(press, &all)?;
    figures.push((format!("{stem}_velocity_time"), t));
    figures.push((format!("{stem}_velocity_height"), y));
    if let Some(Ok((_, e))) = all
        .iter()
        .find(|m| m.law == LawKind::Capacity)
        .map(|m| &m.found)
    {
        let [s, el] = sticking_charts(press, e)?;
        figures.push((format!("{stem}_capacity_shoulder"), s));
        figures.push((format!("{stem}_capacity_elbow"), el));
    }
    Ok((figures, all.iter().flat_map(|m| rows(press, m)).collect()))
}
