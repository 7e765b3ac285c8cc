//! Variance of the irradiance estimator `E = L cos / pdf` (L = 1) at a receiver below a unit square light,
//! by area sampling, by spherical sampling and by spherical sampling with the cosine warp; each estimate
//! against Lambert's closed form (a z-test), and the variance ratios reported.

use super::*;
use common::chi2::two_sided_z;
use common::polygon::irradiance;

/// Samples per estimator and configuration.
const N: usize = 200_000;

/// Mean and variance of `f` over `N` uniform samples.
fn moments(seed: u64, f: impl Fn(Vec2) -> f64) -> (f64, f64) {
    let mut r = rng(seed);
    let (mut s, mut s2) = (0.0, 0.0);
    for _ in 0..N {
        let x = f(uniform(&mut r));
        s += x;
        s2 += x * x;
    }
    let mean = s / N as f64;
    (mean, (s2 / N as f64 - mean * mean).max(0.0))
}

#[test]
fn irradiance_variance_by_strategy() {
    let (o, eu, ev) = (Vec3::new(-0.5, -0.5, 0.0), Vec3::X, Vec3::Y);
    let corners = [o, o + eu, o + eu + ev, o + ev].map(d);
    // (label, receiver position, receiver normal): head-on at several heights, tilted, grazing, off to the side.
    let mut configs: Vec<(String, Vec3, Vec3)> = Vec::new();
    for h in [0.02f32, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0] {
        configs.push((format!("head-on h={h}"), Vec3::new(0.0, 0.0, -h), Vec3::Z));
    }
    for h in [0.1f32, 1.0, 10.0] {
        configs.push((format!("tilted 60deg h={h}"), Vec3::new(0.0, 0.0, -h), Vec3::new(0.866, 0.0, 0.5)));
        configs.push((format!("grazing 85deg h={h}"), Vec3::new(0.0, 0.0, -h), Vec3::new(0.996, 0.0, 0.087)));
        configs.push((format!("beside h={h}"), Vec3::new(1.5 * h.max(1.0), 0.0, -h), Vec3::Z));
    }
    let z = two_sided_z(sidak(1e-3, 3 * configs.len()));
    println!("{:<20} {:>10} {:>10} {:>12} {:>12}", "receiver", "omega", "E", "sph/area", "warp/area");
    for (i, (label, p, n)) in configs.iter().enumerate() {
        let (p, n) = (*p, n.normalize());
        let rect = SphericalRect::unbounded(p, o, eu, ev).expect("a rectangle");
        let omega = rect.solid_angle() as f64;
        let w = cosine_warp_weights(n, rect.corners());
        let cos_r = |q: Vec3| (n.dot((q - p).normalize()) as f64).max(0.0);
        let area = moments(900 + i as u64, |u| {
            let q = o + u.x * eu + u.y * ev;
            let dq = d(q) - d(p);
            cos_r(q) * (dq.z.abs() / dq.length()) / dq.length_squared()
        });
        let sph = moments(900 + i as u64, |u| cos_r(rect.sample(u)) * omega);
        let warp = moments(900 + i as u64, |u| {
            let uw = sample_bilinear(u, w);
            cos_r(rect.sample(uw)) * omega / bilinear_pdf(uw, w) as f64
        });
        let exact = irradiance(d(p), d(n), &corners);
        for (name, (mean, var)) in [("area", area), ("spherical", sph), ("warped", warp)] {
            let sigma = (var / N as f64).sqrt().max(1e-12 * exact);
            assert!((mean - exact).abs() <= z * sigma, "{label} {name}: {mean} against {exact} (sigma {sigma:.2e})");
        }
        println!("{label:<20} {omega:>10.3e} {exact:>10.4e} {:>12.3} {:>12.3}", sph.1 / area.1, warp.1 / area.1);
    }
}
