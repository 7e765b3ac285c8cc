//! The coarse photon gather of the non-delta vertices behind the first, and the gridded gather, against a
//! caustic of known irradiance on the plane z = 0: E = E_IN inside a disk of radius A, plus E_BG over the
//! square [-1, 1]^2. Averaged over progressive passes, as a render averages them, the coarse estimate
//! converges as the first vertex's does; it sees nothing from the back side; and the grid gathers what the
//! kd-tree gathers.

use caustic::photon::{CausticMap, EstimateParams, Photon, PhotonMap, ProgressiveRadius, DEEP_STRIDE};
use caustic::scene::desc::{PhotonFilter, Rgb};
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

#[test]
fn the_coarse_map_thins_the_photons_keeping_their_power_and_sees_only_its_side() {
    let map = pass_map(1);
    let coarse = map.deep().expect("coarse map");
    assert_eq!(coarse.map.len(), PASS_PHOTONS.div_ceil(DEEP_STRIDE));
    let (full, thin) = (map.map.total_flux().x, coarse.map.total_flux().x);
    assert!((thin - full).abs() < 0.05 * full, "flux {thin} of {full}");
    let inside = coarse.irradiance(Vec3::ZERO, Vec3::Z).x;
    assert!((inside - (E_IN + E_BG)).abs() < 0.25 * (E_IN + E_BG), "inside {inside}");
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
