//! Compile-fail tests of the model macro: one mistake per file in `tests/ui/`, each with the
//! `.stderr` it must print (the message, and the token it points at).

#[test]
fn model_mistakes_are_compile_errors_on_their_tokens() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
