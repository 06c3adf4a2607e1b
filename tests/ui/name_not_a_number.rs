// A link angle is a coordinate and a torque an input: each is a name, never a number.
liftchain::model! {
    pub mod press {
        gravity g;
        link upper_arm { angle: 0.5, mass: m1, length: l1, com: lc1, inertia: i1 }
        joint shoulder: base -> upper_arm, torque 10;
        independent -theta1;
    }
}

fn main() {}
