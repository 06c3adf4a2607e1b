//! `liftchain paper`: the article's figures and numbers, recomputed from the declared model
//! with the documented parameters, and a report that puts every number of
//! `reference-results.md` beside ours with its tolerance.

use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;

use crate::exact::{self, torques};
use crate::models::two_link_press::{self as press, Model};
use crate::parameters::{BENCH_PRESS, OVERHEAD_PRESS, Overrides, Scenario};
use crate::plot::{Chart, Corner, Series, draw};
use crate::simulate::{self, Constant, Lift, Options};
use crate::statics;

/// One press of the article: its scenario, parameters and second torque ratio.
struct Press {
    name: &'static str,
    /// The article's scenario table row for it.
    reported: Reported,
    scenario: Scenario,
    p: press::Params,
    /// Mg (N).
    mg: f64,
    /// The article's elbow-assisted ratio τ2 = k τ1 (−1/2 bench, −2/3 overhead).
    k: f64,
    k_label: &'static str,
}

/// A scenario as `reference-results.md` gives it: inputs and the reported bar range.
struct Reported {
    d_cm: f64,
    theta1_0_deg: f64,
    bar_half_mass_kg: f64,
    start_cm: f64,
    end_cm: f64,
    /// Whether the article prints this press's dynamics numbers (the bench press only).
    dynamics_printed: bool,
}

impl Press {
    fn new(
        name: &'static str,
        reported: Reported,
        scenario: Scenario,
        k: f64,
        k_label: &'static str,
    ) -> Result<Press, String> {
        let (scenario, p) = Overrides::default().apply(&scenario)?;
        Ok(Press {
            name,
            reported,
            mg: scenario.bar_half_mass_kg * p.g,
            scenario,
            p,
            k,
            k_label,
        })
    }

    fn theta0(&self) -> f64 {
        self.scenario.theta1_0_rad
    }

    fn at_d(&self, d: f64) -> Result<press::Params, String> {
        Overrides {
            d: Some(d),
            ..Overrides::default()
        }
        .apply(&self.scenario)
        .map(|(_, p)| p)
    }

    fn exact(&self) -> Result<exact::Lift<'_, Model>, String> {
        exact::Lift::<Model>::new(&self.p, self.theta0()).map_err(|e| e.to_string())
    }

    fn simulate(&self, tau1_over_mg: f64, k: f64) -> Result<Lift, String> {
        let law = Constant(torques::<Model>(tau1_over_mg * self.mg, k));
        simulate::simulate::<Model, _>(&self.p, self.theta0(), &law, &Options::default())
            .map_err(|e| format!("{} at τ1 = {tau1_over_mg} Mg: {e}", self.name))
    }
}

/// The thresholds of one press and torque ratio, in units of Mg.
struct Thresholds {
    failure: f64,
    sticking: f64,
}

fn thresholds(press: &Press, k: f64) -> Result<Thresholds, String> {
    let lift = press.exact()?;
    let e = |e: crate::DynamicsError| e.to_string();
    Ok(Thresholds {
        failure: lift.failure_threshold(k).map_err(e)? / press.mg,
        sticking: lift.sticking_threshold(k, 1e-7 * press.mg).map_err(e)? / press.mg,
    })
}

/// How close a number must be to the article's.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Tolerance {
    /// A fraction of the article's value.
    Relative(f64),
    /// An absolute difference, in the row's unit.
    Absolute(f64),
    /// The article states none, or the row is a yes/no claim.
    None,
}

/// One row of the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    pub section: &'static str,
    pub quantity: String,
    pub unit: &'static str,
    pub article: Option<f64>,
    pub ours: Option<f64>,
    /// Ours minus the article's.
    pub difference: Option<f64>,
    pub tolerance: Tolerance,
    /// Inside the tolerance; for a claim, whether ours shows it; `None` where not judged.
    pub within: Option<bool>,
    pub note: String,
}

fn compare(
    section: &'static str,
    quantity: &str,
    unit: &'static str,
    article: f64,
    ours: f64,
    tolerance: Tolerance,
    note: &str,
) -> Row {
    let difference = ours - article;
    let within = match tolerance {
        Tolerance::Relative(f) => Some(difference.abs() <= f * article.abs()),
        Tolerance::Absolute(a) => Some(difference.abs() <= a + 1e-12),
        Tolerance::None => None,
    };
    Row {
        section,
        quantity: quantity.into(),
        unit,
        article: Some(article),
        ours: Some(ours),
        difference: Some(difference),
        tolerance,
        within,
        note: note.into(),
    }
}

fn claim(section: &'static str, quantity: &str, holds: bool, note: &str) -> Row {
    Row {
        section,
        quantity: quantity.into(),
        unit: "",
        article: None,
        ours: None,
        difference: None,
        tolerance: Tolerance::None,
        within: Some(holds),
        note: note.into(),
    }
}

/// A number the article does not print: ours alone (`NaN` for a row that is all note).
fn ours_only(
    section: &'static str,
    quantity: &str,
    unit: &'static str,
    ours: f64,
    note: &str,
) -> Row {
    Row {
        section,
        quantity: quantity.into(),
        unit,
        article: None,
        ours: ours.is_finite().then_some(ours),
        difference: None,
        tolerance: Tolerance::None,
        within: None,
        note: note.into(),
    }
}

/// What `paper` wrote and found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    pub rows: Vec<Row>,
    pub figures: Vec<PathBuf>,
}

const THRESHOLD: Tolerance = Tolerance::Relative(0.02);
const GRIP_CM: Tolerance = Tolerance::Absolute(2.0);
const HEIGHT_CM: Tolerance = Tolerance::Absolute(3.0);
const VELOCITY: Tolerance = Tolerance::Relative(0.15);

/// The grips of the statics figures (m), up to where the start θ1(0) = −45° puts the bar
/// near the shoulder line and the statics become singular (d ≈ 45 cm).
const GRIPS: [f64; 6] = [0.15, 0.20, 0.25, 0.30, 0.35, 0.40];

/// Everything: figures into `out`, then `report.md` and `report.json`.
pub fn run(out: &Path) -> Result<Report, String> {
    std::fs::create_dir_all(out)
        .map_err(|e| format!("cannot create the output folder {}: {e}", out.display()))?;
    let bench = Press::new(
        "bench press",
        Reported {
            d_cm: 25.0,
            theta1_0_deg: -45.0,
            bar_half_mass_kg: 50.0,
            start_cm: 9.0,
            end_cm: 59.0,
            dynamics_printed: true,
        },
        BENCH_PRESS,
        -0.5,
        "τ2 = −τ1/2",
    )?;
    let overhead = Press::new(
        "overhead press",
        Reported {
            d_cm: 10.0,
            theta1_0_deg: -60.0,
            bar_half_mass_kg: 33.3,
            start_cm: 4.0,
            end_cm: 63.0,
            dynamics_printed: false,
        },
        OVERHEAD_PRESS,
        -2.0 / 3.0,
        "τ2 = −2τ1/3",
    )?;
    let bar = ProgressBar::new(11);
    bar.set_style(
        ProgressStyle::with_template("{msg:28} [{bar:30}] {pos}/{len} {elapsed}")
            .map_err(|e| e.to_string())?,
    );
    let mut figures = Vec::new();
    let mut rows = Vec::new();
    let mut fig = |name: &str, chart: Chart| -> Result<(), String> {
        figures.extend(draw(&chart, &out.join(name))?);
        Ok(())
    };

    bar.set_message("geometry (Fig. 2)");
    fig("fig2a", geometry(&bench, "2a")?)?;
    fig("fig2b", geometry(&overhead, "2b")?)?;
    rows.extend(ranges(&bench)?);
    rows.extend(ranges(&overhead)?);
    bar.inc(1);

    bar.set_message("statics (Fig. 3)");
    let (charts, statics_rows) = statics_figures(&bench)?;
    for (name, chart) in ["fig3a", "fig3b", "fig3c", "fig3d"].into_iter().zip(charts) {
        fig(name, chart)?;
    }
    rows.extend(statics_rows);
    bar.inc(1);

    bar.set_message("critical grip (Fig. 4)");
    let (chart, grip_rows) = critical_grips(&bench, &bar)?;
    fig("fig4", chart)?;
    rows.extend(grip_rows);
    bar.inc(1);

    // The bench press's thresholds and lifts for τ2 = 0 and its second ratio, which the
    // validation rows read again.
    let mut bench_runs = Vec::new();
    for (press, names) in [
        (&bench, ["fig5a", "fig5b", "fig5c", "fig5d"]),
        (&overhead, ["fig6a", "fig6b", "fig6c", "fig6d"]),
    ] {
        for (k, label, pair) in [
            (0.0, "τ2 = 0", &names[..2]),
            (press.k, press.k_label, &names[2..]),
        ] {
            bar.set_message(format!("{} {label}", press.name));
            let t = thresholds(press, k)?;
            let lifts = dynamics_lifts(press, k, &t)?;
            let [by_height, by_time] = dynamics_figures(press, label, &lifts, pair)?;
            fig(pair[0], by_height)?;
            fig(pair[1], by_time)?;
            if press.reported.dynamics_printed {
                rows.extend(bench_rows(press, k, &t, &lifts)?);
                bench_runs.push((t, lifts));
            } else {
                rows.extend(overhead_rows(k, label, &t, &lifts));
            }
            bar.inc(1);
        }
    }
    bar.set_message("validation and report");
    let [(_, plain), (assisted_t, assisted)] = &bench_runs[..] else {
        return Err("the bench press's two torque ratios were not both run".into());
    };
    rows.extend(validation_rows(
        &bench,
        plain.near_failure(),
        assisted_t,
        assisted.near_failure(),
    )?);
    for (phase, median) in [
        ("pre-sticking", 0.962),
        ("sticking", 0.949),
        ("post-sticking", 0.881),
    ] {
        rows.push(Row {
            section: "validation (Fig. 7)",
            quantity: format!("cDTW similarity to measured 1RM curves, {phase}, median"),
            unit: "",
            article: Some(median),
            ours: None,
            difference: None,
            tolerance: Tolerance::None,
            within: None,
            note: "not reproduced: the measured bar-velocity curves are not available here".into(),
        });
    }
    // Rows of one section together, in the order the sections first appear.
    let first: Vec<&str> = rows.iter().map(|r| r.section).collect();
    rows.sort_by_key(|r| first.iter().position(|s| *s == r.section));
    let report = Report { rows, figures };
    write_report(out, &report)?;
    bar.inc(1);
    bar.finish_and_clear();
    Ok(report)
}

/// The scenario's inputs as used (grip, start angle, load), then the bar heights at the
/// start and at full extension that the article reports.
fn ranges(press: &Press) -> Result<Vec<Row>, String> {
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
        let ours = ours.map_err(|e| format!("{}: bar height at {what}: {e}", press.name))?;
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
fn geometry(press: &Press, id: &str) -> Result<Chart, String> {
    let p = &press.p;
    let end = press::end_angle(p).map_err(|e| e.to_string())?;
    let mut series = Vec::new();
    for (i, f) in [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0].into_iter().enumerate() {
        let theta = press.theta0() + f * (end - press.theta0());
        let hand = press::endpoint(p, theta).map_err(|e| e.to_string())?;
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
    series.push(Series::line(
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
        y_label: "y (m), up from the chest line".into(),
        x_range: -0.4..0.75,
        y_range: -0.35..0.8,
        series,
        size: (760, 760),
        legend: Corner::UpperLeft,
    })
}

/// τ1,eq/Mg against y_P for each grip (τ2 = kτ1), in cm.
fn static_series(
    press: &Press,
    k: f64,
    pick: impl Fn(&statics::StaticPoint) -> f64,
) -> Result<Vec<Series>, String> {
    GRIPS
        .iter()
        .map(|&d| {
            let p = press.at_d(d)?;
            let c = statics::curve::<Model>(&p, press.theta0(), k, 400)
                .map_err(|e| format!("statics at d = {d} m: {e}"))?;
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
fn local_maxima(press: &Press, p: &press::Params, k: f64) -> Result<Vec<(f64, f64)>, String> {
    let c = statics::curve::<Model>(p, press.theta0(), k, 4001).map_err(|e| e.to_string())?;
    Ok(statics::interior_maxima(&c)
        .map(|pt| (100.0 * pt.y, pt.tau1 / press.mg))
        .collect())
}

fn statics_figures(press: &Press) -> Result<(Vec<Chart>, Vec<Row>), String> {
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
        let curve =
            statics::curve::<Model>(p, press.theta0(), k, 400).map_err(|e| e.to_string())?;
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
            40.0,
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
fn critical_grips(press: &Press, bar: &ProgressBar) -> Result<(Chart, Vec<Row>), String> {
    let grip =
        |k: f64| statics::critical_grip::<Model>(|d| press.at_d(d), press.theta0(), k, (0.05, 0.5));
    let section = "statics (Figs. 3, 4)";
    let d0 = grip(0.0)?;
    let d5 = grip(press.k)?;
    let mut rows = vec![
        compare(
            section,
            "critical grip d*, τ2 = 0",
            "cm",
            37.0,
            100.0 * d0,
            GRIP_CM,
            "below d*, τ1,eq has a local maximum on the way up",
        ),
        compare(
            section,
            "critical grip d*, τ2 = −τ1/2",
            "cm",
            27.0,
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
            let c = statics::curve::<Model>(&p, press.theta0(), 0.0, 2001)
                .map_err(|e| e.to_string())?;
            let falls = c.windows(2).all(|w| w[1].tau1 < w[0].tau1);
            let peaks = statics::has_local_maximum::<Model>(&p, press.theta0(), 0.0)
                .map_err(|e| e.to_string())?;
            Ok(if d > d0 { falls } else { peaks && !falls })
        })
        .collect::<Result<Vec<bool>, String>>()?;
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

/// The lifts of a dynamics figure: just above the failure threshold, between it and the
/// sticking threshold, at the sticking threshold, and above it.
struct Lifts {
    /// τ1 (units of Mg), what it is, and the lift.
    all: Vec<(f64, &'static str, Lift)>,
}

impl Lifts {
    /// The lift just above the failure threshold, whose extrema the article reports.
    fn near_failure(&self) -> &Lift {
        &self.all[0].2
    }
}

fn dynamics_lifts(press: &Press, k: f64, t: &Thresholds) -> Result<Lifts, String> {
    let levels = [
        (t.failure * 1.001, "1.001 × failure threshold"),
        (0.5 * (t.failure + t.sticking), "midway"),
        (t.sticking, "τ1*"),
        (t.sticking * 1.15, "1.15 τ1*"),
    ];
    let all = levels
        .iter()
        .map(|&(tau, what)| press.simulate(tau, k).map(|l| (tau, what, l)))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Lifts { all })
}

/// The two charts of one press and ratio, titled with their file names (`fig5a`, …).
fn dynamics_figures(
    press: &Press,
    label: &str,
    lifts: &Lifts,
    names: &[&str],
) -> Result<[Chart; 2], String> {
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

fn bench_rows(press: &Press, k: f64, t: &Thresholds, lifts: &Lifts) -> Result<Vec<Row>, String> {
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
            0.34,
            t.sticking,
            THRESHOLD,
            "velocity rising to its last peak (it falls to zero at lockout); see docs/reproduction.md",
        ));
        rows.push(compare(
            section,
            "τ2 = 0: failure threshold",
            "Mg",
            0.3112,
            t.failure,
            THRESHOLD,
            "exact work–energy route",
        ));
        let sim = simulate::failure_threshold::<Model>(
            &press.p,
            press.theta0(),
            0.0,
            &Options::default(),
            1e-8,
        )
        .map_err(|e| e.to_string())?;
        rows.push(compare(
            section,
            "τ2 = 0: failure threshold, simulated",
            "Mg",
            0.3112,
            sim / press.mg,
            THRESHOLD,
            "bisection on the simulated outcome; agrees with the exact route",
        ));
        let targets = (0.6, 24.0, 47.0);
        rows.extend(extremum_rows(
            section, "τ2 = 0", peak, min, targets, just_above,
        ));
    } else {
        // The article's 0.22484 is "the maximal load" and completes in its model, so its
        // failure threshold is at most that; its "transition" 0.2271 lies above, where the
        // dip disappears. The other reading (transition = failure) is shown, not judged.
        rows.push(compare(
            section,
            "τ2 = −τ1/2: maximal load, read as the failure threshold",
            "Mg",
            0.22484,
            t.failure,
            THRESHOLD,
            "exact work–energy route; the article's validation lift, which completes there",
        ));
        rows.push(compare(
            section,
            "τ2 = −τ1/2: transition, read as the sticking threshold τ1*",
            "Mg",
            0.2271,
            t.sticking,
            THRESHOLD,
            &format!(
                "above it the velocity rises to its last peak; over the failure threshold: article {:.3}, ours {:.3}",
                0.2271 / 0.22484,
                t.sticking / t.failure
            ),
        ));
        rows.push(compare(
            section,
            "τ2 = −τ1/2: transition, read as the failure threshold",
            "Mg",
            0.2271,
            t.failure,
            Tolerance::None,
            "the other reading; not judged, as it would make the article's own maximal load 0.22484 fail",
        ));
        let targets = (0.15, 19.0, 32.0);
        rows.extend(extremum_rows(
            section,
            "τ2 = −τ1/2",
            peak,
            min,
            targets,
            just_above,
        ));
    }
    Ok(rows)
}

/// The rows for the first peak (velocity and height) and the sticking minimum (height),
/// against the article's (peak m/s, peak cm, minimum cm).
fn extremum_rows(
    section: &'static str,
    label: &str,
    peak: Option<simulate::Sample>,
    min: Option<simulate::Sample>,
    (peak_v, peak_y, min_y): (f64, f64, f64),
    note: &str,
) -> Vec<Row> {
    let mut rows = Vec::new();
    match peak {
        Some(pk) => {
            rows.push(compare(
                section,
                &format!("{label}: first velocity peak, velocity"),
                "m/s",
                peak_v,
                pk.v_mps,
                VELOCITY,
                note,
            ));
            rows.push(compare(
                section,
                &format!("{label}: first velocity peak, height"),
                "cm",
                peak_y,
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
            min_y,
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

fn overhead_rows(k: f64, label: &str, t: &Thresholds, lifts: &Lifts) -> Vec<Row> {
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
    let describe = |s: Option<simulate::Sample>| {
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
fn validation_rows(press: &Press, a: &Lift, t5: &Thresholds, b: &Lift) -> Result<Vec<Row>, String> {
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
    let load = 0.22484;
    let v = press.simulate(load, press.k)?;
    let start = press.exact()?.start_torque(press.k) / press.mg;
    rows.push(ours_only(
        "validation (Fig. 7)",
        "τ2 = −τ1/2: our lift at the article's validation load τ1 = 0.22484 Mg",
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

fn write_report(out: &Path, report: &Report) -> Result<(), String> {
    let json = serde_json::to_string_pretty(report).map_err(|e| e.to_string())?;
    let write = |name: &str, text: &str| {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
    };
    write("report.json", &json)?;
    write("report.md", &markdown(report))
}

fn markdown(report: &Report) -> String {
    let mut md = String::from(
        "# liftchain paper: the article's numbers beside ours\n\n\
         Parameters: de Leva (1996) segments for an 80 kg, 1.80 m subject, link lengths from the \
         bench press's bar range (docs/parameters.md). Nothing is fitted to the article's results.\n\n",
    );
    let number = |x: Option<f64>| x.map_or(String::new(), |x| format!("{x:.4}"));
    let mut section = "";
    for r in &report.rows {
        if r.section != section {
            section = r.section;
            md.push_str(&format!(
                "\n## {section}\n\n| quantity | unit | article | ours | difference | tolerance | within | note |\n|---|---|---|---|---|---|---|---|\n"
            ));
        }
        let tolerance = match r.tolerance {
            Tolerance::Relative(f) => format!("±{:.0} %", 100.0 * f),
            Tolerance::Absolute(a) => format!("±{a} {}", r.unit),
            Tolerance::None => "—".into(),
        };
        let within = match r.within {
            Some(true) => "yes",
            Some(false) => "**no**",
            None => "not judged",
        };
        md.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} |\n",
            r.quantity,
            r.unit,
            number(r.article),
            number(r.ours),
            number(r.difference),
            tolerance,
            within,
            r.note
        ));
    }
    md.push_str("\n## Figures\n\n");
    for f in report
        .figures
        .iter()
        .filter(|f| f.extension().is_some_and(|e| e == "png"))
    {
        let name = f
            .file_name()
            .map(|n| n.to_string_lossy())
            .unwrap_or_default();
        md.push_str(&format!("![{name}]({name})\n"));
    }
    md
}
