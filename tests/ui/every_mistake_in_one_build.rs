// A bad value in one item does not hide the mistakes in the others: the literal, the
// misspelt body, the property given twice and the `independent` are reported together.
liftchain::model! {
    pub mod press {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: 0.3f32, com: lc1, inertia: i1 }
        link forearm { angle: theta2, mass: m2, mass: m3, length: l2, com: lc2, inertia: i2 }
        joint shoulder: base -> upper_arm, torque tau1;
        joint elbow: upper_arm -> fore_arm, torque tau2;
        constraint bar_track: forearm.end.x == d, force rx;
        independent phi;
    }
}

fn main() {}
