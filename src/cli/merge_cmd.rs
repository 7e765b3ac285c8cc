//! `caustic merge`: add up the part files of one render and write its image.

use super::render_cmd::check_output;
use super::CliError;
use crate::farm;
use crate::farm::Part;
use crate::film::write_image_noted;
use clap::Args;
use serde::Serialize;
use std::ops::Range;
use std::path::PathBuf;

/// Arguments of `caustic merge`.
#[derive(Args, Debug, Clone)]
pub struct MergeArgs {
    /// Output image, `.exr` or `.png`, written as `caustic render` writes it.
    pub output: PathBuf,
    /// Part files written by `caustic render --partial`, in any order.
    #[arg(required = true)]
    pub parts: Vec<PathBuf>,
    /// Write the image even if the parts do not hold every sample (it then holds fewer samples per pixel,
    /// which its EXR header and the summary say).
    #[arg(long)]
    pub partial_ok: bool,
    /// Write the summary as JSON to this file.
    #[arg(long, value_name = "FILE")]
    pub stats_json: Option<PathBuf>,
    /// No summary.
    #[arg(short, long)]
    pub quiet: bool,
}

/// What `caustic merge` did.
#[derive(Debug, Clone, Serialize)]
pub struct MergeSummary {
    /// The image written.
    pub output: String,
    /// Parts merged.
    pub parts: usize,
    /// Samples per pixel in the image.
    pub spp: u64,
    /// Samples per pixel of the whole render.
    pub render_spp: u32,
    /// The sample ranges held, as `A..B`.
    pub ranges: Vec<String>,
    /// The sample ranges missing, as `A..B`.
    pub gaps: Vec<String>,
    /// Rays traced by all parts.
    pub rays: u64,
    /// Samples dropped as NaN or infinite.
    pub nan_samples: u64,
    /// Largest sample value.
    pub max_sample: f32,
    /// Samples scaled down by a clamp.
    pub clamped_samples: u64,
    /// Wall-clock seconds the parts' renders took, added up.
    pub part_seconds: f64,
}

fn show(ranges: &[Range<u32>]) -> Vec<String> {
    ranges.iter().map(|r| format!("{}..{}", r.start, r.end)).collect()
}

/// Runs `caustic merge`; nothing is written unless every part is valid and they belong to one render.
pub fn run_merge(a: &MergeArgs) -> Result<MergeSummary, CliError> {
    check_output(&a.output)?;
    let parts = a.parts.iter().map(|p| Part::read(p).map(|part| (p.clone(), part))).collect::<Result<Vec<_>, _>>()?;
    let count = parts.len();
    let merged = farm::merge(parts)?;
    let (part, gaps) = (&merged.part, &merged.gaps);
    let mut notes = Vec::new();
    if !gaps.is_empty() {
        let missing: u64 = gaps.iter().map(|g| (g.end - g.start) as u64).sum();
        let msg = format!(
            "the parts hold {} of the render's {} samples per pixel (samples {} missing)",
            part.film.spp,
            part.spp,
            show(gaps).join(", ")
        );
        if !a.partial_ok {
            return Err(CliError::Usage(format!("{msg}; give --partial-ok to write the image anyway")));
        }
        eprintln!("caustic: warning: {msg}; {missing} samples per pixel short");
        notes.push(("caustic_spp", part.film.spp.to_string()));
        notes.push(("caustic_samples", format!("{} of {}", show(&merged.ranges).join(" "), part.spp)));
    }
    write_image_noted(&part.film, &a.output, part.terms, part.pixel_format, &notes)?;
    let summary = MergeSummary {
        output: a.output.display().to_string(),
        parts: count,
        spp: part.film.spp,
        render_spp: part.spp,
        ranges: show(&merged.ranges),
        gaps: show(gaps),
        rays: part.stats.rays,
        nan_samples: part.stats.nan_samples,
        max_sample: part.stats.max_sample,
        clamped_samples: part.stats.clamped_samples,
        part_seconds: part.seconds,
    };
    if let Some(path) = &a.stats_json {
        let json = serde_json::to_string_pretty(&summary)
            .map_err(|e| CliError::Stats { path: path.clone(), msg: e.to_string() })?;
        std::fs::write(path, json + "\n").map_err(|e| CliError::Stats { path: path.clone(), msg: e.to_string() })?;
    }
    if !a.quiet {
        println!(
            "merged {count} parts into {}: samples {} of {} ({} spp), {} rays, {} NaN samples, {:.2} s of rendering",
            summary.output,
            summary.ranges.join(" "),
            summary.render_spp,
            summary.spp,
            summary.rays,
            summary.nan_samples,
            summary.part_seconds
        );
    }
    Ok(summary)
}
