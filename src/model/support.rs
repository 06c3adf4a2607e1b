//! The support code generated models call: the numeric algorithms every model shares (the
//! KKT solve, Newton's method for the dependent coordinates, the velocity projection) and
//! the parameter rules, written once as generic Rust over const-generic sizes so that they
//! are tested here and not emitted again for every model. Generated code reaches this module
//! as `::liftchain::__private`; it is not part of the API.

use nalgebra::{Const, DMatrix, DVector, DimMin, SMatrix, SVector};

use super::{DynamicsError, ParamError};

/// The residual |g| (m) below which Newton's method counts a configuration as on the
/// constraints.
pub const CONSTRAINT_TOLERANCE_M: f64 = 1e-13;

/// The most Newton iterations `solve_dependent` takes.
pub const NEWTON_ITERATIONS: usize = 50;

/// q̈ and the reaction forces λ from the KKT system [M −Aᵀ; A 0] [q̈; λ] = [f; b]: the
/// forward dynamics of a constrained chain, by the range-space method (Nocedal & Wright,
/// Numerical Optimization, 2nd ed., §16.2): M is symmetric positive definite, so with its
/// Cholesky factors λ = S⁻¹ (b − A M⁻¹ f) for the Schur complement S = A M⁻¹ Aᵀ, and
/// q̈ = M⁻¹ (f + Aᵀ λ). A mass matrix that is only semi-definite (a link whose mass sits at
/// its joint, with no inertia of its own) goes to the LU of the whole system, which the
/// constraints may still determine. A Schur complement that is not positive definite (a
/// constraint row that vanishes, or rows that become dependent to rounding) or a system the
/// LU finds singular is `Singular`; a solution that is not a number where both
/// factorisations stand is `NotFinite` (forces, or the accelerations they give, beyond f64's
/// range).
#[inline]
pub fn kkt_solve<const N: usize, const C: usize>(
    m: &SMatrix<f64, N, N>,
    f: &SVector<f64, N>,
    a: &SMatrix<f64, C, N>,
    b: &SVector<f64, C>,
) -> Result<(SVector<f64, N>, SVector<f64, C>), DynamicsError> {
    let Some(m) = m.cholesky() else {
        return kkt_by_lu(m, f, a, b);
    };
    let m_f = m.solve(f);
    let m_at = m.solve(&a.transpose());
    let lambda = if C == 0 {
        SVector::<f64, C>::zeros()
    } else {
        let s = a * m_at;
        // S is positive definite where A has full rank; rounding may leave a rank-deficient
        // S a tiny positive pivot. Each pivot is what is left of its diagonal entry once
        // the rows before it are taken out: below 1e-14 of it, the row depends on them to
        // rounding, whatever the rows' scales.
        let diagonal = s.diagonal();
        let s = s.cholesky().ok_or(DynamicsError::Singular)?;
        let pivots = s.l_dirty().diagonal();
        if (pivots.iter().zip(diagonal.iter())).any(|(l, d)| l * l <= 1e-14 * d) {
            return Err(DynamicsError::Singular);
        }
        s.solve(&(b - a * m_f))
    };
    let qdd = m_f + m_at * lambda;
    // Both factorisations stand: a solution that is not a number overflowed.
    if !(qdd.iter().chain(lambda.iter()).all(|v| v.is_finite())) {
        return Err(overflow());
    }
    Ok((qdd, lambda))
}

/// The motion of a state whose forces, or the accelerations they give, pass f64's range
/// (cold: kept out of the solve, which is inlined into every right-hand side).
#[cold]
fn overflow() -> DynamicsError {
    DynamicsError::NotFinite {
        name: "the motion at this state (an input or a rate too large for f64, or a mass matrix all but singular)",
    }
}

/// The KKT system [M −Aᵀ; A 0] [q̈; λ] = [f; b] by the LU of the whole (N + C)² matrix, for
/// a mass matrix without Cholesky factors.
fn kkt_by_lu<const N: usize, const C: usize>(
    m: &SMatrix<f64, N, N>,
    f: &SVector<f64, N>,
    a: &SMatrix<f64, C, N>,
    b: &SVector<f64, C>,
) -> Result<(SVector<f64, N>, SVector<f64, C>), DynamicsError> {
    let kkt = DMatrix::from_fn(N + C, N + C, |r, c| match (r < N, c < N) {
        (true, true) => m[(r, c)],
        (true, false) => -a[(c - N, r)],
        (false, true) => a[(r - N, c)],
        (false, false) => 0.0,
    });
    let rhs = DVector::from_fn(N + C, |r, _| if r < N { f[r] } else { b[r - N] });
    let x = kkt.lu().solve(&rhs).ok_or(DynamicsError::Singular)?;
    if !x.iter().all(|v| v.is_finite()) {
        let finite = f.iter().chain(b.iter()).all(|v| v.is_finite());
        return Err(if finite {
            DynamicsError::Singular
        } else {
            overflow()
        });
    }
    Ok((
        SVector::from_fn(|i, _| x[i]),
        SVector::from_fn(|r, _| x[N + r]),
    ))
}

/// The fixed-size vector of a slice of exactly `N` values (a panic otherwise, as nalgebra's
/// `from_column_slice`), its length known where it is copied: N moves, where nalgebra's
/// copy of a slice is a call to `memcpy` of a length computed at run time (a tenth of a
/// capacity lift's time, `docs/performance.md`).
#[inline(always)]
pub fn fixed<const N: usize>(v: &[f64]) -> SVector<f64, N> {
    let Ok(a) = <&[f64; N]>::try_from(v) else {
        panic!("a slice of {} values where {N} are needed", v.len());
    };
    SVector::from(*a)
}

/// The columns `dependent` of the constraint Jacobian `a`: the square system the dependent
/// coordinates are solved from.
fn dependent_columns<const N: usize, const C: usize>(
    a: &SMatrix<f64, C, N>,
    dependent: &[usize; C],
) -> SMatrix<f64, C, C> {
    SMatrix::from_fn(|r, k| a[(r, dependent[k])])
}

/// Newton's method on the coordinates `dependent` (one per constraint condition) until
/// |g(q)| ≤ `CONSTRAINT_TOLERANCE_M` in every row, the other coordinates held: the dependent
/// coordinates from the independent ones, for any model. `coordinates` names the model's
/// coordinates for the error.
pub fn solve_dependent<const N: usize, const C: usize>(
    q: &SVector<f64, N>,
    dependent: [usize; C],
    coordinates: &[&'static str],
    residual: impl Fn(&SVector<f64, N>) -> SVector<f64, C>,
    jacobian: impl Fn(&SVector<f64, N>) -> SMatrix<f64, C, N>,
) -> Result<SVector<f64, N>, DynamicsError>
where
    Const<C>: DimMin<Const<C>, Output = Const<C>>,
{
    let (q, ()) = solve_dependent_with(
        q,
        dependent,
        coordinates,
        |_| (),
        |_, _, _| (),
        |q, _| residual(q),
        |q, _| jacobian(q),
    )?;
    Ok(q)
}

/// `solve_dependent` with a value `prepare(q)` computed once per configuration and handed
/// to the residual and the Jacobian (the sines and cosines of the angles), and brought up to
/// date by `moved(q, value, step)` after each Newton step, `q` the new configuration;
/// returns the solution with its prepared value.
#[allow(clippy::too_many_arguments)]
pub fn solve_dependent_with<const N: usize, const C: usize, T>(
    q: &SVector<f64, N>,
    dependent: [usize; C],
    coordinates: &[&'static str],
    prepare: impl Fn(&SVector<f64, N>) -> T,
    moved: impl Fn(&SVector<f64, N>, &mut T, &SVector<f64, C>),
    residual: impl Fn(&SVector<f64, N>, &T) -> SVector<f64, C>,
    jacobian: impl Fn(&SVector<f64, N>, &T) -> SMatrix<f64, C, N>,
) -> Result<(SVector<f64, N>, T), DynamicsError>
where
    Const<C>: DimMin<Const<C>, Output = Const<C>>,
{
    let start = *q;
    let mut q = *q;
    let mut prepared = prepare(&q);
    for _ in 0..NEWTON_ITERATIONS {
        let g = residual(&q, &prepared);
        if g.iter().all(|r| r.abs() <= CONSTRAINT_TOLERANCE_M) {
            return Ok((q, prepared));
        }
        let j = dependent_columns(&jacobian(&q, &prepared), &dependent);
        let step = j.lu().solve(&g).ok_or(DynamicsError::Singular)?;
        for (k, &c) in dependent.iter().enumerate() {
            q[c] -= step[k];
        }
        if !q.iter().all(|v| v.is_finite()) {
            break;
        }
        moved(&q, &mut prepared, &step);
    }
    // Named at the start Newton's method was given (where it ended says nothing).
    let (coordinate, value) = dependent
        .first()
        .map_or(("", 0.0), |&c| (coordinates[c], start[c]));
    Err(DynamicsError::Unreachable {
        coordinate,
        value,
        why: "Newton's method, moving the dependent coordinates from there with the others held, found no configuration on the constraints",
    })
}

/// Below this step (rad) a Newton step's new sine and cosine are the old ones rotated by
/// the step's Taylor series, whose first neglected terms (δ⁶/720, δ⁷/5040) are below 2e-21.
const ROTATED_STEP_RAD: f64 = 1e-3;

/// The sines and cosines `trig` of the angles `q` after a Newton step moved each of the
/// `dependent` angles by −`step`: rotated by the step where it is small (a sine and a cosine
/// to rounding for a few multiplications), computed afresh where it is not.
pub fn moved_trig<const N: usize, const C: usize>(
    q: &SVector<f64, N>,
    trig: &mut [(f64, f64); N],
    dependent: &[usize; C],
    step: &SVector<f64, C>,
) {
    for (k, &c) in dependent.iter().enumerate() {
        let d = step[k];
        if d.abs() <= ROTATED_STEP_RAD {
            let d2 = d * d;
            let sin_d = d * (1.0 - d2 / 6.0 * (1.0 - d2 / 20.0));
            let cos_d = 1.0 - d2 / 2.0 * (1.0 - d2 / 12.0);
            let (s, co) = trig[c];
            // θ − δ: sin θ cos δ − cos θ sin δ, cos θ cos δ + sin θ sin δ.
            trig[c] = (s * cos_d - co * sin_d, co * cos_d + s * sin_d);
        } else {
            trig[c] = q[c].sin_cos();
        }
    }
}

/// The rates of the `dependent` coordinates that keep the constraints (A q̇ = 0), the others
/// held at their values in `qd`.
pub fn consistent_velocities<const N: usize, const C: usize>(
    a: &SMatrix<f64, C, N>,
    qd: &SVector<f64, N>,
    dependent: [usize; C],
) -> Result<SVector<f64, N>, DynamicsError>
where
    Const<C>: DimMin<Const<C>, Output = Const<C>>,
{
    if C == 0 {
        return Ok(*qd);
    }
    let j = dependent_columns(a, &dependent);
    let mut rest = *qd;
    for &c in &dependent {
        rest[c] = 0.0;
    }
    let rhs = -(a * rest);
    let solved = j.lu().solve(&rhs).ok_or(DynamicsError::Singular)?;
    let mut out = rest;
    for (k, &c) in dependent.iter().enumerate() {
        out[c] = solved[k];
    }
    Ok(out)
}

/// cos and sin `[c, s]` of a dependent angle, checked: finite and |cos| ≤ 1 (to rounding),
/// else the constraint cannot be met at `coordinate` = `value`.
#[inline]
pub fn on_constraint(
    coordinate: &'static str,
    value: f64,
    cos_sin: [f64; 2],
) -> Result<[f64; 2], DynamicsError> {
    if !(cos_sin[0].is_finite() && cos_sin[1].is_finite()) || cos_sin[0].abs() > 1.0 + 1e-12 {
        return Err(DynamicsError::Unreachable {
            coordinate,
            value,
            why: "the track is out of the chain's reach there",
        });
    }
    Ok(cos_sin)
}

/// The angle (rad, in [−π, π]) of the unit vector (cos, sin) = (`c`, `s`), as `s.atan2(c)`
/// gives it, from `acos` where |c| ≤ |s| and `asin` elsewhere, each where it is well
/// conditioned, in half atan2's time (atan2 had taken a sixth of a capacity-law lift's,
/// `docs/performance.md`). A pair off the unit circle by rounding gives the angle to
/// rounding; NaN gives NaN.
#[inline]
pub fn unit_angle(s: f64, c: f64) -> f64 {
    if c.abs() <= s.abs() {
        c.acos().copysign(s)
    } else if c > 0.0 {
        s.asin()
    } else if c < 0.0 {
        (std::f64::consts::PI - s.asin().abs()).copysign(s)
    } else {
        // c or s is NaN (c is not ±0 here unless s is NaN).
        c + s
    }
}

/// The independent angle at full extension, where it is a finite number.
#[inline]
pub fn end_angle(coordinate: &'static str, value: f64) -> Result<f64, DynamicsError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(DynamicsError::Unreachable {
            coordinate,
            value,
            why: "the fully extended chain cannot reach the constraint",
        })
    }
}

/// The dependent coordinates as the model's fixed-size array: `C` indices, each below `N`
/// and none twice.
pub fn dependent_indices<const C: usize>(
    dependent: &[usize],
    n: usize,
) -> Result<[usize; C], DynamicsError> {
    check_len("dependent", dependent.len(), C)?;
    let mut out = [0; C];
    out.copy_from_slice(dependent);
    for (k, &c) in out.iter().enumerate() {
        if c >= n || out[..k].contains(&c) {
            return Err(DynamicsError::Unsupported {
                why: "the dependent coordinates must be distinct indices of the model's coordinates",
            });
        }
    }
    Ok(out)
}

/// A slice passed through the model traits has the model's length.
#[inline]
pub fn check_len(what: &'static str, got: usize, expected: usize) -> Result<(), DynamicsError> {
    if got == expected {
        Ok(())
    } else {
        Err(DynamicsError::WrongLength {
            what,
            expected,
            got,
        })
    }
}

/// A parameter value is a finite number.
pub fn finite(name: &'static str, value: f64) -> Result<(), ParamError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ParamError {
            name,
            value,
            requirement: "must be a finite number".into(),
        })
    }
}

/// A mass or a length is positive; `unit` is its SI unit, for the message.
pub fn positive(name: &'static str, value: f64, unit: &'static str) -> Result<(), ParamError> {
    if value > 0.0 {
        Ok(())
    } else {
        Err(ParamError {
            name,
            value,
            requirement: format!("must be positive ({unit})"),
        })
    }
}

/// A link's inertia about its proximal joint is at least m·l_C² (the parallel-axis theorem
/// with a non-negative inertia about the centre of mass), to rounding.
pub fn inertia_about_joint(
    link: &str,
    (name, inertia): (&'static str, f64),
    (mass_name, mass): (&str, f64),
    (com_name, com): (&str, f64),
) -> Result<(), ParamError> {
    let least = mass * com * com;
    if inertia < least * (1.0 - 1e-12) {
        return Err(ParamError {
            name,
            value: inertia,
            requirement: format!(
                "the inertia of `{link}` about its proximal joint must be at least \
                 {mass_name}·{com_name}² = {least} kg·m²"
            ),
        });
    }
    Ok(())
}

/// A muscle's end lies within its link's length of the link's proximal joint: `at` is its
/// (along, across) offset (m) on `link`, whose length parameter is `length`.
pub fn attachment(
    muscle: &str,
    end: &str,
    link: &str,
    (name, length): (&'static str, f64),
    at: [f64; 2],
) -> Result<(), ParamError> {
    let distance = at[0].hypot(at[1]);
    if distance <= length * (1.0 + 1e-12) {
        return Ok(());
    }
    Err(ParamError {
        name,
        value: length,
        requirement: format!(
            "must be at least {distance} m, the distance of muscle `{muscle}`'s `{end}` end \
             from `{link}`'s proximal joint; attach the muscle within its link"
        ),
    })
}

/// Gravity is not negative: it acts along −y.
pub fn gravity(name: &'static str, value: f64) -> Result<(), ParamError> {
    if value < 0.0 {
        return Err(ParamError {
            name,
            value,
            requirement: "must not be negative (gravity acts along −y)".into(),
        });
    }
    Ok(())
}

/// The fully extended chain reaches the constraint: the end angle `end` is finite. Else
/// `name` = `value` (a parameter of the constraint's locus) is to blame; `lengths` are the
/// links' length parameters, named, for the message.
pub fn reachable(
    (name, value): (&'static str, f64),
    end: f64,
    lengths: &[(&str, f64)],
) -> Result<(), ParamError> {
    if end.is_finite() {
        return Ok(());
    }
    let reach = lengths.iter().fold(0.0, |sum, (_, l)| sum + l);
    let sum = lengths
        .iter()
        .map(|(n, _)| *n)
        .collect::<Vec<_>>()
        .join(" + ");
    Err(ParamError {
        name,
        value,
        requirement: format!(
            "puts the constrained point out of reach of the fully extended chain, whose links \
             add up to {sum} = {reach:.4} m"
        ),
    })
}

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use nalgebra::{Matrix2, Vector1, Vector2};

    use super::*;

    #[test]
    fn a_slice_of_n_values_is_the_fixed_vector_and_another_length_panics() {
        assert_eq!(
            fixed::<3>(&[1.0, -2.0, 0.5]),
            nalgebra::Vector3::new(1.0, -2.0, 0.5)
        );
        for wrong in [&[1.0, 2.0][..], &[1.0, 2.0, 3.0, 4.0]] {
            let e = std::panic::catch_unwind(|| fixed::<3>(wrong)).unwrap_err();
            let message = e.downcast_ref::<String>().unwrap();
            assert!(message.contains("where 3 are needed"), "{message}");
        }
    }

    #[test]
    fn the_unit_angle_is_atan2s() {
        // Around the circle, on and next to the axes and the diagonals where the formula
        // changes, with each pair as a generated model makes it: the cosine, and the sine
        // from it (and the other way round).
        let mut angles: Vec<f64> = (0..=20_000)
            .map(|i| -PI + i as f64 * PI / 10_000.0)
            .collect();
        for k in -4..=4 {
            let a = k as f64 * std::f64::consts::FRAC_PI_4;
            angles.extend([a, a.next_up(), a.next_down(), a + 1e-9, a - 1e-9]);
        }
        let mut worst = 0.0f64;
        for a in angles {
            let (s, c) = a.sin_cos();
            let from_cos = (1.0 - c * c).sqrt().copysign(s);
            let from_sin = (1.0 - s * s).sqrt().copysign(c);
            for (s, c) in [(s, c), (from_cos, c), (s, from_sin)] {
                let (ours, theirs) = (unit_angle(s, c), s.atan2(c));
                let err = (ours - theirs).abs() / theirs.abs().max(f64::MIN_POSITIVE);
                worst = worst.max(err);
                assert!(
                    err <= 2.0 * f64::EPSILON,
                    "at ({s}, {c}): {ours} vs {theirs}"
                );
            }
        }
        assert!(
            worst > 0.0,
            "the two formulas never differ: is the test comparing one with itself?"
        );
        // The signed zeros and the axes exactly as atan2 has them, and NaN through.
        for (s, c) in [
            (0.0, 1.0),
            (-0.0, 1.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (1.0, 0.0),
            (-1.0, -0.0),
        ] {
            assert_eq!(
                unit_angle(s, c).to_bits(),
                s.atan2(c).to_bits(),
                "({s}, {c})"
            );
        }
        for (s, c) in [
            (f64::NAN, 0.5),
            (f64::NAN, 0.0),
            (f64::NAN, -0.0),
            (0.5, f64::NAN),
            (f64::NAN, f64::NAN),
        ] {
            assert!(unit_angle(s, c).is_nan());
        }
    }

    #[test]
    fn the_kkt_solve_meets_the_dynamics_and_the_constraint() {
        // M q̈ = f + Aᵀλ and A q̈ = b for a 2 × 2 SPD M and one row A.
        let m = Matrix2::new(2.0, 0.5, 0.5, 1.0);
        let f = Vector2::new(1.0, -3.0);
        let a = SMatrix::<f64, 1, 2>::new(1.0, 2.0);
        let b = Vector1::new(0.25);
        let (qdd, lambda) = kkt_solve::<2, 1>(&m, &f, &a, &b).unwrap();
        let dynamics = m * qdd - f - a.transpose() * lambda;
        assert!(dynamics.norm() <= 1e-14, "{dynamics}");
        assert!(((a * qdd)[0] - b[0]).abs() <= 1e-14);
    }

    #[test]
    fn a_vanishing_constraint_row_is_singular() {
        let m = Matrix2::identity();
        let a = SMatrix::<f64, 1, 2>::zeros();
        let e = kkt_solve::<2, 1>(&m, &Vector2::zeros(), &a, &Vector1::zeros()).unwrap_err();
        assert_eq!(e, DynamicsError::Singular);
    }

    #[test]
    fn dependent_rows_are_singular_and_a_semidefinite_mass_matrix_goes_to_the_lu() {
        let (f, b) = (Vector2::new(1.0, 2.0), Vector2::zeros());
        // Two rows that differ by rounding: the Schur complement's second pivot is noise.
        let a = SMatrix::<f64, 2, 2>::new(1.0, 2.0, 1.0, 2.0 + 1e-15);
        let e = kkt_solve::<2, 2>(&Matrix2::identity(), &f, &a, &b).unwrap_err();
        assert_eq!(e, DynamicsError::Singular);
        // Two independent rows of very different scales are not.
        let a = SMatrix::<f64, 2, 2>::new(1.0, 0.0, 0.0, 1e-9);
        let (qdd, _) = kkt_solve::<2, 2>(&Matrix2::identity(), &f, &a, &b).unwrap();
        assert!(qdd.norm() <= 1e-15, "{qdd}");
        // A coordinate without inertia: determined where the constraint holds it, singular
        // where nothing does.
        let semidefinite = Matrix2::new(2.0, 0.0, 0.0, 0.0);
        let held = SMatrix::<f64, 1, 2>::new(0.0, 1.0);
        let (qdd, lambda) =
            kkt_solve::<2, 1>(&semidefinite, &f, &held, &Vector1::new(0.5)).unwrap();
        let dynamics = semidefinite * qdd - f - held.transpose() * lambda;
        assert!(
            dynamics.norm() <= 1e-14 && (qdd[1] - 0.5).abs() <= 1e-15,
            "{qdd}"
        );
        let free = SMatrix::<f64, 1, 2>::new(1.0, 0.0);
        let e = kkt_solve::<2, 1>(&semidefinite, &f, &free, &Vector1::zeros()).unwrap_err();
        assert_eq!(e, DynamicsError::Singular);
        // No constraint at all: M q̈ = f.
        let m = Matrix2::new(2.0, 0.5, 0.5, 1.0);
        let (qdd, lambda) =
            kkt_solve::<2, 0>(&m, &f, &SMatrix::zeros(), &SVector::zeros()).unwrap();
        assert!((m * qdd - f).norm() <= 1e-15 && lambda.is_empty());
    }

    /// A point at angle q0 on a unit circle, then a link of length 1 at angle q1, its tip on
    /// x = 1.2: g = cos q0 + cos q1 − 1.2.
    fn residual(q: &Vector2<f64>) -> Vector1<f64> {
        Vector1::new(q[0].cos() + q[1].cos() - 1.2)
    }

    fn jacobian(q: &Vector2<f64>) -> SMatrix<f64, 1, 2> {
        SMatrix::<f64, 1, 2>::new(-q[0].sin(), -q[1].sin())
    }

    #[test]
    fn newton_puts_the_dependent_coordinate_on_the_constraint() {
        let q = solve_dependent(
            &Vector2::new(0.3, 1.0),
            [1],
            &["a", "b"],
            residual,
            jacobian,
        )
        .unwrap();
        assert_eq!(q[0], 0.3, "the independent coordinate is held");
        assert!(residual(&q)[0].abs() <= CONSTRAINT_TOLERANCE_M);
        assert!((q[1] - (1.2 - 0.3f64.cos()).acos()).abs() <= 1e-12);
    }

    #[test]
    fn a_small_newton_step_rotates_the_sine_and_cosine_to_rounding() {
        let mut q = SVector::<f64, 3>::new(0.4, -2.9, 1.3);
        let mut trig = [q[0].sin_cos(), q[1].sin_cos(), q[2].sin_cos()];
        // Steps on either side of the rotation's bound, both signs, on two coordinates.
        for step in [1e-9, -3e-5, 9.9e-4, -1e-3, 2e-3, -0.4] {
            let step = SVector::<f64, 2>::new(step, -0.5 * step);
            q[2] -= step[0];
            q[0] -= step[1];
            moved_trig(&q, &mut trig, &[2, 0], &step);
            for k in 0..3 {
                let (s, c) = q[k].sin_cos();
                assert!(
                    (trig[k].0 - s).abs() <= 1e-15 && (trig[k].1 - c).abs() <= 1e-15,
                    "coordinate {k} after {step}: {:?} vs {:?}",
                    trig[k],
                    (s, c)
                );
            }
        }
    }

    #[test]
    fn newton_says_which_coordinate_it_could_not_place() {
        // cos q0 + cos q1 = 3 has no solution.
        let far = |q: &Vector2<f64>| Vector1::new(q[0].cos() + q[1].cos() - 3.0);
        let e =
            solve_dependent(&Vector2::new(0.0, 0.5), [1], &["a", "b"], far, jacobian).unwrap_err();
        assert!(
            matches!(
                e,
                DynamicsError::Unreachable {
                    coordinate: "b",
                    ..
                }
            ),
            "{e:?}"
        );
    }

    #[test]
    fn consistent_velocities_keep_the_constraint() {
        let q = Vector2::new(0.3, 1.1);
        let qd = consistent_velocities(&jacobian(&q), &Vector2::new(2.0, 99.0), [1]).unwrap();
        assert_eq!(qd[0], 2.0);
        assert!((jacobian(&q) * qd)[0].abs() <= 1e-14);
    }

    #[test]
    fn the_parameter_rules_name_the_value_and_the_rule() {
        assert!(finite("m1", 1.0).is_ok());
        assert!(
            finite("m1", f64::NAN)
                .unwrap_err()
                .to_string()
                .contains("finite")
        );
        let e = positive("l1", 0.0, "m").unwrap_err();
        assert_eq!(e.to_string(), "parameter `l1` = 0: must be positive (m)");
        assert!(positive("l1", f64::NAN, "m").is_err());
        let e = inertia_about_joint("arm", ("i1", 0.1), ("m1", 2.0), ("lc1", 0.5)).unwrap_err();
        assert!(
            e.to_string().contains("at least m1·lc1² = 0.5 kg·m²"),
            "{e}"
        );
        assert!(inertia_about_joint("arm", ("i1", 0.5), ("m1", 2.0), ("lc1", 0.5)).is_ok());
        assert!(gravity("g", -1.0).is_err() && gravity("g", 0.0).is_ok());
        let e = reachable(("d", 2.0), f64::NAN, &[("l1", 0.3), ("l2", 0.25)]).unwrap_err();
        assert!(e.to_string().contains("l1 + l2 = 0.5500 m"), "{e}");
        assert!(reachable(("d", 0.2), 0.4, &[("l1", 0.3)]).is_ok());
        let e = attachment("biceps", "to", "forearm", ("l2", 0.3), [0.3, 0.2]).unwrap_err();
        assert!(e.to_string().contains("muscle `biceps`'s `to` end"), "{e}");
        assert!(attachment("biceps", "to", "forearm", ("l2", 0.3), [0.18, 0.24]).is_ok());
    }

    #[test]
    fn a_dependent_angle_off_the_constraint_is_unreachable() {
        assert!(on_constraint("t", 0.1, [0.5, 0.8]).is_ok());
        assert!(on_constraint("t", 0.1, [1.1, 0.0]).is_err());
        assert!(on_constraint("t", 0.1, [f64::NAN, 0.0]).is_err());
        assert!(end_angle("t", f64::NAN).is_err() && end_angle("t", 1.0).is_ok());
        assert!(
            check_len("q", 2, 3)
                .unwrap_err()
                .to_string()
                .contains("has 2 values")
        );
    }
}
