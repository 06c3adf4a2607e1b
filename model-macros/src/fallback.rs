//! What the macro still emits after a mistake: every item of the module, from the same
//! table of signatures as a derived model (`items`), with bodies that never run since the
//! crate does not compile — so that code using the model reports the one real error, not
//! fifty missing items.

use proc_macro2::TokenStream;

use crate::ast::ModelInput;
use crate::lower::Lowered;
use crate::shape::Shape;

pub fn items(input: &ModelInput, lowered: &Lowered) -> TokenStream {
    crate::items::module(input, &Shape::fallback(input, lowered), None)
}
