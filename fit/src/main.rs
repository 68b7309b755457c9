//! The `flarefit` command: a thin layer over the library crates.
//!
//! Exit codes: 0 success; 1 the command failed (the error is printed once as
//! `flarefit: ...`); 2 the command line is wrong (clap prints the usage).

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    restore_default_broken_pipe_action();
    let cli = flarefit::cli::Cli::parse();
    match flarefit::cli::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("flarefit: {error:#}");
            ExitCode::from(1)
        }
    }
}

/// Rust ignores SIGPIPE, so printing into a closed pipe (`flarefit table info T | head`)
/// would panic; with the default action the process ends quietly, like other Unix tools.
fn restore_default_broken_pipe_action() {
    #[cfg(unix)]
    // SAFETY: called first in `main`, before any thread exists; SIG_DFL is a valid action.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
