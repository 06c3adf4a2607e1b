//! Statics of any chain: the joint torques that hold a posture still on the constraints
//! against gravity and given muscle tensions, for a torque-sharing rule — fixed ratios
//! between the joint torques (a chain with one degree of freedom), or the set of least
//! Euclidean norm (any chain, redundant ones included).
//!
//! At rest M q̈ = G(q) + B τ + Aᵀλ with q̈ = 0; projecting on the null space Z of the
//! constraint Jacobian A removes the reactions: Zᵀ B τ = −Zᵀ (G + tensions' forces). With
//! τ = s r that is one equation in s per degree of freedom; the least-norm τ is
//! −(Zᵀ B)⁺ Zᵀ (G + …), the pseudo-inverse from the SVD. λ follows from the full balance.

use nalgebra::{DMatrix, DVector};

use crate::model::{ChainModel, DynamicsError};

/// How the joints share the static load.
#[derive(Debug, Clone, PartialEq)]
pub enum Sharing {
    /// τ = s · ratios, one entry per joint torque in `INPUTS` order (for example (1, k) for
    /// the article's τ2 = k τ1): needs a chain with one degree of freedom.
    Ratios(Vec<f64>),
    /// The joint torques of least Euclidean norm that hold the posture.
    MinimumNorm,
}

/// The static torques at one posture.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticTorques {
    /// The inputs in `INPUTS` order: the joint torques found (N·m), the tensions as given (N).
    pub inputs: Vec<f64>,
    /// The constraint reactions that hold it (N), in `REACTIONS` order.
    pub lambda_n: Vec<f64>,
    /// The largest generalised-force imbalance left (N·m): zero but for rounding (a larger
    /// one is an error).
    pub residual_nm: f64,
}

/// The static joint torques at the posture `q` (on the constraints) with the muscle
/// tensions in `u` (its joint torques are not read): the first `torques` inputs are the
/// joint torques.
pub fn static_torques<M: ChainModel>(
    p: &M::Params,
    q: &[f64],
    u: &[f64],
    torques: usize,
    sharing: &Sharing,
) -> Result<StaticTorques, DynamicsError> {
    let (n, c) = (M::COORDINATES.len(), M::REACTIONS.len());
    for (what, expected, got) in [("q", n, q.len()), ("u", M::INPUTS.len(), u.len())] {
        if got != expected {
            return Err(DynamicsError::WrongLength {
                what,
                expected,
                got,
            });
        }
    }
    if torques > u.len() {
        return Err(DynamicsError::Unsupported {
            why: "more joint torques than inputs",
        });
    }
    let zero = vec![0.0; n];
    let force = |u: &[f64]| {
        let mut f = vec![0.0; n];
        M::forcing(p, q, &zero, u, &mut f);
        DVector::from_vec(f)
    };
    // The load without joint torques, and each joint torque's generalised force.
    let mut passive = u.to_vec();
    passive[..torques].fill(0.0);
    let g = force(&passive);
    let b = DMatrix::from_fn(n, torques, |i, j| {
        let mut e = passive.clone();
        e[j] += 1.0;
        force(&e)[i] - g[i]
    });
    let mut a = vec![0.0; c * n];
    M::constraint_jacobian(p, q, &mut a);
    let a = DMatrix::from_row_slice(c, n, &a);
    // The null space of A: the right singular vectors past its rank.
    let z = null_space(&a, n);
    let (zb, zg) = (z.transpose() * &b, z.transpose() * &g);
    let tau: DVector<f64> = match sharing {
        Sharing::Ratios(r) => {
            if r.len() != torques {
                return Err(DynamicsError::WrongLength {
                    what: "the torque ratios",
                    expected: torques,
                    got: r.len(),
                });
            }
            if z.ncols() == 0 {
                return Err(DynamicsError::Unsupported {
                    why: "the constraints leave the chain no motion at this posture",
                });
            }
            if z.ncols() != 1 {
                return Err(DynamicsError::Unsupported {
                    why: "fixed torque ratios hold a chain with one degree of freedom only; use the minimum-norm sharing",
                });
            }
            let r = DVector::from_column_slice(r);
            let lever = (&zb * &r)[0];
            if lever == 0.0 || !lever.is_finite() {
                return Err(DynamicsError::Unsupported {
                    why: "with these torque ratios the joint torques cannot move the chain along its constraint here",
                });
            }
            r * (-zg[0] / lever)
        }
        Sharing::MinimumNorm => {
            zb.svd(true, true)
                .pseudo_inverse(1e-12)
                .map_err(|_| DynamicsError::Singular)?
                * (-&zg)
        }
    };
    // λ from the full balance A ᵀλ = −(G + B τ), by least squares.
    let rest = -(&g + &b * &tau);
    let lambda = a
        .transpose()
        .svd(true, true)
        .solve(&rest, 1e-12)
        .map_err(|_| DynamicsError::Singular)?;
    let residual = &g + &b * &tau + a.transpose() * &lambda;
    // Where the torques cannot hold the posture (too few actuated joints), the least-norm
    // set leaves an imbalance: that is no static solution.
    let load = g.amax().max((&b * &tau).amax()).max(1.0);
    if residual.amax() > 1e-9 * load {
        return Err(DynamicsError::Unsupported {
            why: "the joint torques cannot hold this posture still (the chain is underactuated here)",
        });
    }
    let mut inputs = u.to_vec();
    inputs[..torques].copy_from_slice(tau.as_slice());
    if !inputs.iter().chain(lambda.iter()).all(|x| x.is_finite()) {
        return Err(DynamicsError::Singular);
    }
    Ok(StaticTorques {
        inputs,
        lambda_n: lambda.as_slice().to_vec(),
        residual_nm: residual.amax(),
    })
}

/// The static torques along a lift: at each posture (on the constraints), with the height
/// of the point `point` (an index in `POINTS`, m) it holds — the statics curve of any chain
/// against the tip's height, for the postures a simulated lift passes through.
pub fn curve<'q, M: ChainModel>(
    p: &M::Params,
    postures: impl IntoIterator<Item = &'q [f64]>,
    u: &[f64],
    torques: usize,
    sharing: &Sharing,
    point: usize,
) -> Result<Vec<(f64, StaticTorques)>, DynamicsError> {
    if point >= M::POINTS.len() {
        return Err(DynamicsError::Unsupported {
            why: "the point is not one of the model's POINTS",
        });
    }
    postures
        .into_iter()
        .map(|q| {
            let zero = vec![0.0; q.len()];
            let s = static_torques::<M>(p, q, u, torques, sharing)?;
            Ok((M::point_kinematics(p, q, &zero, &zero, point)[0][1], s))
        })
        .collect()
}

/// An orthonormal basis of the null space of `a` (c × n), as the columns of an n × (n − rank)
/// matrix, from the SVD of the square matrix [a; 0].
fn null_space(a: &DMatrix<f64>, n: usize) -> DMatrix<f64> {
    let mut square = DMatrix::zeros(n, n);
    square.rows_mut(0, a.nrows()).copy_from(a);
    let svd = square.svd(false, true);
    let v_t = svd.v_t.expect("asked for V");
    let scale = svd.singular_values.max().max(1.0);
    let null: Vec<usize> = (0..n)
        .filter(|&i| svd.singular_values[i] <= 1e-12 * scale)
        .collect();
    DMatrix::from_fn(n, null.len(), |i, k| v_t[(null[k], i)])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::two_link_press::{self as press, Model};
    use crate::params::{BENCH_PRESS, SUBJECT, press_params};

    #[test]
    fn fixed_ratios_are_the_reduced_statics_and_hold_the_press_still() {
        let p = press_params(&BENCH_PRESS, &SUBJECT).unwrap();
        for theta in [-0.7, -0.3, 0.2] {
            let (q, qd) = press::consistent_state(&p, theta, 0.0).unwrap();
            let k = -0.5;
            let s = static_torques::<Model>(
                &p,
                q.as_slice(),
                &[0.0, 0.0],
                2,
                &Sharing::Ratios(vec![1.0, k]),
            )
            .unwrap();
            let reduced = press::static_torque_ratio(&p, &q, &press::Inputs::default(), k);
            assert!(
                (s.inputs[0] - reduced).abs() <= 1e-9 * reduced.abs(),
                "{} vs {reduced}",
                s.inputs[0]
            );
            assert!((s.inputs[1] - k * s.inputs[0]).abs() <= 1e-12 * reduced.abs());
            let (qdd, lambda) =
                press::forward_dynamics(&p, &q, &qd, &press::Inputs::from_slice(&s.inputs))
                    .unwrap();
            assert!(qdd.amax() <= 1e-9, "{qdd}");
            assert!((lambda[0] - s.lambda_n[0]).abs() <= 1e-9 * lambda[0].abs().max(1.0));
            assert!(s.residual_nm <= 1e-9);
        }
    }

    #[test]
    fn the_minimum_norm_set_holds_the_posture_with_the_least_torque() {
        let p = press_params(&BENCH_PRESS, &SUBJECT).unwrap();
        let (q, qd) = press::consistent_state(&p, -0.4, 0.0).unwrap();
        let s = static_torques::<Model>(&p, q.as_slice(), &[0.0, 0.0], 2, &Sharing::MinimumNorm)
            .unwrap();
        let (qdd, _) =
            press::forward_dynamics(&p, &q, &qd, &press::Inputs::from_slice(&s.inputs)).unwrap();
        assert!(qdd.amax() <= 1e-9, "{qdd}");
        // Every other holding pair (τ1, k τ1) is at least as large.
        let norm = s.inputs[0].hypot(s.inputs[1]);
        for k in [-2.0, -1.0, -0.5, -0.1, 0.0, 0.3] {
            let r = static_torques::<Model>(
                &p,
                q.as_slice(),
                &[0.0, 0.0],
                2,
                &Sharing::Ratios(vec![1.0, k]),
            )
            .unwrap();
            assert!(
                r.inputs[0].hypot(r.inputs[1]) >= norm * (1.0 - 1e-12),
                "k {k}"
            );
        }
    }

    #[test]
    fn the_curve_along_postures_is_the_reduced_statics_curve() {
        let p = press_params(&BENCH_PRESS, &SUBJECT).unwrap();
        let k = -0.5;
        let reduced =
            crate::analysis::statics::curve::<Model>(&p, BENCH_PRESS.theta1_0_rad, k, 9).unwrap();
        let postures: Vec<Vec<f64>> = reduced
            .iter()
            .map(|r| {
                press::consistent_state(&p, r.theta, 0.0)
                    .unwrap()
                    .0
                    .as_slice()
                    .to_vec()
            })
            .collect();
        let bar = crate::simulate::constrained_point::<Model>().unwrap();
        let sharing = Sharing::Ratios(vec![1.0, k]);
        let general = curve::<Model>(
            &p,
            postures.iter().map(Vec::as_slice),
            &[0.0, 0.0],
            2,
            &sharing,
            bar,
        )
        .unwrap();
        assert_eq!(general.len(), reduced.len());
        for ((y, s), r) in general.iter().zip(&reduced) {
            assert!((y - r.y).abs() <= 1e-12, "{y} vs {}", r.y);
            let scale = r.tau1.abs().max(1.0);
            assert!(
                (s.inputs[0] - r.tau1).abs() <= 1e-9 * scale,
                "{} vs {}",
                s.inputs[0],
                r.tau1
            );
            assert!((s.inputs[1] - r.tau2).abs() <= 1e-9 * scale);
        }
        let e = curve::<Model>(
            &p,
            postures.iter().map(Vec::as_slice),
            &[0.0, 0.0],
            2,
            &sharing,
            99,
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("not one of the model's POINTS"),
            "{e}"
        );
    }
}
