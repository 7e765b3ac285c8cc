//! The render pipeline: scene description -> accelerator -> photon passes -> batched render -> film.
//!
//! `caustic render`, the benchmarks and the tests all render through [`render`]; the command line only
//! parses and checks its arguments into a [`SceneDesc`] and [`RenderSettings`].

pub mod hints;
pub mod skipped;

use crate::accel::{AccelError, Backend, BuildHints, BuildQuality};
use crate::film::Film;
use crate::integrator::{plugin_of, RenderJob, Rendering};
use crate::photon::{CausticTotals, Skip};
use crate::render::{Progress, RenderOptions, RenderStats};
use crate::scene::desc::SceneDesc;
use crate::scene::render_scene::RenderScene;
use crate::skip::SkipSet;

/// How to render a scene, besides what its description says (samples, seed, sampler, integrator).
#[derive(Clone, Debug)]
pub struct RenderSettings {
    /// Intersection backend.
    pub backend: Backend,
    /// Worker threads; `None`: the current rayon pool.
    pub threads: Option<usize>,
    /// Skips turned off.
    pub no_skip: SkipSet,
    /// A fixed BVH build quality instead of the one chosen from the expected rays.
    pub bvh_quality: Option<BuildQuality>,
    /// The sample loop: sample count and range, time limit, anti-aliasing, clamp, batches and packets.
    pub render: RenderOptions,
    /// When rendering a range of a larger render: that render's samples per pixel, from which the BVH
    /// quality is chosen (so that every range is traced through the same BVH as the whole render).
    pub whole_spp: Option<u32>,
}

impl Default for RenderSettings {
    /// Embree, all threads, the whole sample count of the description, anti-aliased, every skip on.
    fn default() -> Self {
        Self::on(Backend::Embree)
    }
}

impl RenderSettings {
    /// The defaults on `backend`.
    pub fn on(backend: Backend) -> Self {
        Self {
            backend,
            threads: None,
            no_skip: SkipSet::NONE,
            bvh_quality: None,
            render: RenderOptions::default(),
            whole_spp: None,
        }
    }

    /// With `spp` samples per pixel instead of the description's.
    pub fn spp(mut self, spp: u32) -> Self {
        self.render.spp = Some(spp);
        self
    }

    /// Samples `first..first + spp` of the render.
    pub fn samples(mut self, first: u32, spp: u32) -> Self {
        self.render.first_sample = first;
        self.render.spp = Some(spp);
        self
    }

    /// On `threads` worker threads.
    pub fn threads(mut self, threads: usize) -> Self {
        self.threads = Some(threads);
        self
    }

    /// In batches of `paths` paths.
    pub fn batch(mut self, paths: u32) -> Self {
        self.render.batch = paths;
        self
    }

    /// With the skips in `no_skip` turned off.
    pub fn no_skip(mut self, no_skip: SkipSet) -> Self {
        self.no_skip = no_skip;
        self
    }
}

/// Errors of the pipeline.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// The accelerator could not be built.
    #[error("{0}")]
    Accel(#[from] AccelError),
    /// The worker threads could not be started.
    #[error("cannot start {threads} threads: {msg}")]
    Threads {
        /// Threads asked for.
        threads: usize,
        /// Why.
        msg: String,
    },
}

/// A finished render and what it did.
pub struct Rendered {
    /// The image.
    pub film: Film,
    /// The sample loop's counters and time (photon passes inside the loop excluded).
    pub stats: RenderStats,
    /// The scene as rendered: accelerator, lights, build time.
    pub scene: RenderScene,
    /// The hints the accelerator was built with.
    pub hints: BuildHints,
    /// Photon work over all passes.
    pub photons: CausticTotals,
    /// Why no photon pass ran, when none did.
    pub photon_skip: Option<Skip>,
    /// Threads the render ran on.
    pub threads: usize,
}

/// Renders `desc` with `settings`, reporting progress in pixel-samples.
pub fn render(
    desc: &SceneDesc,
    settings: &RenderSettings,
    progress: Option<Progress>,
) -> Result<Rendered, RenderError> {
    match settings.threads {
        None => render_here(desc, settings, progress),
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|e| RenderError::Threads { threads: n, msg: e.to_string() })?
            .install(|| render_here(desc, settings, progress)),
    }
}

/// [`render`] on the current thread pool.
fn render_here(
    desc: &SceneDesc,
    settings: &RenderSettings,
    progress: Option<Progress>,
) -> Result<Rendered, RenderError> {
    let opts = &settings.render;
    let spp = opts.spp.unwrap_or(desc.camera.spp);
    let known_spp = settings.whole_spp.or((spp > 0 || opts.time_limit.is_none()).then_some(spp));
    let hints =
        BuildHints { quality: settings.bvh_quality, ..hints::build_hints(&desc.camera, &desc.integrator, known_spp) };
    let scene = RenderScene::build_with(desc, settings.backend, &hints, settings.no_skip)?;
    let job = RenderJob { scene: &scene, opts, progress, no_skip: settings.no_skip, seed: desc.camera.seed };
    let Rendering { film, stats, photons, photon_skip } = plugin_of(&desc.integrator).render(&desc.integrator, &job);
    Ok(Rendered { film, stats, scene, hints, photons, photon_skip, threads: rayon::current_num_threads() })
}
