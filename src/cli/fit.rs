//! `liftchain fit`: the constant torques (τ1 in units of Mg and τ2 = k τ1) that best explain
//! a measured rep, by least squares on the bar's velocity against its height
//! (`liftchain::fit`), with their standard errors; written to a JSON file `compare --fit`
//! reads.

use std::path::PathBuf;

use liftchain::actuation::{Activation, Constant};
use liftchain::capacity::Press;
use liftchain::effort::{Effort, EffortError, LawKind, max_lift};
use liftchain::fit::{CapacityFit, FITTED_RANGE, Fit, fit_capacity, fit_constant};
use liftchain::models::two_link_press::{Model, Params};
use liftchain::params::{Overrides, Scenario};
use liftchain::simulate::{Lift, Options, simulate};
use liftchain::trace::read_trace;
use serde::{Deserialize, Serialize};

use super::args::{ScenarioArgs, finite, weight};
use super::trace::{TraceArgs, pick_one};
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

impl FitFile {
    /// A fit file `liftchain fit` wrote, or what is wrong with it.
    pub fn read(path: &std::path::Path) -> Result<FitFile, Failure> {
        let text = liftchain::files::read_input(path, "the fit file")?;
        serde_json::from_str(&text).map_err(|e| {
            Failure(format!(
                "{}: not a fit file of `liftchain fit`: {e}",
                path.display()
            ))
        })
    }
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
    let rep = pick_one(&trace.reps, a.rep)?;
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
        axis: format!(
            "bar velocity against the bar's height above the start, the first {} % of the model's rise",
            100.0 * FITTED_RANGE.1
        ),
        constant,
        capacity,
    };
    let json = serde_json::to_string_pretty(&file)?;
    liftchain::files::write_text(&a.out, &json)
        .map_err(|e| Failure(format!("cannot write {}: {e}", a.out.display())))?;
    out!(o, "{json}");
    Ok(())
}

/// A lifter as fitted, with factors on each joint's strength: the lift at a scenario.
pub struct Lifter<'a> {
    pub fit: &'a FitFile,
    pub scale: [f64; 2],
}

/// What drives a fitted lifter: constant torques (N·m) or a full-effort law.
enum LifterLaw {
    Torques(f64, f64),
    Effort(Box<Effort>),
}

impl Lifter<'_> {
    /// The fitted law, with the strength factors.
    fn law(&self) -> Result<LifterLaw, Failure> {
        match self.fit.law {
            FitLaw::Constant => {
                let c = self
                    .fit
                    .constant
                    .as_ref()
                    .ok_or_else(|| Failure("the fit file has no constant fit".into()))?;
                // The fitted torques in N·m: a lifter's strength, whatever the load.
                Ok(LifterLaw::Torques(
                    self.scale[0] * c.tau1_nm,
                    self.scale[1] * c.tau2_nm,
                ))
            }
            FitLaw::Capacity => {
                let c = self
                    .fit
                    .capacity
                    .as_ref()
                    .ok_or_else(|| Failure("the fit file has no capacity fit".into()))?;
                Ok(LifterLaw::Effort(Box::new(Effort {
                    press: Press::of_scenario(&self.fit.scenario).ok_or_else(|| {
                        Failure(format!(
                            "the fit file's scenario `{}` is not a press",
                            self.fit.scenario
                        ))
                    })?,
                    law: LawKind::Capacity,
                    activation: Activation::FromRest {
                        level: 1.0,
                        tau_s: c.activation_time_constant_s,
                    },
                    strength: [
                        self.scale[0] * c.shoulder_strength,
                        self.scale[1] * c.elbow_strength,
                    ],
                    rows: None,
                })))
            }
        }
    }

    pub fn lift(&self, s: &Scenario, p: &Params, options: &Options) -> Result<Lift, Failure> {
        match self.law()? {
            LifterLaw::Torques(tau1, tau2) => {
                super::simulate::constant(p, s.theta1_0_rad, (tau1, tau2), options)
            }
            LifterLaw::Effort(effort) => effort
                .lift(s, p, options)
                .map(|e| e.lift)
                .map_err(|e| Failure(format!("the lift cannot be simulated: {e}"))),
        }
    }

    /// The heaviest whole bar (kg, twice the half bar) this lifter completes, or why none.
    pub fn one_rm_kg(
        &self,
        base: &Scenario,
        overrides: &Overrides,
        options: &Options,
    ) -> Result<f64, String> {
        let law = self.law().map_err(|Failure(m)| m)?;
        // The simulators' own errors, so that the search sees a lift too long to complete.
        max_lift(base, overrides, |s, p| -> Result<Lift, EffortError> {
            Ok(match &law {
                LifterLaw::Torques(tau1, tau2) => {
                    simulate::<Model, _>(p, s.theta1_0_rad, &Constant(vec![*tau1, *tau2]), options)?
                }
                LifterLaw::Effort(effort) => effort.lift(s, p, options)?.lift,
            })
        })
        .map(|m| 2.0 * m.bar_half_mass_kg)
        .map_err(|e| e.to_string())
    }
}
