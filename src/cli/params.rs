//! `liftchain params`: the model's parameters for a scenario, overrides applied.

use serde_json::json;

use super::args::{Format, ScenarioArgs};
use super::{Failure, out};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[arg(long, value_enum, default_value = "json")]
    format: Format,
}

/// Runs `liftchain params`, its output into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    let Format::Json = a.format;
    let (s, p) = a.scenario.resolve()?;
    let out = json!({
        "l1": p.l1, "l2": p.l2, "lc1": p.lc1, "lc2": p.lc2,
        "m1": p.m1, "m2": p.m2, "i1": p.i1, "i2": p.i2,
        "M": s.bar_half_mass_kg, "g": p.g, "d": p.d, "theta1_0": s.theta1_0_rad,
    });
    out!(o, "{out}");
    Ok(())
}
