//! `liftchain compare`: a measured rep beside the model's lift — both curves' landmarks, the
//! article's similarity per region and over the whole lift with its permutation test — as
//! `compare.json` and `compare.md`, and overlay figures against time, normalised time and
//! bar height.

use std::path::{Path, PathBuf};

use liftchain::plot::{Chart, Corner, Series, draw};
use liftchain::similarity::{Score, compare};
use liftchain::simulate::{Lift, Sample};
use liftchain::trace::{DIP, Landmarks, Point, Rep, heights, landmarks, read_trace};

use super::fit::{FitFile, Lifter};
use super::simulate::ModelArgs;
use super::trace::{TraceArgs, pick_one};
use super::{Failure, out};

#[derive(clap::Args)]
pub struct Args {
    /// The measured trace (see `liftchain trace`).
    #[arg(long, value_name = "FILE.csv")]
    trace: PathBuf,
    #[command(flatten)]
    read: TraceArgs,
    /// The rep to compare (default: the first).
    #[arg(long)]
    rep: Option<i64>,
    #[command(flatten)]
    model: ModelArgs,
    /// The model from a `liftchain fit` file (its scenario, overrides and torques) instead of
    /// the scenario and torque flags.
    #[arg(long, value_name = "fit.json", conflicts_with_all = [
        "scenario", "params_file", "tau1_over_mg", "tau2_ratio", "tau2_over_mg", "law",
        "d", "theta1_0_deg", "bar_half_mass_kg", "body_mass_kg", "stature_m", "l1_m", "l2_m",
        "m1_kg", "m2_kg", "lc1_m", "lc2_m", "i1_kg_m2", "i2_kg_m2", "g_m_s2",
        "activation", "activation_dynamics", "shoulder_strength", "elbow_strength",
        "capacity_file",
    ])]
    fit: Option<PathBuf>,
    /// The band's half-width, as a fraction of the resampled length.
    #[arg(long, default_value_t = 0.2, allow_hyphen_values = true)]
    window: f64,
    /// The samples each region is resampled to.
    #[arg(long, default_value_t = 101)]
    points: usize,
    /// The permutation test's shuffles per region, and their seed.
    #[arg(long, default_value_t = 1000)]
    shuffles: usize,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The folder for compare.json, compare.md and the figures.
    #[arg(long, default_value = "out/compare")]
    out: PathBuf,
}

/// The model lift a fit file describes: its lifter at its own scenario and load.
fn from_fit(path: &Path, options: &liftchain::simulate::Options) -> Result<Lift, Failure> {
    let fit = FitFile::read(path)?;
    let (s, p) = fit
        .overrides
        .apply(&liftchain::params::scenario(&fit.scenario)?)?;
    Lifter {
        fit: &fit,
        scale: [1.0, 1.0],
    }
    .lift(&s, &p, options)
}

fn row(s: &Score) -> String {
    let num = |x: Option<f64>| x.map_or("—".into(), |x| format!("{x:.4}"));
    let p = s.permutation.map(|p| p.p);
    format!(
        "| {} | {} | {} | {} | {} |\n",
        s.region,
        num(s.si),
        num(p),
        num(s.distance),
        s.note.as_deref().unwrap_or("")
    )
}

/// Runs `liftchain compare`, its summary into `o`.
/// The model's landmarks: its located events where their dip is as deep as the measured
/// curve's must be; else the curve's own by prominence (its highest velocity the first peak).
fn model_landmarks(lift: &Lift, curve: &[(f64, f64)]) -> Landmarks {
    let at = |s: &Sample| Point {
        t_s: s.t_s,
        v_mps: s.v_mps,
    };
    let peak_v = curve.iter().map(|c| c.1).fold(0.0, f64::max);
    match (lift.first_peak(), lift.sticking_min()) {
        // A located dip as deep as the measured curve's must be (`trace::DIP` of the peak).
        (Some(peak), Some(min)) if peak.v_mps - min.v_mps >= DIP * peak_v => Landmarks {
            start: at(&lift.samples[0]),
            first_peak: at(&peak),
            sticking_min: Some(at(&min)),
            end: at(&lift.end),
            dip: (peak.v_mps - min.v_mps) / peak.v_mps,
        },
        _ => landmarks(curve),
    }
}

/// The overlays against time, normalised time and bar height (the measured bar's height its
/// velocity integrated from the model's start), drawn into `dir`; the files written.
fn figures(lift: &Lift, measured: &Rep, dir: &Path) -> Result<Vec<PathBuf>, Failure> {
    let model: Vec<(f64, f64)> = lift.samples.iter().map(|s| (s.t_s, s.v_mps)).collect();
    let measured_height = heights(&measured.concentric, lift.samples[0].y_m)
        .into_iter()
        .map(|(y, v)| (100.0 * y, v))
        .collect();
    let (tm, tx) = (lift.duration_s(), measured.duration_s());
    let scaled = |c: &[(f64, f64)], by: f64| c.iter().map(|&(t, v)| (100.0 * t / by, v)).collect();
    let pair = |m: Vec<(f64, f64)>, x: Vec<(f64, f64)>| {
        vec![
            Series::line("model", m),
            Series::line(format!("measured, rep {}", measured.number), x),
        ]
    };
    let by_height = lift
        .samples
        .iter()
        .map(|s| (100.0 * s.y_m, s.v_mps))
        .collect();
    let charts = [
        (
            "compare_time",
            "t (s)",
            pair(model.clone(), measured.concentric.clone()),
        ),
        (
            "compare_normalised_time",
            "normalised time (% of the lift)",
            pair(scaled(&model, tm), scaled(&measured.concentric, tx)),
        ),
        (
            "compare_height",
            "y_P (cm; measured: its velocity integrated from the model's start)",
            pair(by_height, measured_height),
        ),
    ];
    let mut written = Vec::new();
    for (name, x_label, series) in charts {
        let chart = Chart::fit(
            "the model's lift beside the measured one",
            x_label,
            "bar velocity (m/s)",
            series,
        )?
        .with_legend(Corner::UpperRight);
        written.extend(draw(&chart, &dir.join(name))?);
    }
    Ok(written)
}

/// `compare.md`: the settings, the scores, both curves' landmarks and the figures.
fn markdown(
    a: &Args,
    rep: i64,
    c: &liftchain::similarity::Comparison,
    figures: &[PathBuf],
) -> String {
    let mut md = format!(
        "# The model beside the measured rep {rep} of {}\n\nEach curve is cut at its own landmarks; each region is resampled to {} points over its normalised time, aligned by cDTW in a band of ⌊{} · {}⌋ samples, SI = N/(D + N); p is the share of {} shuffles (seed {}) with SI at least the observed one.\n\n| region | SI | p | distance | note |\n|---|---|---|---|---|\n",
        a.trace.display(),
        a.points,
        a.window,
        a.points,
        a.shuffles,
        a.seed
    );
    for s in c.regions.iter().chain([&c.overall]) {
        md.push_str(&row(s));
    }
    let point =
        |p: Option<Point>| p.map_or("none".into(), |p| format!("{:.3}, {:.3}", p.t_s, p.v_mps));
    md.push_str(&format!(
        "\n| landmark | model (t s, v m/s) | measured (t s, v m/s) |\n|---|---|---|\n| first peak | {} | {} |\n| sticking minimum | {} | {} |\n| end | {} | {} |\n",
        point(Some(c.model.first_peak)),
        point(Some(c.measured.first_peak)),
        point(c.model.sticking_min),
        point(c.measured.sticking_min),
        point(Some(c.model.end)),
        point(Some(c.measured.end)),
    ));
    for f in figures
        .iter()
        .filter(|f| f.extension().is_some_and(|e| e == "png"))
    {
        let name = f
            .file_name()
            .map(|n| n.to_string_lossy())
            .unwrap_or_default();
        md.push_str(&format!("\n![{name}]({name})\n"));
    }
    md
}

/// Runs `liftchain compare`, its summary into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    let settings = super::cdtw::settings(a.window, a.points, a.shuffles, a.seed)?;
    let trace = read_trace(&a.trace, &a.read.options()?)?;
    let measured = pick_one(&trace.reps, a.rep)?;
    let options = liftchain::simulate::Options::default();
    let lift = &match &a.fit {
        Some(path) => from_fit(path, &options)?,
        None => a.model.lift(&options)?.lift().clone(),
    };
    if !lift.completed() {
        return Err(Failure(format!(
            "the model's lift does not complete ({}): compare a lift that reaches full extension; raise the torques",
            lift.outcome.as_str()
        )));
    }
    let curve: Vec<(f64, f64)> = lift.samples.iter().map(|s| (s.t_s, s.v_mps)).collect();
    let c = compare(
        &curve,
        model_landmarks(lift, &curve),
        &measured.concentric,
        &settings,
    );
    std::fs::create_dir_all(&a.out)
        .map_err(|e| Failure(format!("cannot create {}: {e}", a.out.display())))?;
    let written = figures(lift, measured, &a.out)?;
    let json = serde_json::to_string_pretty(&c)?;
    let md = markdown(&a, measured.number, &c, &written);
    for (name, text) in [("compare.json", &json), ("compare.md", &md)] {
        let path = a.out.join(name);
        liftchain::files::write_text(&path, text)
            .map_err(|e| Failure(format!("cannot write {}: {e}", path.display())))?;
    }
    out!(o, "{json}");
    Ok(())
}
