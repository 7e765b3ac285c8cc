//! The `caustic` command.

use caustic::bench::{accel_bench, format_markdown, ray_bench, AccelBenchOptions, RayBenchOptions};
use caustic::cli::{parse_defines, render_files, run_merge, run_render, MergeArgs, RenderArgs};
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
    /// Add up the part files of one render (`caustic render --partial`) and write its image, as
    /// `caustic render` would have.
    Merge(MergeArgs),
    /// Print the scene file and every file `caustic render` with the same arguments reads (includes, meshes,
    /// textures, spectra), one a line, after checking the arguments as it would; renders nothing. What a
    /// render farm ships to its workers.
    Files(Box<RenderArgs>),
    /// Measure the intersection backends: build time and Mrays/s (closest hit and occlusion, coherent and
    /// incoherent rays, one thread and all threads), as a Markdown table.
    BenchAccel(BenchArgs),
    /// Replay the rays of a path-traced pass over a scene through raw Embree (no filter), our Embree
    /// backend and the octree, on one thread and all threads, as a Markdown table (and JSON).
    BenchRays(BenchRaysArgs),
}

#[derive(Args)]
struct BenchRaysArgs {
    /// The scene file.
    scene: PathBuf,
    /// Override a `<default>` of the scene file.
    #[arg(short = 'D', value_name = "NAME=VALUE")]
    define: Vec<String>,
    /// Samples per pixel of the recording pass.
    #[arg(long, default_value_t = 1)]
    spp: u32,
    /// Most queries to record.
    #[arg(long, default_value_t = 2_000_000)]
    max_rays: usize,
    /// Timed repetitions; the median is reported.
    #[arg(long, default_value_t = 5)]
    repetitions: usize,
    /// Also write the result as JSON here.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
}

fn bench_rays(a: &BenchRaysArgs) -> Result<(), String> {
    let defines = parse_defines(&a.define).map_err(|e| e.to_string())?;
    let desc = caustic::loader::load_scene(&a.scene, &defines).map_err(|e| e.to_string())?;
    if a.max_rays == 0 || a.repetitions == 0 {
        return Err("--max-rays and --repetitions must be at least 1".into());
    }
    let opts = RayBenchOptions { spp: a.spp, max_rays: a.max_rays, repetitions: a.repetitions };
    let report = ray_bench(&desc, &opts).map_err(|e| e.to_string())?;
    print!("{}", report.markdown());
    if let Some(path) = &a.json {
        let json = serde_json::to_string_pretty(&report).map_err(|e| e.to_string())?;
        std::fs::write(path, json + "\n").map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(())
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
        Command::Merge(a) => run_merge(a).map(|_| ()).map_err(|e| e.to_string()),
        Command::Files(a) => render_files(a)
            .map(|files| files.iter().for_each(|f| println!("{}", f.display())))
            .map_err(|e| e.to_string()),
        Command::BenchAccel(a) => bench(a),
        Command::BenchRays(a) => bench_rays(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("caustic: error: {e}");
            ExitCode::FAILURE
        }
    }
}
