//! The three-link example on the general path: a press to elbow lockout whose energy is
//! balanced by the work of the torques and the muscle, which stays on the track, and which
//! agrees with a second, independent integration (classical Runge–Kutta on the full KKT
//! dynamics at a fixed small step); the torque-capacity law on its joints; and the example's
//! own command line.

#[path = "../examples/three_link.rs"]
#[allow(dead_code)]
mod example;

use std::f64::consts::FRAC_PI_2;

use example::three_link_press as model;
use liftchain::ChainModel;
use liftchain::actuation::{Activation, Branches, TorqueLaw};
use liftchain::capacity::{
    Capacity, GYMNAST_ELBOW_EXTENSION, GYMNAST_SHOULDER_HORIZONTAL_ADDUCTION, JointLaw,
};
use liftchain::nalgebra::SVector;
use liftchain::simulate::{ChainSample, Lift, Method, Outcome, Setup, simulate_chain};

const Q0: [f64; 3] = [-0.6, 1.6, 1.5];
const BASE: [f64; 4] = [45.0, -30.0, 0.0, 150.0];

fn setup<'a>() -> Setup<'a> {
    Setup::lockout::<model::Model>(0, 1).unwrap()
}

type State = (SVector<f64, 3>, SVector<f64, 3>);

/// The start posture on the track (θ2 found, the others held).
fn start(p: &model::Params) -> [f64; 3] {
    let (q0, _) = liftchain::simulate::start_on_constraints::<model::Model>(p, &Q0, None).unwrap();
    q0.try_into().unwrap()
}

/// The law at the start posture `q0` on the track.
fn law(q0: [f64; 3]) -> impl Fn(f64, &[f64], &[f64], &mut [f64]) {
    move |t, q, qd, u| example::wrist_holds(&BASE, &q0, t, q, qd, u)
}

/// One classical Runge–Kutta step of the full KKT dynamics, without any projection.
fn rk4_step(
    p: &model::Params,
    law: &impl Fn(f64, &[f64], &[f64], &mut [f64]),
    t: f64,
    s: &State,
    h: f64,
) -> State {
    let f = |t: f64, s: &State| -> State {
        let mut u = [0.0; 4];
        law(t, s.0.as_slice(), s.1.as_slice(), &mut u);
        let (qdd, _) =
            model::forward_dynamics(p, &s.0, &s.1, &model::Inputs::from_slice(&u)).unwrap();
        (s.1, qdd)
    };
    let add = |a: &State, k: &State, c: f64| (a.0 + k.0 * c, a.1 + k.1 * c);
    let k1 = f(t, s);
    let k2 = f(t + h / 2.0, &add(s, &k1, h / 2.0));
    let k3 = f(t + h / 2.0, &add(s, &k2, h / 2.0));
    let k4 = f(t + h, &add(s, &k3, h));
    (
        s.0 + (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (h / 6.0),
        s.1 + (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (h / 6.0),
    )
}

#[test]
fn the_three_link_press_reaches_lockout_on_the_track_with_its_energy_balanced() {
    let p = example::params();
    p.validate().unwrap();
    let q0 = start(&p);
    let tight = simulate_chain::<model::Model, _>(&p, &Q0, &law(q0), &setup()).unwrap();
    // And by Radau5 at rtol = atol = 1e-9, as benches/lifts.rs times it: the same bounds.
    let mut loose = setup();
    loose.options.method = Method::Radau5;
    (loose.options.rtol, loose.options.atol) = (1e-9, 1e-9);
    let radau = simulate_chain::<model::Model, _>(&p, &Q0, &law(q0), &loose).unwrap();
    let (a, b) = (radau.duration_s(), tight.duration_s());
    assert!((a - b).abs() <= 1e-8, "{a} s against {b} s");
    for lift in [tight, radau] {
        balanced(&p, &lift);
    }
}

/// On the track at lockout, every sample on it and its energy balanced against the work.
fn balanced(p: &model::Params, lift: &Lift<ChainSample>) {
    assert_eq!(lift.outcome, Outcome::Completed);
    let end = &lift.end;
    assert!(
        (end.q_rad[1] - end.q_rad[0]).abs() <= 1e-9,
        "{:?}",
        end.q_rad
    );
    assert!(lift.final_peak().is_some() && lift.samples.len() > 100);
    let e0 = lift.samples[0].kinetic_j + lift.samples[0].potential_j;
    for s in &lift.samples {
        let mut g = [0.0];
        model::Model::constraint_residual(p, &s.q_rad, &mut g);
        assert!(
            g[0].abs() <= 1e-10,
            "t {}: off the track by {} m",
            s.t_s,
            g[0]
        );
        // The solver's own state, before it is put on the track, stays near it too.
        assert!(s.drift_m <= 1e-8, "t {}: drifted {} m", s.t_s, s.drift_m);
        let balance = s.kinetic_j + s.potential_j - e0 - s.work_j;
        assert!(
            balance.abs() <= 1e-8 * end.work_j.abs(),
            "t {}: {balance} J",
            s.t_s
        );
    }
}

#[test]
fn the_general_path_agrees_with_a_second_integration() {
    let p = example::params();
    let q0 = start(&p);
    let law = law(q0);
    let lift = simulate_chain::<model::Model, _>(&p, &Q0, &law, &setup()).unwrap();
    let target = &lift.samples[100];
    let steps = 20_000;
    let h = target.t_s / steps as f64;
    let mut s: State = (SVector::from_column_slice(&q0), SVector::zeros());
    for i in 0..steps {
        s = rk4_step(&p, &law, i as f64 * h, &s, h);
    }
    for k in 0..3 {
        assert!(
            (s.0[k] - target.q_rad[k]).abs() <= 1e-8,
            "θ{}: {} vs {}",
            k + 1,
            s.0[k],
            target.q_rad[k]
        );
        assert!(
            (s.1[k] - target.qd_rad_s[k]).abs() <= 1e-7,
            "θ̇{}: {} vs {}",
            k + 1,
            s.1[k],
            target.qd_rad_s[k]
        );
    }
}

#[test]
fn the_implicit_method_agrees_with_the_explicit_one() {
    // The wrist's damper on the light hand is stiff: Radau5 takes far fewer steps than DOP853
    // for the same lift, to the same result.
    let p = example::params();
    let law = law(start(&p));
    let explicit = simulate_chain::<model::Model, _>(&p, &Q0, &law, &setup()).unwrap();
    let mut implicit_setup = setup();
    implicit_setup.options.method = Method::Radau5;
    let implicit = simulate_chain::<model::Model, _>(&p, &Q0, &law, &implicit_setup).unwrap();
    assert_eq!(implicit.outcome, Outcome::Completed);
    assert!(
        implicit.steps * 4 < explicit.steps,
        "{} vs {} steps",
        implicit.steps,
        explicit.steps
    );
    let (a, b) = (&explicit.end, &implicit.end);
    assert!((a.t_s - b.t_s).abs() <= 1e-9, "{} vs {}", a.t_s, b.t_s);
    assert!((a.point_mps[1] - b.point_mps[1]).abs() <= 1e-8 * a.point_mps[1].abs().max(1.0));
    for (x, y) in explicit.samples.iter().zip(&implicit.samples).step_by(20) {
        assert_eq!(x.t_s, y.t_s);
        for k in 0..3 {
            assert!(
                (x.q_rad[k] - y.q_rad[k]).abs() <= 1e-9,
                "t {} θ{}",
                x.t_s,
                k + 1
            );
        }
    }
}

/// The example's press to lockout, as its command line takes it.
const PRESS: [&str; 8] = [
    "simulate",
    "--q0-rad=-0.6,1.6,1.5",
    "--inputs",
    "tau1=45,tau2=-30,f_tri=150",
    "--law",
    "wrist-holds",
    "--end",
    "lockout:theta1,theta2",
];

/// The example's command line on `args`.
fn run(args: &[&str]) -> Result<String, String> {
    let all: Vec<&str> = ["three_link"].iter().chain(args).copied().collect();
    liftchain::app::execute::<model::Model>(&all, &example::params(), &example::LAWS)
        .map_err(|e| e.0)
}

#[test]
fn the_example_is_a_command_line_of_its_own() {
    let out = run(&PRESS).unwrap();
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["outcome"], "completed");
    assert!(v["final_peak"]["v_mps"].as_f64().unwrap() > 0.0);
    assert_eq!(v["end"]["q_rad"].as_array().unwrap().len(), 3);
    let csv = run(&[&PRESS[..], &["--format", "csv"]].concat()).unwrap();
    // The outcome and the landmarks as comment lines, the same as the JSON's, then the table.
    let mut lines = csv.lines();
    let outcome = lines.next().unwrap();
    assert!(
        outcome.starts_with("# outcome: completed, duration_s: "),
        "{outcome}"
    );
    let duration: f64 = outcome.rsplit(' ').next().unwrap().parse().unwrap();
    assert_eq!(duration, v["duration_s"].as_f64().unwrap());
    let table = lines.find(|l| !l.starts_with('#')).unwrap();
    assert!(
        table.starts_with("t_s,q_rad_theta1,q_rad_theta2,q_rad_theta3,qd_rad_s_theta1"),
        "{table}"
    );
    assert!(csv.contains("# final_peak: t_s "), "{csv}");
    // A mistake is an error naming what to write instead.
    for (args, needle) in [
        (vec!["params", "--set", "l9=1"], "has no parameter `l9`"),
        (vec!["params", "--set", "l1=-1"], "l1"),
        (
            vec!["simulate", "--q0-rad=1,2", "--end", "lockout:theta1,theta2"],
            "give 3 values",
        ),
        (
            vec![
                "simulate",
                "--q0-rad=-0.6,1.6,1.5",
                "--end",
                "lockout:theta1,elbow",
            ],
            "not a coordinate",
        ),
        (
            vec!["simulate", "--q0-rad=-0.6,1.6,1.5", "--end", "x"],
            "write lockout",
        ),
        // Two degrees of freedom: full extension does not fix the posture.
        (
            vec!["simulate", "--q0-rad=-0.6,1.6,1.5", "--end", "extension"],
            "one degree of freedom",
        ),
        (
            vec![
                "simulate",
                "--q0-rad=-0.6,1.6,1.5",
                "--end",
                "height:0.5",
                "--method",
                "rk4",
            ],
            "dop853",
        ),
        (
            vec![
                "simulate",
                "--q0-rad=-0.6,1.6,1.5",
                "--end",
                "height:0.5",
                "--law",
                "none",
            ],
            "wrist-holds",
        ),
        (
            vec![
                "simulate",
                "--q0-rad=-0.6,1.6,9",
                "--end",
                "height:0.5",
                "--dependent",
                "0",
            ],
            "cannot be put on the constraints",
        ),
        (
            vec![
                "eval",
                "--q-rad=-0.6,1.6,1.5",
                "--qd-rad-s=0,0,0",
                "--inputs",
                "f_tri=-150",
            ],
            "the muscle tension `f_tri` = -150 N",
        ),
        (
            vec![
                "eval",
                "--q-rad=-0.6,1.6,1.5",
                "--qd-rad-s=0,0,0",
                "--inputs",
                "tau1=1,tau1=2",
            ],
            "`tau1` is given twice",
        ),
        (
            vec![
                "eval",
                "--q-rad=-0.6,1.6,1.5",
                "--qd-rad-s=0,0,0",
                "--inputs",
                "tau1=1,,tau2=2",
            ],
            "an empty entry",
        ),
        (
            vec!["params", "--set", "d=0.3", "--set", "d=0.2"],
            "`d` is given twice",
        ),
        (
            vec!["eval", "--q-rad=-0.6,1.6,1.5", "--qd-rad-s=1e155,0,0"],
            "too large for f64",
        ),
        // The track out of reach: named where Newton's method started, not where it ended.
        (
            vec![
                "eval",
                "--q-rad=-0.6,1.6,1.5",
                "--qd-rad-s=0,0,0",
                "--set",
                "d=5",
            ],
            "cannot be met at theta2 = 1.6 rad",
        ),
    ] {
        let err = run(&args).unwrap_err();
        assert!(err.contains(needle), "{args:?}: {err}");
    }
    // The same lift from a TOML file: the same result.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("press.toml");
    std::fs::write(
        &file,
        "q0_rad = [-0.6, 1.6, 1.5]\nend = \"lockout:theta1,theta2\"\nlaw = \"wrist-holds\"\n\
         [inputs]\ntau1 = 45\ntau2 = -30\nf_tri = 150\n",
    )
    .unwrap();
    let from_file = run(&["simulate", "--lift", file.to_str().unwrap()]).unwrap();
    let w: serde_json::Value = serde_json::from_str(&from_file).unwrap();
    assert_eq!(w["duration_s"], v["duration_s"]);
    // A start a whole turn away is the same posture, and the same lift.
    let turned = run(&[
        &["simulate", "--q0-rad=5.683185307179586,1.6,1.5"],
        &PRESS[2..],
    ]
    .concat())
    .unwrap();
    let w: serde_json::Value = serde_json::from_str(&turned).unwrap();
    let (a, b) = (
        w["duration_s"].as_f64().unwrap(),
        v["duration_s"].as_f64().unwrap(),
    );
    assert!(
        w["outcome"] == "completed" && (a - b).abs() <= 1e-9 * b,
        "{a} s against {b} s"
    );
    std::fs::write(
        &file,
        "q0_rad = [-0.6, 1.6, 1.5]\nend = \"lockout:theta1,theta2\"\n[inputs]\nf_tri = -5\n",
    )
    .unwrap();
    let e = run(&["simulate", "--lift", file.to_str().unwrap()]).unwrap_err();
    assert!(e.contains("the muscle tension `f_tri` = -5 N"), "{e}");
    std::fs::write(&file, "q0_rad = [-0.6, 1.6, 1.5]\nends = \"x\"\n").unwrap();
    let e = run(&["simulate", "--lift", file.to_str().unwrap()]).unwrap_err();
    assert!(e.contains("unknown field `ends`"), "{e}");
    let latex = run(&["equations", "--format", "latex"]).unwrap();
    assert!(latex.contains("\\ddot"), "LaTeX of the equations");
    // A trailing comma is nothing.
    let params = run(&["params", "--set", "d=0.2,"]).unwrap();
    assert!(params.contains("\"d\":0.2"), "{params}");
}

#[test]
fn the_least_norm_torques_hold_the_redundant_chain_still() {
    use liftchain::analysis::chain_statics::{Sharing, static_torques};
    let p = example::params();
    let (q, _) = liftchain::simulate::start_on_constraints::<model::Model>(&p, &Q0, None).unwrap();
    let tensions = [0.0, 0.0, 0.0, 150.0];
    let s = static_torques::<model::Model>(&p, &q, &tensions, 3, &Sharing::MinimumNorm).unwrap();
    assert_eq!(s.inputs[3], 150.0, "the tension is given, not found");
    let (mut qdd, mut lambda) = ([0.0; 3], [0.0; 1]);
    model::Model::forward_dynamics(&p, &q, &[0.0; 3], &s.inputs, &mut qdd, &mut lambda).unwrap();
    assert!(qdd.iter().all(|a| a.abs() <= 1e-9), "{qdd:?}");
    assert!((lambda[0] - s.lambda_n[0]).abs() <= 1e-9 * lambda[0].abs().max(1.0));
    // Least: the torques that hold the chain are s.inputs plus any z in the null space of the
    // torques' map to q̈ at rest; the least-norm set is orthogonal to z, and every other
    // holding set is longer.
    let qdd_of = |tau: &[f64]| {
        let u = [tau[0], tau[1], tau[2], 150.0];
        let (mut qdd, mut lambda) = ([0.0; 3], [0.0; 1]);
        model::Model::forward_dynamics(&p, &q, &[0.0; 3], &u, &mut qdd, &mut lambda).unwrap();
        SVector::<f64, 3>::from(qdd)
    };
    let star = SVector::<f64, 3>::from_column_slice(&s.inputs[..3]);
    let response = liftchain::nalgebra::Matrix3::from_columns(
        &[0, 1, 2].map(|j| qdd_of((star + SVector::<f64, 3>::ith(j, 1.0)).as_slice())),
    );
    let svd = response.svd(false, true);
    let z = svd.v_t.unwrap().row(2).transpose();
    assert!(
        svd.singular_values[2] <= 1e-9 * svd.singular_values[0],
        "{svd:?}"
    );
    assert!(
        star.dot(&z).abs() <= 1e-9 * star.norm(),
        "{} against z = {z}",
        star
    );
    for t in [-0.5, 0.5] {
        let other = star + z * (t * star.norm());
        assert!(qdd_of(other.as_slice()).norm() <= 1e-9, "it holds too");
        assert!(other.norm() > star.norm() * 1.05);
    }
    // Two degrees of freedom: a fixed ratio between three torques cannot hold it in general.
    let e = static_torques::<model::Model>(
        &p,
        &q,
        &tensions,
        3,
        &Sharing::Ratios(vec![1.0, -0.5, 0.1]),
    )
    .unwrap_err();
    assert!(e.to_string().contains("one degree of freedom"), "{e}");
}

/// The capacity law on a chain of the user's declaring: the gymnast rows on the three-link
/// press's shoulder (the bench's map, φ = π/2 − θ1) and elbow (φ = θ2 − θ1), the wrist held
/// by the example's spring-damper, the muscle slack.
struct CapacityAndWrist {
    capacity: Capacity,
    q0: [f64; 3],
}

impl CapacityAndWrist {
    /// The wrist's torque of the example's `wrist-holds` law, about no torque of its own.
    fn wrist(&self, q: &[f64], qd: &[f64], u: &mut [f64]) {
        let mut held = [0.0; 4];
        example::wrist_holds(&[0.0; 4], &self.q0, 0.0, q, qd, &mut held);
        u[2] = held[2];
    }
}

impl TorqueLaw for CapacityAndWrist {
    fn inputs(&self, t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        self.capacity.inputs(t, q, qd, u);
        self.wrist(q, qd, u);
    }
    fn switches(&self) -> usize {
        self.capacity.switches()
    }
    fn switching(&self, t: f64, q: &[f64], qd: &[f64], g: &mut [f64]) {
        self.capacity.switching(t, q, qd, g);
    }
    fn inputs_held(&self, b: Branches, t: f64, q: &[f64], qd: &[f64], s: &[f64], u: &mut [f64]) {
        self.capacity.inputs_held(b, t, q, qd, s, u);
        self.wrist(q, qd, u);
    }
}

#[test]
fn a_capacity_law_drives_the_joints_of_a_declared_chain() {
    let p = example::params();
    let q0 = start(&p);
    let index = |names: &[&str], name: &str| names.iter().position(|n| *n == name).unwrap();
    let (coord, input) = (
        |name| index(model::Model::COORDINATES, name),
        |name| index(model::Model::INPUTS, name),
    );
    let joint = |name, capacity, terms, angle_sign, offset_rad, torque_sign, tau| JointLaw {
        joint: name,
        capacity,
        input: input(tau),
        terms,
        angle_sign,
        offset_rad,
        torque_sign,
        strength_scale: 1.0,
    };
    let shoulder = joint(
        "shoulder",
        GYMNAST_SHOULDER_HORIZONTAL_ADDUCTION,
        vec![(coord("theta1"), 1.0)],
        -1.0,
        FRAC_PI_2,
        1.0,
        "tau1",
    );
    let elbow = joint(
        "elbow",
        GYMNAST_ELBOW_EXTENSION,
        vec![(coord("theta2"), 1.0), (coord("theta1"), -1.0)],
        1.0,
        0.0,
        -1.0,
        "tau2",
    );
    let capacity =
        Capacity::new::<model::Model>(vec![shoulder, elbow], Activation::Held(1.0)).unwrap();
    let law = CapacityAndWrist { capacity, q0 };
    let mut setup = setup();
    setup.options.method = Method::Radau5;
    let lift = simulate_chain::<model::Model, _>(&p, &q0, &law, &setup).unwrap();
    assert!(lift.samples.len() > 50);
    // Each sample's inputs: the capacity of each joint at its anatomical angle and velocity,
    // the shoulder's a mover torque, the elbow's an extensor; the wrist's spring-damper; the
    // muscle slack.
    let (sh, el) = (
        GYMNAST_SHOULDER_HORIZONTAL_ADDUCTION,
        GYMNAST_ELBOW_EXTENSION,
    );
    let (csh, cel) = (sh.curves().unwrap(), el.curves().unwrap());
    let e0 = lift.samples[0].kinetic_j + lift.samples[0].potential_j;
    for s in &lift.samples {
        let (q, qd) = (&s.q_rad, &s.qd_rad_s);
        let tau1 = sh.torque(&csh, FRAC_PI_2 - q[0], qd[0], 1.0);
        let tau2 = -el.torque(&cel, q[1] - q[0], -(qd[1] - qd[0]), 1.0);
        let mut wrist = [0.0; 4];
        law.wrist(q, qd, &mut wrist);
        for (got, want) in [
            (s.inputs[0], tau1),
            (s.inputs[1], tau2),
            (s.inputs[2], wrist[2]),
        ] {
            assert!(
                (got - want).abs() <= 1e-9 * want.abs(),
                "t {}: {got} vs {want}",
                s.t_s
            );
        }
        assert_eq!(s.inputs[3], 0.0, "t {}", s.t_s);
        let balance = s.kinetic_j + s.potential_j - e0 - s.work_j;
        assert!(
            balance.abs() <= 1e-8 * lift.end.work_j.abs(),
            "t {}: {balance} J",
            s.t_s
        );
    }
    assert_eq!(lift.outcome, Outcome::Completed);
    // The wrapper hands the simulator the law's switches: the same lift with them hidden
    // ends at the same instant, in more right-hand sides.
    let hidden = |t: f64, q: &[f64], qd: &[f64], u: &mut [f64]| law.inputs(t, q, qd, u);
    let plain = simulate_chain::<model::Model, _>(&p, &q0, &hidden, &setup).unwrap();
    assert!(
        (plain.end.t_s - lift.end.t_s).abs() <= 1e-9,
        "{} s against {} s",
        plain.end.t_s,
        lift.end.t_s
    );
    assert!(
        plain.evaluations > lift.evaluations,
        "{} against {}",
        plain.evaluations,
        lift.evaluations
    );
}
