//! `liftchain equations`: a model's derived equations, for audits.

use clap::ValueEnum;
use liftchain::models::two_link_press as press;

use super::{Failure, out};

#[derive(clap::Args)]
pub struct Args {
    /// The model (the only one shipped: two_link_press).
    #[arg(long, default_value = "two_link_press")]
    model: String,
    #[arg(long, value_enum, default_value = "text")]
    format: EquationFormat,
}

/// How an equation prints.
#[derive(Clone, Copy, ValueEnum)]
enum EquationFormat {
    Text,
    Latex,
}

/// Runs `liftchain equations`, its output into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    if a.model != "two_link_press" {
        return Err(Failure(format!(
            "unknown model `{}`; the shipped model is `two_link_press`",
            a.model
        )));
    }
    for e in press::EQUATIONS {
        let number = e.article.map_or(String::new(), |a| format!("{a} "));
        let body = match a.format {
            EquationFormat::Text => e.text,
            EquationFormat::Latex => e.latex,
        };
        out!(o, "{number}{}: {body}", e.name);
    }
    Ok(())
}
