//! Per-sample consistency (`weight == f |cos| / pdf`), white furnaces bounded on both sides, Oren-Nayar's
//! limits, and the mutation checks showing that the consistency and furnace families reject a weight that
//! disagrees with `f |cos| / pdf` and a BSDF with 5% less energy.

mod bsdf_mutants;
mod common;

use bsdf_mutants::{Mutant, Mutation};
use caustic::bsdf::{
    Blend, Bsdf, BsdfSample, ComplexIor, Conductor, Dielectric, Lambertian, Lobes, Microfacet, MicrofacetType,
    OrenNayar, Plastic, RoughDielectric, RoughPlastic, ShadingPoint, ThinDielectric, Transport, TwoSided,
};
use common::chi2::{seeds, sidak, two_sided_z};
use glam::{DVec3, Vec2, Vec3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use std::f32::consts::PI;
use std::sync::Arc;

fn wo_at(deg: f32, phi: f32) -> Vec3 {
    let t = deg.to_radians();
    Vec3::new(t.sin() * phi.cos(), t.sin() * phi.sin(), t.cos())
}

const WO_DEGREES: [f32; 6] = [0.0, 25.0, 50.0, 60.0, 75.0, 89.0];

/// Seeds every statistical case of this file runs on.
const SEEDS: usize = 3;

/// False-rejection rate of each statistical family of this file (one test function), shared by Sidak's
/// correction over its cases, its seeds and the three channels: a change that only reshuffles the random
/// streams fails a given family with probability 1e-3.
const FAMILY_ALPHA: f64 = 1e-3;

/// The `z` of one test in a family of `tests` two-sided tests at [`FAMILY_ALPHA`] (Sidak).
fn family_z(tests: usize) -> f64 {
    two_sided_z(sidak(FAMILY_ALPHA, tests))
}

/// Draws `n` samples of `b` at each of [`WO_DEGREES`], from above and from below, the transport modes taken
/// in turn, and hands each `(wo, mode, sample)` to `check`; stops at the first complaint.
fn for_each_sample(
    b: &dyn Bsdf,
    rng: &mut Pcg64,
    n: usize,
    modes: &[Transport],
    mut check: impl FnMut(Vec3, Transport, BsdfSample) -> Result<(), String>,
) -> Result<(), String> {
    for deg in WO_DEGREES {
        for below in [false, true] {
            let mut wo = wo_at(deg, 0.3);
            if below {
                wo.z = -wo.z;
            }
            for i in 0..n {
                let mode = modes[i % modes.len()];
                let u = Vec2::new(rng.random(), rng.random());
                if let Some(s) = b.sample(&ShadingPoint::ZERO, wo, rng.random(), u, Lobes::ALL, mode) {
                    check(wo, mode, s)?;
                }
            }
        }
    }
    Ok(())
}

/// The consistency family: every sampled weight is finite and non-negative, the sample's pdf is `pdf`'s,
/// and the weight is `f |cos| / pdf` (times `eta^2` in importance transport when `adjoint`, the adjoint BSDF
/// of refraction) to relative tolerance `tol` (of the largest channel, floored at `floor`); returns the
/// number of non-delta samples checked. Deterministic: the seed only picks the directions.
// Negated comparisons, so that a NaN fails.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn weights_consistent(
    b: &dyn Bsdf,
    rng: &mut Pcg64,
    n: usize,
    modes: &[Transport],
    adjoint: bool,
    (tol, floor): (f32, f32),
) -> Result<usize, String> {
    let mut checked = 0;
    for_each_sample(b, rng, n, modes, |wo, mode, s| {
        if !(s.weight.is_finite() && s.weight.min_element() >= 0.0) {
            return Err(format!("{b:?}: weight {}", s.weight));
        }
        if s.lobe.intersects(Lobes::SPECULAR) {
            return Ok(());
        }
        if (s.eta != 1.0) != (s.lobe == Lobes::GLOSSY_TRANSMISSION) {
            return Err(format!("{b:?}: eta {} on lobe {:?}", s.eta, s.lobe));
        }
        let pdf = b.pdf(&ShadingPoint::ZERO, wo, s.wi, Lobes::ALL);
        if !((pdf - s.pdf).abs() <= tol * pdf) {
            return Err(format!("{b:?} wo={wo}: pdf {pdf} vs sampled {}", s.pdf));
        }
        let eta2 = if adjoint && mode == Transport::Importance { s.eta * s.eta } else { 1.0 };
        let expect = b.eval(&ShadingPoint::ZERO, wo, s.wi, Lobes::ALL) * (s.wi.z.abs() * eta2 / pdf);
        let err = (expect - s.weight).abs().max_element();
        if !(err <= tol * expect.max_element().max(floor)) {
            return Err(format!("{b:?} wo={wo} wi={}: weight {} vs f cos / pdf {expect}", s.wi, s.weight));
        }
        checked += 1;
        Ok(())
    })?;
    Ok(checked)
}

/// The diffuse, blended, two-sided and plastic BSDFs whose `weight == f |cos| / pdf` is checked.
fn smooth_bsdfs() -> Vec<Arc<dyn Bsdf>> {
    let grey = Vec3::new(0.9, 0.5, 0.1);
    vec![
        Arc::new(Lambertian::new(grey)),
        Arc::new(OrenNayar::new(grey, 0.0)),
        Arc::new(OrenNayar::new(grey, 0.3)),
        Arc::new(OrenNayar::new(grey, 1.0)),
        Arc::new(OrenNayar::new(grey, 1e4)),
        Arc::new(Blend::new(0.6, Arc::new(Lambertian::new(grey)), Arc::new(OrenNayar::new(Vec3::ONE, 0.8)))),
        Arc::new(Blend::new(0.5, Arc::new(Conductor::mirror(grey)), Arc::new(OrenNayar::new(grey, 0.8)))),
        Arc::new(Blend::new(0.3, Arc::new(OrenNayar::new(grey, 0.2)), Arc::new(Dielectric::new(1.5, 1.0, grey, grey)))),
        Arc::new(TwoSided::new(Arc::new(OrenNayar::new(grey, 0.5)))),
        Arc::new(Plastic::new(1.49, grey, Vec3::ONE, false, false)),
        Arc::new(Plastic::new(1.9, grey, Vec3::new(0.8, 0.8, 0.5), true, true)),
        Arc::new(Blend::new(0.4, Arc::new(ThinDielectric::new(1.5, 1.0, grey, grey)), Arc::new(Lambertian::new(grey)))),
    ]
}

/// Tolerance of the smooth BSDFs' consistency check: f32 rounding of `eval`, `pdf` and the weight.
const SMOOTH_TOL: (f32, f32) = (1e-4, 1e-6);

#[test]
fn weight_is_f_cos_over_pdf() {
    let mut rng = Pcg64::seed_from_u64(1);
    let mut checked = 0;
    for b in smooth_bsdfs() {
        checked += weights_consistent(b.as_ref(), &mut rng, 20_000, &[Transport::Radiance], false, SMOOTH_TOL)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    assert!(checked > 500_000, "only {checked} non-delta samples");
}

/// Mutation check of the consistency family: a weight 1% off `f |cos| / pdf`, or a `pdf` reported 1.1x,
/// is rejected on every BSDF; 5% less energy (`eval` and weight scaled together) is not its business and
/// passes (the furnace below rejects it).
#[test]
fn weight_check_rejects_a_weight_off_f_cos_over_pdf() {
    let mut rng = Pcg64::seed_from_u64(101);
    for b in smooth_bsdfs() {
        for m in [Mutation::Weight(1.01), Mutation::Pdf(1.1)] {
            let mutant = Mutant::new(b.clone(), m);
            let r = weights_consistent(&mutant, &mut rng, 2_000, &[Transport::Radiance], false, SMOOTH_TOL);
            assert!(r.is_err(), "{mutant:?} passed the weight check");
        }
        let lossy = Mutant::new(b.clone(), Mutation::Energy(0.95));
        weights_consistent(&lossy, &mut rng, 2_000, &[Transport::Radiance], false, SMOOTH_TOL)
            .unwrap_or_else(|e| panic!("consistent scaling rejected: {e}"));
    }
}

/// Mean weight per channel over `n` samples of one seed, and the standard error of that mean (the sample
/// standard deviation of the weights over `sqrt n`).
fn mean_weight(b: &dyn Bsdf, wo: Vec3, mask: Lobes, mode: Transport, n: usize, seed: u64) -> (DVec3, DVec3) {
    let mut rng = Pcg64::seed_from_u64(seed);
    let (mut s1, mut s2) = (DVec3::ZERO, DVec3::ZERO);
    for _ in 0..n {
        let u = Vec2::new(rng.random(), rng.random());
        if let Some(s) = b.sample(&ShadingPoint::ZERO, wo, rng.random(), u, mask, mode) {
            let w = s.weight.as_dvec3();
            s1 += w;
            s2 += w * w;
        }
    }
    let m = s1 / n as f64;
    (m, ((s2 / n as f64 - m * m).max(DVec3::ZERO) / n as f64).powf(0.5))
}

/// A furnace case: on each seed, each channel's mean weight lies within `z` standard errors of the mean of
/// `reference` (by the central limit theorem the mean of `n` i.i.d. weights of variance `v` is normal with
/// variance `v / n`, estimated by the sample variance), plus `slack` for the reference's own error.
#[allow(clippy::too_many_arguments)]
fn furnace(
    b: &dyn Bsdf,
    wo: Vec3,
    mask: Lobes,
    mode: Transport,
    reference: DVec3,
    slack: f64,
    seeds: &[u64],
    (n, z): (usize, f64),
) -> Result<(), String> {
    for &seed in seeds {
        let (mean, se) = mean_weight(b, wo, mask, mode, n, seed);
        let bound = z * se + DVec3::splat(slack);
        if !(mean - reference).abs().cmple(bound).all() {
            return Err(format!("{b:?} wo={wo} seed {seed}: mean weight {mean} +- {se}, albedo {reference}"));
        }
    }
    Ok(())
}

/// Directional albedo per channel by quadrature of `f cos` over `wo`'s hemisphere, midpoint rule in
/// `(cos theta, phi)` on `k x k` points.
fn albedo_quadrature_k(b: &dyn Bsdf, wo: Vec3, k: usize) -> DVec3 {
    let side = if wo.z < 0.0 { -1.0 } else { 1.0 };
    let mut sum = DVec3::ZERO;
    for i in 0..k {
        let z = (i as f32 + 0.5) / k as f32;
        for j in 0..k {
            let phi = 2.0 * PI * (j as f32 + 0.5) / k as f32;
            let r = (1.0 - z * z).sqrt();
            let wi = Vec3::new(r * phi.cos(), r * phi.sin(), side * z);
            sum += (b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL) * z).as_dvec3();
        }
    }
    sum * (2.0 * PI as f64) / (k * k) as f64
}

/// Albedo by quadrature on 400 x 400 points, and a bound on its error: the midpoint rule's error falls as
/// `h^2`, so the error of the finer rule is a third of its difference from the rule on 200 x 200; the
/// difference itself (three times that) is the bound, plus 1e-5 for f32 rounding of the summed `f cos`.
fn albedo_with_error(b: &dyn Bsdf, wo: Vec3) -> (DVec3, f64) {
    let (fine, coarse) = (albedo_quadrature_k(b, wo, 400), albedo_quadrature_k(b, wo, 200));
    (fine, (fine - coarse).abs().max_element() + 1e-5)
}

/// Complex numbers as `(re, im)`, for the Fresnel equations of a conductor.
fn cmul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

fn cdiv(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let d = b.0 * b.0 + b.1 * b.1;
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}

fn csqrt(a: (f64, f64)) -> (f64, f64) {
    let r = (a.0 * a.0 + a.1 * a.1).sqrt();
    let re = ((r + a.0) / 2.0).sqrt();
    (re, ((r - a.0) / 2.0).sqrt().copysign(a.1))
}

/// Unpolarised Fresnel reflectance of a smooth interface of complex relative index `n` seen at `cos_i`,
/// straight from the amplitude coefficients (Born and Wolf 1999, 1.5.2 and 14.2: `r_s = (cos_i - c) /
/// (cos_i + c)`, `r_p = (n^2 cos_i - c) / (n^2 cos_i + c)`, `c = sqrt(n^2 - sin^2 theta_i)`), in f64,
/// sharing nothing with `src/bsdf/fresnel.rs`'s closed forms.
fn fresnel_exact(cos_i: f64, n: (f64, f64)) -> f64 {
    let n2 = cmul(n, n);
    let c = csqrt((n2.0 - (1.0 - cos_i * cos_i), n2.1));
    let norm = |a: (f64, f64)| a.0 * a.0 + a.1 * a.1;
    let rs = cdiv((cos_i - c.0, -c.1), (cos_i + c.0, c.1));
    let rp = cdiv((n2.0 * cos_i - c.0, n2.1 * cos_i - c.1), (n2.0 * cos_i + c.0, n2.1 * cos_i + c.1));
    0.5 * (norm(rs) + norm(rp))
}

/// The white furnace's BSDFs: each with the mode it runs in, the albedo of its Dirac lobes per channel at
/// `wo` (known in closed form), and whether it conserves energy exactly (its albedo then must be 1).
type WhiteCase = (&'static str, Arc<dyn Bsdf>, Transport, fn(Vec3) -> DVec3, bool);

fn white_bsdfs() -> Vec<WhiteCase> {
    let white = Vec3::ONE;
    let r = Transport::Radiance;
    let none: fn(Vec3) -> DVec3 = |_| DVec3::ZERO;
    let one: fn(Vec3) -> DVec3 = |_| DVec3::ONE;
    vec![
        ("lambertian", Arc::new(Lambertian::new(white)), r, none, true),
        // Oren-Nayar (Mitsuba's full model) neither conserves energy nor bounds it: it loses some at normal
        // view and gains some at grazing view; its albedo is the quadrature.
        ("oren-nayar 0.3", Arc::new(OrenNayar::new(white, 0.3)), r, none, false),
        ("oren-nayar 1", Arc::new(OrenNayar::new(white, 1.0)), r, none, false),
        ("oren-nayar 1e4", Arc::new(OrenNayar::new(white, 1e4)), r, none, false),
        ("oren-nayar inf", Arc::new(OrenNayar::new(white, f32::INFINITY)), r, none, false),
        ("mirror", Arc::new(Conductor::mirror(white)), r, one, true),
        // Flux is conserved across glass; radiance is not (it scales by eta^2), so glass runs on importance.
        ("glass", Arc::new(Dielectric::new(1.5, 1.0, white, white)), Transport::Importance, one, true),
        ("glass, radiance", Arc::new(Dielectric::new(1.5, 1.0, white, white)), r, glass_radiance_albedo, false),
        (
            "blend",
            Arc::new(Blend::new(0.3, Arc::new(Lambertian::new(white)), Arc::new(Conductor::mirror(white)))),
            r,
            |_| DVec3::splat(0.3),
            true,
        ),
        ("twosided lambertian", Arc::new(TwoSided::new(Arc::new(Lambertian::new(white)))), r, none, true),
        // A conductor loses what its Fresnel reflectance does not reflect.
        (
            "gold",
            Arc::new(Conductor::new(white, gold())),
            r,
            |wo| {
                let g = gold();
                let f = |c: usize| fresnel_exact(wo.z as f64, (g.eta[c] as f64, g.k[c] as f64));
                DVec3::new(f(0), f(1), f(2))
            },
            false,
        ),
        ("thin glass", Arc::new(ThinDielectric::new(1.5, 1.0, white, white)), r, one, true),
        // Plastic: F(wo) from the coat, the rest from the diffuse base through it (quadrature); 1.001 in all,
        // Mitsuba's fit of the coat's diffuse reflectance (`fresnel::diffuse_reflectance`) not being exact.
        ("plastic", Arc::new(Plastic::new(1.49, white, white, false, false)), r, plastic_specular, false),
        ("plastic nonlinear", Arc::new(Plastic::new(1.49, white, white, false, true)), r, plastic_specular, false),
    ]
}

/// The specular albedo of a white plastic coat of index 1.49: the Fresnel reflectance at `wo`.
fn plastic_specular(wo: Vec3) -> DVec3 {
    DVec3::splat(fresnel_exact(wo.z as f64, (1.49, 0.0)))
}

/// Glass in radiance transport from outside: `R + (1 - R) / eta^2` (refraction scales radiance by
/// `1 / eta^2`, Veach 1997, 5.2); from inside `R + (1 - R) eta^2`.
fn glass_radiance_albedo(wo: Vec3) -> DVec3 {
    let (eta, cos) = if wo.z > 0.0 { (1.5, wo.z as f64) } else { (1.0 / 1.5, -wo.z as f64) };
    let r = fresnel_exact(cos, (eta, 0.0));
    DVec3::splat(r + (1.0 - r) / (eta * eta))
}

/// Mitsuba's RGB index of gold.
fn gold() -> ComplexIor {
    ComplexIor { eta: Vec3::new(0.1431, 0.3749, 1.4425), k: Vec3::new(3.9831, 2.3857, 1.6032) }
}

/// Samples per seed of the white furnace: 200,000 over [`SEEDS`] seeds, as many in all as one seed had.
const FURNACE_N: usize = 66_667;

/// `wo` of the white furnace case `name` at `deg` degrees (the two-sided one from below).
fn furnace_wo(name: &str, deg: f32) -> Vec3 {
    let wo = wo_at(deg, 1.1);
    if name.starts_with("twosided") {
        Vec3::new(wo.x, wo.y, -wo.z)
    } else {
        wo
    }
}

/// The white furnace, bounded on both sides: every BSDF's mean weight equals its directional albedo, the
/// closed-form albedo of its Dirac lobes plus the quadrature of `f cos` over the rest, within noise; where the
/// BSDF conserves energy exactly that albedo is 1, and Oren-Nayar's at normal view is its closed form. Per
/// test, the level that keeps the family at [`FAMILY_ALPHA`] over 14 BSDFs x 6 angles x 3 seeds x 3 channels
/// (z = 4.8).
#[test]
fn white_furnace_matches_the_albedo() {
    let cases = white_bsdfs();
    let z = family_z(cases.len() * WO_DEGREES.len() * SEEDS * 3);
    for (k, (name, b, mode, dirac, conserving)) in cases.into_iter().enumerate() {
        for (i, deg) in WO_DEGREES.into_iter().enumerate() {
            let wo = furnace_wo(name, deg);
            let (q, err) = albedo_with_error(b.as_ref(), wo);
            let albedo = q + dirac(wo);
            println!("furnace {name:<20} theta_o={deg:>4} albedo {albedo:.5} (+- {err:.1e})");
            if conserving {
                assert!((albedo - DVec3::ONE).abs().max_element() < err, "{name} at {deg}: albedo {albedo}");
            }
            if let (Some(alpha), 0.0) = (name.strip_prefix("oren-nayar "), deg) {
                let on = oren_nayar_normal_albedo(alpha.parse().expect("alpha"));
                assert!((albedo.x - on).abs() < err, "{name}: albedo {albedo} at normal view, closed form {on}");
            }
            let s = seeds(1000 * k as u64 + i as u64, SEEDS);
            furnace(b.as_ref(), wo, Lobes::ALL, mode, albedo, err, &s, (FURNACE_N, z))
                .unwrap_or_else(|e| panic!("{name} at {deg}: {e}"));
        }
    }
}

/// The albedo of a white Oren-Nayar at normal view in closed form: there `f = (C1 + C4) / pi` for every `wi`
/// (Oren and Nayar 1994, equations 27-30 with `rho = 1`; see [`oren_nayar_at_normal_view_matches_the_paper`]),
/// `C1 = 1 - s / 2 (s + 0.33)`, `C4 = 0.17 s / (s + 0.13)`, `s = sigma^2 = alpha^2 / 2`.
fn oren_nayar_normal_albedo(alpha: f64) -> f64 {
    let s = alpha * alpha / 2.0;
    let ratio = |c: f64| if s.is_infinite() { 1.0 } else { s / (s + c) };
    1.0 - 0.5 * ratio(0.33) + 0.17 * ratio(0.13)
}

/// Mutation check of the furnace: every white BSDF with 5% less energy (`eval` and weight times 0.95,
/// `weight == f |cos| / pdf` still true) is rejected at each angle, with the same samples and level.
/// Measured over 20 seed sets at these 3 angles: rejected 60 of 60 times for every BSDF; 1% less energy is
/// rejected 60 of 60 except on Oren-Nayar (41-60 of 60, its weights vary); the unbroken BSDFs 0 of 60.
#[test]
fn white_furnace_rejects_five_percent_less_energy() {
    let cases = white_bsdfs();
    let z = family_z(cases.len() * WO_DEGREES.len() * SEEDS * 3);
    for (k, (name, b, mode, dirac, _)) in cases.into_iter().enumerate() {
        let mutant = Mutant::new(b.clone(), Mutation::Energy(0.95));
        for (i, deg) in [0.0, 60.0, 89.0].into_iter().enumerate() {
            let wo = furnace_wo(name, deg);
            let (q, err) = albedo_with_error(b.as_ref(), wo);
            let s = seeds(5000 + 1000 * k as u64 + i as u64, SEEDS);
            let r = furnace(&mutant, wo, Lobes::ALL, mode, q + dirac(wo), err, &s, (FURNACE_N, z));
            assert!(r.is_err(), "{name} at {deg}: 5% less energy passed the furnace");
        }
    }
}

/// The sampled mean weight of a grey Oren-Nayar is its directional albedo, which quadrature of `eval`
/// computes independently; family of 4 alphas x 3 angles x 3 seeds x 3 channels.
#[test]
fn mean_weight_matches_quadrature_of_eval() {
    let z = family_z(4 * 3 * SEEDS * 3);
    for alpha in [0.0, 0.3, 1.0, 1e4] {
        let b = OrenNayar::new(Vec3::splat(0.8), alpha);
        for deg in [0.0, 45.0, 80.0] {
            let wo = wo_at(deg, 0.4);
            let (q, err) = albedo_with_error(&b, wo);
            let s = seeds(alpha.to_bits() as u64 ^ (deg as u64) << 40, SEEDS);
            furnace(&b, wo, Lobes::ALL, Transport::Radiance, q, err, &s, (FURNACE_N, z))
                .unwrap_or_else(|e| panic!("alpha {alpha} at {deg}: {e}"));
        }
    }
}

/// Plastic's diffuse lobe alone: its sampled mean weight is the quadrature of `eval`; with the specular lobe
/// added, `F(wo)` more (family of 2 x 3 angles x 2 masks x 3 seeds x 3 channels); and the thin pane reflects
/// and transmits everything between its two lobes.
#[test]
fn plastic_and_thin_glass_albedos() {
    let z = family_z(2 * 3 * 2 * SEEDS * 3);
    for nonlinear in [false, true] {
        let b = Plastic::new(1.49, Vec3::splat(0.7), Vec3::ONE, false, nonlinear);
        for deg in [0.0, 45.0, 80.0] {
            let wo = wo_at(deg, 0.4);
            let (q, err) = albedo_with_error(&b, wo);
            let s = seeds(nonlinear as u64 * 100 + deg as u64, SEEDS);
            furnace(&b, wo, Lobes::DIFFUSE, Transport::Radiance, q, err, &s, (FURNACE_N, z))
                .unwrap_or_else(|e| panic!("nonlinear {nonlinear} at {deg}, diffuse: {e}"));
            let all = q + plastic_specular(wo);
            let s = seeds(nonlinear as u64 * 100 + deg as u64 + 50, SEEDS);
            furnace(&b, wo, Lobes::ALL, Transport::Radiance, all, err, &s, (FURNACE_N, z))
                .unwrap_or_else(|e| panic!("nonlinear {nonlinear} at {deg}, all: {e}"));
        }
    }
    let pane = ThinDielectric::new(1.5, 1.0, Vec3::ONE, Vec3::ONE);
    for deg in [0.0, 40.0, 85.0] {
        let wo = wo_at(deg, 0.2);
        let r = pane
            .sample(&ShadingPoint::ZERO, wo, 0.5, Vec2::ZERO, Lobes::SPECULAR_REFLECTION, Transport::Radiance)
            .expect("r");
        let t = pane
            .sample(&ShadingPoint::ZERO, wo, 0.5, Vec2::ZERO, Lobes::SPECULAR_TRANSMISSION, Transport::Radiance)
            .expect("t");
        assert!((r.weight.x + t.weight.x - 1.0).abs() < 1e-6 && t.wi == -wo);
        let f = caustic::bsdf::fresnel::dielectric(wo.z, 1.5);
        assert!((r.weight.x - 2.0 * f / (1.0 + f)).abs() < 1e-6);
    }
}

/// The rough dielectrics and plastics: `weight == f |cos| / pdf` in radiance transport, and `eta^2` times
/// that in importance transport (the adjoint BSDF of refraction, see `RoughDielectric`), from both sides.
/// Their `pdf` and `eval` recompute the half vector from the two directions, hence the looser 2e-3.
#[test]
fn rough_weights_are_f_cos_over_pdf() {
    let mut rng = Pcg64::seed_from_u64(7);
    let mut checked = 0;
    for b in rough_bsdfs() {
        checked += weights_consistent(b.as_ref(), &mut rng, 4_000, BOTH_MODES, true, ROUGH_TOL)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    assert!(checked > 300_000, "only {checked} samples");
}

/// Mutation check of the consistency family on the rough BSDFs: a weight 1% off, or a `pdf` reported 1.1x,
/// is rejected on every one.
#[test]
fn rough_weight_check_rejects_a_weight_off_f_cos_over_pdf() {
    let mut rng = Pcg64::seed_from_u64(107);
    for b in rough_bsdfs() {
        for m in [Mutation::Weight(1.01), Mutation::Pdf(1.1)] {
            let mutant = Mutant::new(b.clone(), m);
            let r = weights_consistent(&mutant, &mut rng, 1_000, BOTH_MODES, true, ROUGH_TOL);
            assert!(r.is_err(), "{mutant:?} passed the weight check");
        }
    }
}

const BOTH_MODES: &[Transport] = &[Transport::Radiance, Transport::Importance];

/// Tolerance of the rough BSDFs' consistency check (see [`rough_weights_are_f_cos_over_pdf`]).
const ROUGH_TOL: (f32, f32) = (2e-3, 1e-4);

/// Rough dielectrics and rough plastics, Beckmann and GGX, narrow to wide and anisotropic, both samplers.
fn rough_bsdfs() -> Vec<Arc<dyn Bsdf>> {
    let grey = Vec3::new(0.9, 0.5, 0.1);
    let mut bsdfs: Vec<Arc<dyn Bsdf>> = Vec::new();
    for kind in [MicrofacetType::Beckmann, MicrofacetType::Ggx] {
        for (au, av, visible) in [(0.05, 0.05, true), (0.3, 0.3, false), (0.1, 0.6, true), (1.0, 1.0, false)] {
            let m = Microfacet::new(kind, au, av, visible);
            bsdfs.push(Arc::new(RoughDielectric::new(m, 1.5, 1.0, grey, Vec3::new(0.3, 0.8, 1.0))));
            let iso = Microfacet::new(kind, au, au, visible);
            bsdfs.push(Arc::new(RoughPlastic::new(iso, 1.6, grey, Vec3::new(0.8, 0.9, 1.0), true, visible)));
        }
    }
    bsdfs
}

/// `integral f_I(wo, wi) |cos theta_i| dwi` of a rough dielectric over the sphere, `f_I = eta_p^2 f` the
/// importance BSDF: the energy a single-scattering microfacet interface keeps. By quadrature over the
/// microfacet normal, where the lobes are compact: each normal `m` seen from the front by `wo` gives a
/// reflected and a refracted `wi`, with `dwi = 4 |wi.m| dm` and `dwi = (wo.m + eta_p wi.m)^2 /
/// (eta_p^2 |wi.m|) dm` (Walter et al. 2007, equations 14 and 17); midpoint rule in `(theta_m, phi_m)`.
fn rough_glass_albedo(b: &RoughDielectric, wo: Vec3) -> f64 {
    let (nt, np) = (3000, 720);
    let etap = if wo.z > 0.0 { b.eta } else { 1.0 / b.eta };
    let f = |wi: Vec3| b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL).x as f64 * wi.z.abs() as f64;
    let mut sum = 0.0f64;
    for i in 0..nt {
        let theta = (i as f64 + 0.5) / nt as f64 * (PI as f64 / 2.0);
        let (st, ct) = theta.sin_cos();
        for j in 0..np {
            let phi = (j as f64 + 0.5) / np as f64 * std::f64::consts::TAU;
            let m = Vec3::new((st * phi.cos()) as f32, (st * phi.sin()) as f32, ct as f32);
            let om = wo.dot(m);
            if om * wo.z <= 0.0 {
                continue;
            }
            let r = 2.0 * om * m - wo;
            let mut g = if r.z * wo.z > 0.0 { f(r) * 4.0 * om.abs() as f64 } else { 0.0 };
            let sin2_t = (1.0 - om * om) / (etap * etap);
            if sin2_t < 1.0 {
                let cos_t = (1.0 - sin2_t).sqrt().copysign(om);
                let t = (om / etap - cos_t) * m - wo / etap;
                let im = t.dot(m);
                let jac = ((om + etap * im) as f64).powi(2) / ((etap * etap) as f64 * im.abs() as f64);
                g += f(t) * (etap * etap) as f64 * jac;
            }
            sum += g * st;
        }
    }
    sum * (PI as f64 / 2.0 / nt as f64) * (std::f64::consts::TAU / np as f64)
}

/// A white rough dielectric in a furnace (importance transport, where flux is conserved): reflection and
/// transmission together keep all but what single scattering on microfacets loses, the sampled mean weight
/// equals the quadrature of `eval`, at most 1 and falling as alpha grows, from both sides (from inside the
/// single-scattering losses are larger, so the near-1 bound is checked from outside only). Family of 2 kinds
/// x 5 directions x 3 alphas x 3 seeds x 3 channels; the 5e-3 slack is the Beckmann masking's rational fit
/// (0.35%, see `bsdf_roughconductor.rs`), which the visible-normal sampler does not share.
#[test]
fn rough_glass_furnace_loses_only_single_scattering() {
    let z = family_z(2 * 5 * 3 * SEEDS * 3);
    for kind in [MicrofacetType::Beckmann, MicrofacetType::Ggx] {
        for (deg, below) in [(0.0, false), (50.0, false), (75.0, false), (0.0, true), (30.0, true)] {
            let mut wo = wo_at(deg, 0.6);
            if below {
                wo.z = -wo.z;
            }
            let mut last = f64::INFINITY;
            for alpha in [0.2, 0.5, 1.0] {
                let m = Microfacet::new(kind, alpha, alpha, true);
                let b = RoughDielectric::new(m, 1.5, 1.0, Vec3::ONE, Vec3::ONE);
                let q = rough_glass_albedo(&b, wo);
                println!("rough glass furnace {kind:?} alpha {alpha} wo.z={:+.3}: quadrature {q:.5}", wo.z);
                let s = seeds((kind as u64) << 32 ^ (deg as u64) << 8 ^ below as u64 ^ alpha.to_bits() as u64, SEEDS);
                furnace(&b, wo, Lobes::ALL, Transport::Importance, DVec3::splat(q), 5e-3, &s, (FURNACE_N, z))
                    .unwrap_or_else(|e| panic!("{kind:?} {alpha}: {e}"));
                assert!(q <= 1.002 && q < last + 2e-3, "{kind:?} {alpha} {wo}: albedo {q} after {last}");
                if alpha <= 0.2 && deg <= 50.0 && !below {
                    assert!(q > 0.97, "{kind:?} {alpha} {wo}: albedo {q}");
                }
                last = q;
            }
        }
    }
}

fn random_hemisphere(rng: &mut Pcg64) -> Vec3 {
    let z: f32 = rng.random::<f32>().max(1e-4);
    let phi = 2.0 * PI * rng.random::<f32>();
    let r = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

#[test]
fn oren_nayar_alpha_zero_is_lambertian_bit_for_bit() {
    let mut rng = Pcg64::seed_from_u64(4);
    for rho in [Vec3::ONE, Vec3::new(0.7, 0.31, 0.05), Vec3::ZERO] {
        let (on, l) = (OrenNayar::new(rho, 0.0), Lambertian::new(rho));
        for _ in 0..100_000 {
            let (wo, wi) = (random_hemisphere(&mut rng), random_hemisphere(&mut rng));
            let (a, b) =
                (on.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL), l.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL));
            assert_eq!(a.to_array().map(f32::to_bits), b.to_array().map(f32::to_bits), "wo={wo} wi={wi}");
        }
    }
}

#[test]
fn oren_nayar_huge_alpha_finite_and_non_negative() {
    let mut rng = Pcg64::seed_from_u64(5);
    for alpha in [1e4, 1e20, 1e30, f32::MAX, f32::INFINITY] {
        let b = OrenNayar::new(Vec3::ONE, alpha);
        for _ in 0..100_000 {
            let (wo, wi) = (random_hemisphere(&mut rng), random_hemisphere(&mut rng));
            let f = b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL);
            assert!(f.is_finite() && f.min_element() >= 0.0, "alpha {alpha}: f({wo}, {wi}) = {f}");
        }
        // Directions on the horizon and at the pole.
        for wo in [Vec3::Z, Vec3::new(1.0, 0.0, 1e-7).normalize(), Vec3::new(0.0, -1.0, 1e-30)] {
            for wi in [Vec3::Z, Vec3::new(-1.0, 0.0, 1e-7).normalize(), Vec3::new(0.6, 0.8, 1e-30)] {
                let f = b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL);
                assert!(f.is_finite() && f.min_element() >= 0.0, "alpha {alpha}: f({wo}, {wi}) = {f}");
            }
        }
    }
}

#[test]
fn oren_nayar_is_reciprocal() {
    let mut rng = Pcg64::seed_from_u64(6);
    for alpha in [0.1, 0.5, 1.0, 1e4] {
        let b = OrenNayar::new(Vec3::new(0.9, 0.4, 0.6), alpha);
        for _ in 0..100_000 {
            let (wo, wi) = (random_hemisphere(&mut rng), random_hemisphere(&mut rng));
            let (a, c) =
                (b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL), b.eval(&ShadingPoint::ZERO, wi, wo, Lobes::ALL));
            assert!((a - c).abs().max_element() <= 1e-6 * a.max_element(), "alpha {alpha}: {a} vs {c}");
        }
    }
}

/// Rough diffuse reflection differs from Lambertian in the way Oren and Nayar describe: brighter towards the
/// light at grazing view (retro-reflection), flatter than Lambertian at normal incidence.
#[test]
fn oren_nayar_backscatters() {
    let b = OrenNayar::new(Vec3::ONE, 1.0);
    let l = Lambertian::new(Vec3::ONE);
    let wo = wo_at(70.0, 0.0);
    let back = b.eval(&ShadingPoint::ZERO, wo, wo, Lobes::ALL).x;
    let forward = b.eval(&ShadingPoint::ZERO, wo, Vec3::new(-wo.x, -wo.y, wo.z), Lobes::ALL).x;
    assert!(
        back > forward && back > l.eval(&ShadingPoint::ZERO, wo, wo, Lobes::ALL).x,
        "back {back} forward {forward}"
    );
}

#[test]
fn one_sided_bsdfs_are_black_from_below() {
    let below = Vec3::new(0.3, 0.1, -0.9).normalize();
    let above = Vec3::new(-0.2, 0.4, 0.8).normalize();
    let bsdfs: Vec<Box<dyn Bsdf>> = vec![
        Box::new(Lambertian::new(Vec3::ONE)),
        Box::new(OrenNayar::new(Vec3::ONE, 0.5)),
        Box::new(Conductor::mirror(Vec3::ONE)),
        Box::new(Conductor::new(Vec3::ONE, gold())),
        Box::new(Plastic::new(1.49, Vec3::ONE, Vec3::ONE, false, false)),
    ];
    for b in &bsdfs {
        for (wo, wi) in [(below, above), (above, below), (below, below)] {
            assert_eq!(b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL), Vec3::ZERO);
            assert_eq!(b.pdf(&ShadingPoint::ZERO, wo, wi, Lobes::ALL), 0.0);
        }
        assert!(b.sample(&ShadingPoint::ZERO, below, 0.5, Vec2::splat(0.3), Lobes::ALL, Transport::Radiance).is_none());
    }
    let two = TwoSided::new(Arc::new(Lambertian::new(Vec3::ONE)));
    assert_eq!(two.eval(&ShadingPoint::ZERO, below, Vec3::new(0.0, 0.0, -1.0), Lobes::ALL), Vec3::splat(1.0 / PI));
    assert_eq!(two.eval(&ShadingPoint::ZERO, below, above, Lobes::ALL), Vec3::ZERO);
    let s = two
        .sample(&ShadingPoint::ZERO, below, 0.5, Vec2::splat(0.3), Lobes::ALL, Transport::Radiance)
        .expect("back face sample");
    assert!(s.wi.z < 0.0);
}

/// The plugins build the BSDFs their parameters describe.
#[test]
fn plugins_build_what_their_parameters_describe() {
    let xml = r#"<scene version="3.0.0"><sensor type="perspective"/>
        <shape type="sphere"><bsdf type="blendbsdf"><float name="weight" value="0.2"/>
            <bsdf type="diffuse"/><bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf></bsdf></shape>
        <shape type="sphere"><bsdf type="roughdiffuse"><float name="alpha" value="0"/></bsdf></shape>
        <shape type="sphere"><bsdf type="twosided"><bsdf type="diffuse"/></bsdf></shape>
        <shape type="sphere"><bsdf type="conductor"/></shape>
        <shape type="sphere"><bsdf type="diffuse"/></shape>
    </scene>"#;
    let desc = caustic::loader::load_scene_str(xml, std::path::Path::new("plugins.xml"), &[]).expect("scene loads");
    let b = |i: usize| desc.bsdfs[desc.shapes[i].bsdf].clone();
    let (wo, wi) = (Vec3::Z, Vec3::new(0.0, 0.6, 0.8));
    assert_eq!(b(0).lobes(), Lobes::DIFFUSE | Lobes::SPECULAR);
    assert!(
        (b(0).eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL) - Vec3::splat(0.8 * 0.5 / PI)).abs().max_element() < 1e-7
    );
    assert_eq!(b(1).eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL), b(4).eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL));
    assert!(
        b(2).eval(&ShadingPoint::ZERO, -wo, -wi, Lobes::ALL).x > 0.0
            && b(4).eval(&ShadingPoint::ZERO, -wo, -wi, Lobes::ALL) == Vec3::ZERO
    );
    assert_eq!(b(3).lobes(), Lobes::SPECULAR_REFLECTION);
}

/// At normal view every term with `theta_o` vanishes and Oren and Nayar's equations 27-30 leave
/// `f = rho / pi (C1 + rho C4)`, `C1 = 1 - sigma^2 / (2 (sigma^2 + 0.33))`, `C4 = 0.17 sigma^2 / (sigma^2 + 0.13)`,
/// with Mitsuba 0.6's `sigma = alpha / sqrt 2`.
#[test]
fn oren_nayar_at_normal_view_matches_the_paper() {
    let mut rng = Pcg64::seed_from_u64(7);
    for alpha in [0.2f64, 0.5, 1.0, 3.0] {
        let rho = 0.6f64;
        let b = OrenNayar::new(Vec3::splat(rho as f32), alpha as f32);
        let s2 = alpha * alpha / 2.0;
        let expect = rho / std::f64::consts::PI * (1.0 - 0.5 * s2 / (s2 + 0.33) + rho * 0.17 * s2 / (s2 + 0.13));
        for _ in 0..100 {
            let wi = random_hemisphere(&mut rng);
            let f = b.eval(&ShadingPoint::ZERO, Vec3::Z, wi, Lobes::ALL).x as f64;
            assert!((f - expect).abs() < 1e-6, "alpha {alpha}: {f} vs {expect}");
        }
    }
}
