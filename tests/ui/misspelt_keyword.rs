// A misspelt keyword gets the nearest one.
liftchain::model! {
    pub mod press {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
        jiont shoulder: base -> upper_arm, torque tau1;
    }
}

fn main() {}
