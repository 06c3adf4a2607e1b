// A second `gravity` is a mistake on the second one, naming the first: neither silently wins.
liftchain::model! {
    pub mod press {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
        joint shoulder: base -> upper_arm, torque tau1;
        gravity g2;
    }
}

fn main() {}
