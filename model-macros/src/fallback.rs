//! What the macro still emits after a mistake: the module with its types and the
//! signatures of its main functions (bodies that can never run, since the crate does not
//! compile), so that code using the model reports the one real error, not fifty missing items.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::ast::ModelInput;
use crate::lower::Lowered;

pub fn items(input: &ModelInput, lowered: &Lowered) -> TokenStream {
    let vis = &input.vis;
    let module = &input.name;
    let model = &lowered.model;
    let params = lowered.params.iter().map(|s| format_ident!("{}", s.name()));
    let inputs = lowered
        .inputs()
        .into_iter()
        .map(|s| format_ident!("{}", s.name()));
    let n = Literal::usize_unsuffixed(model.links.len());
    let c = Literal::usize_unsuffixed(model.constraints.iter().map(|c| c.locus.rank()).sum());
    quote! {
        #[allow(dead_code, non_snake_case, unused_variables)]
        #vis mod #module {
            use ::liftchain::nalgebra::{SMatrix, SVector, Vector2};
            use ::liftchain::DynamicsError;
            pub const N: usize = #n;
            pub const C: usize = #c;
            pub type Coords = SVector<f64, #n>;
            pub type Reactions = SVector<f64, #c>;
            #[derive(Debug, Clone, Copy, PartialEq, Default)]
            pub struct Params { #(pub #params: f64,)* }
            impl Params {
                pub fn validate(&self) -> Result<(), ::liftchain::ParamError> { unreachable!("the model did not compile") }
            }
            #[derive(Debug, Clone, Copy, PartialEq, Default)]
            pub struct Inputs { #(pub #inputs: f64,)* }
            pub fn mass_matrix(p: &Params, q: &Coords) -> SMatrix<f64, #n, #n> { unreachable!("the model did not compile") }
            pub fn forcing(p: &Params, q: &Coords, qd: &Coords, u: &Inputs) -> Coords { unreachable!("the model did not compile") }
            pub fn forward_dynamics(p: &Params, q: &Coords, qd: &Coords, u: &Inputs) -> Result<(Coords, Reactions), DynamicsError> {
                unreachable!("the model did not compile")
            }
            pub fn joint_reactions(p: &Params, q: &Coords, qd: &Coords, qdd: &Coords, u: &Inputs, lambda: &Reactions) -> [Vector2<f64>; #n] {
                unreachable!("the model did not compile")
            }
            pub fn kinetic_energy(p: &Params, q: &Coords, qd: &Coords) -> f64 { unreachable!("the model did not compile") }
            pub fn potential_energy(p: &Params, q: &Coords) -> f64 { unreachable!("the model did not compile") }
        }
    }
}
