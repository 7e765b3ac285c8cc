//! The padded Sobol sampler: what the scene file's sampler types mean, that it converges to the same image
//! as independent sampling, that it does so with less error, and that it is deterministic on any thread
//! count.

mod common;
use caustic::accel::Backend;
use caustic::film::Film;
use caustic::sampler::SamplerKind;
use caustic::scene::builtin::cornell_box;
use caustic::scene::desc::IntegratorDesc;
use caustic::scene::load_scene_str;
use common::{render_range, z_test};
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

fn direct_light_box(sampler: SamplerKind) -> caustic::scene::desc::SceneDesc {
    let mut desc = cornell_box(24, 18, 0);
    // Direct light only: the dimensions the sampler stratifies best (pixel, light point).
    desc.integrator = IntegratorDesc::path(2, 5);
    desc.camera.sampler = sampler;
    desc
}

#[test]
fn sobol_converges_to_the_same_image() {
    let sobol = render_range(&direct_light_box(SamplerKind::Sobol), Backend::Brute, 0, 64, 1, 2);
    let independent = render_range(&direct_light_box(SamplerKind::Independent), Backend::Brute, 0, 64, 2, 2);
    let z = z_test(&sobol, &independent, 0.01);
    assert_eq!(z.rejected, 0, "{z:?}");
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
    let one = render_range(&desc, Backend::Brute, 0, 8, 5, 1);
    let two = render_range(&desc, Backend::Brute, 0, 8, 5, 2);
    let mut split = render_range(&desc, Backend::Brute, 0, 3, 5, 2);
    split.merge(&render_range(&desc, Backend::Brute, 3, 5, 5, 1));
    for y in 0..one.height {
        for x in 0..one.width {
            assert_eq!(one.mean(x, y), two.mean(x, y));
            assert_eq!(one.mean(x, y), split.mean(x, y));
        }
    }
}
