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
enum TableFormat {
    Json,
    Csv,
}

#[derive(Clone, Copy, ValueEnum)]
enum EquationFormat {
    Text,
    Latex,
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
    /// The critical grip d* for a torque ratio: below it τ1,eq has a local maximum on the
    /// way up (searched between 5 cm and 50 cm).
    CriticalGrip {
        #[command(flatten)]
        scenario: ScenarioArgs,
        /// τ2 = K·τ1.
        #[arg(long = "tau2-ratio", allow_negative_numbers = true)]
        tau2_ratio: f64,
        #[arg(long, value_enum, default_value = "json")]
        format: Format,
    },
    /// The equilibrium torques (in units of Mg) against the bar's height, from the start to
    /// full extension: τ1,eq and τ2,eq = K·τ1,eq, and τ2,eq with τ1 = 0.
    Statics {
        #[command(flatten)]
        scenario: ScenarioArgs,
        /// τ2 = K·τ1.
        #[arg(long = "tau2-ratio", allow_negative_numbers = true)]
        tau2_ratio: f64,
        /// How many points.
        #[arg(long, default_value_t = 101)]
        points: usize,
        #[arg(long, value_enum, default_value = "json")]
        format: TableFormat,
    },
    /// The equations at one state: the dependent angle and its rates, the bar height, the
    /// reaction (9), τ1 from (18), the static τ1 (19) and the joint reactions (SI units).
    Eval {
        #[command(flatten)]
        scenario: ScenarioArgs,
        #[arg(long = "theta1-rad", allow_negative_numbers = true)]
        theta1_rad: f64,
        #[arg(long = "omega1-rad-s", allow_negative_numbers = true)]
        omega1_rad_s: f64,
        #[arg(long = "alpha1-rad-s2", allow_negative_numbers = true)]
        alpha1_rad_s2: f64,
        #[arg(long = "tau2-nm", allow_negative_numbers = true)]
        tau2_nm: f64,
        #[arg(long, value_enum, default_value = "json")]
        format: Format,
    },
    /// The derived equations of a model, for audits.
    Equations {
        /// The model (the only one shipped: two_link_press).
        #[arg(long, default_value = "two_link_press")]
        model: String,
        #[arg(long, value_enum, default_value = "text")]
        format: EquationFormat,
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
    fn subject(&self) -> Result<Subject, Failure> {
        let mut subject: Subject = parameters::SUBJECT;
        if let Some(m) = finite("body-mass-kg", self.body_mass_kg)? {
            subject.body_mass_kg = m;
        }
        if let Some(h) = finite("stature-m", self.stature_m)? {
            subject.stature_m = h;
        }
        Ok(subject)
    }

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
        let p = parameters::press_params(&s, &self.subject()?).map_err(Failure)?;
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

/// Mg (N), the unit torques are reported in; it must be positive to divide by.
fn weight(s: &Scenario, p: &press::Params) -> Result<f64, Failure> {
    let mg = s.bar_half_mass_kg * p.g;
    if mg.is_nan() || mg <= 0.0 {
        return Err(Failure(
            "torques are in units of Mg: --bar-half-mass-kg must be positive".into(),
        ));
    }
    Ok(mg)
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
            let mg = weight(&s, &p)?;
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
        Command::CriticalGrip {
            scenario,
            tau2_ratio,
            format: Format::Json,
        } => {
            let k = finite("tau2-ratio", Some(tau2_ratio))?.unwrap_or(0.0);
            let (s, _) = scenario.resolve()?;
            let subject = scenario.subject()?;
            let at_d = |d: f64| parameters::press_params(&Scenario { d_m: d, ..s }, &subject);
            let d = liftchain::statics::critical_grip::<press::Model>(
                at_d,
                s.theta1_0_rad,
                k,
                (0.05, 0.5),
            )
            .map_err(Failure)?;
            println!("{}", json!({ "d_star_m": d }));
            Ok(())
        }
        Command::Statics {
            scenario,
            tau2_ratio,
            points,
            format,
        } => {
            let k = finite("tau2-ratio", Some(tau2_ratio))?.unwrap_or(0.0);
            if !(2..=100_000).contains(&points) {
                return Err(Failure(format!(
                    "--points {points}: give between 2 and 100000"
                )));
            }
            let (s, p) = scenario.resolve()?;
            let mg = weight(&s, &p)?;
            let curve = liftchain::statics::curve::<press::Model>(&p, s.theta1_0_rad, k, points)
                .map_err(|e| Failure(e.to_string()))?;
            match format {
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
                    println!("{}", serde_json::Value::Array(rows));
                }
                TableFormat::Csv => {
                    println!("y_m,theta1_rad,tau1_eq_over_mg,tau2_eq_over_mg,tau2_alone_over_mg");
                    for c in &curve {
                        println!(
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
        Command::Eval {
            scenario,
            theta1_rad,
            omega1_rad_s,
            alpha1_rad_s2,
            tau2_nm,
            format: Format::Json,
        } => {
            for (name, v) in [
                ("theta1-rad", theta1_rad),
                ("omega1-rad-s", omega1_rad_s),
                ("alpha1-rad-s2", alpha1_rad_s2),
                ("tau2-nm", tau2_nm),
            ] {
                finite(name, Some(v))?;
            }
            let (_, p) = scenario.resolve()?;
            let (q, qd) = press::consistent_state(&p, theta1_rad, omega1_rad_s)
                .map_err(|e| Failure(format!("--theta1-rad {theta1_rad}: {e}")))?;
            let qdd = press::consistent_accelerations(&p, &q, &qd, alpha1_rad_s2);
            let given = press::Inputs {
                tau1: 0.0,
                tau2: tau2_nm,
            };
            let tau1 = press::inverse_dynamics(&p, &q, &qd, &qdd, &given);
            let rx = press::reaction(&p, &q, &qd, &qdd, &given);
            let u = press::Inputs {
                tau1,
                tau2: tau2_nm,
            };
            let phi = press::joint_reactions(&p, &q, &qd, &qdd, &u, &press::Reactions::new(rx));
            let y = press::endpoint(&p, theta1_rad)
                .map_err(|e| Failure(e.to_string()))?
                .y;
            let tau1_eq = press::static_torque(&p, &q, &given);
            let values = [
                q[1], qd[1], qdd[1], y, rx, tau1, tau1_eq, phi[1].x, phi[1].y, phi[0].x, phi[0].y,
            ];
            if !values.iter().all(|v| v.is_finite()) {
                return Err(Failure(format!(
                    "the state at --theta1-rad {theta1_rad} is singular (sin θ2 = 0); choose another"
                )));
            }
            let out = json!({
                "theta2": q[1], "omega2": qd[1], "alpha2": qdd[1], "y_p": y, "rx": rx, "tau1": tau1,
                "tau1_eq": tau1_eq,
                "phi21": [phi[1].x, phi[1].y], "phi10": [phi[0].x, phi[0].y],
            });
            println!("{out}");
            Ok(())
        }
        Command::Equations { model, format } => {
            if model != "two_link_press" {
                return Err(Failure(format!(
                    "unknown model `{model}`; the shipped model is `two_link_press`"
                )));
            }
            for e in press::EQUATIONS {
                let number = e.article.map_or(String::new(), |a| format!("{a} "));
                let body = match format {
                    EquationFormat::Text => e.text,
                    EquationFormat::Latex => e.latex,
                };
                println!("{number}{}: {body}", e.name);
            }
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
