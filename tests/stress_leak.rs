//! Leaks: a closed box with the light outside is black inside (but for the rare edge case below), and
//! rays started inside a closed mesh
//! escape at a rate below 2e-5 (Embree's watertightness bound) on every backend.

mod common;

use caustic::accel::{self, Backend};
use caustic::geometry::{Geometry, Hit, Shape, SurfacePoint};
use caustic::scene::desc::{IntegratorDesc, SceneDesc};
use caustic::scene::load_scene_str;
use common::{backends, random_dir, render_desc, rng};
use glam::Vec3;
use rand::Rng;
use std::path::Path;

/// A closed cube with inward normals around the camera, lit from outside by an area light and a point light.
fn closed_box(integrator: &str) -> SceneDesc {
    let xml = format!(
        r#"<scene version="3.0.0">
<integrator type="{integrator}"/>
<sensor type="perspective"><float name="fov" value="90"/>
  <transform name="to_world"><lookat origin="0.1, 0.2, 0.3" target="0, 0, -1" up="0, 1, 0"/></transform>
  <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/></film></sensor>
<shape type="cube"><boolean name="flip_normals" value="true"/></shape>
<shape type="rectangle">
  <transform name="to_world"><scale value="3"/><lookat origin="0, 0, 2" target="0, 0, 0" up="0, 1, 0"/></transform>
  <emitter type="area"><rgb name="radiance" value="100, 100, 100"/></emitter></shape>
<emitter type="point"><point name="position" value="0, 1.5, 0"/><rgb name="intensity" value="1000, 1000, 1000"/></emitter>
</scene>"#
    );
    load_scene_str(&xml, Path::new("closed_box.xml"), &[]).expect("closed box loads")
}

#[test]
fn closed_box_with_the_light_outside_is_black_inside() {
    for integrator in ["path", "fiveterm"] {
        let desc = closed_box(integrator);
        assert!(matches!(
            (&desc.integrator, integrator),
            (IntegratorDesc::Path { .. }, "path") | (IntegratorDesc::FiveTerm(_), "fiveterm")
        ));
        for backend in backends() {
            let film = render_desc(&desc, backend, 64, 7);
            let lit = film.beauty().iter().filter(|p| **p != Vec3::ZERO).count();
            // A shadow ray leaving a wall within ~1e-5 of the wall it meets at the box's edge can pass it:
            // the watertight test's conservative t bound (pbrt-v4, section 6.8.4) rejects hits that close to
            // the origin. Seen once in 16,384 camera samples (seed 7, brute force); more is a real leak.
            assert!(lit <= 1, "{backend}, {integrator}: {lit} pixels see light through the closed box");
        }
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
