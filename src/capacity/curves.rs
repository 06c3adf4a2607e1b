//! The normalised curves of a joint's torque capacity, each 1 at its defining point: the
//! active torque–angle curve f_A, the torque–velocity curve f_V and the passive torque f_P.
//! They are the analytic curves whose defining points the published parameters give, the
//! ones rbdl's `TorqueMuscleFunctionFactory` fits its quintic Bézier curves to (Millard
//! et al.; `docs/parameters.md`): a Gaussian, Hill's hyperbola, an exponential.

/// The exponent c of the passive curve (e^{cx} − 1 − cx)/(e^c − 1 − c): its slope at the
/// one-norm angle, c (e^c − 1)/(e^c − 1 − c), is 4.6 per (one-norm − zero) angle, rbdl's
/// `stiffnessAtOneNormTorque`; at the zero angle its value and slope are 0, as rbdl's
/// curve's are, so that the torque has no kink where it starts.
pub const PASSIVE_EXPONENT: f64 = 4.335_336_800_382_286;

/// e^c − 1 − c of the passive curve's exponent, its value at the one-norm angle before
/// normalising (a test checks it against its computation).
const PASSIVE_AT_ONE: f64 = 71.015_332_694_145_16;

/// The passive curve's slope at the one-norm angle, per (one-norm − zero) angle.
pub const PASSIVE_STIFFNESS_AT_ONE: f64 = 4.6;

/// f_A = exp(−z²/2) at z = (φ − φ_opt)/σ: 1 at the angle of peak active torque φ_opt (rad),
/// σ (rad) its width.
pub fn active_angle(z: f64) -> f64 {
    (-0.5 * z * z).exp()
}

/// The shape constants of a torque–velocity curve, from its value at half the maximal
/// concentric velocity (`half`, in (0, ½)) and its eccentric plateau (`plateau` > 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocityShape {
    /// 1/k of the concentric hyperbola (1 − w)/(1 + w/k), k being Hill's a/F₀ (= b/v_max).
    pub inv_k: f64,
    /// The eccentric plateau, the value at and beyond w = −1.
    pub plateau: f64,
    /// 1/k_e of the eccentric hyperbola, chosen so that its slope at w = 0 is the
    /// concentric side's: the curve is C¹ through the isometric point.
    pub inv_ke: f64,
}

impl VelocityShape {
    /// The shape through f_V(½) = `half` and f_V(−1) = `plateau`; `None` where no curve of
    /// this family passes through them (half outside (0, ½), plateau not above 1).
    pub fn new(half: f64, plateau: f64) -> Option<VelocityShape> {
        if !(half > 0.0 && half < 0.5 && plateau > 1.0 && plateau.is_finite()) {
            return None;
        }
        let inv_k = (1.0 - 2.0 * half) / half;
        // The eccentric branch is finite and decreasing on [−1, 0] for any 1/k_e > −1, which
        // holds for every plateau above 1.
        let inv_ke = (1.0 + inv_k) / (plateau - 1.0) - 1.0;
        Some(VelocityShape {
            inv_k,
            plateau,
            inv_ke,
        })
    }

    /// f_V(w), w the concentric (shortening-positive) velocity over the maximal one: Hill's
    /// (1 − w)/(1 + w/k) for 0 ≤ w ≤ 1 and 0 beyond; for −1 ≤ w < 0,
    /// E − (E − 1)(1 + w)/(1 − w/k_e), rising to the plateau E, and E beyond.
    pub fn at(&self, w: f64) -> f64 {
        self.on(VelocityBranch::of(w), w)
    }

    /// The formula of `branch` at w, continued past the branch's ends: each hyperbola's
    /// denominator is kept above half its least value on its own branch (1 for the
    /// concentric one, min(1, 1 + 1/k_e) for the eccentric one), so that a trial step
    /// overshooting a join meets no pole (the eccentric one's, at w = k_e, can lie close
    /// past w = 0).
    pub fn on(&self, branch: VelocityBranch, w: f64) -> f64 {
        match branch {
            VelocityBranch::Stalled => 0.0,
            VelocityBranch::Concentric => (1.0 - w) / (1.0 + w * self.inv_k).max(0.5),
            VelocityBranch::Eccentric => {
                // (Above 1e-12 too, for a plateau so high that 1 + 1/k_e rounds to 0.)
                let floor = (0.5 * (1.0 + self.inv_ke).min(1.0)).max(1e-12);
                let rise = (1.0 + w) / (1.0 - w * self.inv_ke).max(floor);
                self.plateau - (self.plateau - 1.0) * rise
            }
            VelocityBranch::Plateau => self.plateau,
        }
    }
}

/// The four branches of the torque–velocity curve, split at w = −1, 0 and 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VelocityBranch {
    /// w ≤ −1: the eccentric plateau.
    Plateau,
    /// −1 < w < 0: lengthening.
    Eccentric,
    /// 0 ≤ w < 1: shortening, Hill's hyperbola.
    Concentric,
    /// w ≥ 1: faster than the maximal shortening velocity, no active torque.
    Stalled,
}

impl VelocityBranch {
    /// The points that split the branches, in w: the switches of a held branch.
    pub const JOINS: [f64; 3] = [-1.0, 0.0, 1.0];

    /// The branch w falls on.
    pub fn of(w: f64) -> VelocityBranch {
        VelocityBranch::above([w > -1.0, w >= 0.0, w >= 1.0])
    }

    /// The branch whose joins w has passed: `passed[i]` where w is above `JOINS[i]`.
    pub fn above(passed: [bool; 3]) -> VelocityBranch {
        match passed {
            [_, _, true] => VelocityBranch::Stalled,
            [_, true, _] => VelocityBranch::Concentric,
            [true, _, _] => VelocityBranch::Eccentric,
            _ => VelocityBranch::Plateau,
        }
    }
}

/// The three branches of the passive curve, split at x = 0 and 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PassiveBranch {
    /// x ≤ 0: the joint short of its zero-torque angle.
    Slack,
    /// 0 < x ≤ 1: the exponential.
    Rising,
    /// x > 1: held at the one-norm torque.
    Held,
}

impl PassiveBranch {
    /// The points that split the branches, in x.
    pub const JOINS: [f64; 2] = [0.0, 1.0];

    /// The branch x falls on.
    pub fn of(x: f64) -> PassiveBranch {
        PassiveBranch::above([x > 0.0, x > 1.0])
    }

    /// The branch whose joins x has passed.
    pub fn above(passed: [bool; 2]) -> PassiveBranch {
        match passed {
            [_, true] => PassiveBranch::Held,
            [true, _] => PassiveBranch::Rising,
            _ => PassiveBranch::Slack,
        }
    }
}

/// f_P at x = (φ − φ_zero)/(φ_one − φ_zero), 0 up to the zero-torque angle and 1 at the
/// one-norm angle (so either way round in φ): (e^{cx} − 1 − cx)/(e^c − 1 − c) on [0, 1], C¹
/// at x = 0; beyond the one-norm angle, which the source's data do not reach, held at 1 (rbdl
/// extrapolates its curve linearly there, which at the bench's start would give 1.57 τ_max).
pub fn passive(x: f64) -> f64 {
    passive_on(PassiveBranch::of(x), x)
}

/// The passive curve's formula of `branch` at x, continued past the branch's ends: the
/// exponential, whose argument is kept within x ∈ [−2, 3] (far beyond its own branch).
/// e^{cx} − 1 − cx by `exp`, not `exp_m1` (three times its time): near x = 0 the difference
/// loses its relative precision but not its absolute one, within 3e-16 of the curve's
/// value at its one-norm angle (a test holds it); held at 0 or above, as the exact form
/// is, where rounding would take it a hair below.
pub fn passive_on(branch: PassiveBranch, x: f64) -> f64 {
    match branch {
        PassiveBranch::Slack => 0.0,
        PassiveBranch::Rising => {
            let cx = PASSIVE_EXPONENT * x.clamp(-2.0, 3.0);
            ((cx.exp() - 1.0 - cx) / PASSIVE_AT_ONE).max(0.0)
        }
        PassiveBranch::Held => 1.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_passive_exponent_gives_rbdls_stiffness_at_one() {
        let c = PASSIVE_EXPONENT;
        assert!((PASSIVE_AT_ONE - (c.exp_m1() - c)).abs() <= 2.0 * f64::EPSILON * PASSIVE_AT_ONE);
        let slope = c * c.exp_m1() / (c.exp_m1() - c);
        assert!((slope - PASSIVE_STIFFNESS_AT_ONE).abs() < 1e-12, "{slope}");
        // Its slope at the one-norm angle is rbdl's, and past it the curve holds its value;
        // at the zero angle its value and slope are 0.
        let h = 1e-7;
        let left = (passive(1.0) - passive(1.0 - h)) / h;
        assert!((left - PASSIVE_STIFFNESS_AT_ONE).abs() < 1e-5, "{left}");
        assert_eq!(passive(1.3), 1.0);
        assert!(passive(h) / h < 1e-5);
        assert!((passive(1.0) - 1.0).abs() < 1e-15);
        assert_eq!(passive(-0.5), 0.0);
        // By exp, within 3e-16 of the form by exp_m1 (accurate near 0) over the branch and,
        // relative to its value, where it is continued past its ends (x in [−2, 3]); never
        // below 0, as close to 0 as rounding goes.
        let tiny = [1e-300, 1e-17, 1e-12, 1e-7]
            .into_iter()
            .flat_map(|x| [x, -x]);
        let range = (0..=10_000).map(|i| -2.0 + 5.0 * i as f64 / 10_000.0);
        for x in tiny.chain(range) {
            let cx = c * x;
            let accurate = (cx.exp_m1() - cx) / PASSIVE_AT_ONE;
            let ours = passive_on(PassiveBranch::Rising, x);
            assert!(ours >= 0.0, "at {x}: {ours}");
            let tolerance = if (0.0..=1.0).contains(&x) {
                3e-16
            } else {
                4.0 * f64::EPSILON * accurate.max(1.0)
            };
            assert!((ours - accurate).abs() <= tolerance, "at {x}");
        }
    }

    #[test]
    fn each_branch_meets_its_neighbours_and_stays_finite_past_them() {
        use PassiveBranch as P;
        use VelocityBranch as V;
        let v = VelocityShape::new(0.189_676, 1.317_09).unwrap();
        let pairs = [(V::Plateau, V::Eccentric), (V::Eccentric, V::Concentric)];
        for (join, (below, above)) in VelocityBranch::JOINS.iter().zip(pairs) {
            assert!(
                (v.on(below, *join) - v.on(above, *join)).abs() < 1e-15,
                "{join}"
            );
        }
        assert!(v.on(V::Concentric, 1.0).abs() < 1e-15);
        assert!((passive_on(P::Rising, 1.0) - 1.0).abs() < 1e-15);
        assert_eq!(passive_on(P::Rising, 0.0), 0.0);
        // The branches the joins' sides name are the ones the values fall on.
        for i in -300..=300 {
            let w = i as f64 / 100.0 + 0.005;
            let sides = VelocityBranch::JOINS.map(|j| w - j >= 0.0);
            assert_eq!(VelocityBranch::above(sides), VelocityBranch::of(w), "{w}");
            let sides = PassiveBranch::JOINS.map(|j| w - j >= 0.0);
            assert_eq!(PassiveBranch::above(sides), PassiveBranch::of(w), "{w}");
        }
        // Continued past their joins (a trial step overshooting), each stays of the curve's
        // size nearby, and finite far off.
        for i in -200..=200 {
            let w = i as f64 / 100.0;
            for b in [V::Eccentric, V::Concentric] {
                assert!(v.on(b, w).abs() <= 10.0, "{b:?} at {w}: {}", v.on(b, w));
            }
        }
        for x in [-1e6, -50.0, -2.0, 2.0, 50.0, 1e6] {
            for b in [V::Plateau, V::Eccentric, V::Concentric, V::Stalled] {
                assert!(v.on(b, x).is_finite(), "{b:?} at {x}");
            }
            for b in [P::Slack, P::Rising, P::Held] {
                assert!(passive_on(b, x).is_finite(), "{b:?} at {x}");
            }
        }
    }

    #[test]
    fn the_velocity_curve_holds_its_defining_points() {
        let v = VelocityShape::new(0.189_676, 1.317_09).unwrap();
        assert!((v.at(0.0) - 1.0).abs() < 1e-15);
        assert!(v.at(1.0).abs() < 1e-15);
        assert!((v.at(0.5) - 0.189_676).abs() < 1e-12);
        assert!((v.at(-1.0) - 1.317_09).abs() < 1e-12);
        // C¹ through w = 0, and monotone decreasing over [−1, 1].
        let h = 1e-7;
        let left = (v.at(0.0) - v.at(-h)) / h;
        let right = (v.at(h) - v.at(0.0)) / h;
        assert!(
            (left - right).abs() < 1e-5 * left.abs(),
            "{left} vs {right}"
        );
        let mut last = f64::INFINITY;
        for i in 0..=400 {
            let w = -1.0 + i as f64 / 200.0;
            assert!(v.at(w) <= last, "not decreasing at {w}");
            last = v.at(w);
        }
        assert!(VelocityShape::new(0.5, 1.3).is_none());
        assert!(VelocityShape::new(0.2, 1.0).is_none());
    }

    #[test]
    fn the_active_curve_peaks_at_its_optimum() {
        assert_eq!(active_angle(0.0), 1.0);
        assert!((active_angle(1.0) - (-0.5f64).exp()).abs() < 1e-15);
        assert!(active_angle(-0.1) < 1.0 && active_angle(0.1) < 1.0);
        assert_eq!(active_angle(-0.7), active_angle(0.7));
    }
}
