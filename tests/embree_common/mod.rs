//! Shared helpers of the Embree tests: a seeded test scene, random rays, and the edge test that excuses
//! rays where backends may legitimately disagree.
#![allow(dead_code)]

use caustic::accel::Accel;
use caustic::geometry::intersect::relative_edge_distance;
use caustic::geometry::{Geometry, Hit, Quad, Ray, Shape, Sphere, TriangleMesh};
use glam::Vec3;
use rand::Rng;
use rand_pcg::Pcg64;
use rayon::prelude::*;

/// Relative distance from an edge (or a sphere's silhouette) below which a disagreement is excused.
pub const EDGE_EPS: f32 = 1e-5;

/// Loads an OBJ from scenes/meshes as one triangle mesh.
pub fn load_mesh(name: &str) -> TriangleMesh {
    let path = format!("{}/scenes/meshes/{name}", env!("CARGO_MANIFEST_DIR"));
    let opts = tobj::LoadOptions { triangulate: true, single_index: true, ..Default::default() };
    let (models, _) = tobj::load_obj(&path, &opts).expect("test mesh loads");
    let mut mesh = TriangleMesh::default();
    for m in models {
        let base = mesh.positions.len() as u32;
        mesh.positions.extend(m.mesh.positions.chunks(3).map(|p| Vec3::new(p[0], p[1], p[2])));
        mesh.indices.extend(m.mesh.indices.chunks(3).map(|t| [base + t[0], base + t[1], base + t[2]]));
    }
    mesh
}

/// A uniformly random unit vector.
pub fn unit(rng: &mut Pcg64) -> Vec3 {
    let z: f32 = rng.random_range(-1.0..1.0);
    let phi: f32 = rng.random_range(0.0..std::f32::consts::TAU);
    let s = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new(s * phi.cos(), s * phi.sin(), z)
}

/// A uniformly random point of the box `[lo, hi]`.
pub fn point_in(rng: &mut Pcg64, lo: Vec3, hi: Vec3) -> Vec3 {
    Vec3::new(rng.random_range(lo.x..=hi.x), rng.random_range(lo.y..=hi.y), rng.random_range(lo.z..=hi.z))
}

/// Suzanne (968 triangles) among random spheres and quads.
pub fn mixed_scene(rng: &mut Pcg64) -> Geometry {
    let mut shapes = vec![Shape::Mesh(load_mesh("suzanne.obj"))];
    for _ in 0..8 {
        let center = point_in(rng, Vec3::splat(-4.0), Vec3::splat(4.0));
        shapes.push(Shape::Sphere(Sphere { center, radius: rng.random_range(0.05..1.5) }));
    }
    for _ in 0..8 {
        let origin = point_in(rng, Vec3::splat(-4.0), Vec3::splat(4.0));
        let edge_u = unit(rng) * rng.random_range(0.2..3.0);
        let edge_v = unit(rng) * rng.random_range(0.2..3.0);
        shapes.push(Shape::Quad(Quad { origin, edge_u, edge_v }));
    }
    Geometry { shapes }
}

/// Distance of the hit point from the primitive's edges (sphere: from its silhouette), relative to its size.
pub fn edge_distance(g: &Geometry, ray: &Ray, hit: &Hit) -> f32 {
    let p = ray.at(hit.t);
    match &g.shapes[hit.shape as usize] {
        Shape::Mesh(m) => {
            let [a, b, c] = m.triangle(hit.prim);
            relative_edge_distance(p, a, b, c)
        }
        Shape::Quad(q) => {
            let c = q.corners();
            (0..4)
                .map(|i| relative_edge_distance(p, c[i], c[(i + 1) % 4], c[(i + 1) % 4]))
                .fold(f32::INFINITY, f32::min)
        }
        Shape::Sphere(s) => {
            let d = ray.d.normalize();
            let f = ray.o - s.center;
            let miss = (f - f.dot(d) * d).length();
            ((miss - s.radius) / s.radius).abs()
        }
    }
}

/// Why two closest-hit answers differ, or `None` when they agree or the difference is excused.
pub fn disagreement(g: &Geometry, ray: &Ray, a: Option<Hit>, b: Option<Hit>) -> Option<String> {
    let near_edge = |h: &Option<Hit>| h.is_some_and(|h| edge_distance(g, ray, &h) < EDGE_EPS);
    match (a, b) {
        (None, None) => None,
        (Some(x), Some(y)) => {
            let same_t = (x.t - y.t).abs() <= 1e-4 * y.t.abs().max(x.t.abs());
            let same_prim = x.shape == y.shape && x.prim == y.prim;
            if same_prim && same_t {
                let quad = matches!(g.shapes[x.shape as usize], Shape::Quad(_) | Shape::Mesh(_));
                let uv_ok = !quad || ((x.u - y.u).abs() < 1e-3 && (x.v - y.v).abs() < 1e-3);
                (!uv_ok).then(|| format!("uv differ: {x:?} vs {y:?}"))
            } else if near_edge(&a) || near_edge(&b) {
                None
            } else {
                Some(format!("hits differ: {x:?} vs {y:?}"))
            }
        }
        _ if near_edge(&a) || near_edge(&b) => None,
        _ => Some(format!("hit/miss differ: {a:?} vs {b:?}")),
    }
}

/// Compares two accelerators on `rays`, closest hit and occlusion, on all threads; returns
/// (disagreements, excused differences, hits of `b`).
pub fn compare(g: &Geometry, a: &dyn Accel, b: &dyn Accel, rays: &[(Ray, f32)]) -> (usize, usize, usize) {
    rays.par_iter()
        .map(|(ray, t_max)| {
            let (ha, hb) = (a.intersect(ray, *t_max), b.intersect(ray, *t_max));
            let d = disagreement(g, ray, ha, hb);
            let (oa, ob) = (a.occluded(ray, *t_max), b.occluded(ray, *t_max));
            let occlusion_bad = oa != ob && d.is_none() && ha.is_some() == hb.is_some();
            if let Some(msg) = &d {
                eprintln!("ray {ray:?} t_max {t_max}: {msg}");
            } else if occlusion_bad {
                eprintln!("ray {ray:?} t_max {t_max}: occluded {oa} vs {ob}");
            }
            let differs = ha.map(|h| (h.shape, h.prim)) != hb.map(|h| (h.shape, h.prim)) || oa != ob;
            let bad = d.is_some() as usize + occlusion_bad as usize;
            (bad, (differs && bad == 0) as usize, hb.is_some() as usize)
        })
        .reduce(|| (0, 0, 0), |x, y| (x.0 + y.0, x.1 + y.1, x.2 + y.2))
}

/// `n` seeded rays: half incoherent from the scene's surroundings, half aimed at points inside shapes;
/// a quarter with a finite `t_max`.
pub fn random_rays(g: &Geometry, rng: &mut Pcg64, n: usize) -> Vec<(Ray, f32)> {
    let b = g.bounds();
    let (lo, hi) = (b.min - b.extent() * 0.5, b.max + b.extent() * 0.5);
    (0..n)
        .map(|i| {
            let o = point_in(rng, lo, hi);
            let d = if i % 2 == 0 {
                unit(rng)
            } else {
                let s = &g.shapes[rng.random_range(0..g.shapes.len())];
                let sb = s.bounds();
                (point_in(rng, sb.min, sb.max) - o) * rng.random_range(0.1..3.0)
            };
            let t_max = if i % 4 == 3 { rng.random_range(0.0..2.0) } else { f32::INFINITY };
            (Ray::new(o, d), t_max)
        })
        .collect()
}
