// A muscle whose two ends are one point has no direction to pull in: the derivation's
// error (its length is identically zero) says so, at the muscle, not the whole model.
liftchain::model! {
    mod arm {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
        joint shoulder: base -> upper_arm, torque tau1;
        muscle knot: base(0, 0) -> upper_arm(0, 0), tension f;
    }
}

fn main() {}
