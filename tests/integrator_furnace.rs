//! Furnace tests: inside a closed diffuse sphere of albedo 0.5 emitting 0.5 the radiance is exactly 1,
//! and with a fixed depth the partial sums are the closed-form geometric series.

mod common;
use caustic::accel::Backend;
use caustic::builtin::furnace;
use caustic::color::Rgb;
use caustic::integrator::FiveTermDesc;
use caustic::integrator::{DirectLighting, PathParams};
use caustic::light::{Constant, Directional, SceneSphere};
use caustic::scene::desc::{EmitterDesc, IntegratorDesc, SceneDesc};
use common::{image_mean, render_desc};
use glam::Vec3;

/// Two seeds of 32 samples per check (the 64 samples of one seed before).
const SEEDS: [u64; 2] = [7, 8];
const SPP: u32 = 32;

/// False-rejection rate of one check (its 3 channels on both seeds, Sidak-corrected): 1e-5; over this
/// file's 19 checks, 1.9e-4.
const ALPHA: f64 = 1e-5;

/// Whether the image mean of `desc` is `expected` on every seed and channel, within its measured noise:
/// the furnace traces no photons (checked) and its box-filtered pixels are independent, so the image mean's
/// variance is the sum of the pixels' variances of the mean over the pixel count squared; a two-sided
/// Z-test at the Sidak level of `ALPHA` over channels and seeds, beyond the film's rounding.
fn furnace_verdict(desc: &SceneDesc, expected: f32) -> Result<(), String> {
    assert!(common::stats::traces_no_photons(desc));
    let level = common::stats::sidak(ALPHA, 3 * SEEDS.len());
    for seed in SEEDS {
        let film = render_desc(desc, Backend::Brute, SPP, seed);
        if film.saturated != 0 {
            return Err(format!("seed {seed}: {} saturated samples", film.saturated));
        }
        let (m, var) = (image_mean(&film), common::stats::image_mean_variance(&film));
        for c in 0..3 {
            // The film's f32 means round at 1e-7 relative; 1e-5 of the expectation is allowed on top.
            let diff = ((m[c] - expected).abs() as f64 - 1e-5 * expected as f64).max(0.0);
            let p = if var[c] > 0.0 { common::erfc(diff / (2.0 * var[c]).sqrt()) } else { (diff == 0.0) as u8 as f64 };
            if p < level {
                return Err(format!(
                    "seed {seed}: mean {} expected {expected} +- {:.2e} (p = {p:.2e})",
                    m[c],
                    var[c].sqrt()
                ));
            }
        }
    }
    Ok(())
}

fn check(label: &str, integrator: IntegratorDesc, expected: f32) {
    let mut desc = furnace(0.5, 0.5, 16, 16);
    desc.integrator = integrator;
    if let Err(e) = furnace_verdict(&desc, expected) {
        panic!("{label}: {e}");
    }
}

/// A light 2% too bright is rejected: the furnace's emission 0.51 makes the radiance 1.02.
#[test]
fn a_light_two_percent_too_bright_is_rejected() {
    for integrator in [IntegratorDesc::new(PathParams::default()), IntegratorDesc::new(FiveTermDesc::default())] {
        let mut desc = furnace(0.5, 0.5 * 1.02, 16, 16);
        desc.integrator = integrator.clone();
        assert!(furnace_verdict(&desc, 1.0).is_err(), "{integrator:?}: a 2% brighter furnace passes");
    }
}

#[test]
fn path_tracer_converges_to_one() {
    check("path", IntegratorDesc::new(PathParams::default()), 1.0);
}

#[test]
fn five_terms_sum_to_one() {
    check("fiveterm", IntegratorDesc::new(FiveTermDesc::default()), 1.0);
}

#[test]
fn fixed_depth_gives_geometric_partial_sums() {
    // Path with max_depth d counts d segments: sum_{k<d} 0.5^(k+1) = 1 - 0.5^d.
    for d in 1..=4 {
        check(
            &format!("path depth {d}"),
            IntegratorDesc::new(PathParams { max_depth: d, rr_depth: 100, hide_emitters: false }),
            1.0 - 0.5f32.powi(d),
        );
    }
    // Five-term with n diffuse vertices: emission plus n reflections, 1 - 0.5^(n+1).
    for n in 1..=4u32 {
        let p = FiveTermDesc { max_bounces: Some(n), ..FiveTermDesc::default() };
        check(&format!("fiveterm bounces {n}"), IntegratorDesc::new(p), 1.0 - 0.5f32.powi(n as i32 + 1));
    }
}

#[test]
fn each_term_matches_its_share() {
    // Term 1 sees the emission 0.5, term 2 one reflection of it (0.25), term 3 the rest (0.25).
    for (term, expected) in [(1u8, 0.5f32), (2, 0.25), (3, 0.25)] {
        let p = FiveTermDesc { terms: 1 << (term - 1), ..FiveTermDesc::default() };
        check(&format!("term {term}"), IntegratorDesc::new(p), expected);
    }
}

#[test]
fn direct_lighting_sees_the_emission_and_one_reflection_of_it() {
    // Mitsuba's `direct`: 0.5 seen plus 0.5 * 0.5 reflected once, by light samples, BSDF samples or both.
    for (lights, bsdfs) in [(1, 1), (1, 0), (0, 1), (2, 3)] {
        let d =
            IntegratorDesc::new(DirectLighting { emitter_samples: lights, bsdf_samples: bsdfs, hide_emitters: false });
        check(&format!("direct {lights}/{bsdfs}"), d, 0.75);
    }
    let hidden = IntegratorDesc::new(DirectLighting { emitter_samples: 1, bsdf_samples: 1, hide_emitters: true });
    check("direct, emitters hidden", hidden, 0.25);
    let hidden = IntegratorDesc::new(PathParams { max_depth: -1, rr_depth: 5, hide_emitters: true });
    check("path, emitters hidden", hidden, 0.5);
}

/// A distant light of irradiance E at 36.9 degrees from the normal of a Lambertian plane of albedo 0.5:
/// every integrator sees the radiance `0.5 E cos(theta) / pi` on the plane.
#[test]
fn a_distant_light_lights_a_plane_by_lamberts_law() {
    let mut desc = caustic::builtin::point_over_plane(1.0, Rgb::ZERO, 50.0);
    let direction = Vec3::new(0.6, 0.0, -0.8);
    desc.emitters = vec![EmitterDesc::new(Directional::new(direction, Rgb::splat(2.0), SceneSphere::default()))];
    let expected = 0.5 * 2.0 * 0.8 / std::f32::consts::PI;
    for integrator in common::light_integrators() {
        desc.integrator = integrator.clone();
        let m = image_mean(&render_desc(&desc, Backend::Brute, 4, 3));
        for c in 0..3 {
            assert!((m[c] - expected).abs() < 1e-4 * expected, "{integrator:?}: {} vs {expected}", m[c]);
        }
    }
}

/// A constant environment of radiance L over a Lambertian plane of albedo 0.5: the plane sees the sky over
/// its whole hemisphere, so every integrator finds `0.5 L` on it (and L where the camera sees the sky).
#[test]
fn a_constant_environment_lights_a_plane_with_its_albedo() {
    let mut desc = caustic::builtin::point_over_plane(1.0, Rgb::ZERO, 50.0);
    desc.emitters = vec![EmitterDesc::new(Constant { radiance: Rgb::splat(0.8), sphere: SceneSphere::default() })];
    for integrator in common::light_integrators() {
        desc.integrator = integrator.clone();
        // 2048 samples in each of 64 pixels: the five-term's uniform light samples (half of them below the
        // horizon) leave a relative standard error of 0.36%, the others less; the bound is four of it.
        let m = image_mean(&render_desc(&desc, Backend::Brute, 2048, 5));
        for c in 0..3 {
            assert!((m[c] - 0.4).abs() < 0.015 * 0.4, "{integrator:?}: {} vs 0.4", m[c]);
        }
    }
}
