//! `liftchain profile`: the field's own 1RM estimate beside the model's — for a trace of lifts
//! at several loads, each rep's mean concentric velocity against its load, the linear
//! load–velocity profile and the load where it reaches the minimal velocity threshold, beside
//! the heaviest bar the fitted lifter (a `liftchain fit` file) completes; one figure of both.

use std::path::PathBuf;

use liftchain::params::scenario;
use liftchain::plot::{Chart, Corner, Series, draw};
use liftchain::simulate::Options;
use liftchain::trace::read_trace;
use serde_json::json;

use super::args::finite;
use super::fit::{FitFile, Lifter};
use super::trace::TraceArgs;
use super::{Failure, out};

/// The mean concentric velocity at the bench press's 1RM, 0.17 m/s (González-Badillo &
/// Sánchez-Medina 2010, Int J Sports Med 31:347, 0.17 ± 0.05 m/s over 120 lifters).
pub const BENCH_MVT_MPS: f64 = 0.17;

#[derive(clap::Args)]
pub struct Args {
    /// The trace: lifts at several loads, with a load column (`load_kg`).
    #[arg(long, value_name = "FILE.csv")]
    trace: PathBuf,
    #[command(flatten)]
    read: TraceArgs,
    /// The fitted lifter whose heaviest bar goes beside the profile's estimate.
    #[arg(long, value_name = "fit.json")]
    fit: PathBuf,
    /// The minimal velocity threshold: the mean concentric velocity at 1RM (m/s).
    #[arg(long, default_value_t = BENCH_MVT_MPS, allow_hyphen_values = true)]
    mvt_mps: f64,
    /// The folder for the figure.
    #[arg(long, default_value = "out/profile")]
    out: PathBuf,
}

/// Runs `liftchain profile`, its output into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    let mvt = finite("mvt-mps", a.mvt_mps)?;
    if mvt <= 0.0 {
        return Err(Failure(format!("--mvt-mps {mvt}: a velocity above zero")));
    }
    let trace = read_trace(&a.trace, &a.read.options()?)?;
    let points: Vec<(i64, f64, f64)> = trace
        .reps
        .iter()
        .filter_map(|r| Some((r.number, r.load_kg?, r.mean_velocity_mps())))
        .collect();
    let loads: std::collections::BTreeSet<u64> = points.iter().map(|p| p.1.to_bits()).collect();
    if loads.len() < 2 {
        return Err(Failure(format!(
            "{}: a load–velocity profile needs reps at two loads or more, from a load column (`load_kg`); the trace has {}",
            a.trace.display(),
            if trace.load_column.is_none() {
                "no load column".to_string()
            } else {
                format!("{} load", loads.len())
            }
        )));
    }
    // Least squares v̄ = a + b · load.
    let n = points.len() as f64;
    let (mx, my) = (
        points.iter().map(|p| p.1).sum::<f64>() / n,
        points.iter().map(|p| p.2).sum::<f64>() / n,
    );
    let sxy: f64 = points.iter().map(|p| (p.1 - mx) * (p.2 - my)).sum();
    let sxx: f64 = points.iter().map(|p| (p.1 - mx).powi(2)).sum();
    let syy: f64 = points.iter().map(|p| (p.2 - my).powi(2)).sum();
    if points.iter().any(|p| p.1 <= 0.0) {
        return Err(Failure("a load must be a positive number of kg".into()));
    }
    let slope = sxy / sxx;
    let intercept = my - slope * mx;
    // The velocity must fall by at least 1 cm/s over the loads lifted to give a line to read.
    let span = points.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max)
        - points.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    if slope * span > -0.01 {
        return Err(Failure(format!(
            "the mean velocity does not fall with the load (slope {slope:.4} m/s per kg): no 1RM can be read off this profile"
        )));
    }
    let profile_1rm = (mvt - intercept) / slope;
    if profile_1rm <= 0.0 {
        return Err(Failure(format!(
            "--mvt-mps {mvt}: the profile's line reaches this velocity at no positive load (at {profile_1rm:.1} kg; {intercept:.3} m/s unloaded): give the lifter's own threshold, below {intercept:.3} m/s"
        )));
    }
    let heaviest = points.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let mut warnings = Vec::new();
    if profile_1rm < heaviest {
        warnings.push(format!(
            "the profile's 1RM, {profile_1rm:.1} kg, is below the heaviest load lifted, {heaviest} kg: the reps are slower than the threshold {mvt} m/s; give the lifter's own --mvt-mps"
        ));
    }
    let fit = FitFile::read(&a.fit)?;
    let lifter = Lifter {
        fit: &fit,
        scale: [1.0, 1.0],
    };
    let model_1rm = lifter.one_rm_kg(
        &scenario(&fit.scenario)?,
        &fit.overrides,
        &Options::default(),
    );
    std::fs::create_dir_all(&a.out)
        .map_err(|e| Failure(format!("cannot create {}: {e}", a.out.display())))?;
    let lo = points.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let hi = profile_1rm.max(*model_1rm.as_ref().unwrap_or(&profile_1rm));
    let mut series = vec![
        Series::markers(
            "reps: mean concentric velocity",
            points.iter().map(|p| (p.1, p.2)).collect(),
        ),
        Series::line(
            "linear profile",
            vec![(lo, intercept + slope * lo), (profile_1rm, mvt)],
        ),
        Series::guide(format!("MVT {mvt} m/s"), vec![(lo, mvt), (hi, mvt)]),
        Series::guide(
            format!("profile's 1RM {profile_1rm:.1} kg"),
            vec![(profile_1rm, 0.0), (profile_1rm, my.max(mvt) * 1.5)],
        ),
    ];
    if let Ok(kg) = &model_1rm {
        series.push(Series::guide(
            format!("model's heaviest bar {kg:.1} kg"),
            vec![(*kg, 0.0), (*kg, my.max(mvt) * 1.5)],
        ));
    }
    let chart = Chart::fit(
        "load–velocity profile beside the model",
        "load (kg)",
        "mean concentric velocity (m/s)",
        series,
    )?
    .with_legend(Corner::UpperRight);
    let figures = draw(&chart, &a.out.join("profile"))?;
    let v = json!({
        "reps": points.iter().map(|p| json!({"rep": p.0, "load_kg": p.1, "mean_velocity_mps": p.2})).collect::<Vec<_>>(),
        "profile": { "intercept_mps": intercept, "slope_mps_per_kg": slope, "r2": sxy * sxy / (sxx * syy) },
        "mvt_mps": mvt,
        "one_rm_profile_kg": profile_1rm,
        "one_rm_model_kg": model_1rm.as_ref().ok(),
        "one_rm_model_note": model_1rm.err(),
        "warnings": warnings,
        "figures": figures,
    });
    out!(o, "{v}");
    Ok(())
}
