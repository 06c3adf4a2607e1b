//! Body segments from de Leva (1996) and the subject they are scaled to, and the press's
//! parameters built from them: segment masses, centres of mass and inertias, with half the
//! bar (M) added to link 2 as the model defines.

use serde::{Deserialize, Serialize};

use super::{G, ParamsError, Scenario};
use crate::models::two_link_press::Params;

/// One body segment in de Leva (1996), Table 4, males: mass as a fraction of body mass,
/// centre of mass and radius of gyration (sagittal axis) as fractions of segment length
/// from the proximal endpoint, and the mean segment length of the sample (stature 1.741 m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    pub mass_fraction: f64,
    pub com_fraction: f64,
    pub gyration_fraction: f64,
    pub mean_length_m: f64,
}

/// Reference: P. de Leva, "Adjustments to Zatsiorsky–Seluyanov's segment inertia parameters",
/// J. Biomech. 29(9):1223–1230, 1996, Table 4 (males). Upper arm: shoulder → elbow joint
/// centres; forearm: elbow → wrist; hand: wrist → 3rd metacarpale.
pub const UPPER_ARM: Segment = Segment {
    mass_fraction: 0.0271,
    com_fraction: 0.5772,
    gyration_fraction: 0.285,
    mean_length_m: 0.2817,
};
pub const FOREARM: Segment = Segment {
    mass_fraction: 0.0162,
    com_fraction: 0.4574,
    gyration_fraction: 0.276,
    mean_length_m: 0.2689,
};
pub const HAND: Segment = Segment {
    mass_fraction: 0.0061,
    com_fraction: 0.7900,
    gyration_fraction: 0.628,
    mean_length_m: 0.0862,
};
/// The stature of de Leva's male sample (m), which his mean segment lengths belong to.
pub const REFERENCE_STATURE_M: f64 = 1.741;

/// The stated subject whose segment masses and inertias the table gives.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Subject {
    pub body_mass_kg: f64,
    pub stature_m: f64,
}

/// An 80 kg, 1.80 m adult male: a trained recreational lifter (an assumption of this
/// project, stated in `docs/parameters.md`; the article does not print its subject).
pub const SUBJECT: Subject = Subject {
    body_mass_kg: 80.0,
    stature_m: 1.80,
};

/// The press's parameters for given link lengths (m): segment masses, centres of mass and
/// inertias from the table, scaled to the subject. Link 2 is forearm + hand + M, the bar at
/// the hand's centre of mass (the grip in the palm), so the forearm is l2 less the
/// wrist-to-hand-centre distance.
pub fn segment_params(
    (l1, l2): (f64, f64),
    scenario: &Scenario,
    subject: &Subject,
) -> Result<Params, ParamsError> {
    let positive = |x: f64| x > 0.0 && x.is_finite();
    if !(positive(subject.body_mass_kg) && positive(subject.stature_m)) {
        return Err(ParamsError::Subject(*subject));
    }
    if !(scenario.bar_half_mass_kg >= 0.0 && scenario.bar_half_mass_kg.is_finite()) {
        return Err(ParamsError::BarMass(scenario.bar_half_mass_kg));
    }
    let scale = subject.stature_m / REFERENCE_STATURE_M;
    let hand_length = HAND.mean_length_m * scale;
    let grip = HAND.com_fraction * hand_length;
    let forearm_length = l2 - grip;
    if !(l1 > 0.0 && forearm_length > 0.0) {
        return Err(ParamsError::Lengths {
            l1_m: l1,
            l2_m: l2,
            grip_m: grip,
        });
    }
    let mass = |s: &Segment| s.mass_fraction * subject.body_mass_kg;
    let (m_upper, m_fore, m_hand, m_bar) = (
        mass(&UPPER_ARM),
        mass(&FOREARM),
        mass(&HAND),
        scenario.bar_half_mass_kg,
    );
    let lc1 = UPPER_ARM.com_fraction * l1;
    let i1 = m_upper * (UPPER_ARM.gyration_fraction * l1).powi(2) + m_upper * lc1 * lc1;
    let fore_com = FOREARM.com_fraction * forearm_length;
    let m2 = m_fore + m_hand + m_bar;
    let lc2 = (m_fore * fore_com + (m_hand + m_bar) * l2) / m2;
    let i2 = m_fore * ((FOREARM.gyration_fraction * forearm_length).powi(2) + fore_com * fore_com)
        + m_hand * ((HAND.gyration_fraction * hand_length).powi(2) + l2 * l2)
        + m_bar * l2 * l2;
    let p = Params {
        g: G,
        m1: m_upper,
        l1,
        lc1,
        i1,
        m2,
        l2,
        lc2,
        i2,
        d: scenario.d_m,
    };
    p.validate()?;
    Ok(p)
}
