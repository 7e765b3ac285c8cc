//! `caustic bench-rays`: how close the renderer gets to Embree's own rate on the renderer's own rays.
//!
//! A path-traced pass over the scene's camera records every closest-hit and shadow query it makes, in the
//! packets the render loop bundled them into (at Embree's native width). The queries are then replayed
//! through raw Embree (the scene's geometry with Embree's own triangle test and no filter), through our
//! Embree backend and through the octree, both one query per call (`rtcIntersect1`) and in the recorded
//! packets (`rtcIntersect4/8/16`). The renderer's own rate, which includes shading, sampling and film
//! work, is `rays / render time` of a full render.

use super::{median, rate, rate_of, BenchError};
use crate::accel;
use crate::accel::{Accel, Backend, BruteForce, RayQuery};
use crate::geometry::{Geometry, Hit, Ray};
use crate::integrator::PathParams;
use crate::pipeline::hints::build_hints;
use crate::pipeline::{self, RenderSettings};
use crate::scene::desc::SceneDesc;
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

/// One backend at one thread count, with the queries one by one or in the render loop's packets.
#[derive(Clone, Debug, Serialize)]
pub struct RayBenchRow {
    /// `embree-raw`, `embree` or `octree`.
    pub backend: String,
    /// `single` (one query per call) or `packets` (the render loop's packets, `rtcIntersect4/8/16`).
    pub queries: String,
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
    /// Packets the closest-hit queries came in (a packet of one is a single query).
    pub closest_packets: usize,
    /// Packets the shadow queries came in.
    pub shadow_packets: usize,
    /// The packet width the recording pass used (Embree's native width).
    pub packet_width: usize,
    /// One row per backend, query form and thread count.
    pub rows: Vec<RayBenchRow>,
}

/// The first `cap` queries of each kind, in the packets the render loop made.
#[derive(Default)]
struct QueryLog {
    cap: usize,
    closest: Mutex<Vec<Vec<RayQuery>>>,
    shadow: Mutex<Vec<Vec<RayQuery>>>,
}

impl QueryLog {
    fn keep(&self, list: &Mutex<Vec<Vec<RayQuery>>>, packet: &[RayQuery]) {
        let mut l = list.lock().unwrap_or_else(|e| e.into_inner());
        if l.len() < self.cap {
            l.push(packet.to_vec());
        }
    }

    fn take(list: &Mutex<Vec<Vec<RayQuery>>>) -> Vec<Vec<RayQuery>> {
        std::mem::take(&mut *list.lock().unwrap_or_else(|e| e.into_inner()))
    }
}

/// Wraps an accelerator and logs its queries into a log the benchmark reads after the render; it asks
/// for packets of `width` rays, as Embree would.
struct Recorder {
    inner: Box<dyn Accel>,
    log: Arc<QueryLog>,
    width: usize,
}

impl Accel for Recorder {
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Hit> {
        self.log.keep(&self.log.closest, &[RayQuery::new(*ray, t_max)]);
        self.inner.intersect(ray, t_max)
    }

    fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        self.log.keep(&self.log.shadow, &[RayQuery::new(*ray, t_max)]);
        self.inner.occluded(ray, t_max)
    }

    fn packet_width(&self) -> usize {
        self.width
    }

    fn intersect_packet(&self, queries: &[RayQuery], hits: &mut [Option<Hit>]) {
        self.log.keep(&self.log.closest, queries);
        self.inner.intersect_packet(queries, hits)
    }

    fn occluded_packet(&self, queries: &[RayQuery], occluded: &mut [bool]) {
        self.log.keep(&self.log.shadow, queries);
        self.inner.occluded_packet(queries, occluded)
    }

    fn name(&self) -> &'static str {
        self.inner.name()
    }
}

/// The packet width Embree runs natively here (16 without Embree: the widest the loop makes).
fn native_width() -> usize {
    #[cfg(embree)]
    if let Ok(d) = accel::embree::Device::new() {
        return d.native_packet_width();
    }
    16
}

/// Records the path tracer's queries on `desc` and replays them through every backend on 1 and all threads.
pub fn ray_bench(desc: &SceneDesc, opts: &RayBenchOptions) -> Result<RayBenchReport, BenchError> {
    let mut desc = desc.clone();
    desc.camera.seed = 1;
    desc.integrator = PathParams::default().into();
    let width = native_width();
    // The scene's own octree answers the recorded queries; an empty placeholder stands in while it moves.
    let settings = RenderSettings::on(Backend::Octree).spp(opts.spp.max(1));
    let mut built = pipeline::build_scene(&desc, &settings)?;
    let log = Arc::new(QueryLog { cap: opts.max_rays / 2, ..QueryLog::default() });
    let inner = std::mem::replace(&mut built.scene.accel, Box::new(BruteForce::new(&Geometry::default())));
    built.scene.accel = Box::new(Recorder { inner, log: log.clone(), width });
    let scene = pipeline::render_built(&desc, built, &settings, None)?.scene;
    let (closest, shadow) = (QueryLog::take(&log.closest), QueryLog::take(&log.shadow));
    let geometry = &scene.geometry;
    let count = |p: &[Vec<RayQuery>]| p.iter().map(Vec::len).sum::<usize>();
    let (n_closest, n_shadow) = (count(&closest), count(&shadow));
    let single = |p: &[Vec<RayQuery>]| p.iter().flatten().copied().collect::<Vec<_>>();
    let (closest_single, shadow_single) = (single(&closest), single(&shadow));

    // The build quality the renderer would choose for path tracing the scene file's own sample count.
    let hints = build_hints(&desc.camera, &desc.integrator, Some(desc.camera.spp.max(1)));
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
                #[cfg(embree)]
                "embree-raw" => {
                    Some(Box::new(accel::embree::EmbreeAccel::unfiltered(geometry, &hints)?) as Box<dyn Accel>)
                }
                "embree" if cfg!(embree) => Some(accel::build_with(Backend::Embree, geometry, &hints)?),
                "octree" => Some(accel::build(Backend::Octree, geometry)?),
                _ => None,
            };
            times.push(t.elapsed().as_secs_f64() * 1e3);
            built = a;
        }
        let Some(a) = built else { continue };
        let a = a.as_ref();
        let build_ms = median(times);
        let forms: &[&str] = if a.packet_width() > 1 { &["single", "packets"] } else { &["single"] };
        for &form in forms {
            for (threads, pool) in &pools {
                let reps = opts.repetitions;
                let (c, o) = pool.install(|| match form {
                    "single" => (
                        rate(&closest_single, reps, |q| a.intersect(&q.ray, q.t_max).is_some()),
                        rate(&shadow_single, reps, |q| a.occluded(&q.ray, q.t_max)),
                    ),
                    _ => (
                        rate_of(&closest, n_closest, reps, |p| {
                            let mut hits = [None; 16];
                            a.intersect_packet(p, &mut hits[..p.len()]);
                            hits[0].is_some()
                        }),
                        rate_of(&shadow, n_shadow, reps, |p| {
                            let mut occluded = [false; 16];
                            a.occluded_packet(p, &mut occluded[..p.len()]);
                            occluded[0]
                        }),
                    ),
                });
                // Harmonic mix: the time of both sets over their total count.
                let secs = n_closest as f64 / c.max(1e-12) + n_shadow as f64 / o.max(1e-12);
                rows.push(RayBenchRow {
                    backend: name.to_string(),
                    queries: form.to_string(),
                    threads: *threads,
                    build_ms,
                    closest: c,
                    occluded: o,
                    mixed: (n_closest + n_shadow) as f64 / secs.max(1e-12),
                });
            }
        }
    }
    Ok(RayBenchReport {
        closest_rays: n_closest,
        shadow_rays: n_shadow,
        closest_packets: closest.len(),
        shadow_packets: shadow.len(),
        packet_width: width,
        rows,
    })
}

impl RayBenchReport {
    /// The rows as a Markdown table.
    pub fn markdown(&self) -> String {
        let mut s = format!(
            "{} closest-hit and {} shadow queries recorded from a path-traced pass, in {} and {} packets of at \
             most {}. {}\n\n\
             | backend | queries | threads | build (ms) | closest Mrays/s | shadow Mrays/s | mixed Mrays/s |\n\
             |---|---|---:|---:|---:|---:|---:|\n",
            self.closest_rays,
            self.shadow_rays,
            self.closest_packets,
            self.shadow_packets,
            self.packet_width,
            super::embree_note()
        );
        for r in &self.rows {
            s += &format!(
                "| {} | {} | {} | {:.1} | {:.2} | {:.2} | {:.2} |\n",
                r.backend, r.queries, r.threads, r.build_ms, r.closest, r.occluded, r.mixed
            );
        }
        s
    }
}
