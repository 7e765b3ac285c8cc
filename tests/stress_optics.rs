//! Hard optical cases: each renders without NaN or infinity on the film and without a panic, and gives the
//! known answer where there is one.

mod common;

use caustic::bsdf::{Bsdf, Dielectric, Lobes, ShadingPoint, Transport};
use caustic::builtin::{cornell_box, diffuse};
use caustic::color::Rgb;
use caustic::film::Film;
use caustic::geometry::{intersect, Geometry, Quad, Ray, Shape, Sphere, TriangleMesh};
use caustic::integrator::FiveTermDesc;
use caustic::integrator::PathParams;
use caustic::light::AreaEmitterDesc;
use caustic::light::PointLight;
use caustic::pipeline::{RenderSettings, Rendered};
use caustic::plugin::SourceLoc;
use caustic::render::RenderStats;
use caustic::scene::desc::{EmitterDesc, IntegratorDesc, SceneDesc, ShapeDesc};
use common::stats::{compare_renders, scale_weights, sidak, traces_no_photons, Batches, Comparison, PixelNoise};
use common::{backends, image_mean, render_with};
use glam::{Vec2, Vec3};
use std::sync::Arc;

const RES: u32 = 16;

fn path(desc: &mut SceneDesc) {
    desc.integrator = IntegratorDesc::new(PathParams::default());
}

fn glass(int_ior: f32, ext_ior: f32) -> Arc<dyn Bsdf> {
    Arc::new(Dielectric::new(int_ior, ext_ior, Rgb::ONE, Rgb::ONE))
}

fn add(desc: &mut SceneDesc, shape: Shape, bsdf: Arc<dyn Bsdf>, emitter: Option<Rgb>) {
    desc.bsdfs.push(bsdf);
    desc.shapes.push(ShapeDesc {
        shape,
        bsdf: desc.bsdfs.len() - 1,
        emitter: emitter.map(|radiance| AreaEmitterDesc { radiance }),
        flip_normals: false,
        uv: Default::default(),
        loc: SourceLoc::default(),
    });
}

fn sphere(c: Vec3, radius: f32) -> Shape {
    Shape::Sphere(Sphere { center: c, radius })
}

/// Renders on `backend` (five-term scenes with a small photon map) and checks the film is finite and no
/// sample was NaN or infinite.
fn render_checked(
    desc: &SceneDesc,
    backend: caustic::accel::Backend,
    spp: u32,
    seed: u64,
    aa: bool,
) -> (Film, RenderStats) {
    let mut desc = desc.clone();
    desc.camera.seed = seed;
    if let Some(p) = desc.integrator.get_mut::<FiveTermDesc>() {
        p.caustic_photons = p.caustic_photons.min(5_000);
    }
    let mut settings = RenderSettings::on(backend).spp(spp);
    settings.render.antialias = aa;
    let Rendered { film, stats, .. } = render_with(&desc, &settings);
    assert_eq!(stats.nan_samples, 0, "{backend}: NaN or infinite samples");
    assert!(film.beauty().iter().all(|p| p.is_finite()), "{backend}: non-finite pixel");
    (film, stats)
}

/// Renders every backend and both integrators.
fn render_all(desc: &SceneDesc, spp: u32) {
    for backend in backends() {
        for p in [false, true] {
            let mut d = desc.clone();
            if p {
                path(&mut d);
            }
            render_checked(&d, backend, spp, 3, true);
        }
    }
}

#[test]
fn total_internal_reflection_at_and_past_the_critical_angle() {
    let eta = 1.5f32;
    let bsdf = glass(eta, 1.0);
    // From inside (wo.z < 0) the critical cosine is sqrt(1 - 1/eta^2).
    let cos_c = (1.0 - 1.0 / (eta * eta)).sqrt();
    for cos in [cos_c, cos_c * 0.9999, 0.5 * cos_c, 1e-3, 1e-30] {
        let wo = Vec3::new((1.0 - cos * cos).sqrt(), 0.0, -cos);
        for i in 0..64 {
            let s = bsdf.sample(
                &ShadingPoint::ZERO,
                wo,
                (i as f32 + 0.5) / 64.0,
                Vec2::splat(0.5),
                Lobes::ALL,
                Transport::Radiance,
            );
            let s = s.unwrap_or_else(|| panic!("cos {cos}: no sample under total internal reflection"));
            assert_eq!(s.lobe, Lobes::SPECULAR_REFLECTION, "cos {cos}: refraction past the critical angle");
            assert!(s.wi.is_finite() && (s.wi.z - wo.z).abs() < 1e-6, "cos {cos}: {:?}", s.wi);
            assert_eq!(s.weight, Rgb::ONE, "cos {cos}: total internal reflection loses energy");
        }
    }
    // Just inside the critical angle both lobes exist and stay finite.
    let cos = cos_c * 1.001;
    let wo = Vec3::new((1.0 - cos * cos).sqrt(), 0.0, -cos);
    let refracted = (0..64)
        .filter_map(|i| {
            bsdf.sample(
                &ShadingPoint::ZERO,
                wo,
                (i as f32 + 0.5) / 64.0,
                Vec2::splat(0.5),
                Lobes::ALL,
                Transport::Radiance,
            )
        })
        .inspect(|s| assert!(s.weight.is_finite() && s.wi.is_finite() && s.pdf > 0.0))
        .filter(|s| s.lobe == Lobes::SPECULAR_TRANSMISSION)
        .count();
    assert!(refracted > 0 && refracted < 64);
}

#[test]
fn grazing_incidence_reflects_everything() {
    let bsdf = glass(1.5, 1.0);
    for z in [1e-7f32, f32::MIN_POSITIVE, 1e-45, -1e-45, -1e-7] {
        let wo = Vec3::new((1.0 - z * z).sqrt(), 0.0, z);
        for f in [caustic::bsdf::fresnel::schlick(z, 1.5), caustic::bsdf::fresnel::dielectric(z, 1.5)] {
            assert!(f > 0.9999 && f <= 1.0, "Fresnel at cos {z}: {f}");
        }
        let mut reflected = 0;
        for i in 0..1000 {
            if let Some(s) = bsdf.sample(
                &ShadingPoint::ZERO,
                wo,
                (i as f32 + 0.5) / 1000.0,
                Vec2::splat(0.5),
                Lobes::ALL,
                Transport::Radiance,
            ) {
                assert!(s.weight.is_finite() && s.wi.is_finite() && s.pdf > 0.0, "cos {z}: {s:?}");
                reflected += (s.lobe == Lobes::SPECULAR_REFLECTION) as u32;
            }
        }
        assert!(reflected >= 999, "cos {z}: only {reflected} of 1000 samples reflect");
    }
}

/// An index-1 glass sphere renders as if absent. Behind it, direct light reaches the floor only through
/// BSDF-sampled paths across two specular vertices (shadow rays are blocked by the sphere), so with the
/// built-in box's small light those pixels are heavy-tailed and the sample variance the Z-test relies on
/// is unreliable at a few hundred samples (a 256-spp run rejects 28 pixels at p ~ 1e-23 while the image
/// means agree to 0.4%). A light spanning the ceiling keeps the test statistically valid.
#[test]
fn index_matched_glass_renders_as_if_absent() {
    let mut base = cornell_box(RES, RES, 0);
    path(&mut base);
    if let caustic::geometry::Shape::Quad(q) = &mut base.shapes[5].shape {
        *q = Quad {
            origin: Vec3::new(-0.9, 0.99, -0.9),
            edge_u: Vec3::new(1.8, 0.0, 0.0),
            edge_v: Vec3::new(0.0, 0.0, 1.8),
        };
    }
    base.shapes[5].emitter.as_mut().expect("light").radiance /= 12.96;
    let mut with = base.clone();
    add(&mut with, sphere(Vec3::new(0.0, 0.2, 0.2), 0.35), glass(1.0, 1.0), None);
    assert!(traces_no_photons(&base) && traces_no_photons(&with));
    // Seeds per backend: the backends render the same image from the same seed, and the scale test's
    // weights for one backend come from the others' renders, which must be independent of it.
    let renders: Vec<(Film, Film)> = backends()
        .into_iter()
        .enumerate()
        .map(|(i, backend)| {
            let seed = 10 * i as u64;
            (
                render_checked(&base, backend, 1024, seed + 1, true).0,
                render_checked(&with, backend, 1024, seed + 2, true).0,
            )
        })
        .collect();
    for (i, backend) in backends().into_iter().enumerate() {
        let v = index_matched_verdict(&renders, i, &renders[i].1);
        println!("{backend}: mean {} vs {}, {v:?}", image_mean(&renders[i].0), image_mean(&renders[i].1));
        assert!(!v.rejects(), "{backend}: the index-1 sphere changes the image: {v:?}");
    }
    // The check has power: the scene with the sphere and its light 2% too bright is rejected.
    let mut bright = with.clone();
    bright.shapes[5].emitter.as_mut().expect("light").radiance *= 1.02;
    // (At 1024 and 2048 samples: its scale Z-score is then about 7, the level's 4.6.)
    let v = index_matched_verdict(&renders, 0, &render_checked(&bright, backends()[0], 2048, 3, true).0);
    println!("light 2% too bright: {v:?}");
    assert!(v.rejects(), "a light 2% too bright passes: {v:?}");
}

/// False-rejection rate of the index-matched check over all backends: 1e-4 (per pixel channel, image mean
/// and scale test, Sidak-corrected over them and the backends).
const INDEX_MATCHED_ALPHA: f64 = 1e-4;

/// `with` against backend `i`'s render without the sphere, from the films' own variances (path tracing, no
/// photons: independent samples and pixels), the scale test weighted by the other backends' renders.
fn index_matched_verdict(renders: &[(Film, Film)], i: usize, with: &Film) -> Comparison {
    let pilot: Vec<&Film> =
        renders.iter().enumerate().filter(|(j, _)| *j != i).flat_map(|(_, (a, b))| [a, b]).collect();
    let weights = if pilot.is_empty() { None } else { Some(scale_weights(&pilot, &pilot)) };
    compare_renders(
        &Batches { films: vec![renders[i].0.clone()] },
        &Batches { films: vec![with.clone()] },
        PixelNoise::Samples,
        sidak(INDEX_MATCHED_ALPHA, renders.len()),
        weights.as_deref(),
    )
}

#[test]
fn rays_starting_inside_glass_and_a_camera_inside_glass() {
    let mut desc = cornell_box(RES, RES, 0);
    add(&mut desc, sphere(Vec3::new(0.0, 0.0, 3.9), 0.5), glass(1.5, 1.0), None);
    render_all(&desc, 16);
}

#[test]
fn glass_surfaces_closer_than_any_epsilon() {
    let mut desc = cornell_box(RES, RES, 0);
    let r = 0.3f32;
    let c = Vec3::new(0.0, 0.1, 0.0);
    // Coincident spheres, and spheres one ulp apart in radius.
    add(&mut desc, sphere(c, r), glass(1.5, 1.0), None);
    add(&mut desc, sphere(c, r), glass(1.33, 1.0), None);
    add(&mut desc, sphere(c, f32::from_bits(r.to_bits() + 1)), glass(1.5, 1.0), None);
    // A slab of two glass quads one ulp apart, facing opposite ways.
    let o = Vec3::new(-0.5, -0.5, 0.5);
    let next = Vec3::new(o.x, o.y, f32::from_bits(o.z.to_bits() + 1));
    add(&mut desc, Shape::Quad(Quad { origin: o, edge_u: Vec3::X, edge_v: Vec3::Y }), glass(1.5, 1.0), None);
    add(&mut desc, Shape::Quad(Quad { origin: next, edge_u: Vec3::Y, edge_v: Vec3::X }), glass(1.5, 1.0), None);
    render_all(&desc, 16);
}

#[test]
fn rays_through_the_poles_and_centre_of_spheres() {
    for (c, r) in [(Vec3::ZERO, 1.0f32), (Vec3::new(1e4, -3.0, 7.0), 0.25), (Vec3::splat(-1e-3), 1e-5)] {
        let g = Geometry::new(vec![sphere(c, r)]);
        for axis in [Vec3::X, Vec3::Y, Vec3::Z, -Vec3::X, -Vec3::Y, -Vec3::Z] {
            let s = Sphere { center: c, radius: r };
            // From outside through the centre: the near pole, then from there the far pole.
            let ray = Ray::new(c - 4.0 * r * axis, axis);
            let h = intersect::ray_sphere(&ray, &s, f32::INFINITY).expect("hits the near pole");
            assert!((h.t - 3.0 * r).abs() <= 1e-5 * (c.abs().max_element() + r), "t {} for r {r}", h.t);
            let hit = caustic::geometry::Hit {
                t: h.t,
                shape: 0,
                prim: 0,
                u: 0.0,
                v: 0.0,
                instance: caustic::geometry::NO_INSTANCE,
            };
            let sp = g.surface_point(&ray, &hit);
            assert!(sp.ng.is_finite() && sp.ng.dot(-axis) > 0.9999, "normal {:?} at pole {axis}", sp.ng);
            let inward = sp.spawn(axis);
            let h2 = intersect::ray_sphere(&inward, &s, f32::INFINITY).expect("reaches the far pole");
            assert!((h2.t - 2.0 * r).abs() <= 1e-4 * (c.abs().max_element() + r), "chord {} for r {r}", h2.t);
            // From the exact centre.
            let h3 = intersect::ray_sphere(&Ray::new(c, axis), &s, f32::INFINITY).expect("hits from the centre");
            assert!((h3.t - r).abs() <= 1e-5 * (c.abs().max_element() + r));
        }
    }
    // A camera ray through the exact centre of a sphere (odd resolution, pixel centres only).
    let mut desc = cornell_box(RES + 1, RES + 1, 0);
    add(&mut desc, sphere(Vec3::ZERO, 0.2), glass(1.5, 1.0), None);
    for backend in backends() {
        render_checked(&desc, backend, 4, 1, false);
    }
}

#[test]
fn lights_of_zero_area_or_zero_power_change_nothing() {
    let base = cornell_box(RES, RES, 0);
    let mut with = base.clone();
    let black = diffuse(Rgb::ZERO);
    let q = Quad { origin: Vec3::new(0.3, 0.5, -0.5), edge_u: Vec3::X * 0.2, edge_v: Vec3::ZERO };
    add(&mut with, Shape::Quad(q), black.clone(), Some(Rgb::splat(10.0)));
    add(&mut with, sphere(Vec3::new(-0.5, 0.5, 0.0), 0.0), black.clone(), Some(Rgb::splat(10.0)));
    let tri = TriangleMesh {
        positions: vec![Vec3::ZERO, Vec3::X, Vec3::X * 2.0],
        indices: vec![[0, 1, 2]],
        normals: None,
        uvs: None,
    };
    add(&mut with, Shape::Mesh(tri), black, Some(Rgb::splat(10.0)));
    with.emitters.push(EmitterDesc::new(PointLight { position: Vec3::new(0.0, 0.5, 0.0), intensity: Rgb::ZERO }));
    for backend in backends() {
        for p in [false, true] {
            let (mut a, mut b) = (base.clone(), with.clone());
            if p {
                path(&mut a);
                path(&mut b);
            }
            let (fa, _) = render_checked(&a, backend, 16, 5, true);
            let (fb, _) = render_checked(&b, backend, 16, 5, true);
            assert_eq!(fa.beauty(), fb.beauty(), "{backend}: degenerate lights changed the image");
        }
    }
    // Only lights of zero power: the image is exactly black.
    let mut dark = base.clone();
    dark.shapes.iter_mut().for_each(|s| s.emitter = s.emitter.take().map(|_| AreaEmitterDesc { radiance: Rgb::ZERO }));
    dark.emitters = with.emitters.clone();
    for backend in backends() {
        let (f, _) = render_checked(&dark, backend, 8, 1, true);
        assert!(f.beauty().iter().all(|p| *p == Rgb::ZERO), "{backend}: light from nowhere");
    }
}

#[test]
fn a_tiny_extremely_bright_light() {
    let mut desc = cornell_box(RES, RES, 0);
    // The ceiling light's power from a sphere of radius 1e-3: radiance 62,500 times higher.
    let r = 1e-3f32;
    let k = 0.25 / (4.0 * r * r);
    for s in &mut desc.shapes {
        if let Some(e) = &mut s.emitter {
            e.radiance = Rgb::ZERO;
        }
    }
    add(&mut desc, sphere(Vec3::new(0.0, 0.9, 0.0), r), diffuse(Rgb::ZERO), Some(Rgb::new(17.0, 12.0, 4.0) * k));
    for backend in backends() {
        for p in [false, true] {
            let mut d = desc.clone();
            if p {
                path(&mut d);
            }
            let (film, stats) = render_checked(&d, backend, 64, 9, true);
            println!(
                "{backend} {}: largest sample {:.3e}, image mean {}, saturated {}",
                if p { "path" } else { "fiveterm" },
                stats.max_sample,
                image_mean(&film),
                film.saturated
            );
            assert!(stats.max_sample.is_finite() && stats.max_sample > 0.0);
        }
    }
}

#[test]
fn degenerate_and_sliver_triangles() {
    let p = vec![
        Vec3::new(-0.5, -0.5, 0.0),
        Vec3::new(0.5, -0.5, 0.0),
        Vec3::new(0.0, 0.5, 0.0),
        Vec3::new(0.0, 0.5, 1e-7),
        Vec3::new(1.0, -0.5, 0.0),
        Vec3::new(0.5, -0.5 + 1e-7, 0.0),
    ];
    let indices = vec![[0, 1, 2], [0, 0, 1], [0, 1, 4], [1, 4, 5], [2, 3, 0], [2, 2, 2], [0, 4, 5]];
    let normals = Some(vec![Vec3::Z, Vec3::Z, Vec3::Z, Vec3::X, Vec3::Z, Vec3::Y]);
    let mesh = TriangleMesh { positions: p, indices, normals, uvs: None };
    let mut desc = cornell_box(RES, RES, 0);
    add(&mut desc, Shape::Mesh(mesh.clone()), diffuse(Rgb::splat(0.5)), None);
    add(&mut desc, Shape::Mesh(TriangleMesh { normals: None, ..mesh.clone() }), glass(1.5, 1.0), None);
    let mut lit = mesh;
    lit.positions.iter_mut().for_each(|v| *v = *v * 0.3 + Vec3::new(0.0, 0.6, -0.5));
    add(&mut desc, Shape::Mesh(lit), diffuse(Rgb::ZERO), Some(Rgb::splat(5.0)));
    render_all(&desc, 16);
}

#[test]
fn a_camera_inside_an_opaque_object_sees_black() {
    let mut desc = cornell_box(RES, RES, 0);
    add(&mut desc, sphere(Vec3::new(0.0, 0.0, 3.9), 0.5), diffuse(Rgb::splat(0.8)), None);
    for backend in backends() {
        for p in [false, true] {
            let mut d = desc.clone();
            if p {
                path(&mut d);
            }
            let (f, _) = render_checked(&d, backend, 16, 1, true);
            assert!(f.beauty().iter().all(|p| *p == Rgb::ZERO), "{backend}: light inside a closed sphere");
        }
    }
}
