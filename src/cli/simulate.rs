//! `liftchain simulate`: one lift from rest, with constant torques or a full-effort law; its
//! outcome, located velocity extrema, phases and samples. `ModelArgs` is the model lift
//! `compare` runs too.

use liftchain::actuation::{Constant, TORQUE_RATIO};
use liftchain::app::simulation_failure;
use liftchain::effort::{Effort, EffortLift, LawKind};
use liftchain::models::two_link_press as press;
use liftchain::params::short;
use liftchain::simulate::{self, Lift, Options, SimulationError};

use super::args::{
    ElbowTorque, LawArgs, LiftOutput, ScenarioArgs, TORQUE_MG, TableFormat, all_finite, weight,
    within,
};
use super::lift_out::{effort_json, law_name, lift_csv, lift_json, print_csv};
use super::{Failure, out};

/// The scenario and the torques or the full-effort law of a model lift.
#[derive(clap::Args)]
pub struct ModelArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// The shoulder torque τ1 / (M g), with --tau2-ratio or --tau2-over-mg: constant torques.
    #[arg(long = "tau1-over-mg", allow_hyphen_values = true)]
    tau1_over_mg: Option<f64>,
    #[command(flatten)]
    elbow: ElbowTorque,
    #[command(flatten)]
    law: LawArgs,
}

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    output: LiftOutput,
}

/// A model lift: with the constant torques given (N·m), or at full effort.
pub enum ModelLift {
    Constant {
        lift: Lift,
        tau1_nm: f64,
        tau2_nm: f64,
    },
    Effort {
        effort: Effort,
        lift: Box<EffortLift>,
    },
}

impl ModelLift {
    pub fn lift(&self) -> &Lift {
        match self {
            ModelLift::Constant { lift, .. } => lift,
            ModelLift::Effort { lift, .. } => &lift.lift,
        }
    }
}

impl ModelArgs {
    /// The torques given by flags, if any, as (τ1, τ2) in N·m.
    fn given_torques(&self, mg: f64) -> Result<Option<(f64, f64)>, Failure> {
        let elbow_given = self.elbow.tau2_ratio.is_some() || self.elbow.tau2_over_mg.is_some();
        let Some(t1) = self.tau1_over_mg else {
            if elbow_given {
                return Err(Failure(
                    "--tau2-ratio and --tau2-over-mg go with --tau1-over-mg: give all the constant torques or none".into(),
                ));
            }
            return Ok(None);
        };
        let tau1 = within("tau1-over-mg", t1, TORQUE_MG, "τ1 / (M g)")? * mg;
        let tau2 = match (self.elbow.tau2_ratio, self.elbow.tau2_over_mg) {
            (Some(k), _) => within("tau2-ratio", k, TORQUE_RATIO, "the torque ratio K")? * tau1,
            (None, Some(t2)) => within("tau2-over-mg", t2, TORQUE_MG, "τ2 / (M g)")? * mg,
            (None, None) => {
                return Err(Failure(
                    "--tau1-over-mg needs the elbow's torque too: --tau2-ratio K or --tau2-over-mg X"
                        .into(),
                ));
            }
        };
        Ok(Some((tau1, tau2)))
    }

    /// The lift the flags describe, from rest.
    pub fn lift(&self, options: &Options) -> Result<ModelLift, Failure> {
        let (s, p) = self.scenario.resolve()?;
        let mg = weight(&s, &p)?;
        let torques_given = self.tau1_over_mg.is_some()
            || self.elbow.tau2_ratio.is_some()
            || self.elbow.tau2_over_mg.is_some();
        if let Some(law) = self.law.law.filter(|&l| l != LawKind::Constant) {
            if torques_given {
                let name = law_name(law);
                return Err(Failure(format!(
                    "--law {name} sets the torques itself: drop --tau1-over-mg and the elbow's torque"
                )));
            }
        }
        let law = match (self.law.law, self.given_torques(mg)?) {
            (None, None) if self.law.any_given() => {
                return Err(Failure(
                    "--activation, --activation-dynamics, the strength factors and --capacity-file go with a full-effort law: give --law capacity, constant, hill or hill-elastic".into(),
                ));
            }
            (None, None) => {
                return Err(Failure(
                    "give the torques (--tau1-over-mg with --tau2-ratio or --tau2-over-mg) or a full-effort law (--law capacity, hill or hill-elastic, or --law constant for the start's capacity held)".into(),
                ));
            }
            (_, Some(_)) if self.law.any_given() => {
                return Err(Failure(
                    "--activation, --activation-dynamics, the strength factors and --capacity-file set a full-effort law; with torques given they do not apply".into(),
                ));
            }
            (_, Some((tau1_nm, tau2_nm))) => {
                let lift = constant(&p, s.theta1_0_rad, (tau1_nm, tau2_nm), options)?;
                return Ok(ModelLift::Constant {
                    lift,
                    tau1_nm,
                    tau2_nm,
                });
            }
            (Some(law), None) => law,
        };
        let effort = self.law.effort(self.scenario.press(), law)?;
        let lift = effort.lift(&s, &p, options).map_err(|e| match e {
            // A law that does not apply to this press is a usage mistake, said as such.
            liftchain::effort::EffortError::Law(why) => Failure(why),
            other => Failure(format!("the lift cannot be simulated: {other}")),
        })?;
        Ok(ModelLift::Effort {
            effort,
            lift: Box::new(lift),
        })
    }
}

/// Runs `liftchain simulate`, its output into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    match (a.model.lift(&a.output.options())?, a.output.format) {
        (
            ModelLift::Constant {
                lift,
                tau1_nm,
                tau2_nm,
            },
            TableFormat::Json,
        ) => {
            let mut v = lift_json(&lift);
            v["tau1_nm"] = tau1_nm.into();
            v["tau2_nm"] = tau2_nm.into();
            out!(o, "{v}");
        }
        (ModelLift::Constant { lift, .. }, TableFormat::Csv) => lift_csv(&lift, o),
        (ModelLift::Effort { effort, lift }, TableFormat::Json) => {
            out!(o, "{}", effort_json(&effort, &lift))
        }
        (ModelLift::Effort { effort, lift }, TableFormat::Csv) => print_csv(&effort, &lift, o),
    }
    Ok(())
}

/// The lift with the given constant torques (N·m).
pub fn constant(
    p: &press::Params,
    theta0: f64,
    (tau1, tau2): (f64, f64),
    options: &Options,
) -> Result<Lift, Failure> {
    let lift =
        simulate::simulate::<press::Model, _>(p, theta0, &Constant(vec![tau1, tau2]), options)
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
    Ok(lift)
}
