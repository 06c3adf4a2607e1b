//! `liftchain max-lift`: the heaviest bar a full-effort law still presses to full extension,
//! by bisection on the bar's mass, and that lift.

use liftchain::effort::{EffortLift, LawKind, bar_free, max_lift};
use serde_json::json;

use super::args::{LawArgs, LiftOutput, ScenarioArgs, TableFormat};
use super::lift_out::{effort_json, print_csv};
use super::{Failure, out};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    law: LawArgs,
    #[command(flatten)]
    output: LiftOutput,
}

/// Runs `liftchain max-lift`, its output into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    let (base, overrides) = a.scenario.inputs()?;
    if let Some(m) = overrides.bar_half_mass_kg {
        return Err(Failure(format!(
            "--bar-half-mass-kg {m}: the bar's mass is what max-lift finds; leave it out (of the flags and the --params file)"
        )));
    }
    // Before `apply`, whose own check (an m2 lighter than the bar) would speak first.
    bar_free(&overrides).map_err(|e| Failure(e.to_string()))?;
    // The scenario's own values checked once before the search.
    overrides.apply(&base)?;
    let effort = a
        .law
        .effort(a.scenario.press(), a.law.law.unwrap_or(LawKind::Capacity))?;
    let options = a.output.options();
    options
        .check()
        .map_err(liftchain::app::simulation_failure)?;
    let found = max_lift(&base, &overrides, |s, p| effort.lift(s, p, &options))
        .map_err(|e| Failure(format!("no maximal lift: {e}")))?;
    let e: &EffortLift = &found.lift;
    match a.output.format {
        TableFormat::Json => {
            let mut v = effort_json(&effort, e);
            v["bar_half_mass_kg"] = json!(found.bar_half_mass_kg);
            v["fails_from_kg"] = json!(found.fails_from_kg);
            v["mean_velocity_mps"] = json!(e.lift.mean_velocity_mps());
            out!(o, "{v}");
        }
        TableFormat::Csv => {
            out!(
                o,
                "# bar_half_mass_kg: {}, fails_from_kg: {}, mean_velocity_mps: {}",
                found.bar_half_mass_kg,
                found.fails_from_kg,
                e.lift
                    .mean_velocity_mps()
                    .map_or_else(|| "null".into(), |v| v.to_string())
            );
            print_csv(&effort, e, o);
        }
    }
    Ok(())
}
