//! Snapshots of every equation derived for the article's two-link press, in text and LaTeX:
//! the audit table a reader checks against the article's printed equations. The proofs that
//! these forms equal the article's are in `article.rs`.

mod models;

use liftchain_derive::mechanics::derive;

fn table(latex: bool) -> String {
    let d = derive(&models::press()).unwrap();
    d.equations()
        .iter()
        .map(|e| {
            let number = e.article.map_or(String::new(), |a| format!("{a} "));
            let body = if latex { e.latex() } else { e.text() };
            format!("{number}{}:\n    {body}\n", e.name)
        })
        .collect()
}

#[test]
fn press_equations_text() {
    insta::assert_snapshot!(table(false));
}

#[test]
fn press_equations_latex() {
    insta::assert_snapshot!(table(true));
}
