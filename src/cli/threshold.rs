//! `liftchain threshold`: the failure or sticking threshold for a torque ratio, by the exact
//! work–energy route.

use clap::ValueEnum;
use liftchain::analysis::work_energy::WorkEnergy;
use liftchain::models::two_link_press as press;
use serde_json::json;

use super::args::{Format, Ratio, ScenarioArgs, all_finite, weight};
use super::{Failure, out};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    ratio: Ratio,
    #[arg(long, value_enum)]
    kind: ThresholdKind,
    #[arg(long, value_enum, default_value = "json")]
    format: Format,
}

/// Which threshold.
#[derive(Clone, Copy, ValueEnum)]
enum ThresholdKind {
    /// The least τ1 with which the bar reaches full extension.
    Failure,
    /// The least τ1 above which the bar velocity rises with height all the way to its peak.
    Sticking,
}

/// Runs `liftchain threshold`, its output into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    let Format::Json = a.format;
    let k = a.ratio.k()?;
    let (s, p) = a.scenario.resolve()?;
    let mg = weight(&s, &p)?;
    let lift = WorkEnergy::<press::Model>::new(&p, s.theta1_0_rad)?;
    let tau = match a.kind {
        ThresholdKind::Failure => lift.failure_threshold(k),
        ThresholdKind::Sticking => lift.sticking_threshold(k),
    }
    .map_err(|e| Failure(format!("no threshold for --tau2-ratio {k}: {e}")))?;
    all_finite(&[("the threshold τ1 / (M g)", tau / mg)])?;
    out!(o, "{}", json!({ "tau1_over_mg": tau / mg }));
    Ok(())
}
