//! The rough conductor: per-sample consistency, reciprocity, one-sidedness, its lobe mask, and a white
//! furnace whose expected albedo comes from quadrature of the model (not from its sampler), with its mutation
//! check.

mod bsdf_mutants;
mod common;

use bsdf_mutants::{Mutant, Mutation};
use caustic::bsdf::{
    Bsdf, ComplexIor, ConductorIor, Lobes, Microfacet, MicrofacetType, RoughConductor, ShadingPoint, Transport,
};
use common::chi2::{seeds, sidak, two_sided_z};
use glam::{Vec2, Vec3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use std::f64::consts::{PI, TAU};
use std::sync::Arc;

const KINDS: [MicrofacetType; 2] = [MicrofacetType::Beckmann, MicrofacetType::Ggx];

/// Roughness pairs: narrow, medium, very rough, and two anisotropic ones.
const ALPHAS: [(f32, f32); 5] = [(0.05, 0.05), (0.3, 0.3), (1.0, 1.0), (0.08, 0.4), (0.6, 0.15)];

fn wo_at(deg: f32, phi: f32) -> Vec3 {
    let t = deg.to_radians();
    Vec3::new(t.sin() * phi.cos(), t.sin() * phi.sin(), t.cos())
}

/// A white conductor: `material="none"` (eta 0, k 1: Fresnel 1) and no tint.
fn white(kind: MicrofacetType, (au, av): (f32, f32), visible: bool) -> RoughConductor {
    RoughConductor::new(Microfacet::new(kind, au, av, visible), None, Vec3::ONE)
}

/// Gold-like `eta` and `k`, so the Fresnel term varies by channel and angle.
fn metal(kind: MicrofacetType, alpha: (f32, f32), visible: bool) -> RoughConductor {
    let d = Microfacet::new(kind, alpha.0, alpha.1, visible);
    let gold = ComplexIor { eta: Vec3::new(0.18, 0.42, 1.37), k: Vec3::new(3.42, 2.35, 1.77) };
    RoughConductor::new(d, Some(gold), Vec3::new(1.0, 0.9, 0.8))
}

fn random_hemisphere(rng: &mut Pcg64) -> Vec3 {
    let z: f32 = rng.random::<f32>().max(1e-3);
    let phi = std::f32::consts::TAU * rng.random::<f32>();
    let r = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

#[test]
fn weight_is_f_cos_over_pdf() {
    let mut rng = Pcg64::seed_from_u64(11);
    let mut checked = 0;
    for kind in KINDS {
        for alpha in ALPHAS {
            for visible in [true, false] {
                let b = metal(kind, alpha, visible);
                for deg in [0.0, 30.0, 60.0, 80.0, 89.0] {
                    let wo = wo_at(deg, 0.4);
                    for _ in 0..5_000 {
                        let u = Vec2::new(rng.random(), rng.random());
                        let Some(s) =
                            b.sample(&ShadingPoint::ZERO, wo, rng.random(), u, Lobes::ALL, Transport::Radiance)
                        else {
                            continue;
                        };
                        assert_eq!(s.lobe, Lobes::GLOSSY_REFLECTION);
                        assert!(s.wi.z > 0.0 && s.weight.is_finite() && s.weight.min_element() >= 0.0, "{s:?}");
                        let pdf = b.pdf(&ShadingPoint::ZERO, wo, s.wi, Lobes::ALL);
                        assert!((pdf - s.pdf).abs() <= 2e-3 * pdf, "{b:?} wo={wo}: pdf {pdf} vs sampled {}", s.pdf);
                        let expect = b.eval(&ShadingPoint::ZERO, wo, s.wi, Lobes::ALL) * s.wi.z / pdf;
                        let err = (expect - s.weight).abs().max_element();
                        assert!(
                            err <= 2e-3 * expect.max_element().max(1e-4),
                            "{b:?} wo={wo}: {} vs {expect}",
                            s.weight
                        );
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(checked > 400_000, "only {checked} samples");
}

#[test]
fn reciprocal() {
    let mut rng = Pcg64::seed_from_u64(12);
    for kind in KINDS {
        for alpha in ALPHAS {
            let b = metal(kind, alpha, true);
            for _ in 0..50_000 {
                let (wo, wi) = (random_hemisphere(&mut rng), random_hemisphere(&mut rng));
                let (a, c) =
                    (b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL), b.eval(&ShadingPoint::ZERO, wi, wo, Lobes::ALL));
                assert!(a.is_finite() && a.min_element() >= 0.0, "{a}");
                assert!((a - c).abs().max_element() <= 1e-4 * a.max_element(), "{kind:?} {alpha:?}: {a} vs {c}");
            }
        }
    }
}

#[test]
fn one_sided_and_masked() {
    let b = metal(MicrofacetType::Ggx, (0.3, 0.3), true);
    let below = Vec3::new(0.3, 0.1, -0.9).normalize();
    let above = Vec3::new(-0.2, 0.4, 0.8).normalize();
    for (wo, wi) in [(below, above), (above, below), (below, below)] {
        assert_eq!(b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL), Vec3::ZERO);
        assert_eq!(b.pdf(&ShadingPoint::ZERO, wo, wi, Lobes::ALL), 0.0);
    }
    assert!(b.sample(&ShadingPoint::ZERO, below, 0.5, Vec2::splat(0.3), Lobes::ALL, Transport::Radiance).is_none());
    let wi = Vec3::new(0.2, -0.4, 0.8).normalize();
    assert!(
        b.eval(&ShadingPoint::ZERO, above, wi, Lobes::GLOSSY).x > 0.0
            && b.eval(&ShadingPoint::ZERO, above, wi, Lobes::NON_DELTA).x > 0.0
    );
    for mask in [Lobes::DIFFUSE, Lobes::SPECULAR, Lobes::GLOSSY_TRANSMISSION, Lobes::NONE] {
        assert_eq!(b.eval(&ShadingPoint::ZERO, above, wi, mask), Vec3::ZERO);
        assert_eq!(b.pdf(&ShadingPoint::ZERO, above, wi, mask), 0.0);
        assert!(b.sample(&ShadingPoint::ZERO, above, 0.5, Vec2::splat(0.3), mask, Transport::Radiance).is_none());
    }
    assert_eq!(b.lobes(), Lobes::GLOSSY_REFLECTION);
    assert!(Lobes::ALL.contains(Lobes::GLOSSY) && Lobes::NON_DELTA.contains(Lobes::GLOSSY | Lobes::DIFFUSE));
    assert!(!Lobes::NON_DELTA.intersects(Lobes::SPECULAR));
}

/// Directional albedo `integral f cos dwi` by quadrature over the half vector, where the lobe is compact:
/// `dwi = 4 (wo.h) dh` (Walter et al. 2007, equation 14), midpoint rule in `(theta_h, phi_h)` over the
/// normals that `wo` sees the front of, with `f` from `eval`.
fn albedo_quadrature(b: &dyn Bsdf, wo: Vec3) -> f64 {
    let (nt, np) = (3000, 720);
    let mut sum = 0.0f64;
    for i in 0..nt {
        let theta = (i as f64 + 0.5) / nt as f64 * (PI / 2.0);
        let (st, ct) = theta.sin_cos();
        for j in 0..np {
            let phi = (j as f64 + 0.5) / np as f64 * TAU;
            let h = Vec3::new((st * phi.cos()) as f32, (st * phi.sin()) as f32, ct as f32);
            let oh = wo.dot(h);
            if oh <= 0.0 {
                continue;
            }
            let wi = 2.0 * oh * h - wo;
            if wi.z <= 0.0 {
                continue;
            }
            sum += (b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL).x * wi.z * 4.0 * oh) as f64 * st;
        }
    }
    sum * (PI / 2.0 / nt as f64) * (TAU / np as f64)
}

/// Seeds of each furnace case, and samples per seed (200,000 over the seeds, as one seed had).
const SEEDS: usize = 3;
const FURNACE_N: usize = 66_667;

/// Per-test `z` of the furnace: 2 kinds x 5 roughnesses x 4 angles x 2 samplers x [`SEEDS`] two-sided tests
/// (the red channel; the weights are grey) at a family-wise false-rejection rate of 1e-3 (Sidak).
fn furnace_z() -> f64 {
    two_sided_z(sidak(1e-3, 2 * 5 * 4 * 2 * SEEDS))
}

/// One furnace case on every seed: the mean weight of `n` samples lies within `z` standard errors of the
/// albedo `q` (the mean of `n` i.i.d. weights is normal with variance `v / n`, `v` their sample variance),
/// plus the 0.5% allowance for the Beckmann masking's rational fit (see [`white_furnace`]) and 1e-4.
// A negated comparison, so that a NaN fails.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn furnace(b: &dyn Bsdf, wo: Vec3, q: f64, seeds: &[u64], (n, z): (usize, f64)) -> Result<(), String> {
    for &seed in seeds {
        let mut rng = Pcg64::seed_from_u64(seed);
        let (mut s1, mut s2) = (0.0f64, 0.0f64);
        for _ in 0..n {
            let u = Vec2::new(rng.random(), rng.random());
            let Some(s) = b.sample(&ShadingPoint::ZERO, wo, rng.random(), u, Lobes::ALL, Transport::Radiance) else {
                continue;
            };
            if s.weight.x != s.weight.z {
                return Err(format!("white but not grey: {s:?}"));
            }
            s1 += s.weight.x as f64;
            s2 += (s.weight.x as f64).powi(2);
        }
        let mean = s1 / n as f64;
        let se = ((s2 / n as f64 - mean * mean).max(0.0) / n as f64).sqrt();
        if !((mean - q).abs() < z * se + 5e-3 * q + 1e-4) {
            return Err(format!("seed {seed}: sampled {mean} +- {se}, quadrature {q}"));
        }
    }
    Ok(())
}

/// A white rough conductor loses only what a single-scattering microfacet model loses: the sampled mean
/// weight (both samplers) equals the albedo by quadrature of `eval`, which is at most 1, and close to 1 for
/// a narrow lobe seen from above. The Beckmann masking is Walter's rational fit (0.35% error), which the
/// visible-normal sampler, drawing exact visible normals, does not share: hence the 0.5% allowance.
#[test]
fn white_furnace() {
    let z = furnace_z();
    for (k, kind) in KINDS.into_iter().enumerate() {
        for (a, alpha) in ALPHAS.into_iter().enumerate() {
            for deg in [0.0, 45.0, 75.0, 88.0] {
                let wo = wo_at(deg, 0.9);
                let q = albedo_quadrature(&white(kind, alpha, true), wo);
                assert!(q <= 1.0 + 1e-3, "{kind:?} {alpha:?} at {deg}: albedo {q} above 1");
                if alpha.0.max(alpha.1) <= 0.1 && deg <= 45.0 {
                    assert!(q > 0.98, "{kind:?} {alpha:?} at {deg}: albedo {q}");
                }
                println!("furnace {kind:?} alpha {alpha:?} theta_o={deg:>4}: quadrature {q:.5}");
                for visible in [true, false] {
                    let s = seeds((k * 100 + a * 10) as u64 ^ (deg as u64) << 16 ^ visible as u64, SEEDS);
                    furnace(&white(kind, alpha, visible), wo, q, &s, (FURNACE_N, z))
                        .unwrap_or_else(|e| panic!("{kind:?} {alpha:?} visible={visible} at {deg}: {e}"));
                }
            }
        }
    }
}

/// Mutation check of the furnace: a white rough conductor with 5% less energy (`eval` and weight times
/// 0.95) is rejected, narrow to very rough, both samplers, with the family's samples and level. Measured
/// over 20 seed sets: 20 of 20 in every case; 1% less energy 20 of 20 for the narrow lobes, 0-12 of 20 for
/// the rough and anisotropic ones (within the 0.5% allowance plus noise); the unbroken ones 0 of 20.
#[test]
fn white_furnace_rejects_five_percent_less_energy() {
    let z = furnace_z();
    for kind in KINDS {
        for alpha in [(0.05, 0.05), (1.0, 1.0), (0.08, 0.4)] {
            for visible in [true, false] {
                let wo = wo_at(45.0, 0.9);
                let q = albedo_quadrature(&white(kind, alpha, true), wo);
                let mutant = Mutant::new(Arc::new(white(kind, alpha, visible)), Mutation::Energy(0.95));
                let s = seeds(991 ^ visible as u64, SEEDS);
                let r = furnace(&mutant, wo, q, &s, (FURNACE_N, z));
                assert!(r.is_err(), "{kind:?} {alpha:?} visible={visible}: 5% less energy passed");
            }
        }
    }
}

/// Mitsuba's `material="none"` reflects everything at every angle.
#[test]
fn material_none_has_fresnel_one() {
    let b = white(MicrofacetType::Beckmann, (0.2, 0.2), true);
    let mut rng = Pcg64::seed_from_u64(14);
    for _ in 0..10_000 {
        let wo = random_hemisphere(&mut rng);
        let u = Vec2::new(rng.random(), rng.random());
        if let Some(s) = b.sample(&ShadingPoint::ZERO, wo, 0.5, u, Lobes::ALL, Transport::Radiance) {
            let no_fresnel = b.distribution.at(&ShadingPoint::ZERO).g1(s.wi, (wo + s.wi).normalize());
            assert!((s.weight.x - no_fresnel).abs() <= 1e-4, "{} vs {no_fresnel}", s.weight.x);
        }
    }
}

/// The plugin reads Mitsuba's parameters with Mitsuba's defaults.
#[test]
fn plugin_parameters_and_defaults() {
    let xml = r#"<scene version="3.0.0"><sensor type="perspective"/>
        <shape type="sphere"><bsdf type="roughconductor"/></shape>
        <shape type="sphere"><bsdf type="roughconductor">
            <string name="distribution" value="GGX"/><float name="alpha_u" value="0.05"/>
            <float name="alpha_v" value="0.3"/><boolean name="sample_visible" value="false"/>
            <rgb name="specular_reflectance" value="0.5, 0.6, 0.7"/>
            <rgb name="eta" value="0.2, 0.9, 1.1"/><rgb name="k" value="3.9, 2.4, 2.2"/>
        </bsdf></shape>
        <shape type="sphere"><bsdf type="roughconductor"><float name="alpha" value="0.4"/>
            <string name="material" value="none"/></bsdf></shape>
        <shape type="sphere"><bsdf type="roughconductor"><string name="material" value="Au"/></bsdf></shape>
    </scene>"#;
    let desc = caustic::loader::load_scene_str(xml, std::path::Path::new("rough.xml"), &[]).expect("scene loads");
    let get = |i: usize| {
        let b = desc.bsdfs[desc.shapes[i].bsdf].clone();
        (b.as_ref() as &dyn std::any::Any).downcast_ref::<RoughConductor>().cloned().expect("a RoughConductor")
    };
    let default = Microfacet::new(MicrofacetType::Beckmann, 0.1, 0.1, true);
    assert_eq!(get(0), RoughConductor::new(default, None, Vec3::ONE));
    let aniso = Microfacet::new(MicrofacetType::Ggx, 0.05, 0.3, false);
    let tint = Vec3::new(0.5, 0.6, 0.7);
    let ior = ComplexIor { eta: Vec3::new(0.2, 0.9, 1.1), k: Vec3::new(3.9, 2.4, 2.2) };
    assert_eq!(get(1), RoughConductor::new(aniso, Some(ior), tint));
    assert_eq!(get(2).distribution, Microfacet::new(MicrofacetType::Beckmann, 0.4, 0.4, true).into());
    assert_eq!(get(2).ior, ConductorIor::Mirror);
    // Named materials come from the conductor's table.
    let ConductorIor::Constant(gold) = get(3).ior else { panic!("gold's index: {:?}", get(3).ior) };
    assert!(gold.eta.x < gold.eta.z && gold.k.x > gold.k.z, "{gold:?}");
    assert_eq!(get(0).lobes(), Lobes::GLOSSY_REFLECTION);
}

/// Roughness far outside the useful range, and directions at the horizon and the pole: no NaN, no negative
/// value, no sample below the surface.
#[test]
fn extreme_roughness_stays_finite() {
    let mut rng = Pcg64::seed_from_u64(15);
    for kind in KINDS {
        for alpha in [(1e-30, 1e-30), (1e-6, 3.0), (50.0, 50.0), (1e30, 1e30), (1e30, 1e-30)] {
            for visible in [true, false] {
                let b = metal(kind, alpha, visible);
                let dirs = [Vec3::Z, Vec3::new(1.0, 0.0, 1e-7).normalize(), Vec3::new(0.6, -0.8, 1e-30)];
                for i in 0..20_000 {
                    let wo = if i < 3 { dirs[i] } else { random_hemisphere(&mut rng) };
                    let wi = if i < 3 { dirs[2 - i] } else { random_hemisphere(&mut rng) };
                    let (f, pdf) = (
                        b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL),
                        b.pdf(&ShadingPoint::ZERO, wo, wi, Lobes::ALL),
                    );
                    assert!(
                        f.is_finite() && f.min_element() >= 0.0 && pdf.is_finite() && pdf >= 0.0,
                        "{b:?}: {f} {pdf}"
                    );
                    let u = Vec2::new(rng.random(), rng.random());
                    if let Some(s) = b.sample(&ShadingPoint::ZERO, wo, 0.5, u, Lobes::ALL, Transport::Radiance) {
                        assert!(s.wi.is_finite() && s.wi.z > 0.0 && s.pdf > 0.0 && s.pdf.is_finite(), "{b:?}: {s:?}");
                        assert!(s.weight.is_finite() && s.weight.min_element() >= 0.0, "{b:?}: {s:?}");
                    }
                }
            }
        }
    }
}

/// `eta` and `k` as textures (Mitsuba reads both with `props.texture`), on `conductor` and
/// `roughconductor`: each point reflects with the index its texture gives there, as a conductor of that
/// constant index does.
#[test]
fn textured_indices_are_read_at_the_hit() {
    let xml = r#"<scene version="3.0.0"><sensor type="perspective"/>
        <shape type="sphere"><bsdf type="conductor">
            <texture type="checkerboard" name="eta"><rgb name="color0" value="0.2, 0.9, 1.1"/><rgb name="color1" value="1.5"/></texture>
            <rgb name="k" value="3.9, 2.4, 2.2"/></bsdf></shape>
        <shape type="sphere"><bsdf type="roughconductor"><float name="alpha" value="0.2"/>
            <rgb name="eta" value="0.2, 0.9, 1.1"/>
            <texture type="checkerboard" name="k"><rgb name="color0" value="3.9, 2.4, 2.2"/><float name="color1" value="0.5"/></texture>
        </bsdf></shape>
    </scene>"#;
    let desc = caustic::loader::load_scene_str(xml, std::path::Path::new("eta.xml"), &[]).expect("scene loads");
    assert!(desc.with_uv, "a textured index reads texture coordinates");
    let bsdf = |i: usize| desc.bsdfs[desc.shapes[i].bsdf].clone();
    let (eta0, k0) = (Vec3::new(0.2, 0.9, 1.1), Vec3::new(3.9, 2.4, 2.2));
    // uv (0.25, 0.25) is on color0's squares, (0.75, 0.25) on color1's.
    let (on0, on1) = (ShadingPoint::with_uv(Vec2::splat(0.25)), ShadingPoint::with_uv(Vec2::new(0.75, 0.25)));
    let wo = Vec3::new(0.3, 0.2, 0.9).normalize();
    let smooth = bsdf(0);
    for (at, eta) in [(on0, eta0), (on1, Vec3::splat(1.5))] {
        let want = caustic::bsdf::Conductor::new(Vec3::ONE, ComplexIor { eta, k: k0 });
        let got = smooth.sample(&at, wo, 0.5, Vec2::splat(0.5), Lobes::ALL, Transport::Radiance).expect("reflects");
        let expect = want.sample(&at, wo, 0.5, Vec2::splat(0.5), Lobes::ALL, Transport::Radiance).expect("reflects");
        assert_eq!(got, expect, "eta {eta}");
    }
    let rough = bsdf(1);
    let m = Microfacet::new(MicrofacetType::Beckmann, 0.2, 0.2, true);
    let wi = Vec3::new(-0.2, -0.1, 0.95).normalize();
    for (at, k) in [(on0, k0), (on1, Vec3::splat(0.5))] {
        let want = RoughConductor::new(m, Some(ComplexIor { eta: eta0, k }), Vec3::ONE);
        assert_eq!(rough.eval(&at, wo, wi, Lobes::ALL), want.eval(&at, wo, wi, Lobes::ALL), "k {k}");
    }
}
