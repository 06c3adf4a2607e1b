//! The Hill press (`models::hill_press`): its muscles' parameters and paths, from the
//! Wu shoulder model as biorbd's `Modified_Wu_Shoulder_Model_Cycling_for_IK.bioMod` gives it
//! (pyomeca/cocofest; derived from Holzbaur et al. 2005), scaled to the press's upper arm.
//!
//! That model is planar where the press is: its shoulder and elbow turn about the thorax's
//! lateral z axis, and every body frame is aligned with the thorax's at zero angles. So the
//! x–y coordinates (x anterior, y up) of each point, taken from the shoulder's centre, are
//! the press's plane, and the z coordinates give each segment's out-of-plane offset.

use super::{Hill, HillMuscle, MusclePath, Segment, Tendon};
use crate::actuation::Activation;
use crate::models::{hill_press, two_link_press};

/// The maximal shortening velocity of every muscle, 10 optimal lengths per second (De Groote
/// et al. 2016; Holzbaur et al. 2005's arm26 model).
const MAX_VELOCITY: f64 = 10.0;

const fn muscle(name: &'static str, f0: f64, l_opt: f64, l_ts: f64, alpha: f64) -> HillMuscle {
    HillMuscle {
        name,
        max_force_n: f0,
        optimal_fibre_m: l_opt,
        tendon_slack_m: l_ts,
        pennation_rad: alpha,
        max_velocity_per_s: MAX_VELOCITY,
    }
}

/// The Wu model's muscles (`maximalForce`, `optimalLength`, `tendonSlackLength`,
/// `pennationAngle`).
pub const DELTOID_ANTERIOR: HillMuscle = muscle("DELT1", 556.8, 0.1752, 0.0313, 0.383972435439);
pub const PECTORALIS_CLAVICULAR: HillMuscle = muscle("PECM1", 983.4, 0.1025, 0.048, 0.296705972839);
pub const TRICEPS_LONG: HillMuscle = muscle("tric_long", 798.52, 0.165, 0.1484, 0.2094);
pub const TRICEPS_LATERAL: HillMuscle = muscle("tric_lat", 624.3, 0.0863, 0.1017, 0.17);
pub const TRICEPS_MEDIAL: HillMuscle = muscle("tric_med", 624.3, 0.0861, 0.0941, 0.157);

/// A point of the Wu model in the thorax frame (m).
type Point3 = [f64; 3];

/// The bodies' origins in the thorax frame at zero angles (m): the clavicle's, the
/// scapula's, the shoulder's (the humerus's) and the elbow's (the ulna's, from the humerus).
const CLAVICLE: Point3 = [0.006325, 0.00693, 0.025465];
const SCAPULA: Point3 = [-0.008005, 0.027, 0.161];
const SHOULDER: Point3 = [-0.017555, -0.007, 0.170];
const ELBOW_IN_HUMERUS: Point3 = [0.0061, -0.2904, -0.0123];

fn add(a: Point3, b: Point3) -> Point3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn distance(a: Point3, b: Point3) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// The Wu model's points, each in the thorax frame at zero angles.
struct Points {
    delt_origin: Point3,
    delt_via: Point3,
    delt_insertion: Point3,
    pec_origin: Point3,
    pec_via: Point3,
    pec_insertion: Point3,
    long_origin: Point3,
    long_p2: Point3,
    long_p3: Point3,
    long_insertion: Point3,
    lat_origin: Point3,
    lat_p2: Point3,
    med_origin: Point3,
    med_p2: Point3,
    med_p3: Point3,
    med_insertion: Point3,
}

/// The file's coordinates, each on its body, moved into the thorax frame (its digits as
/// printed, more than an f64 keeps).
#[allow(clippy::excessive_precision)]
fn points() -> Points {
    let clavicle = |p| add(CLAVICLE, p);
    let humerus = |p| add(SHOULDER, p);
    let ulna = |p| add(add(SHOULDER, ELBOW_IN_HUMERUS), p);
    Points {
        delt_origin: humerus([0.00455911, -0.103949, 0.00775516]),
        delt_via: clavicle([
            0.0065313002029060031,
            -0.0094779193120770842,
            0.13982975906663883,
        ]),
        delt_insertion: clavicle([-0.0241685, 0.0192842, 0.099015]),
        pec_origin: humerus([0.016, -0.0404957, 0.005]),
        pec_via: clavicle([
            0.0064232775425297961,
            -0.0093890912068523239,
            0.077958002611373603,
        ]),
        pec_insertion: clavicle([0.00110542, 0.00608334, 0.0513213]),
        long_origin: add(SCAPULA, [-0.0443929, -0.0563498, -0.0134528]),
        long_p2: humerus([-0.0205478, -0.265947, -0.00912031]),
        long_p3: humerus([-0.0189698, -0.291207, -0.0131472]),
        long_insertion: ulna([-0.0220302, 0.0105221, -0.000784636]),
        lat_origin: humerus([-0.00651919, -0.137632, 0.00465811]),
        lat_p2: humerus([
            -0.026578067725514146,
            -0.26743797534140834,
            -0.011438500405773379,
        ]),
        med_origin: humerus([-0.00912031, -0.149048, -0.00986038]),
        med_p2: humerus([-0.0346529, -0.246369, -0.0132452]),
        med_p3: humerus([
            -0.029846592126185036,
            -0.27348564976605827,
            -0.01314719974599732,
        ]),
        med_insertion: ulna([
            -0.022026869065905907,
            -0.0061277948921212196,
            -0.00078463601452789138,
        ]),
    }
}

/// The Wu humerus's length, shoulder to elbow in the plane (m): the press's upper arm
/// scales every length of the paths by l1 over it.
pub fn source_upper_arm_m() -> f64 {
    ELBOW_IN_HUMERUS[0].hypot(ELBOW_IN_HUMERUS[1])
}

/// A thorax-frame point as the press's coordinates on a body, scaled by `s`: on the base,
/// (x, y) from the shoulder; on a link, (along, across) the shoulder-to-elbow direction,
/// from the link's proximal joint (the elbow's frame is the humerus's at zero flexion).
fn on_base(p: Point3, s: f64) -> (f64, f64) {
    ((p[0] - SHOULDER[0]) * s, (p[1] - SHOULDER[1]) * s)
}

fn on_link(p: Point3, joint: Point3, s: f64) -> (f64, f64) {
    let len = source_upper_arm_m();
    let (ex, ey) = (ELBOW_IN_HUMERUS[0] / len, ELBOW_IN_HUMERUS[1] / len);
    let (x, y) = (p[0] - joint[0], p[1] - joint[1]);
    ((x * ex + y * ey) * s, (-x * ey + y * ex) * s)
}

/// The Hill press's parameters: the two-link press's links, grip and gravity, and the
/// muscles' attachments scaled to its upper arm.
pub fn params(p: &two_link_press::Params) -> hill_press::Params {
    let s = p.l1 / source_upper_arm_m();
    let w = points();
    let elbow = add(SHOULDER, ELBOW_IN_HUMERUS);
    let ua = |x| on_link(x, SHOULDER, s);
    let fa = |x| on_link(x, elbow, s);
    let (delt_x, delt_y) = on_base(w.delt_via, s);
    let (delt_a, delt_c) = ua(w.delt_origin);
    let (pec_x, pec_y) = on_base(w.pec_via, s);
    let (pec_a, pec_c) = ua(w.pec_origin);
    let (tlo_x, tlo_y) = on_base(w.long_origin, s);
    let (tl2_a, tl2_c) = ua(w.long_p2);
    let (tl3_a, tl3_c) = ua(w.long_p3);
    let (tli_a, tli_c) = fa(w.long_insertion);
    let (tat2_a, tat2_c) = ua(w.lat_p2);
    let (tm3_a, tm3_c) = ua(w.med_p3);
    let (tmi_a, tmi_c) = fa(w.med_insertion);
    hill_press::Params {
        g: p.g,
        m1: p.m1,
        l1: p.l1,
        lc1: p.lc1,
        i1: p.i1,
        m2: p.m2,
        l2: p.l2,
        lc2: p.lc2,
        i2: p.i2,
        d: p.d,
        delt_x,
        delt_y,
        delt_a,
        delt_c,
        pec_x,
        pec_y,
        pec_a,
        pec_c,
        tlo_x,
        tlo_y,
        tl2_a,
        tl2_c,
        tl3_a,
        tl3_c,
        tli_a,
        tli_c,
        tat2_a,
        tat2_c,
        tm3_a,
        tm3_c,
        tmi_a,
        tmi_c,
    }
}

/// The five muscles' paths on the Hill press, for a press whose upper arm is `l1_m`: each the
/// source's path through all its via points, as biorbd takes it, with this tendon.
pub fn paths(l1_m: f64, tendon: Tendon) -> Vec<MusclePath> {
    let s = l1_m / source_upper_arm_m();
    let w = points();
    let seg = |line, tension, a: Point3, b: Point3| Segment {
        line,
        tension,
        out_of_plane_m: (a[2] - b[2]).abs() * s,
    };
    let d = |a, b| distance(a, b) * s;
    let path = |muscle: HillMuscle, segments, fixed_m| MusclePath {
        muscle: muscle.scaled(s),
        segments,
        fixed_m,
        tendon,
    };
    vec![
        path(
            DELTOID_ANTERIOR,
            vec![seg("deltoid_anterior", "f_delt", w.delt_via, w.delt_origin)],
            d(w.delt_via, w.delt_insertion),
        ),
        path(
            PECTORALIS_CLAVICULAR,
            vec![seg(
                "pectoralis_clavicular",
                "f_pec",
                w.pec_via,
                w.pec_origin,
            )],
            d(w.pec_via, w.pec_insertion),
        ),
        path(
            TRICEPS_LONG,
            vec![
                seg(
                    "triceps_long_shoulder",
                    "f_tl_shoulder",
                    w.long_origin,
                    w.long_p2,
                ),
                seg(
                    "triceps_long_over",
                    "f_tl_over",
                    w.long_p3,
                    w.long_insertion,
                ),
            ],
            d(w.long_p2, w.long_p3),
        ),
        path(
            TRICEPS_LATERAL,
            vec![seg(
                "triceps_lateral_over",
                "f_tat_over",
                w.lat_p2,
                w.long_insertion,
            )],
            d(w.lat_origin, w.lat_p2),
        ),
        path(
            TRICEPS_MEDIAL,
            vec![seg(
                "triceps_medial_over",
                "f_tm_over",
                w.med_p3,
                w.med_insertion,
            )],
            d(w.med_origin, w.med_p2) + d(w.med_p2, w.med_p3),
        ),
    ]
}

/// The Hill law of the press: every muscle at the activation, the shoulder's muscles'
/// (the deltoid's and the pectoralis's) F₀ times `strength[0]`, the triceps' times
/// `strength[1]`, every tendon of the kind `tendon`.
pub fn law(
    l1_m: f64,
    activation: Activation,
    strength: [f64; 2],
    tendon: Tendon,
) -> Result<Hill<hill_press::Model>, String> {
    let mut paths = paths(l1_m, tendon);
    for (k, path) in paths.iter_mut().enumerate() {
        let factor = if k < 2 { strength[0] } else { strength[1] };
        if !(factor > 0.0 && factor.is_finite()) {
            return Err(format!(
                "a strength factor must be a positive finite number, not {factor}"
            ));
        }
        path.muscle.max_force_n *= factor;
    }
    Hill::new(paths, activation)
}

/// The source model's joint ranges (rad): its shoulder angle (θ1 + π/2 here, flexion from
/// the arm hanging) and its elbow flexion (θ2 − θ1), as its `ranges` lines give them.
/// (The file prints ±1.570796326795: π/2.)
pub const SOURCE_SHOULDER_RANGE_RAD: (f64, f64) =
    (-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2);
pub const SOURCE_ELBOW_RANGE_RAD: (f64, f64) = (-1.0, 3.0);

/// The postures `q` = (θ1, θ2) of a lift outside the source model's joint ranges, one
/// message per joint: the first such angle and the range.
pub fn uncovered<'q>(postures: impl Iterator<Item = &'q [f64]>) -> Vec<String> {
    let (mut shoulder, mut elbow) = (None, None);
    for q in postures {
        let flexion = q[0] + std::f64::consts::FRAC_PI_2;
        let (lo, hi) = SOURCE_SHOULDER_RANGE_RAD;
        if shoulder.is_none() && !(lo..=hi).contains(&flexion) {
            shoulder = Some(flexion);
        }
        let (lo, hi) = SOURCE_ELBOW_RANGE_RAD;
        if elbow.is_none() && !(lo..=hi).contains(&(q[1] - q[0])) {
            elbow = Some(q[1] - q[0]);
        }
    }
    let deg = |(lo, hi): (f64, f64)| (lo.to_degrees(), hi.to_degrees());
    let mut out = Vec::new();
    if let Some(a) = shoulder {
        let (lo, hi) = deg(SOURCE_SHOULDER_RANGE_RAD);
        out.push(format!(
            "shoulder: the flexion reaches {:.1}°, outside the muscle paths' source model's range {lo:.0}° to {hi:.0}°; its straight paths are used beyond it",
            a.to_degrees()
        ));
    }
    if let Some(a) = elbow {
        let (lo, hi) = deg(SOURCE_ELBOW_RANGE_RAD);
        out.push(format!(
            "elbow: the flexion reaches {:.1}°, outside the muscle paths' source model's range {lo:.0}° to {hi:.0}°",
            a.to_degrees()
        ));
    }
    out
}
