//! `caustic bench-accel` and `caustic bench-rays`: the intersection backends measured, as Markdown tables.

use super::{parse_defines, CliError};
use crate::bench::{accel_bench, format_markdown, ray_bench, AccelBenchOptions, RayBenchOptions};
use clap::Args;
use std::path::PathBuf;

/// Arguments of `caustic bench-accel`.
#[derive(Args)]
pub struct BenchAccelArgs {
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

/// Runs `caustic bench-accel`: prints its table.
pub fn run_bench_accel(a: &BenchAccelArgs) -> Result<(), CliError> {
    let mut opts = AccelBenchOptions { rays: a.rays, repetitions: a.repetitions, brute: a.brute, ..Default::default() };
    if !a.meshes.is_empty() {
        opts.meshes = a.meshes.clone();
    }
    if opts.rays == 0 || opts.repetitions == 0 {
        return Err(CliError::Usage("--rays and --repetitions must be at least 1".into()));
    }
    let rows = accel_bench(&opts)?;
    print!("{}", format_markdown(&rows));
    Ok(())
}

/// Arguments of `caustic bench-rays`.
#[derive(Args)]
pub struct BenchRaysArgs {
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

/// Runs `caustic bench-rays`: prints its table and writes the JSON when asked.
pub fn run_bench_rays(a: &BenchRaysArgs) -> Result<(), CliError> {
    let defines = parse_defines(&a.define)?;
    let desc = crate::loader::load_scene(&a.scene, &defines)?;
    if a.max_rays == 0 || a.repetitions == 0 {
        return Err(CliError::Usage("--max-rays and --repetitions must be at least 1".into()));
    }
    let opts = RayBenchOptions { spp: a.spp, max_rays: a.max_rays, repetitions: a.repetitions };
    let report = ray_bench(&desc, &opts)?;
    print!("{}", report.markdown());
    if let Some(path) = &a.json {
        let report_error = |msg: String| CliError::Report { path: path.clone(), msg };
        let json = serde_json::to_string_pretty(&report).map_err(|e| report_error(e.to_string()))?;
        std::fs::write(path, json + "\n").map_err(|e| report_error(e.to_string()))?;
    }
    Ok(())
}
