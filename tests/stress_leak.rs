//! Leaks: a closed box with the light outside is black inside (but for the rare edge case below, bounded by
//! its rate), and rays started inside a closed mesh escape at a rate below 2e-5 (Embree's watertightness
//! bound) on every backend.

mod common;

use caustic::accel::{self, Backend};
use caustic::geometry::{Geometry, Hit, Shape, SurfacePoint};
use caustic::loader::load_scene_str;
use caustic::scene::desc::SceneDesc;
use common::{backends, random_dir, render_desc, rng};
use glam::Vec3;
use rand::Rng;
use std::path::Path;

/// A closed cube with inward normals around the camera, lit from outside by an area light and a point light;
/// box-filtered, so that a leaked sample lights one pixel (hdrfilm's default Gaussian spreads it over 4x4, which
/// the bound below, a count of samples, does not allow for).
fn closed_box(integrator: &str) -> SceneDesc {
    let xml = format!(
        r#"<scene version="3.0.0">
<integrator type="{integrator}"/>
<sensor type="perspective"><float name="fov" value="90"/>
  <transform name="to_world"><lookat origin="0.1, 0.2, 0.3" target="0, 0, -1" up="0, 1, 0"/></transform>
  <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/><rfilter type="box"/></film></sensor>
<shape type="cube"><boolean name="flip_normals" value="true"/></shape>
<shape type="rectangle">
  <transform name="to_world"><scale value="3"/><lookat origin="0, 0, 2" target="0, 0, 0" up="0, 1, 0"/></transform>
  <emitter type="area"><rgb name="radiance" value="100, 100, 100"/></emitter></shape>
<emitter type="point"><point name="position" value="0, 1.5, 0"/><rgb name="intensity" value="1000, 1000, 1000"/></emitter>
</scene>"#
    );
    load_scene_str(&xml, Path::new("closed_box.xml"), &[]).expect("closed box loads")
}

/// Camera samples per render of the closed box.
const BOX_SPP: u32 = 64;

/// The most pixels the edge case below may light in one render of the box, at false-rejection rate 1e-4
/// over the 2 integrators and all backends (Sidak).
///
/// A shadow ray leaving a wall within delta of the wall it meets at the box's edge can pass it: the
/// watertight test's conservative t bound (pbrt-v4, section 6.8.4) rejects hits that close to the origin,
/// delta <= gamma(7) |p| <= 7.3e-7 for |p| <= sqrt(3). Vertices spread over the walls (area 24) fall within
/// delta of one of the 12 edges with probability 2 delta; a camera sample makes at most 3 vertices on
/// average (albedo 0.5, Russian roulette) and each casts at most 2 shadow rays, so such rays come at rate
/// lambda <= 12 delta per camera sample, Poisson in the 16,384 samples of a render: the bound is the
/// smallest k with P(N > k) below the level.
fn edge_case_bound() -> usize {
    let e = f32::EPSILON as f64 * 0.5;
    let delta = 7.0 * e / (1.0 - 7.0 * e) * 3f64.sqrt();
    let lambda = 12.0 * delta * (16 * 16 * BOX_SPP) as f64;
    let level = common::stats::sidak(1e-4, 2 * backends().len());
    let (mut k, mut term, mut cdf) = (0usize, (-lambda).exp(), (-lambda).exp());
    while 1.0 - cdf >= level {
        k += 1;
        term *= lambda / k as f64;
        cdf += term;
    }
    k
}

/// The pixels of the closed box `desc` that see light, and whether that is a leak (more than the edge case
/// explains).
fn leak_verdict(desc: &SceneDesc, backend: Backend) -> Result<usize, usize> {
    let film = render_desc(desc, backend, BOX_SPP, 7);
    let lit = film.beauty().iter().filter(|p| **p != Vec3::ZERO).count();
    if lit <= edge_case_bound() {
        Ok(lit)
    } else {
        Err(lit)
    }
}

#[test]
fn closed_box_with_the_light_outside_is_black_inside() {
    println!("at most {} pixels from the edge case", edge_case_bound());
    for integrator in ["path", "fiveterm"] {
        let desc = closed_box(integrator);
        assert_eq!(desc.integrator.plugin(), integrator);
        for backend in backends() {
            let v = leak_verdict(&desc, backend);
            assert!(v.is_ok(), "{backend}, {integrator}: {v:?} pixels see light through the closed box");
        }
        // The check has power: the box with a slit (its +z face, toward the area light, shrunk by 1% about
        // its centre) is rejected.
        let mut slit = desc.clone();
        let Shape::Mesh(m) = &mut slit.shapes[0].shape else { panic!("the cube is a mesh") };
        let face: std::collections::BTreeSet<u32> = m
            .indices
            .iter()
            .filter(|t| t.iter().all(|&i| m.positions[i as usize].z > 0.999))
            .flatten()
            .copied()
            .collect();
        for i in face {
            let p = &mut m.positions[i as usize];
            *p = Vec3::new(0.99 * p.x, 0.99 * p.y, p.z);
        }
        let v = leak_verdict(&slit, Backend::Brute);
        println!("{integrator} with a slit: {v:?} pixels lit");
        assert!(v.is_err(), "{integrator}: a box with a slit passes for closed: {v:?}");
    }
}

/// The bunny, loaded through the scene loader (closed, consistently wound outwards).
fn bunny() -> Geometry {
    let xml = r#"<scene version="3.0.0"><sensor type="perspective"/>
<shape type="obj"><string name="filename" value="meshes/bunny.obj"/></shape></scene>"#;
    let scenes = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/leak.xml");
    let desc = load_scene_str(xml, &scenes, &[]).expect("bunny loads");
    Geometry::new(desc.shapes.into_iter().map(|s| s.shape).collect())
}

/// Counts rays that escape the closed mesh `g`: half start on a random surface point going inwards, half
/// at the midpoint of such an inward chord going anywhere.
fn escapes(g: &Geometry, backend: Backend, rays: usize, seed: u64) -> (usize, usize) {
    let accel = accel::build(backend, g).expect("backend");
    let Shape::Mesh(m) = &g.shapes[0] else { panic!("a mesh") };
    let mut r = rng(seed);
    let (mut escaped, mut traced) = (0, 0);
    while traced < rays {
        let prim = r.random_range(0..m.indices.len() as u32);
        let (u, v) = (r.random::<f32>(), r.random::<f32>());
        let (u, v) = if u + v > 1.0 { (1.0 - u, 1.0 - v) } else { (u, v) };
        let sp: SurfacePoint = g.surface_point(
            &caustic::geometry::Ray::new(Vec3::ZERO, Vec3::Z),
            &Hit { t: 1.0, shape: 0, prim, u, v, instance: caustic::geometry::NO_INSTANCE },
        );
        let d = random_dir(&mut r);
        let d = if d.dot(sp.ng) > 0.0 { -d } else { d };
        let ray = sp.spawn(d);
        traced += 1;
        let Some(h) = accel.intersect(&ray, f32::INFINITY) else {
            escaped += 1;
            continue;
        };
        let mid = ray.at(0.5 * h.t);
        let ray = caustic::geometry::Ray::new(mid, random_dir(&mut r));
        traced += 1;
        if accel.intersect(&ray, f32::INFINITY).is_none() {
            escaped += 1;
        }
    }
    (escaped, traced)
}

#[test]
fn rays_inside_the_bunny_do_not_escape() {
    let g = bunny();
    for backend in backends() {
        // Brute force tests all 3,674 triangles per ray: fewer rays, so it must show no escape at all.
        let rays = if backend == Backend::Brute { 4_000 } else { 200_000 };
        let (escaped, traced) = escapes(&g, backend, rays, 11);
        let rate = escaped as f64 / traced as f64;
        println!("{backend}: {escaped} of {traced} rays escaped (rate {rate:.2e})");
        assert!(rate < 2e-5, "{backend}: {escaped} of {traced} rays escaped the bunny");
    }
}
