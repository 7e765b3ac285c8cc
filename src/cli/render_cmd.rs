//! `caustic render`: load, build, render, write, summarise.

use super::checkpoint;
use super::checkpoint::{Checkpoints, Template};
use super::summary::{LightSummary, Summary};
use super::CliError;
use crate::accel::Backend;
use crate::farm::{Part, RenderIdentity};
use crate::film::{write_image, Film};
use crate::integrator::{plugin_of, DeepCaustics, Overrides};
use crate::photon::PhotonFilter;
use crate::pipeline;
use crate::pipeline::{RenderSettings, Rendered};
use crate::render::{PacketPolicy, RenderOptions, RenderStats, DEFAULT_BATCH};
use crate::sampler::SamplerKind;
use crate::scene::desc::SceneDesc;
use crate::scene::render_scene::RenderScene;
use crate::skip::SkipSet;
use clap::builder::PossibleValuesParser;
use clap::Args;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// The backends `--backend` offers (brute force is for tests only).
const CLI_BACKENDS: [Backend; 2] = [Backend::Embree, Backend::Octree];

/// Arguments of `caustic render`.
#[derive(Args, Debug, Clone)]
pub struct RenderArgs {
    /// The scene file (Mitsuba 3 XML).
    pub scene: PathBuf,
    /// Output image, `.exr` (float, with one layer per term) or `.png` (sRGB). Default: the scene's name with `.exr`.
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
    /// Samples per pixel (overrides the file). With --time, the most to take.
    #[arg(long)]
    pub spp: Option<u32>,
    /// Render passes until this many seconds are spent, then report the spp reached.
    #[arg(long, value_name = "SECONDS")]
    pub time: Option<f64>,
    /// Sampler seed (overrides the file).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Sampler (overrides the file): independent numbers, or an Owen-scrambled Sobol sequence per pixel
    /// (what the file's `ldsampler`, `stratified`, `multijitter` and `orthogonal` mean here).
    #[arg(long, value_parser = ["independent", "sobol"])]
    pub sampler: Option<String>,
    /// Intersection backend.
    #[arg(
        long,
        default_value = Backend::Embree.name(),
        value_parser = PossibleValuesParser::new(CLI_BACKENDS.map(Backend::name))
    )]
    pub backend: String,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Integrator (overrides the file): the report's five-term split, or the reference path tracer.
    #[arg(long, value_parser = ["fiveterm", "path"])]
    pub integrator: Option<String>,
    /// Five-term integrator: the terms to render, e.g. `1,2` (1 emission+direct specular, 2 direct diffuse,
    /// 3 indirect diffuse, 4 indirect specular, 5 caustics).
    #[arg(long, value_delimiter = ',')]
    pub terms: Option<Vec<u8>>,
    /// Fixed number of diffuse bounces (five-term) or max path depth (path), instead of Russian roulette.
    #[arg(long, conflicts_with = "rr")]
    pub depth: Option<u32>,
    /// Five-term: end paths with this fixed probability at every diffuse vertex (the report's 0.2) instead
    /// of the default roulette on the path throughput from the third diffuse vertex on.
    #[arg(long)]
    pub rr: Option<f32>,
    /// Scale down any sample brighter than this (a firefly clamp: biased, off by default).
    #[arg(long, value_name = "VALUE")]
    pub clamp: Option<f32>,
    /// Sample pixel centres only (no anti-aliasing).
    #[arg(long)]
    pub no_aa: bool,
    /// Caustic photons per pass (five-term).
    #[arg(long)]
    pub photons: Option<u32>,
    /// Initial photon gather radius (five-term).
    #[arg(long)]
    pub radius: Option<f32>,
    /// Photons per k-nearest gather (five-term).
    #[arg(long)]
    pub k_nearest: Option<u32>,
    /// Progressive radius reduction alpha (five-term).
    #[arg(long)]
    pub alpha: Option<f32>,
    /// Photon density kernel.
    #[arg(long, value_parser = PhotonFilter::NAMES)]
    pub photon_filter: Option<String>,
    /// Caustic light at the non-delta vertices behind the first: from a coarse photon gather, or traced
    /// (five-term).
    #[arg(long, value_parser = DeepCaustics::NAMES)]
    pub deep_caustics: Option<String>,
    /// Render only samples A..B (A inclusive, B exclusive) of the --spp N render, into --partial.
    #[arg(long, value_name = "A..B", requires = "partial")]
    pub samples: Option<String>,
    /// Write the exact sums of the samples rendered (all N, or --samples) to this part file for
    /// `caustic merge`, instead of an image.
    #[arg(long, value_name = "OUT.part", conflicts_with_all = ["output", "time"])]
    pub partial: Option<PathBuf>,
    /// Save the samples done so far to this part file every --checkpoint-every seconds and on SIGINT or
    /// SIGTERM (the render then stops, exit code 1); continue with --resume.
    #[arg(long, value_name = "FILE", conflicts_with = "time")]
    pub checkpoint: Option<PathBuf>,
    /// Seconds between checkpoints (written at the end of a chunk of at most 16 samples per pixel).
    #[arg(long, value_name = "SECONDS", default_value_t = 300.0, requires = "checkpoint")]
    pub checkpoint_every: f64,
    /// Continue the render saved in this checkpoint (give the same scene and flags); the result equals an
    /// uninterrupted render.
    #[arg(long, value_name = "FILE", conflicts_with = "time")]
    pub resume: Option<PathBuf>,
    /// Override a `<default>` of the scene file (as `mitsuba -D`).
    #[arg(short = 'D', value_name = "NAME=VALUE")]
    pub define: Vec<String>,
    /// Write the summary as JSON to this file.
    #[arg(long, value_name = "FILE")]
    pub stats_json: Option<PathBuf>,
    /// No progress bar and no summary.
    #[arg(short, long)]
    pub quiet: bool,
    /// Turn skips off, for benchmarks: `all` or a comma list of photons, specular-shadow, light-pick,
    /// user-geometry, terms, bvh-quality, light-tree.
    #[arg(long, value_name = "LIST", hide = true)]
    pub no_skip: Option<String>,
    /// Which queries go to the backend in packets, for benchmarks: `none` or a comma list of camera,
    /// bounce, shadow (default camera,shadow). The image does not depend on it on the octree.
    #[arg(long, value_name = "LIST", hide = true)]
    pub packets: Option<String>,
    /// Paths traced together per batch, for benchmarks (the image does not depend on it).
    #[arg(long, value_name = "PATHS", hide = true)]
    pub batch: Option<u32>,
}

fn usage(msg: impl Into<String>) -> CliError {
    CliError::Usage(msg.into())
}

/// The `-D NAME=VALUE` overrides as pairs.
pub fn parse_defines(defs: &[String]) -> Result<Vec<(String, String)>, CliError> {
    defs.iter()
        .map(|d| match d.split_once('=') {
            Some((k, v)) if !k.is_empty() => Ok((k.to_string(), v.to_string())),
            _ => Err(usage(format!("-D {d}: expected NAME=VALUE"))),
        })
        .collect()
}

/// Applies the command-line overrides to the loaded scene.
fn apply_overrides(desc: &mut SceneDesc, a: &RenderArgs) -> Result<(), CliError> {
    if let Some(spp) = a.spp {
        if spp == 0 && a.time.is_none() {
            return Err(usage("--spp must be at least 1 (or give --time)"));
        }
        desc.camera.spp = spp;
    }
    match a.sampler.as_deref() {
        Some("sobol") => desc.camera.sampler = SamplerKind::Sobol,
        Some(_) => desc.camera.sampler = SamplerKind::Independent,
        None => {}
    }
    if let Some(seed) = a.seed {
        desc.camera.seed = seed;
    }
    if let Some(name) = a.integrator.as_deref() {
        if desc.integrator.plugin() != name {
            desc.integrator = crate::loader::default_integrator(name).map_err(|e| usage(e.to_string()))?;
        }
    }
    let overrides = Overrides {
        depth: a.depth,
        terms: a.terms.clone(),
        rr: a.rr,
        photons: a.photons,
        radius: a.radius,
        k_nearest: a.k_nearest,
        alpha: a.alpha,
        photon_filter: a.photon_filter.clone(),
        deep_caustics: a.deep_caustics.clone(),
    };
    plugin_of(&desc.integrator).apply(&mut desc.integrator, &overrides).map_err(usage)?;
    Ok(())
}

fn light_summary(scene: &RenderScene) -> Vec<LightSummary> {
    scene
        .lights
        .lights
        .iter()
        .map(|l| {
            let p = l.power();
            LightSummary { kind: l.plugin(), flux_rgb: p.to_array(), flux: (p.x + p.y + p.z) / 3.0 }
        })
        .collect()
}

fn progress_bar(total: u64, quiet: bool) -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    if quiet || !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = if total > 0 { indicatif::ProgressBar::new(total) } else { indicatif::ProgressBar::new_spinner() };
    if let Ok(style) = indicatif::ProgressStyle::with_template("{bar:40} {percent:>3}% {elapsed_precise} ETA {eta}") {
        bar.set_style(style);
    }
    Some(bar)
}

/// A `caustic render` command line checked, with its scene loaded and the overrides applied.
struct Prepared {
    backend: Backend,
    packets: PacketPolicy,
    output: PathBuf,
    no_skip: SkipSet,
    defines: Vec<(String, String)>,
    desc: SceneDesc,
    files: Vec<PathBuf>,
    range: Range<u32>,
}

/// Checks the flags of `a` and loads its scene, as `caustic render` does before it renders.
fn prepare(a: &RenderArgs) -> Result<Prepared, CliError> {
    let backend: Backend = a.backend.parse().map_err(usage)?;
    if let Some(c) = a.clamp {
        if !(c > 0.0 && c.is_finite()) {
            return Err(usage(format!("--clamp {c}: must be a positive number")));
        }
    }
    if let Some(t) = a.time {
        if !(t > 0.0 && t.is_finite()) {
            return Err(usage(format!("--time {t}: must be a positive number of seconds")));
        }
    }
    if a.threads == Some(0) {
        return Err(usage("--threads must be at least 1"));
    }
    if a.batch == Some(0) {
        return Err(usage("--batch must be at least 1"));
    }
    let packets = a.packets.as_deref().map_or(Ok(PacketPolicy::default()), str::parse).map_err(usage)?;
    let output = match &a.partial {
        Some(part) => {
            check_dir(part)?;
            part.clone()
        }
        None => {
            let output = a.output.clone();
            let output =
                output.unwrap_or_else(|| PathBuf::from(a.scene.file_stem().unwrap_or_default()).with_extension("exr"));
            check_output(&output)?;
            output
        }
    };
    let no_skip: SkipSet = a.no_skip.as_deref().map_or(Ok(SkipSet::NONE), str::parse).map_err(usage)?;
    let defines = parse_defines(&a.define)?;
    let (mut desc, files) = crate::loader::load_scene_files(&a.scene, &defines)?;
    apply_overrides(&mut desc, a)?;
    let range = match &a.samples {
        Some(text) => parse_range(text, desc.camera.spp)?,
        None => 0..desc.camera.spp,
    };
    Ok(Prepared { backend, packets, output, no_skip, defines, desc, files, range })
}

/// `caustic files`: the scene file and every file `caustic render` with the flags of `a` reads, after
/// checking them as it would; nothing is rendered.
pub fn render_files(a: &RenderArgs) -> Result<Vec<PathBuf>, CliError> {
    let p = prepare(a)?;
    Ok(std::iter::once(a.scene.clone()).chain(p.files).collect())
}

/// Runs `caustic render`; returns the summary (already printed unless quiet).
pub fn run_render(a: &RenderArgs) -> Result<Summary, CliError> {
    let wall = Instant::now();
    let p = prepare(a)?;
    let load_seconds = wall.elapsed().as_secs_f64();
    let mut settings = render_settings(a, &p);
    let setup = part_setup(a, &p, &mut settings)?;
    let (first, spp) = samples(a, &p.range, setup.as_ref().and_then(|s| s.base.as_ref()));
    settings = settings.samples(first, spp);
    let checkpoints = match (&setup, &a.checkpoint) {
        (Some(s), Some(path)) => Some(start_checkpoints(path, &p.desc, s, &mut settings, wall)?),
        _ => None,
    };
    let r = render(&p.desc, &settings, a.quiet)?;
    if let Some(c) = &checkpoints {
        check_interrupted(c, first + r.film.spp as u32, &p.range)?;
    }
    let (identity, base) = setup.map_or((None, None), |s| (Some(s.identity), s.base));
    let (film, stats, seconds) = merge_resumed(base, &r, wall)?;
    write_output(a, &p, identity, &film, stats, seconds)?;
    let summary = summary(a, &p, &r, &film, load_seconds, wall);
    report(a, &summary)?;
    Ok(summary)
}

/// The settings of the render `a` asks for, all but its samples (see [`samples`]).
fn render_settings(a: &RenderArgs, p: &Prepared) -> RenderSettings {
    RenderSettings {
        threads: a.threads,
        no_skip: p.no_skip,
        render: RenderOptions {
            time_limit: a.time.map(Duration::from_secs_f64),
            antialias: !a.no_aa,
            clamp: a.clamp,
            batch: a.batch.unwrap_or(DEFAULT_BATCH),
            packets: p.packets,
            ..RenderOptions::default()
        },
        ..RenderSettings::on(p.backend)
    }
}

/// What `--partial`, `--checkpoint` and `--resume` add to a render.
struct PartSetup {
    /// The identity of the whole render, which its parts and checkpoints carry.
    identity: RenderIdentity,
    /// The checkpoint this run resumes.
    base: Option<Part>,
    /// The time between checkpoints.
    every: Duration,
}

/// For `--partial`, `--checkpoint` and `--resume`: the render's identity and the checkpoint it resumes;
/// the BVH is then chosen for the whole render's samples, so that every part traces the same one.
fn part_setup(a: &RenderArgs, p: &Prepared, settings: &mut RenderSettings) -> Result<Option<PartSetup>, CliError> {
    if a.partial.is_none() && a.checkpoint.is_none() && a.resume.is_none() {
        return Ok(None);
    }
    if !(a.checkpoint_every >= 0.0 && a.checkpoint_every.is_finite()) {
        return Err(usage(format!("--checkpoint-every {}: must be a number of seconds", a.checkpoint_every)));
    }
    let every = Duration::from_secs_f64(a.checkpoint_every);
    settings.whole_spp = Some(p.desc.camera.spp);
    let identity = RenderIdentity::new(&a.scene, &p.files, &p.defines, &p.desc, settings)?;
    let base = match &a.resume {
        Some(file) => Some(checkpoint::resume(file, &identity, &p.range)?),
        None => None,
    };
    Ok(Some(PartSetup { identity, base, every }))
}

/// The samples this run renders, as its first sample and the samples per pixel from there: the samples of
/// `range` after those of the resumed checkpoint `base`, or with a time budget and no `--spp`, as many as
/// the budget allows (0: no limit).
fn samples(a: &RenderArgs, range: &Range<u32>, base: Option<&Part>) -> (u32, u32) {
    if a.time.is_some() && a.spp.is_none() {
        return (0, 0);
    }
    let first = base.map_or(range.start, |b| b.range.end);
    (first, range.end - first)
}

/// Starts saving the samples done to the checkpoint `path`: every `--checkpoint-every` and on SIGINT or
/// SIGTERM, from the hook `settings` calls after each chunk.
fn start_checkpoints(
    path: &Path,
    desc: &SceneDesc,
    setup: &PartSetup,
    settings: &mut RenderSettings,
    started: Instant,
) -> Result<Checkpoints, CliError> {
    check_dir(path)?;
    let c = Checkpoints { path: path.to_path_buf(), stop: checkpoint::on_signals()?, error: Default::default() };
    let template = Template {
        identity: setup.identity.clone(),
        spp: desc.camera.spp,
        terms: terms(desc),
        pixel_format: desc.camera.film.pixel_format,
        started,
    };
    let first = settings.render.first_sample;
    settings.render.after_chunk = Some(c.hook(template, setup.base.clone(), first, setup.every));
    Ok(c)
}

/// The terms the integrator of `desc` renders.
fn terms(desc: &SceneDesc) -> u8 {
    plugin_of(&desc.integrator).terms(&desc.integrator)
}

/// Renders `desc` with `settings`, with a progress bar on a terminal unless `quiet`.
fn render(desc: &SceneDesc, settings: &RenderSettings, quiet: bool) -> Result<Rendered, CliError> {
    let crop = desc.camera.film.crop;
    let pixel_samples = settings.render.samples(desc.camera.spp) as u64 * crop.width as u64 * crop.height as u64;
    let bar = progress_bar(pixel_samples, quiet);
    let done = AtomicU64::new(0);
    let tick = |n: u64| {
        let d = done.fetch_add(n, Ordering::Relaxed) + n;
        if let Some(b) = &bar {
            b.set_position(d);
        }
    };
    let r = pipeline::render(desc, settings, Some(&tick))?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    Ok(r)
}

/// Refuses a checkpointed render that stopped before the end of `range` (on a signal, or at a checkpoint
/// it could not write), saying how to resume it; `done` is the sample it stopped at.
fn check_interrupted(c: &Checkpoints, done: u32, range: &Range<u32>) -> Result<(), CliError> {
    if let Some(e) = c.error.lock().ok().and_then(|mut e| e.take()) {
        return Err(e.into());
    }
    if done < range.end {
        let path = c.path.display();
        return Err(CliError::Interrupted(format!(
            "interrupted: samples {}..{done} of {}..{} saved in {path}; to resume, run the same command with --resume {path}",
            range.start, range.start, range.end
        )));
    }
    Ok(())
}

/// The film, counters and seconds of the samples rendered: this run's `r`, plus the resumed checkpoint's.
fn merge_resumed(base: Option<Part>, r: &Rendered, started: Instant) -> Result<(Film, RenderStats, f64), CliError> {
    let mut stats = r.stats.clone();
    let mut seconds = started.elapsed().as_secs_f64();
    let Some(b) = base else {
        return Ok((r.film.clone(), stats, seconds));
    };
    seconds += b.seconds;
    let mut film = b.film;
    film.try_merge(&r.film).map_err(|e| usage(format!("--resume: {e}")))?;
    stats.add_counts(&b.stats);
    Ok((film, stats, seconds))
}

/// Writes `film` to the output: as a part file of the render `identity` with `--partial`, else as an image.
fn write_output(
    a: &RenderArgs,
    p: &Prepared,
    identity: Option<RenderIdentity>,
    film: &Film,
    stats: RenderStats,
    seconds: f64,
) -> Result<(), CliError> {
    let (terms, pixel_format) = (terms(&p.desc), p.desc.camera.film.pixel_format);
    match identity.filter(|_| a.partial.is_some()) {
        Some(identity) => {
            let (range, spp, film) = (p.range.clone(), p.desc.camera.spp, film.clone());
            Part { identity, range, spp, terms, pixel_format, stats, seconds, film }.write(&p.output)?
        }
        None => write_image(film, &p.output, terms, pixel_format)?,
    }
    Ok(())
}

/// The summary of the render `r` of `p`, whose film with a resumed checkpoint's samples is `film`.
fn summary(a: &RenderArgs, p: &Prepared, r: &Rendered, film: &Film, load_seconds: f64, started: Instant) -> Summary {
    let desc = &p.desc;
    let render_seconds = r.stats.render_time.as_secs_f64();
    Summary {
        scene: a.scene.display().to_string(),
        output: p.output.display().to_string(),
        integrator: desc.integrator.plugin().into(),
        backend: r.scene.accel.name().into(),
        width: r.film.width,
        height: r.film.height,
        wall_seconds: started.elapsed().as_secs_f64(),
        load_seconds,
        accel_seconds: r.scene.accel_build_time.as_secs_f64(),
        photon_seconds: r.photons.time.as_secs_f64(),
        render_seconds,
        spp: film.spp,
        rays: r.stats.rays,
        mrays_per_second: r.stats.rays as f64 / render_seconds.max(1e-9) / 1e6,
        nan_samples: r.stats.nan_samples,
        max_sample: r.stats.max_sample,
        clamped_samples: r.stats.clamped_samples,
        saturated_samples: film.saturated,
        threads: r.threads,
        lights: light_summary(&r.scene),
        photons: match r.photon_skip {
            _ if !plugin_of(&desc.integrator).uses_photons() => {
                format!("not used by the {} integrator", desc.integrator.plugin())
            }
            Some(skip) => skip.to_string(),
            None => r.photons.note(),
        },
        photons_emitted: r.photons.emitted,
        photons_stored: r.photons.stored,
        photons_wasted: r.photons.wasted,
        photon_passes: r.photons.passes,
        skipped: crate::pipeline::skipped::record(&r.scene, &desc.integrator, r.photon_skip, p.no_skip)
            .iter()
            .map(|s| s.to_string())
            .collect(),
        bvh_quality: r.scene.accel.build_quality(),
        primitives: r.scene.geometry.prim_count() as u64,
        expected_rays: r.hints.expected_rays,
        light_pick: crate::pipeline::skipped::light_pick(&r.scene, p.no_skip),
    }
}

/// Writes `summary` to `--stats-json` and prints it unless quiet.
fn report(a: &RenderArgs, summary: &Summary) -> Result<(), CliError> {
    if let Some(path) = &a.stats_json {
        let json = serde_json::to_string_pretty(summary)
            .map_err(|e| CliError::Stats { path: path.clone(), msg: e.to_string() })?;
        std::fs::write(path, json + "\n").map_err(|e| CliError::Stats { path: path.clone(), msg: e.to_string() })?;
    }
    if !a.quiet {
        print!("{}", summary.to_text());
    }
    Ok(())
}

/// `A..B` as a sample range of an `spp`-sample render.
fn parse_range(text: &str, spp: u32) -> Result<Range<u32>, CliError> {
    let bad = |why: &str| usage(format!("--samples {text}: {why}"));
    let (a, b) = text.split_once("..").ok_or_else(|| bad("expected A..B"))?;
    let a: u32 = a.trim().parse().map_err(|_| bad("A is not a sample index"))?;
    let b: u32 = b.trim().parse().map_err(|_| bad("B is not a sample index"))?;
    if a >= b {
        return Err(bad("the range is empty (A must be less than B)"));
    }
    if b > spp {
        return Err(bad(&format!("the range ends past the render's {spp} samples per pixel (--spp)")));
    }
    Ok(a..b)
}

/// Refuses an output path that cannot be written, before any work is done.
pub(super) fn check_output(path: &Path) -> Result<(), CliError> {
    let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    if !matches!(ext.as_deref(), Some("png") | Some("exr")) {
        return Err(crate::film::OutputError::Format(path.to_path_buf()).into());
    }
    check_dir(path)
}

/// Refuses a path whose directory does not exist.
fn check_dir(path: &Path) -> Result<(), CliError> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if !dir.is_dir() {
        return Err(usage(format!("{}: the output directory does not exist", path.display())));
    }
    Ok(())
}
