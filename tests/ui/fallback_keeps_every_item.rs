// After a mistake the module keeps every item — its functions, the reduced forms and the
// `Model` with both traits — so code using all of them reports the model's mistake alone.
use liftchain::{ChainModel, OneDofModel};

liftchain::model! {
    pub mod press {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
        link forearm { angle: theta2, mass: m2, length: l2, com: lc2 }
        joint shoulder: base -> upper_arm, torque tau1;
        joint elbow: upper_arm -> forearm, torque tau2;
        constraint bar_track: forearm.end.x == d, force rx;
        independent theta1;
    }
}

fn main() {
    let p = press::Params::default();
    let (q, qd) = press::consistent_state(&p, -0.7, 0.0).unwrap();
    let u = press::Inputs { tau1: 1.0, tau2: 0.0 };
    let x = press::point_positions(&p, &q)[press::POINTS.len() - 1];
    let tau = press::static_torque(&p, &q, &u) + press::end_height(&p).unwrap() + x.y;
    let (qdd, _) = press::forward_dynamics(&p, &q, &qd, &u).unwrap();
    let _ = tau + qdd[press::DEPENDENT] + press::solve_dependent(&p, &q, [1]).unwrap()[0];
    let _ = (press::Model::NAME, press::Model::equations().len(), press::Model::TORQUE);
    let _ = press::EQUATIONS.iter().map(|e| e.text).count();
    let law = liftchain::actuation::Constant(vec![1.0, 0.0]);
    let options = liftchain::simulate::Options::default();
    let _ = liftchain::simulate::simulate::<press::Model, _>(&p, -0.7, &law, &options);
    let _ = p.validate();
}
