//! Radau5's two Newton systems d − J (d = u₁/h real, (α + iβ)/h complex), solved on the block
//! of the components some rate depends on. That block is a few components on every chain
//! (the independent angles and rates, the law's states), so its LU is nalgebra's of a size
//! fixed at compile time up to `FIXED_MAX`, whose loops the compiler unrolls: its LU of a
//! dynamic size spent most of a 4 × 4 solve on views and bounds checks
//! (`docs/performance.md`).

use nalgebra::{ComplexField, Const, DMatrix, DVector, DimMin, Dyn, LU, SMatrix, SVector};

/// The state's components split into those some rate depends on and the inert rest, whose
/// columns of the Jacobian J are zero: a Newton matrix E = d − J is then block lower
/// triangular with d times the identity on the inert block, and only the active block needs
/// a decomposition.
pub(super) struct Partition {
    pub(super) active: Vec<usize>,
    pub(super) inert: Vec<usize>,
}

impl Partition {
    /// The `n` components, `inert` among them (each once, and only the state's).
    pub(super) fn new(n: usize, inert: &[usize]) -> Self {
        let (inert, active) = (0..n).partition(|j| inert.contains(j));
        Partition { active, inert }
    }
}

/// One Newton system: its active block decomposed at the diagonal d, the inert rows' entries
/// of J in the active columns (row-major) taken with it, and its right-hand side and
/// solution `b` over every component.
pub(super) struct Newton<T> {
    lu: Box<dyn BlockLu<T>>,
    coupling: Vec<f64>,
    diagonal: T,
    pub(super) b: Vec<T>,
}

/// The largest active block decomposed at a fixed size.
const FIXED_MAX: usize = 8;

impl<T: ComplexField<RealField = f64> + Copy> Newton<T> {
    /// The system of the partition's state.
    pub(super) fn new(partition: &Partition) -> Self {
        let (active, inert) = (partition.active.len(), partition.inert.len());
        let lu: Box<dyn BlockLu<T>> = match active {
            1 => Box::new(Fixed::<T, 1>(None)),
            2 => Box::new(Fixed::<T, 2>(None)),
            3 => Box::new(Fixed::<T, 3>(None)),
            4 => Box::new(Fixed::<T, 4>(None)),
            5 => Box::new(Fixed::<T, 5>(None)),
            6 => Box::new(Fixed::<T, 6>(None)),
            7 => Box::new(Fixed::<T, 7>(None)),
            FIXED_MAX => Box::new(Fixed::<T, FIXED_MAX>(None)),
            _ => Box::new(Dynamic(None)),
        };
        Newton {
            lu,
            coupling: vec![0.0; inert * active],
            diagonal: T::zero(),
            b: vec![T::zero(); active + inert],
        }
    }

    /// The active block of d − J decomposed; false where it is singular.
    pub(super) fn decompose(&mut self, partition: &Partition, d: T, j: &DMatrix<f64>) -> bool {
        let a = &partition.active;
        let inert_rows = partition
            .inert
            .iter()
            .flat_map(|&i| a.iter().map(move |&k| (i, k)));
        for (c, (i, k)) in self.coupling.iter_mut().zip(inert_rows) {
            *c = j[(i, k)];
        }
        self.diagonal = d;
        self.lu.decompose(d, j, a)
    }

    /// (d − J) x = b in place: the active components by the LU, then each inert one from
    /// its row, d xᵢ − Σₖ Jᵢₖ xₖ = bᵢ over the active k.
    pub(super) fn solve(&mut self, partition: &Partition) {
        let active = &partition.active;
        self.lu.solve(active, &mut self.b);
        let width = active.len();
        for (r, &i) in partition.inert.iter().enumerate() {
            let row = &self.coupling[r * width..(r + 1) * width];
            let coupled = (row.iter().zip(active))
                .fold(T::zero(), |sum, (&j, &k)| sum + self.b[k] * T::from_real(j));
            self.b[i] = (self.b[i] + coupled) / self.diagonal;
        }
    }
}

/// The LU of the active block of d − J.
trait BlockLu<T> {
    /// Decomposes the block of d − J over the components `active`; false where singular.
    fn decompose(&mut self, d: T, j: &DMatrix<f64>, active: &[usize]) -> bool;
    /// Solves the block's system in place on the `active` components of `b`.
    fn solve(&self, active: &[usize], b: &mut [T]);
}

/// Entry (r, c) of the active block of d − J.
fn entry<T: ComplexField<RealField = f64> + Copy>(
    d: T,
    j: &DMatrix<f64>,
    active: &[usize],
    (r, c): (usize, usize),
) -> T {
    let diagonal = if r == c { d } else { T::zero() };
    diagonal - T::from_real(j[(active[r], active[c])])
}

/// A block of N components.
struct Fixed<T: ComplexField, const N: usize>(Option<LU<T, Const<N>, Const<N>>>)
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>;

impl<T: ComplexField<RealField = f64> + Copy, const N: usize> BlockLu<T> for Fixed<T, N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    fn decompose(&mut self, d: T, j: &DMatrix<f64>, active: &[usize]) -> bool {
        let lu = SMatrix::<T, N, N>::from_fn(|r, c| entry(d, j, active, (r, c))).lu();
        let ok = lu.is_invertible();
        self.0 = Some(lu);
        ok
    }

    fn solve(&self, active: &[usize], b: &mut [T]) {
        let lu = self.0.as_ref().expect("decomposed before it is solved");
        let mut x = SVector::<T, N>::from_fn(|k, _| b[active[k]]);
        lu.solve_mut(&mut x);
        for (&v, &i) in x.iter().zip(active) {
            b[i] = v;
        }
    }
}

/// A block larger than `FIXED_MAX`, or of none.
struct Dynamic<T: ComplexField>(Option<LU<T, Dyn, Dyn>>);

impl<T: ComplexField<RealField = f64> + Copy> BlockLu<T> for Dynamic<T> {
    fn decompose(&mut self, d: T, j: &DMatrix<f64>, active: &[usize]) -> bool {
        let n = active.len();
        let lu = DMatrix::from_fn(n, n, |r, c| entry(d, j, active, (r, c))).lu();
        let ok = lu.is_invertible();
        self.0 = Some(lu);
        ok
    }

    fn solve(&self, active: &[usize], b: &mut [T]) {
        // (nalgebra's solve of a 0 × 0 system underflows its dimension.)
        if active.is_empty() {
            return;
        }
        let lu = self.0.as_ref().expect("decomposed before it is solved");
        let mut x = DVector::from_fn(active.len(), |k, _| b[active[k]]);
        lu.solve_mut(&mut x);
        for (&v, &i) in x.iter().zip(active) {
            b[i] = v;
        }
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::Complex;

    use super::*;

    /// (d − J) x = b through the partition, for every block size (fixed and dynamic), real
    /// and complex, against the whole system's residual.
    #[test]
    fn every_block_size_solves_the_whole_system() {
        // Active blocks of 0 (all inert) to FIXED_MAX + 2 components, with up to three inert
        // ones interleaved among them, and none.
        let sizes =
            (0..=FIXED_MAX + 2).flat_map(|active| [(active, 3.min(active + 1)), (active, 0)]);
        for (active, inert) in sizes.filter(|&(a, i)| a + i > 0) {
            let n = active + inert;
            let inert: Vec<usize> = (0..n).rev().step_by(2).take(inert).collect();
            let partition = Partition::new(n, &inert);
            assert_eq!(partition.active.len(), active);
            // J with zero inert columns, otherwise entries of no pattern.
            let j = DMatrix::from_fn(n, n, |r, c| {
                if inert.contains(&c) {
                    0.0
                } else {
                    ((r * 7 + c * 3) % 11) as f64 - 5.0 + 0.1 * r as f64
                }
            });
            let rhs = |i: usize| 1.0 + i as f64 * 0.5 - (i % 3) as f64;
            check::<f64>(&partition, &j, 3.7, rhs);
            check::<Complex<f64>>(&partition, &j, Complex::new(2.1, 1.3), |i| {
                Complex::new(rhs(i), -0.25 * rhs(i))
            });
        }
    }

    fn check<T: ComplexField<RealField = f64> + Copy>(
        partition: &Partition,
        j: &DMatrix<f64>,
        d: T,
        rhs: impl Fn(usize) -> T,
    ) {
        let n = j.nrows();
        let mut newton = Newton::<T>::new(partition);
        assert!(newton.decompose(partition, d, j));
        let b: Vec<T> = (0..n).map(rhs).collect();
        newton.b.copy_from_slice(&b);
        newton.solve(partition);
        let e = DMatrix::from_fn(n, n, |r, c| {
            let diagonal = if r == c { d } else { T::zero() };
            diagonal - T::from_real(j[(r, c)])
        });
        let residual = e * DVector::from_column_slice(&newton.b) - DVector::from_column_slice(&b);
        let size = residual.iter().fold(0.0, |m: f64, r| m.max(r.modulus()));
        assert!(
            size <= 1e-12,
            "{} active of {n}: residual {size}",
            partition.active.len()
        );
    }
}
