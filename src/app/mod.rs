//! A command line for any declared chain. A user's binary declares its model and calls
//! `liftchain::app::main::<Model>(defaults)`; it gets `params`, `equations`, `eval` and
//! `simulate` with JSON or CSV output, `--help` on each, and one `error:` line with exit
//! code 2 for a mistake — the `liftchain` command's conventions. Parameters come from the
//! binary's defaults, a TOML file (`--params`, keys the `Params` field names, SI units) and
//! `--set NAME=VALUE` flags, in that order of precedence from last to first.
//!
//! A binary's `main` is `liftchain::app::main::<my_model::Model>(defaults)`; `execute` runs
//! the same command line on given arguments:
//!
//! ```
//! use liftchain::models::two_link_press::Model;
//! use liftchain::params::{BENCH_PRESS, Overrides};
//!
//! let (_, p) = Overrides::default().apply(&BENCH_PRESS)?;
//! let args = [
//!     "press", "simulate", "--q0-rad=-0.785398,1.5", "--inputs", "tau1=200",
//!     "--end", "lockout:theta1,theta2",
//! ];
//! let out = liftchain::app::execute::<Model>(&args, &p, &[]).map_err(|e| e.0)?;
//! let v: serde_json::Value = serde_json::from_str(&out)?;
//! assert_eq!(v["outcome"], "completed");
//! let e = liftchain::app::execute::<Model>(&["press", "params", "--set", "m9=1"], &p, &[]);
//! assert!(e.is_err_and(|e| e.0.contains("no parameter `m9`")));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod eval;
mod inputs;
mod simulate;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

use crate::model::{ChainModel, EquationFormat};
pub use inputs::named_values;

/// A run-time mistake: the message names the value and what to write instead; exit code 2.
pub struct Failure(pub String);

/// Any error of the library is a failure with its own message.
impl<E: std::error::Error> From<E> for Failure {
    fn from(e: E) -> Failure {
        Failure(e.to_string())
    }
}

/// A simulation's error as the command lines say it: an option named as its flag.
pub fn simulation_failure(e: crate::simulate::SimulationError) -> Failure {
    match e {
        crate::simulate::SimulationError::BadOption {
            name,
            value,
            requirement,
        } => Failure(format!(
            "--{} {}: {requirement}",
            name.replace('_', "-"),
            crate::params::short(value)
        )),
        other => Failure(format!("the lift cannot be simulated: {other}")),
    }
}

/// An instant of a lift as the command lines report a landmark: when, the bar's height and
/// its vertical velocity.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Landmark {
    pub t_s: f64,
    pub y_m: f64,
    pub v_mps: f64,
}

impl Landmark {
    pub fn of<S: crate::simulate::Instant>(s: &S) -> Landmark {
        Landmark {
            t_s: s.t_s(),
            y_m: s.y_m(),
            v_mps: s.v_mps(),
        }
    }
}

/// A lift's phases as the command lines report them (`null` without a sticking region).
pub fn phases_json<S: crate::simulate::Instant>(
    lift: &crate::simulate::Lift<S>,
) -> serde_json::Value {
    let phases = crate::analysis::phases::phases(lift).map(|phases| {
        phases
            .iter()
            .map(|ph| {
                serde_json::json!({
                    "name": ph.name,
                    "start": Landmark::of(&ph.start),
                    "end": Landmark::of(&ph.end),
                    "duration_s": ph.duration_s(),
                    "rise_m": ph.rise_m(),
                })
            })
            .collect::<Vec<_>>()
    });
    serde_json::json!(phases)
}

/// Writes a command's output, or its failure as one `error:` line: the exit code of both
/// command lines (0, or 2 for a mistake or an output that cannot be written).
pub fn finish(result: Result<String, Failure>) -> ExitCode {
    match result {
        Ok(o) => {
            use std::io::Write as _;
            // Output that did not reach its reader (a full disk, a closed pipe) is not success.
            let mut out = std::io::stdout().lock();
            match out.write_all(o.as_bytes()).and_then(|()| out.flush()) {
                Err(e) => {
                    eprintln!("error: cannot write the output: {e}");
                    ExitCode::from(2)
                }
                Ok(()) => ExitCode::SUCCESS,
            }
        }
        Err(Failure(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}

/// The command line of a declared model.
#[derive(Parser)]
#[command(
    version,
    about = "A declared planar chain: its parameters, equations, and lifts."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The model's parameters (SI units) after the file and the flags.
    Params {
        #[command(flatten)]
        params: ParamArgs,
    },
    /// The derived equations, for audits.
    Equations {
        #[arg(long, value_enum, default_value = "text")]
        format: EquationFormat,
        /// Write to this file instead (whole or not at all); with `--format latex`, a
        /// standalone LaTeX document (amsmath) that pdflatex compiles.
        #[arg(long, value_name = "FILE")]
        out: Option<std::path::PathBuf>,
    },
    /// The equations at one state: q̈, the reaction forces, the joint reactions, the
    /// energies and the points (SI units).
    Eval(eval::Args),
    /// Simulate a lift from rest on the general path, with constant inputs or a law of the
    /// binary's: the outcome, the located landmarks, phases and events, and samples.
    Simulate(simulate::Args),
}

/// The output of a command that prints a table (here and in `liftchain`).
#[derive(Clone, Copy, ValueEnum)]
pub enum TableFormat {
    Json,
    Csv,
}

/// Where the parameters come from, over the binary's defaults.
#[derive(clap::Args)]
struct ParamArgs {
    /// A TOML file of parameter values: `name = value` for `Params` fields (SI units).
    #[arg(long = "params", value_name = "FILE.toml")]
    file: Option<PathBuf>,
    /// One parameter's value, as NAME=VALUE (SI units); repeat for more. Wins over the file.
    #[arg(long = "set", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    set: Vec<String>,
}

impl ParamArgs {
    /// The defaults with the file's values, then the flags', checked by `validate`.
    fn resolve<M: ChainModel>(&self, defaults: &M::Params) -> Result<M::Params, Failure> {
        let mut values = M::params_values(defaults);
        if let Some(path) = &self.file {
            let text = crate::params::read_parameter_file(path)?;
            let table: toml::Table = toml::from_str(&text).map_err(|e| {
                Failure(format!(
                    "the parameter file {} is not valid: {e}",
                    path.display()
                ))
            })?;
            for (key, value) in &table {
                let v = value.as_float().or(value.as_integer().map(|i| i as f64));
                let v = v.ok_or_else(|| {
                    Failure(format!("`{key}` in {} must be a number", path.display()))
                })?;
                inputs::assign(M::PARAMS, &mut values, key, v, "parameter")?;
            }
        }
        for (key, v) in named_values(&self.set, "--set")? {
            inputs::assign(M::PARAMS, &mut values, &key, v, "parameter")?;
        }
        let p = M::params_from(&values);
        M::validate(&p)?;
        Ok(p)
    }
}

/// A torque law a binary offers by name (`simulate --law NAME`): from the flags' constant
/// inputs `base` and the start posture `q0` (on the constraints), it writes the inputs at
/// time t (s) and state (q, q̇) into `u`, in the model's `INPUTS` order.
pub struct Law {
    pub name: &'static str,
    /// One line for `--help` and the error that lists the laws.
    pub about: &'static str,
    pub inputs: LawFn,
    /// The integration method that suits the law (`Radau5` for a stiff one, such as a
    /// damper on a light link) where `--method` does not say.
    pub method: crate::simulate::Method,
}

/// A named law's function: (base inputs, start posture, t, q, q̇, out).
pub type LawFn = fn(&[f64], &[f64], f64, &[f64], &[f64], &mut [f64]);

/// The equation table as `equations` prints it, or written to `out` (a standalone document
/// for LaTeX) with the line that says so.
pub fn equations_to(
    equations: &[crate::model::EquationInfo],
    title: &str,
    format: EquationFormat,
    out: Option<&std::path::Path>,
) -> Result<String, Failure> {
    use crate::model::{latex_document, listing};
    let text = match (format, out) {
        (EquationFormat::Latex, Some(_)) => latex_document(title, equations),
        _ => listing(equations, format),
    };
    let Some(path) = out else {
        return Ok(text);
    };
    crate::files::write_text(path, &text)
        .map_err(|e| Failure(format!("cannot write {}: {e}", path.display())))?;
    Ok(format!(
        "wrote {} equations to {}\n",
        equations.len(),
        path.display()
    ))
}

/// Runs the command line of model `M`, whose parameters default to `defaults`, on the
/// process's arguments.
pub fn main<M: ChainModel>(defaults: M::Params) -> ExitCode {
    main_with_laws::<M>(defaults, &[])
}

/// `main`, with torque laws of the binary's that `simulate --law NAME` can choose.
pub fn main_with_laws<M: ChainModel>(defaults: M::Params, laws: &[Law]) -> ExitCode {
    finish(run::<M>(Cli::parse().command, &defaults, laws))
}

/// The command line on given arguments (the first one the program's name): the output, or
/// the failure `main` would print — clap's own messages (`--help` among them) included.
pub fn execute<M: ChainModel>(
    args: &[&str],
    defaults: &M::Params,
    laws: &[Law],
) -> Result<String, Failure> {
    let cli = Cli::try_parse_from(args).map_err(|e| Failure(e.to_string()))?;
    run::<M>(cli.command, defaults, laws)
}

fn run<M: ChainModel>(
    command: Command,
    defaults: &M::Params,
    laws: &[Law],
) -> Result<String, Failure> {
    use std::fmt::Write as _;
    let mut o = String::new();
    match command {
        Command::Params { params } => {
            let p = params.resolve::<M>(defaults)?;
            let map: serde_json::Map<String, serde_json::Value> = M::PARAMS
                .iter()
                .zip(M::params_values(&p))
                .map(|(n, v)| (n.to_string(), v.into()))
                .collect();
            let _ = writeln!(o, "{}", serde_json::Value::Object(map));
        }
        Command::Equations { format, out } => {
            let title = format!("The equations of {}", M::NAME);
            o.push_str(&equations_to(
                M::equations(),
                &title,
                format,
                out.as_deref(),
            )?);
        }
        Command::Eval(a) => eval::run::<M>(a, defaults, &mut o)?,
        Command::Simulate(a) => simulate::run::<M>(a, defaults, laws, &mut o)?,
    }
    Ok(o)
}
