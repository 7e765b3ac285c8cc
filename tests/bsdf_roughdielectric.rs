//! `roughdielectric`: generalized reciprocity, its two-sidedness and lobe masks, and the plugin's parameters
//! and defaults. (Chi-square in `bsdf_chi2.rs`, weights and the furnace in `bsdf_weights.rs`.)

use caustic::bsdf::{Bsdf, Lobes, Microfacet, MicrofacetType, RoughDielectric, ShadingPoint, Transport};
use glam::{Vec2, Vec3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

fn random_sphere(rng: &mut Pcg64) -> Vec3 {
    let z: f32 = 2.0 * rng.random::<f32>() - 1.0;
    let phi = std::f32::consts::TAU * rng.random::<f32>();
    let r = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new(r * phi.cos(), r * phi.sin(), if z.abs() < 1e-3 { 1e-3f32.copysign(z) } else { z })
}

/// The radiance BSDF carries refraction's `1 / eta_p^2`, so `f(wo, wi) / n_o^2 = f(wi, wo) / n_i^2` with
/// `n_o`, `n_i` the indices on `wo`'s and `wi`'s sides (Veach 1997, equation 5.23): from `eval`'s form,
/// `f(wo, wi) = n_o^2 (1 - F) D G |wo.m| |wi.m| / (|cos theta_o| |cos theta_i| (n_o wo.m + n_i wi.m)^2)`,
/// whose remaining factors are symmetric. Reflection (`n_o = n_i`) is symmetric. (Far in the tails `D` is
/// tiny and loses its f32 digits, hence the absolute allowance.)
#[test]
fn generalized_reciprocity() {
    let mut rng = Pcg64::seed_from_u64(21);
    let (int_ior, ext_ior) = (1.5f32, 1.1f32);
    for kind in [MicrofacetType::Beckmann, MicrofacetType::Ggx] {
        for (au, av) in [(0.05, 0.05), (0.3, 0.3), (0.1, 0.7)] {
            let b = RoughDielectric::new(Microfacet::new(kind, au, av, true), int_ior, ext_ior, Vec3::ONE, Vec3::ONE);
            let mut nonzero = [0, 0];
            for _ in 0..100_000 {
                let (wo, wi) = (random_sphere(&mut rng), random_sphere(&mut rng));
                let n = |w: Vec3| if w.z > 0.0 { ext_ior } else { int_ior };
                let a = b.eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL) / (n(wo) * n(wo));
                let c = b.eval(&ShadingPoint::ZERO, wi, wo, Lobes::ALL) / (n(wi) * n(wi));
                assert!(a.is_finite() && a.min_element() >= 0.0, "{a}");
                assert!(
                    (a - c).abs().max_element() <= 2e-3 * a.max_element() + 1e-4,
                    "{kind:?} {au}x{av} {wo} {wi}: {a} vs {c}"
                );
                if a.x > 0.0 {
                    nonzero[(wo.z * wi.z < 0.0) as usize] += 1;
                }
            }
            assert!(nonzero[0] > 500 && nonzero[1] > 500, "{nonzero:?}");
        }
    }
}

/// Both lobes from both sides, each alone under its mask; `eta` of a refracted sample is the index of its
/// side over `wo`'s.
#[test]
fn two_sided_and_masked() {
    let b = RoughDielectric::new(Microfacet::new(MicrofacetType::Ggx, 0.3, 0.3, true), 1.5, 1.0, Vec3::ONE, Vec3::ONE);
    let at = ShadingPoint::ZERO;
    let (up, down) = (Vec3::new(0.3, 0.1, 0.9).normalize(), Vec3::new(-0.2, 0.1, -0.95).normalize());
    for (wo, wi) in [(up, Vec3::new(-up.x, -up.y, up.z)), (up, down), (down, up), (down, -up)] {
        let f = b.eval(&at, wo, wi, Lobes::ALL);
        let lobe = if wo.z * wi.z > 0.0 { Lobes::GLOSSY_REFLECTION } else { Lobes::GLOSSY_TRANSMISSION };
        let other =
            if lobe == Lobes::GLOSSY_REFLECTION { Lobes::GLOSSY_TRANSMISSION } else { Lobes::GLOSSY_REFLECTION };
        assert!(f.x > 0.0 && b.pdf(&at, wo, wi, Lobes::ALL) > 0.0, "{wo} {wi}");
        assert_eq!(b.eval(&at, wo, wi, lobe), f);
        assert_eq!(b.eval(&at, wo, wi, other), Vec3::ZERO);
        assert_eq!(b.pdf(&at, wo, wi, other), 0.0);
    }
    for wo in [up, down] {
        for mask in [Lobes::GLOSSY_REFLECTION, Lobes::GLOSSY_TRANSMISSION] {
            let s = b.sample(&at, wo, 0.5, Vec2::new(0.3, 0.6), mask, Transport::Radiance).expect("a sample");
            assert_eq!(s.lobe, mask);
            let expect = match (mask == Lobes::GLOSSY_TRANSMISSION, wo.z > 0.0) {
                (false, _) => 1.0,
                (true, true) => 1.5,
                (true, false) => 1.0 / 1.5,
            };
            assert!((s.eta - expect).abs() < 1e-6, "{s:?}");
        }
        for mask in [Lobes::DIFFUSE, Lobes::SPECULAR, Lobes::NONE] {
            assert!(b.sample(&at, wo, 0.5, Vec2::splat(0.3), mask, Transport::Radiance).is_none());
        }
    }
    assert_eq!(b.lobes(), Lobes::GLOSSY);
}

/// The plugin reads Mitsuba's parameters with Mitsuba's defaults.
#[test]
fn plugin_parameters_and_defaults() {
    let xml = r#"<scene version="3.0.0"><sensor type="perspective"/>
        <shape type="sphere"><bsdf type="roughdielectric"/></shape>
        <shape type="sphere"><bsdf type="roughdielectric">
            <string name="distribution" value="GGX"/><float name="alpha_u" value="0.05"/>
            <float name="alpha_v" value="0.3"/><boolean name="sample_visible" value="false"/>
            <float name="int_ior" value="1.7"/><float name="ext_ior" value="1.2"/>
            <rgb name="specular_reflectance" value="0.5, 0.6, 0.7"/>
            <rgb name="specular_transmittance" value="0.9, 0.8, 0.1"/>
        </bsdf></shape>
        <shape type="sphere"><bsdf type="roughdielectric"><float name="alpha" value="0.4"/>
            <string name="int_ior" value="water"/><string name="ext_ior" value="acetone"/></bsdf></shape>
    </scene>"#;
    let desc = caustic::loader::load_scene_str(xml, std::path::Path::new("rough.xml"), &[]).expect("scene loads");
    let get = |i: usize| {
        let b = desc.bsdfs[desc.shapes[i].bsdf].clone();
        (b.as_ref() as &dyn std::any::Any).downcast_ref::<RoughDielectric>().cloned().expect("a RoughDielectric")
    };
    let default = Microfacet::new(MicrofacetType::Beckmann, 0.1, 0.1, true);
    assert_eq!(get(0), RoughDielectric::new(default, 1.5046, 1.000277, Vec3::ONE, Vec3::ONE));
    let aniso = Microfacet::new(MicrofacetType::Ggx, 0.05, 0.3, false);
    let (r, t) = (Vec3::new(0.5, 0.6, 0.7), Vec3::new(0.9, 0.8, 0.1));
    assert_eq!(get(1), RoughDielectric::new(aniso, 1.7, 1.2, r, t));
    assert_eq!(get(2).distribution, Microfacet::new(MicrofacetType::Beckmann, 0.4, 0.4, true).into());
    assert!((get(2).eta - 1.3330 / 1.36).abs() < 1e-6, "{}", get(2).eta);
    assert_eq!(get(0).lobes(), Lobes::GLOSSY);
}
