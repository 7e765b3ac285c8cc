//! The accelerator benchmark behind `caustic bench-accel`: build time, memory, and Mrays/s of every
//! available backend for closest hits and occlusion, on coherent and incoherent rays, on 1 and all threads.

use super::{median, rate};
use crate::accel::{build, Accel, Backend, Octree};
use crate::geometry::{Aabb, Frame, Geometry, Ray, Shape, TriangleMesh};
use crate::sampling::square_to_uniform_sphere;
use glam::{Vec2, Vec3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use std::path::PathBuf;
use std::time::Instant;

/// Brute force runs on at most this many triangles.
const BRUTE_MAX_TRIS: usize = 10_000;
/// Brute force sees this fraction of the rays.
const BRUTE_RAY_DIVISOR: usize = 64;

/// What to measure.
#[derive(Clone, Debug)]
pub struct AccelBenchOptions {
    /// OBJ meshes, one scene each.
    pub meshes: Vec<PathBuf>,
    /// Rays per ray set (the coherent grid is rounded down to a square).
    pub rays: usize,
    /// Timed repetitions per measurement; the median is reported.
    pub repetitions: usize,
    /// Also time brute force (on meshes up to 10k triangles, with 1/64 of the rays).
    pub brute: bool,
    /// Seed of the random rays.
    pub seed: u64,
}

impl Default for AccelBenchOptions {
    fn default() -> Self {
        Self {
            meshes: vec!["scenes/meshes/dragon.obj".into(), "scenes/meshes/bunny.obj".into()],
            rays: 1 << 20,
            repetitions: 5,
            brute: false,
            seed: 1,
        }
    }
}

/// One backend on one mesh with one thread count.
#[derive(Clone, Debug)]
pub struct AccelBenchRow {
    /// File name of the mesh.
    pub mesh: String,
    /// Its triangle count.
    pub triangles: usize,
    /// Backend name.
    pub backend: String,
    /// Median build time with all threads, milliseconds.
    pub build_ms: f64,
    /// Bytes of the acceleration structure, when the backend reports it.
    pub memory_bytes: Option<usize>,
    /// Threads used for the queries.
    pub threads: usize,
    /// Closest hit, coherent rays, Mrays/s.
    pub closest_coherent: f64,
    /// Closest hit, incoherent rays, Mrays/s.
    pub closest_incoherent: f64,
    /// Occlusion, coherent rays, Mrays/s.
    pub occluded_coherent: f64,
    /// Occlusion, incoherent rays, Mrays/s.
    pub occluded_incoherent: f64,
}

/// Errors of the benchmark.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    /// A mesh did not load.
    #[error("{path}: {msg}")]
    Mesh {
        /// The file.
        path: String,
        /// What went wrong.
        msg: String,
    },
    /// An accelerator could not be built.
    #[error(transparent)]
    Accel(#[from] crate::accel::AccelError),
    /// A thread pool could not be created.
    #[error("thread pool: {0}")]
    Pool(#[from] rayon::ThreadPoolBuildError),
    /// The recording render failed.
    #[error(transparent)]
    Render(#[from] crate::pipeline::RenderError),
}

fn load_mesh(path: &PathBuf) -> Result<TriangleMesh, BenchError> {
    let err = |msg: String| BenchError::Mesh { path: path.display().to_string(), msg };
    let opts = tobj::LoadOptions { triangulate: true, single_index: true, ..Default::default() };
    let (models, _) = tobj::load_obj(path, &opts).map_err(|e| err(e.to_string()))?;
    let mut mesh = TriangleMesh::default();
    for m in models {
        let base = mesh.positions.len() as u32;
        mesh.positions.extend(m.mesh.positions.chunks_exact(3).map(|p| Vec3::new(p[0], p[1], p[2])));
        mesh.indices.extend(m.mesh.indices.chunks_exact(3).map(|t| [base + t[0], base + t[1], base + t[2]]));
    }
    if mesh.indices.is_empty() {
        return Err(err("no triangles".into()));
    }
    Ok(mesh)
}

/// A pinhole camera's grid of `res x res` rays framing `b` from a fixed direction.
fn coherent_rays(b: &Aabb, n: usize) -> Vec<Ray> {
    let res = (n as f64).sqrt() as usize;
    let radius = 0.5 * b.extent().length();
    let forward = Vec3::new(-0.3, -0.4, -1.0).normalize();
    let eye = b.center() - 2.5 * radius * forward;
    let tan_half = 1.1 / 2.5;
    let f = Frame::from_normal(forward);
    let px = |i: usize| ((i as f32 + 0.5) / res as f32 * 2.0 - 1.0) * tan_half;
    (0..res * res).map(|k| Ray::new(eye, (forward + px(k % res) * f.s + px(k / res) * f.t).normalize())).collect()
}

/// Random origins in `b` grown by half its size each side, uniform random directions.
fn incoherent_rays(b: &Aabb, n: usize, seed: u64) -> Vec<Ray> {
    let mut rng = StdRng::seed_from_u64(seed);
    let (lo, ext) = (b.min - 0.5 * b.extent(), 2.0 * b.extent());
    (0..n)
        .map(|_| {
            let o = lo + ext * Vec3::new(rng.random(), rng.random(), rng.random());
            Ray::new(o, square_to_uniform_sphere(Vec2::new(rng.random(), rng.random())))
        })
        .collect()
}

/// Median build time (ms) and the last accelerator built, with its memory if known.
fn build_timed(backend: Backend, g: &Geometry, reps: usize) -> Option<(f64, Box<dyn Accel>, Option<usize>)> {
    let mut times = Vec::new();
    let mut last = None;
    for _ in 0..reps.max(1) {
        let t = Instant::now();
        let (a, mem): (Box<dyn Accel>, _) = if backend == Backend::Octree {
            let o = Octree::new(g);
            let m = o.memory_bytes();
            (Box::new(o), Some(m))
        } else {
            (build(backend, g).ok()?, None)
        };
        times.push(t.elapsed().as_secs_f64() * 1e3);
        last = Some((a, mem));
    }
    let (a, mem) = last?;
    Some((median(times), a, mem))
}

/// Runs the benchmark; backends that are not available (Embree without the feature) are skipped.
pub fn accel_bench(opts: &AccelBenchOptions) -> Result<Vec<AccelBenchRow>, BenchError> {
    let all = rayon::current_num_threads();
    let pools = [1, all].into_iter().take(if all > 1 { 2 } else { 1 });
    let pools: Vec<_> = pools
        .map(|n| rayon::ThreadPoolBuilder::new().num_threads(n).build().map(|p| (n, p)))
        .collect::<Result<_, _>>()?;
    let mut rows = Vec::new();
    for path in &opts.meshes {
        let mesh = load_mesh(path)?;
        let triangles = mesh.indices.len();
        let g = Geometry::new(vec![Shape::Mesh(mesh)]);
        let b = g.bounds();
        let coherent = coherent_rays(&b, opts.rays);
        let incoherent = incoherent_rays(&b, opts.rays, opts.seed);
        let mut backends = vec![Backend::Embree, Backend::Octree];
        if opts.brute && triangles <= BRUTE_MAX_TRIS {
            backends.push(Backend::Brute);
        }
        for backend in backends {
            let Some((build_ms, accel, memory_bytes)) = build_timed(backend, &g, opts.repetitions) else { continue };
            let keep = if backend == Backend::Brute { BRUTE_RAY_DIVISOR } else { 1 };
            let (co, inc) = (&coherent[..coherent.len() / keep], &incoherent[..incoherent.len() / keep]);
            for (threads, pool) in &pools {
                let a = accel.as_ref();
                let inf = f32::INFINITY;
                let reps = opts.repetitions;
                let row = pool.install(|| AccelBenchRow {
                    mesh: path.file_name().map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into()),
                    triangles,
                    backend: a.name().to_string(),
                    build_ms,
                    memory_bytes,
                    threads: *threads,
                    closest_coherent: rate(co, reps, |r| a.intersect(r, inf).is_some()),
                    closest_incoherent: rate(inc, reps, |r| a.intersect(r, inf).is_some()),
                    occluded_coherent: rate(co, reps, |r| a.occluded(r, inf)),
                    occluded_incoherent: rate(inc, reps, |r| a.occluded(r, inf)),
                });
                rows.push(row);
            }
        }
    }
    Ok(rows)
}

/// The rows as a Markdown table.
pub fn format_markdown(rows: &[AccelBenchRow]) -> String {
    let mut s = String::from(
        "| mesh | triangles | backend | build (ms) | memory (MiB) | threads | closest coherent | closest incoherent \
         | occluded coherent | occluded incoherent |\n|---|---:|---|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for r in rows {
        let mem = r.memory_bytes.map_or_else(|| "-".to_string(), |m| format!("{:.2}", m as f64 / (1 << 20) as f64));
        s += &format!(
            "| {} | {} | {} | {:.1} | {} | {} | {:.2} | {:.2} | {:.2} | {:.2} |\n",
            r.mesh,
            r.triangles,
            r.backend,
            r.build_ms,
            mem,
            r.threads,
            r.closest_coherent,
            r.closest_incoherent,
            r.occluded_coherent,
            r.occluded_incoherent
        );
    }
    s += "\nMrays/s, median of the repetitions after a warm-up; occlusion rays have t_max = infinity. ";
    s += &super::embree_note();
    s.push('\n');
    s
}
