//! `eval`: the equations of a declared chain at one state.

use serde_json::json;

use super::inputs::{indices, inputs, list};
use super::{Failure, ParamArgs};
use crate::model::ChainModel;
use crate::simulate::start_on_constraints;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    params: ParamArgs,
    /// The link angles (rad, comma-separated, in the model's coordinate order); they are
    /// moved onto the constraints by Newton's method on `--dependent`.
    #[arg(long = "q-rad", allow_hyphen_values = true)]
    q_rad: String,
    /// Their rates (rad/s), likewise; the dependent ones follow from A q̇ = 0.
    #[arg(long = "qd-rad-s", allow_hyphen_values = true)]
    qd_rad_s: String,
    /// Joint torques (N·m) and muscle tensions (N) as NAME=VALUE; unnamed ones are zero.
    #[arg(long = "inputs", allow_hyphen_values = true)]
    inputs: Vec<String>,
    /// The coordinates the constraints determine (indices, comma-separated; one per
    /// constraint condition); default: chosen by pivoting on the constraint Jacobian.
    #[arg(long)]
    dependent: Option<String>,
}

/// Runs `eval`, its output into `o`.
pub fn run<M: ChainModel>(a: Args, defaults: &M::Params, o: &mut String) -> Result<(), Failure> {
    use std::fmt::Write as _;
    let p = a.params.resolve::<M>(defaults)?;
    let q = list(&a.q_rad, M::COORDINATES, "--q-rad")?;
    let mut qd = list(&a.qd_rad_s, M::COORDINATES, "--qd-rad-s")?;
    let u = inputs(M::INPUTS, &a.inputs)?;
    super::inputs::tensions_pull::<M>(&u)?;
    let given = indices::<M>(a.dependent.as_deref())?;
    let (mut q, dependent) = start_on_constraints::<M>(&p, &q, given.as_deref())
        .map_err(|e| Failure(format!("--q-rad {}: {e}", a.q_rad)))?;
    M::on_constraints(&p, &mut q, &mut qd, &dependent)
        .map_err(|e| Failure(format!("--q-rad {}: {e}", a.q_rad)))?;
    let n = q.len();
    let (mut qdd, mut lambda) = (vec![0.0; n], vec![0.0; M::REACTIONS.len()]);
    M::forward_dynamics(&p, &q, &qd, &u, &mut qdd, &mut lambda)?;
    let mut reactions = vec![[0.0; 2]; n];
    M::joint_reactions(&p, &q, &qd, &qdd, &u, &lambda, &mut reactions);
    let points: serde_json::Map<String, serde_json::Value> = M::POINTS
        .iter()
        .enumerate()
        .map(|(i, name)| {
            let [x, v, acc] = M::point_kinematics(&p, &q, &qd, &qdd, i);
            (name.to_string(), json!({ "m": x, "mps": v, "mps2": acc }))
        })
        .collect();
    let out = json!({
        "q_rad": q, "qd_rad_s": qd, "qdd_rad_s2": qdd, "lambda_n": lambda,
        "joint_reactions_n": reactions,
        "kinetic_j": M::kinetic_energy(&p, &q, &qd), "potential_j": M::potential_energy(&p, &q),
        "actuator_power_w": M::actuator_power(&p, &q, &qd, &u),
        "points": points,
    });
    let _ = writeln!(o, "{out}");
    Ok(())
}
