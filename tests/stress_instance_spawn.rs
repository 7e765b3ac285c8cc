//! pbrt-v4's re-intersection test through instances: rays spawned from a point on an instanced triangle,
//! quad or sphere never hit that surface again, on every backend, for groups placed by random affine maps
//! (rotations, non-uniform and mirroring scales up to 1:8, translations log-uniform in [1e-3, 1e4]). This
//! checks the world-space error bounds of instanced surface points (`Instance::point_to_world`), which must
//! also cover the rounding of carrying the spawned ray back into the group's space.

mod common;

use caustic::accel::{Accel, Backend};
use caustic::geometry::{Geometry, Group, Hit, Instance, Quad, Ray, Shape, Sphere, SurfacePoint, TriangleMesh};
use common::stress::{log_point, log_uniform};
use common::{backends, random_dir, rng, OneShapeScenes};
use glam::{DMat4, DVec3};
use rand::Rng;
use rand_pcg::Pcg64;

const PRIMS: usize = 300;
const RAYS: usize = 300;

/// A random affine map: rotation, scales log-uniform in [1/8, 8] within a factor 8 of each other (one
/// axis mirrored half the time), translation log-uniform in [1e-3, 1e4].
fn random_map(r: &mut Pcg64) -> DMat4 {
    let base = log_uniform(r, 0.35, 2.8).abs() as f64;
    let mut s =
        DVec3::new(base, base * log_uniform(r, 0.35, 2.8).abs() as f64, base * log_uniform(r, 0.35, 2.8).abs() as f64);
    if r.random::<bool>() {
        s.x = -s.x;
    }
    let angle = r.random_range(0.0..std::f64::consts::TAU);
    let t = log_point(r, 1e-3, 1e4).as_dvec3();
    DMat4::from_translation(t) * DMat4::from_axis_angle(random_dir(r).as_dvec3(), angle) * DMat4::from_scale(s)
}

/// One shape in a group placed once by a random map.
fn placed(shape: Shape, r: &mut Pcg64) -> Geometry {
    let instance = Instance::new(0, &random_map(r)).expect("invertible");
    Geometry {
        shapes: vec![shape],
        groups: vec![Group { shapes: vec![0] }],
        instances: vec![instance],
        ..Geometry::new(Vec::new())
    }
}

/// A random triangle, quad or sphere of size log-uniform in [1e-3, 1e3] near the group's origin.
fn random_shape(r: &mut Pcg64, kind: usize) -> Shape {
    let size = log_uniform(r, 1e-3, 1e3).abs();
    let c = random_dir(r) * size * r.random::<f32>();
    let v = |r: &mut Pcg64| c + random_dir(r) * size;
    match kind {
        0 => Shape::Mesh(TriangleMesh {
            positions: vec![v(r), v(r), v(r)],
            indices: vec![[0, 1, 2]],
            normals: None,
            uvs: None,
        }),
        1 => Shape::Quad(Quad { origin: v(r), edge_u: random_dir(r) * size, edge_v: random_dir(r) * size }),
        _ => Shape::Sphere(Sphere { center: c, radius: size }),
    }
}

/// Shoots at the world image of a random point of the shape and rebuilds the surface point.
fn aim(accel: &dyn Accel, g: &Geometry, r: &mut Pcg64) -> Option<(SurfacePoint, Hit)> {
    let local = match &g.shapes[0] {
        Shape::Mesh(m) => {
            let [p0, p1, p2] = m.triangle(0);
            let (b1, b2) = (r.random::<f32>(), r.random::<f32>());
            let (b1, b2) = if b1 + b2 > 1.0 { (1.0 - b1, 1.0 - b2) } else { (b1, b2) };
            (1.0 - b1 - b2) * p0 + b1 * p1 + b2 * p2
        }
        Shape::Quad(q) => q.origin + r.random::<f32>() * q.edge_u + r.random::<f32>() * q.edge_v,
        Shape::Sphere(s) => s.center + random_dir(r) * s.radius,
    };
    let target = g.instances[0].to_world.transform_point3(local);
    let size = g.bounds().extent().length();
    let o = target + random_dir(r) * size * log_uniform(r, 1e-1, 1e2).abs();
    let ray = Ray::new(o, target - o);
    let hit = accel.intersect(&ray, f32::INFINITY)?;
    Some((g.surface_point(&ray, &hit), hit))
}

/// Spawned rays that hit their own surface again, of `PRIMS` placed shapes of `kind` on `backend`
/// (spheres only outwards, where no hit is possible).
fn rehits(backend: Backend, b: &OneShapeScenes, kind: usize, seed: u64) -> (usize, usize, usize, Vec<String>) {
    let mut r = rng(seed);
    let (mut prims, mut rays, mut bad, mut failures, mut attempts) = (0, 0, 0, Vec::new(), 0);
    while prims < PRIMS && attempts < 20 * PRIMS {
        attempts += 1;
        let g = placed(random_shape(&mut r, kind), &mut r);
        let degenerate = match &g.shapes[0] {
            Shape::Mesh(m) => {
                let [a, b, c] = m.triangle(0);
                caustic::geometry::triangle_condition(a, b, c) > 1e3
            }
            Shape::Quad(q) => q.normal().length() < 1e-3 * q.edge_u.length() * q.edge_v.length(),
            Shape::Sphere(_) => false,
        };
        if degenerate {
            continue;
        }
        let accel = b.build(backend, &g);
        let Some((sp, hit)) = aim(accel.as_ref(), &g, &mut r) else { continue };
        assert_eq!(hit.instance, 0, "{backend}: the hit reports its instance");
        prims += 1;
        for _ in 0..RAYS {
            let d = random_dir(&mut r);
            if kind == 2 && d.dot(sp.ng) <= 0.0 {
                continue;
            }
            rays += 1;
            let ray = sp.spawn(d);
            if let Some(h) = accel.intersect(&ray, f32::INFINITY) {
                bad += 1;
                if failures.len() < 5 {
                    failures
                        .push(format!("{:?} of {:?} from {sp:?} along {d}: t={}", g.shapes[0], g.instances[0], h.t));
                }
            }
        }
    }
    (prims, rays, bad, failures)
}

#[test]
fn spawned_rays_never_rehit_instanced_surfaces() {
    let b = OneShapeScenes::new();
    let mut failed = Vec::new();
    for backend in backends() {
        for (kind, name) in ["triangles", "quads", "spheres"].into_iter().enumerate() {
            let (prims, rays, bad, failures) = rehits(backend, &b, kind, 70 + kind as u64);
            println!("{backend} {name}: {prims} placed shapes, {rays} spawned rays, {bad} re-hits");
            assert!(prims == PRIMS && rays > PRIMS * RAYS / 3, "{backend} {name}: {prims} shapes, {rays} rays");
            failed.extend(failures.into_iter().map(|f| format!("{backend} {name}: {f}")));
        }
    }
    assert!(failed.is_empty(), "re-hits:\n{}", failed.join("\n"));
}
