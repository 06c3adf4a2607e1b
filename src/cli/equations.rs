//! `liftchain equations`: a model's derived equations, for audits.

use liftchain::ChainModel;
use liftchain::model::EquationFormat;
use liftchain::models::two_link_press as press;

use super::Failure;

#[derive(clap::Args)]
pub struct Args {
    /// The model (the only one shipped: two_link_press).
    #[arg(long, default_value = "two_link_press")]
    model: String,
    #[arg(long, value_enum, default_value = "text")]
    format: EquationFormat,
    /// Write to this file instead (whole or not at all); with `--format latex`, a standalone
    /// LaTeX document (amsmath) that pdflatex compiles.
    #[arg(long, value_name = "FILE")]
    out: Option<std::path::PathBuf>,
}

/// Runs `liftchain equations`, its output into `o`.
pub fn run(a: Args, o: &mut String) -> Result<(), Failure> {
    if a.model != "two_link_press" {
        return Err(Failure(format!(
            "unknown model `{}`; the shipped model is `two_link_press`",
            a.model
        )));
    }
    let title = "The article's two-link press: the equations liftchain derives";
    o.push_str(&liftchain::app::equations_to(
        press::Model::equations(),
        title,
        a.format,
        a.out.as_deref(),
    )?);
    Ok(())
}
