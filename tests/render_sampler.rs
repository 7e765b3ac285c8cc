//! The padded Sobol sampler: what the scene file's sampler types mean, that it converges to the same image
//! as independent sampling, that it does so with less error, and that it is deterministic on any thread
//! count.

mod common;
use caustic::accel::Backend;
use caustic::builtin::cornell_box;
use caustic::film::Film;
use caustic::integrator::PathParams;
use caustic::loader::load_scene_str;
use caustic::sampler::SamplerKind;
use caustic::scene::desc::IntegratorDesc;
use caustic::scene::desc::SceneDesc;
use common::render_range;
use common::stats::{compare_seeds, Batches, SeedFamily};
use std::path::Path;

fn scene_with_sampler(ty: &str) -> String {
    format!(
        r#"<scene version="3.0.0"><sensor type="perspective"><sampler type="{ty}"><integer name="sample_count" value="16"/></sampler></sensor></scene>"#
    )
}

#[test]
fn sampler_types_map_to_independent_or_sobol() {
    for (ty, kind) in [
        ("independent", SamplerKind::Independent),
        ("ldsampler", SamplerKind::Sobol),
        ("stratified", SamplerKind::Sobol),
        ("multijitter", SamplerKind::Sobol),
        ("orthogonal", SamplerKind::Sobol),
    ] {
        let desc = load_scene_str(&scene_with_sampler(ty), Path::new("s.xml"), &[]).expect(ty);
        assert_eq!(desc.camera.sampler, kind, "{ty}");
        assert_eq!(desc.camera.spp, 16);
    }
    let err = load_scene_str(&scene_with_sampler("halton"), Path::new("s.xml"), &[]).unwrap_err().to_string();
    assert!(err.contains("s.xml:1:") && err.contains("halton") && err.contains("ldsampler"), "{err}");
}

/// Squared error of `f` against `reference`, summed over pixels and channels.
fn squared_error(f: &Film, reference: &Film) -> f64 {
    let mut e = 0.0;
    for y in 0..f.height {
        for x in 0..f.width {
            e += (f.mean(x, y) - reference.mean(x, y)).as_dvec3().length_squared();
        }
    }
    e
}

fn direct_light_box(sampler: SamplerKind) -> SceneDesc {
    let mut desc = cornell_box(24, 18, 0);
    // Direct light only: the dimensions the sampler stratifies best (pixel, light point).
    desc.integrator = IntegratorDesc::new(PathParams { max_depth: 2, rr_depth: 5, hide_emitters: false });
    desc.camera.sampler = sampler;
    desc
}

/// Seeds of the convergence check, 32 samples each (64 of one seed before).
const SEEDS: [u64; 2] = [1, 2];

/// False-rejection rate of the convergence check over both seeds (per pixel channel and the image mean
/// per channel, Sidak-corrected): 1e-4.
const ALPHA: f64 = 1e-4;

/// `desc` rendered on every seed (`salt` keeps two sets from sharing seeds).
fn render_seeds(desc: &SceneDesc, salt: u64) -> Vec<Batches> {
    SEEDS
        .iter()
        .map(|&seed| Batches { films: vec![render_range(desc, Backend::Brute, 0, 32, 100 * salt + seed, 2)] })
        .collect()
}

/// Sobol renders `a` against independent ones `b` over the seeds at `ALPHA` (per seed, pixel channels and
/// image mean; over both, the scale test weighted by the other seed's real renders `pilot`).
/// The films' own variances: honest for independent sampling, and for Sobol an upper bound (its stratified
/// samples' mean varies less than independent samples of the same spread), so the test is conservative.
fn convergence_verdict(a: &[Batches], b: &[Batches], pilot: (&[Batches], &[Batches])) -> SeedFamily {
    compare_seeds(a, b, pilot, ALPHA)
}

#[test]
fn sobol_converges_to_the_same_image() {
    let sobol = render_seeds(&direct_light_box(SamplerKind::Sobol), 0);
    let independent = render_seeds(&direct_light_box(SamplerKind::Independent), 1);
    let verdict = convergence_verdict(&sobol, &independent, (&sobol, &independent));
    println!("{verdict:#?}");
    assert!(!verdict.rejects(), "{verdict:#?}");
    // The check has power: a light 2% too bright under the Sobol sampler is rejected.
    let mut bright = direct_light_box(SamplerKind::Sobol);
    bright.shapes.iter_mut().filter_map(|s| s.emitter.as_mut()).for_each(|e| e.radiance *= 1.02);
    let mutant = convergence_verdict(&render_seeds(&bright, 2), &independent, (&sobol, &independent));
    println!("light 2% too bright: {mutant:#?}");
    assert!(mutant.rejects(), "a light 2% too bright passes: {mutant:#?}");
}

#[test]
fn sobol_has_less_error_than_independent_sampling() {
    let reference = render_range(&direct_light_box(SamplerKind::Independent), Backend::Brute, 0, 2048, 99, 2);
    let (mut sobol, mut independent) = (0.0, 0.0);
    for seed in 1..=2 {
        sobol += squared_error(
            &render_range(&direct_light_box(SamplerKind::Sobol), Backend::Brute, 0, 64, seed, 2),
            &reference,
        );
        independent += squared_error(
            &render_range(&direct_light_box(SamplerKind::Independent), Backend::Brute, 0, 64, seed, 2),
            &reference,
        );
    }
    // The reference's own noise (1/32 of a 64-spp render's) is in both sums.
    assert!(sobol < 0.7 * independent, "Sobol {sobol:.4} against independent {independent:.4}");
}

#[test]
fn sobol_is_deterministic_across_threads_and_ranges() {
    let desc = direct_light_box(SamplerKind::Sobol);
    common::assert_image_is_a_function_of_the_seed(&desc, Backend::Brute, 8, 3, 5);
}
