//! Progressive radius reduction (Knaus and Zwicker 2011): the schedule against its closed form and the
//! PPM convergence conditions, and the averaged estimate converging where a fixed radius stays biased.

use caustic::photon::PhotonFilter;
use caustic::photon::{EstimateParams, Photon, PhotonError, PhotonMap, ProgressiveAverage, ProgressiveRadius};
use caustic::sampling::square_to_uniform_sphere;
use glam::{Vec2, Vec3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

#[test]
fn recurrence_matches_closed_form() {
    for alpha in [0.1f32, 0.5, 2.0 / 3.0, 0.9] {
        let schedule = ProgressiveRadius::new(0.7, alpha).unwrap();
        let mut worst = 0.0f64;
        for (i, r2) in schedule.radii2().take(100_000).enumerate() {
            let closed = schedule.radius2(i as u32 + 1) as f64;
            worst = worst.max((r2 as f64 / closed - 1.0).abs());
        }
        assert!(worst < 1e-5, "alpha {alpha}: recurrence and closed form differ by {worst}");
        assert!((schedule.radius2(1) - 0.49).abs() < 1e-6);
        let step = schedule.next_radius2(0.49, 1) as f64;
        assert!((step - 0.49 * (1.0 + alpha as f64) / 2.0).abs() < 1e-7);
    }
    // Independent closed forms: alpha = 1 keeps r0; alpha -> 0 gives r0^2 / i; alpha = 1/2 tends to
    // r0^2 i^(-1/2) / Gamma(3/2) with Gamma(3/2) = sqrt(pi) / 2.
    let fixed = ProgressiveRadius { r0: 0.5, alpha: 1.0 };
    assert!((fixed.radius2(1000) - 0.25).abs() < 1e-6);
    let harmonic = ProgressiveRadius { r0: 1.0, alpha: 1e-7 };
    for i in [1u32, 10, 1000] {
        assert!((harmonic.radius2(i) * i as f32 - 1.0).abs() < 1e-4);
    }
    let half = ProgressiveRadius { r0: 1.0, alpha: 0.5 };
    let i = 1_000_000u32;
    let asymptote = 2.0 / std::f64::consts::PI.sqrt() / (i as f64).sqrt();
    assert!((half.radius2(i) as f64 / asymptote - 1.0).abs() < 1e-5);
}

#[test]
fn schedule_meets_the_ppm_conditions() {
    let schedule = ProgressiveRadius::new(1.0, 2.0 / 3.0).unwrap();
    let radii: Vec<f64> = schedule.radii2().take(1_000_000).map(f64::from).collect();
    assert!(radii.windows(2).all(|w| w[1] < w[0]), "r_i must shrink every pass");
    // r_i^2 ~ i^(alpha - 1) -> 0: each decade divides it by 10^(1/3).
    for decade in [100usize, 1000, 10_000, 100_000] {
        let ratio = radii[10 * decade - 1] / radii[decade - 1];
        assert!((ratio - 10f64.powf(-1.0 / 3.0)).abs() < 0.01, "decade ratio {ratio}");
    }
    assert!(radii[999_999] < 0.012);
    // sum r_i^2 ~ i^alpha diverges: every decade multiplies the partial sum by about 10^(2/3).
    let mut partial = vec![0.0; radii.len()];
    let mut s = 0.0;
    for (p, r2) in partial.iter_mut().zip(&radii) {
        s += r2;
        *p = s;
    }
    for decade in [1000usize, 10_000, 100_000] {
        let growth = partial[10 * decade - 1] / partial[decade - 1];
        assert!(growth > 0.95 * 10f64.powf(2.0 / 3.0), "partial sums grow by {growth} per decade");
    }
}

#[test]
fn invalid_schedules_are_errors() {
    assert_eq!(ProgressiveRadius::new(0.0, 0.5), Err(PhotonError::Radius(0.0)));
    assert!(ProgressiveRadius::new(f32::NAN, 0.5).is_err());
    assert!(ProgressiveRadius::new(f32::INFINITY, 0.5).is_err());
    for alpha in [0.0, 1.0, -0.5, f32::NAN] {
        assert!(matches!(ProgressiveRadius::new(1.0, alpha), Err(PhotonError::Alpha(_))));
    }
}

#[test]
fn running_average_is_the_mean() {
    let mut avg = ProgressiveAverage::default();
    assert_eq!((avg.mean(), avg.passes()), (Vec3::ZERO, 0));
    for x in [1.0, 2.0, 6.0] {
        avg.add(Vec3::new(x, 2.0 * x, 0.0));
    }
    assert_eq!(avg.passes(), 3);
    assert!((avg.mean() - Vec3::new(3.0, 6.0, 0.0)).length() < 1e-6);
}

/// One pass: photons from a point light of intensity 1 at height 1 above the plane z = 0.
fn pass_map(rng: &mut Pcg64, emitted: usize) -> PhotonMap {
    let light = Vec3::Z;
    let flux = Vec3::splat(4.0 * std::f32::consts::PI / emitted as f32);
    let photons = (0..emitted)
        .filter_map(|_| {
            let d = square_to_uniform_sphere(Vec2::new(rng.random(), rng.random()));
            (d.z < 0.0).then(|| Photon::new(light + d / -d.z, -d, Vec3::Z, flux))
        })
        .collect();
    PhotonMap::build(photons)
}

/// RMSE over seeds of the pass-averaged irradiance at the light's foot (exact E = 1, a maximum, so a
/// large radius underestimates) after 1, 4 and 16 passes.
fn rmse_after(schedule: ProgressiveRadius, seeds: u64) -> [f64; 3] {
    let checkpoints = [1u32, 4, 16];
    let mut sq = [0.0; 3];
    let mut scratch = Vec::new();
    for seed in 0..seeds {
        let mut rng = Pcg64::seed_from_u64(100 + seed);
        let mut avg = ProgressiveAverage::default();
        for pass in 1..=16 {
            let map = pass_map(&mut rng, 20_000);
            let params = EstimateParams::fixed(schedule.radius(pass), PhotonFilter::Box);
            avg.add(map.irradiance(Vec3::ZERO, Vec3::Z, &params, &mut scratch));
            if let Some(c) = checkpoints.iter().position(|&c| c == pass) {
                sq[c] += (avg.mean().x as f64 - 1.0).powi(2);
            }
        }
    }
    sq.map(|s| (s / seeds as f64).sqrt())
}

#[test]
fn progressive_error_falls_with_passes() {
    let progressive = rmse_after(ProgressiveRadius::new(0.5, 2.0 / 3.0).unwrap(), 8);
    let fixed = rmse_after(ProgressiveRadius { r0: 0.5, alpha: 1.0 }, 8);
    println!("RMSE after 1, 4, 16 passes: progressive {progressive:?}, fixed radius {fixed:?}");
    assert!(progressive[0] > progressive[1] && progressive[1] > progressive[2]);
    // The fixed radius keeps its bias (1 - 8 (1 - 1/sqrt(1.25)) = 15.5% at r = 0.5): no better than 0.9x.
    assert!(fixed[2] > 0.9 * fixed[0]);
    assert!(progressive[2] < 0.75 * fixed[2]);
}
