//! The coarse photon gather of the non-delta vertices behind the first, and the gridded gather, against a
//! caustic of known irradiance on the plane z = 0: E = E_IN inside a disk of radius A, plus E_BG over the
//! square [-1, 1]^2. Averaged over progressive passes, as a render averages them, the coarse estimate
//! converges as the first vertex's does; it sees nothing from the back side; and the grid gathers what the
//! kd-tree gathers.

mod common;
use caustic::color::Rgb;
use caustic::photon::PhotonFilter;
use caustic::photon::{CausticMap, EstimateParams, Photon, PhotonMap, ProgressiveRadius, DEEP_STRIDE};
use glam::Vec3;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

const A: f32 = 0.5;
const E_IN: f32 = 4.0;
const E_BG: f32 = 0.5;

/// Photons per pass.
const PASS_PHOTONS: usize = 40_000;

/// `n` photons whose density is the caustic's irradiance: a share inside the disk, the rest over the square.
fn caustic_photons(n: usize, seed: u64) -> Vec<Photon> {
    let mut rng = Pcg64::seed_from_u64(seed);
    let power_in = E_IN * std::f32::consts::PI * A * A;
    let power_bg = E_BG * 4.0;
    let n_in = (n as f32 * power_in / (power_in + power_bg)) as usize;
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let (p, flux) = if i < n_in {
            let (r, phi) = (A * rng.random::<f32>().sqrt(), std::f32::consts::TAU * rng.random::<f32>());
            (Vec3::new(r * phi.cos(), r * phi.sin(), 0.0), power_in / n_in as f32)
        } else {
            let p = Vec3::new(rng.random::<f32>() * 2.0 - 1.0, rng.random::<f32>() * 2.0 - 1.0, 0.0);
            (p, power_bg / (n - n_in) as f32)
        };
        out.push(Photon::new(p, Vec3::new(0.2, 0.1, 1.0), Vec3::Z, Rgb::splat(flux)));
    }
    out
}

fn exact(p: Vec3) -> f32 {
    E_BG + if p.length() < A { E_IN } else { 0.0 }
}

/// Query points inside [-0.9, 0.9]^2.
fn queries() -> Vec<Vec3> {
    (0..48)
        .flat_map(|i| (0..48).map(move |j| Vec3::new(-0.9 + 1.8 * i as f32 / 47.0, -0.9 + 1.8 * j as f32 / 47.0, 0.0)))
        .collect()
}

/// The map of progressive pass `pass` (from 1), with the first vertex's gather (64 nearest within the
/// pass's radius) and the coarse map.
fn pass_map(pass: u32) -> CausticMap {
    let r = ProgressiveRadius::new(0.1, 2.0 / 3.0).expect("schedule").radius(pass);
    let params = EstimateParams::nearest(64, r, PhotonFilter::Box);
    CausticMap::new(PhotonMap::build(caustic_photons(PASS_PHOTONS, pass as u64)), params).with_deep()
}

/// Mean absolute errors over the queries of the coarse estimate and of the first vertex's gather, each
/// averaged over passes 1 to `passes`.
fn errors(passes: u32) -> (f32, f32) {
    let q = queries();
    let (mut deep, mut first) = (vec![0.0f32; q.len()], vec![0.0f32; q.len()]);
    for pass in 1..=passes {
        let map = pass_map(pass);
        let coarse = map.deep().expect("coarse map");
        for ((d, f), &p) in deep.iter_mut().zip(first.iter_mut()).zip(&q) {
            *d += coarse.irradiance(p, Vec3::Z).x / passes as f32;
            *f += map.irradiance(p, Vec3::Z).x / passes as f32;
        }
    }
    let error = |m: &[f32]| q.iter().zip(m).map(|(&p, m)| (m - exact(p)).abs()).sum::<f32>() / q.len() as f32;
    (error(&deep), error(&first))
}

#[test]
fn the_coarse_estimate_converges_over_progressive_passes() {
    let e: Vec<(f32, f32)> = [1, 4, 16].into_iter().map(errors).collect();
    println!("mean |E - exact| (coarse, first vertex) over 1, 4, 16 passes: {e:?}; E inside the disk {}", E_IN + E_BG);
    // Both fall by more than a tenth for every fourfold of passes (the radius shrinks as passes^-1/6 and the
    // noise averages out); the coarse one's twice wider radius blurs the disk's edge over twice the width.
    for w in e.windows(2) {
        assert!(w[1].0 < 0.9 * w[0].0 && w[1].1 < 0.9 * w[0].1, "errors {e:?}");
    }
    for (deep, first) in &e {
        assert!(*deep < 3.0 * first, "errors {e:?}");
    }
}

/// 4.5 sigma: a two-sided false rejection of 6.8e-6 per check (Sidak over this file's two: 1.4e-5).
const SIGMAS: f64 = 4.5;

/// The coarse map keeps the flux of the full map: every `DEEP_STRIDE`-th photon with that many times its
/// flux has the expected total `full * DEEP_STRIDE m / n`; its spread is at most a simple random sample's of
/// `m` of the `n` fluxes (Cochran, "Sampling Techniques", 2.8: variance of a total `S^2 m (1 - m/n)` times
/// the stride squared; the tree's order, neighbours together, samples systematically, which is no worse for
/// a field that varies smoothly), plus the f32 sums' rounding.
fn thinning_verdict(full: &CausticMap, coarse: &CausticMap) -> Result<(), String> {
    let fluxes: Vec<f64> = full.map.photons().iter().map(|p| p.flux().x as f64).collect();
    let (n, m) = (fluxes.len() as f64, coarse.map.len() as f64);
    let mean = fluxes.iter().sum::<f64>() / n;
    let s2 = fluxes.iter().map(|f| (f - mean) * (f - mean)).sum::<f64>() / (n - 1.0);
    let stride = DEEP_STRIDE as f64;
    let sigma = stride * (s2 * m * (1.0 - m / n)).sqrt();
    let (total, thin) = (full.map.total_flux().x as f64, coarse.map.total_flux().x as f64);
    let expected = total * stride * m / n;
    let bound = SIGMAS * sigma + 1e-5 * total;
    if (thin - expected).abs() <= bound {
        Ok(())
    } else {
        Err(format!("coarse flux {thin} against {expected} +- {bound}"))
    }
}

/// The coarse gather inside the disk, where E = E_IN + E_BG, averaged over a grid of query points 0.1
/// apart within 0.35 of its centre (its edge is 0.15 away, more than four gather radii): the k-nearest
/// estimate (k - 1) / (pi r_k^2) per photon flux is unbiased for a uniform density, and its points, further
/// apart than two gather radii (about 0.034 here: 16 of about 4,400 photons per unit area), gather disjoint
/// photons, so they are independent and their spread measures the mean's noise (Student's t with M - 1
/// degrees of freedom at the two-sided level of SIGMAS).
fn inside_verdict(coarse: &CausticMap) -> Result<(), String> {
    let points: Vec<Vec3> = (-4..=4)
        .flat_map(|i| (-4..=4).map(move |j| Vec3::new(0.1 * i as f32, 0.1 * j as f32, 0.0)))
        .filter(|p| p.length() <= 0.35)
        .collect();
    let e: Vec<f64> = points.iter().map(|&p| coarse.irradiance(p, Vec3::Z).x as f64).collect();
    let (mean, var) = common::stats::mean_and_variance(&e);
    let t = (mean - (E_IN + E_BG) as f64) / var.sqrt();
    let p = common::stats::student_t_p(t, e.len() as f64 - 1.0);
    if p >= common::erfc(SIGMAS / std::f64::consts::SQRT_2) {
        Ok(())
    } else {
        Err(format!("coarse gather inside {mean} +- {} over {} points, p = {p:.2e}", var.sqrt(), e.len()))
    }
}

#[test]
fn the_coarse_map_thins_the_photons_keeping_their_power_and_sees_only_its_side() {
    let map = pass_map(1);
    let coarse = map.deep().expect("coarse map");
    assert_eq!(coarse.map.len(), PASS_PHOTONS.div_ceil(DEEP_STRIDE));
    assert!(thinning_verdict(&map, coarse).is_ok(), "{:?}", thinning_verdict(&map, coarse));
    // The checks have power: a coarse map that keeps its photons' flux unscaled (a lost factor of
    // DEEP_STRIDE) is rejected by both, one 3% too bright by the flux total (the gather's mean over the 37
    // points has a relative noise of 1/sqrt(14 x 37), 4.4%: it is checked against the lost factor only).
    let scaled = |k: f32| {
        let photons: Vec<Photon> =
            coarse.map.photons().iter().map(|p| Photon::new(p.position(), p.wi(), p.normal(), p.flux() * k)).collect();
        CausticMap::new(PhotonMap::build(photons), coarse.params)
    };
    for k in [1.0 / DEEP_STRIDE as f32, 1.03] {
        assert!(thinning_verdict(&map, &scaled(k)).is_err(), "a coarse map {k} times too bright passes");
    }
    assert!(inside_verdict(&scaled(1.0 / DEEP_STRIDE as f32)).is_err(), "a coarse gather without its stride passes");
    assert!(inside_verdict(coarse).is_ok(), "{:?}", inside_verdict(coarse));
    assert_eq!(coarse.irradiance(Vec3::ZERO, -Vec3::Z), Rgb::ZERO);
    assert_eq!(coarse.irradiance(Vec3::new(0.0, 0.0, 5.0), Vec3::Z), Rgb::ZERO);
    assert_eq!(coarse.irradiance(Vec3::NAN, Vec3::Z), Rgb::ZERO);
    assert!(coarse.deep().is_none());
}

#[test]
fn the_gridded_gather_finds_what_the_kd_tree_finds() {
    let map = pass_map(5);
    let coarse = map.deep().expect("coarse map");
    let mut scratch = Vec::new();
    for (m, what) in [(&map, "k nearest"), (coarse, "fixed radius")] {
        for q in queries() {
            let (grid, tree) = (m.irradiance(q, Vec3::Z), m.map.irradiance(q, Vec3::Z, &m.params, &mut scratch));
            assert!(
                (grid - tree).abs().max_element() <= 1e-5 * tree.max_element(),
                "{what} at {q}: {grid:?} against {tree:?}"
            );
        }
    }
}
