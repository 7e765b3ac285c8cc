//! The machinery of the render mutation checks: Student's t and Welch's test against published values
//! (they decide every batched comparison), and the photon-flux mutant's renderer, which with the scene's
//! own photons is the pipeline's image bit for bit (so a mutant differs by its photons and nothing else).

mod common;
use caustic::accel::Backend;
use caustic::builtin::glass_sphere_caustic;
use caustic::integrator::FiveTermDesc;
use caustic::scene::desc::IntegratorDesc;
use common::stats::{beta_inc, render_with_photons_of, sidak, student_t_p, welch_p};

#[test]
fn student_t_matches_published_quantiles() {
    // Two-sided p of t quantiles from Abramowitz and Stegun, table 26.10: t_{0.975} and t_{0.995} for
    // 1, 3, 10 and 30 degrees of freedom.
    for (t, nu, p) in [
        (12.706_205, 1.0, 0.05),
        (63.656_741, 1.0, 0.01),
        (3.182_446, 3.0, 0.05),
        (5.840_909, 3.0, 0.01),
        (2.228_139, 10.0, 0.05),
        (3.169_273, 10.0, 0.01),
        (2.042_272, 30.0, 0.05),
        (2.749_996, 30.0, 0.01),
    ] {
        let got = student_t_p(t, nu);
        assert!((got - p).abs() < 1e-6 * p.max(1e-3) * 10.0, "t = {t}, nu = {nu}: p = {got}, expected {p}");
    }
    // Closed forms: one degree of freedom is Cauchy, P(|T| > t) = 1 - 2 atan(t) / pi; two degrees give
    // 1 - t / sqrt(2 + t^2); many degrees tend to the normal's erfc(t / sqrt 2).
    for t in [0.1, 0.5, 1.0, 3.0, 20.0] {
        let cauchy = 1.0 - 2.0 * f64::atan(t) / std::f64::consts::PI;
        assert!((student_t_p(t, 1.0) - cauchy).abs() < 1e-10 * cauchy.max(1e-3), "nu = 1, t = {t}");
        let two = 1.0 - t / (2.0 + t * t).sqrt();
        assert!((student_t_p(t, 2.0) - two).abs() < 1e-10 * two.max(1e-3), "nu = 2, t = {t}");
    }
    let normal = common::erfc(4.0 / std::f64::consts::SQRT_2);
    assert!((student_t_p(4.0, 1e7) - normal).abs() < 1e-3 * normal);
    // I_x(a, 1) = x^a and the symmetry I_x(a, b) = 1 - I_{1-x}(b, a).
    assert!((beta_inc(2.5, 1.0, 0.3) - 0.3f64.powf(2.5)).abs() < 1e-12);
    assert!((beta_inc(3.0, 7.0, 0.2) + beta_inc(7.0, 3.0, 0.8) - 1.0).abs() < 1e-12);
}

#[test]
fn welch_test_rejects_at_its_level_and_no_more() {
    // Normal batches of two means: under equal means the fraction of p-values below 0.05 is binomial
    // about 0.05 (4.5 sigma of 2000 draws: 0.05 +- 0.022); with the means 2 standard errors apart (of the
    // difference), Welch's test at 0.05 rejects about half (more than a third).
    use rand::Rng;
    let mut r = common::rng(5);
    let mut normal = || {
        let (u, v): (f64, f64) = (r.random::<f64>().max(1e-300), r.random());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    };
    let draws = 2000;
    let (mut null, mut shifted) = (0, 0);
    for _ in 0..draws {
        let a: Vec<f64> = (0..12).map(|_| normal()).collect();
        let b: Vec<f64> = (0..20).map(|_| 3.0 * normal()).collect();
        let se = (1.0 / 12.0 + 9.0 / 20.0f64).sqrt();
        let c: Vec<f64> = b.iter().map(|x| x + 2.0 * se).collect();
        null += (welch_p(&a, &b) < 0.05) as usize;
        shifted += (welch_p(&a, &c) < 0.05) as usize;
    }
    let rate = null as f64 / draws as f64;
    println!("false rejections {rate}, power {}", shifted as f64 / draws as f64);
    assert!((rate - 0.05).abs() < 0.022, "Welch's test rejects {rate} of true nulls at 0.05");
    assert!(shifted as f64 / draws as f64 > 0.35);
    assert!((sidak(0.01, 1) - 0.01).abs() < 1e-15 && (1.0 - (1.0 - sidak(0.01, 7)).powi(7) - 0.01).abs() < 1e-12);
}

#[test]
fn the_photon_mutants_renderer_is_the_pipelines_with_the_scenes_own_photons() {
    let mut desc = glass_sphere_caustic(12, 12, 1);
    desc.integrator = IntegratorDesc::new(FiveTermDesc { caustic_photons: 20_000, ..Default::default() });
    for (first, spp) in [(0, 16), (32, 32)] {
        let pipeline = common::render_range(&desc, Backend::Brute, first, spp, 3, 2);
        let replica = render_with_photons_of(&desc, &desc, first, spp, 3);
        assert_eq!(pipeline.beauty(), replica.beauty(), "samples {first}..{}", first + spp);
        for g in 0..5 {
            for i in 0..144 {
                assert_eq!(pipeline.group_mean(i % 12, i / 12, g), replica.group_mean(i % 12, i / 12, g));
            }
        }
    }
    // And photons from a brighter light leave the emission and the direct light (terms 1 and 2) alone (the
    // indirect terms have the coarse gather's photons in them too) and scale term 5 by the light's ratio.
    let mut bright = desc.clone();
    bright.shapes.iter_mut().filter_map(|s| s.emitter.as_mut()).for_each(|e| e.radiance *= 1.03);
    let (a, b) = (render_with_photons_of(&desc, &desc, 0, 16, 3), render_with_photons_of(&desc, &bright, 0, 16, 3));
    let (mut t5a, mut t5b) = (0.0f64, 0.0f64);
    for i in 0..144 {
        let (x, y) = (i % 12, i / 12);
        for g in 0..2 {
            assert_eq!(a.group_mean(x, y, g), b.group_mean(x, y, g), "term {} changed at ({x}, {y})", g + 1);
        }
        t5a += a.group_mean(x, y, 4).x as f64;
        t5b += b.group_mean(x, y, 4).x as f64;
    }
    assert!(t5a > 0.0 && (t5b / t5a - 1.03).abs() < 1e-4, "term 5 scaled by {}", t5b / t5a);
}
