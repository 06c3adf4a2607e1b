//! The `liftchain` command line. Until the runtime exists, its subcommands say so and fail.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Planar link-chain models of the bench and overhead press.
#[derive(Parser)]
#[command(name = "liftchain", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Reproduce the article's figures and numbers into a report (not built yet).
    Paper {
        /// Where the figures and the report go.
        #[arg(long, default_value = "out/paper")]
        out: std::path::PathBuf,
    },
}

fn main() -> ExitCode {
    match Cli::parse().command {
        Command::Paper { out } => {
            eprintln!(
                "liftchain paper: not built yet (would write to {}): the simulation runtime and the \
                 model macro it needs are still to come; the symbolic engine is in liftchain-derive",
                out.display()
            );
            ExitCode::from(2)
        }
    }
}
