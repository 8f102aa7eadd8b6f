//! `acmlab`: opens the lab window; subcommands run headless (see `acmlab --help`).

mod cli;

fn main() -> std::process::ExitCode {
    // A closed output (`acmlab simulate … | head -1`) ends the process quietly, as for any
    // Unix tool, instead of a panic on the failed write.
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of SIGPIPE before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    // RUST_LOG=info shows the adapter, the time step and other choices made on the way.
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    cli::run()
}
