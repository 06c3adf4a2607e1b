//! The models liftchain ships, declared with its own macro.

crate::model! {
    /// The article's two-link press: upper arm and forearm (half the loaded bar, M, folded
    /// into link 2), the hand on a frictionless vertical track at distance `d` from the
    /// shoulder, joint torques `tau1` (shoulder) and `tau2` (elbow), θ1 independent with the
    /// elbow above the track line.
    pub mod two_link_press {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
        link forearm { angle: theta2, mass: m2, length: l2, com: lc2, inertia: i2 }
        joint shoulder: base -> upper_arm, torque tau1;
        joint elbow: upper_arm -> forearm, torque tau2;
        constraint bar_track: forearm.end.x == d, force rx;
        independent theta1;
    }
}
