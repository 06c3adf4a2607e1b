//! Joint torque capacity: what a joint can deliver at full or partial effort, as a function
//! of its angle and angular velocity, τ = s τ_max f_A(φ) f_V(φ̇) + τ_max f_P(φ), from a
//! published parameter set, and the torque law that drives a chain's joints at it.
//!
//! ```
//! use liftchain::actuation::Activation;
//! use liftchain::capacity::{Capacity, Press};
//! use liftchain::models::two_link_press::Model;
//! use liftchain::params::{BENCH_PRESS, Overrides};
//! use liftchain::simulate::{Options, simulate};
//!
//! // A 40 kg half bar, both joints at full activation from the start.
//! let forty = Overrides { bar_half_mass_kg: Some(40.0), ..Overrides::default() };
//! let (scenario, p) = forty.apply(&BENCH_PRESS)?;
//! let law = Capacity::press(Press::Bench, Activation::Held(1.0), [1.0, 1.0])?;
//! let lift = simulate::<Model, _>(&p, scenario.theta1_0_rad, &law, &Options::default())?;
//! assert!(lift.completed());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod curves;
mod file;
mod joint;

pub use file::{CapacityFile, RowChanges};

pub use joint::{
    ACTIVE_REACH_SIGMAS, Curves, GYMNAST_ELBOW_EXTENSION, GYMNAST_SHOULDER_FLEXION,
    GYMNAST_SHOULDER_HORIZONTAL_ADDUCTION, JointCapacity, JointLaw, SWITCHES,
};

use std::f64::consts::FRAC_PI_2;

use crate::actuation::{Activation, Branches, Clock, TorqueLaw, lift_off};
use crate::model::{ChainModel, DynamicsError, OneDofModel};
use crate::models::two_link_press::Model as PressModel;

/// A capacity law's parameters or activation that cannot be used, said in a sentence.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct CapacityError(pub String);

/// Which of the article's presses: the shoulder's anatomical angle differs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Press {
    Bench,
    Overhead,
}

impl Press {
    /// The press of a scenario's command-line name.
    pub fn of_scenario(name: &str) -> Option<Press> {
        match name {
            "bench-press" => Some(Press::Bench),
            "overhead-press" => Some(Press::Overhead),
            _ => None,
        }
    }

    /// The gymnast set's rows that drive this press: (shoulder, elbow).
    pub fn source_rows(self) -> [JointCapacity; 2] {
        let shoulder = match self {
            Press::Bench => GYMNAST_SHOULDER_HORIZONTAL_ADDUCTION,
            Press::Overhead => GYMNAST_SHOULDER_FLEXION,
        };
        [shoulder, GYMNAST_ELBOW_EXTENSION]
    }
}

/// The torque law that drives each listed joint at its capacity (every other input 0).
#[derive(Debug, Clone, PartialEq)]
pub struct Capacity {
    joints: Vec<(JointLaw, Curves)>,
    /// The activation; its lead is the rise's time at the law's t = 0: the lift starts when
    /// the bar leaves its support, some time after the excitation began.
    clock: Clock,
}

impl Capacity {
    /// The law on the chain `M` with these joints, each checked: its parameters, its strength
    /// factor, the input it drives and the map from `M`'s coordinates to its anatomical angle.
    pub fn new<M: ChainModel>(
        joints: Vec<JointLaw>,
        activation: Activation,
    ) -> Result<Capacity, CapacityError> {
        let (coordinates, inputs) = (M::COORDINATES.len(), M::INPUTS.len());
        activation.check().map_err(CapacityError)?;
        let mut checked = Vec::with_capacity(joints.len());
        for j in joints {
            j.capacity.check().map_err(CapacityError)?;
            if !(j.strength_scale > 0.0 && j.strength_scale.is_finite()) {
                return Err(CapacityError(format!(
                    "the {} strength scale must be a positive finite factor, not {}",
                    j.joint, j.strength_scale
                )));
            }
            if j.input >= inputs {
                return Err(CapacityError(format!(
                    "the {} law drives input {}, but the model has {inputs}",
                    j.joint, j.input
                )));
            }
            if let Some(&(i, _)) = j.terms.iter().find(|(i, _)| *i >= coordinates) {
                return Err(CapacityError(format!(
                    "the {} angle reads coordinate {i}, but the model has {coordinates}",
                    j.joint
                )));
            }
            let map = [j.angle_sign, j.offset_rad, j.torque_sign];
            let coefficients = j.terms.iter().map(|&(_, c)| c);
            if j.terms.is_empty() || !map.into_iter().chain(coefficients).all(f64::is_finite) {
                return Err(CapacityError(format!(
                    "the {} angle needs one coordinate term or more, and finite coefficients, signs and offset",
                    j.joint
                )));
            }
            let curves = j.capacity.curves().map_err(CapacityError)?;
            checked.push((j, curves));
        }
        Ok(Capacity {
            joints: checked,
            clock: Clock::new(activation),
        })
    }

    /// The article's press driven at the gymnast set's shoulder and elbow extension
    /// capacities, each τ_max times its `strength` factor (shoulder, elbow).
    pub fn press(
        press: Press,
        activation: Activation,
        strength: [f64; 2],
    ) -> Result<Capacity, CapacityError> {
        Capacity::press_with(press, press.source_rows(), activation, strength)
    }

    /// The article's press driven at the capacities of `rows` (shoulder, elbow: a lifter's
    /// own, `CapacityFile`), each τ_max times its `strength` factor.
    ///
    /// The anatomical angles, from the model's absolute angles (counter-clockwise from +x):
    /// - bench press, shoulder horizontal adduction: the source's angle is the horizontal
    ///   abduction from the arm pointing anteriorly, which for the supine lifter is straight
    ///   up: φ = π/2 − θ1 (90° with the upper arm level with the shoulder);
    /// - overhead press, shoulder flexion (the set has no abduction row): the angle from the
    ///   arm hanging down, φ = θ1 + π/2;
    /// - elbow extension, both presses: the flexion angle φ = θ2 − θ1 (0 at full extension).
    ///
    /// τ1 > 0 is the shoulder's mover torque; the elbow's is an extensor, τ2 < 0.
    pub fn press_with(
        press: Press,
        [shoulder_row, elbow_row]: [JointCapacity; 2],
        activation: Activation,
        strength: [f64; 2],
    ) -> Result<Capacity, CapacityError> {
        let index = |names: &[&str], name: &str| {
            names
                .iter()
                .position(|n| *n == name)
                .expect("the press declares it")
        };
        let coord = |name| index(PressModel::COORDINATES, name);
        let input = |name| index(PressModel::INPUTS, name);
        let (theta1, theta2) = (coord("theta1"), coord("theta2"));
        let (angle_sign, offset_rad) = match press {
            Press::Bench => (-1.0, FRAC_PI_2),
            Press::Overhead => (1.0, -FRAC_PI_2),
        };
        let shoulder = JointLaw {
            joint: "shoulder",
            capacity: shoulder_row,
            input: input("tau1"),
            terms: vec![(theta1, 1.0)],
            angle_sign,
            offset_rad,
            torque_sign: 1.0,
            strength_scale: strength[0],
        };
        let elbow = JointLaw {
            joint: "elbow",
            capacity: elbow_row,
            input: input("tau2"),
            terms: vec![(theta2, 1.0), (theta1, -1.0)],
            angle_sign: 1.0,
            offset_rad: 0.0,
            torque_sign: -1.0,
            strength_scale: strength[1],
        };
        Capacity::new::<PressModel>(vec![shoulder, elbow], activation)
    }

    /// The joints the law drives.
    pub fn joints(&self) -> impl Iterator<Item = &JointLaw> {
        self.joints.iter().map(|(j, _)| j)
    }

    /// The activation on the law's clock (its lead 0 unless found by `lifting_off`).
    pub fn clock(&self) -> &Clock {
        &self.clock
    }

    /// Each joint's input at the activation `s` and the state (N·m), by joint.
    pub fn joint_inputs<'a>(
        &'a self,
        s: f64,
        q: &'a [f64],
        qd: &'a [f64],
    ) -> impl Iterator<Item = (&'a JointLaw, f64)> + 'a {
        self.joints
            .iter()
            .map(move |(j, curves)| (j, j.input(curves, q, qd, s, None)))
    }

    /// Each joint's active isometric input at the activation `s` and the posture (N·m).
    pub fn active_isometric<'a>(
        &'a self,
        s: f64,
        q: &'a [f64],
    ) -> impl Iterator<Item = (&'a JointLaw, f64)> + 'a {
        self.joints
            .iter()
            .map(move |(j, curves)| (j, j.active_isometric(curves, q, s)))
    }

    /// This law started where the bar of a one-degree-of-freedom chain, at rest at `theta0`,
    /// first leaves its support (`actuation::lift_off`).
    pub fn lifting_off<M: OneDofModel>(
        mut self,
        p: &M::Params,
        theta0: f64,
    ) -> Result<Capacity, DynamicsError> {
        self.clock.lead_s = lift_off::<M>(p, theta0, &self.clock.activation, |s, q, qd, u| {
            self.write(s, q, qd, None, u)
        })?;
        Ok(self)
    }

    /// Each joint's input at activation `s`, on the branches the state falls on or on those
    /// `held`.
    fn write(&self, s: f64, q: &[f64], qd: &[f64], held: Option<Branches>, u: &mut [f64]) {
        u.fill(0.0);
        for (k, (j, curves)) in self.joints.iter().enumerate() {
            let passed = held.map(|b| b.starting_at(SWITCHES * k));
            u[j.input] += j.input(curves, q, qd, s, passed);
        }
    }
}

impl TorqueLaw for Capacity {
    fn inputs(&self, t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        self.write(self.clock.at(t), q, qd, None, u);
    }

    fn switches(&self) -> usize {
        SWITCHES * self.joints.len()
    }

    fn switching(&self, _t: f64, q: &[f64], qd: &[f64], g: &mut [f64]) {
        for ((j, curves), g) in self.joints.iter().zip(g.chunks_mut(SWITCHES)) {
            j.switching(curves, q, qd, g);
        }
    }

    fn inputs_held(
        &self,
        branches: Branches,
        t: f64,
        q: &[f64],
        qd: &[f64],
        _s: &[f64],
        u: &mut [f64],
    ) {
        self.write(self.clock.at(t), q, qd, Some(branches), u);
    }
}

/// The anatomical angles a lift's coordinates pass through that the source's curves do not
/// cover, one message per joint: the first such angle and the curves it leaves, with their
/// ranges (`docs/parameters.md`). `with_passive`: whether the law uses the passive curve (the
/// constant law does not, so that only its active curve's range counts for it).
pub fn uncovered<'q>(
    law: &Capacity,
    states: impl Iterator<Item = &'q [f64]>,
    with_passive: bool,
) -> Vec<String> {
    let left = |c: &JointCapacity, phi: f64| {
        (
            !c.active_covers(phi),
            with_passive && !c.passive_covers(phi),
        )
    };
    let mut seen: Vec<Option<f64>> = vec![None; law.joints.len()];
    for q in states {
        for (k, (j, _)) in law.joints.iter().enumerate() {
            let phi = j.angle(q);
            if seen[k].is_none() && left(&j.capacity, phi) != (false, false) {
                seen[k] = Some(phi);
            }
        }
    }
    law.joints
        .iter()
        .zip(seen)
        .filter_map(|((j, _), phi)| {
            let (c, phi) = (&j.capacity, phi?);
            let (active, passive) = left(c, phi);
            let (low, high) = c.active_range_rad();
            let curves = [
                active.then(|| {
                    format!(
                        "its active curve spans {:.1}° to {:.1}°",
                        low.to_degrees(),
                        high.to_degrees()
                    )
                }),
                passive.then(|| {
                    format!(
                        "its passive curve ends at {:.1}° (the passive torque held at τ_max beyond)",
                        c.passive_one_rad.to_degrees()
                    )
                }),
            ];
            Some(format!(
                "{}: the anatomical angle reaches {:.1}°, outside what {} covers: {}",
                j.joint,
                phi.to_degrees(),
                c.source,
                curves.into_iter().flatten().collect::<Vec<_>>().join("; ")
            ))
        })
        .collect()
}
