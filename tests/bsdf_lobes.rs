//! Lobe masks split a BSDF into parts whose expectations add up to the whole.

mod common;

use caustic::bsdf::{reflect, Blend, Bsdf, Conductor, Dielectric, Lambertian, Lobes, ShadingPoint, Transport};
use common::chi2::{seeds, sidak, two_sided_z};
use glam::{Vec2, Vec3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use std::f32::consts::PI;
use std::sync::Arc;

/// A smooth incident radiance field; under the cosine-weighted hemisphere its mean is 1.5.
fn radiance(w: Vec3) -> f64 {
    (1.0 + 0.5 * w.x + w.z * w.z) as f64
}

/// Seeds of every estimate (each with a third of the samples one seed had); each test function is a family
/// whose false-rejection rate is 1e-3, shared by Sidak's correction over its cases and seeds.
const SEEDS: usize = 3;

/// Mean and standard error of `weight * radiance(wi)` (red channel) over `n` samples.
fn estimate(b: &dyn Bsdf, wo: Vec3, mask: Lobes, n: usize, seed: u64) -> (f64, f64) {
    let mut rng = Pcg64::seed_from_u64(seed);
    let (mut s1, mut s2) = (0.0, 0.0);
    for _ in 0..n {
        let u = Vec2::new(rng.random(), rng.random());
        let v = b
            .sample(&ShadingPoint::ZERO, wo, rng.random(), u, mask, Transport::Radiance)
            .map_or(0.0, |s| s.weight.x as f64 * radiance(s.wi));
        s1 += v;
        s2 += v * v;
    }
    let m = s1 / n as f64;
    (m, ((s2 / n as f64 - m * m).max(0.0) / n as f64).sqrt())
}

#[test]
fn diffuse_plus_mirror_masks() {
    let (w, rho, tint) = (0.35f32, 0.6f32, 0.9f32);
    let b = Blend::new(w, Arc::new(Lambertian::new(Vec3::splat(rho))), Arc::new(Conductor::mirror(Vec3::splat(tint))));
    assert_eq!(b.lobes(), Lobes::DIFFUSE | Lobes::SPECULAR_REFLECTION);
    let n = 133_334;
    // 3 angles x 3 two-sided tests x SEEDS.
    let z = two_sided_z(sidak(1e-3, 3 * 3 * SEEDS));
    for (k, deg) in [0.0f32, 40.0, 80.0].into_iter().enumerate() {
        let t = deg.to_radians();
        let wo = Vec3::new(t.sin() * 0.6, t.sin() * 0.8, t.cos());
        let wi = Vec3::new(0.1, -0.3, 0.9).normalize();
        assert!(
            (b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::DIFFUSE) - Vec3::splat((1.0 - w) * rho / PI))
                .abs()
                .max_element()
                < 1e-7
        );
        assert_eq!(b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::SPECULAR), Vec3::ZERO);
        assert_eq!(
            b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL),
            b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::DIFFUSE)
        );
        assert!((b.pdf(&ShadingPoint::ZERO, wo, wi, Lobes::DIFFUSE) - wi.z / PI).abs() < 1e-6);

        // The specular mask sees only the mirror, with probability 1.
        let s = b
            .sample(&ShadingPoint::ZERO, wo, 0.1, Vec2::splat(0.5), Lobes::SPECULAR, Transport::Radiance)
            .expect("mirror");
        assert_eq!((s.lobe, s.wi, s.pdf), (Lobes::SPECULAR_REFLECTION, reflect(wo), 1.0));
        assert!((s.weight - Vec3::splat(w * tint)).abs().max_element() < 1e-6);

        for seed in seeds(100 + k as u64, SEEDS) {
            let (d, sd) = estimate(&b, wo, Lobes::DIFFUSE, n, seed);
            let (s, ss) = estimate(&b, wo, Lobes::SPECULAR, n, seed + 10);
            let (a, sa) = estimate(&b, wo, Lobes::ALL, n, seed + 20);
            let exact_d = ((1.0 - w) * rho) as f64 * 1.5;
            let exact_s = (w * tint) as f64 * radiance(reflect(wo));
            println!("mask theta_o={deg}: DIFFUSE {d:.5}+-{sd:.5} ({exact_d:.5}) SPECULAR {s:.5} ({exact_s:.5}) ALL {a:.5}+-{sa:.5}");
            assert!((d - exact_d).abs() < z * sd + 1e-9, "diffuse {d} vs {exact_d}");
            assert!((s - exact_s).abs() < 1e-5, "specular {s} vs {exact_s}");
            let se = (sd * sd + ss * ss + sa * sa).sqrt();
            assert!((d + s - a).abs() < z * se, "DIFFUSE + SPECULAR = {} vs ALL = {a} (se {se})", d + s);
            assert!((a - exact_d - exact_s).abs() < z * sa, "ALL {a} vs {}", exact_d + exact_s);
        }
    }
}

#[test]
fn three_lobes_of_diffuse_plus_glass_add_up() {
    let glass = Dielectric::new(1.5, 1.0, Vec3::ONE, Vec3::ONE);
    let b = Blend::new(0.6, Arc::new(Lambertian::new(Vec3::splat(0.8))), Arc::new(glass));
    assert_eq!(b.lobes(), Lobes::DIFFUSE | Lobes::SPECULAR);
    let n = 133_334;
    // 3 directions x SEEDS two-sided tests.
    let z = two_sided_z(sidak(1e-3, 3 * SEEDS));
    for (k, wo) in [Vec3::Z, Vec3::new(0.6, 0.0, 0.8), Vec3::new(0.0, 0.99, 0.141).normalize()].into_iter().enumerate()
    {
        for seed in seeds(200 + 10 * k as u64, SEEDS) {
            let parts = [Lobes::DIFFUSE, Lobes::SPECULAR_REFLECTION, Lobes::SPECULAR_TRANSMISSION]
                .map(|m| estimate(&b, wo, m, n, seed + m.0 as u64));
            let (a, sa) = estimate(&b, wo, Lobes::ALL, n, seed + 7);
            let sum: f64 = parts.iter().map(|p| p.0).sum();
            let se = (parts.iter().map(|p| p.1 * p.1).sum::<f64>() + sa * sa).sqrt();
            assert!((sum - a).abs() < z * se, "wo {wo}: parts {parts:?} sum {sum} vs ALL {a} (se {se})");
        }
    }
}

#[test]
fn empty_and_foreign_masks_give_nothing() {
    let b = Blend::new(0.5, Arc::new(Lambertian::new(Vec3::ONE)), Arc::new(Conductor::mirror(Vec3::ONE)));
    let wo = Vec3::new(0.3, 0.0, 0.95).normalize();
    assert!(b.sample(&ShadingPoint::ZERO, wo, 0.5, Vec2::splat(0.5), Lobes::NONE, Transport::Radiance).is_none());
    assert!(b
        .sample(&ShadingPoint::ZERO, wo, 0.5, Vec2::splat(0.5), Lobes::SPECULAR_TRANSMISSION, Transport::Radiance)
        .is_none());
    assert_eq!(b.eval(&ShadingPoint::ZERO, wo, Vec3::Z, Lobes::NONE), Vec3::ZERO);
    assert_eq!(b.pdf(&ShadingPoint::ZERO, wo, Vec3::Z, Lobes::SPECULAR), 0.0);
    let only_first = Blend::new(0.0, Arc::new(Lambertian::new(Vec3::ONE)), Arc::new(Conductor::mirror(Vec3::ONE)));
    assert_eq!(only_first.lobes(), Lobes::DIFFUSE);
}

/// A BSDF that reports a constant diffuse value evaluates to it for every `wi` on `wo`'s side and to zero
/// on the other (what the photon gather relies on when it factors `f` out of its sum).
#[test]
fn diffuse_constants_equal_the_evaluated_bsdf() {
    use caustic::bsdf::{OrenNayar, TwoSided};
    let lambert = || Arc::new(Lambertian::new(Vec3::new(0.7, 0.4, 0.1))) as Arc<dyn Bsdf>;
    let bsdfs: Vec<(&str, Arc<dyn Bsdf>)> = vec![
        ("lambertian", lambert()),
        ("twosided", Arc::new(TwoSided::new(lambert()))),
        ("blend with a mirror", Arc::new(Blend::new(0.3, lambert(), Arc::new(Conductor::mirror(Vec3::ONE))))),
        ("blend of two", Arc::new(Blend::new(0.6, lambert(), Arc::new(TwoSided::new(lambert()))))),
    ];
    let mut rng = Pcg64::seed_from_u64(11);
    let mut dir = || caustic::sampling::square_to_uniform_sphere(Vec2::new(rng.random(), rng.random()));
    for (name, b) in &bsdfs {
        for _ in 0..2000 {
            let (wo, wi) = (dir(), dir());
            let c = b.diffuse_constant(&ShadingPoint::ZERO, wo).unwrap_or_else(|| panic!("{name} is constant"));
            let expected = if (wi.z > 0.0) == (wo.z > 0.0) { c } else { Vec3::ZERO };
            let got = b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::DIFFUSE);
            assert!((got - expected).abs().max_element() <= 1e-6, "{name}: wo {wo} wi {wi}: {got} vs {expected}");
        }
    }
    // Oren-Nayar depends on wi.
    assert_eq!(OrenNayar::new(Vec3::ONE, 0.5).diffuse_constant(&ShadingPoint::ZERO, Vec3::Z), None);
}
