// Every value is an f64: a type suffix is a mistake at the literal, not dropped silently.
liftchain::model! {
    pub mod press {
        gravity g;
        link upper_arm { angle: theta1, mass: 2.5f32, length: l1, com: lc1, inertia: i1 }
        joint shoulder: base -> upper_arm, torque tau1;
        muscle deltoid: base(0.1, 3u8) -> upper_arm(0.05, 0), tension f;
    }
}

fn main() {}
