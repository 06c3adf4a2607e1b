//! The `liftchain` command line.

use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use liftchain::exact::Lift;
use liftchain::models::two_link_press as press;
use liftchain::parameters::{self, Overrides, Scenario};
use liftchain::simulate::{self, Constant, Options, Sample};
use serde_json::json;

/// Planar link-chain models of the bench and overhead press.
#[derive(Parser)]
#[command(name = "liftchain", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Which scenario, and the values that override it: flags over the file over the scenario.
#[derive(clap::Args)]
struct ScenarioArgs {
    /// The article's scenario: bench-press or overhead-press.
    #[arg(long)]
    scenario: String,
    /// A TOML file of values to override (keys as the flags, with `_` for `-`).
    #[arg(long = "params", value_name = "FILE.toml")]
    params_file: Option<std::path::PathBuf>,
    #[command(flatten)]
    overrides: Overrides,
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

/// The elbow torque: a ratio of τ1 or its own value.
#[derive(clap::Args)]
#[group(required = true, multiple = false)]
struct ElbowTorque {
    /// τ2 = K·τ1 (K = −0.5 is the article's τ2 = −τ1/2; negative is an elbow extensor).
    #[arg(long = "tau2-ratio", allow_negative_numbers = true)]
    tau2_ratio: Option<f64>,
    /// τ2 / (M g), on its own.
    #[arg(long = "tau2-over-mg", allow_negative_numbers = true)]
    tau2_over_mg: Option<f64>,
}

/// An instant of a lift as the command reports it.
#[derive(serde::Serialize)]
struct BarPoint {
    t_s: f64,
    y_m: f64,
    v_mps: f64,
}

impl From<Sample> for BarPoint {
    fn from(s: Sample) -> BarPoint {
        BarPoint {
            t_s: s.t_s,
            y_m: s.y_m,
            v_mps: s.v_mps,
        }
    }
}

#[derive(Subcommand)]
enum Command {
    /// Reproduce the article's figures (SVG and PNG) and numbers into report.md and
    /// report.json, each number beside the article's with its tolerance.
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
    /// Simulate one lift from rest with constant torques: τ1 in units of Mg, τ2 = K·τ1 or
    /// given in units of Mg; the lift's outcome, located velocity extrema and samples.
    Simulate {
        #[command(flatten)]
        scenario: ScenarioArgs,
        /// The shoulder torque τ1 / (M g).
        #[arg(long = "tau1-over-mg", allow_negative_numbers = true)]
        tau1_over_mg: f64,
        #[command(flatten)]
        elbow: ElbowTorque,
        /// The spacing of the samples (s).
        #[arg(long = "sample-dt-s", default_value_t = 0.005)]
        sample_dt_s: f64,
        #[arg(long, value_enum, default_value = "json")]
        format: TableFormat,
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

fn finite(name: &str, v: f64) -> Result<f64, Failure> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Failure(format!(
            "--{name} must be a finite number, not {v}"
        )))
    }
}

impl ScenarioArgs {
    /// The scenario and the overrides from the file and the flags, merged.
    fn inputs(&self) -> Result<(Scenario, Overrides), Failure> {
        let base = parameters::scenario(&self.scenario).map_err(Failure)?;
        let file = match &self.params_file {
            Some(path) => Overrides::from_toml_file(path).map_err(Failure)?,
            None => Overrides::default(),
        };
        Ok((base, self.overrides.or(file)))
    }

    fn resolve(&self) -> Result<(Scenario, press::Params), Failure> {
        let (base, overrides) = self.inputs()?;
        overrides.apply(&base).map_err(Failure)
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

/// Appends a line to the command's output, which `main` writes once at the end.
macro_rules! out {
    ($o:ident, $($t:tt)*) => {{
        use std::fmt::Write as _;
        let _ = writeln!($o, $($t)*);
    }};
}

fn run(command: Command, o: &mut String) -> Result<(), Failure> {
    match command {
        Command::Paper { out } => {
            let started = std::time::Instant::now();
            let report = liftchain::paper::run(&out).map_err(Failure)?;
            let judged: Vec<bool> = report.rows.iter().filter_map(|r| r.within).collect();
            let inside = judged.iter().filter(|w| **w).count();
            let pngs = report
                .figures
                .iter()
                .filter(|f| f.extension().is_some_and(|e| e == "png"))
                .count();
            out!(
                o,
                "wrote {pngs} figures (SVG and PNG), report.md and report.json to {} in {:.1} s",
                out.display(),
                started.elapsed().as_secs_f64()
            );
            out!(
                o,
                "{inside} of {} judged rows inside the article's tolerance or holding; {} rows not judged",
                judged.len(),
                report.rows.len() - judged.len()
            );
            for r in report.rows.iter().filter(|r| r.within == Some(false)) {
                out!(o, "  outside: {} ({})", r.quantity, r.note);
            }
            Ok(())
        }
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
            out!(o, "{out}");
            Ok(())
        }
        Command::Simulate {
            scenario,
            tau1_over_mg,
            elbow,
            sample_dt_s,
            format,
        } => {
            let tau1_over_mg = finite("tau1-over-mg", tau1_over_mg)?;
            let options = Options {
                sample_dt_s,
                ..Options::default()
            };
            options.check().map_err(|e| match e {
                simulate::SimulationError::BadOption {
                    name,
                    value,
                    requirement,
                } => Failure(format!(
                    "--{} {value}: {requirement}",
                    name.replace('_', "-")
                )),
                other => Failure(other.to_string()),
            })?;
            let (s, p) = scenario.resolve()?;
            let mg = weight(&s, &p)?;
            let tau1 = tau1_over_mg * mg;
            // clap requires exactly one of the two.
            let tau2 = match elbow.tau2_ratio {
                Some(k) => finite("tau2-ratio", k)? * tau1,
                None => finite("tau2-over-mg", elbow.tau2_over_mg.unwrap_or(f64::NAN))? * mg,
            };
            let lift = simulate::simulate::<press::Model, _>(
                &p,
                s.theta1_0_rad,
                &Constant(vec![tau1, tau2]),
                &options,
            )
            .map_err(|e| Failure(format!("the lift cannot be simulated: {e}")))?;
            match format {
                TableFormat::Json => {
                    let phases = liftchain::phases::phases(&lift).map(|phases| {
                        phases
                            .iter()
                            .map(|ph| {
                                json!({
                                    "name": ph.name,
                                    "start": BarPoint::from(ph.start),
                                    "end": BarPoint::from(ph.end),
                                    "duration_s": ph.duration_s(),
                                    "rise_m": ph.rise_m(),
                                })
                            })
                            .collect::<Vec<_>>()
                    });
                    let out = json!({
                        "completed": lift.completed(),
                        "outcome": lift.outcome.as_str(),
                        "duration_s": lift.duration_s(),
                        "tau1_nm": tau1,
                        "tau2_nm": tau2,
                        "first_peak": lift.first_peak().map(BarPoint::from),
                        "sticking_min": lift.sticking_min().map(BarPoint::from),
                        "final_peak": lift.final_peak().map(BarPoint::from),
                        "end": BarPoint::from(lift.end),
                        "phases": phases,
                        "samples": lift.samples.iter().copied().map(BarPoint::from).collect::<Vec<_>>(),
                    });
                    out!(o, "{out}");
                }
                TableFormat::Csv => {
                    out!(o, "t_s,y_m,v_mps");
                    for x in &lift.samples {
                        out!(o, "{},{},{}", x.t_s, x.y_m, x.v_mps);
                    }
                }
            }
            Ok(())
        }
        Command::Threshold {
            scenario,
            tau2_ratio,
            kind,
            format: Format::Json,
        } => {
            let k = finite("tau2-ratio", tau2_ratio)?;
            let (s, p) = scenario.resolve()?;
            let mg = weight(&s, &p)?;
            let lift = Lift::<press::Model>::new(&p, s.theta1_0_rad)
                .map_err(|e| Failure(e.to_string()))?;
            let tau = match kind {
                Kind::Failure => lift.failure_threshold(k),
                Kind::Sticking => lift.sticking_threshold(k, 1e-7 * mg),
            }
            .map_err(|e| Failure(format!("no threshold for --tau2-ratio {k}: {e}")))?;
            out!(o, "{}", json!({ "tau1_over_mg": tau / mg }));
            Ok(())
        }
        Command::CriticalGrip {
            scenario,
            tau2_ratio,
            format: Format::Json,
        } => {
            let k = finite("tau2-ratio", tau2_ratio)?;
            let (base, overrides) = scenario.inputs()?;
            let (s, _) = overrides.apply(&base).map_err(Failure)?;
            let at_d = |d: f64| {
                Overrides {
                    d: Some(d),
                    ..overrides
                }
                .apply(&base)
                .map(|(_, p)| p)
            };
            let d = liftchain::statics::critical_grip::<press::Model>(
                at_d,
                s.theta1_0_rad,
                k,
                (0.05, 0.5),
            )
            .map_err(Failure)?;
            out!(o, "{}", json!({ "d_star_m": d }));
            Ok(())
        }
        Command::Statics {
            scenario,
            tau2_ratio,
            points,
            format,
        } => {
            let k = finite("tau2-ratio", tau2_ratio)?;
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
                finite(name, v)?;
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
            out!(o, "{out}");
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
                out!(o, "{number}{}: {body}", e.name);
            }
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    let mut o = String::new();
    match run(Cli::parse().command, &mut o) {
        Ok(()) => {
            use std::io::Write as _;
            // A reader that closes the pipe early (`| head`) is not an error of ours.
            match std::io::stdout().lock().write_all(o.as_bytes()) {
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                    eprintln!("error: cannot write the output: {e}");
                    ExitCode::from(2)
                }
                _ => ExitCode::SUCCESS,
            }
        }
        Err(Failure(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}
