// A length is positive: `-l2` cannot be one. (A coordinate or a locus may be `-name`.)
liftchain::model! {
    pub mod press {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
        link forearm { angle: theta2, mass: m2, length: -l2, com: lc2, inertia: i2 }
        joint shoulder: base -> upper_arm, torque tau1;
        joint elbow: upper_arm -> forearm, torque tau2;
        constraint bar_track: forearm(l2, -w).x == -d, force rx;
    }
}

fn main() {}
