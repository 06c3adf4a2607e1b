//! Analyses of a one-degree-of-freedom lift: the exact work–energy route, the failure and
//! sticking thresholds, the statics along the lift and the critical grip, and the three
//! phases of a simulated lift; for any chain, the static torques of a sharing rule and the
//! failure threshold of a scaled torque law.

pub mod chain_statics;
pub mod exact_lift;
pub mod phases;
pub mod statics;
pub mod thresholds;
pub mod work_energy;
