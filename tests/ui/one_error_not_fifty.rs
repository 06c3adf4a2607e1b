// A mistake in the model still leaves its types and function signatures, so code using
// the model reports the model's mistake alone.
liftchain::model! {
    pub mod press {
        gravity g;
        link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
        joint shoulder: base -> upper_arm, torque tau1;
        constraint track: upper_arm.end.x == d, force rx;
        constraint floor: upper_arm.end.y == h, force ry;
    }
}

fn main() {
    let p = press::Params { g: 9.81, m1: 2.0, l1: 0.3, lc1: 0.15, i1: 0.1, d: 0.2, h: 0.1 };
    let q = press::Coords::new(0.1);
    let u = press::Inputs { tau1: 1.0 };
    let (qdd, lambda) = press::forward_dynamics(&p, &q, &q, &u).unwrap();
    let _ = press::kinetic_energy(&p, &q, &qdd) + lambda[1] + press::mass_matrix(&p, &q)[(0, 0)];
}
