//! The `flarefit` command: a thin layer over the library crates.
//!
//! Exit codes: 0 success; 1 the command failed (the error is printed once as
//! `flarefit: ...`, on one line, control characters escaped); 2 the command line is wrong
//! (clap prints the usage, or the error is printed once as `flarefit: ...`).

use std::process::ExitCode;

use clap::Parser;
use flarefit_schemas::error_text::escape_control_characters;

fn main() -> ExitCode {
    restore_default_broken_pipe_action();
    let cli = flarefit::cli::Cli::parse();
    match flarefit::cli::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            let message = escape_control_characters(&format!("{error:#}"));
            eprintln!("flarefit: {message}");
            if error.is::<flarefit::cli::CommandLineError>() {
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}

/// Rust ignores SIGPIPE, so printing into a closed pipe (`flarefit table info T | head`)
/// would panic; with the default action the process ends quietly, like other Unix tools.
/// SIGXFSZ (a write past the file size limit, `ulimit -f`) is ignored instead, so that the
/// write fails with EFBIG and the command prints its error rather than dying by signal.
fn restore_default_broken_pipe_action() {
    #[cfg(unix)]
    // SAFETY: called first in `main`, before any thread exists; SIG_DFL and SIG_IGN are
    // valid actions.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
        libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
    }
}
