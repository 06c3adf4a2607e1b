//! `liftchain critical-grip`: the grip d* below which τ1,eq has a local maximum on the way up.

use liftchain::analysis::statics::{GRIPS, critical_grip};
use liftchain::models::two_link_press as press;
use serde_json::json;

use super::args::{Format, Ratio, ScenarioArgs};
use super::{Failure, out};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    ratio: Ratio,
    #[arg(long, value_enum, default_value = "json")]
    format: Format,
}

/// Runs `liftchain critical-grip`, its output into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    let Format::Json = a.format;
    let k = a.ratio.k()?;
    let (base, overrides) = a.scenario.inputs()?;
    if overrides.d.is_some() {
        return Err(Failure(
            "--d (or `d` in the parameter file) has no effect here: critical-grip searches the \
             grip d between 5 and 50 cm; leave it out"
                .into(),
        ));
    }
    let (s, _) = overrides.apply(&base)?;
    let at_d = |d: f64| overrides.with_d(d).apply(&base).map(|(_, p)| p);
    let d = critical_grip::<press::Model, _>(at_d, s.theta1_0_rad, k, GRIPS)?;
    out!(o, "{}", json!({ "d_star_m": d }));
    Ok(())
}
