//! The light tree (pbrt-v4's `BVHLightSampler`): at random receiving points over random sets of point,
//! spot and area lights (spheres, quads, folded meshes, some flipped, some dark) with lights at infinity
//! beside them, the pick's pmf sums to the probability that a pick succeeds (1 but where no light of a
//! branch can reach the point), its frequencies match it (chi-square, with two mutants rejected), the pmf a
//! pick returns is the one computed apart to the last bit, no light that can reach a point is cut and none
//! that cannot is picked; the many-light scene renders to the power pick's mean with `path` and the
//! five-term split, `direct` to BSDF sampling alone's, and its image does not depend on threads or ranges.

mod common;
use caustic::accel::Backend;
use caustic::color::Rgb;
use caustic::geometry::{Geometry, Quad, Shape, Sphere, TriangleMesh};
use caustic::integrator::{DirectLighting, FiveTermDesc, PathParams};
use caustic::light::{
    AreaLight, Constant, Directional, Light, LightContext, LightSet, PointLight, SceneSphere, Spot, SpotLight,
};
use caustic::pipeline::{render, RenderSettings};
use caustic::scene::desc::{IntegratorDesc, SceneDesc};
use caustic::skip::{SkipKind, SkipSet};
use common::chi2::{chi2_sf, pearson};
use common::render_range;
use common::stats::{compare_renders, Batches, Comparison, PixelNoise};
use glam::{Mat3, Vec2, Vec3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use std::path::Path;
use std::sync::Arc;

fn unit(rng: &mut Pcg64) -> Vec3 {
    loop {
        let v = Vec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
        if v.length_squared() > 0.01 && v.length_squared() <= 1.0 {
            return v.normalize();
        }
    }
}

fn in_box(rng: &mut Pcg64, half: f32) -> Vec3 {
    Vec3::new(rng.random_range(-half..half), rng.random_range(-half..half), rng.random_range(-half..half))
}

/// `n` random bounded lights in a box of half-size 4, in turn an area light on a quad, a sphere or a
/// folded two-triangle mesh, a point and a spot light, every seventh dark; with `infinite` a constant and
/// a directional light too.
fn random_lights(seed: u64, n: usize, infinite: bool) -> (Geometry, Vec<Arc<dyn Light>>) {
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut shapes = Vec::new();
    let mut lights: Vec<Arc<dyn Light>> = Vec::new();
    for i in 0..n {
        let c = in_box(&mut rng, 4.0);
        let power = Rgb::splat(10f32.powf(rng.random_range(-1.0..1.0)));
        let power = if i % 7 == 6 { Rgb::ZERO } else { power };
        let shape = match i % 5 {
            0 => Some(Shape::Quad(Quad {
                origin: c,
                edge_u: unit(&mut rng) * rng.random_range(0.05..0.6),
                edge_v: unit(&mut rng) * rng.random_range(0.05..0.6),
            })),
            1 => Some(Shape::Sphere(Sphere { center: c, radius: rng.random_range(0.02..0.4) })),
            2 => {
                let (a, b) = (unit(&mut rng) * 0.3, unit(&mut rng) * 0.3);
                let positions = vec![c, c + a, c + b, c - a + 0.2 * b.cross(a)];
                Some(Shape::Mesh(TriangleMesh {
                    positions,
                    indices: vec![[0, 1, 2], [0, 2, 3]],
                    normals: None,
                    uvs: None,
                }))
            }
            3 => {
                lights.push(Arc::new(PointLight { position: c, intensity: power }));
                None
            }
            _ => {
                let z = unit(&mut rng);
                let x = z.any_orthonormal_vector();
                let cutoff = rng.random_range(0.1..2.5f32);
                let beam = if i % 10 == 4 { cutoff } else { cutoff * rng.random_range(0.0..1.0f32) };
                let spot = Spot { frame: Mat3::from_cols(x, z.cross(x), z), cutoff, beam };
                lights.push(Arc::new(SpotLight { position: c, intensity: power, spot }));
                None
            }
        };
        if let Some(shape) = shape {
            let flip = rng.random::<bool>();
            lights.push(Arc::new(AreaLight::new(shapes.len() as u32, &shape, power, flip)));
            shapes.push(shape);
        }
    }
    if infinite {
        let sphere = SceneSphere { centre: Vec3::ZERO, radius: 8.0 };
        lights.insert(n / 2, Arc::new(Constant { radiance: Rgb::splat(0.002), sphere }));
        lights.push(Arc::new(Directional::new(Vec3::new(0.2, -1.0, 0.1).normalize(), Rgb::splat(0.05), sphere)));
    }
    (Geometry::new(shapes), lights)
}

/// A receiving point in a box of half-size 5, on a surface with a random normal three times in four.
fn random_context(rng: &mut Pcg64) -> LightContext {
    let p = in_box(rng, 5.0);
    if rng.random_range(0..4) == 0 {
        LightContext::at(p)
    } else {
        LightContext::on_surface(p, unit(rng))
    }
}

/// The set of `random_lights(seed, n, infinite)`, picking by the tree.
fn tree_set(seed: u64, n: usize, infinite: bool) -> (Geometry, LightSet) {
    let (geometry, lights) = random_lights(seed, n, infinite);
    let set = LightSet::new(lights).with_tree_if_many(&geometry);
    assert!(set.tree().is_some(), "{n} bounded lights make a tree");
    (geometry, set)
}

#[test]
fn a_pick_with_a_choice_uses_the_tree_and_one_light_keeps_the_shortcut() {
    let quad = Shape::Quad(Quad { origin: Vec3::new(-0.5, 2.0, -0.5), edge_u: Vec3::X, edge_v: Vec3::Z });
    let geometry = Geometry::new(vec![quad.clone()]);
    let area = |power: f32| Arc::new(AreaLight::new(0, &quad, Rgb::splat(power), false)) as Arc<dyn Light>;
    let point = |power: f32| {
        Arc::new(PointLight { position: Vec3::new(1.0, 1.0, 0.0), intensity: Rgb::splat(power) }) as Arc<dyn Light>
    };
    let sphere = SceneSphere { centre: Vec3::ZERO, radius: 8.0 };
    let sky = || Arc::new(Constant { radiance: Rgb::splat(0.01), sphere }) as Arc<dyn Light>;
    let sun = || Arc::new(Directional::new(Vec3::NEG_Y, Rgb::ONE, sphere)) as Arc<dyn Light>;
    let set = |lights: Vec<Arc<dyn Light>>| LightSet::new(lights).with_tree_if_many(&geometry);
    assert!(set(vec![area(1.0)]).tree().is_none(), "one light has a tree");
    assert!(set(vec![area(1.0), point(0.0)]).tree().is_none(), "one light with power has a tree");
    assert!(set(vec![sky(), sun()]).tree().is_none(), "lights at infinity alone have a tree");
    assert!(set(vec![area(1.0), point(1.0)]).tree().is_some(), "two lights with power have no tree");
    // Beside the tree, each of n lights at infinity has 1 / (n + 1), whatever its power (pbrt-v4).
    let ctx = LightContext::on_surface(Vec3::ZERO, Vec3::Y);
    for (lights, share) in [(vec![area(1.0), sky()], 0.5), (vec![sky(), area(100.0), sun()], 1.0 / 3.0)] {
        let s = set(lights);
        assert!(s.tree().is_some());
        for i in (0..s.lights.len()).filter(|&i| s.get(i).bounds(&geometry).is_none()) {
            assert_eq!(s.pmf_at(i, &ctx), share, "light {i} at infinity");
        }
        let picks = (0..1000).filter_map(|k| s.pick_at((k as f32 + 0.5) / 1000.0, &ctx)).collect::<Vec<_>>();
        let area_picks = picks.iter().filter(|p| s.get(p.0).bounds(&geometry).is_some()).count();
        assert_eq!(area_picks as f32, (1000.0 * (1.0 - share * (s.lights.len() - 1) as f32)).round());
    }
    // Without a tree the pick is the power pick's.
    let s = set(vec![area(1.0), point(0.0)]);
    for k in 0..100 {
        let u = (k as f32 + 0.5) / 100.0;
        assert_eq!(s.pick_at(u, &ctx), s.pick(u));
    }
    assert!((0..s.lights.len()).all(|i| s.pmf_at(i, &ctx) == s.pmf(i)));
}

/// Over `m` stratified numbers, the fraction for which a pick at `ctx` succeeds and the number of changes
/// between success and failure from one to the next.
fn picked_fraction(set: &LightSet, ctx: &LightContext, m: u32) -> (f64, u32) {
    let picked: Vec<bool> = (0..m).map(|k| set.pick_at((k as f32 + 0.5) / m as f32, ctx).is_some()).collect();
    let changes = picked.windows(2).filter(|w| w[0] != w[1]).count() as u32;
    (picked.iter().filter(|&&p| p).count() as f64 / m as f64, changes)
}

#[test]
fn pmf_sums_to_the_picked_fraction_and_equals_the_picks_to_the_last_bit() {
    let mut rng = Pcg64::seed_from_u64(7);
    let m = 1 << 14;
    let (mut contexts, mut whole) = (0, 0);
    for (seed, n, infinite) in [(2, 19, false), (3, 300, true), (4, 1000, false), (5, 64, true)] {
        let (_, set) = tree_set(seed, n, infinite);
        for _ in 0..200 {
            let ctx = random_context(&mut rng);
            let sum: f64 = (0..set.lights.len()).map(|i| set.pmf_at(i, &ctx) as f64).sum();
            // Each light's numbers are one interval of the length of its pmf: the stratified count misses
            // at most one stratum per change.
            let (fraction, changes) = picked_fraction(&set, &ctx, m);
            let slack = (changes + 1) as f64 / m as f64 + 1e-4;
            assert!(sum <= 1.0 + 1e-4, "n {n}: pmf sums to {sum} at {ctx:?}");
            assert!((sum - fraction).abs() <= slack, "n {n}: pmf sums to {sum}, {fraction} picked at {ctx:?}");
            contexts += 1;
            if changes == 0 && fraction == 1.0 {
                assert!((sum - 1.0).abs() < 1e-4, "n {n}: every pick succeeds, yet pmf sums to {sum} at {ctx:?}");
                whole += 1;
            }
            for _ in 0..50 {
                if let Some((i, pmf, u)) = set.pick_at(rng.random(), &ctx) {
                    assert_eq!(pmf.to_bits(), set.pmf_at(i, &ctx).to_bits(), "n {n}: light {i} at {ctx:?}");
                    assert!(pmf > 0.0 && (0.0..1.0).contains(&u));
                }
            }
        }
    }
    // Both kinds of points occur: the test is not vacuous.
    assert!(whole > 50 && contexts - whole > 50, "{whole} of {contexts} points pick a light every time");
}

/// Pearson's p-value of `counts` against the distribution `pmf` normalised (pooled below 5 expected).
fn chi2_p(counts: &[u64], pmf: &[f64]) -> f64 {
    let total: u64 = counts.iter().sum();
    let sum: f64 = pmf.iter().sum();
    let expected: Vec<f64> = pmf.iter().map(|p| p / sum * total as f64).collect();
    match pearson(counts, &expected) {
        Ok((stat, dof)) => chi2_sf(stat, dof),
        Err(_) => 0.0,
    }
}

#[test]
fn picks_follow_the_pmf_and_mutants_are_rejected() {
    let (_, set) = tree_set(11, 200, true);
    let mut rng = Pcg64::seed_from_u64(12);
    let contexts: Vec<LightContext> = (0..6).map(|_| random_context(&mut rng)).collect();
    let level = 1.0 - (1.0 - 1e-3f64).powf(1.0 / contexts.len() as f64);
    let samples = 400_000;
    for ctx in &contexts {
        let mut counts = vec![0u64; set.lights.len()];
        for _ in 0..samples {
            if let Some((i, _, _)) = set.pick_at(rng.random(), ctx) {
                counts[i] += 1;
            }
        }
        let pmf: Vec<f64> = (0..set.lights.len()).map(|i| set.pmf_at(i, ctx) as f64).collect();
        let p = chi2_p(&counts, &pmf);
        assert!(p > level, "frequencies differ from the pmf at {ctx:?}: p = {p:.3e}");
        // The likeliest light's pmf 10% too high.
        let top = (0..pmf.len()).max_by(|&a, &b| pmf[a].total_cmp(&pmf[b])).expect("lights");
        let mut high = pmf.clone();
        high[top] *= 1.1;
        assert!(chi2_p(&counts, &high) < level, "pmf x 1.1 of the likeliest light not rejected at {ctx:?}");
        // A wrong bit trail: the likeliest light takes the pmf of the next likeliest and vice versa.
        let second = (0..pmf.len()).filter(|&i| i != top).max_by(|&a, &b| pmf[a].total_cmp(&pmf[b])).expect("two");
        let mut swapped = pmf.clone();
        swapped.swap(top, second);
        if pmf[top] > 1.02 * pmf[second] {
            assert!(chi2_p(&counts, &swapped) < level, "swapped pmfs not rejected at {ctx:?}");
        }
    }
}

/// True when some of 512 samples of `light` from `ctx` bring light.
fn reaches(light: &dyn Light, geometry: &Geometry, ctx: &LightContext, rng: &mut Pcg64) -> bool {
    (0..512).any(|_| {
        light.sample_li(geometry, ctx, rng.random(), Vec2::new(rng.random(), rng.random())).is_some_and(|s| {
            s.li.max_element() > 0.0
                && s.pdf > 0.0
                && s.pdf.is_finite()
                && (ctx.n == Vec3::ZERO || s.wi.dot(ctx.n) != 0.0)
        })
    })
}

#[test]
fn lights_are_cut_exactly_where_they_cannot_reach() {
    let mut rng = Pcg64::seed_from_u64(21);
    let (mut cut, mut dark) = (0, 0);
    for (seed, n) in [(22, 40), (23, 400)] {
        let (geometry, set) = tree_set(seed, n, true);
        for _ in 0..150 {
            let ctx = random_context(&mut rng);
            let mut zero = vec![false; set.lights.len()];
            for (i, zero) in zero.iter_mut().enumerate() {
                let light = set.get(i);
                let Some(bounds) = light.bounds(&geometry) else { continue };
                let importance = bounds.importance(&ctx);
                if reaches(light, &geometry, &ctx, &mut rng) {
                    assert!(importance > 0.0, "light {i} ({}) reaches {ctx:?} with importance 0", light.plugin());
                    assert!(set.pmf_at(i, &ctx) > 0.0, "light {i} ({}) reaches {ctx:?}, pmf 0", light.plugin());
                }
                if importance == 0.0 || light.power() == Rgb::ZERO {
                    assert_eq!(set.pmf_at(i, &ctx), 0.0, "light {i} ({}) cannot reach {ctx:?}", light.plugin());
                    *zero = true;
                    cut += (light.power() != Rgb::ZERO) as u32;
                    dark += (light.power() == Rgb::ZERO) as u32;
                }
            }
            for _ in 0..2000 {
                if let Some((i, _, _)) = set.pick_at(rng.random(), &ctx) {
                    assert!(!zero[i], "light {i} ({}) picked at {ctx:?}, where it cannot reach", set.get(i).plugin());
                }
            }
        }
    }
    // One-sided quads and meshes behind the point, spots pointing away: the test is not vacuous.
    assert!(cut > 500 && dark > 500, "only {cut} lights cut, {dark} dark");
}

/// The many-light scene of `scenes/` at 32x24 with `integrator`.
fn many_lights(integrator: IntegratorDesc) -> SceneDesc {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/many_lights.xml");
    let defines = [("res_x", "32"), ("res_y", "24")].map(|(k, v)| (k.to_string(), v.to_string()));
    let mut desc = caustic::loader::load_scene(&path, &defines).expect("scenes/many_lights.xml");
    desc.integrator = integrator;
    desc
}

/// The path tracer with the emitters hidden from the camera: their sub-pixel images would be most of
/// the film's noise, and the same under any light pick.
fn path() -> IntegratorDesc {
    IntegratorDesc::new(PathParams { hide_emitters: true, ..PathParams::default() })
}

/// `count` batches of `spp` samples of `desc`, with the skips of `no_skip` off.
fn batches(desc: &SceneDesc, no_skip: SkipSet, count: u32, spp: u32, seed: u64) -> Batches {
    let mut desc = desc.clone();
    desc.camera.seed = seed;
    let films = (0..count)
        .map(|k| {
            let settings = RenderSettings { no_skip, ..RenderSettings::on(Backend::Octree).samples(k * spp, spp) };
            let r = render(&desc, &settings, None).expect("render");
            assert_eq!(r.scene.lights.tree().is_some(), !no_skip.contains(SkipKind::LightTree));
            assert_eq!(r.photons.emitted, 0, "the per-sample noise is honest without photons");
            r.film
        })
        .collect();
    Batches { films }
}

/// The same scene with every emitter `scale` times as bright.
fn brighter(desc: &SceneDesc, scale: f32) -> SceneDesc {
    let mut desc = desc.clone();
    desc.shapes.iter_mut().filter_map(|s| s.emitter.as_mut()).for_each(|e| e.radiance *= scale);
    desc
}

/// `a` against `b` per pixel and image mean, at family-wise rate 1e-3.
fn compare(a: &Batches, b: &Batches) -> Comparison {
    compare_renders(a, b, PixelNoise::Samples, 1e-3, None)
}

/// Whether the image means of a comparison differ: the per-pixel tests are not honest against BSDF
/// sampling alone, whose pixels see a small bright emitter in a few of their samples or none.
fn image_means_differ(c: &Comparison) -> bool {
    c.image_p.iter().any(|&p| p < c.global_level)
}

// Mutant rejected by both render tests: the MIS weights taking the power pick's pmf while the tree picks
// (`LightSet::pmf` for `pmf_at` in `light_pdf`), 9-10% too bright here. Emitters 10% too bright stand for it.

#[test]
fn the_many_light_scene_renders_to_the_power_picks_mean() {
    let power_pick = SkipSet::NONE.with(SkipKind::LightTree);
    let desc = many_lights(path());
    assert!(desc.shapes.iter().filter(|s| s.emitter.is_some()).count() >= 256);
    let power = batches(&desc, power_pick, 4, 32, 2);
    let c = compare(&batches(&desc, SkipSet::NONE, 4, 32, 1), &power);
    assert!(!c.rejects(), "path: {c:?}");
    let c = compare(&batches(&brighter(&desc, 1.1), SkipSet::NONE, 4, 32, 3), &power);
    assert!(c.rejects(), "emitters x 1.1 not rejected: {c:?}");
    // Terms 2 to 5 of the five-term split (the scene has no caustics, so no photons).
    let five = many_lights(IntegratorDesc::new(FiveTermDesc { terms: 0b11110, ..FiveTermDesc::default() }));
    let c = compare(&batches(&five, SkipSet::NONE, 4, 32, 4), &batches(&five, power_pick, 4, 32, 5));
    assert!(!c.rejects(), "five-term: {c:?}");
}

#[test]
fn direct_lighting_by_the_tree_matches_bsdf_sampling_alone() {
    let direct = |emitter_samples, bsdf_samples| {
        many_lights(IntegratorDesc::new(DirectLighting { emitter_samples, bsdf_samples, hide_emitters: true }))
    };
    let bsdf = batches(&direct(0, 4), SkipSet::NONE, 4, 128, 6);
    for (lights, bsdfs, seed) in [(1, 1, 7), (1, 0, 8)] {
        let c = compare(&batches(&direct(lights, bsdfs), SkipSet::NONE, 4, 64, seed), &bsdf);
        assert!(!image_means_differ(&c), "{lights} light and {bsdfs} BSDF samples against BSDF samples: {c:?}");
    }
    let c = compare(&batches(&brighter(&direct(1, 1), 1.1), SkipSet::NONE, 4, 64, 9), &bsdf);
    assert!(image_means_differ(&c), "emitters x 1.1 not rejected: {c:?}");
}

#[test]
fn the_tree_keeps_the_image_a_function_of_the_seed() {
    let desc = many_lights(path());
    let one = common::assert_image_is_a_function_of_the_seed(&desc, Backend::Octree, 6, 4, 13);
    let other = render_range(&desc, Backend::Octree, 0, 6, 14, 2);
    assert!((0..one.height).any(|y| (0..one.width).any(|x| one.mean(x, y) != other.mean(x, y))));
}
