//! Shared helpers for the accelerator tests: the real meshes, a sphere-and-quad scene, seeded ray sets,
//! and the rule that decides whether two backends agree on a ray.
#![allow(dead_code)]

use caustic::accel::Accel;
use caustic::geometry::intersect::relative_edge_distance;
use caustic::geometry::{Aabb, Frame, Geometry, Hit, Quad, Ray, Shape, Sphere, TriangleMesh};
use caustic::sampling::square_to_uniform_sphere;
use glam::{Vec2, Vec3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// Relative tolerance on t.
pub const T_TOL: f32 = 1e-4;
/// Hits closer than this (relative to the longest triangle edge) to an edge may differ between backends.
pub const EDGE_TOL: f32 = 1e-4;
/// Sphere hits with |cos| between ray and normal below this are grazing.
pub const GRAZE_TOL: f32 = 1e-2;

/// A seeded generator.
pub fn rng(seed: u64) -> Pcg64 {
    Pcg64::seed_from_u64(seed)
}

/// Loads `scenes/meshes/NAME` as one triangulated mesh.
pub fn load_mesh(name: &str) -> TriangleMesh {
    let path = format!("{}/scenes/meshes/{name}", env!("CARGO_MANIFEST_DIR"));
    let opts = tobj::LoadOptions { triangulate: true, single_index: true, ..Default::default() };
    let (models, _) = tobj::load_obj(&path, &opts).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut mesh = TriangleMesh::default();
    for m in models {
        let base = mesh.positions.len() as u32;
        mesh.positions.extend(m.mesh.positions.chunks_exact(3).map(|p| Vec3::new(p[0], p[1], p[2])));
        mesh.indices.extend(m.mesh.indices.chunks_exact(3).map(|t| [base + t[0], base + t[1], base + t[2]]));
    }
    mesh
}

/// A geometry holding one mesh from `scenes/meshes/`.
pub fn mesh_geometry(name: &str) -> Geometry {
    Geometry { shapes: vec![Shape::Mesh(load_mesh(name))] }
}

/// Random spheres (one tiny, one enclosing everything) and random quads (one large floor).
pub fn spheres_and_quads(seed: u64) -> Geometry {
    let mut r = rng(seed);
    let mut shapes = Vec::new();
    let v = |r: &mut Pcg64, s: f32| Vec3::new(r.random_range(-s..s), r.random_range(-s..s), r.random_range(-s..s));
    for _ in 0..40 {
        let center = v(&mut r, 5.0);
        shapes.push(Shape::Sphere(Sphere { center, radius: r.random_range(0.1..1.5) }));
    }
    for _ in 0..30 {
        let origin = v(&mut r, 5.0);
        let (edge_u, edge_v) = (v(&mut r, 2.0), v(&mut r, 2.0));
        shapes.push(Shape::Quad(Quad { origin, edge_u, edge_v }));
    }
    shapes.push(Shape::Sphere(Sphere { center: Vec3::new(0.3, 0.2, -0.1), radius: 1e-3 }));
    shapes.push(Shape::Quad(Quad {
        origin: Vec3::new(-15.0, -6.0, -15.0),
        edge_u: Vec3::Z * 30.0,
        edge_v: Vec3::X * 30.0,
    }));
    shapes.push(Shape::Sphere(Sphere { center: Vec3::ZERO, radius: 20.0 }));
    Geometry { shapes }
}

/// Uniform random direction.
pub fn random_dir(r: &mut Pcg64) -> Vec3 {
    square_to_uniform_sphere(Vec2::new(r.random(), r.random()))
}

/// Random point in `b` grown by half its size on every side.
pub fn random_point_around(r: &mut Pcg64, b: &Aabb) -> Vec3 {
    let lo = b.min - 0.5 * b.extent();
    let u = Vec3::new(r.random(), r.random(), r.random());
    lo + u * 2.0 * b.extent()
}

/// Incoherent rays: random origins around `b`, random directions.
pub fn incoherent_rays(b: &Aabb, n: usize, seed: u64) -> Vec<Ray> {
    let mut r = rng(seed);
    (0..n).map(|_| Ray::new(random_point_around(&mut r, b), random_dir(&mut r))).collect()
}

/// Coherent rays: pinhole cameras of 128x128 pixels on a sphere around `b`, each looking at its centre.
pub fn camera_rays(b: &Aabb, n: usize, seed: u64) -> Vec<Ray> {
    const RES: usize = 128;
    let mut r = rng(seed);
    let radius = 0.5 * b.extent().length();
    let mut rays = Vec::with_capacity(n);
    while rays.len() < n {
        let forward = random_dir(&mut r);
        let eye = b.center() - forward * radius * r.random_range(1.5..3.0);
        let dist = (b.center() - eye).length();
        let tan_half = 1.1 * radius / dist;
        let f = Frame::from_normal(forward);
        for j in 0..RES {
            for i in 0..RES {
                let x = ((i as f32 + 0.5) / RES as f32 * 2.0 - 1.0) * tan_half;
                let y = ((j as f32 + 0.5) / RES as f32 * 2.0 - 1.0) * tan_half;
                rays.push(Ray::new(eye, (forward + x * f.s + y * f.t).normalize()));
            }
        }
    }
    rays.truncate(n);
    rays
}

/// Geometric normal (unit) of a hit.
pub fn geometric_normal(g: &Geometry, ray: &Ray, h: &Hit) -> Vec3 {
    match &g.shapes[h.shape as usize] {
        Shape::Mesh(m) => {
            let [a, b, c] = m.triangle(h.prim);
            (b - a).cross(c - a).normalize_or_zero()
        }
        Shape::Sphere(s) => (ray.at(h.t) - s.center).normalize_or_zero(),
        Shape::Quad(q) => q.normal().normalize_or_zero(),
    }
}

/// Rays leaving surfaces: a first ray's hit (found by `accel`) continued in a random direction, the origin
/// moved off the surface by `offset` along the geometric normal, on the side the new ray leaves.
pub fn surface_rays(g: &Geometry, accel: &dyn Accel, b: &Aabb, n: usize, seed: u64) -> Vec<Ray> {
    let mut r = rng(seed);
    let offset = 1e-5 * b.extent().max_element();
    let mut rays = Vec::with_capacity(n);
    while rays.len() < n {
        let first = Ray::new(random_point_around(&mut r, b), random_dir(&mut r));
        let Some(h) = accel.intersect(&first, f32::INFINITY) else { continue };
        let normal = geometric_normal(g, &first, &h);
        let d = random_dir(&mut r);
        let side = if d.dot(normal) >= 0.0 { 1.0 } else { -1.0 };
        rays.push(Ray::new(first.at(h.t) + side * offset * normal, d));
    }
    rays
}

/// True when `h` lies so close to an edge (or grazes a sphere) that backends may legitimately differ.
pub fn near_edge(g: &Geometry, ray: &Ray, h: &Hit) -> bool {
    let p = ray.at(h.t);
    match &g.shapes[h.shape as usize] {
        Shape::Mesh(m) => {
            let [a, b, c] = m.triangle(h.prim);
            relative_edge_distance(p, a, b, c) < EDGE_TOL
        }
        Shape::Sphere(s) => (p - s.center).normalize_or_zero().dot(ray.d.normalize()).abs() < GRAZE_TOL,
        Shape::Quad(_) => h.u.min(1.0 - h.u).min(h.v).min(1.0 - h.v) < EDGE_TOL,
    }
}

/// How two backends compared on one query.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Same answer.
    Agree,
    /// Different, but on an edge or a grazing sphere.
    Excused,
    /// A real disagreement.
    Disagree,
}

/// True when two ray parameters agree: relative `T_TOL`, or within the rounding of the hit point's
/// coordinates (a few f32 ulps of `|p|`), which bounds how well any backend can place a hit near the origin.
pub fn t_agrees(ray: &Ray, ta: f32, tb: f32) -> bool {
    let p = ray.o.abs().max(ray.at(ta).abs()).max_element();
    (ta - tb).abs() <= T_TOL * ta.max(tb) + 16.0 * f32::EPSILON * p / ray.d.length()
}

/// True when `b`'s primitive, tested alone with the shared routine, is hit at `a`'s distance: a tie between
/// coincident primitives (the dragon has duplicated faces), where either answer is the closest hit.
fn is_tie(g: &Geometry, ray: &Ray, a: &Hit, b: &Hit) -> bool {
    let shape = &g.shapes[b.shape as usize];
    let reach = a.t.max(b.t) * (1.0 + 2.0 * T_TOL) + f32::MIN_POSITIVE;
    let hit = |s: &Shape, prim| match s {
        Shape::Mesh(m) => {
            let [p0, p1, p2] = m.triangle(prim);
            caustic::geometry::intersect::ray_triangle(ray, p0, p1, p2, reach).map(|h| h.t)
        }
        Shape::Sphere(sp) => caustic::geometry::intersect::ray_sphere(ray, sp, reach).map(|h| h.t),
        Shape::Quad(q) => caustic::geometry::intersect::ray_quad(ray, q, reach).map(|h| h.t),
    };
    let other = &g.shapes[a.shape as usize];
    matches!(hit(shape, b.prim), Some(t) if t_agrees(ray, a.t, t))
        && matches!(hit(other, a.prim), Some(t) if t_agrees(ray, b.t, t))
}

/// Compares two closest hits of the same ray.
pub fn compare_closest(g: &Geometry, ray: &Ray, a: Option<Hit>, b: Option<Hit>) -> Verdict {
    match (a, b) {
        (None, None) => Verdict::Agree,
        (Some(x), Some(y)) if x.shape == y.shape && x.prim == y.prim && t_agrees(ray, x.t, y.t) => Verdict::Agree,
        (Some(x), Some(y)) if t_agrees(ray, x.t, y.t) && is_tie(g, ray, &x, &y) => Verdict::Agree,
        _ if a.iter().chain(b.iter()).any(|h| near_edge(g, ray, h)) => Verdict::Excused,
        _ => Verdict::Disagree,
    }
}

/// Compares the occlusion answers `oa` of `a` and `ob` of `b`; a mismatch is excused when the hit
/// responsible is on an edge or at `t_max` itself.
pub fn compare_occluded(
    g: &Geometry,
    ray: &Ray,
    t_max: f32,
    (a, oa): (&dyn Accel, bool),
    (b, ob): (&dyn Accel, bool),
) -> Verdict {
    if oa == ob {
        return Verdict::Agree;
    }
    let hits = [a.intersect(ray, t_max), b.intersect(ray, t_max)];
    let excused = hits.iter().flatten().any(|h| near_edge(g, ray, h) || h.t > t_max * (1.0 - T_TOL));
    if excused {
        Verdict::Excused
    } else {
        Verdict::Disagree
    }
}
