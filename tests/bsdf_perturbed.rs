//! `normalmap` and `bumpmap`: a nested BSDF queried in a perturbed shading frame (`src/bsdf/perturbed.rs`).
//! A flat normal map changes nothing; sampling matches the pdf (chi-square); the sampled weight is
//! `f |cos| / pdf` for radiance and that of the adjoint BSDF for importance; a mirror under a normal map
//! or a bump map reflects about the normal the texture or the height field's gradient gives; and the
//! loader refuses what Mitsuba refuses, with the place.

mod common;

use caustic::bsdf::{
    Bsdf, BumpMap, Conductor, Lambertian, Lobes, Microfacet, MicrofacetType, NormalMap, Perturbed, RoughConductor,
    RoughPlastic, ShadingPoint, Textured, Transport,
};
use caustic::color::Rgb;
use caustic::loader::load_scene_str;
use caustic::texture::Texture;
use common::chi2::{run_seeds, seeds, sidak, Chi2Config};
use glam::{Vec2, Vec3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use std::path::Path;
use std::sync::Arc;

/// Chi-square cases in this file, for the Sidak correction: 3 nested BSDFs, 2 normals, 3 angles of `wo`,
/// each on [`SEEDS`] seeds of a third of the default samples; the family's false-rejection rate is 1e-3.
const N_TESTS: usize = 18 * SEEDS;
/// Seeds of each chi-square case.
const SEEDS: usize = 3;

/// The encoded colour `(n + 1) / 2` of the direction `n`.
fn encode(n: Vec3) -> Rgb {
    (n.normalize() + Vec3::ONE) * 0.5
}

fn normal_mapped(n: Vec3, nested: Arc<dyn Bsdf>) -> Perturbed<NormalMap> {
    Perturbed::new(NormalMap { normals: Textured::Constant(encode(n)) }, nested)
}

/// A hit on a flat, untilted surface whose tangents are `(2, 0, 0)` and `(0, 0.5, 0)`.
fn flat_point() -> ShadingPoint {
    ShadingPoint {
        uv: Vec2::new(0.3, 0.6),
        dp_du: Vec3::new(2.0, 0.0, 0.0),
        dp_dv: Vec3::new(0.0, 0.5, 0.0),
        ng: Vec3::Z,
    }
}

fn nested_bsdfs() -> Vec<(&'static str, Arc<dyn Bsdf>)> {
    let grey = Vec3::new(0.8, 0.5, 0.2);
    vec![
        ("lambertian", Arc::new(Lambertian::new(grey))),
        (
            "rough conductor",
            Arc::new(RoughConductor::new(Microfacet::new(MicrofacetType::Ggx, 0.3, 0.3, true), None, grey)),
        ),
        (
            "rough plastic",
            Arc::new(RoughPlastic::new(
                Microfacet::new(MicrofacetType::Beckmann, 0.2, 0.2, true),
                1.5,
                grey,
                Vec3::ONE,
                false,
                true,
            )),
        ),
    ]
}

fn wo_at(deg: f32) -> Vec3 {
    let (t, p) = (deg.to_radians(), 0.7f32);
    Vec3::new(t.sin() * p.cos(), t.sin() * p.sin(), t.cos())
}

#[test]
fn a_flat_normal_map_changes_nothing() {
    let at = flat_point();
    let mut rng = Pcg64::seed_from_u64(3);
    for (name, nested) in nested_bsdfs() {
        let b = normal_mapped(Vec3::Z, nested.clone());
        for _ in 0..2000 {
            let wo = common::accel::random_dir(&mut rng);
            let wi = common::accel::random_dir(&mut rng);
            assert_eq!(b.eval(&at, wo, wi, Lobes::ALL), nested.eval(&at, wo, wi, Lobes::ALL), "{name}");
            assert_eq!(b.pdf(&at, wo, wi, Lobes::ALL), nested.pdf(&at, wo, wi, Lobes::ALL), "{name}");
            let (ul, u) = (rng.random(), Vec2::new(rng.random(), rng.random()));
            let got = b.sample(&at, wo, ul, u, Lobes::ALL, Transport::Radiance);
            assert_eq!(got, nested.sample(&at, wo, ul, u, Lobes::ALL, Transport::Radiance), "{name}");
        }
    }
}

#[test]
fn sampling_matches_the_pdf() {
    let at = flat_point();
    let level = sidak(1e-3, N_TESTS);
    for (name, nested) in nested_bsdfs() {
        for n in [Vec3::new(0.4, -0.3, 1.0), Vec3::new(-1.2, 0.5, 1.0)] {
            let b = normal_mapped(n, nested.clone());
            for deg in [0.0, 40.0, 75.0] {
                let wo = wo_at(deg);
                let base = (deg as u64) << 8 | (n.x.to_bits() as u64 & 0xff) | (name.len() as u64) << 20;
                let cfg = Chi2Config { samples: 333_334, ..Chi2Config::default() };
                let mut sample =
                    |ul: f32, u: Vec2| b.sample(&at, wo, ul, u, Lobes::ALL, Transport::Radiance).map(|s| s.wi);
                let pdf = |wi: Vec3| b.pdf(&at, wo, wi, Lobes::ALL);
                let results = run_seeds(&cfg, &seeds(base, SEEDS), &mut sample, &pdf)
                    .unwrap_or_else(|e| panic!("{name} n={n} wo={wo}: {e:?}"));
                for r in results {
                    println!("chi2 {name} n={n} wo.z={:.3}: chi2={:.1} dof={} p={:.4}", wo.z, r.chi2, r.dof, r.p_value);
                    assert!(r.p_value >= level, "{name} n={n} wo={wo}: p = {}", r.p_value);
                    assert!((r.pdf_integral - r.histogram_sum).abs() < 5e-3, "{name} n={n} wo={wo}: {r:?}");
                }
            }
        }
    }
}

/// Radiance: `weight == f(wo, wi) |cos theta_i| / pdf`. Importance: the weight of the adjoint BSDF,
/// `f(wi, wo) |cos theta_i| / pdf` (the nested BSDFs reflect only, so `f'` is reciprocal), wherever the two
/// directions agree on flipping the normal (the adjoint of the flip is approximate, see
/// `src/bsdf/perturbed.rs`).
#[test]
fn weights_are_those_of_the_bsdf_and_of_its_adjoint() {
    let at = flat_point();
    let mut rng = Pcg64::seed_from_u64(11);
    let mut checked = 0;
    for (name, nested) in nested_bsdfs() {
        for n in [Vec3::new(0.4, -0.3, 1.0), Vec3::new(-1.2, 0.5, 1.0), Vec3::new(0.1, 2.0, 0.4)] {
            let b = normal_mapped(n, nested.clone());
            for i in 0..20_000 {
                let wo = common::accel::random_dir(&mut rng);
                let mode = if i % 2 == 0 { Transport::Radiance } else { Transport::Importance };
                let (ul, u) = (rng.random(), Vec2::new(rng.random(), rng.random()));
                let Some(s) = b.sample(&at, wo, ul, u, Lobes::ALL, mode) else { continue };
                assert!(s.weight.is_finite() && s.weight.min_element() >= 0.0, "{name}: {s:?}");
                let pdf = b.pdf(&at, wo, s.wi, Lobes::ALL);
                assert!((pdf - s.pdf).abs() <= 2e-3 * pdf, "{name} n={n} wo={wo}: pdf {pdf} vs {}", s.pdf);
                let flips = |w: Vec3| w.z * w.dot(n) <= 0.0;
                if mode == Transport::Importance && flips(wo) != flips(s.wi) {
                    continue;
                }
                let f = match mode {
                    Transport::Radiance => b.eval(&at, wo, s.wi, Lobes::ALL),
                    Transport::Importance => b.eval(&at, s.wi, wo, Lobes::ALL),
                };
                let expect = f * s.wi.z.abs() / pdf;
                let err = (expect - s.weight).abs().max_element();
                assert!(
                    err <= 2e-3 * expect.max_element().max(1e-3),
                    "{name} n={n} {mode:?} wo={wo} wi={}: {} vs {expect}",
                    s.wi,
                    s.weight
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 40_000, "only {checked} samples");
}

/// `wo` mirrored about the unit normal `n`.
fn mirrored(wo: Vec3, n: Vec3) -> Vec3 {
    2.0 * wo.dot(n) * n - wo
}

#[test]
fn a_mirror_reflects_about_the_mapped_normal() {
    let at = flat_point();
    let n = Vec3::new(0.3, -0.2, 1.0).normalize();
    let b = Perturbed { use_shadowing_function: false, ..normal_mapped(n, Arc::new(Conductor::mirror(Vec3::ONE))) };
    for deg in [0.0, 20.0, 50.0] {
        let wo = wo_at(deg);
        let s = b.sample(&at, wo, 0.5, Vec2::splat(0.5), Lobes::ALL, Transport::Radiance).expect("a reflection");
        let want = mirrored(wo, n);
        assert!((s.wi - want).length() < 1e-5, "wo={wo}: {} vs {want}", s.wi);
        assert_eq!(s.weight, Rgb::ONE);
    }
    // A reflection that would leave below the unperturbed surface is dropped, as Mitsuba drops it.
    let steep = normal_mapped(Vec3::new(3.0, 0.0, 1.0), Arc::new(Conductor::mirror(Vec3::ONE)));
    let wo = Vec3::new(-0.3, 0.0, 0.95f32).normalize();
    assert!(mirrored(wo, Vec3::new(3.0, 0.0, 1.0).normalize()).z < 0.0);
    assert_eq!(steep.sample(&at, wo, 0.5, Vec2::splat(0.5), Lobes::ALL, Transport::Radiance), None);
}

/// `eval` and `pdf` against Mitsuba 3.9.1's `normalmap` (`scalar_rgb`; a constant normal map over
/// `diffuse` and over a GGX `roughconductor`, `si.sh_frame` the identity): its `eval` includes the cosine,
/// ours does not. The second pair's viewer is below the perturbed normal, where `flip_invalid_normals`
/// turns it; both corrections are on, as by default.
#[test]
fn normal_map_values_match_mitsuba() {
    let diffuse: Arc<dyn Bsdf> = Arc::new(Lambertian::new(Vec3::new(0.9, 0.6, 0.3)));
    let rough: Arc<dyn Bsdf> =
        Arc::new(RoughConductor::new(Microfacet::new(MicrofacetType::Ggx, 0.3, 0.3, true), None, Vec3::ONE));
    #[rustfmt::skip]
    let cases = [
        ("diffuse", Vec3::new(0.8, 0.35, 0.8), Vec3::new(0.3, 0.2, 0.9), Vec3::new(-0.4, 0.1, 0.8), Vec3::new(0.07351723, 0.04901149, 0.02450575), 0.08252477),
        ("diffuse", Vec3::new(0.8, 0.35, 0.8), Vec3::new(-0.97, -0.092, 0.225), Vec3::new(0.2, -0.3, 0.9), Vec3::new(0.107672, 0.07178131, 0.03589065), 0.1203809),
        ("diffuse", Vec3::new(0.8, 0.35, 0.8), Vec3::new(-0.5, 0.6, 0.2), Vec3::new(0.6, -0.1, 0.3), Vec3::ZERO, 0.0),
        ("diffuse", Vec3::new(0.8, 0.35, 0.8), Vec3::new(0.1, 0.9, 0.15), Vec3::new(0.7, 0.1, 0.2), Vec3::ZERO, 0.0),
        ("rough", Vec3::new(0.8, 0.35, 0.8), Vec3::new(0.3, 0.2, 0.9), Vec3::new(-0.4, 0.1, 0.8), Vec3::splat(0.01401068), 0.01769081),
        ("rough", Vec3::new(0.8, 0.35, 0.8), Vec3::new(-0.97, -0.092, 0.225), Vec3::new(0.2, -0.3, 0.9), Vec3::splat(0.04506175), 0.05079874),
        ("rough", Vec3::new(0.8, 0.35, 0.8), Vec3::new(0.1, 0.9, 0.15), Vec3::new(0.7, 0.1, 0.2), Vec3::ZERO, 0.0),
        ("diffuse", Vec3::new(0.3, 0.6, 0.9), Vec3::new(0.3, 0.2, 0.9), Vec3::new(-0.4, 0.1, 0.8), Vec3::new(0.2840548, 0.1893699, 0.09468493), 0.316433),
        ("diffuse", Vec3::new(0.3, 0.6, 0.9), Vec3::new(-0.97, -0.092, 0.225), Vec3::new(0.2, -0.3, 0.9), Vec3::new(0.1866973, 0.1244649, 0.06223243), 0.207766),
        ("rough", Vec3::new(0.3, 0.6, 0.9), Vec3::new(0.3, 0.2, 0.9), Vec3::new(-0.4, 0.1, 0.8), Vec3::splat(0.2040157), 0.2045983),
        ("rough", Vec3::new(0.3, 0.6, 0.9), Vec3::new(-0.97, -0.092, 0.225), Vec3::new(0.2, -0.3, 0.9), Vec3::splat(0.1145984), 0.1181574),
        ("rough", Vec3::new(0.3, 0.6, 0.9), Vec3::new(-0.5, 0.6, 0.2), Vec3::new(0.6, -0.1, 0.3), Vec3::ZERO, 0.0),
    ];
    let at = flat_point();
    for (name, colour, viewer, light, want, want_pdf) in cases {
        let nested = if name == "diffuse" { diffuse.clone() } else { rough.clone() };
        let b = Perturbed::new(NormalMap { normals: Textured::Constant(colour) }, nested);
        let (wo, wi) = (viewer.normalize(), light.normalize());
        let got = b.eval(&at, wo, wi, Lobes::ALL) * wi.z.abs();
        let pdf = b.pdf(&at, wo, wi, Lobes::ALL);
        assert!(
            (got - want).abs().max_element() <= 2e-4 * want.max_element().max(1e-3),
            "{name} {colour}: {got} vs {want}"
        );
        assert!((pdf - want_pdf).abs() <= 2e-4 * want_pdf.max(1e-3), "{name} {colour}: pdf {pdf} vs {want_pdf}");
    }
}

/// A height field with the same gradient everywhere.
#[derive(Debug)]
struct Slope(Vec2);

impl Texture for Slope {
    fn eval(&self, uv: Vec2) -> Rgb {
        Rgb::splat(self.eval_1(uv))
    }
    fn eval_1(&self, uv: Vec2) -> f32 {
        self.0.dot(uv)
    }
    fn eval_1_grad(&self, _uv: Vec2) -> Option<Vec2> {
        Some(self.0)
    }
    fn mean(&self) -> f32 {
        0.0
    }
    fn max(&self) -> f32 {
        0.0
    }
}

#[test]
fn a_bump_map_tilts_the_normal_by_the_height_gradient() {
    // dp_du' = (2, 0, s a), dp_dv' = (0, 0.5, s b): n' is along their cross product (-0.5 s a, -2 s b, 1).
    let at = flat_point();
    let mirror: Arc<dyn Bsdf> = Arc::new(Conductor::mirror(Vec3::ONE));
    for (g, scale) in [(Vec2::new(0.4, 0.1), 1.0), (Vec2::new(0.4, 0.1), -2.5), (Vec2::new(-1.0, 0.3), 0.5)] {
        let b = Perturbed::new(BumpMap { height: Arc::new(Slope(g)), scale }, mirror.clone());
        let n = Vec3::new(-0.5 * scale * g.x, -2.0 * scale * g.y, 1.0).normalize();
        let wo = wo_at(10.0);
        let s = b.sample(&at, wo, 0.5, Vec2::splat(0.5), Lobes::ALL, Transport::Radiance).expect("a reflection");
        let want = mirrored(wo, n);
        assert!((s.wi - want).length() < 1e-5, "gradient {g} scale {scale}: {} vs {want}", s.wi);
    }
    // No gradient: the frame stays, whatever the tangents' lengths.
    let flat = Perturbed::new(BumpMap { height: Arc::new(Slope(Vec2::ZERO)), scale: 3.0 }, mirror);
    let wo = wo_at(30.0);
    let s = flat.sample(&at, wo, 0.5, Vec2::splat(0.5), Lobes::ALL, Transport::Radiance).expect("a reflection");
    assert!((s.wi - mirrored(wo, Vec3::Z)).length() < 1e-6);
}

fn load_error(body: &str) -> String {
    let xml = format!(r#"<scene version="3.0.0"><sensor type="perspective"/>{body}</scene>"#);
    match load_scene_str(&xml, &Path::new(".").join("perturbed.xml"), &[]) {
        Ok(_) => panic!("loads: {body}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn the_loader_refuses_what_mitsuba_refuses() {
    let diffuse = r#"<bsdf type="diffuse"/>"#;
    for (body, want) in [
        (format!(r#"<bsdf type="normalmap" id="a">{diffuse}</bsdf>"#), "a texture (or colour) named `normalmap`"),
        (
            format!(r#"<bsdf type="normalmap"><rgb name="normalmap" value="0.5, 0.5, 1"/>{diffuse}{diffuse}</bsdf>"#),
            "exactly one nested BSDF, found 2",
        ),
        (r#"<bsdf type="normalmap"><rgb name="normalmap" value="0.5, 0.5, 1"/></bsdf>"#.to_string(), "found 0"),
        (
            format!(r#"<bsdf type="bumpmap"><texture type="checkerboard" name="h"/>{diffuse}</bsdf>"#),
            "a `checkerboard` texture has no gradient",
        ),
        (format!(r#"<bsdf type="bumpmap">{diffuse}</bsdf>"#), "exactly one nested texture, found 0"),
        (
            format!(
                r#"<bsdf type="bumpmap"><texture type="rawconstant" name="h"><float name="value" value="0.5"/></texture><float name="scale" value="nan"/>{diffuse}</bsdf>"#
            ),
            "`scale`",
        ),
        (
            format!(
                r#"<bsdf type="bumpmap"><texture type="rawconstant" name="h"><float name="value" value="0.5"/></texture><float name="strength" value="2"/>{diffuse}</bsdf>"#
            ),
            "`strength` is not a parameter",
        ),
    ] {
        let e = load_error(&format!("<shape type=\"sphere\">{body}</shape>"));
        assert!(e.contains(want), "{body}:\n{e}");
        assert!(e.contains("perturbed.xml:"), "no location: {e}");
    }
}
