//! `liftchain statics`: the equilibrium torques against the bar's height.

use liftchain::analysis::statics::curve;
use liftchain::models::two_link_press as press;
use serde_json::json;

use super::args::{Ratio, ScenarioArgs, TableFormat, all_finite, weight};
use super::{Failure, out};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    ratio: Ratio,
    /// How many points.
    #[arg(long, default_value_t = 101)]
    points: usize,
    #[arg(long, value_enum, default_value = "json")]
    format: TableFormat,
}

/// Runs `liftchain statics`, its output into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    let k = a.ratio.k()?;
    let points = a.points;
    if !(2..=100_000).contains(&points) {
        return Err(Failure(format!(
            "--points {points}: give between 2 and 100000"
        )));
    }
    let (s, p) = a.scenario.resolve()?;
    let mg = weight(&s, &p)?;
    let curve = curve::<press::Model>(&p, s.theta1_0_rad, k, points)?;
    for c in &curve {
        all_finite(&[
            ("τ1,eq / (M g)", c.tau1 / mg),
            ("τ2,eq / (M g)", c.tau2 / mg),
            ("τ2,eq with τ1 = 0, / (M g)", c.tau2_alone / mg),
            ("the bar height", c.y),
        ])?;
    }
    match a.format {
        TableFormat::Json => {
            let rows: Vec<_> = curve
                .iter()
                .map(|c| {
                    json!({
                        "y_m": c.y, "theta1_rad": c.theta,
                        "tau1_eq_over_mg": c.tau1 / mg, "tau2_eq_over_mg": c.tau2 / mg,
                        "tau2_alone_over_mg": c.tau2_alone / mg,
                    })
                })
                .collect();
            out!(o, "{}", serde_json::Value::Array(rows));
        }
        TableFormat::Csv => {
            out!(
                o,
                "y_m,theta1_rad,tau1_eq_over_mg,tau2_eq_over_mg,tau2_alone_over_mg"
            );
            for c in &curve {
                out!(
                    o,
                    "{},{},{},{},{}",
                    c.y,
                    c.theta,
                    c.tau1 / mg,
                    c.tau2 / mg,
                    c.tau2_alone / mg
                );
            }
        }
    }
    Ok(())
}
