//! How each symbol of a derived expression reads in generated code, and a list of
//! expressions as one shared straight-line program.

use std::str::FromStr;

use liftchain_derive::{Expr, Program, Symbol, SymbolKind};
use proc_macro2::{Span, TokenStream};

/// How each symbol reads in generated code.
#[derive(Clone)]
pub struct Names {
    pub coords: Vec<Symbol>,
    pub reactions: Vec<Symbol>,
    pub ratio: Option<Symbol>,
    /// Placeholders for values a function computes before its body (sines, cosines).
    pub locals: Vec<(Symbol, String)>,
    /// The declaration an error in printing a program is put under.
    pub span: Span,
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
    pub fn body(&self, exprs: &[Expr]) -> syn::Result<TokenStream> {
        let names: Vec<String> = (0..exprs.len()).map(|i| format!("e{i}")).collect();
        let program = Program::new(names.iter().map(String::as_str).zip(exprs))
            .map_err(|e| syn::Error::new(self.span, e))?;
        let code = program.to_rust(&|s| self.name(s));
        let text = format!(
            "{{ {} [{}] }}",
            code.lets.join(" "),
            code.outputs.join(", ")
        );
        TokenStream::from_str(&text).map_err(|e| syn::Error::new(self.span, e))
    }
}
