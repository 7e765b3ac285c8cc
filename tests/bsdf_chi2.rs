//! Chi-square goodness-of-fit of every non-delta BSDF's sampling against its own pdf, each case on
//! [`SEEDS`] streams, the mutation checks showing that the family rejects a sampler drawing from a slightly
//! wrong distribution and a pdf off by a factor, and tests of the harness itself.

mod bsdf_mutants;
mod common;

use bsdf_mutants::{Mutant, Mutation};

use caustic::bsdf::{
    Blend, Bsdf, ComplexIor, Conductor, Dielectric, Lambertian, Lobes, Microfacet, MicrofacetType, OrenNayar, Plastic,
    RoughConductor, RoughDielectric, RoughPlastic, ShadingPoint, Transport, TwoSided,
};
use common::chi2::{self, chi2_sf, ln_gamma, run, run_seeds, seeds, sidak, Chi2Config, Chi2Result};
use glam::{Mat3, Vec2, Vec3};
use std::sync::Arc;

/// Number of BSDF chi-square cases in this file: 42 diffuse, blend and plastic cases, 48 rough conductor
/// cases, 100 rough dielectric cases and 32 rough plastic cases.
const N_CASES: usize = 222;
/// Seeds each case runs on (each with a third of the samples one seed had: [`SAMPLES`]).
const SEEDS: usize = 3;
/// Samples per seed.
const SAMPLES: usize = 333_334;
/// Family-wise false-rejection rate: the probability that a correct sampler fails any of the
/// `N_CASES x SEEDS` tests, each run at the Sidak level `1 - (1 - ALPHA)^(1 / 666) = 1.5e-6`.
const ALPHA: f64 = 1e-3;

/// Polar angles of `wo` in degrees (from the normal); the azimuth is fixed off the axes.
const ANGLES: [f32; 4] = [0.0, 30.0, 60.0, 85.0];

fn wo_at(deg: f32, below: bool) -> Vec3 {
    let (t, p) = (deg.to_radians(), 0.7f32);
    let z = t.cos();
    Vec3::new(t.sin() * p.cos(), t.sin() * p.sin(), if below { -z } else { z })
}

/// Runs one case with the default binning (see [`check_with`]).
fn check(name: &str, bsdf: &dyn Bsdf, wo: Vec3, mask: Lobes, keep_delta: bool) {
    check_with(name, bsdf, wo, mask, keep_delta, default_cfg(), None)
}

/// The default binning with [`SAMPLES`] samples per seed.
fn default_cfg() -> Chi2Config {
    Chi2Config { samples: SAMPLES, ..Chi2Config::default() }
}

/// Runs one case and asserts it passes (see [`case`]).
fn check_with(
    name: &str,
    bsdf: &dyn Bsdf,
    wo: Vec3,
    mask: Lobes,
    keep_delta: bool,
    cfg: Chi2Config,
    rotate: Option<Mat3>,
) {
    let s = case_seeds(name, wo, 0);
    match case(bsdf, wo, mask, keep_delta, cfg, rotate, &s) {
        Ok(results) => {
            for r in results {
                println!(
                    "chi2 {name:<34} wo.z={:+.3} chi2={:8.2} dof={:3} p={:.4} integral={:.5} landed={:.5}",
                    wo.z, r.chi2, r.dof, r.p_value, r.pdf_integral, r.histogram_sum
                );
            }
        }
        Err(e) => panic!("{name}: {e}"),
    }
}

/// [`SEEDS`] independent streams per case (FNV-1a of the name and of wo's bits, then `salt`).
fn case_seeds(name: &str, wo: Vec3, salt: u64) -> Vec<u64> {
    let h = name
        .bytes()
        .chain(wo.to_array().iter().flat_map(|c| c.to_bits().to_le_bytes()))
        .fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3));
    seeds(h ^ salt, SEEDS)
}

/// One case of the family on every seed of `seeds`: `bsdf`'s sampling from `wo` under `mask` against its
/// pdf, Err with the reason when any seed's p-value falls below the Sidak level of [`ALPHA`] over
/// `N_CASES x SEEDS` tests, or the landed fraction is not the pdf's integral. `keep_delta == false` drops
/// Dirac samples from the histogram, which then must match the pdf of the non-delta part alone. The
/// histogram and pdf are taken in the coordinates `rotate` (an orthonormal map, which keeps solid angle)
/// gives, so that a narrow lobe can be moved from the pole, where the bins are thin wedges, to the equator.
#[allow(clippy::too_many_arguments)]
fn case(
    bsdf: &dyn Bsdf,
    wo: Vec3,
    mask: Lobes,
    keep_delta: bool,
    cfg: Chi2Config,
    rotate: Option<Mat3>,
    seeds: &[u64],
) -> Result<Vec<Chi2Result>, String> {
    let rot = rotate.unwrap_or(Mat3::IDENTITY);
    let mut sample = |u_lobe: f32, u: Vec2| {
        let s = bsdf.sample(&ShadingPoint::ZERO, wo, u_lobe, u, mask, Transport::Radiance)?;
        (keep_delta || !s.lobe.intersects(Lobes::SPECULAR)).then_some(rot * s.wi)
    };
    let pdf = |wi: Vec3| bsdf.pdf(&ShadingPoint::ZERO, wo, rot.transpose() * wi, mask);
    let results = run_seeds(&cfg, seeds, &mut sample, &pdf)
        .map_err(|e| format!("wo={wo}: rejected before the statistic: {e:?}"))?;
    let level = sidak(ALPHA, N_CASES * SEEDS);
    for r in &results {
        if r.p_value < level {
            return Err(format!("wo={wo}: p = {} < {level}", r.p_value));
        }
        // The landed fraction's standard deviation is at most sqrt(1/4 / SAMPLES) = 8.7e-4: 5e-3 is 5.8 of it.
        if (r.pdf_integral - r.histogram_sum).abs() >= 5e-3 {
            return Err(format!("wo={wo}: pdf integral vs landed fraction {r:?}"));
        }
    }
    Ok(results)
}

#[test]
fn lambertian() {
    let b = Lambertian::new(Vec3::new(0.8, 0.5, 0.2));
    for a in ANGLES {
        check("lambertian", &b, wo_at(a, false), Lobes::ALL, true);
    }
}

#[test]
fn lambertian_pdf_integrates_to_one() {
    let b = Lambertian::new(Vec3::ONE);
    let t = chi2::tabulate_pdf(&Chi2Config::default(), &|wi| b.pdf(&ShadingPoint::ZERO, Vec3::Z, wi, Lobes::ALL));
    let sum: f64 = t.iter().sum();
    assert!((sum - 1.0).abs() < 1e-4, "integral {sum}");
}

#[test]
fn oren_nayar() {
    for alpha in [0.0, 0.3, 1.0, 1e4] {
        let b = OrenNayar::new(Vec3::splat(0.7), alpha);
        for a in ANGLES {
            check(&format!("oren-nayar alpha={alpha}"), &b, wo_at(a, false), Lobes::ALL, true);
        }
    }
}

#[test]
fn blend_diffuse_mirror_masked_to_diffuse() {
    let b = Blend::new(0.4, Arc::new(Lambertian::new(Vec3::splat(0.5))), Arc::new(Conductor::mirror(Vec3::ONE)));
    for a in ANGLES {
        check("blend lambertian+mirror, DIFFUSE", &b, wo_at(a, false), Lobes::DIFFUSE, true);
    }
}

#[test]
fn blend_rough_glass_masked_to_diffuse() {
    let glass = Dielectric::new(1.5, 1.0, Vec3::ONE, Vec3::ONE);
    let b = Blend::new(0.7, Arc::new(OrenNayar::new(Vec3::splat(0.9), 0.5)), Arc::new(glass));
    for a in ANGLES {
        check("blend oren-nayar+glass, DIFFUSE", &b, wo_at(a, false), Lobes::DIFFUSE, true);
    }
}

/// With every lobe allowed, the non-delta samples alone follow the mixture pdf, which integrates to the
/// probability of picking the diffuse component.
#[test]
fn blend_all_lobes_continuous_part() {
    let b = Blend::new(0.25, Arc::new(Conductor::mirror(Vec3::ONE)), Arc::new(Lambertian::new(Vec3::splat(0.6))));
    for a in ANGLES {
        check("blend mirror+lambertian, ALL (cont.)", &b, wo_at(a, false), Lobes::ALL, false);
    }
}

/// Plastic's diffuse lobe, alone and as the continuous part of the whole (its probability then depends on
/// `F(wo)`).
#[test]
fn plastic() {
    let b = Plastic::new(1.49, Vec3::new(0.7, 0.4, 0.2), Vec3::ONE, false, false);
    for a in ANGLES {
        check("plastic, diffuse", &b, wo_at(a, false), Lobes::DIFFUSE, true);
        check("plastic, ALL (cont.)", &b, wo_at(a, false), Lobes::ALL, false);
    }
}

#[test]
fn twosided_from_below() {
    let b = TwoSided::new(Arc::new(OrenNayar::new(Vec3::splat(0.5), 0.3)));
    for a in [20.0, 70.0] {
        check("twosided oren-nayar, back face", &b, wo_at(a, true), Lobes::ALL, true);
    }
}

/// Rough conductors (Fresnel of a real metal, so the weights vary too): Beckmann and GGX, isotropic narrow
/// and wide and anisotropic, sampling visible normals or the whole distribution, from normal to grazing
/// view. Binned finely, with the mirror direction of `wo` turned to the equator.
#[test]
fn roughconductor() {
    let cfg = Chi2Config { z_bins: 80, phi_bins: 160, ..default_cfg() };
    let ior = ComplexIor { eta: Vec3::new(0.2, 0.9, 1.1), k: Vec3::new(3.9, 2.4, 2.2) };
    for kind in [MicrofacetType::Beckmann, MicrofacetType::Ggx] {
        for (au, av) in [(0.1, 0.1), (0.5, 0.5), (0.08, 0.35)] {
            for visible in [true, false] {
                let b = RoughConductor::new(Microfacet::new(kind, au, av, visible), Some(ior), Vec3::ONE);
                let name = format!("rough {kind:?} {au}x{av} visible={visible}");
                for a in ANGLES {
                    let wo = wo_at(a, false);
                    let rot = mirror_to_equator(wo);
                    check_with(&name, &b, wo, Lobes::ALL, true, cfg, Some(rot));
                }
            }
        }
    }
}

/// Rough dielectrics (reflection and refraction together, and refraction alone), Beckmann and GGX, isotropic
/// narrow and wide and anisotropic, both samplers, from outside and from inside (where the refracted lobe
/// narrows and total internal reflection takes over at grazing angles). Both lobes lie near the plane of
/// incidence, which the binning turns to the equator.
#[test]
fn roughdielectric() {
    let cfg = Chi2Config { z_bins: 80, phi_bins: 160, ..default_cfg() };
    for kind in [MicrofacetType::Beckmann, MicrofacetType::Ggx] {
        for (au, av) in [(0.1, 0.1), (0.5, 0.5), (0.08, 0.35)] {
            for visible in [true, false] {
                let b = RoughDielectric::new(Microfacet::new(kind, au, av, visible), 1.5, 1.0, Vec3::ONE, Vec3::ONE);
                let name = format!("rough glass {kind:?} {au}x{av} visible={visible}");
                for a in ANGLES {
                    for below in [false, true] {
                        check_with(&name, &b, wo_at(a, below), Lobes::ALL, true, cfg, Some(incidence_to_equator()));
                    }
                }
            }
        }
    }
    let b = RoughDielectric::new(Microfacet::new(MicrofacetType::Ggx, 0.3, 0.3, true), 1.5, 1.0, Vec3::ONE, Vec3::ONE);
    for a in [30.0, 60.0] {
        for below in [false, true] {
            let (wo, rot) = (wo_at(a, below), Some(incidence_to_equator()));
            check_with("rough glass, transmission only", &b, wo, Lobes::GLOSSY_TRANSMISSION, true, cfg, rot);
        }
    }
}

/// Rough plastic's glossy and diffuse lobes together (their mixture pdf depends on the coat's
/// transmittance at `wo`), Beckmann and GGX, narrow and wide, both samplers.
#[test]
fn roughplastic() {
    let cfg = Chi2Config { z_bins: 80, phi_bins: 160, ..default_cfg() };
    for kind in [MicrofacetType::Beckmann, MicrofacetType::Ggx] {
        for alpha in [0.1, 0.5] {
            for visible in [true, false] {
                let coat = Microfacet::new(kind, alpha, alpha, visible);
                let b = RoughPlastic::new(coat, 1.49, Vec3::new(0.7, 0.4, 0.2), Vec3::ONE, false, false);
                let name = format!("rough plastic {kind:?} {alpha} visible={visible}");
                for a in ANGLES {
                    let wo = wo_at(a, false);
                    check_with(&name, &b, wo, Lobes::ALL, true, cfg, Some(mirror_to_equator(wo)));
                }
            }
        }
    }
}

/// An orthonormal map taking the plane of incidence of [`wo_at`]'s directions (azimuth 0.7) to the equator.
fn incidence_to_equator() -> Mat3 {
    let n = Vec3::new(-0.7f32.sin(), 0.7f32.cos(), 0.0);
    Mat3::from_cols(Vec3::Z, n.cross(Vec3::Z), n).transpose()
}

/// An orthonormal map taking the mirror direction of `wo` to `+x`, on the equator.
fn mirror_to_equator(wo: Vec3) -> Mat3 {
    let r = Vec3::new(-wo.x, -wo.y, wo.z);
    let a = r.any_orthonormal_vector();
    let b = r.cross(a);
    Mat3::from_cols(r, a, b).transpose()
}

/// The harness must reject a sampler whose distribution is slightly off its pdf: cosine samples against a pdf
/// with 10% of its mass moved to the uniform hemisphere.
#[test]
fn harness_rejects_wrong_pdf() {
    let b = Lambertian::new(Vec3::ONE);
    let mut sample = |u_lobe: f32, u: Vec2| {
        b.sample(&ShadingPoint::ZERO, Vec3::Z, u_lobe, u, Lobes::ALL, Transport::Radiance).map(|s| s.wi)
    };
    let wrong =
        |wi: Vec3| if wi.z > 0.0 { 0.9 * wi.z / std::f32::consts::PI + 0.1 / std::f32::consts::TAU } else { 0.0 };
    let r = run(&Chi2Config::default(), &mut sample, &wrong).expect("statistic");
    assert!(r.p_value < 1e-6, "p = {}", r.p_value);
    // And a pdf with too much mass fails the pre-check.
    let heavy = |wi: Vec3| 1.2 * b.pdf(&ShadingPoint::ZERO, Vec3::Z, wi, Lobes::ALL);
    assert!(run(&Chi2Config::default(), &mut sample, &heavy).is_err());
}

#[test]
fn ln_gamma_matches_factorials() {
    let mut fact = 1.0f64;
    for n in 1..30 {
        assert!((ln_gamma(n as f64) - fact.ln()).abs() < 1e-10 * fact.ln().max(1.0), "n = {n}");
        fact *= n as f64;
    }
    assert!((ln_gamma(0.5) - std::f64::consts::PI.sqrt().ln()).abs() < 1e-12);
}

/// The chi-square survival function against its closed forms for even dof and against quadrature of the
/// density for odd and large dof.
#[test]
fn chi2_sf_known_values() {
    for x in [0.1, 1.0, 3.0, 10.0, 40.0] {
        let e = (-0.5f64 * x).exp();
        assert!((chi2_sf(x, 2) - e).abs() < 1e-12);
        assert!((chi2_sf(x, 4) - e * (1.0 + x / 2.0)).abs() < 1e-12);
        assert!((chi2_sf(x, 6) - e * (1.0 + x / 2.0 + x * x / 8.0)).abs() < 1e-12);
    }
    for dof in [1usize, 3, 9, 57, 99, 190] {
        let k = dof as f64;
        let density = |t: f64| ((k / 2.0 - 1.0) * t.ln() - t / 2.0 - (k / 2.0) * 2f64.ln() - ln_gamma(k / 2.0)).exp();
        for x in [0.5 * k, k, k + 3.0 * (2.0 * k).sqrt()] {
            // Simpson's rule on [x, x + 400].
            let n = 200_000;
            let h = 400.0 / n as f64;
            let mut s = density(x) + density(x + 400.0);
            for i in 1..n {
                s += density(x + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
            }
            let q = s * h / 3.0;
            assert!((chi2_sf(x, dof) - q).abs() < 1e-7, "dof {dof} x {x}: {} vs {q}", chi2_sf(x, dof));
        }
    }
}

/// A BSDF to break: name, BSDF, binning, `theta_o` in degrees, and the [`Mutation::Warp`] it is bent by.
type MutantBase = (&'static str, Arc<dyn Bsdf>, Chi2Config, f32, f32);

/// Mutation check of the family: samplers drawing from a slightly wrong distribution (the first direction
/// variate `u.x` bent to `u.x^1.05`, `u.x^1.1` for the rough conductor; `pdf` unchanged) and pdfs reported
/// 1.1x are rejected, through the same [`case`] with the family's seeds, samples and level; the rough case
/// uses the rough conductor's binning. Measured over 20 seed sets: the bent samplers are rejected on 20 of
/// 20 (the diffuse ones already at `u.x^1.02`, the rough conductor on 17-20 of 20 at `u.x^1.05`, 0 at
/// `u.x^1.02`), pdfs 1.01x on 20 of 20; `u.x^1.01` is below the family's power (0 of 20).
#[test]
fn sampling_check_rejects_wrong_samplers_and_pdfs() {
    let fine = Chi2Config { z_bins: 80, phi_bins: 160, ..default_cfg() };
    let ggx = Microfacet::new(MicrofacetType::Ggx, 0.3, 0.3, true);
    let bases: [MutantBase; 3] = [
        ("lambertian", Arc::new(Lambertian::new(Vec3::splat(0.8))), default_cfg(), 30.0, 0.05),
        ("oren-nayar", Arc::new(OrenNayar::new(Vec3::splat(0.7), 0.5)), default_cfg(), 60.0, 0.05),
        ("rough conductor", Arc::new(RoughConductor::new(ggx, None, Vec3::ONE)), fine, 30.0, 0.1),
    ];
    for (name, b, cfg, deg, warp) in bases {
        let wo = wo_at(deg, false);
        let rot = (name == "rough conductor").then(|| mirror_to_equator(wo));
        for m in [Mutation::Warp(warp), Mutation::Pdf(1.1)] {
            let mutant = Mutant::new(b.clone(), m);
            let r = case(&mutant, wo, Lobes::ALL, true, cfg, rot, &case_seeds(name, wo, 1));
            assert!(r.is_err(), "{name} {m:?} passed: {r:?}");
        }
        // The unbroken BSDF on the same seeds passes.
        case(b.as_ref(), wo, Lobes::ALL, true, cfg, rot, &case_seeds(name, wo, 1)).unwrap_or_else(|e| panic!("{e}"));
    }
}

/// Pooling keeps every expected and observed count: small bins are pooled in order of expectation into cells
/// of at least the threshold, a remainder of at least 1 stays a cell, a smaller one joins the last pooled
/// cell, or the smallest regular bin when nothing was pooled.
#[test]
fn pooling_drops_no_expected_mass() {
    let total = |cells: &[(f64, f64)]| cells.iter().fold((0.0, 0.0), |a, c| (a.0 + c.0, a.1 + c.1));
    // (observed, expected, cells after pooling)
    let cases: [(Vec<u64>, Vec<f64>, usize); 4] = [
        // 4 regular bins; 11 small ones of 0.5 (5.5): one pooled cell of 5 and a remainder of 0.5 joining it.
        (vec![10, 12, 9, 11].into_iter().chain([1; 11]).collect(), [10.0; 4].into_iter().chain([0.5; 11]).collect(), 5),
        // Small bins of 0.1 and 3.0 (3.1 in all, nothing pooled): the remainder is a cell of its own.
        (vec![20, 30, 0, 7], vec![20.0, 30.0, 0.1, 3.0], 3),
        // A remainder of 0.3 and nothing pooled: it joins the smallest regular bin.
        (vec![40, 9, 3], vec![40.0, 8.0, 0.3], 2),
        // Bins expecting nothing and observing nothing are no cell.
        (vec![6, 0, 7, 5], vec![6.0, 0.0, 7.0, 5.0], 3),
    ];
    for (obs, exp, n) in cases {
        let cells = chi2::pool(&obs, &exp).expect("pooled");
        let (o, e) = total(&cells);
        assert_eq!(cells.len(), n, "{obs:?} {exp:?}: {cells:?}");
        assert!((o - obs.iter().sum::<u64>() as f64).abs() < 1e-9 && (e - exp.iter().sum::<f64>()).abs() < 1e-9);
        assert!(cells.iter().all(|c| c.1 >= 1.0), "{cells:?}");
    }
    assert!(matches!(chi2::pool(&[3, 1], &[3.0, 0.0]), Err(chi2::Chi2Error::ZeroExpected { bin: 1, observed: 1 })));
}

/// The harness sees an error that lives only in low-expectation bins: a pdf of cosine lobe plus a uniform
/// share of `8e-6`, under which the lower hemisphere's 100 bins expect 0.04 samples each (4 in all, none
/// reaching the pooling threshold). A sampler that draws the uniform part ten times too often puts about 40
/// samples there and is rejected (a pooling that dropped its remainder would see nothing wrong); the correct
/// sampler passes, on three seeds each at the Sidak level of 1e-3. Measured over 20 seed sets: the correct
/// sampler and the ten-times one are told apart on 20 of 20; three times the share is caught on 3 of 20.
#[test]
fn harness_sees_errors_in_low_expectation_bins() {
    let b = Lambertian::new(Vec3::ONE);
    let eps = 8e-6f32;
    let pdf = |wi: Vec3| (1.0 - eps) * wi.z.max(0.0) / std::f32::consts::PI + eps / (4.0 * std::f32::consts::PI);
    let sampler = |share: f32| {
        let b = &b;
        move |u_lobe: f32, u: Vec2| {
            if u_lobe < share {
                let z = 1.0 - 2.0 * u.x;
                let (r, phi) = ((1.0 - z * z).max(0.0).sqrt(), std::f32::consts::TAU * u.y);
                return Some(Vec3::new(r * phi.cos(), r * phi.sin(), z));
            }
            b.sample(&ShadingPoint::ZERO, Vec3::Z, 0.5, u, Lobes::ALL, Transport::Radiance).map(|s| s.wi)
        }
    };
    let level = sidak(1e-3, 3);
    let s = seeds(77, 3);
    let cfg = Chi2Config::default();
    for r in run_seeds(&cfg, &s, &mut sampler(eps), &pdf).expect("statistic") {
        assert!(r.p_value >= level, "correct sampler: {r:?}");
    }
    for r in run_seeds(&cfg, &s, &mut sampler(10.0 * eps), &pdf).expect("statistic") {
        assert!(r.p_value < level, "ten times the uniform share: {r:?}");
    }
}
