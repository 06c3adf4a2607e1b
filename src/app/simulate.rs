//! `simulate`: a lift of a declared chain on the general path.

use serde_json::json;

use super::inputs::{indices, inputs, list, one_per_condition, one_per_name};
use super::{Failure, Landmark, ParamArgs, TableFormat, phases_json, simulation_failure};
use crate::actuation::Constant;
use crate::model::ChainModel;
use crate::simulate::{
    ChainSample, End, Lift, Method, Options, Setup, simulate_chain, start_on_constraints,
};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    params: ParamArgs,
    /// A TOML file of the lift: `q0_rad = [..]`, `inputs = { tau1 = 45, … }`, `end`,
    /// `point`, `law`, `dependent = [..]`, `sample_dt_s`, `method`; the flags win over it.
    #[arg(long = "lift", value_name = "FILE.toml")]
    lift: Option<std::path::PathBuf>,
    /// The start posture, at rest (rad, comma-separated, in the model's coordinate order);
    /// it is moved onto the constraints by Newton's method on `--dependent`.
    #[arg(long = "q0-rad", allow_hyphen_values = true)]
    q0_rad: Option<String>,
    /// Constant joint torques (N·m) and muscle tensions (N) as NAME=VALUE; unnamed ones
    /// are zero.
    #[arg(long = "inputs", allow_hyphen_values = true)]
    inputs: Vec<String>,
    /// The point the lift is about (one of the model's POINTS); default: the first
    /// constraint's point.
    #[arg(long)]
    point: Option<String>,
    /// What ends the lift: `lockout:A,B` (coordinates A and B aligned, θ_B − θ_A = 0, as the
    /// elbow at full extension), `height:Y` (the point at Y m, rising) or `extension` (a
    /// one-degree-of-freedom chain that can raise the point no further).
    #[arg(long, allow_hyphen_values = true)]
    end: Option<String>,
    /// The coordinates the constraints determine (indices, comma-separated); default:
    /// chosen at the start by pivoting on the constraint Jacobian.
    #[arg(long)]
    dependent: Option<String>,
    /// A torque law of the binary's, by name, from the `--inputs` as its constants; without
    /// it the inputs are held constant.
    #[arg(long)]
    law: Option<String>,
    /// The spacing of the samples (s); default 0.005.
    #[arg(long = "sample-dt-s", allow_hyphen_values = true)]
    sample_dt_s: Option<f64>,
    /// The integration method: `dop853` (explicit) or `radau5` (implicit, for stiff laws);
    /// default: the law's own choice, `dop853` for constant inputs.
    #[arg(long, value_enum)]
    method: Option<Method>,
    #[arg(long, value_enum, default_value = "json")]
    format: TableFormat,
}

/// A lift described in a TOML file; unknown keys are errors.
#[derive(Debug, Default, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct LiftFile {
    q0_rad: Option<Vec<f64>>,
    #[serde(default)]
    inputs: std::collections::BTreeMap<String, f64>,
    end: Option<String>,
    point: Option<String>,
    law: Option<String>,
    dependent: Option<Vec<usize>>,
    sample_dt_s: Option<f64>,
    method: Option<Method>,
}

impl LiftFile {
    fn read(path: &std::path::Path) -> Result<LiftFile, Failure> {
        let text = crate::params::read_parameter_file(path)?;
        toml::from_str(&text).map_err(|e| {
            Failure(format!(
                "the lift file {} is not valid: {e}",
                path.display()
            ))
        })
    }
}

/// The binary's law called `name`, or an error listing the laws there are.
fn find_law<'l>(laws: &'l [super::Law], name: &str) -> Result<&'l super::Law, Failure> {
    laws.iter().find(|l| l.name == name).ok_or_else(|| {
        let known: Vec<String> = laws
            .iter()
            .map(|l| format!("`{}` ({})", l.name, l.about))
            .collect();
        Failure(format!(
            "--law {name}: this model's laws are {}",
            if known.is_empty() {
                "none".into()
            } else {
                known.join(", ")
            }
        ))
    })
}

/// The `--end` flag as an `End`.
fn end<M: ChainModel>(text: &str) -> Result<End, Failure> {
    let coordinate = |name: &str| {
        M::COORDINATES
            .iter()
            .position(|c| *c == name.trim())
            .ok_or_else(|| {
                Failure(format!(
                    "--end {text}: `{name}` is not a coordinate; the model has {}",
                    M::COORDINATES.join(", ")
                ))
            })
    };
    match text.split_once(':') {
        Some(("lockout", pair)) => {
            let (a, b) = pair.split_once(',').ok_or_else(|| {
                Failure(format!(
                    "--end {text}: write lockout:A,B with two coordinates"
                ))
            })?;
            Ok(End::RelativeAngle {
                from: coordinate(a)?,
                to: coordinate(b)?,
                angle_rad: 0.0,
            })
        }
        Some(("height", y)) => y
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|y| y.is_finite())
            .map(End::Height)
            .ok_or_else(|| Failure(format!("--end {text}: `{y}` is not a height in m"))),
        None if text.trim() == "extension" => Ok(End::Extension),
        _ => Err(Failure(format!(
            "--end {text}: write lockout:A,B, height:Y or extension"
        ))),
    }
}

/// The watched point: the flag's, or the first constraint's point.
fn point<M: ChainModel>(given: Option<&str>) -> Result<usize, Failure> {
    let found = match given {
        Some(name) => M::POINTS.iter().position(|p| *p == name),
        None => crate::simulate::constrained_point::<M>(),
    };
    found.ok_or_else(|| Failure(format!("--point: give one of {}", M::POINTS.join(", "))))
}

/// Runs `simulate`, its output into `o`.
pub fn run<M: ChainModel>(
    a: Args,
    defaults: &M::Params,
    laws: &[super::Law],
    o: &mut String,
) -> Result<(), Failure> {
    use std::fmt::Write as _;
    let p = a.params.resolve::<M>(defaults)?;
    let file = match &a.lift {
        Some(path) => LiftFile::read(path)?,
        None => LiftFile::default(),
    };
    let q0 = match (&a.q0_rad, &file.q0_rad) {
        (Some(text), _) => list(text, M::COORDINATES, "--q0-rad")?,
        (None, Some(q)) => one_per_name(q.clone(), M::COORDINATES, "q0_rad in the lift file")?,
        (None, None) => {
            return Err(Failure(
                "give the start posture: --q0-rad or q0_rad in --lift".into(),
            ));
        }
    };
    let mut u = inputs(M::INPUTS, &[])?;
    for (name, v) in &file.inputs {
        super::inputs::assign(M::INPUTS, &mut u, name, *v, "input")?;
    }
    for (name, v) in super::inputs::named_values(&a.inputs, "--inputs")? {
        super::inputs::assign(M::INPUTS, &mut u, &name, v, "input")?;
    }
    super::inputs::tensions_pull::<M>(&u)?;
    let end_text = a
        .end
        .clone()
        .or(file.end.clone())
        .ok_or_else(|| Failure("give the end: --end or end in --lift".into()))?;
    let dependent = match (&a.dependent, &file.dependent) {
        (Some(d), _) => indices::<M>(Some(d))?,
        (None, Some(d)) => Some(one_per_condition::<M>(
            d.clone(),
            "dependent in the lift file",
        )?),
        (None, None) => None,
    };
    let law = match a.law.as_deref().or(file.law.as_deref()) {
        Some(name) => Some(find_law(laws, name)?),
        None => None,
    };
    let setup = Setup {
        point: point::<M>(a.point.as_deref().or(file.point.as_deref()))?,
        end: end::<M>(&end_text)?,
        dependent,
        events: vec![],
        options: Options {
            method: a
                .method
                .or(file.method)
                .or(law.map(|l| l.method))
                .unwrap_or_default(),
            sample_dt_s: a.sample_dt_s.or(file.sample_dt_s).unwrap_or(0.005),
            ..Options::default()
        },
    };
    let simulated = match law {
        None => simulate_chain::<M, _>(&p, &q0, &Constant(u), &setup),
        Some(law) => {
            // The law sees the start as the simulator puts it on the constraints.
            let (q, _) = start_on_constraints::<M>(&p, &q0, setup.dependent.as_deref())
                .map_err(simulation_failure)?;
            let f = law.inputs;
            let state_law = |t: f64, q_now: &[f64], qd_now: &[f64], out: &mut [f64]| {
                f(&u, &q, t, q_now, qd_now, out)
            };
            simulate_chain::<M, _>(&p, &q0, &state_law, &setup)
        }
    };
    let lift: Lift<ChainSample> = simulated.map_err(simulation_failure)?;
    match a.format {
        TableFormat::Json => {
            let out = json!({
                "outcome": lift.outcome.as_str(),
                "completed": lift.completed(),
                "duration_s": lift.duration_s(),
                "first_peak": lift.first_peak().as_ref().map(Landmark::of),
                "sticking_min": lift.sticking_min().as_ref().map(Landmark::of),
                "final_peak": lift.final_peak().as_ref().map(Landmark::of),
                "maxima": lift.maxima.iter().map(Landmark::of).collect::<Vec<_>>(),
                "minima": lift.minima.iter().map(Landmark::of).collect::<Vec<_>>(),
                "phases": phases_json(&lift),
                "end": lift.end,
                "samples": lift.samples,
            });
            let _ = writeln!(o, "{out}");
        }
        TableFormat::Csv => {
            let names = |prefix: &str| -> Vec<String> {
                M::COORDINATES
                    .iter()
                    .map(|c| format!("{prefix}{c}"))
                    .collect()
            };
            let header = ["t_s".to_string()]
                .into_iter()
                .chain(names("q_rad_"))
                .chain(names("qd_rad_s_"))
                .chain(["y_m", "v_mps", "work_j"].map(String::from))
                .collect::<Vec<_>>()
                .join(",");
            for line in lift.csv_comments() {
                let _ = writeln!(o, "{line}");
            }
            let _ = writeln!(o, "{header}");
            for s in &lift.samples {
                let row: Vec<String> = [s.t_s]
                    .iter()
                    .chain(&s.q_rad)
                    .chain(&s.qd_rad_s)
                    .chain(&[s.point_m[1], s.point_mps[1], s.work_j])
                    .map(|x| x.to_string())
                    .collect();
                let _ = writeln!(o, "{}", row.join(","));
            }
        }
    }
    Ok(())
}
