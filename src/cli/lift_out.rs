//! A simulated lift as `simulate` and `max-lift` print it: the outcome, the landmarks, the
//! phases and the samples, and for a full-effort law its activation, strength, torques and
//! the angles its source does not cover.

use liftchain::actuation::Activation;
use liftchain::app::{Landmark, phases_json};
use liftchain::effort::{Effort, EffortLift, LawKind};
use liftchain::simulate::Lift;
use serde_json::{Value, json};

use super::out;

/// The fields every printed lift has.
pub fn lift_json(lift: &Lift) -> Value {
    json!({
        "completed": lift.completed(),
        "outcome": lift.outcome.as_str(),
        "duration_s": lift.duration_s(),
        "first_peak": lift.first_peak().as_ref().map(Landmark::of),
        "sticking_min": lift.sticking_min().as_ref().map(Landmark::of),
        "final_peak": lift.final_peak().as_ref().map(Landmark::of),
        "end": Landmark::of(&lift.end),
        "phases": phases_json(lift),
        "samples": lift.samples.iter().map(Landmark::of).collect::<Vec<_>>(),
    })
}

/// The joint torques (N·m) of a full-effort lift at each sample (NaN where a sample's state
/// cannot be rebuilt, which does not happen on a simulated lift).
fn sample_torques(e: &EffortLift) -> Vec<[f64; 2]> {
    e.lift
        .samples
        .iter()
        .map(|x| e.torques_nm(x).unwrap_or([f64::NAN; 2]))
        .collect()
}

/// The law's name as `--law` takes it.
pub fn law_name(law: LawKind) -> String {
    clap::ValueEnum::to_possible_value(&law).map_or_else(String::new, |v| v.get_name().into())
}

/// The activation's level and whether it rises from rest.
fn level_of(effort: &Effort) -> (f64, bool) {
    match effort.activation {
        Activation::Held(s) => (s, false),
        Activation::FromRest { level, .. } => (level, true),
    }
}

/// A full-effort lift: the printed lift and the lifter's law.
pub fn effort_json(effort: &Effort, e: &EffortLift) -> Value {
    let mut v = lift_json(&e.lift);
    let (level, dynamics) = level_of(effort);
    v["law"] = json!(effort.law);
    v["activation"] = json!({
        "level": level,
        "dynamics": dynamics,
        "at_start": e.activation_at(0.0),
        "lead_s": e.lead_s(),
    });
    v["strength"] = json!({ "shoulder": effort.strength[0], "elbow": effort.strength[1] });
    v["capacity_rows"] = match effort.capacity_rows() {
        Some([shoulder, elbow]) => json!({ "shoulder": shoulder, "elbow": elbow }),
        None => Value::Null,
    };
    let (tau1, tau2) = match e.constant_nm() {
        Some(u) => (json!(u[0]), json!(u[1])),
        None => (Value::Null, Value::Null),
    };
    v["tau1_nm"] = tau1;
    v["tau2_nm"] = tau2;
    let torques = sample_torques(e);
    if let Some(samples) = v["samples"].as_array_mut() {
        for (x, u) in samples.iter_mut().zip(&torques) {
            x["tau1_nm"] = json!(u[0]);
            x["tau2_nm"] = json!(u[1]);
        }
    }
    v["warnings"] = json!(e.warnings());
    v
}

/// The lift's CSV: its comment lines, then one row per sample.
pub fn lift_csv(lift: &Lift, o: &mut String) {
    for line in lift.csv_comments() {
        out!(o, "{line}");
    }
    out!(o, "t_s,y_m,v_mps");
    for x in &lift.samples {
        out!(o, "{},{},{}", x.t_s, x.y_m, x.v_mps);
    }
}

/// A full-effort lift's CSV: the comment lines (the lifter's law as the JSON gives it, the
/// lift's, the warnings), then per sample the bar and the two joint torques.
pub fn print_csv(effort: &Effort, e: &EffortLift, o: &mut String) {
    let (level, dynamics) = level_of(effort);
    let mut line = format!(
        "# law: {}, activation: level {level}, dynamics {dynamics}, at_start {}, lead_s {}, strength: shoulder {}, elbow {}",
        law_name(effort.law),
        e.activation_at(0.0),
        e.lead_s(),
        effort.strength[0],
        effort.strength[1],
    );
    if let Some(u) = e.constant_nm() {
        line += &format!(", tau1_nm {}, tau2_nm {}", u[0], u[1]);
    }
    if let Some([shoulder, elbow]) = effort.capacity_rows() {
        line += &format!(
            ", rows: shoulder {}, elbow {}",
            shoulder.source, elbow.source
        );
    }
    out!(o, "{line}");
    for line in e.lift.csv_comments() {
        out!(o, "{line}");
    }
    for w in e.warnings() {
        out!(o, "# warning: {w}");
    }
    out!(o, "t_s,y_m,v_mps,tau1_nm,tau2_nm");
    for (x, u) in e.lift.samples.iter().zip(sample_torques(e)) {
        out!(o, "{},{},{},{},{}", x.t_s, x.y_m, x.v_mps, u[0], u[1]);
    }
}
