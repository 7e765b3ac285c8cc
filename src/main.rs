//! The `caustic` command.

use caustic::bench::{accel_bench, format_markdown, AccelBenchOptions};
use caustic::cli::{run_render, RenderArgs};
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;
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
    Render(Box<RenderArgs>),
    /// Measure the intersection backends: build time and Mrays/s (closest hit and occlusion, coherent and
    /// incoherent rays, one thread and all threads), as a Markdown table.
    BenchAccel(BenchArgs),
}

#[derive(Args)]
struct BenchArgs {
    /// OBJ meshes to measure (default: the dragon and the bunny of scenes/meshes).
    meshes: Vec<PathBuf>,
    /// Rays per ray set.
    #[arg(long, default_value_t = 1 << 20)]
    rays: usize,
    /// Timed repetitions; the median is reported.
    #[arg(long, default_value_t = 5)]
    repetitions: usize,
    /// Also time brute force (small meshes only).
    #[arg(long)]
    brute: bool,
}

fn bench(a: &BenchArgs) -> Result<(), String> {
    let mut opts = AccelBenchOptions { rays: a.rays, repetitions: a.repetitions, brute: a.brute, ..Default::default() };
    if !a.meshes.is_empty() {
        opts.meshes = a.meshes.clone();
    }
    if opts.rays == 0 || opts.repetitions == 0 {
        return Err("--rays and --repetitions must be at least 1".into());
    }
    let rows = accel_bench(&opts).map_err(|e| e.to_string())?;
    print!("{}", format_markdown(&rows));
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Render(a) => run_render(a).map(|_| ()).map_err(|e| e.to_string()),
        Command::BenchAccel(a) => bench(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("caustic: error: {e}");
            ExitCode::FAILURE
        }
    }
}
