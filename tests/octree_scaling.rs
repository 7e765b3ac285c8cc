//! The octree is a real accelerator: the work per ray (counted, not timed) grows far slower than the
//! triangle count from suzanne (968) through the bunny (3,674) to the dragon (202,520).

mod common;

use caustic::accel::{Accel, Octree};
use caustic::geometry::Ray;
use rayon::prelude::*;

/// Rays that hit the mesh, per mesh.
const RAYS: usize = 20_000;

struct Work {
    tris: usize,
    prims: f64,
    nodes: f64,
}

fn measure(name: &str, seed: u64) -> Work {
    let g = common::mesh_geometry(name);
    let tris = g.prim_count();
    let octree = Octree::new(&g);
    let b = g.bounds();
    let mut rays: Vec<Ray> = Vec::new();
    let mut s = seed;
    while rays.len() < RAYS {
        let batch = common::incoherent_rays(&b, RAYS, s);
        s += 1;
        rays.extend(batch.into_iter().filter(|r| octree.intersect(r, f32::INFINITY).is_some()));
    }
    rays.truncate(RAYS);
    let (nodes, prims) = rays
        .par_iter()
        .map(|r| octree.traversal_stats(r, f32::INFINITY))
        .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
    let w = Work { tris, prims: prims as f64 / RAYS as f64, nodes: nodes as f64 / RAYS as f64 };
    println!(
        "{name:12} {tris:>7} triangles: {} nodes, {} refs ({:.2} per triangle), depth {}, {:.1} KiB; \
         per hitting ray {:.1} primitives tested ({:.4}% of n), {:.1} nodes visited",
        octree.node_count(),
        octree.ref_count(),
        octree.ref_count() as f64 / tris as f64,
        octree.depth(),
        octree.memory_bytes() as f64 / 1024.0,
        w.prims,
        100.0 * w.prims / tris as f64,
        w.nodes
    );
    w
}

/// Exponent `k` of `work ~ n^k` between two meshes.
fn slope(a: f64, b: f64, na: usize, nb: usize) -> f64 {
    (b / a).ln() / (nb as f64 / na as f64).ln()
}

#[test]
fn work_per_ray_is_sublinear() {
    let s = measure("suzanne.obj", 1);
    let b = measure("bunny.obj", 2);
    let d = measure("dragon.obj", 3);
    let prim_slope = slope(s.prims, d.prims, s.tris, d.tris);
    let node_slope = slope(s.nodes, d.nodes, s.tris, d.tris);
    println!("growth exponent suzanne -> dragon: primitives tested n^{prim_slope:.3}, nodes visited n^{node_slope:.3}");
    assert!(d.prims < 0.005 * d.tris as f64, "dragon: {} primitives per ray", d.prims);
    assert!(b.prims < 0.05 * b.tris as f64, "bunny: {} primitives per ray", b.prims);
    // A linear scan has exponent 1 and a uniform grid over a surface about 0.5; a hierarchy far less.
    assert!(prim_slope < 0.25, "primitives tested grow like n^{prim_slope}");
    assert!(node_slope < 0.35, "nodes visited grow like n^{node_slope}");
}
