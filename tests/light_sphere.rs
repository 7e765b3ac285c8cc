//! Spherical area lights sampled by the cone they subtend (`light::SphereCone`): the directions against the
//! cone's density by chi-square, the irradiance against its closed form at many distances and tilts, the
//! density the integrators' MIS weights use against the density of the sample, and area sampling inside.

mod common;

use caustic::accel::Backend;
use caustic::color::Rgb;
use caustic::geometry::{Geometry, Ray, Shape, Sphere};
use caustic::light::Light;
use caustic::light::{AreaLight, LightContext, SphereCone};
use caustic::scene::render_scene::RenderScene;
use common::chi2::{seeds, sidak, two_sided_z};
use common::rng;
use glam::{Vec2, Vec3};
use rand::Rng;
use std::f64::consts::PI;

/// The light on the one sphere of a geometry.
fn sphere_light(centre: Vec3, radius: f32, flip: bool) -> (Geometry, AreaLight) {
    let shape = Shape::Sphere(Sphere { center: centre, radius });
    let light = AreaLight::new(0, &shape, Rgb::ONE, flip);
    (Geometry { shapes: vec![shape], ..Geometry::default() }, light)
}

/// `1 - cos theta_max` of a sphere of radius `r` at distance `d`, in f64.
fn one_minus_cos_max(d: f64, r: f64) -> f64 {
    let s2 = (r / d).powi(2);
    s2 / (1.0 + (1.0 - s2).sqrt())
}

/// Pearson's test that the directions `sample` draws at the origin are uniform in the cone of half-angle
/// `theta_max` about `axis`: in `t = (1 - cos theta) / (1 - cos theta_max)` and `phi / 2 pi` about the axis,
/// which that density makes uniform on the unit square. The p-value; 0 when a direction leaves the cone.
fn cone_uniformity(
    axis: Vec3,
    omc: f64,
    samples: usize,
    sample: &mut dyn FnMut(Vec2) -> Option<Vec3>,
    seed: u64,
) -> f64 {
    let bins = 24usize;
    let frame = caustic::geometry::Frame::from_normal(axis);
    let mut r = rng(seed);
    let mut hist = vec![0u64; bins * bins];
    for _ in 0..samples {
        let Some(w) = sample(Vec2::new(r.random(), r.random())) else { return 0.0 };
        let local = frame.to_local(w).as_dvec3();
        // 1 - cos theta from sin^2 theta / (1 + cos theta): for a narrow cone the difference 1 - w.axis loses
        // what f32 directions hold, the perpendicular components do not.
        let sin2 = local.x * local.x + local.y * local.y;
        let t = sin2 / (1.0 + local.z) / omc;
        // Directions on the rim may round a hair past it.
        if t.is_nan() || t >= 1.0 + 1e-3 || local.z <= 0.0 {
            return 0.0;
        }
        let phi = local.y.atan2(local.x).rem_euclid(2.0 * PI) / (2.0 * PI);
        let (i, j) = (((t * bins as f64) as usize).min(bins - 1), ((phi * bins as f64) as usize).min(bins - 1));
        hist[i * bins + j] += 1;
    }
    let expected = vec![samples as f64 / (bins * bins) as f64; bins * bins];
    let (chi2, dof) = common::chi2::pearson(&hist, &expected).expect("bins expect enough samples");
    common::chi2::chi2_sf(chi2, dof)
}

#[test]
fn directions_are_uniform_in_the_subtended_cone() {
    // Near and far spheres, on and off the coordinate axes.
    let cases = [
        (1.02f32, Vec3::Z),
        (1.5, Vec3::new(0.3, -0.5, 0.8).normalize()),
        (4.0, Vec3::X),
        (30.0, Vec3::new(-0.6, 0.1, -0.3).normalize()),
        (100.0, Vec3::new(0.2, 0.9, 0.1).normalize()),
    ];
    let level = sidak(1e-3, cases.len() * 3);
    for (k, (d, axis)) in cases.into_iter().enumerate() {
        let r = 0.8f32;
        let centre = d * r * axis;
        let (geometry, light) = sphere_light(centre, r, false);
        let omc = one_minus_cos_max(d as f64, 1.0);
        let ctx = LightContext::at(Vec3::ZERO);
        for seed in seeds(k as u64 + 1, 3) {
            let mut sample = |u: Vec2| light.sample_li(&geometry, &ctx, 0.5, u).map(|s| s.wi);
            let p = cone_uniformity(axis, omc, 200_000, &mut sample, seed);
            assert!(p > level, "d/r = {d}: p = {p}");
        }
        // Every sample reports the cone's density.
        let s = light.sample_li(&geometry, &ctx, 0.5, Vec2::new(0.3, 0.7)).expect("a sample");
        let want = 1.0 / (2.0 * PI * omc);
        assert!((s.pdf as f64 - want).abs() < 1e-4 * want, "d/r = {d}: pdf {} against {want}", s.pdf);
        // Power: area sampling (what the light did before) is not uniform in the cone.
        let mut by_area = |u: Vec2| {
            let n = caustic::sampling::square_to_uniform_sphere(u);
            let w = (centre + r * n).normalize();
            Some(if n.dot(-w) > 0.0 { w } else { axis })
        };
        let p = cone_uniformity(axis, omc, 200_000, &mut by_area, 99);
        assert!(p < 1e-6, "d/r = {d}: area sampling passes as the cone (p = {p})");
    }
}

/// Irradiance estimates `L cos / pdf` at a receiver whose normal is tilted by `tilt` from the direction to
/// the centre of a sphere of radiance 1: their mean and standard error.
fn irradiance(light: &AreaLight, geometry: &Geometry, axis: Vec3, tilt: f32, seed: u64, pdf_scale: f32) -> (f64, f64) {
    let other = if axis.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
    let side = axis.cross(other).normalize();
    let n = (tilt.cos() * axis + tilt.sin() * side).normalize();
    let ctx = LightContext::on_surface(Vec3::ZERO, n);
    let mut r = rng(seed);
    let count = 20_000;
    let mut values = Vec::with_capacity(count);
    for _ in 0..count {
        let u = Vec2::new(r.random(), r.random());
        let e = light
            .sample_li(geometry, &ctx, 0.5, u)
            .map_or(0.0, |s| (s.li.x * s.wi.dot(n).max(0.0) / (s.pdf * pdf_scale)) as f64);
        values.push(e);
    }
    let (mean, var) = common::stats::mean_and_variance(&values);
    (mean, var.sqrt())
}

#[test]
fn irradiance_from_a_sphere_matches_its_closed_form() {
    // `E = pi L sin^2(theta_max) cos(beta)` while the whole cap is above the receiver's horizon. The far
    // cases are where `1 - cos theta_max` would cancel in f32.
    let ratios = [1.001f32, 1.05, 1.5, 3.0, 10.0, 50.0, 1e3, 1e4];
    let z_max = two_sided_z(sidak(1e-4, ratios.len() * 2));
    let mut largest_mutant_z = 0.0f64;
    for (k, &ratio) in ratios.iter().enumerate() {
        let axis = Vec3::new(0.2, 0.9, -0.4).normalize();
        let r = 0.37f32;
        let (geometry, light) = sphere_light(ratio * r * axis, r, false);
        let sin2 = 1.0 / (ratio as f64).powi(2);
        let theta_max = sin2.sqrt().asin() as f32;
        for tilt in [0.0, 0.6 * (std::f32::consts::FRAC_PI_2 - theta_max)] {
            let want = PI * sin2 * (tilt as f64).cos();
            let (mean, se) = irradiance(&light, &geometry, axis, tilt, 11 + k as u64, 1.0);
            // The estimator is exact up to rounding where the cosine is constant over the cap.
            let z = (mean - want) / se.max(want * 2e-6);
            assert!(z.abs() < z_max, "d/r = {ratio}, tilt {tilt}: {mean} against {want} (z = {z:.2})");
            let (bad, bad_se) = irradiance(&light, &geometry, axis, tilt, 11 + k as u64, 1.02);
            largest_mutant_z = largest_mutant_z.max(((bad - want) / bad_se.max(want * 2e-6)).abs());
        }
    }
    // Power: a density 2% too high is seen.
    assert!(largest_mutant_z > 10.0 * z_max, "a pdf 2% off passes (largest z {largest_mutant_z:.1})");
}

#[test]
fn inside_a_sphere_light_it_is_sampled_by_area() {
    // A sphere emitting inwards (`flip_normals`) lights every point inside with irradiance `pi L`.
    let (geometry, light) = sphere_light(Vec3::new(0.5, -0.2, 0.1), 2.0, true);
    for (i, p) in
        [Vec3::new(0.6, -0.1, 0.0), Vec3::new(1.9, -0.2, 0.1), Vec3::new(0.5, 1.0, -0.9)].into_iter().enumerate()
    {
        let n = Vec3::new(0.3, 0.4, 1.0).normalize();
        let ctx = LightContext::on_surface(p, n);
        assert!(SphereCone::new(&Sphere { center: Vec3::new(0.5, -0.2, 0.1), radius: 2.0 }, p).is_none());
        let mut r = rng(40 + i as u64);
        let values: Vec<f64> = (0..100_000)
            .map(|_| {
                let u = Vec2::new(r.random(), r.random());
                light.sample_li(&geometry, &ctx, 0.5, u).map_or(0.0, |s| (s.wi.dot(n).max(0.0) / s.pdf) as f64)
            })
            .collect();
        let (mean, var) = common::stats::mean_and_variance(&values);
        let z = (mean - PI) / var.sqrt();
        assert!(z.abs() < two_sided_z(sidak(1e-4, 3)), "at {p}: {mean} against pi (z = {z:.2})");
    }
}

#[test]
fn the_mis_density_of_a_hit_is_the_density_of_the_sample() {
    // What `path`, `direct` and the five-term's weights use for a BSDF sample that meets the light
    // (`integrator::light_pdf`) must be what light sampling gave the same direction.
    let xml = r#"<scene version="3.0.0">
        <shape type="sphere"><point name="center" x="0.3" y="1.2" z="-0.4"/><float name="radius" value="0.45"/>
            <emitter type="area"><rgb name="radiance" value="3"/></emitter></shape>
        <shape type="sphere"><point name="center" x="-2" y="0" z="0"/><float name="radius" value="0.1"/>
            <emitter type="area"><rgb name="radiance" value="30"/></emitter></shape>
        <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
    </scene>"#;
    let desc = caustic::loader::load_scene_str(xml, std::path::Path::new("mis.xml"), &[]).expect("scene loads");
    let scene = RenderScene::build(&desc, Backend::Brute).expect("scene builds");
    let mut r = rng(5);
    let mut checked = 0;
    for _ in 0..2000 {
        let p = Vec3::new(r.random_range(-3.0..3.0), r.random_range(-3.0..3.0), r.random_range(-3.0..3.0));
        let ctx = LightContext::on_surface(p, Vec3::Y);
        let i = r.random_range(0..2usize);
        let light = scene.lights.get(i);
        let Some(s) = light.sample_li(&scene.geometry, &ctx, 0.5, Vec2::new(r.random(), r.random())) else { continue };
        let Some(its) = scene.intersect(&Ray::new(p, s.wi), f32::INFINITY) else { continue };
        if its.info.light != Some(i as u32) {
            continue; // the other sphere is in the way
        }
        let mis = caustic::integrator::light_pdf(&scene, &its, &ctx);
        let want = scene.lights.pmf_at(i, &ctx) * s.pdf;
        assert!((mis - want).abs() <= 1e-5 * want, "at {p}: MIS density {mis}, sample density {want}");
        checked += 1;
    }
    assert!(checked > 1000, "only {checked} samples checked");
}
