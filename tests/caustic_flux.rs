//! The photon pass conserves flux: emitted photon flux sums to the lights' power (exactly for one light,
//! within the multinomial error for several), aiming at the casters changes no expected caustic flux,
//! stored flux never exceeds the emitted, and the pass is independent of the thread count.

use caustic::accel::Backend;
use caustic::builtin::glass_sphere_caustic;
use caustic::color::Rgb;
use caustic::geometry::{Shape, Sphere};
use caustic::light::Spot;
use caustic::light::{Directional, PointLight, SceneSphere, SpotLight};
use caustic::photon::{plan, trace_photons_with, Casters, Photon, PhotonMap, TraceOptions};
use caustic::scene::desc::EmitterDesc;
use caustic::scene::render_scene::RenderScene;
use glam::{DVec3, Mat3, Vec3};

const UNAIMED: TraceOptions = TraceOptions { store_direct: false, aim: false };

fn scene_with_point_light() -> RenderScene {
    scene_with_light(None)
}

/// The glass sphere's scene with a point light besides its area light, or a spot light pointing at the
/// sphere whose cone is about as wide as the sphere seen from it.
fn scene_with_light(spot: Option<f32>) -> RenderScene {
    let mut desc = glass_sphere_caustic(8, 8, 1);
    let position = Vec3::new(1.5, 2.0, 0.5);
    let spot = spot.map(|cutoff_deg| {
        let z = (Vec3::new(0.0, 0.5, 0.0) - position).normalize();
        let x = z.any_orthonormal_vector();
        Spot {
            frame: Mat3::from_cols(x, z.cross(x), z),
            cutoff: cutoff_deg.to_radians(),
            beam: 0.5 * cutoff_deg.to_radians(),
        }
    });
    let intensity = Rgb::new(0.1, 0.4, 0.05);
    desc.emitters.push(match spot {
        Some(spot) => EmitterDesc::new(SpotLight { position, intensity, spot }),
        None => EmitterDesc::new(PointLight { position, intensity }),
    });
    RenderScene::build(&desc, Backend::Brute).expect("scene")
}

#[test]
fn one_light_emits_exactly_its_power() {
    let scene = RenderScene::build(&glass_sphere_caustic(8, 8, 1), Backend::Brute).expect("scene");
    let n = 50_000;
    let pass = trace_photons_with(&scene, &Casters::default(), n, 0, 1, UNAIMED);
    let power = scene.lights.total_power();
    println!("emitted flux {} vs power {power}", pass.emitted_flux);
    assert_eq!(pass.emitted, n);
    assert!((pass.emitted_flux - power).abs().max_element() <= 1e-4 * power.max_element());
}

#[test]
fn several_lights_emit_their_total_power() {
    let scene = scene_with_point_light();
    let n = 200_000u64;
    let pass = trace_photons_with(&scene, &Casters::default(), n, 0, 2, UNAIMED);
    let lights = &scene.lights;
    let power: DVec3 = lights.lights.iter().map(|l| l.power().as_dvec3()).sum();
    // Light i is picked with probability p_i and then carries Phi_i / (p_i N): the sum has variance
    // (sum Phi_i^2 / p_i - Phi^2) / N per channel.
    let second: DVec3 =
        lights.lights.iter().enumerate().map(|(i, l)| l.power().as_dvec3().powf(2.0) / lights.pmf(i) as f64).sum();
    let sigma = ((second - power * power) / n as f64).max(DVec3::ZERO).powf(0.5);
    let err = (pass.emitted_flux.as_dvec3() - power).abs();
    println!("emitted flux {} vs power {power}, sigma {sigma}", pass.emitted_flux);
    assert!(sigma.max_element() > 0.0);
    // 4 sigma, two-sided 6.3e-5 per channel; with the 9 channels of the aiming check below, 7.6e-4 for the
    // file's 12 Gaussian comparisons (fixed seeds: the rate is of the streams, not of a lucky seed).
    assert!(err.cmple(4.0 * sigma + 1e-6 * power).all(), "error {err} sigma {sigma}");
}

/// Sum of stored flux and its standard error, from the photons (at most one stored per emitted photon here,
/// the floor being purely diffuse and the light black).
fn stored_stats(map: &PhotonMap, n: u64) -> (DVec3, DVec3) {
    let s: DVec3 = map.photons().iter().map(|p| p.flux().as_dvec3()).sum();
    let s2: DVec3 = map.photons().iter().map(|p: &Photon| p.flux().as_dvec3().powf(2.0)).sum();
    (s, (s2 - s * s / n as f64).max(DVec3::ZERO).powf(0.5))
}

#[test]
fn aiming_keeps_the_caustic_flux_and_stored_flux_stays_below_emitted() {
    for spot in [None, Some(12.0)] {
        aiming_keeps_the_caustic_flux(scene_with_light(spot));
    }
    // A distant light instead, from above and to the side.
    let mut desc = glass_sphere_caustic(8, 8, 1);
    let direction = Vec3::new(-0.3, -1.0, 0.2).normalize();
    desc.emitters.push(EmitterDesc::new(Directional::new(direction, Rgb::new(0.5, 0.2, 0.1), SceneSphere::default())));
    aiming_keeps_the_caustic_flux(RenderScene::build(&desc, Backend::Brute).expect("scene"));
    // A sphere light in place of the quad, with a second glass sphere whose cap of the light overlaps the
    // first's: the points are drawn from the caps' mixture, whose density must sum over both.
    let mut desc = glass_sphere_caustic(8, 8, 1);
    desc.shapes[2].shape = Shape::Sphere(Sphere { center: Vec3::new(-1.6, 1.7, 0.0), radius: 0.3 });
    let mut second = desc.shapes[1].clone();
    second.shape = Shape::Sphere(Sphere { center: Vec3::new(0.3, 0.35, 1.0), radius: 0.35 });
    desc.shapes.push(second);
    aiming_keeps_the_caustic_flux(RenderScene::build(&desc, Backend::Brute).expect("scene"));
}

fn aiming_keeps_the_caustic_flux(scene: RenderScene) {
    let params = caustic::integrator::FiveTermDesc::default();
    let casters = plan(&scene, &params.caustics(), 1).expect("the sphere is a caster");
    let (na, nu) = (200_000, 2_000_000);
    let aimed = trace_photons_with(&scene, &casters, na, 0, 3, TraceOptions::default());
    let plain = trace_photons_with(&scene, &casters, nu, 0, 4, UNAIMED);
    let (sa, ea) = stored_stats(&aimed.map, na);
    let (su, eu) = stored_stats(&plain.map, nu);
    println!(
        "aimed: {} stored / {} wasted, flux {sa} +- {ea}; unaimed: {} stored / {} wasted, flux {su} +- {eu}",
        aimed.stored, aimed.wasted, plain.stored, plain.wasted
    );
    let sigma = (ea * ea + eu * eu).powf(0.5);
    assert!((sa - su).abs().cmple(4.0 * sigma).all(), "aimed {sa} vs unaimed {su}, sigma {sigma}");
    // Aiming wastes far fewer photons.
    assert!(aimed.stored as f64 / na as f64 > 5.0 * plain.stored as f64 / nu as f64);
    for p in [&aimed, &plain] {
        let stored = p.map.total_flux();
        assert!(stored.cmple(p.emitted_flux).all() && stored.cmpgt(Vec3::ZERO).all(), "{stored} vs {}", p.emitted_flux);
        assert_eq!(p.stored + p.wasted, p.emitted);
    }
    assert!(plain.emitted_flux.cmple(scene.lights.total_power() * 1.01).all());
}

#[test]
fn photon_pass_is_independent_of_the_thread_count() {
    let scene = scene_with_point_light();
    let casters = plan(&scene, &caustic::integrator::FiveTermDesc::default().caustics(), 1).expect("caster");
    let run = |threads| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
        pool.install(|| trace_photons_with(&scene, &casters, 30_000, 2, 9, TraceOptions::default()))
    };
    let (a, b) = (run(1), run(2));
    assert_eq!(a.map.photons(), b.map.photons());
    assert_eq!((a.stored, a.wasted, a.emitted_flux), (b.stored, b.wasted, b.emitted_flux));
}

#[test]
fn memory_of_a_million_photons() {
    let photons: Vec<Photon> = (0..1_000_000u32)
        .map(|i| {
            let x = (i as f32 * 0.618_034).fract();
            Photon::new(Vec3::new(x, (i as f32 * 1e-6).fract(), 0.0), Vec3::Z, Vec3::Z, Rgb::ONE)
        })
        .collect();
    let map = PhotonMap::build(photons);
    println!("1M photons: {} bytes ({} per photon)", map.bytes(), map.bytes() / map.len());
    assert_eq!(map.len(), 1_000_000);
    assert!(map.bytes() <= 32 * 1_000_000);
}
