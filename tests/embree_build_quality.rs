//! Embree's build quality is chosen from the expected rays per primitive, every quality answers like brute
//! force and renders a bit-identical image, and a sphere-less scene gets no user geometry unless one is
//! forced, which then changes no hit.
#![cfg(embree)]

mod common;

use caustic::accel::embree::EmbreeAccel;
use caustic::accel::{Accel, Backend, BruteForce, BuildHints, BuildQuality};
use caustic::geometry::{Geometry, Shape};
use caustic::pipeline::RenderSettings;
use caustic::scene::render_scene::RenderScene;
use caustic::skip::{SkipKind, SkipSet};
use common::{compare, mesh_geometry, mixed_scene, random_rays, render_with, rng};
use std::path::Path;

const QUALITIES: [BuildQuality; 3] = [BuildQuality::Low, BuildQuality::Medium, BuildQuality::High];

#[test]
fn every_build_quality_agrees_with_brute_force() {
    let mut rng = rng(0x5eed_0b1d);
    let g = mixed_scene(&mut rng);
    let brute = BruteForce::new(&g);
    let rays = random_rays(&g, &mut rng, 40_000);
    for q in QUALITIES {
        let e =
            EmbreeAccel::with_hints(&g, &BuildHints { quality: Some(q), ..Default::default() }).expect("embree builds");
        assert_eq!(e.build_quality(), q);
        let (bad, excused, hits) = compare(&g, &e, &brute, &rays);
        println!("{q}: {hits} hits, {excused} excused near edges, {bad} disagreements");
        assert!(hits > rays.len() / 5);
        assert_eq!(bad, 0, "{q}");
    }
}

#[test]
fn the_quality_follows_the_expected_rays() {
    let g = mesh_geometry("bunny.obj");
    let n = g.prim_count() as u64;
    let built = |rays: Option<u64>| {
        let hints = BuildHints { expected_rays: rays, ..Default::default() };
        EmbreeAccel::with_hints(&g, &hints).expect("embree builds").build_quality()
    };
    assert_eq!(built(None), BuildQuality::Medium);
    assert_eq!(built(Some(n)), BuildQuality::Low);
    assert_eq!(built(Some(50 * n)), BuildQuality::Medium);
    assert_eq!(built(Some(1000 * n)), BuildQuality::Medium);
    assert_eq!(built(Some(200_000 * n)), BuildQuality::High);
    // `--no-skip bvh-quality` keeps Embree's default whatever the ray count.
    let desc = caustic::builtin::cornell_box(8, 8, 1);
    let hints = BuildHints { expected_rays: Some(u64::MAX), ..Default::default() };
    let chosen = RenderScene::build_with(&desc, Backend::Embree, &hints, SkipSet::NONE).expect("scene");
    assert_eq!(chosen.accel.build_quality(), Some(BuildQuality::High));
    let forced = RenderScene::build_with(&desc, Backend::Embree, &hints, SkipSet::NONE.with(SkipKind::BvhQuality));
    assert_eq!(forced.expect("scene").accel.build_quality(), Some(BuildQuality::Medium));
}

/// Same seed on every build quality: Embree tests a triangle the same way whichever leaf of whichever BVH
/// holds it (and spheres go through the shared f64 test), so the only way the BVH can change a hit is a tie
/// between coincident triangles broken the other way (`src/skip.rs`). The scene has no coincident triangles
/// (checked below), so the three images must be bit-identical, mean and variance of every pixel: measured so
/// on Embree 3.13 and 4.4. One pixel off is a BVH that changed an answer.
#[test]
fn every_build_quality_renders_the_same_image() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/cornell_suzanne.xml");
    let defines = [("res_x", "16"), ("res_y", "12")].map(|(k, v)| (k.to_string(), v.to_string()));
    let desc = caustic::loader::load_scene(&path, &defines).expect("scene file");
    let mut triangles = std::collections::HashSet::new();
    for s in &desc.shapes {
        if let Shape::Mesh(m) = &s.shape {
            for i in 0..m.indices.len() as u32 {
                let mut key = m.triangle(i).map(|p| p.to_array().map(f32::to_bits));
                key.sort();
                assert!(triangles.insert(key), "a duplicated triangle: the scene could tie");
            }
        }
    }
    let film = |q: BuildQuality| {
        let mut d = desc.clone();
        d.camera.seed = 3;
        let settings = RenderSettings { bvh_quality: Some(q), ..RenderSettings::on(Backend::Embree).spp(256) };
        let r = render_with(&d, &settings);
        assert_eq!(r.scene.accel.build_quality(), Some(q));
        r.film
    };
    let pixels = |f: &caustic::film::Film| {
        (0..12).flat_map(|y| (0..16).map(move |x| (x, y))).map(|(x, y)| (f.mean(x, y), f.variance(x, y))).collect()
    };
    let medium: Vec<_> = pixels(&film(BuildQuality::Medium));
    assert!(medium.iter().any(|(m, _)| m.max_element() > 0.0), "a black image proves nothing");
    for q in [BuildQuality::Low, BuildQuality::High] {
        let other: Vec<_> = pixels(&film(q));
        let differing = medium.iter().zip(&other).filter(|(a, b)| a != b).count();
        assert_eq!(differing, 0, "{q}: {differing} of {} pixels differ from medium's", medium.len());
    }
}

#[test]
fn sphere_less_scenes_have_no_user_geometry_unless_forced() {
    let mut rng = rng(0x5eed_0a5e);
    let mixed = mixed_scene(&mut rng);
    let spheres = mixed.shapes.iter().filter(|s| matches!(s, Shape::Sphere(_))).count();
    assert_eq!(EmbreeAccel::new(&mixed).expect("embree").user_geometries(), spheres);
    let g = Geometry::new(mixed.shapes.into_iter().filter(|s| !matches!(s, Shape::Sphere(_))).collect());
    let plain = EmbreeAccel::new(&g).expect("embree");
    assert_eq!(plain.user_geometries(), 0);
    let forced =
        EmbreeAccel::with_hints(&g, &BuildHints { force_user_geometry: true, ..Default::default() }).expect("embree");
    assert_eq!(forced.user_geometries(), 1);
    // The forced user geometry covers the scene and changes no answer.
    let rays = random_rays(&g, &mut rng, 50_000);
    let mut hits = 0;
    for (ray, t_max) in &rays {
        let h = plain.intersect(ray, *t_max);
        assert_eq!(h, forced.intersect(ray, *t_max), "{ray:?}");
        assert_eq!(plain.occluded(ray, *t_max), forced.occluded(ray, *t_max), "{ray:?}");
        hits += h.is_some() as usize;
    }
    println!("{hits} of {} rays hit", rays.len());
    assert!(hits > rays.len() / 10);
    // The scene-level switch: the record lists the skip only when nothing was attached.
    let desc =
        caustic::loader::load_scene(&Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/cornell_cubes.xml"), &[])
            .expect("scene file");
    let built =
        |no_skip| RenderScene::build_with(&desc, Backend::Embree, &BuildHints::default(), no_skip).expect("scene");
    assert_eq!(built(SkipSet::NONE).accel.user_geometries(), Some(0));
    assert_eq!(built(SkipSet::NONE.with(SkipKind::UserGeometry)).accel.user_geometries(), Some(1));
}
