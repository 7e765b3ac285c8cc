//! The traced photons give the analytic irradiance of a point light of intensity I at height h above a
//! diffuse plane, E = I cos(theta) / d^2 = I h / d^3, within the noise and the kernel's bias; the term-5
//! lookup turns it into the Lambertian radiance rho E / pi, and nothing leaks to the back side.

use caustic::accel::Backend;
use caustic::bsdf::ShadingPoint;
use caustic::builtin::point_over_plane;
use caustic::color::Rgb;
use caustic::geometry::Ray;
use caustic::photon::CausticLookup;
use caustic::photon::PhotonFilter;
use caustic::photon::{trace_photons_with, Casters, CausticMap, EstimateParams, TraceOptions};
use caustic::scene::render_scene::RenderScene;
use glam::Vec3;
use std::f64::consts::PI;

const H: f32 = 1.0;
const I: Rgb = Rgb::new(1.0, 0.5, 0.25);
const N: u64 = 2_000_000;
const R: f64 = 0.08;

fn irradiance(x: [f64; 2]) -> f64 {
    let h = H as f64;
    let d2 = x[0] * x[0] + x[1] * x[1] + h * h;
    I.x as f64 * h / (d2 * d2.sqrt())
}

/// Mean of E over the disk of radius R around `x` (the box-kernel estimate's expectation), by quadrature.
fn disk_mean(x: [f64; 2]) -> f64 {
    let (ns, nphi) = (200, 128);
    let mut sum = 0.0;
    for i in 0..ns {
        let s = (i as f64 + 0.5) / ns as f64;
        for j in 0..nphi {
            let phi = 2.0 * PI * (j as f64 + 0.5) / nphi as f64;
            sum += irradiance([x[0] + R * s * phi.cos(), x[1] + R * s * phi.sin()]) * 2.0 * s / (ns * nphi) as f64;
        }
    }
    sum
}

#[test]
fn traced_photons_give_the_analytic_irradiance() {
    let desc = point_over_plane(H, I, 5.0);
    let scene = RenderScene::build(&desc, Backend::Brute).expect("scene");
    let opts = TraceOptions { store_direct: true, aim: false };
    let pass = trace_photons_with(&scene, &Casters::default(), N, 0, 11, opts);
    // The square [-a, a]^2 at distance h subtends 4 asin(a^2 / (a^2 + h^2)): the fraction caught is binomial.
    let (a, h) = (5.0f64, H as f64);
    let frac = 4.0 * (a * a / (a * a + h * h)).asin() / (4.0 * PI);
    let sd = (N as f64 * frac * (1.0 - frac)).sqrt();
    println!("stored {} of {} emitted (expected {:.0} +- {sd:.0})", pass.stored, pass.emitted, frac * N as f64);
    // Every comparison here is at 4 sigma (two-sided 6.3e-5): over the 10 of this test, 6.3e-4.
    assert!((pass.stored as f64 - frac * N as f64).abs() < 4.0 * sd);
    let flux = 4.0 * PI * I.x as f64 / N as f64;
    let params = EstimateParams::fixed(R as f32, PhotonFilter::Box);
    let mut scratch = Vec::new();
    let mut lookup = CausticMap::new(pass.map, params);
    for x in [[0.0, 0.0], [0.5, 0.0], [0.0, -1.0], [-1.2, 1.6]] {
        let p = Vec3::new(x[0] as f32, x[1] as f32, 0.0);
        let est = lookup.map.irradiance(p, Vec3::Z, &params, &mut scratch).x as f64;
        let mean = disk_mean(x);
        // Poisson count in the disk: variance dPhi E_mean / (pi R^2).
        let sigma = (flux * mean / (PI * R * R)).sqrt();
        let (exact, bias) = (irradiance(x), (mean - irradiance(x)).abs());
        println!("x {x:?}: estimate {est:.5}, disk mean {mean:.5}, E {exact:.5}, sigma {sigma:.5}, bias {bias:.2e}");
        assert!((est - mean).abs() < 4.0 * sigma, "estimate {est} vs disk mean {mean}");
        assert!((est - exact).abs() < 4.0 * sigma + bias);

        // Term 5 at the same point: a Lambertian of albedo 0.5 reflects 0.5 E / pi.
        let from = p + Vec3::new(0.3, -0.2, 1.0);
        let its = scene.intersect(&Ray::new(from, p - from), f32::INFINITY).expect("plane hit");
        let (frame, bsdf) = (its.sp.frame(), scene.bsdf(&its));
        let wo = frame.to_local((from - its.sp.p).normalize());
        let l = lookup.radiance(&its, &frame, &ShadingPoint::at(&its.sp, &frame), wo, bsdf).x as f64;
        let e_here = lookup.map.irradiance(its.sp.p, Vec3::Z, &params, &mut scratch).x as f64;
        assert!((l - 0.5 * e_here / PI).abs() <= 1e-4 * l, "radiance {l} vs {}", 0.5 * e_here / PI);
        // Seen from below, the one-sided plane shows no caustic.
        let below = p - Vec3::new(0.3, -0.2, 1.0);
        let its_b = scene.intersect(&Ray::new(below, p - below), f32::INFINITY).expect("plane hit from below");
        let f_b = its_b.sp.frame();
        let wo_b = f_b.to_local((below - its_b.sp.p).normalize());
        assert_eq!(
            lookup.radiance(&its_b, &f_b, &ShadingPoint::at(&its_b.sp, &f_b), wo_b, scene.bsdf(&its_b)),
            Rgb::ZERO
        );
    }
    // The k-nearest lookup agrees too, at the light's foot where E is flat.
    lookup.params = EstimateParams::nearest(256, f32::INFINITY, PhotonFilter::Box);
    let est = lookup.map.irradiance(Vec3::ZERO, Vec3::Z, &lookup.params, &mut scratch).x as f64;
    let sigma = irradiance([0.0, 0.0]) / (255f64).sqrt();
    println!("k-nearest at the foot: {est:.5} vs {:.5} (sigma {sigma:.5})", irradiance([0.0, 0.0]));
    assert!((est - irradiance([0.0, 0.0])).abs() < 4.0 * sigma);
}
