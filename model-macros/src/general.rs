//! The general path's right-hand side in one generated function: the state put on the
//! constraints, the inputs of a law, and the KKT dynamics with the power, every sine and
//! cosine of the link angles computed once per configuration (`Expr::with_trig`) instead of
//! once in each generated function it calls.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use crate::emit::GeneralBodies;
use crate::items::{fallback_body, lit};
use crate::shape::Shape;

/// The body of a function over one derived program, or the fallback's.
fn body(b: Option<&GeneralBodies>, f: impl FnOnce(&GeneralBodies) -> TokenStream) -> TokenStream {
    b.map_or_else(fallback_body, f)
}

/// `trig`, the `*_trig` forms and `general_motion`.
pub fn items(s: &Shape, b: Option<&GeneralBodies>) -> TokenStream {
    let (nl, cl) = (lit(s.n), lit(s.c));
    let idx: Vec<Literal> = (0..s.n).map(lit).collect();
    let residual = body(b, |b| {
        let e = &b.residual;
        quote! { let v: [f64; #cl] = #e; Reactions::from_column_slice(&v) }
    });
    let jacobian = body(b, |b| {
        let e = &b.jacobian;
        quote! { let v: [f64; #cl * #nl] = #e; SMatrix::from_row_slice(&v) }
    });
    let mass = body(b, |b| {
        let e = &b.mass;
        quote! { let v: [f64; #nl * #nl] = #e; SMatrix::from_row_slice(&v) }
    });
    let forcing = body(b, |b| {
        let e = &b.forcing;
        quote! { let v: [f64; #nl] = #e; Coords::from_column_slice(&v) }
    });
    let velocity = body(b, |b| {
        let e = &b.velocity;
        quote! { let v: [f64; #cl] = #e; Reactions::from_column_slice(&v) }
    });
    let power = body(b, |b| {
        let e = &b.power;
        quote! { let v: [f64; 1] = #e; v[0] }
    });
    let sample_len = lit(2 * s.n + 2);
    let sample = body(b, |b| {
        let e = &b.sample;
        quote! { let v: [f64; #sample_len] = #e; v }
    });
    let names: Vec<(proc_macro2::Ident, proc_macro2::Ident)> = (0..s.n)
        .map(|i| (quote::format_ident!("s{i}"), quote::format_ident!("c{i}")))
        .collect();
    let pattern = names.iter().map(|(sn, cn)| quote! { (#sn, #cn) });
    let pattern = quote! { [#(#pattern),*]: &[(f64, f64); #nl] };
    let point_arms: Vec<TokenStream> = (0..s.points.len())
        .map(|i| {
            let arm = body(b, |b| {
                let e = &b.points[i];
                quote! { let v: [f64; 6] = #e; [[v[0], v[1]], [v[2], v[3]], [v[4], v[5]]] }
            });
            let i = lit(i);
            quote! { #i => { #arm } }
        })
        .collect();
    quote! {
        /// The sine and cosine of each link angle.
        fn trig(q: &Coords) -> [(f64, f64); #nl] {
            [#(q[#idx].sin_cos()),*]
        }

        /// g(q) from the angles' sines and cosines.
        #[allow(unused_variables)]
        fn residual_trig(p: &Params, q: &Coords, #pattern) -> Reactions { #residual }

        /// A = ∂g/∂q from the angles' sines and cosines.
        #[allow(unused_variables)]
        fn jacobian_trig(p: &Params, q: &Coords, #pattern) -> SMatrix<f64, #cl, #nl> { #jacobian }

        /// M(q) from the angles' sines and cosines.
        #[allow(unused_variables)]
        fn mass_trig(p: &Params, q: &Coords, #pattern) -> SMatrix<f64, #nl, #nl> { #mass }

        /// The forcing from the angles' sines and cosines.
        #[allow(unused_variables)]
        fn forcing_trig(p: &Params, q: &Coords, qd: &Coords, u: &Inputs, #pattern) -> Coords { #forcing }

        /// −Ȧ q̇ from the angles' sines and cosines.
        #[allow(unused_variables)]
        fn velocity_term_trig(p: &Params, q: &Coords, qd: &Coords, #pattern) -> Reactions { #velocity }

        /// The inputs' power from the angles' sines and cosines.
        #[allow(unused_variables)]
        fn power_trig(p: &Params, q: &Coords, qd: &Coords, u: &Inputs, #pattern) -> f64 { #power }

        /// Each joint's reaction (x, y), then the kinetic and the potential energy, from the
        /// angles' sines and cosines.
        #[allow(unused_variables)]
        fn sample_trig(p: &Params, q: &Coords, qd: &Coords, qdd: &Coords, u: &Inputs, lambda: &Reactions, #pattern) -> [f64; #sample_len] { #sample }

        /// The position, velocity and acceleration of `POINTS[point]` from the angles' sines
        /// and cosines, the other points not computed; NaN past `POINTS`.
        #[allow(unused_variables)]
        fn point_trig(p: &Params, q: &Coords, qd: &Coords, qdd: &Coords, point: usize, #pattern) -> [[f64; 2]; 3] {
            match point {
                #(#point_arms)*
                _ => [[f64::NAN; 2]; 3],
            }
        }

        /// The general path's right-hand side: (q, q̇) put on the constraints (Newton's method
        /// on `dependent`, then A q̇ = 0 for their rates), the inputs the law gives there, q̈
        /// and λ from the KKT system and the inputs' power — each sine and cosine computed
        /// once for the final configuration.
        pub fn general_motion(
            p: &Params,
            q: &Coords,
            qd: &Coords,
            dependent: [usize; #cl],
            inputs: impl FnOnce(&Coords, &Coords) -> Inputs,
        ) -> Result<(Coords, Coords, Inputs, Coords, Reactions, f64), DynamicsError> {
            let (q, t) = ::liftchain::__private::solve_dependent_with(
                q,
                dependent,
                COORDINATES,
                trig,
                |q, t, step| ::liftchain::__private::moved_trig(q, t, &dependent, step),
                |q, t| residual_trig(p, q, t),
                |q, t| jacobian_trig(p, q, t),
            )?;
            let a = jacobian_trig(p, &q, &t);
            let qd = ::liftchain::__private::consistent_velocities(&a, qd, dependent)?;
            let u = inputs(&q, &qd);
            let (qdd, lambda) = ::liftchain::__private::kkt_solve::<#nl, #cl>(
                &mass_trig(p, &q, &t),
                &forcing_trig(p, &q, &qd, &u, &t),
                &a,
                &velocity_term_trig(p, &q, &qd, &t),
            )?;
            let power = power_trig(p, &q, &qd, &u, &t);
            Ok((q, qd, u, qdd, lambda, power))
        }
    }
}

/// `ChainModel::motion`: `general_motion` through the trait's slices.
pub fn trait_method(s: &Shape) -> TokenStream {
    let inputs_len = lit(s.inputs.len());
    quote! {
        #[allow(clippy::too_many_arguments)]
        fn motion(
            p: &Params,
            q: &mut [f64],
            qd: &mut [f64],
            dependent: &[usize],
            inputs: &mut ::liftchain::InputsAt<'_>,
            u: &mut [f64],
            qdd: &mut [f64],
            lambda: &mut [f64],
        ) -> Result<f64, DynamicsError> {
            ::liftchain::__private::check_len("q", q.len(), N)?;
            ::liftchain::__private::check_len("qd", qd.len(), N)?;
            ::liftchain::__private::check_len("u", u.len(), #inputs_len)?;
            ::liftchain::__private::check_len("qdd", qdd.len(), N)?;
            ::liftchain::__private::check_len("lambda", lambda.len(), C)?;
            let dependent = ::liftchain::__private::dependent_indices::<C>(dependent, N)?;
            // The law writes the inputs into `u`, where the caller reads them.
            let (a, b, _, acc, l, power) = general_motion(
                p,
                &::liftchain::__private::fixed::<N>(q),
                &::liftchain::__private::fixed::<N>(qd),
                dependent,
                |a, b| {
                    inputs(a.as_slice(), b.as_slice(), u);
                    Inputs::from_slice(u)
                },
            )?;
            q.copy_from_slice(a.as_slice());
            qd.copy_from_slice(b.as_slice());
            qdd.copy_from_slice(acc.as_slice());
            lambda.copy_from_slice(l.as_slice());
            Ok(power)
        }
    }
}
