//! Skips of work a scene does not need (`caustic::skip`): each fires on a scene that allows it and not on
//! one that does not, saves rays where it leaves rays out, and leaves the image bit-identical to the render
//! with the skip turned off.

mod common;
use caustic::accel::Backend;
use caustic::bsdf::{Conductor, Dielectric};
use caustic::builtin::cornell_box;
use caustic::color::Rgb;
use caustic::film::Film;
use caustic::integrator::FiveTermDesc;
use caustic::integrator::PathParams;
use caustic::light::{AreaLight, Light, LightSet, PointLight};
use caustic::pipeline::skipped::record;
use caustic::pipeline::RenderSettings;
use caustic::render::RenderStats;
use caustic::scene::desc::{IntegratorDesc, SceneDesc};
use caustic::scene::render_scene::RenderScene;
use caustic::skip::{SkipKind, SkipSet};
use glam::Vec3;
use std::sync::Arc;

const SIZE: u32 = 16;

/// The Cornell box with its first sphere a mirror and its second glass: two surfaces without a diffuse lobe.
fn specular_box() -> SceneDesc {
    let mut desc = cornell_box(SIZE, SIZE, 0);
    desc.bsdfs.push(Arc::new(Conductor::mirror(Rgb::splat(0.9))));
    desc.bsdfs.push(Arc::new(Dielectric::new(1.5, 1.0, Rgb::ONE, Rgb::ONE)));
    desc.shapes[6].bsdf = 4;
    desc.shapes[7].bsdf = 5;
    desc
}

/// Renders `spp` samples of `desc` with its integrator and the skips in `no_skip` turned off.
fn render_with(desc: &SceneDesc, no_skip: SkipSet, spp: u32) -> (Film, RenderStats) {
    let mut desc = desc.clone();
    desc.camera.seed = 17;
    if let Some(p) = desc.integrator.get_mut::<FiveTermDesc>() {
        p.caustic_photons = 5_000;
    }
    let settings = RenderSettings::on(Backend::Brute).spp(spp).no_skip(no_skip);
    let r = common::render_with(&desc, &settings);
    (r.film, r.stats)
}

fn assert_identical(a: &Film, b: &Film, what: &str) {
    for y in 0..a.height {
        for x in 0..a.width {
            let bits =
                |f: &Film| (f.mean(x, y).to_array().map(f32::to_bits), f.variance(x, y).to_array().map(f32::to_bits));
            assert_eq!(bits(a), bits(b), "{what}: pixel ({x}, {y}) differs");
            for g in 0..a.groups {
                assert_eq!(a.group_mean(x, y, g), b.group_mean(x, y, g), "{what}: group {g} at ({x}, {y})");
            }
        }
    }
}

/// Rays with the skip and without it, after checking that the images are bit-identical.
fn rays_with_and_without(desc: &SceneDesc, kind: SkipKind) -> (u64, u64) {
    let (skipped, s) = render_with(desc, SkipSet::NONE, 4);
    let (forced, f) = render_with(desc, SkipSet::NONE.with(kind), 4);
    assert_identical(&skipped, &forced, kind.name());
    (s.rays, f.rays)
}

fn kinds(desc: &SceneDesc, no_skip: SkipSet) -> Vec<SkipKind> {
    let scene = RenderScene::build_with(desc, Backend::Brute, &Default::default(), no_skip).expect("scene");
    record(&scene, &desc.integrator, None, no_skip).iter().map(|s| s.kind).collect()
}

#[test]
fn specular_shadow_rays_are_skipped_without_changing_the_image() {
    let path = IntegratorDesc::new(PathParams::default());
    for integrator in [IntegratorDesc::new(FiveTermDesc::default()), path] {
        let mut desc = specular_box();
        desc.integrator = integrator.clone();
        let (skipped, forced) = rays_with_and_without(&desc, SkipKind::SpecularShadowRays);
        println!("{integrator:?}: {skipped} rays with the skip, {forced} without");
        assert!(forced > skipped, "{integrator:?}: forcing traced no extra shadow ray");
        assert!(kinds(&desc, SkipSet::NONE).contains(&SkipKind::SpecularShadowRays));
        assert!(!kinds(&desc, SkipSet::ALL).contains(&SkipKind::SpecularShadowRays));
        // Without specular surfaces there is nothing to skip.
        let mut plain = cornell_box(SIZE, SIZE, 0);
        plain.integrator = integrator;
        let (a, b) = rays_with_and_without(&plain, SkipKind::SpecularShadowRays);
        assert_eq!(a, b);
        assert!(!kinds(&plain, SkipSet::NONE).contains(&SkipKind::SpecularShadowRays));
    }
}

#[test]
fn terms_not_asked_for_are_not_computed() {
    let mut desc = specular_box();
    desc.integrator = IntegratorDesc::new(FiveTermDesc { terms: 0b00011, ..FiveTermDesc::default() });
    let (skipped, forced) = rays_with_and_without(&desc, SkipKind::Terms);
    println!("terms 1, 2: {skipped} rays; all five computed: {forced}");
    assert!(forced > skipped, "computing terms 3-5 traced no extra ray");
    assert!(kinds(&desc, SkipSet::NONE).contains(&SkipKind::Terms));
    // All five asked for: nothing to skip.
    let mut all = specular_box();
    all.integrator = IntegratorDesc::new(FiveTermDesc::default());
    let (a, b) = rays_with_and_without(&all, SkipKind::Terms);
    assert_eq!(a, b);
    assert!(!kinds(&all, SkipSet::NONE).contains(&SkipKind::Terms));
}

#[test]
fn one_light_is_picked_without_the_cdf_and_the_image_is_unchanged() {
    let desc = cornell_box(SIZE, SIZE, 0);
    let (a, b) = rays_with_and_without(&desc, SkipKind::LightSelection);
    assert_eq!(a, b);
    assert!(kinds(&desc, SkipSet::NONE).contains(&SkipKind::LightSelection));
    assert!(!kinds(&desc, SkipSet::NONE.with(SkipKind::LightSelection)).contains(&SkipKind::LightSelection));
    // Two lights with power: the CDF is needed.
    let mut two = desc.clone();
    two.shapes[2].emitter = two.shapes[5].emitter.clone();
    assert!(!kinds(&two, SkipSet::NONE).contains(&SkipKind::LightSelection));
}

#[test]
fn single_light_shortcut_returns_what_the_cdf_returns() {
    let quad = caustic::geometry::Shape::Quad(caustic::geometry::Quad {
        origin: Vec3::ZERO,
        edge_u: Vec3::X,
        edge_v: Vec3::Z,
    });
    let area = |radiance: f32| -> Arc<dyn Light> { Arc::new(AreaLight::new(0, &quad, Rgb::splat(radiance), false)) };
    let point = |i: f32| -> Arc<dyn Light> {
        Arc::new(PointLight { position: Vec3::ZERO, intensity: Rgb::new(i, 0.3 * i, 0.0) })
    };
    let sets =
        [vec![area(3.7)], vec![point(0.1)], vec![area(0.0), point(2.5), area(0.0)], vec![point(0.0), area(1e-30)]];
    let mut us: Vec<f32> = (0..=4096).map(|i| i as f32 / 4096.0).collect();
    us.extend([1.0 - f32::EPSILON / 2.0, 1.0 - f32::EPSILON, f32::MIN_POSITIVE, 0.999_999_9, 1.0]);
    for lights in sets {
        let fast = LightSet::new(lights);
        let index = fast.single().expect("one light has power");
        let slow = fast.clone().without_shortcut();
        assert_eq!(slow.single(), None);
        for &u in &us {
            let (a, b) = (fast.pick(u).expect("a light"), slow.pick(u).expect("a light"));
            assert_eq!((a.0, a.1.to_bits(), a.2.to_bits()), (b.0, b.1.to_bits(), b.2.to_bits()), "u = {u}");
            assert_eq!(a.0, index);
        }
    }
    assert_eq!(LightSet::new(vec![area(1.0), point(1.0)]).single(), None);
    assert_eq!(LightSet::new(vec![area(0.0)]).single(), None);
}

#[test]
fn forced_skips_all_at_once_keep_the_image() {
    let mut desc = specular_box();
    desc.integrator = IntegratorDesc::new(FiveTermDesc { terms: 0b10101, ..FiveTermDesc::default() });
    let (a, _) = render_with(&desc, SkipSet::NONE, 4);
    let (b, _) = render_with(&desc, SkipSet::ALL, 4);
    assert_identical(&a, &b, "all");
}
