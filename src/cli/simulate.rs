//! `liftchain simulate`: one lift from rest with constant torques, its outcome, located
//! velocity extrema, phases and samples.

use liftchain::actuation::Constant;
use liftchain::app::{Landmark, phases_json, simulation_failure};
use liftchain::models::two_link_press as press;
use liftchain::params::short;
use liftchain::simulate::{self, Lift, Options, SimulationError};
use serde_json::json;

use super::args::{
    ElbowTorque, RATIO, ScenarioArgs, TORQUE_MG, TableFormat, all_finite, weight, within,
};
use super::{Failure, out};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// The shoulder torque τ1 / (M g).
    #[arg(long = "tau1-over-mg", allow_hyphen_values = true)]
    tau1_over_mg: f64,
    #[command(flatten)]
    elbow: ElbowTorque,
    /// The spacing of the samples (s).
    #[arg(
        long = "sample-dt-s",
        default_value_t = 0.005,
        allow_hyphen_values = true
    )]
    sample_dt_s: f64,
    #[arg(long, value_enum, default_value = "json")]
    format: TableFormat,
}

/// Runs `liftchain simulate`, its output into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    let tau1_over_mg = within("tau1-over-mg", a.tau1_over_mg, TORQUE_MG, "τ1 / (M g)")?;
    let options = Options {
        sample_dt_s: a.sample_dt_s,
        ..Options::default()
    };
    let (s, p) = a.scenario.resolve()?;
    let mg = weight(&s, &p)?;
    let tau1 = tau1_over_mg * mg;
    // clap requires exactly one of the two.
    let tau2 = match a.elbow.tau2_ratio {
        Some(k) => within("tau2-ratio", k, RATIO, "the torque ratio K")? * tau1,
        None => {
            within(
                "tau2-over-mg",
                a.elbow.tau2_over_mg.unwrap_or(f64::NAN),
                TORQUE_MG,
                "τ2 / (M g)",
            )? * mg
        }
    };
    let lift = simulate::simulate::<press::Model, _>(
        &p,
        s.theta1_0_rad,
        &Constant(vec![tau1, tau2]),
        &options,
    )
    .map_err(|e| {
        // A stalled lift of the press: the grip beside the two reaches it stalls between.
        let stalled = matches!(e, SimulationError::Stalled { .. });
        let Failure(mut message) = simulation_failure(e);
        if stalled {
            message.push_str(&format!(
                "; here d = {} m, l1 − l2 = {} m, l1 + l2 = {} m",
                short(p.d),
                short(p.l1 - p.l2),
                short(p.l1 + p.l2)
            ));
        }
        Failure(message)
    })?;
    all_finite(&[
        ("the end's bar velocity", lift.end.v_mps),
        ("the end's bar height", lift.end.y_m),
        ("the work", lift.end.work_j),
    ])?;
    match a.format {
        TableFormat::Json => out!(o, "{}", as_json(&lift, tau1, tau2)),
        TableFormat::Csv => {
            // The outcome and the located events as comment lines before the table.
            for line in lift.csv_comments() {
                out!(o, "{line}");
            }
            out!(o, "t_s,y_m,v_mps");
            for x in &lift.samples {
                out!(o, "{},{},{}", x.t_s, x.y_m, x.v_mps);
            }
        }
    }
    Ok(())
}

/// The lift as the JSON the command prints: outcome, landmarks, phases and samples.
fn as_json(lift: &Lift, tau1: f64, tau2: f64) -> serde_json::Value {
    json!({
        "completed": lift.completed(),
        "outcome": lift.outcome.as_str(),
        "duration_s": lift.duration_s(),
        "tau1_nm": tau1,
        "tau2_nm": tau2,
        "first_peak": lift.first_peak().as_ref().map(Landmark::of),
        "sticking_min": lift.sticking_min().as_ref().map(Landmark::of),
        "final_peak": lift.final_peak().as_ref().map(Landmark::of),
        "end": Landmark::of(&lift.end),
        "phases": phases_json(lift),
        "samples": lift.samples.iter().map(Landmark::of).collect::<Vec<_>>(),
    })
}
