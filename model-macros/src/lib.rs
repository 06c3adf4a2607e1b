//! The `model!` proc macro of liftchain: parse (syn) → lower, collecting every mistake with
//! its span → derive (`liftchain-derive`) → emit (quote). The entry point is one line over
//! [`expand`], which unit tests call directly.

mod ast;
mod ctxt;
mod emit;
mod fallback;
mod lower;

use proc_macro2::TokenStream;

/// Declares a planar chain model; see `docs/dsl.md` for the language.
#[proc_macro]
pub fn model(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    expand(input.into())
        .unwrap_or_else(|e| e.to_compile_error())
        .into()
}

/// The macro's work on token streams. `Err` only when the input is not a model at all;
/// mistakes inside a model become `compile_error!`s next to fallback items.
fn expand(input: TokenStream) -> syn::Result<TokenStream> {
    let parsed: ast::ModelInput = syn::parse2(input)?;
    let mut cx = ctxt::Ctxt::default();
    for e in &parsed.errors {
        cx.push(e.clone());
    }
    let lowered = lower::lower(&parsed, &mut cx);
    if cx.is_empty() {
        match liftchain_derive::mechanics::derive(&lowered.model) {
            Ok(d) => return emit::emit(&parsed, &lowered, &d),
            Err(errors) => {
                for e in errors {
                    cx.error(lowered.span(&e.place), e.message);
                }
            }
        }
    }
    let errors = cx.into_compile_errors();
    let fallback = fallback::items(&parsed, &lowered);
    Ok(quote::quote! { #errors #fallback })
}
