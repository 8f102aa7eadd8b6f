//! `acmlab`: opens the lab window; subcommands run headless (see `acmlab --help`).

mod cli;

fn main() -> std::process::ExitCode {
    cli::run()
}
