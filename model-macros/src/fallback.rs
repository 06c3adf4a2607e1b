//! What the macro still emits after a mistake: the module with its `Params` and `Inputs`
//! types, so that code using the model reports the one real error, not fifty missing items.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use crate::ast::ModelInput;
use crate::lower::Lowered;

pub fn items(input: &ModelInput, lowered: &Lowered) -> TokenStream {
    let vis = &input.vis;
    let module = &input.name;
    let params = lowered.params.iter().map(|s| format_ident!("{}", s.name()));
    let inputs = lowered
        .model
        .joints
        .iter()
        .filter_map(|j| j.torque.clone())
        .chain(lowered.model.muscles.iter().map(|m| m.tension.clone()))
        .map(|s| format_ident!("{}", s.name()));
    quote! {
        #[allow(dead_code, non_snake_case)]
        #vis mod #module {
            #[derive(Debug, Clone, Copy, PartialEq, Default)]
            pub struct Params { #(pub #params: f64,)* }
            #[derive(Debug, Clone, Copy, PartialEq, Default)]
            pub struct Inputs { #(pub #inputs: f64,)* }
        }
    }
}
