// A misspelt property, body, point or coordinate gets the nearest known name.
liftchain::model! {
    pub mod press {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
        link forearm { angle: theta2, mass: m2, lenght: l2, com: lc2, inertia: i2 }
        joint shoulder: base -> upper_arm, torque tau1;
        joint elbow: upper_am -> forearm, torque tau2;
        constraint bar_track: froearm.ned.x == d, force rx;
        independent thta1;
    }
}

fn main() {}
