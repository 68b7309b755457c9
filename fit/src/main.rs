//! The `flarefit` command: a thin layer over the library crates.
//!
//! Exit codes: 0 success; 1 the command failed (the error is printed once as
//! `flarefit: ...`); 2 the command line is wrong (clap prints the usage).

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let cli = flarefit::cli::Cli::parse();
    match flarefit::cli::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("flarefit: {error:#}");
            ExitCode::from(1)
        }
    }
}
