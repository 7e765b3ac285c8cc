//! Fresnel terms (exact, Schlick's, conductors, the diffuse mean) and smooth glass: Snell's law, total internal
//! reflection, lobe choice, transport modes, for both Fresnel models.

mod common;

use caustic::bsdf::fresnel::{self, schlick};
use caustic::bsdf::{reflect, refract, Bsdf, Dielectric, FresnelModel, Lobes, ShadingPoint, Transport};
use common::chi2::{seeds, sidak, two_sided_z};
use glam::{Vec2, Vec3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

fn dir(theta: f32, phi: f32, below: bool) -> Vec3 {
    let z = theta.cos();
    Vec3::new(theta.sin() * phi.cos(), theta.sin() * phi.sin(), if below { -z } else { z })
}

fn glass(eta: f32) -> Dielectric {
    Dielectric::new(eta, 1.0, Vec3::ONE, Vec3::ONE)
}

const MODELS: [FresnelModel; 2] = [FresnelModel::Exact, FresnelModel::Schlick];

/// The unpolarised Fresnel reflectance in f64 from the indices on the incident (`n_i`) and transmitted sides.
fn exact(cos_i: f64, n_i: f64, n_t: f64) -> f64 {
    let sin_t = n_i / n_t * (1.0 - cos_i * cos_i).sqrt();
    if sin_t >= 1.0 {
        return 1.0;
    }
    let cos_t = (1.0 - sin_t * sin_t).sqrt();
    let rs = (n_i * cos_i - n_t * cos_t) / (n_i * cos_i + n_t * cos_t);
    let rp = (n_t * cos_i - n_i * cos_t) / (n_t * cos_i + n_i * cos_t);
    0.5 * (rs * rs + rp * rp)
}

#[test]
fn exact_fresnel_matches_the_f64_equations_on_both_sides() {
    for eta in [1.0001f32, 1.33, 1.5, 2.4, 1.0 / 1.5] {
        for k in 0..=2000 {
            let c = k as f64 / 2000.0;
            let out = fresnel::dielectric(c as f32, eta) as f64;
            let inside = fresnel::dielectric(-c as f32, eta) as f64;
            let (e_out, e_in) = (exact(c, 1.0, eta as f64), exact(c, eta as f64, 1.0));
            let e_out = if c == 0.0 { 1.0 } else { e_out };
            let e_in = if c == 0.0 { 1.0 } else { e_in };
            // F's slope grows like 1 / cos_t towards the critical angle: the f32 tolerance follows it.
            let cos_t = |n_i: f64, n_t: f64| (1.0 - (n_i / n_t).powi(2) * (1.0 - c * c)).max(0.0).sqrt();
            let tol = |ct: f64| 2e-6 + 1e-6 / ct.max(1e-4);
            let (t_out, t_in) = (tol(cos_t(1.0, eta as f64)), tol(cos_t(eta as f64, 1.0)));
            assert!((out - e_out).abs() < t_out, "eta {eta} cos {c}: {out} vs {e_out}");
            assert!((inside - e_in).abs() < t_in, "eta {eta} cos -{c}: {inside} vs {e_in}");
        }
        let r = (eta - 1.0) / (eta + 1.0);
        assert!((fresnel::dielectric(1.0, eta) - r * r).abs() < 1e-7);
    }
    assert_eq!(fresnel::dielectric(0.3, 1.0), 0.0);
}

/// Light crossing an interface in either direction is reflected by the same fraction (Stokes' relations):
/// `F(theta_i)` from outside equals `F(theta_t)` from inside.
#[test]
fn exact_fresnel_is_the_same_both_ways_through_the_interface() {
    let mut rng = Pcg64::seed_from_u64(21);
    for _ in 0..10_000 {
        let eta = 1.0 + 2.0 * rng.random::<f32>();
        // Away from grazing, where f32 refraction itself loses the angle.
        let wo = dir(rng.random::<f32>() * 1.4, 0.3, false);
        let (wi, _) = refract(wo, eta).expect("from outside");
        let (a, b) = (fresnel::dielectric(wo.z, eta), fresnel::dielectric(wi.z, eta));
        assert!((a - b).abs() < 2e-5, "eta {eta} cos {} / {}: {a} vs {b}", wo.z, wi.z);
    }
}

/// A conductor of zero extinction is a dielectric; `eta = 0, k = 1` reflects everything; at normal incidence
/// the reflectance is `((n - 1)^2 + k^2) / ((n + 1)^2 + k^2)`.
#[test]
fn conductor_fresnel_limits() {
    for eta in [1.2f32, 1.5, 2.4] {
        for k in 0..=100 {
            let c = (k as f32 / 100.0).max(1e-3);
            let f = fresnel::conductor(c, Vec3::splat(eta), Vec3::ZERO);
            assert!((f.x - fresnel::dielectric(c, eta)).abs() < 2e-5, "eta {eta} cos {c}: {f}");
        }
    }
    for c in [1e-3f32, 0.2, 0.7, 1.0] {
        assert!((fresnel::conductor(c, Vec3::ZERO, Vec3::ONE) - Vec3::ONE).abs().max_element() < 1e-6);
    }
    let (n, k) = (Vec3::new(0.2, 0.92, 1.1), Vec3::new(3.9, 2.45, 2.14));
    let f = fresnel::conductor(1.0, n, k);
    let expect = ((n - 1.0) * (n - 1.0) + k * k) / ((n + 1.0) * (n + 1.0) + k * k);
    assert!((f - expect).abs().max_element() < 1e-5, "{f} vs {expect}");
    // Towards grazing every conductor reflects everything.
    assert!(fresnel::conductor(1e-4, n, k).min_element() > 0.99);
}

/// Mitsuba's fits of the diffuse Fresnel reflectance against the integral `2 int F(cos) cos dcos`.
#[test]
fn diffuse_fresnel_reflectance_matches_its_integral() {
    for eta in [1.1f32, 1.33, 1.5, 2.0, 3.0, 1.0 / 1.33, 1.0 / 1.5] {
        let n = 20_000;
        let integral: f64 = (0..n)
            .map(|i| {
                let c = (i as f64 + 0.5) / n as f64;
                2.0 * exact(c, 1.0, eta as f64) * c / n as f64
            })
            .sum();
        let fit = fresnel::diffuse_reflectance(eta) as f64;
        assert!((fit - integral).abs() < 0.01 * integral.max(0.05), "eta {eta}: fit {fit} vs {integral}");
    }
}

#[test]
fn schlick_at_normal_incidence_is_r0() {
    let r = (1.5f32 - 1.0) / 2.5;
    assert_eq!(schlick(1.0, 1.5), r * r);
    assert_eq!(schlick(-1.0, 1.5), r * r);
    assert!((schlick(1.0, 1.5) - 0.04).abs() < 1e-7);
}

#[test]
fn schlick_is_one_at_grazing() {
    for eta in [1.33, 1.5, 2.4] {
        assert!((schlick(0.0, eta) - 1.0).abs() < 1e-6);
        assert!((schlick(1e-6, eta) - 1.0).abs() < 1e-5);
    }
}

#[test]
fn total_internal_reflection_beyond_critical_angle() {
    for (eta, model) in [1.33f32, 1.5, 2.4].into_iter().flat_map(|e| MODELS.map(|m| (e, m))) {
        let critical = (1.0 / eta).asin();
        let b = glass(eta).with_fresnel(model);
        for k in 1..50 {
            let theta = critical + (std::f32::consts::FRAC_PI_2 - critical) * k as f32 / 50.0;
            let wo = dir(theta, 0.4, true);
            assert_eq!(model.reflectance(wo.z, eta), 1.0, "eta {eta} theta {theta}");
            assert!(refract(wo, eta).is_none());
            for u in [0.0, 0.5, 0.999_999] {
                let s = b
                    .sample(&ShadingPoint::ZERO, wo, u, Vec2::ZERO, Lobes::ALL, Transport::Radiance)
                    .expect("reflection");
                assert_eq!(s.lobe, Lobes::SPECULAR_REFLECTION);
                assert_eq!(s.weight, Vec3::ONE);
            }
            assert!(b
                .sample(&ShadingPoint::ZERO, wo, 0.5, Vec2::ZERO, Lobes::SPECULAR_TRANSMISSION, Transport::Radiance)
                .is_none());
        }
    }
}

/// Just inside the critical angle the cosine of refraction is `~ sqrt(2 eta cos theta_c delta)`, so `1 - F`
/// falls like `5 (1 - R0) sqrt(2 eta cos theta_c delta)`: F tends to 1 continuously.
#[test]
fn schlick_is_continuous_at_the_critical_angle() {
    for eta in [1.33f32, 1.5, 2.4] {
        let critical = (1.0f64 / eta as f64).asin();
        let mut last = 0.0;
        for delta in [1e-2f64, 1e-3, 1e-4, 1e-5] {
            let f = schlick(-((critical - delta).cos() as f32), eta);
            let bound = 6.0 * (2.0 * eta as f64 * critical.cos() * delta).sqrt();
            assert!(f > last && f < 1.0 && ((1.0 - f) as f64) < bound, "eta {eta} delta {delta}: F = {f}");
            last = f;
        }
    }
}

#[test]
fn refraction_obeys_snell_and_is_reversible() {
    let mut rng = Pcg64::seed_from_u64(11);
    for eta in [1.33f32, 1.5, 2.4, 1.0 / 1.5] {
        for _ in 0..10_000 {
            let wo = dir(rng.random::<f32>() * 1.5, rng.random::<f32>() * std::f32::consts::TAU, rng.random::<bool>());
            let Some((wi, etap)) = refract(wo, eta) else { continue };
            let (n_o, n_i) = if wo.z > 0.0 { (1.0, eta) } else { (eta, 1.0) };
            assert!((etap - n_i / n_o).abs() < 1e-6);
            assert!((wi.length() - 1.0).abs() < 1e-5 && wi.z * wo.z < 0.0);
            let (sin_o, sin_i) = (wo.truncate().length(), wi.truncate().length());
            assert!((n_o * sin_o - n_i * sin_i).abs() < 1e-5, "Snell: {n_o} {sin_o} vs {n_i} {sin_i}");
            // Refracted in the plane of incidence, on the other side of the normal.
            assert!(wo.truncate().perp_dot(wi.truncate()).abs() < 1e-5 && wo.truncate().dot(wi.truncate()) <= 0.0);
            let (back, _) = refract(wi, eta).expect("the reverse path cannot be totally reflected");
            assert!((back - wo).length() < 1e-4, "{wo} -> {wi} -> {back}");
            assert!((reflect(reflect(wo)) - wo).length() == 0.0);
            let r = reflect(wo);
            assert!((r.z - wo.z).abs() == 0.0 && (r.truncate() + wo.truncate()).length() == 0.0);
        }
    }
}

/// The reflected fraction of the samples is `F`, on 3 seeds per case: a family of 12 cases x 3 seeds of
/// two-sided binomial tests (normal approximation, `n F` above 1,000) whose false-rejection rate is 1e-3.
#[test]
fn reflection_is_chosen_with_probability_f() {
    let n = 66_667;
    let cases = [(0.0, false), (0.7, false), (1.3, false), (1.55, false), (0.3, true), (0.65, true)];
    let z = two_sided_z(sidak(1e-3, cases.len() * MODELS.len() * 3));
    for (k, ((theta, below), model)) in cases.into_iter().flat_map(|c| MODELS.map(|m| (c, m))).enumerate() {
        let b = glass(1.5).with_fresnel(model);
        let wo = dir(theta, 1.0, below);
        let f = model.reflectance(wo.z, 1.5) as f64;
        for seed in seeds(12 + k as u64, 3) {
            let mut rng = Pcg64::seed_from_u64(seed);
            let mut refl = 0;
            for _ in 0..n {
                let s = b
                    .sample(&ShadingPoint::ZERO, wo, rng.random(), Vec2::ZERO, Lobes::ALL, Transport::Importance)
                    .expect("sample");
                let expect =
                    if s.lobe == Lobes::SPECULAR_REFLECTION { reflect(wo) } else { refract(wo, 1.5).unwrap().0 };
                assert!((s.wi - expect).length() < 1e-6);
                if s.lobe == Lobes::SPECULAR_REFLECTION {
                    refl += 1;
                    assert!((s.pdf as f64 - f).abs() < 1e-6);
                }
            }
            let p = refl as f64 / n as f64;
            let sd = (f * (1.0 - f) / n as f64).sqrt();
            assert!((p - f).abs() < z * sd + 1e-9, "theta {theta} below {below}: P(refl) = {p}, F = {f}");
        }
    }
}

#[test]
fn index_matched_interface_transmits_straight() {
    let tint = Vec3::new(0.9, 0.8, 0.7);
    let b = Dielectric::new(1.33, 1.33, Vec3::ONE, tint);
    for theta in [0.0, 0.5, 1.2, 1.56] {
        for below in [false, true] {
            let wo = dir(theta, 2.0, below);
            assert_eq!((schlick(wo.z, 1.0), fresnel::dielectric(wo.z, 1.0)), (0.0, 0.0));
            for mode in [Transport::Radiance, Transport::Importance] {
                for u in [0.0, 0.3, 0.999] {
                    let s = b.sample(&ShadingPoint::ZERO, wo, u, Vec2::ZERO, Lobes::ALL, mode).expect("transmission");
                    assert_eq!(s.lobe, Lobes::SPECULAR_TRANSMISSION);
                    assert!((s.wi + wo).length() < 1e-6);
                    assert_eq!((s.weight, s.pdf), (tint, 1.0));
                }
            }
            assert!(b
                .sample(&ShadingPoint::ZERO, wo, 0.5, Vec2::ZERO, Lobes::SPECULAR_REFLECTION, Transport::Radiance)
                .is_none());
        }
    }
}

#[test]
fn a_single_masked_lobe_carries_its_fresnel_factor() {
    let (rt, tt) = (Vec3::new(0.9, 0.7, 0.5), Vec3::new(0.4, 0.6, 0.8));
    let b = Dielectric::new(1.5, 1.0, rt, tt);
    let wo = dir(0.9, 0.0, false);
    let f = fresnel::dielectric(wo.z, 1.5);
    let r = b
        .sample(&ShadingPoint::ZERO, wo, 0.99, Vec2::ZERO, Lobes::SPECULAR_REFLECTION, Transport::Importance)
        .expect("r");
    assert_eq!((r.lobe, r.pdf), (Lobes::SPECULAR_REFLECTION, 1.0));
    assert!((r.weight - f * rt).abs().max_element() < 1e-7);
    let t = b
        .sample(&ShadingPoint::ZERO, wo, 0.0, Vec2::ZERO, Lobes::SPECULAR_TRANSMISSION, Transport::Importance)
        .expect("t");
    assert_eq!((t.lobe, t.pdf), (Lobes::SPECULAR_TRANSMISSION, 1.0));
    assert!((t.weight - (1.0 - f) * tt).abs().max_element() < 1e-7);
    assert!(b.sample(&ShadingPoint::ZERO, wo, 0.5, Vec2::ZERO, Lobes::DIFFUSE, Transport::Radiance).is_none());
    assert_eq!(b.eval(&ShadingPoint::ZERO, wo, reflect(wo), Lobes::ALL), Vec3::ZERO);
    assert_eq!(b.pdf(&ShadingPoint::ZERO, wo, reflect(wo), Lobes::ALL), 0.0);
}

/// In thermal equilibrium the radiance in a medium of index n is `n^2` times that in vacuum (radiance over
/// `n^2` is invariant). Glass must map that field onto itself in Radiance mode, from either side, while
/// Importance mode conserves flux (mean weight 1).
#[test]
fn radiance_mode_preserves_the_equilibrium_field() {
    let mut rng = Pcg64::seed_from_u64(13);
    let eta = 1.5f32;
    let field = |w: Vec3| if w.z > 0.0 { 1.0 } else { (eta * eta) as f64 };
    let n = 100_000;
    let cases = [(0.0, false), (0.8, false), (1.4, false), (0.2, true), (0.6, true), (1.0, true)];
    for ((theta, below), model) in cases.into_iter().flat_map(|c| MODELS.map(|m| (c, m))) {
        let b = glass(eta).with_fresnel(model);
        let wo = dir(theta, 0.5, below);
        let (mut rad, mut imp) = (0.0, 0.0);
        for _ in 0..n {
            let u = rng.random();
            let s = b
                .sample(&ShadingPoint::ZERO, wo, u, Vec2::ZERO, Lobes::ALL, Transport::Radiance)
                .expect("radiance sample");
            rad += s.weight.x as f64 * field(s.wi);
            imp += b
                .sample(&ShadingPoint::ZERO, wo, u, Vec2::ZERO, Lobes::ALL, Transport::Importance)
                .expect("importance")
                .weight
                .x as f64;
        }
        let (rad, imp) = (rad / n as f64, imp / n as f64);
        assert!((rad - field(wo)).abs() < 1e-4 * field(wo), "theta {theta} below {below}: {rad} vs {}", field(wo));
        assert!((imp - 1.0).abs() < 1e-6);
    }
}

/// Schlick's formula at 60 degrees from outside, and from inside at the angle that refracts to 60 degrees:
/// `R0 + (1 - R0) (1 - 1/2)^5`.
#[test]
fn schlick_at_sixty_degrees() {
    let r0 = 0.04f64;
    let expect = r0 + (1.0 - r0) * 0.5f64.powi(5);
    assert!((schlick(0.5, 1.5) as f64 - expect).abs() < 1e-6);
    let sin_inside = (3.0f64.sqrt() / 2.0) / 1.5;
    let cos_inside = (1.0 - sin_inside * sin_inside).sqrt();
    assert!((schlick(-cos_inside as f32, 1.5) as f64 - expect).abs() < 1e-5);
}

/// Schlick stays within 0.04 of the exact unpolarised Fresnel reflectance of glass on both sides (its worst
/// error, about 0.0357, is at `cos theta = 0.088` from outside and at the matching angle inside).
#[test]
fn schlick_is_close_to_exact_fresnel() {
    for k in 0..=1000 {
        let c = k as f64 / 1000.0;
        let out = (schlick(c as f32, 1.5) as f64 - exact(c, 1.0, 1.5)).abs();
        let inside = (schlick(-c as f32, 1.5) as f64 - exact(c, 1.5, 1.0)).abs();
        assert!(out < 0.04 && inside < 0.04, "cos {c}: errors {out} {inside}");
    }
}
