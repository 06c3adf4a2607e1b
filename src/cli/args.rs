//! The argument and output types the subcommands share: the scenario and its overrides,
//! the output formats, the elbow torque, and a lift's instant as printed.

use clap::ValueEnum;
use liftchain::actuation::{Activation, TORQUE_RATIO};
use liftchain::capacity::{CapacityFile, Press};
use liftchain::effort::{Effort, LawKind, STRENGTH};
use liftchain::models::two_link_press as press;
use liftchain::params::{self, Overrides, Scenario};

use super::Failure;

/// Which scenario, and the values that override it: flags over the file over the scenario.
#[derive(clap::Args)]
pub struct ScenarioArgs {
    /// The article's scenario.
    #[arg(long, value_parser = ["bench-press", "overhead-press"], default_value = "bench-press")]
    scenario: String,
    /// A TOML file of values to override (keys as the flags, with `_` for `-`).
    #[arg(long = "params", value_name = "FILE.toml")]
    params_file: Option<std::path::PathBuf>,
    #[command(flatten)]
    overrides: Overrides,
}

impl ScenarioArgs {
    /// The scenario and the overrides from the file and the flags, merged.
    pub fn inputs(&self) -> Result<(Scenario, Overrides), Failure> {
        let base = params::scenario(&self.scenario)?;
        let file = match &self.params_file {
            Some(path) => Overrides::from_toml_file(path)?,
            None => Overrides::default(),
        };
        Ok((base, self.overrides.or(file)))
    }

    /// The scenario's name, as the command line spells it.
    pub fn name(&self) -> &str {
        &self.scenario
    }

    /// The press of the scenario, whose shoulder angle the capacity laws map.
    pub fn press(&self) -> Press {
        Press::of_scenario(&self.scenario).expect("clap admits only the two scenarios")
    }

    /// The scenario and the model's parameters, overrides applied and checked.
    pub fn resolve(&self) -> Result<(Scenario, press::Params), Failure> {
        let (base, overrides) = self.inputs()?;
        Ok(overrides.apply(&base)?)
    }
}

/// The output of a command that prints one JSON value.
#[derive(Clone, Copy, ValueEnum)]
pub enum Format {
    Json,
}

pub use liftchain::app::TableFormat;

/// The elbow torque: a ratio of τ1 or its own value.
#[derive(clap::Args)]
#[group(required = false, multiple = false)]
pub struct ElbowTorque {
    /// τ2 = K·τ1 (K = −0.5 is the article's τ2 = −τ1/2; negative is an elbow extensor).
    #[arg(long = "tau2-ratio", allow_hyphen_values = true)]
    pub tau2_ratio: Option<f64>,
    /// τ2 / (M g), on its own.
    #[arg(long = "tau2-over-mg", allow_hyphen_values = true)]
    pub tau2_over_mg: Option<f64>,
}

/// A flag's value, where it must be a finite number.
pub fn finite(name: &str, v: f64) -> Result<f64, Failure> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Failure(format!(
            "--{name} must be a finite number, not {v}"
        )))
    }
}

/// A flag's value, where it must be a finite number in [lo, hi] (its unit and meaning for
/// the message): the range a lift can have, so that a typo is an error, not a result.
pub fn within(name: &str, v: f64, (lo, hi): (f64, f64), meaning: &str) -> Result<f64, Failure> {
    finite(name, v)?;
    if (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(Failure(format!(
            "--{name} {}: {meaning} must be between {lo} and {hi}",
            liftchain::params::short(v)
        )))
    }
}

/// The elbow-to-shoulder torque ratio of the commands that explore one.
#[derive(clap::Args)]
pub struct Ratio {
    /// τ2 = K·τ1 (K = −0.5 is the article's τ2 = −τ1/2; negative is an elbow extensor).
    #[arg(long = "tau2-ratio", allow_hyphen_values = true, default_value_t = 0.0)]
    tau2_ratio: f64,
}

impl Ratio {
    /// K, checked against `TORQUE_RATIO`.
    pub fn k(&self) -> Result<f64, Failure> {
        within(
            "tau2-ratio",
            self.tau2_ratio,
            TORQUE_RATIO,
            "the torque ratio K",
        )
    }
}

/// A torque in units of Mg: ten times the bar's weight at a metre is far past any lifter.
pub const TORQUE_MG: (f64, f64) = (-10.0, 10.0);

/// Every value of an output row is a finite number, or the row's quantity is named.
pub fn all_finite(values: &[(&str, f64)]) -> Result<(), Failure> {
    match values.iter().find(|(_, v)| !v.is_finite()) {
        None => Ok(()),
        Some((name, v)) => Err(Failure(format!(
            "{name} came out as {v}: the inputs are outside what the model can evaluate; check them"
        ))),
    }
}

/// Mg (N), the unit torques are reported in; it must be positive to divide by.
pub fn weight(s: &Scenario, p: &press::Params) -> Result<f64, Failure> {
    let mg = s.bar_half_mass_kg * p.g;
    if mg.is_nan() || mg <= 0.0 {
        return Err(Failure(
            "torques are in units of Mg: --bar-half-mass-kg must be positive".into(),
        ));
    }
    Ok(mg)
}

/// The full-effort law and the lifter's activation and strength.
#[derive(clap::Args)]
pub struct LawArgs {
    /// How the joint torques follow the lift: `capacity` from each joint's torque–angle–
    /// velocity capacity (docs/parameters.md); `constant` holds each joint at its
    /// active isometric capacity at the start posture; `hill`, Hill-type line muscles (the
    /// overhead press only), `hill-elastic` the same with elastic tendons. max-lift's
    /// default is `capacity`.
    #[arg(long, value_enum)]
    pub law: Option<LawKind>,
    /// The activation level s in [0, 1] (with --activation-dynamics, the excitation that
    /// the activation rises to); 1 if not given.
    #[arg(long, allow_hyphen_values = true)]
    activation: Option<f64>,
    /// The activation rises from rest (time constant 15 ms, De Groote et al. 2016); the bar
    /// leaves its support when the joints first lift it.
    #[arg(long)]
    activation_dynamics: bool,
    /// Factors on the shoulder's and the elbow's τ_max, or with --law hill or hill-elastic on
    /// their muscles' F₀: 0.001 to 10 (1, the source's lifter, if not given).
    #[arg(long, allow_hyphen_values = true)]
    shoulder_strength: Option<f64>,
    #[arg(long, allow_hyphen_values = true)]
    elbow_strength: Option<f64>,
    /// A TOML file of the lifter's own capacity rows for --law capacity or constant: a
    /// `[shoulder]` and an `[elbow]` table, each value it gives (`tau_max_nm`,
    /// `omega_max_rad_s`, `angle_opt_rad`, …, docs/parameters.md) replacing the source row's.
    #[arg(long, value_name = "FILE.toml")]
    capacity_file: Option<std::path::PathBuf>,
}

impl LawArgs {
    /// The lifter for the press with `law`, each value checked.
    pub fn effort(&self, press: Press, law: LawKind) -> Result<Effort, Failure> {
        // `+ 0.0`: an activation of −0 is 0.
        let level = within(
            "activation",
            self.activation.unwrap_or(1.0),
            (0.0, 1.0),
            "an activation level",
        )? + 0.0;
        if self.activation_dynamics && law == LawKind::Constant {
            return Err(Failure(
                "--activation-dynamics applies to --law capacity, hill and hill-elastic: the constant law holds its torques from the start".into(),
            ));
        }
        let activation = Activation::at_level(level, self.activation_dynamics);
        let strength = [
            within(
                "shoulder-strength",
                self.shoulder_strength.unwrap_or(1.0),
                STRENGTH,
                "a factor on τ_max",
            )?,
            within(
                "elbow-strength",
                self.elbow_strength.unwrap_or(1.0),
                STRENGTH,
                "a factor on τ_max",
            )?,
        ];
        let rows = match &self.capacity_file {
            None => None,
            Some(_) if matches!(law, LawKind::Hill | LawKind::HillElastic) => {
                return Err(Failure(
                    "--capacity-file applies to --law capacity and constant: the Hill laws' strength is their muscles' (--shoulder-strength, --elbow-strength)".into(),
                ));
            }
            Some(path) => {
                let label = path
                    .file_name()
                    .unwrap_or(path.as_os_str())
                    .to_string_lossy();
                let file = CapacityFile::read(path).map_err(|e| Failure(e.to_string()))?;
                Some(
                    file.rows(press, &label)
                        .map_err(|e| Failure(e.to_string()))?,
                )
            }
        };
        Ok(Effort {
            press,
            law,
            activation,
            strength,
            rows,
        })
    }

    /// Whether any of the capacity's values was given (so that a constant-torque command
    /// can say they do not apply).
    pub fn any_given(&self) -> bool {
        self.activation.is_some()
            || self.activation_dynamics
            || self.shoulder_strength.is_some()
            || self.elbow_strength.is_some()
            || self.capacity_file.is_some()
    }
}

/// The samples' spacing and the output format of a command that prints a lift.
#[derive(clap::Args)]
pub struct LiftOutput {
    /// The spacing of the samples (s).
    #[arg(
        long = "sample-dt-s",
        default_value_t = 0.005,
        allow_hyphen_values = true
    )]
    pub sample_dt_s: f64,
    #[arg(long, value_enum, default_value = "json")]
    pub format: TableFormat,
}

impl LiftOutput {
    /// The default integration settings with this spacing.
    pub fn options(&self) -> liftchain::simulate::Options {
        liftchain::simulate::Options {
            sample_dt_s: self.sample_dt_s,
            ..liftchain::simulate::Options::default()
        }
    }
}
