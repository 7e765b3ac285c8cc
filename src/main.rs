//! The `caustic` command.

use caustic::cli::{run_render, RenderArgs};
use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// A physically based offline renderer: the report's five-term Monte Carlo split with caustic photon maps.
#[derive(Parser)]
#[command(name = "caustic", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Render a scene file.
    Render(RenderArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Render(a) => run_render(a).map(|_| ()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("caustic: error: {e}");
            ExitCode::FAILURE
        }
    }
}
