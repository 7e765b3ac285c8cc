//! Area lights on rectangles and triangle meshes sampled by the solid angle they subtend (`AreaLight` with
//! `light::SphericalRect` and spherical triangles, warped by the receiver's cosine when it has a normal): the
//! irradiance against the closed form of a rectangle at many distances and tilts, from the quad and from
//! meshes of it; and the density the MIS weights use for a hit against the density of the light sample that
//! found it.

mod common;

use caustic::accel::Backend;
use caustic::color::Rgb;
use caustic::geometry::{Geometry, Quad, Ray, Shape, TriangleMesh};
use caustic::light::{AreaLight, AreaSampler, Light, LightContext, ShadowTarget, MIN_SPHERICAL_SOLID_ANGLE};
use caustic::scene::render_scene::RenderScene;
use common::chi2::{sidak, two_sided_z};
use common::polygon::irradiance;
use common::rng;
use glam::{DVec3, Mat3, Vec2, Vec3};
use rand::Rng;

/// Sides of the rectangle `[0, A] x [0, B]` in the plane `z = 0` of the irradiance tests, facing `-z`.
const A: f32 = 1.0;
const B: f32 = 2.0;
/// Samples per irradiance estimate.
const N: usize = 40_000;
/// Largest relative error of the maps in `f32` (`tests/light_spherical.rs`'s accuracy table): a bound on the
/// bias the estimates may show on top of their noise.
const MAP_TOLERANCE: f64 = 2e-5;

/// The rigid motion that places the rectangle's frame in the world, so that nothing is axis-aligned.
fn place(v: Vec3) -> Vec3 {
    Mat3::from_rotation_y(0.7) * Mat3::from_rotation_x(-0.4) * v + Vec3::new(0.3, -1.2, 2.0)
}

fn place_dir(v: Vec3) -> Vec3 {
    Mat3::from_rotation_y(0.7) * Mat3::from_rotation_x(-0.4) * v
}

/// The rectangle as a quad.
fn quad() -> Shape {
    let o = place(Vec3::ZERO);
    Shape::Quad(Quad { origin: o, edge_u: place(B * Vec3::Y) - o, edge_v: place(A * Vec3::X) - o })
}

/// The rectangle as a mesh of `k x k` cells of two triangles each, wound to face `-z`.
fn mesh(k: u32) -> Shape {
    let at = |i: u32, j: u32| place(Vec3::new(A * i as f32 / k as f32, B * j as f32 / k as f32, 0.0));
    let mut m = TriangleMesh::default();
    for j in 0..=k {
        for i in 0..=k {
            m.positions.push(at(i, j));
        }
    }
    let id = |i: u32, j: u32| j * (k + 1) + i;
    for j in 0..k {
        for i in 0..k {
            m.indices.push([id(i, j), id(i, j + 1), id(i + 1, j)]);
            m.indices.push([id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)]);
        }
    }
    Shape::Mesh(m)
}

/// The lights of the irradiance tests: the quad, two triangles and a 4 x 4 mesh.
fn lights() -> Vec<(&'static str, Geometry, AreaLight)> {
    [("quad", quad()), ("mesh 1x1", mesh(1)), ("mesh 4x4", mesh(4))]
        .into_iter()
        .map(|(name, shape)| {
            let light = AreaLight::new(0, &shape, Rgb::ONE, false);
            (name, Geometry::new(vec![shape]), light)
        })
        .collect()
}

/// Irradiance from the rectangle of unit radiance at height `h` below its corner, facing it: `pi` times
/// the form factor of a differential area to a parallel rectangle seen from a corner (Howell's catalogue,
/// B-3: `F = 1 / 2 pi (X / sqrt(1 + X^2) atan(Y / sqrt(1 + X^2)) + Y / sqrt(1 + Y^2) atan(X / sqrt(1 + Y^2)))`,
/// `X = A / h`, `Y = B / h`).
fn corner_irradiance(h: f64) -> f64 {
    let (x, y) = (A as f64 / h, B as f64 / h);
    let (sx, sy) = ((1.0 + x * x).sqrt(), (1.0 + y * y).sqrt());
    0.5 * (x / sx * (y / sx).atan() + y / sy * (x / sy).atan())
}

/// Mean and standard error of `L cos / pdf` over [`N`] light samples at `p` with normal `n`, the light
/// sampled with the normal in its context (`warped`) or without.
fn estimate(light: &AreaLight, geometry: &Geometry, p: Vec3, n: Vec3, warped: bool, seed: u64) -> (f64, f64) {
    let ctx = if warped { LightContext::on_surface(p, n) } else { LightContext::at(p) };
    let mut r = rng(seed);
    let values: Vec<f64> = (0..N)
        .map(|_| {
            let (u_pick, u) = (r.random::<f32>(), Vec2::new(r.random(), r.random()));
            light.sample_li(geometry, &ctx, u_pick, u).map_or(0.0, |s| (s.li.x * s.wi.dot(n).max(0.0) / s.pdf) as f64)
        })
        .collect();
    let (mean, var) = common::stats::mean_and_variance(&values);
    (mean, var.sqrt())
}

/// Receivers `(label, local position, local normal)` of the irradiance tests.
fn receivers() -> Vec<(String, Vec3, Vec3)> {
    let mut out = Vec::new();
    for h in [0.02f32, 0.1, 0.5, 2.0, 8.0, 40.0, 150.0] {
        out.push((format!("below the corner h={h}"), Vec3::new(0.0, 0.0, -h), Vec3::Z));
    }
    for h in [0.05f32, 0.5, 3.0] {
        let tilted = Vec3::new(0.7, -0.3, 0.6).normalize();
        out.push((format!("tilted h={h}"), Vec3::new(0.4, 1.1, -h), tilted));
        out.push((
            format!("half below the horizon h={h}"),
            Vec3::new(0.5, 0.8, -h),
            Vec3::new(0.0, 1.0, 0.1).normalize(),
        ));
        out.push((format!("beside h={h}"), Vec3::new(2.5, -1.0, -h), Vec3::new(-0.5, 0.3, 0.8).normalize()));
    }
    out
}

#[test]
fn lamberts_formula_is_the_corner_form_factor() {
    let local = [DVec3::ZERO, B as f64 * DVec3::Y, DVec3::new(A as f64, B as f64, 0.0), A as f64 * DVec3::X];
    for h in [0.02, 0.1, 0.5, 2.0, 8.0, 40.0, 150.0] {
        let (lambert, corner) = (irradiance(DVec3::new(0.0, 0.0, -h), DVec3::Z, &local), corner_irradiance(h));
        assert!((lambert - corner).abs() <= 1e-9 * corner, "h = {h}: Lambert {lambert}, corner formula {corner}");
    }
}

#[test]
fn irradiance_from_a_rectangle_matches_its_closed_form() {
    let lights = lights();
    let receivers = receivers();
    let z_max = two_sided_z(sidak(1e-4, 2 * lights.len() * receivers.len()));
    let corners = [Vec3::ZERO, B * Vec3::Y, A * Vec3::X + B * Vec3::Y, A * Vec3::X].map(|c| place(c).as_dvec3());
    let mut worst = 0.0f64;
    for (k, (label, p, n)) in receivers.iter().enumerate() {
        let (p, n) = (place(*p), place_dir(*n));
        let want = irradiance(p.as_dvec3(), n.as_dvec3(), &corners);
        for (name, geometry, light) in &lights {
            for warped in [true, false] {
                let (mean, se) = estimate(light, geometry, p, n, warped, 1000 + k as u64);
                let z = (mean - want).abs() / (se + MAP_TOLERANCE * want);
                worst = worst.max(z);
                assert!(z < z_max, "{name}, {label}, warped {warped}: {mean} against {want} (se {se:.2e}, z {z:.1})");
            }
        }
    }
    println!("largest |z| {worst:.2} (bound {z_max:.2})");
}

/// The solid angle of the rectangle from the far receivers is below the spherical range, so that the area
/// fallback is what those cases test.
#[test]
fn the_farthest_receiver_samples_by_area() {
    let p = Vec3::new(0.0, 0.0, -150.0);
    let omega = (A * B) as f64 / 150f64.powi(2);
    assert!(omega < MIN_SPHERICAL_SOLID_ANGLE as f64, "{omega} sr");
    let (_, geometry, light) = lights().swap_remove(0);
    let ctx = LightContext::on_surface(place(p), place_dir(Vec3::Z));
    let s = light.sample_li(&geometry, &ctx, 0.5, Vec2::new(0.3, 0.6)).expect("a sample");
    let ShadowTarget::Point { p: q, .. } = s.target else { panic!("an area light's target is a point") };
    let d = q - place(p);
    let area_pdf = d.length_squared() / (A * B * s.wi.dot(place_dir(Vec3::Z)));
    assert!((s.pdf - area_pdf).abs() <= 1e-5 * area_pdf, "{} against the area density {area_pdf}", s.pdf);
}

/// Relative difference of two densities.
fn rel(a: f32, b: f32) -> f32 {
    (a - b).abs() / b.abs().max(f32::MIN_POSITIVE)
}

#[test]
fn the_mis_density_of_a_hit_is_the_density_of_the_sample() {
    // What `path`, `direct` and the five-term's weights use for a BSDF sample that meets a light
    // (`integrator::light_pdf`) must be what light sampling gave the same direction: for a rectangle, a cube
    // (12 triangles picked by area) and a disk (a fan of triangles), from receivers with and without normals.
    let xml = r#"<scene version="3.0.0">
        <shape type="rectangle"><transform name="to_world"><scale x="0.8" y="0.3"/><rotate x="1" y="0.4" angle="35"/><translate x="0.5" y="1.5" z="-0.2"/></transform>
            <emitter type="area"><rgb name="radiance" value="3"/></emitter></shape>
        <shape type="cube"><transform name="to_world"><scale x="0.3" y="0.5" z="0.2"/><rotate y="1" angle="20"/><translate x="-1.5" y="-0.5" z="0.4"/></transform>
            <emitter type="area"><rgb name="radiance" value="2"/></emitter></shape>
        <shape type="disk"><transform name="to_world"><scale value="0.6"/><rotate x="1" angle="-80"/><translate x="0.8" y="-1.4" z="-1.0"/></transform>
            <emitter type="area"><rgb name="radiance" value="5"/></emitter></shape>
        <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
    </scene>"#;
    let desc = caustic::loader::load_scene_str(xml, std::path::Path::new("mis.xml"), &[]).expect("scene loads");
    let scene = RenderScene::build(&desc, Backend::Brute).expect("scene builds");
    let areas: Vec<f32> = scene.geometry.shapes.iter().map(|s| AreaSampler::new(s).area()).collect();
    let mut r = rng(7);
    let (mut checked, mut spherical, mut worst) = ([0usize; 3], [0usize; 3], 0.0f32);
    for _ in 0..30_000 {
        let p = Vec3::new(r.random_range(-3.0..3.0), r.random_range(-3.0..3.0), r.random_range(-3.0..3.0));
        let n = if r.random::<bool>() {
            Vec3::new(r.random_range(-1.0..1.0), r.random_range(-1.0..1.0), r.random_range(-1.0..1.0)).normalize()
        } else {
            Vec3::ZERO
        };
        let ctx = LightContext { p, n };
        let i = r.random_range(0..3usize);
        let light = scene.lights.get(i);
        let u = Vec2::new(r.random(), r.random());
        let Some(s) = light.sample_li(&scene.geometry, &ctx, r.random(), u) else { continue };
        let Some(its) = scene.intersect(&Ray::new(p, s.wi), f32::INFINITY) else { continue };
        if its.info.light != Some(i as u32) {
            continue; // another light is in the way
        }
        let mis = caustic::integrator::light_pdf(&scene, &its, &ctx);
        let want = scene.lights.pmf_at(i, &ctx) * s.pdf;
        // The warped densities vary by their own size across a triangle: over the 0.05 rad of a disk's fan
        // triangle, the f32 rounding of a direction (1e-7) moves them by some 1e-5. The hit lies on the ray up
        // to rounding, which at grazing incidence moves it along the ray: the area density d^2 / cos then
        // changes by twice the relative shift of d and by the shift over cos.
        let ShadowTarget::Point { p: q, .. } = s.target else { panic!("an area light's target is a point") };
        let shift = (q - its.sp.p).length() / (q - p).length();
        let tolerance = 1e-4 + 4.0 * shift / s.wi.dot(its.sp.ng).abs();
        worst = worst.max(rel(mis, want) / tolerance);
        assert!(rel(mis, want) <= tolerance, "light {i} at {p}, n {n}: MIS density {mis}, sample density {want}");
        let d = its.sp.p - p;
        let area_pdf = d.length_squared() / (areas[i] * d.normalize().dot(its.sp.ng).abs());
        spherical[i] += usize::from(rel(s.pdf, area_pdf) > 1e-3);
        checked[i] += 1;
    }
    println!("checked {checked:?}, of which by solid angle {spherical:?}; largest relative difference over its tolerance {worst:.2e}");
    for i in 0..3 {
        assert!(checked[i] > 3000 && spherical[i] > checked[i] / 2, "light {i}: {checked:?} {spherical:?}");
    }
}

/// Variance of `L cos / pdf` by area sampling of the light's shape (the fallback), at `p` with normal `n`.
fn area_estimate(geometry: &Geometry, p: Vec3, n: Vec3, seed: u64) -> (f64, f64) {
    let shape = &geometry.shapes[0];
    let sampler = AreaSampler::new(shape);
    let mut r = rng(seed);
    let values: Vec<f64> = (0..N)
        .map(|_| {
            let s = sampler.sample(shape, r.random(), Vec2::new(r.random(), r.random()));
            let d = s.p - p;
            let wi = d.normalize();
            let cos_l = -wi.dot(s.n);
            if cos_l <= 0.0 {
                return 0.0;
            }
            (wi.dot(n).max(0.0) * sampler.area() * cos_l / d.length_squared()) as f64
        })
        .collect();
    let (mean, var) = common::stats::mean_and_variance(&values);
    (mean, var * N as f64)
}

/// Variance ratios to area sampling, the same random numbers on both sides: where the solid angle is in range,
/// sampling by it with the receiver-cosine warp never does worse (the measured table is in the README), which
/// is the rule `AreaLight` follows; without the warp (the estimator keeps its cosine here, which the
/// integrators' normal-less contexts do not have) it is reported, not asserted.
#[test]
fn solid_angle_sampling_lowers_the_variance() {
    let mut worst = 0.0f64;
    println!("{:<32} {:>10} {:>10} {:>10} {:>10}", "receiver", "light", "area rel", "warp/area", "plain/area");
    for (k, (label, p, n)) in receivers().iter().enumerate() {
        let (p, n) = (place(*p), place_dir(*n));
        for (name, geometry, light) in &lights() {
            let (mean, area) = area_estimate(geometry, p, n, 2000 + k as u64);
            let var = |warped| {
                let (_, se) = estimate(light, geometry, p, n, warped, 2000 + k as u64);
                se * se * N as f64
            };
            let (warp, plain) = (var(true), var(false));
            println!(
                "{label:<32} {name:>10} {:>10.2e} {:>10.3} {:>10.3}",
                area / (mean * mean),
                warp / area,
                plain / area
            );
            worst = worst.max(warp / area);
        }
    }
    // The ratios' own noise at these counts is a few percent where they are near 1.
    assert!(worst < 1.05, "warped solid-angle sampling raised the variance {worst:.3}-fold");
}
