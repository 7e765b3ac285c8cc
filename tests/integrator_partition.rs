//! The five terms partition path space: on Cornell boxes without caustic casters (one Lambertian, one with
//! rough conductors, one textured) their sum agrees with the reference path tracer (per-pixel Z-test), each
//! term is
//! non-negative, a term rendered alone equals that term of the full render, and the terms add up to the
//! beauty image.

mod common;
use caustic::accel::Backend;
use caustic::bsdf::{
    Blend, ComplexIor, Conductor, Lambertian, Microfacet, MicrofacetType, RoughConductor, Roughness, Textured,
};
use caustic::builtin::{self, cornell_box};
use caustic::geometry::{Quad, Shape, Sphere};
use caustic::integrator::FiveTermDesc;
use caustic::integrator::PathParams;
use caustic::light::AreaEmitterDesc;
use caustic::plugin::SourceLoc;
use caustic::scene::desc::{IntegratorDesc, SceneDesc, ShapeDesc};
use caustic::texture::{Checkerboard, Texture, UvTransform};
use common::render_desc;
use common::stats::{compare_seeds, traces_no_photons, Batches, SeedFamily};
use glam::{Affine2, Vec2, Vec3};
use std::sync::Arc;

/// The Cornell box with glossy surfaces: a narrow GGX gold sphere (whose direct light needs light and BSDF
/// sampling together), a blend of Lambertian and an anisotropic Beckmann conductor on the other sphere, and
/// a rough white metal floor, so glossy vertices meet glossy vertices. No Dirac lobe: no caustic casters.
fn glossy_box(width: u32, height: u32) -> SceneDesc {
    let mut d = cornell_box(width, height, 0);
    let gold = |kind, au, av| {
        let m = Microfacet::new(kind, au, av, true);
        let ior = ComplexIor { eta: Vec3::new(0.18, 0.42, 1.37), k: Vec3::new(3.42, 2.35, 1.77) };
        RoughConductor::new(m, Some(ior), Vec3::ONE)
    };
    let n = d.bsdfs.len();
    d.bsdfs.push(Arc::new(gold(MicrofacetType::Ggx, 0.08, 0.08)));
    let aniso = gold(MicrofacetType::Beckmann, 0.1, 0.4);
    d.bsdfs.push(Arc::new(Blend::new(0.6, Arc::new(Lambertian::new(Vec3::splat(0.5))), Arc::new(aniso))));
    let floor = Microfacet::new(MicrofacetType::Beckmann, 0.3, 0.3, false);
    d.bsdfs.push(Arc::new(RoughConductor::new(floor, None, Vec3::splat(0.7))));
    d.shapes[6].bsdf = n;
    d.shapes[7].bsdf = n + 1;
    d.shapes[0].bsdf = n + 2;
    d
}

/// The Cornell box with textured parameters, and so a shading frame along `dp_du`: a checkerboard floor; on
/// the left sphere, a blend whose weight is a checkerboard of a Lambertian and a GGX conductor whose
/// anisotropic roughness is one too; on the right sphere, an anisotropic conductor of constant roughness.
fn textured_box(width: u32, height: u32) -> SceneDesc {
    let mut d = cornell_box(width, height, 0);
    let checks = |a: f32, b: f32, scale: f32| -> Arc<dyn Texture> {
        Arc::new(Checkerboard {
            color0: Textured::Constant(Vec3::splat(a)),
            color1: Textured::Constant(Vec3::splat(b)),
            to_uv: UvTransform(Affine2::from_scale(Vec2::splat(scale))),
        })
    };
    let n = d.bsdfs.len();
    d.bsdfs.push(Arc::new(Lambertian::new(Textured::Texture(checks(0.8, 0.15, 4.0)))));
    let rough = Roughness {
        kind: MicrofacetType::Ggx,
        alpha_u: Textured::Texture(checks(0.05, 0.3, 3.0)),
        alpha_v: Textured::Constant(0.2),
        sample_visible: true,
    };
    let metal = RoughConductor::new(rough, None, Vec3::new(0.9, 0.8, 0.5));
    let weight = Textured::Texture(checks(0.2, 0.9, 2.0));
    d.bsdfs.push(Arc::new(Blend::new(weight, Arc::new(Lambertian::new(Vec3::splat(0.6))), Arc::new(metal))));
    let aniso = Microfacet::new(MicrofacetType::Beckmann, 0.05, 0.5, true);
    d.bsdfs.push(Arc::new(RoughConductor::new(aniso, None, Vec3::splat(0.8))));
    d.shapes[0].bsdf = n;
    d.shapes[6].bsdf = n + 1;
    d.shapes[7].bsdf = n + 2;
    d.with_uv = true;
    d
}

/// A very narrow GGX conductor floor (alpha 0.03, white metal) under a 1 x 1 light, the camera looking at
/// the light's reflection, beside a Lambertian wall: the direct light of glossy vertices, mostly carried by
/// the BSDF sample's share (the lobe is narrower than the light), dominates the image, so every part of its
/// estimate shows.
fn glossy_highlight(width: u32, height: u32) -> SceneDesc {
    let quad = |origin: Vec3, edge_u: Vec3, edge_v: Vec3, bsdf: usize, light: Option<Vec3>| ShapeDesc {
        shape: Shape::Quad(Quad { origin, edge_u, edge_v }),
        bsdf,
        emitter: light.map(|radiance| AreaEmitterDesc { radiance }),
        flip_normals: false,
        uv: Default::default(),
        loc: SourceLoc::default(),
    };
    let floor = Microfacet::new(MicrofacetType::Ggx, 0.03, 0.03, true);
    SceneDesc {
        shapes: vec![
            // Floor at y = 0 facing up, a wall at z = -2 facing +z, a 1 x 1 light at y = 1.5 facing down.
            quad(Vec3::new(-3.0, 0.0, 3.0), Vec3::new(6.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -6.0), 0, None),
            quad(Vec3::new(-3.0, 0.0, -2.0), Vec3::new(6.0, 0.0, 0.0), Vec3::new(0.0, 3.0, 0.0), 1, None),
            quad(
                Vec3::new(-0.15, 1.5, -0.15),
                Vec3::new(0.3, 0.0, 0.0),
                Vec3::new(0.0, 0.0, 0.3),
                2,
                Some(Vec3::splat(40.0)),
            ),
        ],
        bsdfs: vec![
            Arc::new(RoughConductor::new(floor, None, Vec3::splat(0.9))),
            builtin::diffuse(Vec3::splat(0.6)),
            builtin::diffuse(Vec3::ZERO),
        ],
        groups: Vec::new(),
        instances: Vec::new(),
        with_uv: false,
        emitters: Vec::new(),
        camera: builtin::camera(Vec3::new(0.0, 1.5, 3.0), Vec3::new(0.0, 0.0, 1.0), 40.0, width, height, 0),
        integrator: IntegratorDesc::new(FiveTermDesc::default()),
    }
}

/// Seeds of every partition check: each renders a quarter of the samples the one seed rendered before.
const SEEDS: [u64; 4] = [1, 2, 3, 4];

/// Samples per seed and render. The 2% mutant's combined scale Z-score at these samples is about 12 for the
/// Lambertian box, 7 for the textured one and 5 for the glossy one, which takes twice as many (about 7 then)
/// to clear the level's 4.1 with room.
const SPP: u32 = 256;

/// False-rejection rate of one partition check over all its seeds (per pixel channel and the image mean
/// per channel, Sidak-corrected over them and the seeds): 1e-4; over this file's 8 checks, 8e-4.
const ALPHA: f64 = 1e-4;

/// `desc` rendered on every seed (salted, so that two renders compared never share a seed).
fn render_seeds(desc: &SceneDesc, salt: u64) -> Vec<Batches> {
    render_seeds_at(desc, salt, SPP)
}

fn render_seeds_at(desc: &SceneDesc, salt: u64, spp: u32) -> Vec<Batches> {
    SEEDS.iter().map(|&s| Batches::render(desc, Backend::Brute, 1, spp, 1000 * salt + s)).collect()
}

/// The partition check over the seeds at `ALPHA`: per seed, per-pixel Z-tests (Mitsuba's image
/// regression) and the image mean per channel; over all seeds, the scale test (weighted by the other seeds'
/// renders `pilot`, the real ones, so that a light too bright or too dim shows however few pixels carry it). The scenes trace no photons (checked), so every sample is independent and the films' own
/// variances are honest.
fn partition_verdict(a: &[Batches], b: &[Batches], pilot: (&[Batches], &[Batches])) -> SeedFamily {
    compare_seeds(a, b, pilot, ALPHA)
}

fn rejected(verdict: &SeedFamily) -> bool {
    verdict.rejects()
}

/// The five terms of `five` against the path tracer, and the same with its lights 2% too bright, which the
/// same check must reject where `has_power` (the glossy highlight's noise is a few BSDF-sampled paths to
/// the light: at these samples its combined scale Z-score for 2% is about 2, below the level's 4.1).
fn five_term_sum_matches_path_tracer(five: SceneDesc, spp: u32, has_power: bool) {
    let mut five = five;
    five.integrator = IntegratorDesc::new(FiveTermDesc::default());
    let mut path = five.clone();
    path.integrator = IntegratorDesc::new(PathParams::default());
    assert!(traces_no_photons(&five));
    let (real, reference) = (render_seeds_at(&five, 1, spp), render_seeds_at(&path, 2, spp));
    let verdict = partition_verdict(&real, &reference, (&real, &reference));
    println!("five terms against the path tracer: {verdict:#?}");
    assert!(!rejected(&verdict), "{verdict:#?}");
    let mut bright = five.clone();
    bright.shapes.iter_mut().filter_map(|s| s.emitter.as_mut()).for_each(|e| e.radiance *= 1.02);
    let mutant = partition_verdict(&render_seeds_at(&bright, 3, spp), &reference, (&real, &reference));
    println!("lights 2% too bright: {mutant:#?}");
    assert!(!has_power || rejected(&mutant), "the check cannot tell lights 2% too bright apart: {mutant:#?}");
}

#[test]
fn five_term_sum_matches_path_tracer_lambertian() {
    five_term_sum_matches_path_tracer(cornell_box(20, 20, 0), SPP, true);
}

#[test]
fn five_term_sum_matches_path_tracer_glossy() {
    five_term_sum_matches_path_tracer(glossy_box(20, 20), 2 * SPP, true);
    five_term_sum_matches_path_tracer(glossy_highlight(16, 16), SPP, false);
}

#[test]
fn five_term_sum_matches_path_tracer_textured() {
    five_term_sum_matches_path_tracer(textured_box(20, 20), SPP, true);
}

/// With a fixed number of bounces (where the glossy vertices' BSDF samples are drawn even though the level
/// ends) and with the report's fixed roulette, against the path tracer's equivalent depth where there is one.
#[test]
fn glossy_partition_holds_under_every_termination() {
    let five = glossy_highlight(12, 12);
    let path = |max_depth| SceneDesc {
        integrator: IntegratorDesc::new(PathParams { max_depth, rr_depth: 5, hide_emitters: false }),
        ..five.clone()
    };
    let with = |p: FiveTermDesc| SceneDesc { integrator: IntegratorDesc::new(p), ..five.clone() };
    assert!(traces_no_photons(&five));
    // `max_bounces` N counts non-delta vertices; without Dirac lobes that is path length N + 1 (segments).
    let mut one_bounce = None;
    for (n, depth) in [(1, 2), (2, 3)] {
        let a = render_seeds(&with(FiveTermDesc { max_bounces: Some(n), ..FiveTermDesc::default() }), 4 + n as u64);
        let b = render_seeds(&path(depth), 6 + n as u64);
        let verdict = partition_verdict(&a, &b, (&a, &b));
        println!("max_bounces {n}: {verdict:#?}");
        assert!(!rejected(&verdict), "max_bounces {n}: {verdict:#?}");
        match one_bounce.take() {
            None => one_bounce = Some(a),
            Some(one) => {
                // The check has power: one bounce against two (a bounce lost) is rejected.
                let mutant = partition_verdict(&one, &b, (&a, &b));
                assert!(rejected(&mutant), "one bounce passes for two: {mutant:#?}");
            }
        }
    }
    // Three shadow rays per vertex: the power heuristic over the sample counts.
    let three = render_seeds(&with(FiveTermDesc { shadow_rays: 3, ..FiveTermDesc::default() }), 9);
    let reference = render_seeds(&path(-1), 10);
    let verdict = partition_verdict(&three, &reference, (&three, &reference));
    println!("shadow_rays 3: {verdict:#?}");
    assert!(!rejected(&verdict), "shadow_rays 3: {verdict:#?}");
    let rr = render_seeds(&with(FiveTermDesc { rr_termination: Some(0.3), ..FiveTermDesc::default() }), 11);
    let verdict = partition_verdict(&rr, &reference, (&rr, &reference));
    println!("rr 0.3: {verdict:#?}");
    assert!(!rejected(&verdict), "rr 0.3: {verdict:#?}");
}

fn terms_are_disjoint_and_sum_to_the_whole(desc: SceneDesc) {
    let full = render_desc(&desc, Backend::Brute, 8, 5);
    let (w, h) = (full.width, full.height);
    for term in 1..=5u8 {
        let mut single = desc.clone();
        single.integrator = IntegratorDesc::new(FiveTermDesc { terms: 1 << (term - 1), ..FiveTermDesc::default() });
        let alone = render_desc(&single, Backend::Brute, 8, 5);
        for y in 0..h {
            for x in 0..w {
                let g = full.group_mean(x, y, term as usize - 1);
                assert!(g.min_element() >= 0.0, "term {term} negative at ({x}, {y}): {g}");
                assert_eq!(alone.mean(x, y), g, "term {term} alone differs from the full render at ({x}, {y})");
            }
        }
    }
    for y in 0..h {
        for x in 0..w {
            let sum: glam::Vec3 = (0..5).map(|g| full.group_mean(x, y, g)).sum();
            let m = full.mean(x, y);
            assert!((sum - m).abs().max_element() <= 1e-5 * m.max_element().max(1e-3), "({x}, {y}): {sum} vs {m}");
        }
    }
}

#[test]
fn terms_are_disjoint_and_sum_to_the_whole_lambertian() {
    terms_are_disjoint_and_sum_to_the_whole(cornell_box(16, 16, 0));
}

/// The glossy box with a mirror sphere too, so every term (the photon map's included) has work.
#[test]
fn terms_are_disjoint_and_sum_to_the_whole_glossy() {
    let mut d = glossy_box(16, 16);
    d.bsdfs.push(Arc::new(Conductor::mirror(Vec3::ONE)));
    let mut mirror = d.shapes[6].clone();
    mirror.shape = Shape::Sphere(Sphere { center: Vec3::new(0.3, 0.3, -0.4), radius: 0.25 });
    mirror.bsdf = d.bsdfs.len() - 1;
    d.shapes.push(mirror);
    terms_are_disjoint_and_sum_to_the_whole(d);
}

/// The textured box with a mirror sphere too.
#[test]
fn terms_are_disjoint_and_sum_to_the_whole_textured() {
    let mut d = textured_box(16, 16);
    d.bsdfs.push(Arc::new(Conductor::mirror(Vec3::ONE)));
    let mut mirror = d.shapes[6].clone();
    mirror.shape = Shape::Sphere(Sphere { center: Vec3::new(0.3, 0.3, -0.4), radius: 0.25 });
    mirror.bsdf = d.bsdfs.len() - 1;
    d.shapes.push(mirror);
    terms_are_disjoint_and_sum_to_the_whole(d);
}
