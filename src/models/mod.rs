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

crate::model! {
    /// The article's press moved by line muscles instead of joint torques, in the sagittal
    /// plane of an overhead press (x anterior, y up, the shoulder at the origin): the
    /// anterior deltoid and the clavicular pectoralis major across the shoulder, the three
    /// triceps heads across the elbow (the long head across both), their attachments and via
    /// points from a published shoulder model (`docs/parameters.md`). Each line is one
    /// straight segment of a muscle's path; `liftchain::hill` puts the muscles' tensions on
    /// them. The joint torques `tau1` and `tau2` stay for anything else at the joints.
    pub mod hill_press {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
        link forearm { angle: theta2, mass: m2, length: l2, com: lc2, inertia: i2 }
        joint shoulder: base -> upper_arm, torque tau1;
        joint elbow: upper_arm -> forearm, torque tau2;
        muscle deltoid_anterior: base(delt_x, delt_y) -> upper_arm(delt_a, delt_c), tension f_delt;
        muscle pectoralis_clavicular: base(pec_x, pec_y) -> upper_arm(pec_a, pec_c), tension f_pec;
        muscle triceps_long_shoulder: base(tlo_x, tlo_y) -> upper_arm(tl2_a, tl2_c), tension f_tl_shoulder;
        muscle triceps_long_over: upper_arm(tl3_a, tl3_c) -> forearm(tli_a, tli_c), tension f_tl_over;
        muscle triceps_lateral_over: upper_arm(tat2_a, tat2_c) -> forearm(tli_a, tli_c), tension f_tat_over;
        muscle triceps_medial_over: upper_arm(tm3_a, tm3_c) -> forearm(tmi_a, tmi_c), tension f_tm_over;
        constraint bar_track: forearm.end.x == d, force rx;
        independent theta1;
    }
}
