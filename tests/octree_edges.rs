//! Octree corner cases, each checked against brute force: invalid rays, empty and flat scenes, degenerate
//! and piled-up triangles, a hit found beyond the current cell, and a build independent of the thread count.

mod common;

use caustic::accel::{Accel, BruteForce, Octree};
use caustic::geometry::{Geometry, Quad, Ray, Shape, Sphere, TriangleMesh};
use common::{compare_closest, compare_occluded, Verdict};
use glam::Vec3;

fn mesh(tris: &[[Vec3; 3]]) -> Shape {
    let positions = tris.iter().flatten().copied().collect();
    let indices = (0..tris.len() as u32).map(|i| [3 * i, 3 * i + 1, 3 * i + 2]).collect();
    Shape::Mesh(TriangleMesh { positions, indices, normals: None, uvs: None })
}

/// The octree and brute force agree on `n` incoherent rays and as many camera rays.
fn agrees_with_brute(g: &Geometry, n: usize, seed: u64) {
    let (o, b) = (Octree::new(g), BruteForce::new(g));
    let bounds = g.bounds();
    let rays = common::incoherent_rays(&bounds, n, seed).into_iter().chain(common::camera_rays(&bounds, n, seed + 1));
    for ray in rays {
        let (ho, hb) = (o.intersect(&ray, f32::INFINITY), b.intersect(&ray, f32::INFINITY));
        assert_ne!(compare_closest(g, &ray, f32::INFINITY, ho, hb), Verdict::Disagree, "{ray:?}: {ho:?} vs {hb:?}");
        let (oo, ob) = (o.occluded(&ray, f32::INFINITY), b.occluded(&ray, f32::INFINITY));
        let v = compare_occluded(g, &ray, f32::INFINITY, (&o, oo), (&b, ob));
        assert_ne!(v, Verdict::Disagree, "{ray:?}: occluded {oo} vs {ob}");
    }
}

#[test]
fn invalid_rays_never_hit() {
    let g = common::spheres_and_quads(1);
    let o = Octree::new(&g);
    let (nan, inf) = (Vec3::splat(f32::NAN), Vec3::splat(f32::INFINITY));
    let rays = [
        Ray::new(nan, Vec3::X),
        Ray::new(Vec3::ZERO, nan),
        Ray::new(inf, -Vec3::X),
        Ray::new(Vec3::ZERO, inf),
        Ray::new(Vec3::ZERO, Vec3::ZERO),
        Ray::new(Vec3::new(0.0, f32::NAN, 0.0), Vec3::Y),
    ];
    for r in rays {
        assert_eq!(o.intersect(&r, f32::INFINITY), None, "{r:?}");
        assert!(!o.occluded(&r, f32::INFINITY), "{r:?}");
    }
    // A valid ray that would hit the enclosing sphere, with an unusable t_max.
    let r = Ray::new(Vec3::ZERO, Vec3::X);
    assert!(o.intersect(&r, f32::INFINITY).is_some());
    for t in [0.0, -1.0, f32::NAN, f32::NEG_INFINITY] {
        assert_eq!(o.intersect(&r, t), None);
        assert!(!o.occluded(&r, t));
    }
}

#[test]
fn empty_and_single_primitive_scenes() {
    let o = Octree::new(&Geometry::default());
    assert_eq!(o.intersect(&Ray::new(Vec3::ZERO, Vec3::X), f32::INFINITY), None);
    assert_eq!(o.node_count(), 0);
    let g = Geometry::new(vec![Shape::Sphere(Sphere { center: Vec3::new(1e4, 0.0, 0.0), radius: 1e-3 })]);
    let h = Octree::new(&g).intersect(&Ray::new(Vec3::ZERO, Vec3::X), f32::INFINITY);
    assert!(h.is_some_and(|h| (h.t - (1e4 - 1e-3)).abs() < 1e-2), "{h:?}");
}

#[test]
fn flat_scene_of_quads() {
    // Every quad lies in the plane z = 0, so the scene box has no thickness.
    let shapes = (0..64)
        .map(|i| {
            let origin = Vec3::new((i % 8) as f32, (i / 8) as f32, 0.0);
            Shape::Quad(Quad { origin, edge_u: Vec3::X * 0.9, edge_v: Vec3::Y * 0.9 })
        })
        .collect();
    agrees_with_brute(&Geometry::new(shapes), 20_000, 10);
}

#[test]
fn degenerate_and_duplicate_triangles() {
    let (a, b, c) = (Vec3::ZERO, Vec3::X, Vec3::Y);
    let mut tris = vec![[a, a, a], [a, b, b], [a, b, 2.0 * b], [b, c, a]];
    tris.extend((0..20).map(|i| [a, b, c].map(|p| p + Vec3::Z * (i as f32 * 0.05))));
    tris.extend((0..20).map(|_| [a, b, c]));
    let g = Geometry::new(vec![mesh(&tris)]);
    agrees_with_brute(&g, 20_000, 20);
    let o = Octree::new(&g);
    for r in common::incoherent_rays(&g.bounds(), 20_000, 21) {
        if let Some(h) = o.intersect(&r, f32::INFINITY) {
            assert!(h.prim >= 3 && h.t.is_finite() && h.u.is_finite() && h.v.is_finite(), "{h:?}");
        }
    }
}

#[test]
fn fan_around_one_vertex_terminates() {
    // 200 triangles share the vertex at the origin, so no split ever separates them all.
    let tris: Vec<[Vec3; 3]> = (0..200)
        .map(|i| {
            let (a0, a1) = (i as f32 * 0.0314, (i + 1) as f32 * 0.0314);
            [Vec3::ZERO, Vec3::new(a0.cos(), a0.sin(), 0.1), Vec3::new(a1.cos(), a1.sin(), -0.1)]
        })
        .collect();
    let g = Geometry::new(vec![mesh(&tris)]);
    let o = Octree::new(&g);
    assert!(o.depth() <= 16 && o.ref_count() < 200 * 200, "depth {} refs {}", o.depth(), o.ref_count());
    agrees_with_brute(&g, 20_000, 30);
}

#[test]
fn hits_beyond_the_current_cell_do_not_end_traversal() {
    // Long slivers cross many cells, so the first leaf a ray visits often yields a hit far beyond it while
    // a small triangle in a later cell is nearer.
    let mut r = common::rng(60);
    let mut tris = Vec::new();
    for _ in 0..100 {
        let (a, b) = (common::random_dir(&mut r) * 3.0, common::random_dir(&mut r) * 3.0);
        tris.push([a, b, b + common::random_dir(&mut r) * 0.2]);
    }
    for _ in 0..400 {
        let p = common::random_dir(&mut r) * 2.0;
        tris.push([p, p + common::random_dir(&mut r) * 0.2, p + common::random_dir(&mut r) * 0.2]);
    }
    let g = Geometry::new(vec![mesh(&tris)]);
    assert!(Octree::new(&g).depth() >= 2);
    agrees_with_brute(&g, 50_000, 61);
}

#[test]
fn build_does_not_depend_on_thread_count() {
    let g = common::mesh_geometry("bunny.obj");
    let pool = |n| rayon::ThreadPoolBuilder::new().num_threads(n).build().expect("thread pool");
    let one = pool(1).install(|| Octree::new(&g));
    let two = pool(2).install(|| Octree::new(&g));
    assert_eq!((one.node_count(), one.ref_count(), one.depth()), (two.node_count(), two.ref_count(), two.depth()));
    for r in common::incoherent_rays(&g.bounds(), 5_000, 50) {
        assert_eq!(one.traversal_stats(&r, f32::INFINITY), two.traversal_stats(&r, f32::INFINITY));
        assert_eq!(one.intersect(&r, f32::INFINITY), two.intersect(&r, f32::INFINITY));
    }
}
