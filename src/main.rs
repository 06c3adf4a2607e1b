//! The `liftchain` command line.

use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use liftchain::exact::Lift;
use liftchain::models::two_link_press as press;
use liftchain::parameters::{self, Scenario, Subject};
use serde_json::json;

/// Planar link-chain models of the bench and overhead press.
#[derive(Parser)]
#[command(name = "liftchain", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Which scenario, and the values that override it.
#[derive(clap::Args)]
struct ScenarioArgs {
    /// The article's scenario: bench-press or overhead-press.
    #[arg(long)]
    scenario: String,
    /// Override the track's distance from the shoulder (m).
    #[arg(long = "d", allow_negative_numbers = true)]
    d_m: Option<f64>,
    /// Override the upper arm's start angle (degrees from +x).
    #[arg(long = "theta1-0-deg", allow_negative_numbers = true)]
    theta1_0_deg: Option<f64>,
    /// Override half the loaded bar's mass (kg).
    #[arg(long = "bar-half-mass-kg", allow_negative_numbers = true)]
    bar_half_mass_kg: Option<f64>,
    /// Override the subject's body mass (kg) that the segment table scales.
    #[arg(long = "body-mass-kg", allow_negative_numbers = true)]
    body_mass_kg: Option<f64>,
    /// Override the subject's stature (m).
    #[arg(long = "stature-m", allow_negative_numbers = true)]
    stature_m: Option<f64>,
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Json,
}

#[derive(Clone, Copy, ValueEnum)]
enum Kind {
    /// The least τ1 with which the bar reaches full extension.
    Failure,
    /// The least τ1 above which the bar velocity rises with height all the way to its peak.
    Sticking,
}

#[derive(Subcommand)]
enum Command {
    /// Reproduce the article's figures and numbers into a report (not built yet).
    Paper {
        /// Where the figures and the report go.
        #[arg(long, default_value = "out/paper")]
        out: std::path::PathBuf,
    },
    /// The model's parameters for a scenario (SI units, radians; link 2 includes M).
    Params {
        #[command(flatten)]
        scenario: ScenarioArgs,
        #[arg(long, value_enum, default_value = "json")]
        format: Format,
    },
    /// A torque threshold for a fixed elbow-to-shoulder torque ratio, from the exact
    /// work–energy route (τ1 in units of Mg, M half the loaded bar).
    Threshold {
        #[command(flatten)]
        scenario: ScenarioArgs,
        /// τ2 = K·τ1 (K = −0.5 is the article's τ2 = −τ1/2).
        #[arg(long = "tau2-ratio", allow_negative_numbers = true)]
        tau2_ratio: f64,
        #[arg(long, value_enum)]
        kind: Kind,
        #[arg(long, value_enum, default_value = "json")]
        format: Format,
    },
}

/// A run-time mistake: the message names the value and what to write instead; exit code 2.
struct Failure(String);

fn finite(name: &str, v: Option<f64>) -> Result<Option<f64>, Failure> {
    match v {
        Some(x) if !x.is_finite() => Err(Failure(format!(
            "--{name} must be a finite number, not {x}"
        ))),
        other => Ok(other),
    }
}

impl ScenarioArgs {
    fn resolve(&self) -> Result<(Scenario, press::Params), Failure> {
        let mut s = parameters::scenario(&self.scenario).map_err(Failure)?;
        if let Some(d) = finite("d", self.d_m)? {
            s.d_m = d;
        }
        if let Some(a) = finite("theta1-0-deg", self.theta1_0_deg)? {
            s.theta1_0_rad = a.to_radians();
        }
        if let Some(m) = finite("bar-half-mass-kg", self.bar_half_mass_kg)? {
            s.bar_half_mass_kg = m;
        }
        let mut subject: Subject = parameters::SUBJECT;
        if let Some(m) = finite("body-mass-kg", self.body_mass_kg)? {
            subject.body_mass_kg = m;
        }
        if let Some(h) = finite("stature-m", self.stature_m)? {
            subject.stature_m = h;
        }
        let p = parameters::press_params(&s, &subject).map_err(Failure)?;
        // The start must be on the track and short of full extension.
        press::dependent_angle(&p, s.theta1_0_rad).map_err(|e| {
            Failure(format!(
                "--theta1-0-deg {:.3}: {e}; choose a start the track can take",
                s.theta1_0_rad.to_degrees()
            ))
        })?;
        let end = press::end_angle(&p).map_err(|e| Failure(e.to_string()))?;
        if s.theta1_0_rad >= end {
            return Err(Failure(format!(
                "--theta1-0-deg {:.3} is at or past full extension ({:.3}°); start below it",
                s.theta1_0_rad.to_degrees(),
                end.to_degrees()
            )));
        }
        Ok((s, p))
    }
}

fn run(command: Command) -> Result<(), Failure> {
    match command {
        Command::Paper { out } => Err(Failure(format!(
            "liftchain paper: not built yet (would write to {}): the simulation runtime and the report are still to come",
            out.display()
        ))),
        Command::Params {
            scenario,
            format: Format::Json,
        } => {
            let (s, p) = scenario.resolve()?;
            let out = json!({
                "l1": p.l1, "l2": p.l2, "lc1": p.lc1, "lc2": p.lc2,
                "m1": p.m1, "m2": p.m2, "i1": p.i1, "i2": p.i2,
                "M": s.bar_half_mass_kg, "g": p.g, "d": p.d, "theta1_0": s.theta1_0_rad,
            });
            println!("{out}");
            Ok(())
        }
        Command::Threshold {
            scenario,
            tau2_ratio,
            kind,
            format: Format::Json,
        } => {
            let k = finite("tau2-ratio", Some(tau2_ratio))?.unwrap_or(0.0);
            let (s, p) = scenario.resolve()?;
            let mg = s.bar_half_mass_kg * p.g;
            if mg.is_nan() || mg <= 0.0 {
                return Err(Failure(
                    "torques are in units of Mg: --bar-half-mass-kg must be positive".into(),
                ));
            }
            let lift = Lift::<press::Model>::new(&p, s.theta1_0_rad)
                .map_err(|e| Failure(e.to_string()))?;
            let tau = match kind {
                Kind::Failure => lift.failure_threshold(k),
                Kind::Sticking => lift.sticking_threshold(k, 1e-7 * mg),
            }
            .map_err(|e| Failure(format!("no threshold for --tau2-ratio {k}: {e}")))?;
            println!("{}", json!({ "tau1_over_mg": tau / mg }));
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    match run(Cli::parse().command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}
