//! The photon density estimate against analytic irradiance: a point light of intensity I at height h above
//! the diffuse plane z = 0, photons traced analytically, E(x) = I cos(theta) / d^2.

use caustic::photon::PhotonFilter;
use caustic::photon::{kernel, EstimateParams, Photon, PhotonMap};
use caustic::sampling::square_to_uniform_sphere;
use glam::{Vec2, Vec3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use std::f64::consts::PI;
use std::sync::OnceLock;

const H: f32 = 1.0;
const INTENSITY: Vec3 = Vec3::new(1.0, 0.5, 0.25);
const EMITTED: usize = 1 << 21;
const FILTERS: [PhotonFilter; 3] = [PhotonFilter::Box, PhotonFilter::Cone, PhotonFilter::Epanechnikov];

/// Photon flux 4 pi I / N (red channel).
fn photon_flux() -> f64 {
    4.0 * PI * INTENSITY.x as f64 / EMITTED as f64
}

/// N photons emitted uniformly from the light; the ones going down are stored where they meet the plane.
fn plane_photons(seed: u64, emitted: usize) -> Vec<Photon> {
    let mut rng = Pcg64::seed_from_u64(seed);
    let light = Vec3::new(0.0, 0.0, H);
    let flux = 4.0 * std::f32::consts::PI * INTENSITY / emitted as f32;
    (0..emitted)
        .filter_map(|_| {
            let d = square_to_uniform_sphere(Vec2::new(rng.random(), rng.random()));
            (d.z < 0.0).then(|| Photon::new(light + d * (-H / d.z), -d, Vec3::Z, flux))
        })
        .collect()
}

fn plane_map() -> &'static (Vec<Photon>, PhotonMap) {
    static MAP: OnceLock<(Vec<Photon>, PhotonMap)> = OnceLock::new();
    MAP.get_or_init(|| {
        let photons = plane_photons(7, EMITTED);
        (photons.clone(), PhotonMap::build(photons))
    })
}

/// Analytic irradiance (red channel) at a point of the plane.
fn irradiance(y: [f64; 2]) -> f64 {
    let h = H as f64;
    let d2 = y[0] * y[0] + y[1] * y[1] + h * h;
    INTENSITY.x as f64 * h / (d2 * d2.sqrt())
}

/// Mean and standard deviation of the fixed-radius estimate sum K(d / r) g(y) dPhi / r^2 by quadrature over
/// the disk: mean = int K g E / r^2, variance = dPhi int K^2 g^2 E / r^4 - mean^2 / N (a sum of N iid photons).
fn expected(x: [f64; 2], r: f64, filter: PhotonFilter, g: impl Fn([f64; 2]) -> f64) -> (f64, f64) {
    let (ns, nphi) = (400, 256);
    let (mut m1, mut m2) = (0.0, 0.0);
    for i in 0..ns {
        let s = (i as f64 + 0.5) / ns as f64;
        let k = kernel(filter, (s * s) as f32) as f64;
        for j in 0..nphi {
            let phi = 2.0 * PI * (j as f64 + 0.5) / nphi as f64;
            let y = [x[0] + r * s * phi.cos(), x[1] + r * s * phi.sin()];
            let area = r * r * s / ns as f64 * 2.0 * PI / nphi as f64;
            let (gy, e) = (g(y), irradiance(y));
            m1 += k * gy * e * area;
            m2 += k * k * gy * gy * e * area;
        }
    }
    let mean = m1 / (r * r);
    let var = photon_flux() * m2 / r.powi(4) - mean * mean / EMITTED as f64;
    (mean, var.max(0.0).sqrt())
}

/// Query points at distances 0, 0.5, 1 and 2 from the light's foot, in different directions.
fn query_points() -> [[f64; 2]; 4] {
    [[0.0, 0.0], [0.5, 0.0], [0.0, -1.0], [-1.2, 1.6]]
}

fn on_plane(x: [f64; 2]) -> Vec3 {
    Vec3::new(x[0] as f32, x[1] as f32, 0.0)
}

/// 4 sigma per comparison keeps the chance of any false alarm among the ~30 below under 0.2%.
const SIGMAS: f64 = 4.0;

#[test]
fn fixed_radius_estimate_matches_analytic_irradiance() {
    let (_, map) = plane_map();
    let r = 0.1;
    let mut scratch = Vec::new();
    for filter in FILTERS {
        for x in query_points() {
            let est = map.irradiance(on_plane(x), Vec3::Z, &EstimateParams::fixed(r as f32, filter), &mut scratch);
            let (mean, sigma) = expected(x, r, filter, |_| 1.0);
            let exact = irradiance(x);
            let got = est.x as f64;
            println!("{filter:?} at {x:?}: estimate {got:.5}, kernel mean {mean:.5} +- {sigma:.5}, exact {exact:.5}");
            assert!((got - mean).abs() < SIGMAS * sigma, "{filter:?} at {x:?}: {got} vs {mean} +- {sigma}");
            // The kernel's bias at r = 0.1 h is below 1% here, so the estimate also matches E itself.
            assert!((mean - exact).abs() < 0.01 * exact);
            assert!((got - exact).abs() < SIGMAS * sigma + (mean - exact).abs());
            // Flux is carried per channel: the colour is the light's.
            assert!((est / INTENSITY * INTENSITY.x - Vec3::splat(est.x)).abs().max_element() < 1e-4 * est.x);
        }
    }
}

#[test]
fn estimate_passes_world_space_wi_to_the_bsdf() {
    let (_, map) = plane_map();
    let (x, r) = ([1.0, 0.0], 0.15);
    let cos_theta = |y: [f64; 2]| H as f64 / (y[0] * y[0] + y[1] * y[1] + (H * H) as f64).sqrt();
    let params = EstimateParams::fixed(r as f32, PhotonFilter::Box);
    let est = map.estimate(on_plane(x), Vec3::Z, |wi| Vec3::splat(wi.z), &params, &mut Vec::new());
    let (mean, sigma) = expected(x, r, PhotonFilter::Box, cos_theta);
    assert!((est.x as f64 - mean).abs() < SIGMAS * sigma, "{} vs {mean} +- {sigma}", est.x);
}

#[test]
fn k_nearest_estimate_matches_analytic_irradiance() {
    let (_, map) = plane_map();
    let k = 1000;
    let mut scratch = Vec::new();
    // Relative variance of a k-photon estimate: (1 + Var[pi K]) / (k - 2), with pi K of a uniform point in
    // the unit disk having variance 0 (box), 1/2 (cone) and 1/3 (Epanechnikov).
    for (filter, c) in FILTERS.into_iter().zip([1.0, 1.5, 4.0 / 3.0]) {
        for x in query_points() {
            let p = on_plane(x);
            let est = map.irradiance(p, Vec3::Z, &EstimateParams::nearest(k, f32::INFINITY, filter), &mut scratch);
            map.k_nearest(p, k, f32::INFINITY, &mut scratch);
            let r = (scratch[k - 1].0 as f64).sqrt();
            let (mean, _) = expected(x, r, filter, |_| 1.0);
            let sigma = mean * (c / (k as f64 - 2.0)).sqrt();
            let got = est.x as f64;
            println!("{filter:?} k={k} at {x:?}: r {r:.4}, estimate {got:.5}, kernel mean {mean:.5} +- {sigma:.5}");
            assert!((got - mean).abs() < SIGMAS * sigma, "{filter:?} at {x:?}: {got} vs {mean} +- {sigma}");
        }
    }
}

#[test]
fn stored_flux_is_the_analytic_fraction_of_the_light_power() {
    let (photons, map) = plane_map();
    let power = 4.0 * PI * INTENSITY.x as f64;
    let input: f64 = photons.iter().map(|p| p.flux().x as f64).sum();
    assert!((map.total_flux().x as f64 - input).abs() < 1e-4 * input, "the build keeps every photon's flux");
    assert!(input <= power * (1.0 + 1e-5), "stored flux never exceeds the emitted power");
    // Flux inside the disk of radius R about the foot: 2 pi I (1 - cos theta_max); photon counts are binomial.
    for big_r in [0.3f64, 1.0, 3.0, 1e6] {
        let fraction = (1.0 - H as f64 / (H as f64 * H as f64 + big_r * big_r).sqrt()) / 2.0;
        let mut flux = 0.0;
        map.within_radius(Vec3::ZERO, big_r as f32, |ph, _| flux += ph.flux().x as f64);
        let sigma = photon_flux() * (EMITTED as f64 * fraction * (1.0 - fraction)).sqrt();
        println!("R {big_r}: flux {flux:.5}, expected {:.5} +- {sigma:.5}", power * fraction);
        assert!((flux - power * fraction).abs() < SIGMAS * sigma.max(1e-3 * photon_flux()));
    }
}

#[test]
fn leak_guard_rejects_other_surfaces_and_photons_from_below() {
    let x = Vec3::new(0.3, 0.2, 0.0);
    let photons: Vec<Photon> = plane_map().0.iter().filter(|p| p.position().distance(x) < 0.3).copied().collect();
    let map = PhotonMap::build(photons.clone());
    let params = EstimateParams::fixed(0.1, PhotonFilter::Cone);
    let mut scratch = Vec::new();
    let clean = map.irradiance(x, Vec3::Z, &params, &mut scratch);
    // The same photons arriving at the plane's back side, and on a wall x = const through the query disk.
    let mut leaky = photons.clone();
    leaky.extend(
        photons.iter().map(|p| Photon::new(p.position(), p.wi() * Vec3::new(1.0, 1.0, -1.0), Vec3::Z, p.flux())),
    );
    leaky.extend(photons.iter().map(|p| Photon::new(p.position(), Vec3::new(1.0, 0.0, 0.2), Vec3::X, p.flux())));
    let leaky = PhotonMap::build(leaky);
    let guarded = leaky.irradiance(x, Vec3::Z, &params, &mut scratch);
    assert!((guarded - clean).abs().max_element() < 1e-4 * clean.x, "{guarded} vs {clean}");
    let open = EstimateParams { normal_cos_min: -1.0, reject_below: false, ..params };
    let unguarded = leaky.irradiance(x, Vec3::Z, &open, &mut scratch);
    assert!((unguarded.x / clean.x - 3.0).abs() < 1e-3, "without the guard all three sets count");

    // A photon on a tilted normal that passes the normal test but arrives from below the query surface.
    let tilted =
        PhotonMap::build(vec![Photon::new(Vec3::ZERO, Vec3::new(1.0, 0.0, -0.1), Vec3::new(0.6, 0.0, 0.8), Vec3::ONE)]);
    let below = EstimateParams::fixed(1.0, PhotonFilter::Box);
    assert_eq!(tilted.irradiance(Vec3::ZERO, Vec3::Z, &below, &mut scratch), Vec3::ZERO);
    let allowed =
        tilted.irradiance(Vec3::ZERO, Vec3::Z, &EstimateParams { reject_below: false, ..below }, &mut scratch);
    assert!((allowed.x as f64 - 1.0 / PI).abs() < 1e-6);
}

#[test]
fn radius_rules_for_few_photons_and_degenerate_queries() {
    let map = PhotonMap::build(vec![Photon::new(Vec3::ZERO, Vec3::Z, Vec3::Z, Vec3::ONE); 3]);
    let mut scratch = Vec::new();
    // Fewer than k within a finite max radius: r is the max radius and every photon counts.
    let capped = map.irradiance(
        Vec3::new(0.1, 0.0, 0.0),
        Vec3::Z,
        &EstimateParams::nearest(10, 0.5, PhotonFilter::Box),
        &mut scratch,
    );
    assert!((capped.x as f64 - 3.0 / (PI * 0.25)).abs() < 1e-5);
    // k found: the k-th photon sets the radius and is left out.
    let spread: Vec<Photon> = (1..=4).map(|i| Photon::new(Vec3::X * i as f32, Vec3::Z, Vec3::Z, Vec3::ONE)).collect();
    let spread = PhotonMap::build(spread);
    let four = spread.irradiance(
        Vec3::ZERO,
        Vec3::Z,
        &EstimateParams::nearest(4, f32::INFINITY, PhotonFilter::Box),
        &mut scratch,
    );
    assert!((four.x as f64 - 3.0 / (PI * 16.0)).abs() < 1e-6);
    // All photons at the query point (r = 0), NaN points, an empty map: zero, never NaN or infinity.
    let at_point =
        map.irradiance(Vec3::ZERO, Vec3::Z, &EstimateParams::nearest(2, 1.0, PhotonFilter::Cone), &mut scratch);
    assert_eq!(at_point, Vec3::ZERO);
    for params in
        [EstimateParams::nearest(2, 1.0, PhotonFilter::Box), EstimateParams::fixed(1.0, PhotonFilter::Epanechnikov)]
    {
        assert_eq!(map.irradiance(Vec3::NAN, Vec3::Z, &params, &mut scratch), Vec3::ZERO);
        assert_eq!(PhotonMap::default().irradiance(Vec3::ZERO, Vec3::Z, &params, &mut scratch), Vec3::ZERO);
    }
}
