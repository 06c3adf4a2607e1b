liftchain::model! {
    pub mod press {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
        link forearm { angle: theta2, mass: m2, length: l2, com: lc2, inertia: i2 }
        joint shoulder: base -> upper_arm, torque tau1;
        joint elbow: upper_arm -> forearm, torque tau2;
        muscle deltoid: base(ax, ay) -> upper_arm(bx, by), tension f;
        muscle triceps: upper_arm(cx, cy) -> forearm(dx, dy), tension f;
    }
}

fn main() {}
