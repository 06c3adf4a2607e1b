//! The article's numbers, once: the inputs and results Evangelista, Rum, Picerno & Biscarini
//! (2025, J. Funct. Morphol. Kinesiol. 10(3):322, doi:10.3390/jfmk10030322) report. The
//! scenarios (`params`) take their inputs from here, `paper` compares against the results,
//! and the tests read both. Units are the article's (cm, degrees, units of Mg), as printed;
//! `docs/reproduction.md` puts them beside ours.

/// The article, as the documents the program writes cite it.
pub const CITATION: &str = "Evangelista, Rum, Picerno & Biscarini, J. Funct. Morphol. Kinesiol. \
                            10(3):322 (2025), doi:10.3390/jfmk10030322";

/// A scenario as the article gives it: the inputs and the reported bar range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScenarioRow {
    /// The grip: the track's distance from the shoulder (cm).
    pub d_cm: f64,
    /// The upper arm's angle at the start (degrees), the half bar (kg), and the bar's
    /// height at the start and at full extension (cm).
    pub theta1_0_deg: f64,
    pub bar_half_mass_kg: f64,
    pub start_cm: f64,
    pub end_cm: f64,
    /// The elbow-assisted torque ratio τ2 = k τ1 of its dynamics figures, and how it prints it.
    pub assisted_ratio: f64,
    pub assisted_label: &'static str,
    /// Whether the article prints this press's dynamics numbers (the bench press only).
    pub dynamics_printed: bool,
}

/// The bench press: d = 25 cm, θ1(0) = −45°, M = 50 kg, bar from 9 to 59 cm, τ2 = −τ1/2.
pub const BENCH_PRESS: ScenarioRow = ScenarioRow {
    d_cm: 25.0,
    theta1_0_deg: -45.0,
    bar_half_mass_kg: 50.0,
    start_cm: 9.0,
    end_cm: 59.0,
    assisted_ratio: -0.5,
    assisted_label: "τ2 = −τ1/2",
    dynamics_printed: true,
};

/// The overhead press: d = 10 cm, θ1(0) = −60°, M = 33.3 kg, bar from 4 to 63 cm, τ2 = −2τ1/3.
pub const OVERHEAD_PRESS: ScenarioRow = ScenarioRow {
    d_cm: 10.0,
    theta1_0_deg: -60.0,
    bar_half_mass_kg: 33.3,
    start_cm: 4.0,
    end_cm: 63.0,
    assisted_ratio: -2.0 / 3.0,
    assisted_label: "τ2 = −2τ1/3",
    dynamics_printed: false,
};

/// Statics (Fig. 3d): the local maximum of τ1,eq with τ2 = −τ1/2 is "about 40 %" lower than
/// with τ2 = 0, at d = 25 cm.
pub const MAXIMUM_DROP_PERCENT: f64 = 40.0;

/// The critical grip d* with τ2 = 0 (Fig. 4, cm).
pub const CRITICAL_GRIP_CM: f64 = 37.0;
/// The critical grip d* with τ2 = −τ1/2 (Fig. 4, cm).
pub const CRITICAL_GRIP_ASSISTED_CM: f64 = 27.0;

/// The bench press with τ2 = 0 (Fig. 5a–b): the sticking threshold τ1*, above which the
/// velocity rises monotonically (units of Mg).
pub const STICKING_THRESHOLD_MG: f64 = 0.34;
/// The bench press with τ2 = 0: the failure threshold (units of Mg).
pub const FAILURE_THRESHOLD_MG: f64 = 0.3112;

/// The bench press with τ2 = −τ1/2 (Fig. 5c–d): the maximal load, the article's validation
/// lift (units of Mg).
pub const MAXIMAL_LOAD_ASSISTED_MG: f64 = 0.22484;
/// The bench press with τ2 = −τ1/2: the "transition" (units of Mg).
pub const TRANSITION_ASSISTED_MG: f64 = 0.2271;

/// The first velocity peak and the sticking minimum of a near-maximal lift.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extrema {
    /// The first peak's velocity (m/s) and height (cm).
    pub peak_mps: f64,
    pub peak_cm: f64,
    /// The sticking minimum's height (cm).
    pub minimum_cm: f64,
}

/// With τ2 = 0: a peak of about 0.6 m/s at 24 cm, the minimum at 47 cm.
pub const EXTREMA: Extrema = Extrema {
    peak_mps: 0.6,
    peak_cm: 24.0,
    minimum_cm: 47.0,
};

/// With τ2 = −τ1/2: a peak of about 0.15 m/s at 19 cm, the minimum at 32 cm.
pub const EXTREMA_ASSISTED: Extrema = Extrema {
    peak_mps: 0.15,
    peak_cm: 19.0,
    minimum_cm: 32.0,
};

/// The medians of the cDTW similarity between model and measured 1RM curves (Fig. 7), by
/// phase.
pub const SIMILARITY_MEDIANS: [(&str, f64); 3] = [
    ("pre-sticking", 0.962),
    ("sticking", 0.949),
    ("post-sticking", 0.881),
];

/// Every number above, in the order the report first shows it: what a complete report
/// carries in its `article` column.
pub fn numbers() -> Vec<f64> {
    let scenario = |s: &ScenarioRow| {
        [
            s.d_cm,
            s.theta1_0_deg,
            s.bar_half_mass_kg,
            s.start_cm,
            s.end_cm,
        ]
    };
    let extrema = |e: &Extrema| [e.peak_mps, e.peak_cm, e.minimum_cm];
    let mut all = Vec::new();
    all.extend(scenario(&BENCH_PRESS));
    all.extend(scenario(&OVERHEAD_PRESS));
    all.extend([
        MAXIMUM_DROP_PERCENT,
        CRITICAL_GRIP_CM,
        CRITICAL_GRIP_ASSISTED_CM,
        STICKING_THRESHOLD_MG,
        FAILURE_THRESHOLD_MG,
    ]);
    all.extend(extrema(&EXTREMA));
    all.extend([MAXIMAL_LOAD_ASSISTED_MG, TRANSITION_ASSISTED_MG]);
    all.extend(extrema(&EXTREMA_ASSISTED));
    all.extend(SIMILARITY_MEDIANS.map(|(_, m)| m));
    all
}
