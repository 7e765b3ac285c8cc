//! The render pipeline: scene description -> render-ready scene ([`build_scene`]) -> the integrator's render
//! of it ([`render_built`]: photon passes, batched render, film).
//!
//! `caustic render`, the benchmarks and the tests all render through [`render`], or through its two halves
//! when they change the built scene (`bench-rays` records the accelerator's queries); the command line only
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

/// How to render a scene, besides what its description says (samples, seed, sampler, integrator): the
/// one set of settings the command line, the library, the benchmarks and a farm's identity read.
///
/// Serialised, it is the part of the identity of a render that changes pixels (see
/// [`crate::farm::RenderIdentity`]): a field that cannot change the image is `#[serde(skip)]`.
#[derive(Clone, Debug, serde::Serialize)]
pub struct RenderSettings {
    /// Intersection backend.
    pub backend: Backend,
    /// Worker threads; `None`: the current rayon pool.
    #[serde(skip)]
    pub threads: Option<usize>,
    /// Skips turned off.
    pub no_skip: SkipSet,
    /// A fixed BVH build quality instead of the one chosen from the expected rays.
    pub bvh_quality: Option<BuildQuality>,
    /// The sample loop: sample count and range, time limit, anti-aliasing, clamp, batches and packets.
    pub render: RenderOptions,
    /// When rendering a range of a larger render: that render's samples per pixel, from which the BVH
    /// quality is chosen (so that every range is traced through the same BVH as the whole render).
    #[serde(skip)]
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

/// A render-ready scene and the hints its accelerator was built with: the first half of the pipeline,
/// which a benchmark may change (swap the accelerator, ...) before [`render_built`] renders it.
pub struct Built {
    /// The scene.
    pub scene: RenderScene,
    /// The hints the accelerator was built with.
    pub hints: BuildHints,
}

/// Builds the render-ready scene of `desc` for a render with `settings`: the accelerator's BVH quality is
/// chosen from the rays the render is expected to trace.
pub fn build_scene(desc: &SceneDesc, settings: &RenderSettings) -> Result<Built, RenderError> {
    let opts = &settings.render;
    let spp = opts.samples(desc.camera.spp);
    let known_spp = settings.whole_spp.or((spp > 0 || opts.time_limit.is_none()).then_some(spp));
    let hints =
        BuildHints { quality: settings.bvh_quality, ..hints::build_hints(&desc.camera, &desc.integrator, known_spp) };
    let scene = RenderScene::build_with(desc, settings.backend, &hints, settings.no_skip)?;
    Ok(Built { scene, hints })
}

/// Renders `desc` with `settings`, reporting progress in pixel-samples.
pub fn render(
    desc: &SceneDesc,
    settings: &RenderSettings,
    progress: Option<Progress>,
) -> Result<Rendered, RenderError> {
    on_threads(settings, || {
        let built = build_scene(desc, settings)?;
        Ok(render_here(desc, built, settings, progress))
    })
}

/// Renders the scene `built` of `desc` with `settings` (the second half of [`render`]).
pub fn render_built(
    desc: &SceneDesc,
    built: Built,
    settings: &RenderSettings,
    progress: Option<Progress>,
) -> Result<Rendered, RenderError> {
    on_threads(settings, || Ok(render_here(desc, built, settings, progress)))
}

/// Runs `f` on `settings.threads` worker threads, or on the current pool.
fn on_threads<T: Send>(
    settings: &RenderSettings,
    f: impl FnOnce() -> Result<T, RenderError> + Send,
) -> Result<T, RenderError> {
    match settings.threads {
        None => f(),
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|e| RenderError::Threads { threads: n, msg: e.to_string() })?
            .install(f),
    }
}

/// [`render_built`] on the current thread pool.
fn render_here(desc: &SceneDesc, built: Built, settings: &RenderSettings, progress: Option<Progress>) -> Rendered {
    let Built { scene, hints } = built;
    let job = RenderJob {
        scene: &scene,
        opts: &settings.render,
        progress,
        no_skip: settings.no_skip,
        seed: desc.camera.seed,
    };
    let Rendering { film, stats, photons, photon_skip } = plugin_of(&desc.integrator).render(&desc.integrator, &job);
    Rendered { film, stats, scene, hints, photons, photon_skip, threads: rayon::current_num_threads() }
}
