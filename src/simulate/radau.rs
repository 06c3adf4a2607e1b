//! Radau IIA of order 5 (three stages, L-stable) with adaptive steps and its collocation
//! polynomial as dense output: Hairer & Wanner's RADAU5 (Solving Ordinary Differential
//! Equations II, 2nd ed., Springer 1996, §IV.8), for the stiff laws of a lift: their Fortran
//! radau5.f's simplified Newton iteration on the transformed real and complex systems, its
//! error estimate, Gustafsson's step control, its Jacobian reuse and its reading of the
//! tolerances (which the crate's `ImplicitRungeKutta::radau5` also follows), for a state read
//! as a slice. It takes the vector state a law's own states make (the crate's Radau5 starts
//! its Newton iteration from `State::zeros()`, which for a vector has no length), and its
//! linear algebra works on nalgebra's matrices instead of the crate's generic matrix, which
//! cost ~7 µs a step of a seven-component state (`docs/performance.md`): only the block of
//! the components some rate depends on is decomposed, the others (the work, a general
//! path's dependent coordinates and their rates) following by substitution. A right-hand
//! side that is not a number at a trial state (a stage, the error estimate's, the step's
//! end) rejects the step, which is retried at half the size.

use differential_equations::error::Error;
use differential_equations::interpolate::Interpolation;
use differential_equations::ode::{ODE, OrdinaryNumericalMethod};
use differential_equations::stats::Evals;
use differential_equations::status::Status;
use differential_equations::traits::State;

use super::events::Vector;
use super::newton::{Newton, Partition};
use nalgebra::{Complex, DMatrix};

/// The nodes c₁, c₂ (c₃ = 1).
const SQ6: f64 = 2.449_489_742_783_178;
const C1: f64 = (4.0 - SQ6) / 10.0;
const C2: f64 = (4.0 + SQ6) / 10.0;
const C1M1: f64 = C1 - 1.0;
const C2M1: f64 = C2 - 1.0;
const C1MC2: f64 = C1 - C2;
/// The error estimate's weights.
const DD1: f64 = -(13.0 + 7.0 * SQ6) / 3.0;
const DD2: f64 = (-13.0 + 7.0 * SQ6) / 3.0;
const DD3: f64 = -1.0 / 3.0;
/// The transformation T of the stages' matrix to its real eigenvalue and complex pair, and
/// its inverse (Hairer & Wanner's digits).
#[allow(clippy::excessive_precision)]
const T: [[f64; 3]; 3] = [
    [
        9.123_239_487_089_294_279_155e-2,
        -0.141_255_295_020_954_208_428,
        -3.002_919_410_514_742_449_186e-2,
    ],
    [
        0.241_717_932_707_107_018_957,
        0.204_129_352_293_799_931_996,
        0.382_942_112_757_261_937_795,
    ],
    [0.966_048_182_615_092_936_190, 1.0, 0.0],
];
#[allow(clippy::excessive_precision)]
const TI: [[f64; 3]; 3] = [
    [
        4.325_579_890_063_155_351_024,
        0.339_199_251_815_809_869_542,
        0.541_770_539_935_874_871_186,
    ],
    [
        -4.178_718_591_551_904_727_346,
        -0.327_682_820_761_062_387_082,
        0.476_623_554_500_550_451_534,
    ],
    [
        -0.502_872_634_945_786_875_951,
        2.571_926_949_855_605_429_186,
        -0.596_039_204_828_224_924_968,
    ],
];
/// The most Newton iterations a step tries.
const NIT: usize = 7;
/// Safety factor, step-ratio clamps, and the band in which the last step is kept.
const SAFE: f64 = 0.9;
const FACL: f64 = 5.0;
const FACR: f64 = 1.0 / 8.0;
const QUOT1: f64 = 1.0;
const QUOT2: f64 = 1.2;
/// A Newton contraction below which the Jacobian is kept.
const THET: f64 = 0.001;
const UROUND: f64 = f64::EPSILON;

/// The real eigenvalue's and the complex pair's scaling of 1/h (u₁, α, β of the stages'
/// matrix's inverse).
fn eigenvalues() -> (f64, f64, f64) {
    let (c81, c9) = (81f64.cbrt(), 9f64.cbrt());
    let u1 = (6.0 + c81 - c9) / 30.0;
    let (alph, beta) = ((12.0 - c81 + c9) / 60.0, (c81 + c9) * 3f64.sqrt() / 60.0);
    let cno = alph * alph + beta * beta;
    (1.0 / u1, alph / cno, beta / cno)
}

/// The integrator, for states of any length; `Y` is written through its slice.
pub(super) struct Radau5<Y: State<f64>> {
    rtol: f64,
    atol: f64,
    max_steps: usize,
    /// The first step (s).
    h0: f64,
    /// The components no rate depends on, and the others, on whose block the Newton systems
    /// are decomposed.
    partition: Partition,
    /// `eigenvalues()`, computed once.
    eigen: (f64, f64, f64),
    h: f64,
    h_max: f64,
    t: f64,
    t_prev: f64,
    y: Y,
    y_prev: Y,
    /// f(t, y) at the last accepted point.
    f0: Vec<f64>,
    /// The stages' increments z and their transforms w, the collocation polynomial's
    /// coefficients (y at the step's end, then three more), the error scale.
    z: [Vec<f64>; 3],
    w: [Vec<f64>; 3],
    cont: [Vec<f64>; 4],
    scal: Vec<f64>,
    jacobian: DMatrix<f64>,
    /// E₁ = u₁/h − J and E₂ = (α + iβ)/h − J.
    e1: Newton<f64>,
    e2: Newton<Complex<f64>>,
    /// Scratch states handed to the system.
    y_at: Y,
    f_at: Y,
    first: bool,
    reject: bool,
    /// The Jacobian is the current point's, or is to be computed, or the matrices are to be
    /// decomposed again for a new step.
    jacobian_fresh: bool,
    need_jacobian: bool,
    need_decomposition: bool,
    theta: f64,
    faccon: f64,
    h_acc: f64,
    err_acc: f64,
    accepted: usize,
    steps: usize,
    fnewt: f64,
    status: Status<f64, Y>,
}

impl<Y: Vector> Radau5<Y> {
    /// The integrator at relative and absolute tolerances `rtol`, `atol` (read as the
    /// crate's Radau5 reads them: 0.1 rtol^(2/3) within a step), a first step `h0` (0 for
    /// Hairer's 1e-6 s) and at most `max_steps` steps.
    pub(super) fn new(rtol: f64, atol: f64, h0: f64, max_steps: usize, y0: &Y) -> Self {
        let n = y0.len();
        let h0 = if h0 > 0.0 { h0 } else { 1e-6 };
        let quot = atol / rtol;
        let rtol = 0.1 * rtol.powf(2.0 / 3.0);
        let vec = || vec![0.0; n];
        let partition = Partition::new(n, &[]);
        let (e1, e2) = (Newton::new(&partition), Newton::new(&partition));
        Radau5 {
            rtol,
            atol: rtol * quot,
            max_steps,
            h0,
            partition,
            eigen: eigenvalues(),
            h: h0,
            h_max: f64::INFINITY,
            t: 0.0,
            t_prev: 0.0,
            y: y0.clone(),
            y_prev: y0.clone(),
            f0: vec(),
            z: [vec(), vec(), vec()],
            w: [vec(), vec(), vec()],
            cont: [vec(), vec(), vec(), vec()],
            scal: vec(),
            jacobian: DMatrix::zeros(n, n),
            e1,
            e2,
            y_at: y0.clone(),
            f_at: y0.clone(),
            first: true,
            reject: false,
            jacobian_fresh: false,
            need_jacobian: true,
            need_decomposition: true,
            theta: 0.0,
            faccon: 1.0,
            h_acc: 0.0,
            err_acc: 0.0,
            accepted: 0,
            steps: 0,
            fnewt: (10.0 * UROUND / rtol).max(0.03f64.min(rtol.sqrt())),
            status: Status::Uninitialized,
        }
    }

    /// The integrator told that no rate depends on the components `inert`: their columns of
    /// the Jacobian are zero and not differenced, and the Newton systems are decomposed on
    /// the other components' block alone.
    pub(super) fn ignoring(mut self, inert: Vec<usize>) -> Self {
        self.partition = Partition::new(self.f0.len(), &inert);
        (self.e1, self.e2) = (Newton::new(&self.partition), Newton::new(&self.partition));
        self
    }

    /// f(t, y + dy) into the scratch state `f_at`, `dy` the stage `k`'s increment (0 to 2)
    /// or, for 3, the error estimate's; whether every component is a number.
    fn rate<F: ODE<f64, Y> + ?Sized>(&mut self, ode: &F, t: f64, k: usize) -> bool {
        let at = self.y_at.as_mut();
        for (i, (a, y)) in at.iter_mut().zip(self.y.as_ref()).enumerate() {
            *a = y + if k < 3 { self.z[k][i] } else { self.e1.b[i] };
        }
        ode.diff(t, &self.y_at, &mut self.f_at);
        self.f_at.as_ref().iter().all(|x| x.is_finite())
    }

    fn set_scale(&mut self) {
        for (s, y) in self.scal.iter_mut().zip(self.y.as_ref()) {
            *s = self.atol + self.rtol * y.abs();
        }
    }

    /// The Jacobian at the current point by forward differences (Hairer's increments), but
    /// for the inert columns; returns the rates evaluated. A column whose forward neighbour
    /// has no rate is differenced backwards, and zeroed where neither has one (the
    /// simplified Newton iteration takes an inexact Jacobian).
    fn jacobian<F: ODE<f64, Y> + ?Sized>(&mut self, ode: &F) -> usize {
        let mut evaluated = 0;
        self.y_at.as_mut().copy_from_slice(self.y.as_ref());
        for &j in &self.partition.active {
            let y = self.y.as_ref()[j];
            let delta = (UROUND * y.abs().max(1e-5)).sqrt();
            let mut finite = false;
            for step in [delta, -delta] {
                evaluated += 1;
                self.y_at.as_mut()[j] = y + step;
                ode.diff(self.t, &self.y_at, &mut self.f_at);
                finite = self.f_at.as_ref().iter().all(|f| f.is_finite());
                if finite {
                    for (i, (f, f0)) in self.f_at.as_ref().iter().zip(&self.f0).enumerate() {
                        self.jacobian[(i, j)] = (f - f0) / step;
                    }
                    break;
                }
            }
            if !finite {
                self.jacobian.column_mut(j).fill(0.0);
            }
            self.y_at.as_mut()[j] = y;
        }
        evaluated
    }

    /// The active blocks of E₁ = u₁/h − J and E₂ = (α + iβ)/h − J, decomposed; false where
    /// either is singular.
    fn decompose(&mut self) -> bool {
        let (u1, alph, beta) = self.eigen;
        let (fac1, gamma) = (u1 / self.h, Complex::new(alph / self.h, beta / self.h));
        let real = self.e1.decompose(&self.partition, fac1, &self.jacobian);
        let complex = self.e2.decompose(&self.partition, gamma, &self.jacobian);
        real && complex
    }

    /// A step to be retried at half the size: a Newton iteration that failed, a singular
    /// system or a rate that is not a number (Hairer's "unexpected step rejection").
    fn unexpected_rejection(&mut self) {
        self.reject_for(0.5 * self.h);
    }

    /// The step rejected, to be retried at `h`: decomposed again there, with a new Jacobian
    /// unless the current one is the point's.
    fn reject_for(&mut self, h: f64) {
        self.h = h;
        self.reject = true;
        self.need_decomposition = true;
        self.need_jacobian = !self.jacobian_fresh;
        self.status = Status::RejectedStep;
    }

    /// One simplified Newton iteration's linear solves on the transformed stages `w`.
    fn solve_stages(&mut self) {
        let (u1, alph, beta) = self.eigen;
        let (fac1, alphn, betan) = (u1 / self.h, alph / self.h, beta / self.h);
        let n = self.f0.len();
        for i in 0..n {
            let (f1, f2, f3) = (self.w[0][i], self.w[1][i], self.w[2][i]);
            let (a1, a2, a3) = (self.z[0][i], self.z[1][i], self.z[2][i]);
            let z1 = TI[0][0] * a1 + TI[0][1] * a2 + TI[0][2] * a3;
            let z2 = TI[1][0] * a1 + TI[1][1] * a2 + TI[1][2] * a3;
            let z3 = TI[2][0] * a1 + TI[2][1] * a2 + TI[2][2] * a3;
            let (s2, s3) = (-f2, -f3);
            self.e1.b[i] = z1 - f1 * fac1;
            self.e2.b[i] = Complex::new(z2 + s2 * alphn - s3 * betan, z3 + s3 * alphn + s2 * betan);
        }
        self.e1.solve(&self.partition);
        self.e2.solve(&self.partition);
        for i in 0..n {
            self.z[0][i] = self.e1.b[i];
            self.z[1][i] = self.e2.b[i].re;
            self.z[2][i] = self.e2.b[i].im;
        }
    }

    /// The error estimate of the step just solved (Hairer's ESTRAD), `z` the stages; NaN
    /// where a rate it needs is not a number.
    fn error<F: ODE<f64, Y> + ?Sized>(&mut self, ode: &F, evals: &mut Evals) -> f64 {
        let n = self.f0.len();
        let (hee1, hee2, hee3) = (DD1 / self.h, DD2 / self.h, DD3 / self.h);
        // The estimate's correction, kept in `w[0]` (the transformed stages are spent).
        for i in 0..n {
            let f2 = hee1 * self.z[0][i] + hee2 * self.z[1][i] + hee3 * self.z[2][i];
            self.w[0][i] = f2;
            self.e1.b[i] = f2 + self.f0[i];
        }
        self.e1.solve(&self.partition);
        let norm = |b: &[f64], scal: &[f64]| {
            let sum: f64 = b.iter().zip(scal).map(|(x, s)| (x / s).powi(2)).sum();
            (sum / n as f64).sqrt().max(1e-10)
        };
        let mut err = norm(&self.e1.b, &self.scal);
        if err >= 1.0 && (self.first || self.reject) {
            evals.function += 1;
            if !self.rate(ode, self.t, 3) {
                return f64::NAN;
            }
            for i in 0..n {
                self.e1.b[i] = self.f_at.as_ref()[i] + self.w[0][i];
            }
            self.e1.solve(&self.partition);
            err = norm(&self.e1.b, &self.scal);
        }
        err
    }
}

impl<Y: Vector> OrdinaryNumericalMethod<f64, Y> for Radau5<Y> {
    fn init<F>(&mut self, ode: &F, t0: f64, tf: f64, y0: &Y) -> Result<Evals, Error<f64, Y>>
    where
        F: ODE<f64, Y> + ?Sized,
    {
        let mut evals = Evals::new();
        if tf.partial_cmp(&t0) != Some(std::cmp::Ordering::Greater) {
            return Err(Error::BadInput {
                msg: "Radau5 integrates forwards: the end must follow the start".into(),
            });
        }
        (self.t, self.t_prev) = (t0, t0);
        (self.y, self.y_prev) = (y0.clone(), y0.clone());
        self.h_max = tf - t0;
        self.h = self.h0.min(self.h_max);
        // A fresh start (a lift's, or a restart part-way): nothing of the earlier steps is
        // kept but their count, which the most steps a lift may take bounds.
        (self.first, self.reject, self.jacobian_fresh) = (true, false, false);
        (self.need_jacobian, self.need_decomposition) = (true, true);
        (self.theta, self.faccon, self.accepted) = (0.0, 1.0, 0);
        ode.diff(t0, y0, &mut self.f_at);
        evals.function += 1;
        self.f0.copy_from_slice(self.f_at.as_ref());
        self.set_scale();
        self.cont[0].copy_from_slice(y0.as_ref());
        self.status = Status::Initialized;
        Ok(evals)
    }

    fn step<F>(&mut self, ode: &F) -> Result<Evals, Error<f64, Y>>
    where
        F: ODE<f64, Y> + ?Sized,
    {
        let mut evals = Evals::new();
        let n = self.f0.len();
        if self.steps >= self.max_steps {
            return Err(Error::MaxSteps {
                t: self.t,
                y: self.y.clone(),
            });
        }
        if 0.1 * self.h.abs() <= self.t.abs() * UROUND {
            return Err(Error::StepSize {
                t: self.t,
                y: self.y.clone(),
            });
        }
        if self.need_jacobian {
            evals.function += self.jacobian(ode);
            evals.jacobian += 1;
            (self.need_jacobian, self.jacobian_fresh) = (false, true);
            self.need_decomposition = true;
        }
        if self.need_decomposition {
            evals.decompositions += 1;
            if !self.decompose() {
                self.unexpected_rejection();
                return Ok(evals);
            }
            self.need_decomposition = false;
        }
        self.steps += 1;
        // Starting values: the last step's collocation polynomial extrapolated.
        if self.first {
            for i in 0..3 {
                self.z[i].fill(0.0);
                self.w[i].fill(0.0);
            }
        } else {
            let c3q = self.h / (self.t - self.t_prev);
            let (c1q, c2q) = (C1 * c3q, C2 * c3q);
            for i in 0..n {
                let (a1, a2, a3) = (self.cont[1][i], self.cont[2][i], self.cont[3][i]);
                let at = |q: f64| q * (a1 + (q - C2M1) * (a2 + (q - C1M1) * a3));
                let z = [at(c1q), at(c2q), at(c3q)];
                for ((zk, wk), (ti, v)) in self.z.iter_mut().zip(&mut self.w).zip(TI.iter().zip(z))
                {
                    zk[i] = v;
                    wk[i] = ti[0] * z[0] + ti[1] * z[1] + ti[2] * z[2];
                }
            }
        }
        // The simplified Newton iteration.
        self.faccon = self.faccon.max(UROUND).powf(0.8);
        self.theta = THET;
        let (mut dyn_old, mut thq_old) = (0.0, 0.0);
        let mut newt = 0;
        loop {
            if newt >= NIT {
                self.unexpected_rejection();
                return Ok(evals);
            }
            for (k, c) in [C1, C2, 1.0].into_iter().enumerate() {
                evals.function += 1;
                if !self.rate(ode, self.t + c * self.h, k) {
                    self.unexpected_rejection();
                    return Ok(evals);
                }
                self.z[k].copy_from_slice(self.f_at.as_ref());
            }
            self.solve_stages();
            evals.newton += 1;
            newt += 1;
            let dyno = {
                let sum: f64 = (0..n)
                    .map(|i| {
                        let s = self.scal[i];
                        (self.z[0][i] / s).powi(2)
                            + (self.z[1][i] / s).powi(2)
                            + (self.z[2][i] / s).powi(2)
                    })
                    .sum();
                (sum / (3 * n) as f64).sqrt()
            };
            if !dyno.is_finite() {
                self.unexpected_rejection();
                return Ok(evals);
            }
            if newt > 1 && newt < NIT {
                let thq = dyno / dyn_old;
                self.theta = if newt == 2 {
                    thq
                } else {
                    (thq * thq_old).sqrt()
                };
                thq_old = thq;
                if self.theta < 0.99 {
                    self.faccon = self.theta / (1.0 - self.theta);
                    let dyth =
                        self.faccon * dyno * self.theta.powi((NIT - 1 - newt) as i32) / self.fnewt;
                    if dyth >= 1.0 {
                        let qnewt = dyth.clamp(1e-4, 20.0);
                        let shrink = 0.8 * qnewt.powf(-1.0 / (4.0 + (NIT - 1 - newt) as f64));
                        self.reject_for(shrink * self.h);
                        return Ok(evals);
                    }
                } else {
                    self.unexpected_rejection();
                    return Ok(evals);
                }
            }
            dyn_old = dyno.max(UROUND);
            for i in 0..n {
                let f = [
                    self.w[0][i] + self.z[0][i],
                    self.w[1][i] + self.z[1][i],
                    self.w[2][i] + self.z[2][i],
                ];
                for ((zk, wk), (t, fk)) in self.z.iter_mut().zip(&mut self.w).zip(T.iter().zip(f)) {
                    wk[i] = fk;
                    zk[i] = t[0] * f[0] + t[1] * f[1] + t[2] * f[2];
                }
            }
            if self.faccon * dyno <= self.fnewt {
                break;
            }
        }
        let err = self.error(ode, &mut evals);
        if !err.is_finite() {
            self.unexpected_rejection();
            return Ok(evals);
        }
        // The rate at the step's end, which the next step starts from: a step ending where
        // there is none is not taken.
        if err < 1.0 {
            evals.function += 1;
            if !self.rate(ode, self.t + self.h, 2) {
                self.unexpected_rejection();
                return Ok(evals);
            }
        }
        let fac = SAFE.min(SAFE * (1.0 + 2.0 * NIT as f64) / (newt + 2 * NIT) as f64);
        let mut quot = (err.powf(0.25) / fac).clamp(FACR, FACL);
        let mut h_new = self.h / quot;
        if err < 1.0 {
            self.first = false;
            self.accepted += 1;
            // Gustafsson's predictive control.
            if self.accepted > 1 {
                let gus = (self.h_acc / self.h) * (err * err / self.err_acc).powf(0.25) / SAFE;
                quot = quot.max(gus.clamp(FACR, FACL));
                h_new = self.h / quot;
            }
            self.h_acc = self.h;
            self.err_acc = err.max(1e-2);
            self.t_prev = self.t;
            self.y_prev.clone_from(&self.y);
            self.f0.copy_from_slice(self.f_at.as_ref());
            self.t += self.h;
            for (i, y) in self.y.as_mut().iter_mut().enumerate() {
                let (z1, z2, z3) = (self.z[0][i], self.z[1][i], self.z[2][i]);
                *y += z3;
                self.cont[1][i] = (z2 - z3) / C2M1;
                let ak = (z1 - z2) / C1MC2;
                let acont3 = (ak - z1 / C1) / C2;
                self.cont[2][i] = (ak - self.cont[1][i]) / C1M1;
                self.cont[3][i] = self.cont[2][i] - acont3;
            }
            self.cont[0].copy_from_slice(self.y.as_ref());
            self.set_scale();
            self.jacobian_fresh = false;
            h_new = h_new.abs().min(self.h_max);
            if self.reject {
                h_new = h_new.min(self.h.abs());
            }
            self.reject = false;
            let qt = h_new / self.h;
            if !(self.theta <= THET && (QUOT1..=QUOT2).contains(&qt)) {
                self.h = h_new;
                self.need_decomposition = true;
                self.need_jacobian = self.theta > THET;
            }
            self.status = Status::Solving;
        } else {
            self.reject_for(if self.first { 0.1 * self.h } else { h_new });
        }
        Ok(evals)
    }

    fn t(&self) -> f64 {
        self.t
    }
    fn y(&self) -> &Y {
        &self.y
    }
    fn t_prev(&self) -> f64 {
        self.t_prev
    }
    fn y_prev(&self) -> &Y {
        &self.y_prev
    }
    fn h(&self) -> f64 {
        self.h
    }
    fn set_h(&mut self, h: f64) {
        if h != self.h {
            self.h = h;
            self.need_decomposition = true;
        }
    }
    fn status(&self) -> &Status<f64, Y> {
        &self.status
    }
    fn set_status(&mut self, status: Status<f64, Y>) {
        self.status = status;
    }
}

impl<Y: Vector> Interpolation<f64, Y> for Radau5<Y> {
    /// The collocation polynomial of the last step, on [t_prev, t].
    fn interpolate(&mut self, t: f64) -> Result<Y, Error<f64, Y>> {
        if t < self.t_prev || t > self.t {
            return Err(Error::OutOfBounds {
                t_interp: t,
                t_prev: self.t_prev,
                t_curr: self.t,
            });
        }
        let mut y = self.y.clone();
        if t == self.t {
            return Ok(y);
        }
        let s = (t - self.t) / (self.t - self.t_prev);
        let [c0, c1, c2, c3] = &self.cont;
        for (i, v) in y.as_mut().iter_mut().enumerate() {
            *v = c0[i] + s * (c1[i] + (s - C2M1) * (c2[i] + (s - C1M1) * c3[i]));
        }
        Ok(y)
    }
}

#[cfg(test)]
mod tests {
    use differential_equations::prelude::{IVP, ImplicitRungeKutta};

    use super::*;

    /// Prothero and Robinson's stiff test, y′ = λ (y − sin t) + cos t with y = sin t exactly.
    struct ProtheroRobinson;

    impl<Y: Vector> ODE<f64, Y> for ProtheroRobinson {
        fn diff(&self, t: f64, y: &Y, dydt: &mut Y) {
            dydt.as_mut()[0] = -1e6 * (y.as_ref()[0] - t.sin()) + t.cos();
        }
    }

    /// Robertson's chemical kinetics, the stiff benchmark of Hairer & Wanner's test set.
    struct Robertson;

    impl<Y: Vector> ODE<f64, Y> for Robertson {
        fn diff(&self, _t: f64, y: &Y, dydt: &mut Y) {
            let [a, b, c] = [y.as_ref()[0], y.as_ref()[1], y.as_ref()[2]];
            let d = dydt.as_mut();
            d[0] = -0.04 * a + 1e4 * b * c;
            d[1] = 0.04 * a - 1e4 * b * c - 3e7 * b * b;
            d[2] = 3e7 * b * b;
        }
    }

    #[test]
    fn the_stiff_solution_is_exact_to_the_tolerance() {
        let solved = IVP::ode(&ProtheroRobinson, 0.0, 10.0, [0.0])
            .method(Radau5::new(1e-10, 1e-10, 0.0, 100_000, &[0.0]))
            .solve()
            .unwrap();
        // Not held by λ = −10⁶: the step follows the solution's accuracy alone, which at
        // rtol = atol = 1e-10 is a step's 0.1 · (1e-10)^(2/3) = 2e-8 (RADAU5's reading).
        assert!(solved.steps.accepted < 2000, "{}", solved.steps.accepted);
        for (t, y) in solved.t.iter().zip(&solved.y) {
            assert!(
                (y[0] - t.sin()).abs() <= 1e-7,
                "t {t}: {} vs {}",
                y[0],
                t.sin()
            );
        }
    }

    /// y′ = 3t² + 2t + 1: a cubic, which the collocation polynomial (of degree 3) is.
    struct Cubic;

    impl<Y: Vector> ODE<f64, Y> for Cubic {
        fn diff(&self, t: f64, _y: &Y, dydt: &mut Y) {
            dydt.as_mut()[0] = 3.0 * t * t + 2.0 * t + 1.0;
        }
    }

    #[test]
    fn the_dense_output_is_the_collocation_polynomial() {
        // Exact for a cubic solution between the steps' ends as at them (the collocation
        // polynomial is of degree 3; between the ends it is of the stages' order, so that a
        // smooth solution's dense output is less accurate than its steps' ends).
        let times: Vec<f64> = (1..=40).map(|i| 0.05 * i as f64 - 0.0123).collect();
        let solved = IVP::ode(&Cubic, 0.0, 2.0, [0.0])
            .method(Radau5::new(1e-6, 1e-6, 0.0, 100_000, &[0.0]))
            .t_eval(&times)
            .solve()
            .unwrap();
        assert_eq!(solved.t.len(), times.len());
        for (t, y) in solved.t.iter().zip(&solved.y) {
            let exact = t * t * t + t * t + t;
            assert!(
                (y[0] - exact).abs() <= 1e-13 * exact.max(1.0),
                "t {t}: {} vs {exact}",
                y[0]
            );
        }
    }

    /// Robertson's kinetics with a fourth component, the integral of the first, that no rate
    /// depends on.
    struct RobertsonIntegral;

    impl ODE<f64, [f64; 4]> for RobertsonIntegral {
        fn diff(&self, t: f64, y: &[f64; 4], dydt: &mut [f64; 4]) {
            let mut d = [0.0; 3];
            ODE::<f64, [f64; 3]>::diff(&Robertson, t, &[y[0], y[1], y[2]], &mut d);
            *dydt = [d[0], d[1], d[2], y[0]];
        }
    }

    #[test]
    fn an_inert_component_is_not_differenced_and_changes_nothing() {
        let y0 = [1.0, 0.0, 0.0, 0.0];
        let run = |inert: Vec<usize>| {
            IVP::ode(&RobertsonIntegral, 0.0, 40.0, y0)
                .method(Radau5::new(1e-10, 1e-14, 0.0, 100_000, &y0).ignoring(inert))
                .solve()
                .unwrap()
        };
        let (all, fewer) = (run(vec![]), run(vec![3]));
        // Its column is zero either way: the same steps, the same solution.
        assert_eq!(all.y.last(), fewer.y.last());
        assert_eq!(all.steps.accepted, fewer.steps.accepted);
        assert_eq!(all.evals.jacobian, fewer.evals.jacobian);
        assert_eq!(
            all.evals.function - fewer.evals.function,
            all.evals.jacobian
        );
    }

    /// y′ = (cos t, 2t): no rate depends on the state.
    struct OfTimeAlone;

    impl ODE<f64, [f64; 2]> for OfTimeAlone {
        fn diff(&self, t: f64, _y: &[f64; 2], dydt: &mut [f64; 2]) {
            *dydt = [t.cos(), 2.0 * t];
        }
    }

    #[test]
    fn a_state_of_inert_components_alone_is_integrated_by_substitution() {
        let y0 = [0.0, 0.0];
        // Repeated and out-of-range indices name nothing more.
        let solved = IVP::ode(&OfTimeAlone, 0.0, 2.0, y0)
            .method(Radau5::new(1e-10, 1e-10, 0.0, 100_000, &y0).ignoring(vec![1, 0, 1, 7]))
            .solve()
            .unwrap();
        let y = solved.y.last().unwrap();
        assert!(
            (y[0] - 2f64.sin()).abs() < 1e-9 && (y[1] - 4.0).abs() < 1e-9,
            "{y:?}"
        );
    }

    /// y′ = 1 until t = 1, then no rate at all.
    struct Undefined;

    impl ODE<f64, [f64; 1]> for Undefined {
        fn diff(&self, t: f64, _y: &[f64; 1], dydt: &mut [f64; 1]) {
            dydt[0] = if t <= 1.0 { 1.0 } else { f64::NAN };
        }
    }

    #[test]
    fn a_rate_that_is_not_a_number_rejects_the_step_until_the_step_is_nothing() {
        let solved = IVP::ode(&Undefined, 0.0, 2.0, [0.0])
            .method(Radau5::new(1e-8, 1e-8, 0.0, 100_000, &[0.0]))
            .solve();
        match solved {
            Err(Error::StepSize { t, y }) => {
                assert!(
                    (t - 1.0).abs() < 1e-9 && (y[0] - t).abs() < 1e-9,
                    "{t}, {y:?}"
                );
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn robertson_agrees_with_the_published_values_and_the_crates_radau5() {
        let y0 = [1.0, 0.0, 0.0];
        let ours = IVP::ode(&Robertson, 0.0, 40.0, y0)
            .method(Radau5::new(1e-10, 1e-14, 0.0, 100_000, &y0))
            .solve()
            .unwrap();
        let end = ours.y.last().unwrap();
        // Hairer & Wanner's reference solution at t = 40.
        let reference = [0.715_827_068_7, 9.185_534_764e-6, 0.284_163_745_7];
        for k in 0..3 {
            assert!(
                (end[k] - reference[k]).abs() <= 1e-8 * reference[k],
                "y{k}: {} vs {}",
                end[k],
                reference[k]
            );
        }
        let crate_radau = IVP::ode(&Robertson, 0.0, 40.0, y0)
            .method(
                ImplicitRungeKutta::radau5()
                    .rtol([1e-10; 3])
                    .atol([1e-14; 3]),
            )
            .solve()
            .unwrap();
        let theirs = crate_radau.y.last().unwrap();
        for k in 0..3 {
            assert!((end[k] - theirs[k]).abs() <= 1e-9 * theirs[k].abs(), "y{k}");
        }
        // A vector state takes the same steps.
        let v0 = y0.to_vec();
        let vector = IVP::ode(&Robertson, 0.0, 40.0, v0.clone())
            .method(Radau5::new(1e-10, 1e-14, 0.0, 100_000, &v0))
            .solve()
            .unwrap();
        assert_eq!(vector.y.last().unwrap().as_slice(), end.as_slice());
        assert_eq!(vector.steps.accepted, ours.steps.accepted);
    }
}
