//! Where generated code points when it fails to type-check.

use proc_macro2::{Span, TokenStream, TokenTree};

/// The tokens with the name resolution of the macro's call site and the source location
/// of `at`: so that a type error inside generated code points at the declaration that
/// caused it, while the code still sees the names it defines.
pub fn located(tokens: TokenStream, at: Span) -> TokenStream {
    let span = Span::call_site().located_at(at);
    tokens
        .into_iter()
        .map(|t| match t {
            TokenTree::Group(g) => {
                let mut inner = proc_macro2::Group::new(g.delimiter(), located(g.stream(), at));
                inner.set_span(span);
                TokenTree::Group(inner)
            }
            mut other => {
                other.set_span(span);
                other
            }
        })
        .collect()
}
