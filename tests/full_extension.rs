//! The general path's full-extension end: a two-link press whose bar sits off the forearm's
//! axis reaches full extension where the elbow is bent by the bar's offset, not where the
//! links align; the end is found from det [A; ∂y/∂q] alone and checked here against that
//! geometry, and against lockout for the article's press.

use liftchain::actuation::Constant;
use liftchain::models::two_link_press::Model as Press;
use liftchain::params::{BENCH_PRESS, Overrides};
use liftchain::simulate::{End, Outcome, Setup, constrained_point, simulate_chain};

liftchain::model! {
    /// The article's press with the bar `hbar` across the forearm at `lbar` along it.
    pub mod offset_press {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
        link forearm { angle: theta2, mass: m2, length: l2, com: lc2, inertia: i2 }
        joint shoulder: base -> upper_arm, torque tau1;
        joint elbow: upper_arm -> forearm, torque tau2;
        point_mass bar: forearm.end, mass mb;
        constraint bar_track: forearm(lbar, hbar).x == d, force rx;
    }
}

fn offset_params() -> offset_press::Params {
    let (_, p) = Overrides::default().apply(&BENCH_PRESS).unwrap();
    offset_press::Params {
        g: p.g,
        m1: p.m1,
        l1: p.l1,
        lc1: p.lc1,
        i1: p.i1,
        m2: p.m2,
        l2: p.l2,
        lc2: p.lc2,
        i2: p.i2,
        mb: 20.0,
        lbar: p.l2,
        hbar: -0.04,
        d: p.d,
    }
}

#[test]
fn full_extension_is_where_the_offset_bar_is_farthest_from_the_shoulder() {
    let p = offset_params();
    let point = constrained_point::<offset_press::Model>().unwrap();
    let law = Constant(vec![1.0 * 40.0 * p.g, 0.0]);
    let q0 = [BENCH_PRESS.theta1_0_rad, 1.5];
    let extension =
        simulate_chain::<offset_press::Model, _>(&p, &q0, &law, &Setup::new(point, End::Extension))
            .unwrap();
    assert_eq!(extension.outcome, Outcome::Completed, "{:?}", extension.end);
    // The bar is farthest from the shoulder where the elbow-to-bar line continues the upper
    // arm: θ2 + atan2(hbar, lbar) = θ1.
    let bend = -(p.hbar.atan2(p.lbar));
    let geometric = Setup::new(
        point,
        End::RelativeAngle {
            from: 0,
            to: 1,
            angle_rad: bend,
        },
    );
    let aligned = simulate_chain::<offset_press::Model, _>(&p, &q0, &law, &geometric).unwrap();
    assert_eq!(aligned.outcome, Outcome::Completed);
    let (a, b) = (&extension.end, &aligned.end);
    assert!((a.t_s - b.t_s).abs() <= 1e-9, "{} vs {}", a.t_s, b.t_s);
    assert!(
        (a.q_rad[1] - a.q_rad[0] - bend).abs() <= 1e-8,
        "{:?}",
        a.q_rad
    );
    let reach = (p.l1 * p.l1
        + p.lbar * p.lbar
        + p.hbar * p.hbar
        + 2.0 * p.l1 * (p.lbar * p.lbar + p.hbar * p.hbar).sqrt())
    .sqrt();
    let distance = (a.point_m[0].powi(2) + a.point_m[1].powi(2)).sqrt();
    assert!((distance - reach).abs() <= 1e-9, "{distance} vs {reach}");
    // Waiting for lockout (θ1 = θ2) instead, the bar stops rising at full extension, short
    // of the links' alignment: the lift reads as failed there.
    let lockout = Setup::lockout::<offset_press::Model>(0, 1).unwrap();
    let late = simulate_chain::<offset_press::Model, _>(&p, &q0, &law, &lockout).unwrap();
    assert_eq!(late.outcome, Outcome::Failed, "{:?}", late.end);
    assert!(
        (late.end.t_s - a.t_s).abs() <= 1e-6,
        "{} vs {}",
        late.end.t_s,
        a.t_s
    );
    assert!((late.end.q_rad[1] - late.end.q_rad[0] - bend).abs() <= 1e-6 && bend > 0.1);
}

#[test]
fn on_the_articles_press_full_extension_is_lockout() {
    let (scenario, p) = Overrides::default().apply(&BENCH_PRESS).unwrap();
    let mg = scenario.bar_half_mass_kg * p.g;
    let law = Constant(vec![0.45 * mg, -0.1 * mg]);
    let q0 = [scenario.theta1_0_rad, 1.5];
    let point = constrained_point::<Press>().unwrap();
    let extension = Setup::new(point, End::Extension);
    let a = simulate_chain::<Press, _>(&p, &q0, &law, &extension).unwrap();
    let b =
        simulate_chain::<Press, _>(&p, &q0, &law, &Setup::lockout::<Press>(0, 1).unwrap()).unwrap();
    assert_eq!(a.outcome, Outcome::Completed);
    assert!(
        (a.end.t_s - b.end.t_s).abs() <= 1e-9,
        "{} vs {}",
        a.end.t_s,
        b.end.t_s
    );
    assert!((a.end.q_rad[0] - a.end.q_rad[1]).abs() <= 1e-8);
}
