//! `liftchain fit`: the constant torques (τ1 in units of Mg and τ2 = k τ1) that best explain
//! a measured rep, by least squares on the bar's velocity against its height
//! (`liftchain::fit`), with their standard errors; written to a JSON file `compare --fit`
//! reads.

use std::path::PathBuf;

use liftchain::fit::{CapacityFit, Fit, fit_capacity, fit_constant};
use liftchain::params::Overrides;
use liftchain::trace::read_trace;
use serde::{Deserialize, Serialize};

use super::args::{ScenarioArgs, finite, weight};
use super::trace::{TraceArgs, pick};
use super::{Failure, out};

#[derive(clap::Args)]
pub struct Args {
    /// The measured trace (see `liftchain trace`).
    #[arg(long, value_name = "FILE.csv")]
    trace: PathBuf,
    #[command(flatten)]
    read: TraceArgs,
    /// The rep to fit (default: the first).
    #[arg(long)]
    rep: Option<i64>,
    /// The loaded bar's whole mass (kg); each hand carries half.
    #[arg(long, allow_hyphen_values = true)]
    load_kg: f64,
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// What to fit: the constant torques τ1/(M g) and k, or the capacity law's strength
    /// factors and activation time constant.
    #[arg(long, value_enum, default_value = "constant")]
    law: FitLaw,
    /// Where to write the fit (JSON).
    #[arg(long, value_name = "fit.json")]
    out: PathBuf,
}

/// The laws `fit` fits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FitLaw {
    Constant,
    Capacity,
}

/// The file `fit` writes and `compare --fit` reads: the scenario and its overrides as fitted,
/// the law, and its fit.
#[derive(Debug, Serialize, Deserialize)]
pub struct FitFile {
    pub scenario: String,
    pub overrides: Overrides,
    pub law: FitLaw,
    pub rep: i64,
    pub axis: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub constant: Option<Fit>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub capacity: Option<CapacityFit>,
}

/// Runs `liftchain fit`, the fit into `o` and the file.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    let load = finite("load-kg", a.load_kg)?;
    let (base, mut overrides) = a.scenario.inputs()?;
    if overrides.bar_half_mass_kg.is_some() {
        return Err(Failure(
            "the load is --load-kg (the whole bar): leave --bar-half-mass-kg out of the flags and the --params file".into(),
        ));
    }
    overrides.bar_half_mass_kg = Some(load / 2.0);
    let (s, p) = overrides
        .apply(&base)
        .map_err(|e| Failure(format!("--load-kg {load} (half at each hand): {e}")))?;
    let trace = read_trace(&a.trace, &a.read.options()?)?;
    let rep = pick(&trace.reps, Some(a.rep.unwrap_or(trace.reps[0].number)))?[0];
    let no_fit = |e: liftchain::fit::FitError| Failure(format!("no fit: {e}"));
    let (constant, capacity) = match a.law {
        FitLaw::Constant => (
            Some(
                fit_constant(&p, s.theta1_0_rad, weight(&s, &p)?, &rep.concentric)
                    .map_err(no_fit)?,
            ),
            None,
        ),
        FitLaw::Capacity => (
            None,
            Some(fit_capacity(&s, &p, a.scenario.press(), &rep.concentric).map_err(no_fit)?),
        ),
    };
    let file = FitFile {
        scenario: a.scenario.name().to_string(),
        overrides,
        law: a.law,
        rep: rep.number,
        axis: "bar velocity against the bar's height above the start, the first 95 % of the model's rise".into(),
        constant,
        capacity,
    };
    let json = serde_json::to_string_pretty(&file)?;
    liftchain::files::write_text(&a.out, &json)
        .map_err(|e| Failure(format!("cannot write {}: {e}", a.out.display())))?;
    out!(o, "{json}");
    Ok(())
}
