// A value is one name or one number; the rest of the item, and of the model, still parses.
liftchain::model! {
    pub mod press {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: 2 * l1, com: lc1, inertia: i1 }
        joint shoulder: base -> upper_arm, torque tau1;
        constraint track: upper_arm.end.x == "d", force rx;
    }
}

fn main() {}
