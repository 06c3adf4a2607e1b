//! The `liftchain` command line; each subcommand is a module of `cli/`.

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
