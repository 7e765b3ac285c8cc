//! The `caustic` command: its arguments parsed and dispatched to the subcommands of [`caustic::cli`].

use caustic::cli::{
    render_files, run_bench_accel, run_bench_rays, run_merge, run_render, BenchAccelArgs, BenchRaysArgs, MergeArgs,
    RenderArgs,
};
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
    Render(Box<RenderArgs>),
    /// Add up the part files of one render (`caustic render --partial`) and write its image, as
    /// `caustic render` would have.
    Merge(MergeArgs),
    /// Print the scene file and every file `caustic render` with the same arguments reads (includes, meshes,
    /// textures, spectra), one a line, after checking the arguments as it would; renders nothing. What a
    /// render farm ships to its workers.
    Files(Box<RenderArgs>),
    /// Measure the intersection backends: build time and Mrays/s (closest hit and occlusion, coherent and
    /// incoherent rays, one thread and all threads), as a Markdown table.
    BenchAccel(BenchAccelArgs),
    /// Replay the rays of a path-traced pass over a scene through raw Embree (no filter), our Embree
    /// backend and the octree, on one thread and all threads, as a Markdown table (and JSON).
    BenchRays(BenchRaysArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Render(a) => run_render(a).map(|_| ()).map_err(|e| e.to_string()),
        Command::Merge(a) => run_merge(a).map(|_| ()).map_err(|e| e.to_string()),
        Command::Files(a) => render_files(a)
            .map(|files| files.iter().for_each(|f| println!("{}", f.display())))
            .map_err(|e| e.to_string()),
        Command::BenchAccel(a) => run_bench_accel(a).map_err(|e| e.to_string()),
        Command::BenchRays(a) => run_bench_rays(a).map_err(|e| e.to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("caustic: error: {e}");
            ExitCode::FAILURE
        }
    }
}
