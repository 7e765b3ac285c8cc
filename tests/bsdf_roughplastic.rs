//! `roughplastic`: reciprocity, one-sidedness and lobe masks, the coat's tabulated transmittance against an
//! independent quadrature, and the plugin's parameters and defaults. (Chi-square in `bsdf_chi2.rs`,
//! weights in `bsdf_weights.rs`.)

use caustic::bsdf::{fresnel, Bsdf, Lobes, Microfacet, MicrofacetType, RoughPlastic, ShadingPoint, Transport};
use glam::{Vec2, Vec3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use std::f64::consts::{PI, TAU};

fn random_hemisphere(rng: &mut Pcg64) -> Vec3 {
    let z: f32 = rng.random::<f32>().max(1e-3);
    let phi = std::f32::consts::TAU * rng.random::<f32>();
    let r = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

fn plastic(kind: MicrofacetType, alpha: f32, nonlinear: bool) -> RoughPlastic {
    let coat = Microfacet::new(kind, alpha, alpha, true);
    RoughPlastic::new(coat, 1.49, Vec3::new(0.8, 0.4, 0.1), Vec3::new(0.9, 1.0, 0.8), true, nonlinear)
}

/// Both lobes are symmetric in `wo` and `wi` (the glossy one by the half vector, the diffuse one as
/// `T(wo) T(wi)`).
#[test]
fn reciprocal() {
    let mut rng = Pcg64::seed_from_u64(31);
    for kind in [MicrofacetType::Beckmann, MicrofacetType::Ggx] {
        for alpha in [0.05, 0.3, 1.0] {
            let b = plastic(kind, alpha, alpha > 0.5);
            for _ in 0..50_000 {
                let (wo, wi) = (random_hemisphere(&mut rng), random_hemisphere(&mut rng));
                let a = b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL);
                let c = b.eval(&ShadingPoint::ZERO, wi, wo, Lobes::ALL);
                assert!(a.is_finite() && a.min_element() > 0.0, "{a}");
                assert!((a - c).abs().max_element() <= 1e-4 * a.max_element(), "{kind:?} {alpha}: {a} vs {c}");
            }
        }
    }
}

#[test]
fn one_sided_and_masked() {
    let b = plastic(MicrofacetType::Ggx, 0.3, false);
    let at = ShadingPoint::ZERO;
    let below = Vec3::new(0.3, 0.1, -0.9).normalize();
    let above = Vec3::new(-0.2, 0.4, 0.8).normalize();
    for (wo, wi) in [(below, above), (above, below), (below, below)] {
        assert_eq!(b.eval(&at, wo, wi, Lobes::ALL), Vec3::ZERO);
        assert_eq!(b.pdf(&at, wo, wi, Lobes::ALL), 0.0);
    }
    assert!(b.sample(&at, below, 0.5, Vec2::splat(0.3), Lobes::ALL, Transport::Radiance).is_none());
    let wi = Vec3::new(0.2, -0.4, 0.8).normalize();
    let (g, d) = (b.eval(&at, above, wi, Lobes::GLOSSY_REFLECTION), b.eval(&at, above, wi, Lobes::DIFFUSE));
    assert!(g.x > 0.0 && d.x > 0.0 && (b.eval(&at, above, wi, Lobes::ALL) - g - d).abs().max_element() < 1e-6);
    for mask in [Lobes::GLOSSY_REFLECTION, Lobes::DIFFUSE] {
        let s = b.sample(&at, above, 0.5, Vec2::new(0.3, 0.6), mask, Transport::Radiance).expect("a sample");
        assert_eq!((s.lobe, s.eta), (mask, 1.0));
    }
    for mask in [Lobes::SPECULAR, Lobes::GLOSSY_TRANSMISSION, Lobes::NONE] {
        assert_eq!(b.eval(&at, above, wi, mask), Vec3::ZERO);
        assert_eq!(b.pdf(&at, above, wi, mask), 0.0);
        assert!(b.sample(&at, above, 0.5, Vec2::splat(0.3), mask, Transport::Radiance).is_none());
    }
    assert_eq!(b.lobes(), Lobes::GLOSSY_REFLECTION | Lobes::DIFFUSE);
}

/// The diffuse lobe at `wo = wi` is `rho T(mu)^2 / ((1 - R_i) eta^2 pi)`; its `T` from the table agrees with
/// the coat's transmittance by an independent quadrature over the microfacet normal (midpoint rule, `1 -
/// F` and both masking terms of the refraction BTDF, Walter et al. 2007, equation 21, as a rough dielectric
/// without the scale 1 / eta^2). A smooth coat's `T` is `1 - F`.
#[test]
fn coat_transmittance_matches_quadrature() {
    let eta = 1.49f32;
    for kind in [MicrofacetType::Beckmann, MicrofacetType::Ggx] {
        for alpha in [1e-4, 0.2, 0.6] {
            let b = plastic(kind, alpha, false);
            let coat = Microfacet::new(kind, alpha, alpha, true);
            let glass = caustic::bsdf::RoughDielectric::new(coat, eta, 1.0, Vec3::ONE, Vec3::ONE);
            // R_i from the lobe at normal incidence and the table's T there, by the smooth limit.
            for mu in [1.0f32, 0.7, 0.3] {
                let wo = Vec3::new((1.0 - mu * mu).sqrt(), 0.0, mu);
                let t =
                    if alpha < 1e-3 { 1.0 - fresnel::dielectric(mu, eta) as f64 } else { transmittance(&glass, wo) };
                let lobe = b.eval(&ShadingPoint::ZERO, wo, wo, Lobes::DIFFUSE).x as f64;
                let lobe_normal = b.eval(&ShadingPoint::ZERO, Vec3::Z, Vec3::Z, Lobes::DIFFUSE).x as f64;
                let t_normal = if alpha < 1e-3 {
                    1.0 - fresnel::dielectric(1.0, eta) as f64
                } else {
                    transmittance(&glass, Vec3::Z)
                };
                let ratio = (lobe / lobe_normal).sqrt();
                assert!(
                    (ratio - t / t_normal).abs() < 3e-3,
                    "{kind:?} {alpha} mu {mu}: table {ratio}, quadrature {}",
                    t / t_normal
                );
            }
        }
    }
}

/// `integral f_T(wo, wi) |cos theta_i| dwi` over the refracted directions, by quadrature over the normal
/// `m` with `dwi = (wo.m + eta wi.m)^2 / (eta^2 |wi.m|) dm` (Walter et al. 2007, equation 17), times `eta^2`
/// to undo the radiance scale.
fn transmittance(glass: &caustic::bsdf::RoughDielectric, wo: Vec3) -> f64 {
    let (nt, np, eta) = (2000, 360, glass.eta);
    let mut sum = 0.0f64;
    for i in 0..nt {
        let theta = (i as f64 + 0.5) / nt as f64 * (PI / 2.0);
        let (st, ct) = theta.sin_cos();
        for j in 0..np {
            let phi = (j as f64 + 0.5) / np as f64 * TAU;
            let m = Vec3::new((st * phi.cos()) as f32, (st * phi.sin()) as f32, ct as f32);
            let om = wo.dot(m);
            let sin2_t = (1.0 - om * om) / (eta * eta);
            if om <= 0.0 || sin2_t >= 1.0 {
                continue;
            }
            let t = (om / eta - (1.0 - sin2_t).sqrt()) * m - wo / eta;
            let im = t.dot(m);
            let jac = ((om + eta * im) as f64).powi(2) / ((eta * eta) as f64 * im.abs() as f64);
            let f = glass.eval(&ShadingPoint::ZERO, wo, t, Lobes::ALL).x as f64 * (eta * eta) as f64;
            sum += f * t.z.abs() as f64 * jac * st;
        }
    }
    sum * (PI / 2.0 / nt as f64) * (TAU / np as f64)
}

/// The plugin reads Mitsuba's parameters with Mitsuba's defaults.
#[test]
fn plugin_parameters_and_defaults() {
    let xml = r#"<scene version="3.0.0"><sensor type="perspective"/>
        <shape type="sphere"><bsdf type="roughplastic"/></shape>
        <shape type="sphere"><bsdf type="roughplastic">
            <string name="distribution" value="ggx"/><float name="alpha" value="0.3"/>
            <boolean name="sample_visible" value="false"/>
            <float name="int_ior" value="1.7"/><float name="ext_ior" value="1.2"/>
            <rgb name="diffuse_reflectance" value="0.5, 0.6, 0.7"/>
            <rgb name="specular_reflectance" value="0.9, 0.8, 0.1"/>
            <boolean name="nonlinear" value="true"/>
        </bsdf></shape>
        <shape type="sphere"><bsdf type="roughplastic"><float name="alpha_u" value="0.2"/>
            <float name="alpha_v" value="0.2"/></bsdf></shape>
    </scene>"#;
    let desc = caustic::loader::load_scene_str(xml, std::path::Path::new("rough.xml"), &[]).expect("scene loads");
    let get = |i: usize| {
        let b = desc.bsdfs[desc.shapes[i].bsdf].clone();
        (b.as_ref() as &dyn std::any::Any).downcast_ref::<RoughPlastic>().cloned().expect("a RoughPlastic")
    };
    let default = Microfacet::new(MicrofacetType::Beckmann, 0.1, 0.1, true);
    assert_eq!(get(0), RoughPlastic::new(default, 1.49 / 1.000277, Vec3::splat(0.5), Vec3::ONE, false, false));
    let ggx = Microfacet::new(MicrofacetType::Ggx, 0.3, 0.3, false);
    let (d, s) = (Vec3::new(0.5, 0.6, 0.7), Vec3::new(0.9, 0.8, 0.1));
    assert_eq!(get(1), RoughPlastic::new(ggx, 1.7 / 1.2, d, s, true, true));
    assert_eq!(get(2).distribution, Microfacet::new(MicrofacetType::Beckmann, 0.2, 0.2, true));
}
