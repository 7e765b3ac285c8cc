//! The one support module of the integration tests, split by job:
//!
//! - this file: the backends of this build, seeded generators, rendering a description in memory (through
//!   the same pipeline as `caustic render`) and comparing images statistically;
//! - [`accel`] (re-exported here): meshes, geometry sets, ray sets and the rule for "two backends agree";
//! - [`instancing`]: shape groups placed by random affine maps, and the same shapes flattened into world space;
//! - [`stress`]: log-uniform numbers and points, random rigid motions and scene scaling;
//! - [`chi2`]: the chi-square test of a direction sampler against its pdf;
//! - [`polygon`]: the irradiance from a uniform polygon in closed form (Lambert's formula);
//! - [`stats`]: renders in independent batches, Student's and Welch's t, and comparisons of two renders;
//! - [`farm`]: running `caustic` and the farm scripts with deadlines, and a local Ray cluster;
//! - [`sockets`]: the listening sockets of a process tree, from `/proc`.
#![allow(dead_code)]

/// Meshes, geometry sets, ray sets and the agreement rule of the accelerator tests.
pub mod accel;
/// Chi-square test of direction samplers.
pub mod chi2;
/// Commands with deadlines and a local Ray cluster, for the farm tests.
pub mod farm;
/// Instanced geometry and its flattened twin.
pub mod instancing;
/// Lambert's irradiance from a polygon.
pub mod polygon;
/// The listening sockets of processes, for the farm's loopback test.
pub mod sockets;
/// Batched renders and the t-tests that measure their noise.
pub mod stats;
/// Log-uniform, rigid-motion and scaling helpers of the stress tests.
pub mod stress;
/// Everything of [`accel`], reachable as `common::NAME`.
#[allow(unused_imports)]
pub use accel::*;

use caustic::accel::Backend;
use caustic::film::Film;
use caustic::pipeline::{self, RenderSettings, Rendered};
use caustic::scene::desc::SceneDesc;
use rand::SeedableRng;
use rand_pcg::Pcg64;

/// Every backend this build has: brute force, the octree and (with the `embree` feature) Embree; or, when
/// `CAUSTIC_TEST_BACKENDS` is set (a comma list), those it names, each of which this build must have.
/// `scripts/test` sets it to `embree` on the two Embree builds and leaves the octree and brute force to the
/// build without Embree, so that each backend's cases run once per build that has it.
pub fn backends() -> Vec<Backend> {
    let mut b = vec![Backend::Brute, Backend::Octree];
    if cfg!(embree) {
        b.push(Backend::Embree);
    }
    if let Some(list) = std::env::var_os("CAUSTIC_TEST_BACKENDS") {
        let list = list.to_str().expect("CAUSTIC_TEST_BACKENDS is UTF-8");
        let chosen: Vec<Backend> =
            list.split(',').map(|s| s.trim().parse().expect("CAUSTIC_TEST_BACKENDS names backends")).collect();
        assert!(chosen.iter().all(|c| b.contains(c)), "CAUSTIC_TEST_BACKENDS={list}: not all in this build");
        b.retain(|x| chosen.contains(x));
    }
    b
}

/// The `--backend` name of this build's own default: Embree where the build has it, the octree otherwise (a
/// build without Embree refuses the binary's default, `embree`).
pub fn cli_backend() -> &'static str {
    if cfg!(embree) {
        "embree"
    } else {
        "octree"
    }
}

/// A seeded generator.
pub fn rng(seed: u64) -> Pcg64 {
    Pcg64::seed_from_u64(seed)
}

/// Renders `desc` through the library's pipeline with `settings`.
pub fn render_with(desc: &SceneDesc, settings: &RenderSettings) -> Rendered {
    pipeline::render(desc, settings, None).expect("the scene renders")
}

/// Renders samples `[first, first + spp)` with `threads` worker threads.
pub fn render_range(desc: &SceneDesc, backend: Backend, first: u32, spp: u32, seed: u64, threads: usize) -> Film {
    let mut desc = desc.clone();
    desc.camera.seed = seed;
    let settings = RenderSettings::on(backend).samples(first, spp).threads(threads);
    render_with(&desc, &settings).film
}

/// Asserts that the image of `spp` samples of seed `seed` is the same to the bit (every pixel's mean and
/// variance) on 1 and 2 threads and as the ranges `[0, split)` and `[split, spp)` merged; returns it.
pub fn assert_image_is_a_function_of_the_seed(
    desc: &SceneDesc,
    backend: Backend,
    spp: u32,
    split: u32,
    seed: u64,
) -> Film {
    let one = render_range(desc, backend, 0, spp, seed, 1);
    let two = render_range(desc, backend, 0, spp, seed, 2);
    let mut merged = render_range(desc, backend, 0, split, seed, 2);
    merged.merge(&render_range(desc, backend, split, spp - split, seed, 1));
    for y in 0..one.height {
        for x in 0..one.width {
            let bits =
                |f: &Film| (f.mean(x, y).to_array().map(f32::to_bits), f.variance(x, y).to_array().map(f32::to_bits));
            assert_eq!(bits(&one), bits(&two), "1 and 2 threads differ at ({x}, {y})");
            assert_eq!(bits(&one), bits(&merged), "two ranges merged differ at ({x}, {y})");
        }
    }
    one
}

/// Renders `spp` samples with the default thread count.
pub fn render_desc(desc: &SceneDesc, backend: Backend, spp: u32, seed: u64) -> Film {
    render_range(desc, backend, 0, spp, seed, rayon::current_num_threads())
}

/// The library's complementary error function, which [`z_test`] uses.
pub use caustic::special::erfc;

/// Result of a per-pixel Z-test between two independent renders.
#[derive(Debug)]
pub struct ZTest {
    /// Smallest two-sided p-value over all pixel channels.
    pub min_p: f64,
    /// Number of pixel channels tested.
    pub tests: usize,
    /// Pixel channels rejected at the Sidak-corrected level.
    pub rejected: usize,
}

/// Mitsuba's image regression: a per-pixel, per-channel two-sample Z-test of the means of `a` and `b`,
/// using each film's own variance estimate, with a Sidak correction for the number of tests.
pub fn z_test(a: &Film, b: &Film, alpha: f64) -> ZTest {
    assert_eq!((a.width, a.height), (b.width, b.height));
    let mut min_p = 1.0f64;
    let mut tests = 0;
    let mut ps = Vec::new();
    for y in 0..a.height {
        for x in 0..a.width {
            let (ma, mb) = (a.mean(x, y), b.mean(x, y));
            let (va, vb) = (a.variance(x, y), b.variance(x, y));
            for c in 0..3 {
                let var = va[c] as f64 / a.spp as f64 + vb[c] as f64 / b.spp as f64;
                let diff = (ma[c] - mb[c]) as f64;
                if var <= 0.0 {
                    // Both estimates are noise-free here: they must agree to float precision.
                    let p = if diff.abs() <= 1e-5 * (ma[c].abs() as f64 + 1e-6) { 1.0 } else { 0.0 };
                    ps.push(p);
                } else {
                    ps.push(erfc(diff.abs() / (2.0 * var).sqrt()));
                }
                tests += 1;
            }
        }
    }
    let level = stats::sidak(alpha, tests);
    let mut rejected = 0;
    for p in ps {
        min_p = min_p.min(p);
        if p < level {
            rejected += 1;
        }
    }
    ZTest { min_p, tests, rejected }
}

/// The integrators that sample lights, with their defaults: `path`, Mitsuba's `direct` with one emitter and
/// one BSDF sample, and the five-term split.
pub fn light_integrators() -> [caustic::scene::desc::IntegratorDesc; 3] {
    use caustic::integrator::{DirectLighting, FiveTermDesc, PathParams};
    use caustic::scene::desc::IntegratorDesc;
    [
        IntegratorDesc::new(PathParams::default()),
        IntegratorDesc::new(DirectLighting::default()),
        IntegratorDesc::new(FiveTermDesc::default()),
    ]
}

/// Mean of the beauty image over all pixels.
pub fn image_mean(f: &Film) -> glam::Vec3 {
    let mut s = glam::DVec3::ZERO;
    for y in 0..f.height {
        for x in 0..f.width {
            s += f.mean(x, y).as_dvec3();
        }
    }
    (s / (f.width * f.height) as f64).as_vec3()
}

/// The room of `tests/scenes/` (`include/room.xml`) seen by a 40x30 perspective camera, with `body` (shapes)
/// and `integrator` (an `<integrator>` element) added; `name` places the scene file in `tests/scenes/` for
/// its relative paths and messages.
pub fn room_scene(body: &str, integrator: &str, name: &str) -> SceneDesc {
    let xml = format!(
        r#"<scene version="3.0.0">
    <path value="include"/>
    <sensor type="perspective">
        <float name="fov" value="39.3"/>
        <transform name="to_world"><lookat origin="0, 0, 3.9" target="0, 0, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="40"/><integer name="height" value="30"/><rfilter type="box"/></film>
    </sensor>
    <include filename="room.xml"/>
    {body}
    {integrator}
</scene>"#
    );
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenes").join(name);
    caustic::loader::load_scene_str(&xml, &path, &[]).unwrap_or_else(|e| panic!("{e}"))
}
