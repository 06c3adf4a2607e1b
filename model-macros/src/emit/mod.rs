//! Emission: the derived equations become a module of plain Rust functions over nalgebra
//! fixed-size types, an audit table, and a `ChainModel` implementation. Each function's
//! body is one straight-line `Program` printed by `liftchain-derive`, so nothing is
//! computed twice and nothing allocates.

use std::str::FromStr;

use liftchain_derive::mechanics::Derivation;
use liftchain_derive::{Expr, Program, Symbol, SymbolKind};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::ast::ModelInput;
use crate::lower::Lowered;

/// How each symbol reads in generated code.
#[derive(Clone)]
pub struct Names {
    coords: Vec<Symbol>,
    reactions: Vec<Symbol>,
    ratio: Option<Symbol>,
    /// Placeholders for values a function computes before its body (sines, cosines).
    locals: Vec<(Symbol, String)>,
}

impl Names {
    fn name(&self, s: &Symbol) -> String {
        if let Some((_, local)) = self.locals.iter().find(|(l, _)| l == s) {
            return local.clone();
        }
        match s.kind() {
            SymbolKind::Param if Some(s) == self.ratio.as_ref() => "k".into(),
            SymbolKind::Param => format!("p.{}", s.name()),
            SymbolKind::Coord { order } => {
                let i = self
                    .coords
                    .iter()
                    .position(|c| c.name() == s.name())
                    .expect("a coordinate of the model");
                format!(
                    "{}[{i}]",
                    ["q", "qd", "qdd"]
                        .get(order as usize)
                        .copied()
                        .unwrap_or("qdd")
                )
            }
            SymbolKind::Input => match self.reactions.iter().position(|r| r == s) {
                Some(k) => format!("lambda[{k}]"),
                None => format!("u.{}", s.name()),
            },
        }
    }

    /// `{ let …; [e0, e1, …] }`: the expressions computed by one shared program.
    fn body(&self, exprs: &[Expr]) -> syn::Result<TokenStream> {
        let names: Vec<String> = (0..exprs.len()).map(|i| format!("e{i}")).collect();
        let program = Program::new(names.iter().map(String::as_str).zip(exprs))
            .map_err(|e| syn::Error::new(proc_macro2::Span::call_site(), e))?;
        let code = program.to_rust(&|s| self.name(s));
        let text = format!(
            "{{ {} [{}] }}",
            code.lets.join(" "),
            code.outputs.join(", ")
        );
        TokenStream::from_str(&text).map_err(|e| syn::Error::new(proc_macro2::Span::call_site(), e))
    }
}

fn lit(n: usize) -> Literal {
    Literal::usize_unsuffixed(n)
}

fn strings(v: &[String]) -> TokenStream {
    quote! { &[#(#v),*] }
}

pub fn emit(input: &ModelInput, lowered: &Lowered, d: &Derivation) -> syn::Result<TokenStream> {
    let reactions: Vec<Symbol> = d.constraints.iter().map(|c| c.force.clone()).collect();
    let names = Names {
        coords: d.coords.clone(),
        reactions: reactions.clone(),
        ratio: d.reduced.as_ref().map(|r| r.ratio_symbol.clone()),
        locals: Vec::new(),
    };
    let n = d.coords.len();
    let c = d.constraints.len();
    let (nl, cl, kl) = (lit(n), lit(c), lit(n + c));
    let attrs = &input.attrs;
    let vis = &input.vis;
    let module = &input.name;
    let model_name = module.to_string();

    // Parameters, inputs.
    let params: Vec<_> = lowered
        .params
        .iter()
        .map(|s| format_ident!("{}", s.name()))
        .collect();
    let inputs = lowered.inputs();
    let input_idents: Vec<_> = inputs
        .iter()
        .map(|s| format_ident!("{}", s.name()))
        .collect();
    let input_count = lit(inputs.len());
    let coord_names: Vec<String> = d.coords.iter().map(|s| s.name().to_string()).collect();
    let input_names: Vec<String> = inputs.iter().map(|s| s.name().to_string()).collect();
    let reaction_names: Vec<String> = reactions.iter().map(|s| s.name().to_string()).collect();
    let (coord_list, input_list, reaction_list) = (
        strings(&coord_names),
        strings(&input_names),
        strings(&reaction_names),
    );
    let input_indices: Vec<Literal> = (0..inputs.len()).map(lit).collect();

    let mass: Vec<Expr> = d.mass_matrix.iter().flatten().cloned().collect();
    let mass_body = names.body(&mass)?;
    let forcing: Vec<Expr> = d
        .passive
        .iter()
        .zip(&d.actuation)
        .map(|(p, a)| p + a)
        .collect();
    let forcing_body = names.body(&forcing)?;
    let residual_body = names.body(
        &d.constraints
            .iter()
            .map(|c| c.residual.clone())
            .collect::<Vec<_>>(),
    )?;
    let jacobian_body = names.body(
        &d.constraints
            .iter()
            .flat_map(|c| c.jacobian.clone())
            .collect::<Vec<_>>(),
    )?;
    let velocity_body = names.body(
        &d.constraints
            .iter()
            .map(|c| c.velocity_term.clone())
            .collect::<Vec<_>>(),
    )?;
    let reaction_body = names.body(
        &d.joint_reactions
            .iter()
            .flat_map(|r| r.force.clone())
            .collect::<Vec<_>>(),
    )?;
    let kinetic_body = names.body(std::slice::from_ref(&d.kinetic_energy))?;
    let potential_body = names.body(std::slice::from_ref(&d.potential_energy))?;
    let power_body = names.body(std::slice::from_ref(&d.actuator_power))?;
    let point_names: Vec<String> = d.points.iter().map(|p| p.name.clone()).collect();
    let point_count = lit(d.points.len());
    let point_list = strings(&point_names);
    let positions = names.body(
        &d.points
            .iter()
            .flat_map(|p| p.position.clone())
            .collect::<Vec<_>>(),
    )?;
    let velocities = names.body(
        &d.points
            .iter()
            .flat_map(|p| p.velocity.clone())
            .collect::<Vec<_>>(),
    )?;
    let accelerations = names.body(
        &d.points
            .iter()
            .flat_map(|p| p.acceleration.clone())
            .collect::<Vec<_>>(),
    )?;
    let joint_indices: Vec<Literal> = (0..n).map(lit).collect();
    let point_indices: Vec<Literal> = (0..d.points.len()).map(lit).collect();

    let validate = validation(lowered, d, &names)?;
    let reduced = match &d.reduced {
        Some(r) => reduced_items(r, d, &names, inputs.len())?,
        None => TokenStream::new(),
    };
    let equations = d.equations().into_iter().map(|e| {
        let (name, text, latex) = (&e.name, e.text(), e.latex());
        let article = match e.article {
            Some(a) => quote! { ::core::option::Option::Some(#a) },
            None => quote! { ::core::option::Option::None },
        };
        let (ops, cse) = (e.rhs.op_count(), e.rhs.cse_op_count());
        quote! {
            ::liftchain::EquationInfo { name: #name, article: #article, text: #text, latex: #latex, ops: #ops, cse_ops: #cse }
        }
    });

    Ok(quote! {
        #(#attrs)*
        #[allow(clippy::all, unused_variables, unused_parens, non_snake_case)]
        #vis mod #module {
            use ::liftchain::nalgebra::{SMatrix, SVector, Vector2};
            use ::liftchain::DynamicsError;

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
            /// The constraint reaction forces.
            pub const REACTIONS: &[&str] = #reaction_list;
            /// The points whose kinematics `point_positions` and friends give.
            pub const POINTS: &[&str] = #point_list;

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
                #(pub #input_idents: f64,)*
            }

            impl Inputs {
                /// From values in `INPUTS` order.
                pub fn from_slice(u: &[f64]) -> Inputs {
                    Inputs { #(#input_idents: u[#input_indices],)* }
                }
            }

            #validate

            /// The mass matrix M(q).
            pub fn mass_matrix(p: &Params, q: &Coords) -> SMatrix<f64, #nl, #nl> {
                let v: [f64; #nl * #nl] = #mass_body;
                SMatrix::from_row_slice(&v)
            }

            /// The forcing terms: gravity, velocity and actuator generalised forces, so that
            /// M q̈ = forcing + Aᵀλ.
            pub fn forcing(p: &Params, q: &Coords, qd: &Coords, u: &Inputs) -> Coords {
                let v: [f64; #nl] = #forcing_body;
                Coords::from_column_slice(&v)
            }

            /// The constraint residuals g(q), zero on the constraints (m).
            pub fn constraint_residual(p: &Params, q: &Coords) -> Reactions {
                let v: [f64; #cl] = #residual_body;
                Reactions::from_column_slice(&v)
            }

            /// The constraint Jacobian A = ∂g/∂q.
            pub fn constraint_jacobian(p: &Params, q: &Coords) -> SMatrix<f64, #cl, #nl> {
                let v: [f64; #cl * #nl] = #jacobian_body;
                SMatrix::from_row_slice(&v)
            }

            /// −Ȧ q̇, the right side of A q̈ = −Ȧ q̇.
            pub fn constraint_velocity_term(p: &Params, q: &Coords, qd: &Coords) -> Reactions {
                let v: [f64; #cl] = #velocity_body;
                Reactions::from_column_slice(&v)
            }

            /// q̈ and the reaction forces λ, from the KKT system
            /// [M −Aᵀ; A 0] [q̈; λ] = [forcing; −Ȧ q̇], solved by LU.
            pub fn forward_dynamics(p: &Params, q: &Coords, qd: &Coords, u: &Inputs) -> Result<(Coords, Reactions), DynamicsError> {
                let m = mass_matrix(p, q);
                let f = forcing(p, q, qd, u);
                let a = constraint_jacobian(p, q);
                let b = constraint_velocity_term(p, q, qd);
                let mut kkt = SMatrix::<f64, #kl, #kl>::zeros();
                let mut rhs = SVector::<f64, #kl>::zeros();
                for i in 0..N {
                    for j in 0..N {
                        kkt[(i, j)] = m[(i, j)];
                    }
                    rhs[i] = f[i];
                }
                for r in 0..C {
                    for j in 0..N {
                        kkt[(N + r, j)] = a[(r, j)];
                        kkt[(j, N + r)] = -a[(r, j)];
                    }
                    rhs[N + r] = b[r];
                }
                let x = kkt.lu().solve(&rhs).ok_or(DynamicsError::Singular)?;
                if !x.iter().all(|v| v.is_finite()) {
                    return Err(DynamicsError::Singular);
                }
                Ok((Coords::from_fn(|i, _| x[i]), Reactions::from_fn(|r, _| x[N + r])))
            }

            /// The force on each link from its parent body (N), in chain order.
            pub fn joint_reactions(p: &Params, q: &Coords, qd: &Coords, qdd: &Coords, u: &Inputs, lambda: &Reactions) -> [Vector2<f64>; #nl] {
                let v: [f64; 2 * #nl] = #reaction_body;
                [#(Vector2::new(v[2 * #joint_indices], v[2 * #joint_indices + 1])),*]
            }

            /// Kinetic energy (J).
            pub fn kinetic_energy(p: &Params, q: &Coords, qd: &Coords) -> f64 {
                let v: [f64; 1] = #kinetic_body;
                v[0]
            }

            /// Potential energy (J), zero at y = 0.
            pub fn potential_energy(p: &Params, q: &Coords) -> f64 {
                let v: [f64; 1] = #potential_body;
                v[0]
            }

            /// The power of the joint torques and muscle tensions (W).
            pub fn actuator_power(p: &Params, q: &Coords, qd: &Coords, u: &Inputs) -> f64 {
                let v: [f64; 1] = #power_body;
                v[0]
            }

            /// Positions of `POINTS` (m).
            pub fn point_positions(p: &Params, q: &Coords) -> [Vector2<f64>; #point_count] {
                let v: [f64; 2 * #point_count] = #positions;
                [#(Vector2::new(v[2 * #point_indices], v[2 * #point_indices + 1])),*]
            }

            /// Velocities of `POINTS` (m/s).
            pub fn point_velocities(p: &Params, q: &Coords, qd: &Coords) -> [Vector2<f64>; #point_count] {
                let v: [f64; 2 * #point_count] = #velocities;
                [#(Vector2::new(v[2 * #point_indices], v[2 * #point_indices + 1])),*]
            }

            /// Accelerations of `POINTS` (m/s²).
            pub fn point_accelerations(p: &Params, q: &Coords, qd: &Coords, qdd: &Coords) -> [Vector2<f64>; #point_count] {
                let v: [f64; 2 * #point_count] = #accelerations;
                [#(Vector2::new(v[2 * #point_indices], v[2 * #point_indices + 1])),*]
            }

            /// Newton's method on the coordinates `dependent` (one per constraint condition)
            /// until g(q) = 0 to 1e-13 m, the other coordinates held: the dependent
            /// coordinates from the independent ones, for any model.
            pub fn solve_dependent(p: &Params, q: &Coords, dependent: [usize; #cl]) -> Result<Coords, DynamicsError> {
                let mut q = *q;
                for _ in 0..50 {
                    let g = constraint_residual(p, &q);
                    if g.iter().all(|r| r.abs() <= 1e-13) {
                        return Ok(q);
                    }
                    let a = constraint_jacobian(p, &q);
                    let j = SMatrix::<f64, #cl, #cl>::from_fn(|r, k| a[(r, dependent[k])]);
                    let step = j.lu().solve(&g).ok_or(DynamicsError::Singular)?;
                    for (k, &c) in dependent.iter().enumerate() {
                        q[c] -= step[k];
                    }
                    if !q.iter().all(|v| v.is_finite()) {
                        break;
                    }
                }
                let (coordinate, value) = dependent.first().map_or(("", 0.0), |&c| (COORDINATES[c], q[c]));
                Err(DynamicsError::Unreachable { coordinate, value, why: "Newton's method found no configuration on the constraints" })
            }

            /// The rates of the `dependent` coordinates that keep the constraints (A q̇ = 0),
            /// the others held.
            pub fn consistent_velocities(p: &Params, q: &Coords, qd: &Coords, dependent: [usize; #cl]) -> Result<Coords, DynamicsError> {
                let a = constraint_jacobian(p, q);
                let j = SMatrix::<f64, #cl, #cl>::from_fn(|r, k| a[(r, dependent[k])]);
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

            #reduced

            /// Every derived equation, for audits.
            pub static EQUATIONS: &[::liftchain::EquationInfo] = &[#(#equations),*];

            /// The model, for the runtime's generic code.
            #[derive(Debug, Clone, Copy, Default)]
            pub struct Model;

            fn check_len(what: &'static str, got: usize, expected: usize) -> Result<(), DynamicsError> {
                if got == expected { Ok(()) } else { Err(DynamicsError::WrongLength { what, expected, got }) }
            }

            impl ::liftchain::ChainModel for Model {
                type Params = Params;
                const NAME: &'static str = NAME;
                const COORDINATES: &'static [&'static str] = COORDINATES;
                const INPUTS: &'static [&'static str] = INPUTS;
                const REACTIONS: &'static [&'static str] = REACTIONS;
                fn equations() -> &'static [::liftchain::EquationInfo] {
                    EQUATIONS
                }
                fn validate(p: &Params) -> Result<(), ::liftchain::ParamError> {
                    p.validate()
                }
                fn forward_dynamics(p: &Params, q: &[f64], qd: &[f64], u: &[f64], qdd: &mut [f64], lambda: &mut [f64]) -> Result<(), DynamicsError> {
                    check_len("q", q.len(), N)?;
                    check_len("qd", qd.len(), N)?;
                    check_len("u", u.len(), #input_count)?;
                    check_len("qdd", qdd.len(), N)?;
                    check_len("lambda", lambda.len(), C)?;
                    let (a, l) = forward_dynamics(p, &Coords::from_column_slice(q), &Coords::from_column_slice(qd), &Inputs::from_slice(u))?;
                    qdd.copy_from_slice(a.as_slice());
                    lambda.copy_from_slice(l.as_slice());
                    Ok(())
                }
                fn kinetic_energy(p: &Params, q: &[f64], qd: &[f64]) -> f64 {
                    kinetic_energy(p, &Coords::from_column_slice(q), &Coords::from_column_slice(qd))
                }
                fn potential_energy(p: &Params, q: &[f64]) -> f64 {
                    potential_energy(p, &Coords::from_column_slice(q))
                }
                fn actuator_power(p: &Params, q: &[f64], qd: &[f64], u: &[f64]) -> f64 {
                    actuator_power(p, &Coords::from_column_slice(q), &Coords::from_column_slice(qd), &Inputs::from_slice(u))
                }
                fn constraint_residual(p: &Params, q: &[f64], out: &mut [f64]) {
                    out.copy_from_slice(constraint_residual(p, &Coords::from_column_slice(q)).as_slice());
                }
            }
        }
    })
}

/// `Params::validate`: finite values, positive masses and lengths, inertias about the
/// proximal joint of at least m·l_C², and (for a reduced model) a reachable full extension.
fn validation(lowered: &Lowered, d: &Derivation, names: &Names) -> syn::Result<TokenStream> {
    let all: Vec<_> = lowered
        .params
        .iter()
        .map(|s| (s.name().to_string(), format_ident!("{}", s.name())))
        .collect();
    let finite = all.iter().map(|(n, i)| quote! {
        if !self.#i.is_finite() {
            return Err(::liftchain::ParamError { name: #n, value: self.#i, requirement: "must be a finite number".into() });
        }
    });
    let mut checks = Vec::new();
    for l in &lowered.model.links {
        let (Some(m), Some(len), Some(com), Some(inertia)) =
            (&l.mass, &l.length, &l.com, &l.inertia)
        else {
            continue;
        };
        let (mn, ln, cn, inn) = (m.name(), len.name(), com.name(), inertia.name());
        let (mi, li, ci, ii) = (
            format_ident!("{mn}"),
            format_ident!("{ln}"),
            format_ident!("{cn}"),
            format_ident!("{inn}"),
        );
        let link = &l.name;
        let inertia_rule =
            format!("the inertia of `{link}` about its proximal joint must be at least {mn}·{cn}²");
        checks.push(quote! {
            if !(self.#mi > 0.0) {
                return Err(::liftchain::ParamError { name: #mn, value: self.#mi, requirement: "must be positive (kg)".into() });
            }
            if !(self.#li > 0.0) {
                return Err(::liftchain::ParamError { name: #ln, value: self.#li, requirement: "must be positive (m)".into() });
            }
            if self.#ii < self.#mi * self.#ci * self.#ci * (1.0 - 1e-12) {
                return Err(::liftchain::ParamError {
                    name: #inn,
                    value: self.#ii,
                    requirement: format!("{} = {} kg·m²", #inertia_rule, self.#mi * self.#ci * self.#ci),
                });
            }
        });
    }
    if let Some(g) = &lowered.model.gravity {
        let (gn, gi) = (g.name(), format_ident!("{}", g.name()));
        checks.push(quote! {
            if self.#gi < 0.0 {
                return Err(::liftchain::ParamError { name: #gn, value: self.#gi, requirement: "must not be negative (gravity acts along −y)".into() });
            }
        });
    }
    if let Some(r) = &d.reduced {
        let body = names.body(std::slice::from_ref(&r.end_angle))?;
        let name = reach_param(d, lowered);
        let vi = format_ident!("{name}");
        let lengths: Vec<_> = link_lengths(lowered)
            .iter()
            .map(|s| format_ident!("{}", s.name()))
            .collect();
        let sum = lengths
            .iter()
            .map(|s| s.to_string())
            .collect::<Vec<_>>()
            .join(" + ");
        checks.push(quote! {
            let p = self;
            let end: [f64; 1] = #body;
            if !end[0].is_finite() {
                let reach = 0.0 #(+ self.#lengths)*;
                return Err(::liftchain::ParamError {
                    name: #name,
                    value: self.#vi,
                    requirement: format!(
                        "puts the constrained point out of reach of the fully extended chain, whose links add up to {} = {reach:.4} m",
                        #sum
                    ),
                });
            }
        });
    }
    Ok(quote! {
        impl Params {
            /// Checks that the values are physical: finite, positive masses and lengths,
            /// inertias about the proximal joints of at least m·l_C², a reachable constraint.
            pub fn validate(&self) -> Result<(), ::liftchain::ParamError> {
                #(#finite)*
                #(#checks)*
                Ok(())
            }
        }
    })
}

/// The parameter to name when the constraint is out of reach: one in the constraint's
/// locus if there is one, else the first link's length.
fn reach_param(d: &Derivation, lowered: &Lowered) -> String {
    let c = &d.constraints[0];
    let lengths = link_lengths(lowered);
    let candidate = c
        .residual
        .symbols()
        .into_iter()
        .find(|s| s.kind() == SymbolKind::Param && !lengths.contains(&s))
        .or_else(|| lengths.first().map(|s| (*s).clone()));
    candidate.map(|s| s.name().to_string()).unwrap_or_default()
}

/// The links' length parameters, in chain order.
fn link_lengths(lowered: &Lowered) -> Vec<&Symbol> {
    lowered
        .model
        .links
        .iter()
        .filter_map(|l| l.length.as_ref())
        .collect()
}

/// The one-degree-of-freedom functions of a reduced model.
fn reduced_items(
    r: &liftchain_derive::mechanics::Reduced,
    d: &Derivation,
    names: &Names,
    input_count: usize,
) -> syn::Result<TokenStream> {
    let i = lit(d
        .coords
        .iter()
        .position(|c| *c == r.independent)
        .expect("independent coordinate"));
    let k = lit(d
        .coords
        .iter()
        .position(|c| *c == r.dependent)
        .expect("dependent coordinate"));
    let (ind, dep) = (
        r.independent.name().to_string(),
        r.dependent.name().to_string(),
    );
    // The one-degree-of-freedom path computes sin and cos of each angle once: the
    // dependent angle's come from the constraint (A1), and sines and cosines of sums and
    // differences are expanded in them.
    let locals = ["si", "ci", "sd", "cd"].map(|n| (Symbol::placeholder(n), n.to_string()));
    let local = |i: usize| Expr::symbol(&locals[i].0);
    let trig = [
        (r.independent.clone(), local(0), local(1)),
        (r.dependent.clone(), local(2), local(3)),
    ];
    let fused = Names {
        locals: locals.to_vec(),
        ..names.clone()
    };
    let shared = |e: &Expr| -> syn::Result<Expr> {
        e.with_trig(&trig)
            .map_err(|e| syn::Error::new(proc_macro2::Span::call_site(), e))
    };
    let angle = fused.body(&[shared(&r.dependent_cos)?, shared(&r.dependent_sin)?])?;
    let rate = fused.body(&[shared(&r.rate)?])?;
    let (forward_t, power_t) = (
        shared(&r.independent_acceleration)?,
        shared(&d.actuator_power)?,
    );
    // The dependent angle itself (an atan2) is computed for constant inputs only where the
    // acceleration or the power holds it outside a sine or cosine.
    let needs_angle = forward_t.contains(&r.dependent) || power_t.contains(&r.dependent);
    let forward_shared = fused.body(&[forward_t])?;
    let power_shared = fused.body(&[power_t])?;
    let accel = names.body(std::slice::from_ref(&r.acceleration))?;
    let inverse = names.body(std::slice::from_ref(&r.eom_torque))?;
    let reaction = names.body(std::slice::from_ref(&r.reaction))?;
    let statics = names.body(std::slice::from_ref(&r.static_torque))?;
    let statics_ratio = names.body(std::slice::from_ref(&r.static_torque_ratio))?;
    let statics_other = names.body(std::slice::from_ref(&r.static_other_alone))?;
    let endpoint = names.body(&r.endpoint)?;
    let end_angle = names.body(std::slice::from_ref(&r.end_angle))?;
    let end_height = names.body(std::slice::from_ref(&r.end_height))?;
    let (torque, other) = (
        r.torque.name().to_string(),
        r.other_torque.name().to_string(),
    );
    let input_index = |s: &Symbol| {
        let torques: Vec<&Symbol> = d.joint_torques().collect();
        lit(torques
            .iter()
            .position(|t| *t == s)
            .expect("a joint torque"))
    };
    let (torque_index, other_index) = (input_index(&r.torque), input_index(&r.other_torque));
    let inputs_len = lit(input_count);
    let point_name = format!("{}.point", d.constraints[0].constraint);
    let point_index = lit(d
        .points
        .iter()
        .position(|p| p.name == point_name)
        .expect("the constrained point"));
    let doc_dependent =
        format!("The dependent angle {dep} (rad) at {ind} = `theta` (A1), on the declared branch.");
    let doc_inverse = format!(
        " (18): the torque {torque} (N·m) for the state and accelerations, given {other} in `u`."
    );
    let doc_static = format!(" (19): the static {torque} (N·m) at `q` for the {other} in `u`.");
    let doc_ratio = format!(" The static {torque} (N·m) at `q` when {other} = k·{torque}.");
    let doc_other = format!(" (21): the static {other} (N·m) at `q` with {torque} = 0.");
    Ok(quote! {
        /// The index of the independent and the dependent coordinate.
        pub const INDEPENDENT: usize = #i;
        pub const DEPENDENT: usize = #k;

        /// cos and sin of the dependent angle (A1) from the independent angle's sine and
        /// cosine, on the declared branch, or `Unreachable`.
        fn dependent_cos_sin(p: &Params, theta: f64, (si, ci): (f64, f64)) -> Result<[f64; 2], DynamicsError> {
            if !theta.is_finite() {
                return Err(DynamicsError::NotFinite { name: #ind });
            }
            let v: [f64; 2] = #angle;
            if !(v[0].is_finite() && v[1].is_finite()) || v[0].abs() > 1.0 + 1e-12 {
                return Err(DynamicsError::Unreachable { coordinate: #ind, value: theta, why: "the track is out of the chain's reach there" });
            }
            Ok(v)
        }

        #[doc = #doc_dependent]
        pub fn dependent_angle(p: &Params, theta: f64) -> Result<f64, DynamicsError> {
            let [cd, sd] = dependent_cos_sin(p, theta, theta.sin_cos())?;
            Ok(sd.atan2(cd))
        }

        /// The consistent state (3) and the sines and cosines [si, ci, sd, cd] of the
        /// independent and dependent angles, each computed once; the dependent angle itself
        /// only `with_angle`, else NaN, so that a use of it cannot pass unseen.
        fn state_and_trig(p: &Params, theta: f64, omega: f64, with_angle: bool) -> Result<(Coords, Coords, [f64; 4]), DynamicsError> {
            let (si, ci) = theta.sin_cos();
            let [cd, sd] = dependent_cos_sin(p, theta, (si, ci))?;
            let mut q = Coords::zeros();
            q[#i] = theta;
            q[#k] = if with_angle { sd.atan2(cd) } else { f64::NAN };
            let mut qd = Coords::zeros();
            qd[#i] = omega;
            let v: [f64; 1] = #rate;
            if !v[0].is_finite() {
                return Err(DynamicsError::Singular);
            }
            qd[#k] = v[0];
            Ok((q, qd, [si, ci, sd, cd]))
        }

        /// Coordinates and rates on the constraint for the independent angle and rate (3).
        pub fn consistent_state(p: &Params, theta: f64, omega: f64) -> Result<(Coords, Coords), DynamicsError> {
            state_and_trig(p, theta, omega, true).map(|(q, qd, _)| (q, qd))
        }

        /// The consistent state at (`theta`, `omega`), the inputs the law gives there, and
        /// the independent acceleration (rad/s²): (A1), (3) and (18) with every sine and
        /// cosine computed once, the simulator's right-hand side.
        pub fn reduced_motion(
            p: &Params,
            theta: f64,
            omega: f64,
            inputs: impl FnOnce(&Coords, &Coords) -> Inputs,
        ) -> Result<(Coords, Coords, Inputs, f64), DynamicsError> {
            let (q, qd, trig) = state_and_trig(p, theta, omega, true)?;
            let u = inputs(&q, &qd);
            let alpha = acceleration_from_trig(p, &q, &qd, &u, trig);
            Ok((q, qd, u, alpha))
        }

        /// The independent acceleration (rad/s²) and the inputs' power (W) at (`theta`,
        /// `omega`) for inputs that do not depend on the state, such as constant torques:
        /// the simulator's right-hand side without the atan2 of the dependent angle, which
        /// only a law of the state needs here.
        pub fn reduced_rates(p: &Params, theta: f64, omega: f64, u: &Inputs) -> Result<(f64, f64), DynamicsError> {
            let (q, qd, trig) = state_and_trig(p, theta, omega, #needs_angle)?;
            Ok((acceleration_from_trig(p, &q, &qd, u, trig), power_from_trig(p, &q, &qd, u, trig)))
        }

        /// The inputs' power (W) from the sines and cosines [si, ci, sd, cd].
        #[allow(unused_variables)]
        fn power_from_trig(p: &Params, q: &Coords, qd: &Coords, u: &Inputs, [si, ci, sd, cd]: [f64; 4]) -> f64 {
            let v: [f64; 1] = #power_shared;
            v[0]
        }

        /// Accelerations on the constraint for the independent acceleration `alpha` (4).
        pub fn consistent_accelerations(p: &Params, q: &Coords, qd: &Coords, alpha: f64) -> Coords {
            let mut qdd = Coords::zeros();
            qdd[#i] = alpha;
            let v: [f64; 1] = #accel;
            qdd[#k] = v[0];
            qdd
        }

        /// The independent angle's acceleration (rad/s²) from a consistent state and the
        /// inputs: (18) solved for it, with (4) for the dependent one.
        pub fn independent_acceleration(p: &Params, q: &Coords, qd: &Coords, u: &Inputs) -> f64 {
            let ((si, ci), (sd, cd)) = (q[#i].sin_cos(), q[#k].sin_cos());
            acceleration_from_trig(p, q, qd, u, [si, ci, sd, cd])
        }

        /// (18) solved for the independent acceleration, from the sines and cosines
        /// [si, ci, sd, cd] of the independent and dependent angles (`q` serves a model
        /// whose equation holds an angle outside a sine or cosine).
        #[allow(unused_variables)]
        fn acceleration_from_trig(p: &Params, q: &Coords, qd: &Coords, u: &Inputs, [si, ci, sd, cd]: [f64; 4]) -> f64 {
            let v: [f64; 1] = #forward_shared;
            v[0]
        }

        #[doc = #doc_inverse]
        pub fn inverse_dynamics(p: &Params, q: &Coords, qd: &Coords, qdd: &Coords, u: &Inputs) -> f64 {
            let v: [f64; 1] = #inverse;
            v[0]
        }

        /// (9): the constraint's reaction force (N) for the state, accelerations and inputs.
        pub fn reaction(p: &Params, q: &Coords, qd: &Coords, qdd: &Coords, u: &Inputs) -> f64 {
            let v: [f64; 1] = #reaction;
            v[0]
        }

        #[doc = #doc_static]
        pub fn static_torque(p: &Params, q: &Coords, u: &Inputs) -> f64 {
            let v: [f64; 1] = #statics;
            v[0]
        }

        #[doc = #doc_ratio]
        pub fn static_torque_ratio(p: &Params, q: &Coords, k: f64) -> f64 {
            let v: [f64; 1] = #statics_ratio;
            v[0]
        }

        #[doc = #doc_other]
        pub fn static_other_alone(p: &Params, q: &Coords) -> f64 {
            let v: [f64; 1] = #statics_other;
            v[0]
        }

        /// (25): the constrained point (m) at the independent angle `theta`.
        pub fn endpoint(p: &Params, theta: f64) -> Result<Vector2<f64>, DynamicsError> {
            dependent_angle(p, theta)?;
            let mut q = Coords::zeros();
            q[#i] = theta;
            let v: [f64; 2] = #endpoint;
            Ok(Vector2::new(v[0], v[1]))
        }

        /// The independent angle (rad) at full extension, where the lift ends.
        pub fn end_angle(p: &Params) -> Result<f64, DynamicsError> {
            let v: [f64; 1] = #end_angle;
            if v[0].is_finite() {
                Ok(v[0])
            } else {
                Err(DynamicsError::Unreachable { coordinate: #ind, value: v[0], why: "the fully extended chain cannot reach the constraint" })
            }
        }

        impl ::liftchain::OneDofModel for Model {
            const INDEPENDENT: usize = #i;
            const TORQUE: usize = #torque_index;
            const OTHER_TORQUE: usize = #other_index;
            fn end_angle(p: &Params) -> Result<f64, DynamicsError> {
                end_angle(p)
            }
            fn consistent_state(p: &Params, theta: f64, omega: f64, q: &mut [f64], qd: &mut [f64]) -> Result<(), DynamicsError> {
                check_len("q", q.len(), N)?;
                check_len("qd", qd.len(), N)?;
                let (a, b) = consistent_state(p, theta, omega)?;
                q.copy_from_slice(a.as_slice());
                qd.copy_from_slice(b.as_slice());
                Ok(())
            }
            fn endpoint_motion(p: &Params, q: &[f64], qd: &[f64]) -> ([f64; 2], [f64; 2]) {
                let (q, qd) = (Coords::from_column_slice(q), Coords::from_column_slice(qd));
                let (x, v) = (point_positions(p, &q)[#point_index], point_velocities(p, &q, &qd)[#point_index]);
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
            ) -> Result<f64, DynamicsError> {
                check_len("q", q.len(), N)?;
                check_len("qd", qd.len(), N)?;
                check_len("u", u.len(), #inputs_len)?;
                // The law writes the inputs into `u`, where the caller reads them.
                let (a, b, _, alpha) = reduced_motion(p, theta, omega, |a, b| {
                    inputs(a.as_slice(), b.as_slice(), u);
                    Inputs::from_slice(u)
                })?;
                q.copy_from_slice(a.as_slice());
                qd.copy_from_slice(b.as_slice());
                Ok(alpha)
            }
            fn reduced_rates(p: &Params, theta: f64, omega: f64, u: &[f64]) -> Result<[f64; 2], DynamicsError> {
                check_len("u", u.len(), #inputs_len)?;
                let (alpha, power) = reduced_rates(p, theta, omega, &Inputs::from_slice(u))?;
                Ok([alpha, power])
            }
            fn endpoint_acceleration(p: &Params, q: &[f64], qd: &[f64], alpha: f64) -> [f64; 2] {
                let (q, qd) = (Coords::from_column_slice(q), Coords::from_column_slice(qd));
                let qdd = consistent_accelerations(p, &q, &qd, alpha);
                let a = point_accelerations(p, &q, &qd, &qdd)[#point_index];
                [a.x, a.y]
            }
            fn independent_acceleration(p: &Params, q: &[f64], qd: &[f64], u: &[f64]) -> f64 {
                independent_acceleration(p, &Coords::from_column_slice(q), &Coords::from_column_slice(qd), &Inputs::from_slice(u))
            }
            fn static_torque_ratio(p: &Params, q: &[f64], k: f64) -> f64 {
                static_torque_ratio(p, &Coords::from_column_slice(q), k)
            }
            fn static_other_alone(p: &Params, q: &[f64]) -> f64 {
                static_other_alone(p, &Coords::from_column_slice(q))
            }
        }

        /// The constrained point's height (m) at full extension.
        pub fn end_height(p: &Params) -> Result<f64, DynamicsError> {
            end_angle(p)?;
            let v: [f64; 1] = #end_height;
            Ok(v[0])
        }
    })
}
