// A mass, a length and an inertia written as numbers are checked where they are written.
liftchain::model! {
    pub mod press {
        gravity -9.81;
        link upper_arm { angle: theta1, mass: 0, length: -0.3, com: -0.02, inertia: 1e-3 }
        joint shoulder: base -> upper_arm, torque tau1;
        point_mass bar: upper_arm.end, mass -20.0;
    }
}

fn main() {}
