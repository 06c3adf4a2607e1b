//! The one table of the generated module's items: every constant, type and function with
//! its doc and signature, each function with the body the derivation gives (`Bodies`) or,
//! after a mistake, none — the fallback's body never runs, since the crate does not compile.
//! So a model with a mistake still has every item, its `Model` included, and code using it
//! reports the one real error, not fifty missing items.

use proc_macro2::{Literal, TokenStream};
use quote::{ToTokens, quote};

use crate::ast::ModelInput;
use crate::emit::{Bodies, ReducedBodies};
use crate::shape::{ReducedShape, Shape};
use crate::span::located;

/// One generated function: its doc comment and signature, and its body where it was derived.
struct Item {
    sig: TokenStream,
    body: Option<TokenStream>,
}

impl ToTokens for Item {
    fn to_tokens(&self, out: &mut TokenStream) {
        let sig = &self.sig;
        let body = self.body.clone().unwrap_or_else(fallback_body);
        out.extend(quote! { #sig { #body } });
    }
}

fn item(sig: TokenStream, body: Option<TokenStream>) -> Item {
    Item { sig, body }
}

pub(crate) fn lit(n: usize) -> Literal {
    Literal::usize_unsuffixed(n)
}

/// The body of every generated function of a model with a mistake: never run, since the
/// mistake is a compile error.
pub(crate) fn fallback_body() -> TokenStream {
    quote! { unreachable!("the model did not compile") }
}

fn strings(v: &[String]) -> TokenStream {
    quote! { &[#(#v),*] }
}

/// The whole generated module.
pub fn module(input: &ModelInput, shape: &Shape, bodies: Option<&Bodies>) -> TokenStream {
    let attrs = &input.attrs;
    let vis = &input.vis;
    let module = &input.name;
    let header = header(shape, bodies);
    let chain = chain_items(shape, bodies);
    let reduced = shape.reduced.as_ref().map(|r| {
        let items = reduced_items(shape, r, bodies.and_then(|b| b.reduced.as_ref()));
        located(items, r.span)
    });
    // After a mistake the table is empty: nothing was derived.
    let rows = bodies.map_or(&[][..], |b| &b.equations[..]);
    let equations = quote! {
        /// Every derived equation, for audits.
        pub static EQUATIONS: &[::liftchain::EquationInfo] = &[#(#rows),*];
    };
    let chain_impl = chain_impl(shape);
    // After a mistake, functions whose callers never run are dead.
    let dead_code = bodies.is_none().then(|| quote! { dead_code, });
    quote! {
        #(#attrs)*
        #[allow(clippy::all, #dead_code unused_variables, unused_parens, non_snake_case)]
        #vis mod #module {
            use ::liftchain::nalgebra::{SMatrix, SVector, Vector2};
            use ::liftchain::DynamicsError;

            #header
            #chain
            #reduced
            #equations

            /// The model, for the runtime's generic code.
            #[derive(Debug, Clone, Copy, Default)]
            pub struct Model;

            #chain_impl
        }
    }
}

/// The constants, the types, `Params` (with `validate`) and `Inputs`.
fn header(s: &Shape, bodies: Option<&Bodies>) -> TokenStream {
    let (nl, cl) = (lit(s.n), lit(s.c));
    let model_name = &s.name;
    let (coord_list, input_list, reaction_list, point_list) = (
        strings(&s.coords),
        strings(&s.inputs.iter().map(|i| i.to_string()).collect::<Vec<_>>()),
        strings(&s.reactions),
        strings(&s.points),
    );
    let params = &s.params;
    let param_list = strings(&params.iter().map(|i| i.to_string()).collect::<Vec<_>>());
    let inputs = &s.inputs;
    let tensions = lit(s.tensions);
    let input_indices: Vec<Literal> = (0..inputs.len()).map(lit).collect();
    let validate = item(
        quote! {
            /// Checks that the values are physical: finite, positive masses and lengths,
            /// inertias about the proximal joints of at least m·l_C², a reachable constraint.
            pub fn validate(&self) -> Result<(), ::liftchain::ParamError>
        },
        bodies.map(|b| b.validate.clone()),
    );
    quote! {
        /// The model's name.
        pub const NAME: &str = #model_name;
        /// The number of coordinates (link angles).
        pub const N: usize = #nl;
        /// The number of scalar constraint conditions.
        pub const C: usize = #cl;
        /// The link angles, in chain order.
        pub const COORDINATES: &[&str] = #coord_list;
        /// The joint torques, then the muscle tensions.
        pub const INPUTS: &[&str] = #input_list;
        /// How many of `INPUTS`, the last ones, are muscle tensions (forces in N, never
        /// negative).
        pub const TENSIONS: usize = #tensions;
        /// The constraint reaction forces.
        pub const REACTIONS: &[&str] = #reaction_list;
        /// The points whose kinematics `point_positions` and friends give.
        pub const POINTS: &[&str] = #point_list;
        /// The fields of `Params`, in order.
        pub const PARAMS: &[&str] = #param_list;

        /// Link angles θ (rad), or their rates (rad/s) or accelerations (rad/s²).
        pub type Coords = SVector<f64, #nl>;
        /// Constraint reaction forces (N).
        pub type Reactions = SVector<f64, #cl>;

        /// Every parameter symbol of the model, in SI units.
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        pub struct Params {
            #(pub #params: f64,)*
        }

        /// Joint torques (N·m, counter-clockwise positive on the distal link) and muscle tensions (N).
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        pub struct Inputs {
            #(pub #inputs: f64,)*
        }

        impl Inputs {
            /// From values in `INPUTS` order.
            pub fn from_slice(u: &[f64]) -> Inputs {
                Inputs { #(#inputs: u[#input_indices],)* }
            }
        }

        impl Params {
            #validate
        }
    }
}

/// The body of a function that returns one derived scalar, where it was derived.
fn scalar<B>(b: Option<&B>, body: fn(&B) -> &TokenStream) -> Option<TokenStream> {
    b.map(|b| program(quote! { 1 }, body(b), quote! { v[0] }))
}

/// `let v: [f64; len] = body;` then `then`: a function body over one derived program.
fn program(len: TokenStream, body: &TokenStream, then: TokenStream) -> TokenStream {
    quote! {
        let v: [f64; #len] = #body;
        #then
    }
}

/// `[Vector2::new(v[0], v[1]), …]`: one vector per index from a flat program's values.
fn vectors(count: usize) -> TokenStream {
    let idx: Vec<Literal> = (0..count).map(lit).collect();
    quote! { [#(Vector2::new(v[2 * #idx], v[2 * #idx + 1])),*] }
}

/// The functions every chain has: dynamics, constraints, reactions, energies, kinematics
/// of the points, and the numeric solves (which call `::liftchain::__private`).
fn chain_items(s: &Shape, b: Option<&Bodies>) -> TokenStream {
    let items = dynamics_items(s, b)
        .into_iter()
        .chain(kinematics_items(s, b));
    let general = crate::general::items(s, b.map(|b| &b.general));
    located(quote! { #(#items)* #general }, s.span)
}

/// The mass matrix, forcing, constraint rows, forward dynamics and joint reactions.
fn dynamics_items(s: &Shape, b: Option<&Bodies>) -> Vec<Item> {
    let (nl, cl) = (lit(s.n), lit(s.c));
    vec![
        item(
            quote! {
                /// The mass matrix M(q).
                pub fn mass_matrix(p: &Params, q: &Coords) -> SMatrix<f64, #nl, #nl>
            },
            b.map(|_| quote! { mass_trig(p, q, &trig(q)) }),
        ),
        item(
            quote! {
                /// The forcing terms: gravity, velocity and actuator generalised forces, so that
                /// M q̈ = forcing + Aᵀλ.
                pub fn forcing(p: &Params, q: &Coords, qd: &Coords, u: &Inputs) -> Coords
            },
            b.map(|_| quote! { forcing_trig(p, q, qd, u, &trig(q)) }),
        ),
        item(
            quote! {
                /// The constraint residuals g(q), zero on the constraints (m).
                pub fn constraint_residual(p: &Params, q: &Coords) -> Reactions
            },
            b.map(|_| quote! { residual_trig(p, q, &trig(q)) }),
        ),
        item(
            quote! {
                /// The constraint Jacobian A = ∂g/∂q.
                pub fn constraint_jacobian(p: &Params, q: &Coords) -> SMatrix<f64, #cl, #nl>
            },
            b.map(|_| quote! { jacobian_trig(p, q, &trig(q)) }),
        ),
        item(
            quote! {
                /// −Ȧ q̇, the right side of A q̈ = −Ȧ q̇.
                pub fn constraint_velocity_term(p: &Params, q: &Coords, qd: &Coords) -> Reactions
            },
            b.map(|_| quote! { velocity_term_trig(p, q, qd, &trig(q)) }),
        ),
        item(
            quote! {
                /// q̈ and the reaction forces λ, from the KKT system
                /// [M −Aᵀ; A 0] [q̈; λ] = [forcing; −Ȧ q̇], solved through the Cholesky factors of M
                /// and of the Schur complement A M⁻¹ Aᵀ.
                pub fn forward_dynamics(p: &Params, q: &Coords, qd: &Coords, u: &Inputs) -> Result<(Coords, Reactions), DynamicsError>
            },
            b.map(|_| {
                // Each sine and cosine once for the four parts of the system.
                quote! {
                    let t = trig(q);
                    ::liftchain::__private::kkt_solve::<#nl, #cl>(
                        &mass_trig(p, q, &t),
                        &forcing_trig(p, q, qd, u, &t),
                        &jacobian_trig(p, q, &t),
                        &velocity_term_trig(p, q, qd, &t),
                    )
                }
            }),
        ),
        item(
            quote! {
                /// The force on each link from its parent body (N), in chain order.
                pub fn joint_reactions(p: &Params, q: &Coords, qd: &Coords, qdd: &Coords, u: &Inputs, lambda: &Reactions) -> [Vector2<f64>; #nl]
            },
            b.map(|b| program(quote! { 2 * #nl }, &b.reactions, vectors(s.n))),
        ),
    ]
}

/// The energies, the points' kinematics and the numeric solves of the constraints.
fn kinematics_items(s: &Shape, b: Option<&Bodies>) -> Vec<Item> {
    let cl = lit(s.c);
    let pl = lit(s.points.len());
    vec![
        item(
            quote! {
                /// Kinetic energy (J).
                pub fn kinetic_energy(p: &Params, q: &Coords, qd: &Coords) -> f64
            },
            scalar(b, |b| &b.kinetic),
        ),
        item(
            quote! {
                /// Potential energy (J), zero at y = 0.
                pub fn potential_energy(p: &Params, q: &Coords) -> f64
            },
            scalar(b, |b| &b.potential),
        ),
        item(
            quote! {
                /// The power of the joint torques and muscle tensions (W).
                pub fn actuator_power(p: &Params, q: &Coords, qd: &Coords, u: &Inputs) -> f64
            },
            b.map(|_| quote! { power_trig(p, q, qd, u, &trig(q)) }),
        ),
        item(
            quote! {
                /// Positions of `POINTS` (m).
                pub fn point_positions(p: &Params, q: &Coords) -> [Vector2<f64>; #pl]
            },
            b.map(|b| program(quote! { 2 * #pl }, &b.positions, vectors(s.points.len()))),
        ),
        item(
            quote! {
                /// Velocities of `POINTS` (m/s).
                pub fn point_velocities(p: &Params, q: &Coords, qd: &Coords) -> [Vector2<f64>; #pl]
            },
            b.map(|b| program(quote! { 2 * #pl }, &b.velocities, vectors(s.points.len()))),
        ),
        item(
            quote! {
                /// Accelerations of `POINTS` (m/s²).
                pub fn point_accelerations(p: &Params, q: &Coords, qd: &Coords, qdd: &Coords) -> [Vector2<f64>; #pl]
            },
            b.map(|b| program(quote! { 2 * #pl }, &b.accelerations, vectors(s.points.len()))),
        ),
        item(
            quote! {
                /// Newton's method on the coordinates `dependent` (one per constraint condition)
                /// until g(q) = 0 to 1e-13 m, the other coordinates held: the dependent
                /// coordinates from the independent ones, for any model.
                pub fn solve_dependent(p: &Params, q: &Coords, dependent: [usize; #cl]) -> Result<Coords, DynamicsError>
            },
            b.map(|_| {
                quote! {
                    ::liftchain::__private::solve_dependent(
                        q,
                        dependent,
                        COORDINATES,
                        |q| constraint_residual(p, q),
                        |q| constraint_jacobian(p, q),
                    )
                }
            }),
        ),
        item(
            quote! {
                /// The rates of the `dependent` coordinates that keep the constraints (A q̇ = 0),
                /// the others held.
                pub fn consistent_velocities(p: &Params, q: &Coords, qd: &Coords, dependent: [usize; #cl]) -> Result<Coords, DynamicsError>
            },
            b.map(|_| {
                quote! {
                    ::liftchain::__private::consistent_velocities(&constraint_jacobian(p, q), qd, dependent)
                }
            }),
        ),
    ]
}

/// The one-degree-of-freedom functions of a model declared with `independent`, and its
/// `OneDofModel` implementation.
fn reduced_items(s: &Shape, r: &ReducedShape, b: Option<&ReducedBodies>) -> TokenStream {
    let (i, k) = (lit(r.i), lit(r.k));
    let items = state_items(r, b)
        .into_iter()
        .chain(acceleration_items(r, b))
        .chain(statics_items(r, b));
    let one_dof = one_dof_impl(s, r);
    let end_height = item(
        quote! {
            /// The constrained point's height (m) at full extension.
            pub fn end_height(p: &Params) -> Result<f64, DynamicsError>
        },
        b.map(|b| {
            let end_height = &b.end_height;
            quote! {
                end_angle(p)?;
                let v: [f64; 1] = #end_height;
                Ok(v[0])
            }
        }),
    );
    quote! {
        /// The index of the independent and the dependent coordinate.
        pub const INDEPENDENT: usize = #i;
        pub const DEPENDENT: usize = #k;

        #(#items)*
        #one_dof
        #end_height
    }
}

/// The dependent angle, the consistent state, and the simulator's right-hand sides.
fn state_items(r: &ReducedShape, b: Option<&ReducedBodies>) -> Vec<Item> {
    let (i, k) = (lit(r.i), lit(r.k));
    let ind = &r.independent;
    let doc_dependent = format!(
        "The dependent angle {} (rad) at {ind} = `theta` (A1), on the declared branch.",
        r.dependent
    );
    vec![
        item(
            quote! {
                /// cos and sin of the dependent angle (A1) from the independent angle's sine and
                /// cosine, on the declared branch, or `Unreachable`.
                fn dependent_cos_sin(p: &Params, theta: f64, (si, ci): (f64, f64)) -> Result<[f64; 2], DynamicsError>
            },
            b.map(|b| {
                let angle = &b.angle;
                quote! {
                    if !theta.is_finite() {
                        return Err(DynamicsError::NotFinite { name: #ind });
                    }
                    ::liftchain::__private::on_constraint(#ind, theta, #angle)
                }
            }),
        ),
        item(
            quote! {
                #[doc = #doc_dependent]
                pub fn dependent_angle(p: &Params, theta: f64) -> Result<f64, DynamicsError>
            },
            Some(quote! {
                let [cd, sd] = dependent_cos_sin(p, theta, theta.sin_cos())?;
                Ok(::liftchain::__private::unit_angle(sd, cd))
            }),
        ),
        item(
            quote! {
                /// The consistent state (3) and the sines and cosines [si, ci, sd, cd] of the
                /// independent and dependent angles, each computed once; the dependent angle itself
                /// only `with_angle`, else NaN, so that a use of it cannot pass unseen.
                fn state_and_trig(p: &Params, theta: f64, omega: f64, with_angle: bool) -> Result<(Coords, Coords, [f64; 4]), DynamicsError>
            },
            b.map(|b| {
                let rate = &b.rate;
                quote! {
                    let (si, ci) = theta.sin_cos();
                    let [cd, sd] = dependent_cos_sin(p, theta, (si, ci))?;
                    let mut q = Coords::zeros();
                    q[#i] = theta;
                    q[#k] = if with_angle { ::liftchain::__private::unit_angle(sd, cd) } else { f64::NAN };
                    let mut qd = Coords::zeros();
                    qd[#i] = omega;
                    let v: [f64; 1] = #rate;
                    if !v[0].is_finite() {
                        return Err(DynamicsError::Singular);
                    }
                    qd[#k] = v[0];
                    Ok((q, qd, [si, ci, sd, cd]))
                }
            }),
        ),
        item(
            quote! {
                /// Coordinates and rates on the constraint for the independent angle and rate (3).
                pub fn consistent_state(p: &Params, theta: f64, omega: f64) -> Result<(Coords, Coords), DynamicsError>
            },
            Some(quote! { state_and_trig(p, theta, omega, true).map(|(q, qd, _)| (q, qd)) }),
        ),
        item(
            quote! {
                /// The consistent state at (`theta`, `omega`), the inputs the law gives there, the
                /// independent acceleration (rad/s²) and the inputs' power (W): (A1), (3) and (18)
                /// with every sine and cosine computed once, the simulator's right-hand side.
                pub fn reduced_motion(
                    p: &Params,
                    theta: f64,
                    omega: f64,
                    inputs: impl FnOnce(&Coords, &Coords) -> Inputs,
                ) -> Result<(Coords, Coords, Inputs, f64, f64), DynamicsError>
            },
            Some(quote! {
                let (q, qd, trig) = state_and_trig(p, theta, omega, true)?;
                let u = inputs(&q, &qd);
                let alpha = acceleration_from_trig(p, &q, &qd, &u, trig);
                Ok((q, qd, u, alpha, power_from_trig(p, &q, &qd, &u, trig)))
            }),
        ),
        item(
            quote! {
                /// The independent acceleration (rad/s²) and the inputs' power (W) at (`theta`,
                /// `omega`) for inputs that do not depend on the state, such as constant torques:
                /// the simulator's right-hand side without the dependent angle itself (an inverse
                /// cosine or sine), which only a law of the state needs here.
                pub fn reduced_rates(p: &Params, theta: f64, omega: f64, u: &Inputs) -> Result<(f64, f64), DynamicsError>
            },
            b.map(|b| {
                let needs_angle = b.needs_angle;
                quote! {
                    let (q, qd, trig) = state_and_trig(p, theta, omega, #needs_angle)?;
                    Ok((acceleration_from_trig(p, &q, &qd, u, trig), power_from_trig(p, &q, &qd, u, trig)))
                }
            }),
        ),
        item(
            quote! {
                /// The inputs' power (W) from the sines and cosines [si, ci, sd, cd].
                #[allow(unused_variables)]
                fn power_from_trig(p: &Params, q: &Coords, qd: &Coords, u: &Inputs, [si, ci, sd, cd]: [f64; 4]) -> f64
            },
            scalar(b, |b| &b.power_shared),
        ),
    ]
}

/// The accelerations on the constraint, (18) solved both ways, and the reaction (9).
fn acceleration_items(r: &ReducedShape, b: Option<&ReducedBodies>) -> Vec<Item> {
    let (i, k) = (lit(r.i), lit(r.k));
    let doc_inverse = format!(
        " (18): the torque {} (N·m) for the state and accelerations, given {} in `u`.",
        r.torque_name, r.other_name
    );
    vec![
        item(
            quote! {
                /// Accelerations on the constraint for the independent acceleration `alpha` (4).
                pub fn consistent_accelerations(p: &Params, q: &Coords, qd: &Coords, alpha: f64) -> Coords
            },
            b.map(|b| {
                let accel = &b.accel;
                quote! {
                    let mut qdd = Coords::zeros();
                    qdd[#i] = alpha;
                    let v: [f64; 1] = #accel;
                    qdd[#k] = v[0];
                    qdd
                }
            }),
        ),
        item(
            quote! {
                /// The independent angle's acceleration (rad/s²) from a consistent state and the
                /// inputs: (18) solved for it, with (4) for the dependent one.
                pub fn independent_acceleration(p: &Params, q: &Coords, qd: &Coords, u: &Inputs) -> f64
            },
            Some(quote! {
                let ((si, ci), (sd, cd)) = (q[#i].sin_cos(), q[#k].sin_cos());
                acceleration_from_trig(p, q, qd, u, [si, ci, sd, cd])
            }),
        ),
        item(
            quote! {
                /// (18) solved for the independent acceleration, from the sines and cosines
                /// [si, ci, sd, cd] of the independent and dependent angles (`q` serves a model
                /// whose equation holds an angle outside a sine or cosine).
                #[allow(unused_variables)]
                fn acceleration_from_trig(p: &Params, q: &Coords, qd: &Coords, u: &Inputs, [si, ci, sd, cd]: [f64; 4]) -> f64
            },
            scalar(b, |b| &b.forward_shared),
        ),
        item(
            quote! {
                #[doc = #doc_inverse]
                pub fn inverse_dynamics(p: &Params, q: &Coords, qd: &Coords, qdd: &Coords, u: &Inputs) -> f64
            },
            scalar(b, |b| &b.inverse),
        ),
        item(
            quote! {
                /// (9): the constraint's reaction force (N) for the state, accelerations and inputs.
                pub fn reaction(p: &Params, q: &Coords, qd: &Coords, qdd: &Coords, u: &Inputs) -> f64
            },
            scalar(b, |b| &b.reaction),
        ),
    ]
}

/// The statics (19)–(21), the constrained point (25) and full extension.
fn statics_items(r: &ReducedShape, b: Option<&ReducedBodies>) -> Vec<Item> {
    let i = lit(r.i);
    let ind = &r.independent;
    let (torque, other) = (&r.torque_name, &r.other_name);
    // With muscles, the statics are the joint torques that hold the chain still against
    // gravity together with the muscle tensions in `u`.
    let doc_static = format!(
        " (19): the static {torque} (N·m) at `q` for the {other} and the muscle tensions in `u`."
    );
    let doc_ratio = format!(
        " The static {torque} (N·m) at `q` when {other} = k·{torque}, with the muscle tensions in `u`."
    );
    let doc_other = format!(
        " (21): the static {other} (N·m) at `q` with {torque} = 0, with the muscle tensions in `u`."
    );
    vec![
        item(
            quote! {
                #[doc = #doc_static]
                pub fn static_torque(p: &Params, q: &Coords, u: &Inputs) -> f64
            },
            scalar(b, |b| &b.statics),
        ),
        item(
            quote! {
                #[doc = #doc_ratio]
                pub fn static_torque_ratio(p: &Params, q: &Coords, u: &Inputs, k: f64) -> f64
            },
            scalar(b, |b| &b.statics_ratio),
        ),
        item(
            quote! {
                #[doc = #doc_other]
                pub fn static_other_alone(p: &Params, q: &Coords, u: &Inputs) -> f64
            },
            scalar(b, |b| &b.statics_other),
        ),
        item(
            quote! {
                /// (25): the constrained point (m) at the independent angle `theta`.
                pub fn endpoint(p: &Params, theta: f64) -> Result<Vector2<f64>, DynamicsError>
            },
            b.map(|b| {
                let endpoint = &b.endpoint;
                quote! {
                    dependent_angle(p, theta)?;
                    let mut q = Coords::zeros();
                    q[#i] = theta;
                    let v: [f64; 2] = #endpoint;
                    Ok(Vector2::new(v[0], v[1]))
                }
            }),
        ),
        item(
            quote! {
                /// The independent angle (rad) at full extension, where the lift ends.
                pub fn end_angle(p: &Params) -> Result<f64, DynamicsError>
            },
            b.map(|b| {
                let end_angle = &b.end_angle;
                quote! {
                    let v: [f64; 1] = #end_angle;
                    ::liftchain::__private::end_angle(#ind, v[0])
                }
            }),
        ),
    ]
}

/// `impl OneDofModel for Model`: the trait's slices to the module's fixed-size types.
fn one_dof_impl(s: &Shape, r: &ReducedShape) -> TokenStream {
    let (i, torque, other, point) = (lit(r.i), lit(r.torque), lit(r.other), lit(r.point));
    let inputs_len = lit(s.inputs.len());
    quote! {
        impl ::liftchain::OneDofModel for Model {
            const INDEPENDENT: usize = #i;
            const TORQUE: usize = #torque;
            const OTHER_TORQUE: usize = #other;
            fn end_angle(p: &Params) -> Result<f64, DynamicsError> {
                end_angle(p)
            }
            fn consistent_state(p: &Params, theta: f64, omega: f64, q: &mut [f64], qd: &mut [f64]) -> Result<(), DynamicsError> {
                ::liftchain::__private::check_len("q", q.len(), N)?;
                ::liftchain::__private::check_len("qd", qd.len(), N)?;
                let (a, b) = consistent_state(p, theta, omega)?;
                q.copy_from_slice(a.as_slice());
                qd.copy_from_slice(b.as_slice());
                Ok(())
            }
            fn endpoint_motion(p: &Params, q: &[f64], qd: &[f64]) -> ([f64; 2], [f64; 2]) {
                let (q, qd) = (::liftchain::__private::fixed::<N>(q), ::liftchain::__private::fixed::<N>(qd));
                let (x, v) = (point_positions(p, &q)[#point], point_velocities(p, &q, &qd)[#point]);
                ([x.x, x.y], [v.x, v.y])
            }
            fn reduced_motion(
                p: &Params,
                theta: f64,
                omega: f64,
                q: &mut [f64],
                qd: &mut [f64],
                u: &mut [f64],
                inputs: &mut ::liftchain::InputsAt<'_>,
            ) -> Result<[f64; 2], DynamicsError> {
                ::liftchain::__private::check_len("q", q.len(), N)?;
                ::liftchain::__private::check_len("qd", qd.len(), N)?;
                ::liftchain::__private::check_len("u", u.len(), #inputs_len)?;
                // The law writes the inputs into `u`, where the caller reads them.
                let (a, b, _, alpha, power) = reduced_motion(p, theta, omega, |a, b| {
                    inputs(a.as_slice(), b.as_slice(), u);
                    Inputs::from_slice(u)
                })?;
                q.copy_from_slice(a.as_slice());
                qd.copy_from_slice(b.as_slice());
                Ok([alpha, power])
            }
            fn reduced_rates(p: &Params, theta: f64, omega: f64, u: &[f64]) -> Result<[f64; 2], DynamicsError> {
                ::liftchain::__private::check_len("u", u.len(), #inputs_len)?;
                let (alpha, power) = reduced_rates(p, theta, omega, &Inputs::from_slice(u))?;
                Ok([alpha, power])
            }
            fn endpoint_acceleration(p: &Params, q: &[f64], qd: &[f64], alpha: f64) -> [f64; 2] {
                let (q, qd) = (::liftchain::__private::fixed::<N>(q), ::liftchain::__private::fixed::<N>(qd));
                let qdd = consistent_accelerations(p, &q, &qd, alpha);
                let a = point_accelerations(p, &q, &qd, &qdd)[#point];
                [a.x, a.y]
            }
            fn independent_acceleration(p: &Params, q: &[f64], qd: &[f64], u: &[f64]) -> f64 {
                independent_acceleration(p, &::liftchain::__private::fixed::<N>(q), &::liftchain::__private::fixed::<N>(qd), &Inputs::from_slice(u))
            }
            fn static_torque_ratio(p: &Params, q: &[f64], u: &[f64], k: f64) -> f64 {
                static_torque_ratio(p, &::liftchain::__private::fixed::<N>(q), &Inputs::from_slice(u), k)
            }
            fn static_other_alone(p: &Params, q: &[f64], u: &[f64]) -> f64 {
                static_other_alone(p, &::liftchain::__private::fixed::<N>(q), &Inputs::from_slice(u))
            }
        }
    }
}

/// `impl ChainModel for Model`: the trait's slices to the module's fixed-size types.
fn chain_impl(s: &Shape) -> TokenStream {
    let input_count = lit(s.inputs.len());
    let state_len = lit(2 * s.n + 1);
    let motion = crate::general::trait_method(s);
    let params = &s.params;
    let param_indices: Vec<Literal> = (0..params.len()).map(lit).collect();
    let body = quote! {
        impl ::liftchain::ChainModel for Model {
            type Params = Params;
            const NAME: &'static str = NAME;
            const COORDINATES: &'static [&'static str] = COORDINATES;
            const INPUTS: &'static [&'static str] = INPUTS;
            const TENSIONS: usize = TENSIONS;
            const REACTIONS: &'static [&'static str] = REACTIONS;
            fn equations() -> &'static [::liftchain::EquationInfo] {
                EQUATIONS
            }
            fn validate(p: &Params) -> Result<(), ::liftchain::ParamError> {
                p.validate()
            }
            fn forward_dynamics(p: &Params, q: &[f64], qd: &[f64], u: &[f64], qdd: &mut [f64], lambda: &mut [f64]) -> Result<(), DynamicsError> {
                ::liftchain::__private::check_len("q", q.len(), N)?;
                ::liftchain::__private::check_len("qd", qd.len(), N)?;
                ::liftchain::__private::check_len("u", u.len(), #input_count)?;
                ::liftchain::__private::check_len("qdd", qdd.len(), N)?;
                ::liftchain::__private::check_len("lambda", lambda.len(), C)?;
                let (a, l) = forward_dynamics(p, &::liftchain::__private::fixed::<N>(q), &::liftchain::__private::fixed::<N>(qd), &Inputs::from_slice(u))?;
                qdd.copy_from_slice(a.as_slice());
                lambda.copy_from_slice(l.as_slice());
                Ok(())
            }
            fn kinetic_energy(p: &Params, q: &[f64], qd: &[f64]) -> f64 {
                kinetic_energy(p, &::liftchain::__private::fixed::<N>(q), &::liftchain::__private::fixed::<N>(qd))
            }
            fn potential_energy(p: &Params, q: &[f64]) -> f64 {
                potential_energy(p, &::liftchain::__private::fixed::<N>(q))
            }
            fn actuator_power(p: &Params, q: &[f64], qd: &[f64], u: &[f64]) -> f64 {
                actuator_power(p, &::liftchain::__private::fixed::<N>(q), &::liftchain::__private::fixed::<N>(qd), &Inputs::from_slice(u))
            }
            fn constraint_residual(p: &Params, q: &[f64], out: &mut [f64]) {
                out.copy_from_slice(constraint_residual(p, &::liftchain::__private::fixed::<N>(q)).as_slice());
            }
            const POINTS: &'static [&'static str] = POINTS;
            const PARAMS: &'static [&'static str] = PARAMS;
            fn params_from(values: &[f64]) -> Params {
                Params { #(#params: values[#param_indices],)* }
            }
            fn params_values(p: &Params) -> ::std::vec::Vec<f64> {
                ::std::vec![#(p.#params),*]
            }
            type State = [f64; #state_len];
            #motion
            fn forcing(p: &Params, q: &[f64], qd: &[f64], u: &[f64], out: &mut [f64]) {
                out.copy_from_slice(forcing(p, &::liftchain::__private::fixed::<N>(q), &::liftchain::__private::fixed::<N>(qd), &Inputs::from_slice(u)).as_slice());
            }
            fn constraint_jacobian(p: &Params, q: &[f64], out: &mut [f64]) {
                // nalgebra stores columns: the transpose's columns are the rows.
                out.copy_from_slice(constraint_jacobian(p, &::liftchain::__private::fixed::<N>(q)).transpose().as_slice());
            }
            fn point_kinematics(p: &Params, q: &[f64], qd: &[f64], qdd: &[f64], point: usize) -> [[f64; 2]; 3] {
                let (q, qd, qdd) = (::liftchain::__private::fixed::<N>(q), ::liftchain::__private::fixed::<N>(qd), ::liftchain::__private::fixed::<N>(qdd));
                assert!(point < POINTS.len(), "point {point} is not one of the {} POINTS", POINTS.len());
                point_trig(p, &q, &qd, &qdd, point, &trig(&q))
            }
            fn sample(p: &Params, q: &[f64], qd: &[f64], qdd: &[f64], u: &[f64], lambda: &[f64], point: usize, reactions: &mut [[f64; 2]]) -> (f64, f64, [[f64; 2]; 3]) {
                let (q, qd, qdd) = (::liftchain::__private::fixed::<N>(q), ::liftchain::__private::fixed::<N>(qd), ::liftchain::__private::fixed::<N>(qdd));
                assert!(point < POINTS.len(), "point {point} is not one of the {} POINTS", POINTS.len());
                let t = trig(&q);
                let v = sample_trig(p, &q, &qd, &qdd, &Inputs::from_slice(u), &::liftchain::__private::fixed::<C>(lambda), &t);
                for (k, o) in reactions.iter_mut().enumerate().take(N) {
                    *o = [v[2 * k], v[2 * k + 1]];
                }
                (v[2 * N], v[2 * N + 1], point_trig(p, &q, &qd, &qdd, point, &t))
            }
            fn joint_reactions(p: &Params, q: &[f64], qd: &[f64], qdd: &[f64], u: &[f64], lambda: &[f64], out: &mut [[f64; 2]]) {
                let (q, qd, qdd) = (::liftchain::__private::fixed::<N>(q), ::liftchain::__private::fixed::<N>(qd), ::liftchain::__private::fixed::<N>(qdd));
                let r = joint_reactions(p, &q, &qd, &qdd, &Inputs::from_slice(u), &::liftchain::__private::fixed::<C>(lambda));
                for (o, f) in out.iter_mut().zip(r) {
                    *o = [f.x, f.y];
                }
            }
            fn on_constraints(p: &Params, q: &mut [f64], qd: &mut [f64], dependent: &[usize]) -> Result<(), DynamicsError> {
                ::liftchain::__private::check_len("q", q.len(), N)?;
                ::liftchain::__private::check_len("qd", qd.len(), N)?;
                let dependent = ::liftchain::__private::dependent_indices::<C>(dependent, N)?;
                let on = solve_dependent(p, &::liftchain::__private::fixed::<N>(q), dependent)?;
                let rates = consistent_velocities(p, &on, &::liftchain::__private::fixed::<N>(qd), dependent)?;
                q.copy_from_slice(on.as_slice());
                qd.copy_from_slice(rates.as_slice());
                Ok(())
            }
        }
    };
    located(body, s.span)
}
