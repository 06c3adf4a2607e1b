//! `liftchain eval`: the derived equations at one state of the press.

use liftchain::models::two_link_press as press;
use serde_json::json;

use super::args::{Format, ScenarioArgs, within};
use super::{Failure, out};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// The upper arm's angle θ1 (rad, from +x, counter-clockwise positive); θ2 follows from
    /// the track.
    #[arg(long = "theta1-rad", allow_hyphen_values = true)]
    theta1_rad: f64,
    /// Its rate θ̇1 (rad/s).
    #[arg(long = "omega1-rad-s", allow_hyphen_values = true)]
    omega1_rad_s: f64,
    /// Its acceleration θ̈1 (rad/s²).
    #[arg(long = "alpha1-rad-s2", allow_hyphen_values = true)]
    alpha1_rad_s2: f64,
    /// The elbow torque τ2 (N·m; negative is an extensor); τ1 is solved from (18).
    #[arg(long = "tau2-nm", allow_hyphen_values = true)]
    tau2_nm: f64,
    #[arg(long, value_enum, default_value = "json")]
    format: Format,
}

/// Runs `liftchain eval`, its output into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    let Format::Json = a.format;
    let Args {
        theta1_rad,
        omega1_rad_s,
        alpha1_rad_s2,
        tau2_nm,
        ..
    } = a;
    let tau = std::f64::consts::TAU;
    for (name, v, range, meaning) in [
        ("theta1-rad", theta1_rad, (-tau, tau), "θ1 (rad)"),
        ("omega1-rad-s", omega1_rad_s, (-100.0, 100.0), "θ̇1 (rad/s)"),
        ("alpha1-rad-s2", alpha1_rad_s2, (-1e4, 1e4), "θ̈1 (rad/s²)"),
        ("tau2-nm", tau2_nm, (-1e5, 1e5), "τ2 (N·m)"),
    ] {
        within(name, v, range, meaning)?;
    }
    let (_, p) = a.scenario.resolve()?;
    let (q, qd) = press::consistent_state(&p, theta1_rad, omega1_rad_s)
        .map_err(|e| Failure(format!("--theta1-rad {theta1_rad}: {e}")))?;
    // Past full extension the track holds the hand only with the elbow bent backwards.
    let bend = liftchain::numeric::angle::within_half_turn(q[1] - q[0]);
    if bend < -1e-12 {
        return Err(Failure(format!(
            "--theta1-rad {theta1_rad}: past full extension (θ1 = {:.4} rad), where the hand stays on the track only with the elbow bent backwards (θ2 − θ1 = {bend:.4} rad); give θ1 up to full extension",
            press::end_angle(&p)?
        )));
    }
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
    let y = press::endpoint(&p, theta1_rad)?.y;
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
