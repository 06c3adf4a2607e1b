//! The `model!` proc macro of liftchain: parse (syn) → lower, collecting every mistake with
//! its span → derive (`liftchain-derive`) → emit (quote). The entry point is one line over
//! `expand`, which unit tests call directly.

mod ast;
mod ctxt;
mod emit;
mod fallback;
mod general;
mod items;
mod lower;
mod shape;
mod span;

use proc_macro2::TokenStream;

/// Declares a planar chain model; see `docs/dsl.md` for the language.
#[proc_macro]
pub fn model(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    expand(input.into())
        .unwrap_or_else(|e| e.to_compile_error())
        .into()
}

/// The macro's work on token streams. `Err` only when the input is not a model at all;
/// mistakes inside a model become `compile_error!`s next to fallback items. An item whose
/// structure does not parse is left out, so the checks between items (which would report
/// its absence) wait for the next build; every other mistake is reported in this one.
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
    } else if parsed.errors.is_empty() {
        // Every item parsed, some with mistakes in their values: the checks that relate
        // items to each other still run, so those mistakes are reported in the same build
        // (but not again where a value was already the mistake).
        for e in liftchain_derive::mechanics::check(&lowered.model) {
            if !lowered.reported(&e.place) {
                cx.error(lowered.span(&e.place), e.message);
            }
        }
    }
    let errors = cx.into_compile_errors();
    let fallback = fallback::items(&parsed, &lowered);
    Ok(quote::quote! { #errors #fallback })
}

#[cfg(test)]
mod tests {
    use quote::quote;

    use super::expand;

    /// Generated code, parsed as a file (so it is valid Rust) and pretty-printed.
    fn pretty(tokens: proc_macro2::TokenStream) -> String {
        let file: syn::File = syn::parse2(tokens).expect("the expansion parses as Rust items");
        prettyplease::unparse(&file)
    }

    #[test]
    fn the_press_expands_to_valid_reviewed_code() {
        let out = expand(quote! {
            /// The article's two-link press.
            pub mod two_link_press {
                gravity g;
                link upper_arm { angle: theta1, mass: m1, length: l1, com: lc1, inertia: i1 }
                link forearm { angle: theta2, mass: m2, length: l2, com: lc2, inertia: i2 }
                joint shoulder: base -> upper_arm, torque tau1;
                joint elbow: upper_arm -> forearm, torque tau2;
                constraint bar_track: forearm.end.x == d, force rx;
                independent theta1;
            }
        })
        .unwrap();
        insta::assert_snapshot!(pretty(out));
    }

    #[test]
    fn a_mistake_expands_to_an_error_and_the_fallback_items() {
        let out = expand(quote! {
            mod broken {
                link arm { angle: theta1, mass: m1, length: l1, com: lc1 }
                joint shoulder: base -> arm, torque tau1;
            }
        })
        .unwrap();
        let text = pretty(out);
        assert!(text.contains("compile_error!"), "{text}");
        assert!(
            text.contains("link `arm` has no `inertia`; add `inertia: i1`"),
            "{text}"
        );
        // The fallback keeps the types and signatures, with bodies that never run.
        assert!(text.contains("pub struct Params"), "{text}");
        assert!(
            text.contains("pub fn mass_matrix(p: &Params, q: &Coords) -> SMatrix<f64, 1, 1>"),
            "{text}"
        );
        assert!(text.contains("the model did not compile"), "{text}");
        // Nothing was derived: the audit table is there, and empty.
        assert!(
            text.contains("pub static EQUATIONS: &[::liftchain::EquationInfo] = &[];"),
            "{text}"
        );
    }

    #[test]
    fn input_that_is_not_a_model_is_a_parse_error() {
        let err = expand(quote! { fn not_a_model() {} }).unwrap_err();
        assert!(err.to_string().contains("expected"), "{err}");
    }
}
