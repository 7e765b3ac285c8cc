//! The command line's subcommands: `caustic render`, `caustic merge`, `caustic files` and the benchmarks
//! `caustic bench-accel` and `caustic bench-rays`; `main.rs` parses the arguments and dispatches.

mod bench_cmd;
mod checkpoint;
mod merge_cmd;
mod render_cmd;
mod summary;

pub use bench_cmd::{run_bench_accel, run_bench_rays, BenchAccelArgs, BenchRaysArgs};
pub use merge_cmd::{run_merge, MergeArgs};
pub use render_cmd::{parse_defines, render_files, run_render, RenderArgs};
pub use summary::Summary;

/// Errors the command line reports (one line each, exit code 1).
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The scene could not be loaded.
    #[error("{0}")]
    Scene(#[from] crate::plugin::SceneError),
    /// The accelerator could not be built.
    #[error("{0}")]
    Accel(#[from] crate::accel::AccelError),
    /// The render could not run.
    #[error("{0}")]
    Render(#[from] crate::pipeline::RenderError),
    /// The image could not be written.
    #[error("{0}")]
    Output(#[from] crate::film::OutputError),
    /// A part file could not be read or written.
    #[error("{0}")]
    Part(#[from] crate::farm::PartError),
    /// Parts could not be merged.
    #[error("{0}")]
    Merge(#[from] crate::farm::MergeError),
    /// A file of the scene could not be read to identify the render.
    #[error("{0}")]
    Identity(#[from] crate::farm::IdentityError),
    /// A benchmark could not run.
    #[error("{0}")]
    Bench(#[from] crate::bench::BenchError),
    /// A benchmark's JSON report could not be written.
    #[error("{path}: {msg}")]
    Report {
        /// The file.
        path: std::path::PathBuf,
        /// Why.
        msg: String,
    },
    /// A checkpointed render stopped on a signal; the message says how to resume.
    #[error("{0}")]
    Interrupted(String),
    /// A flag has a bad value.
    #[error("{0}")]
    Usage(String),
    /// The statistics file could not be written.
    #[error("{path}: cannot write statistics: {msg}")]
    Stats {
        /// The file.
        path: std::path::PathBuf,
        /// Why.
        msg: String,
    },
}
