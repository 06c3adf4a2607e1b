//! `liftchain what-if`: the fitted lifter (a `liftchain fit` file) re-simulated with another
//! grip, load or strength — whether the lift completes, its sticking region (where, how long,
//! how slow), the heaviest bar the lifter would complete (an estimated 1RM), and a figure of
//! the fitted lift beside the what-if one.

use std::path::PathBuf;

use liftchain::app::named_values;
use liftchain::params::scenario;
use liftchain::plot::{Chart, Corner, Series, draw};
use liftchain::simulate::{Lift, Options};
use serde_json::{Value, json};

use liftchain::effort::{STRENGTH, bar_free};

use super::args::{finite, within};
use super::fit::{FitFile, Lifter};
use super::{Failure, out};

#[derive(clap::Args)]
pub struct Args {
    /// The fitted lifter (`liftchain fit --out`).
    #[arg(long, value_name = "fit.json")]
    fit: PathBuf,
    /// Another grip: the track's distance from the shoulder (m).
    #[arg(long, allow_hyphen_values = true)]
    d: Option<f64>,
    /// Another load: the whole bar (kg).
    #[arg(long, allow_hyphen_values = true)]
    load_kg: Option<f64>,
    /// A joint's strength times X: `shoulder=1.1`, `elbow=0.9` (the constant law's torque on
    /// that joint, or the capacity law's strength factor).
    #[arg(long, value_name = "JOINT=X")]
    strength_scale: Vec<String>,
    /// The folder for the figure.
    #[arg(long, default_value = "out/what-if")]
    out: PathBuf,
}

/// What a lift's sticking region looks like, or `null` without one.
fn sticking(lift: &Lift) -> Value {
    match (lift.first_peak(), lift.sticking_min()) {
        (Some(peak), Some(min)) => json!({
            "from_y_m": peak.y_m,
            "to_y_m": min.y_m,
            "duration_s": min.t_s - peak.t_s,
            "least_velocity_mps": min.v_mps,
        }),
        _ => Value::Null,
    }
}

fn summary(lift: &Lift, one_rm: Option<f64>, why: Option<String>) -> Value {
    json!({
        "outcome": lift.outcome.as_str(),
        "duration_s": lift.duration_s(),
        "sticking_region": sticking(lift),
        "one_rm_kg": one_rm,
        "one_rm_note": why,
    })
}

/// Runs `liftchain what-if`, its output into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    let fit = FitFile::read(&a.fit)?;
    let mut scale = [1.0, 1.0];
    for (joint, x) in named_values(&a.strength_scale, "--strength-scale")? {
        let slot = match joint.as_str() {
            "shoulder" => 0,
            "elbow" => 1,
            other => {
                return Err(Failure(format!(
                    "--strength-scale {other}={x}: the joints are shoulder and elbow"
                )));
            }
        };
        scale[slot] = within(
            &format!("strength-scale {joint}"),
            x,
            STRENGTH,
            "a strength factor",
        )?;
    }
    let base = scenario(&fit.scenario)?;
    let mut what = fit.overrides;
    if let Some(d) = a.d {
        what.d = Some(finite("d", d)?);
    }
    if let Some(load) = a.load_kg {
        // Link 2's given values hold the fitted bar and would stay fixed under another.
        bar_free(&fit.overrides).map_err(|e| Failure(format!("--load-kg: {e}")))?;
        what.bar_half_mass_kg = Some(finite("load-kg", load)? / 2.0);
    }
    let options = Options::default();
    let fitted = Lifter {
        fit: &fit,
        scale: [1.0, 1.0],
    };
    let changed = Lifter { fit: &fit, scale };
    let (s0, p0) = fit.overrides.apply(&base)?;
    let (s1, p1) = what.apply(&base).map_err(|e| {
        Failure(format!(
            "the what-if lifter (--d, --load-kg: half the bar at each hand): {e}"
        ))
    })?;
    let (l0, l1) = (
        fitted.lift(&s0, &p0, &options)?,
        changed.lift(&s1, &p1, &options)?,
    );
    // The heaviest bar each completes, at its own grip.
    let split = |r: Result<f64, String>| match r {
        Ok(kg) => (Some(kg), None),
        Err(why) => (None, Some(why)),
    };
    let (rm0, why0) = split(fitted.one_rm_kg(&base, &fit.overrides, &options));
    let (rm1, why1) = split(changed.one_rm_kg(&base, &what, &options));
    std::fs::create_dir_all(&a.out)
        .map_err(|e| Failure(format!("cannot create {}: {e}", a.out.display())))?;
    let curve = |l: &Lift| l.samples.iter().map(|x| (100.0 * x.y_m, x.v_mps)).collect();
    let chart = Chart::fit(
        "the fitted lifter and the what-if",
        "y_P (cm)",
        "bar velocity (m/s)",
        vec![
            Series::line("fitted", curve(&l0)),
            Series::line("what-if", curve(&l1)),
        ],
    )?
    .with_legend(Corner::UpperLeft);
    let figures = draw(&chart, &a.out.join("what_if"))?;
    let v = json!({
        "law": fit.law,
        "what_if": { "d_m": s1.d_m, "load_kg": 2.0 * s1.bar_half_mass_kg, "strength_scale": { "shoulder": scale[0], "elbow": scale[1] } },
        "fitted": summary(&l0, rm0, why0),
        "changed": summary(&l1, rm1, why1),
        "figures": figures,
    });
    out!(o, "{v}");
    Ok(())
}
