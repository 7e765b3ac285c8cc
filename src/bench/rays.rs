//! `caustic bench-rays`: how close the renderer gets to Embree's own single-ray rate.
//!
//! The rays are the renderer's: a path-traced pass over the scene's camera records every closest-hit and
//! shadow query it makes, and those queries are then replayed through raw Embree (`rtcIntersect1` and
//! `rtcOccluded1` on the scene's geometry, with Embree's own triangle test and no filter), through our
//! Embree backend (with the robustness filter) and through the octree. The renderer's own rate, which
//! includes shading, sampling and film work, is `rays / render time` of a full render.

use super::{median, rate, BenchError};
use crate::accel::{self, Accel, Backend, BruteForce};
use crate::geometry::{Geometry, Hit, Ray};
use crate::integrator::{Integrator, PathTracer};
use crate::render::{render, RenderOptions};
use crate::sampler::SamplerKind;
use crate::scene::desc::{IntegratorDesc, SceneDesc};
use crate::scene::render_scene::RenderScene;
use crate::skip::build_hints;
use serde::Serialize;
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// What to measure.
#[derive(Clone, Debug)]
pub struct RayBenchOptions {
    /// Samples per pixel of the recording pass.
    pub spp: u32,
    /// At most this many queries are recorded.
    pub max_rays: usize,
    /// Timed repetitions; the median is reported.
    pub repetitions: usize,
}

impl Default for RayBenchOptions {
    fn default() -> Self {
        Self { spp: 1, max_rays: 2_000_000, repetitions: 5 }
    }
}

/// One backend at one thread count.
#[derive(Clone, Debug, Serialize)]
pub struct RayBenchRow {
    /// `embree-raw`, `embree` or `octree`.
    pub backend: String,
    /// Threads used.
    pub threads: usize,
    /// Median build time with all threads, milliseconds.
    pub build_ms: f64,
    /// Closest-hit queries, Mrays/s.
    #[serde(rename = "closest_mrays")]
    pub closest: f64,
    /// Shadow queries, Mrays/s.
    #[serde(rename = "shadow_mrays")]
    pub occluded: f64,
    /// Both, in the renderer's proportion, Mrays/s.
    #[serde(rename = "mixed_mrays")]
    pub mixed: f64,
}

/// The measurement of one scene (serialised as `caustic bench-rays --json` writes it).
#[derive(Clone, Debug, Serialize)]
pub struct RayBenchReport {
    /// Closest-hit queries recorded.
    pub closest_rays: usize,
    /// Shadow queries recorded.
    pub shadow_rays: usize,
    /// One row per backend and thread count.
    pub rows: Vec<RayBenchRow>,
}

/// A query the renderer made.
#[derive(Clone, Copy)]
struct Query {
    ray: Ray,
    t_max: f32,
}

/// The first `cap` queries of each kind.
#[derive(Default)]
struct QueryLog {
    cap: usize,
    closest: Mutex<Vec<Query>>,
    shadow: Mutex<Vec<Query>>,
}

impl QueryLog {
    fn keep(&self, list: &Mutex<Vec<Query>>, ray: &Ray, t_max: f32) {
        let mut l = list.lock().unwrap_or_else(|e| e.into_inner());
        if l.len() < self.cap {
            l.push(Query { ray: *ray, t_max });
        }
    }

    fn take(list: &Mutex<Vec<Query>>) -> Vec<Query> {
        std::mem::take(&mut *list.lock().unwrap_or_else(|e| e.into_inner()))
    }
}

/// Wraps an accelerator and logs its queries into a log the benchmark reads after the render.
struct Recorder {
    inner: Box<dyn Accel>,
    log: Arc<QueryLog>,
}

impl Accel for Recorder {
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Hit> {
        self.log.keep(&self.log.closest, ray, t_max);
        self.inner.intersect(ray, t_max)
    }

    fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        self.log.keep(&self.log.shadow, ray, t_max);
        self.inner.occluded(ray, t_max)
    }

    fn name(&self) -> &'static str {
        self.inner.name()
    }
}

/// Records the path tracer's queries on `desc` and replays them through every backend on 1 and all threads.
pub fn ray_bench(desc: &SceneDesc, opts: &RayBenchOptions) -> Result<RayBenchReport, BenchError> {
    let mut scene = RenderScene::build(desc, Backend::Octree)?;
    let log = Arc::new(QueryLog { cap: opts.max_rays / 2, ..QueryLog::default() });
    // The scene's own octree answers the recorded queries; an empty placeholder stands in while it moves.
    let inner = std::mem::replace(&mut scene.accel, Box::new(BruteForce::new(&Geometry::default())));
    scene.accel = Box::new(Recorder { inner, log: log.clone() });
    let integrator: Arc<dyn Integrator> = Arc::new(PathTracer::new(-1, 5));
    let ropts = RenderOptions {
        spp: opts.spp.max(1),
        first_sample: 0,
        time_limit: None,
        seed: 1,
        sampler: SamplerKind::Independent,
        antialias: true,
        filter: desc.camera.filter,
        clamp: None,
    };
    render(&scene, &mut |_| integrator.clone(), &ropts, None);
    let (closest, shadow) = (QueryLog::take(&log.closest), QueryLog::take(&log.shadow));
    let geometry = &scene.geometry;

    // The build quality the renderer would choose for path tracing the scene file's own sample count.
    let path = IntegratorDesc::Path { max_depth: -1, rr_depth: 5 };
    let hints = build_hints(&desc.camera, &path, Some(desc.camera.spp.max(1)));
    let all = rayon::current_num_threads();
    let pools: Vec<_> = [1, all]
        .into_iter()
        .take(if all > 1 { 2 } else { 1 })
        .map(|n| rayon::ThreadPoolBuilder::new().num_threads(n).build().map(|p| (n, p)))
        .collect::<Result<_, _>>()?;
    let mut rows = Vec::new();
    for name in ["embree-raw", "embree", "octree"] {
        let mut times = Vec::new();
        let mut built = None;
        for _ in 0..opts.repetitions.max(1) {
            let t = Instant::now();
            let a = match name {
                #[cfg(feature = "embree")]
                "embree-raw" => {
                    Some(Box::new(accel::embree::EmbreeAccel::unfiltered(geometry, &hints)?) as Box<dyn Accel>)
                }
                "embree" if cfg!(feature = "embree") => Some(accel::build_with(Backend::Embree, geometry, &hints)?),
                "octree" => Some(accel::build(Backend::Octree, geometry)?),
                _ => None,
            };
            times.push(t.elapsed().as_secs_f64() * 1e3);
            built = a;
        }
        let Some(a) = built else { continue };
        let a = a.as_ref();
        let build_ms = median(times);
        for (threads, pool) in &pools {
            let reps = opts.repetitions;
            let row = pool.install(|| {
                let c = rate(&closest, reps, |q| a.intersect(&q.ray, q.t_max).is_some());
                let o = rate(&shadow, reps, |q| a.occluded(&q.ray, q.t_max));
                let n = (closest.len() + shadow.len()) as f64;
                // Harmonic mix: the time of both sets over their total count.
                let secs = closest.len() as f64 / c.max(1e-12) + shadow.len() as f64 / o.max(1e-12);
                RayBenchRow {
                    backend: name.to_string(),
                    threads: *threads,
                    build_ms,
                    closest: c,
                    occluded: o,
                    mixed: n / secs.max(1e-12),
                }
            });
            rows.push(row);
        }
    }
    Ok(RayBenchReport { closest_rays: closest.len(), shadow_rays: shadow.len(), rows })
}

impl RayBenchReport {
    /// The rows as a Markdown table.
    pub fn markdown(&self) -> String {
        let mut s = format!(
            "{} closest-hit and {} shadow queries recorded from a path-traced pass.\n\n\
             | backend | threads | build (ms) | closest Mrays/s | shadow Mrays/s | mixed Mrays/s |\n\
             |---|---:|---:|---:|---:|---:|\n",
            self.closest_rays, self.shadow_rays
        );
        for r in &self.rows {
            s += &format!(
                "| {} | {} | {:.1} | {:.2} | {:.2} | {:.2} |\n",
                r.backend, r.threads, r.build_ms, r.closest, r.occluded, r.mixed
            );
        }
        s
    }
}
