//! The photon kd-tree against brute force on random and adversarial photon sets, and the photon storage.

use caustic::photon::{Photon, PhotonMap};
use glam::Vec3;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use std::f32::consts::PI;

fn photon_at(p: Vec3) -> Photon {
    Photon::new(p, Vec3::Z, Vec3::Z, Vec3::ONE)
}

/// Photons whose flux carries their input index, so radius queries can name them.
fn map_of(points: &[Vec3]) -> PhotonMap {
    PhotonMap::build(
        points.iter().enumerate().map(|(i, &p)| Photon::new(p, Vec3::Z, Vec3::Z, Vec3::splat(i as f32))).collect(),
    )
}

fn id(ph: &Photon) -> u32 {
    ph.flux().x as u32
}

fn brute_d2(map: &PhotonMap, p: Vec3) -> Vec<(f32, u32)> {
    let mut all: Vec<(f32, u32)> =
        map.photons().iter().enumerate().map(|(i, ph)| (p.distance_squared(ph.position()), i as u32)).collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    all
}

/// k-nearest equals brute force: same distance multiset, every photon strictly closer than the k-th is
/// returned, and each returned distance is that photon's true distance.
fn check_knn(map: &PhotonMap, p: Vec3, k: usize, r: f32, out: &mut Vec<(f32, u32)>) {
    map.k_nearest(p, k, r, out);
    let brute: Vec<(f32, u32)> = brute_d2(map, p).into_iter().filter(|&(d2, _)| d2 <= r * r).take(k).collect();
    let got: Vec<f32> = out.iter().map(|e| e.0).collect();
    let want: Vec<f32> = brute.iter().map(|e| e.0).collect();
    assert_eq!(got, want, "distance multiset at {p} k={k} r={r}");
    let mut seen = std::collections::HashSet::new();
    for &(d2, i) in out.iter() {
        assert!(seen.insert(i), "index {i} returned twice");
        assert_eq!(d2, p.distance_squared(map.photons()[i as usize].position()));
    }
    if let Some(&(dk, _)) = out.last() {
        for &(d2, i) in &brute {
            if d2 < dk {
                assert!(seen.contains(&i), "photon {i} closer than the k-th missing");
            }
        }
    }
}

fn check_radius(map: &PhotonMap, p: Vec3, r: f32) {
    let mut got = Vec::new();
    map.within_radius(p, r, |ph, d2| {
        assert_eq!(d2, p.distance_squared(ph.position()));
        got.push((d2, id(ph)));
    });
    got.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let mut want: Vec<(f32, u32)> = brute_d2(map, p)
        .into_iter()
        .filter(|&(d2, _)| d2 <= r * r)
        .map(|(d2, i)| (d2, id(&map.photons()[i as usize])))
        .collect();
    want.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    assert_eq!(got, want, "radius query at {p} r={r}");
}

fn check_all(points: &[Vec3], rng: &mut Pcg64, queries: usize) {
    let map = map_of(points);
    assert_eq!(map.len(), points.len());
    let mut stored: Vec<[f32; 3]> = map.photons().iter().map(|p| p.position().to_array()).collect();
    let mut input: Vec<[f32; 3]> = points.iter().map(|p| p.to_array()).collect();
    stored.sort_by(|a, b| a.partial_cmp(b).unwrap());
    input.sort_by(|a, b| a.partial_cmp(b).unwrap());
    assert_eq!(stored, input, "build must keep every photon");
    let mut out = Vec::new();
    for q in 0..queries {
        let p = if q % 3 == 0 && !points.is_empty() {
            points[rng.random_range(0..points.len())]
        } else {
            Vec3::new(rng.random(), rng.random(), rng.random()) * 3.0 - 1.0
        };
        for &k in &[1usize, 2, 7, 50] {
            for &r in &[0.05f32, 0.3, f32::INFINITY] {
                check_knn(&map, p, k, r, &mut out);
            }
        }
        for &r in &[0.0f32, 0.05, 0.3, 100.0] {
            check_radius(&map, p, r);
        }
    }
}

fn uniform(rng: &mut Pcg64, n: usize) -> Vec<Vec3> {
    (0..n).map(|_| Vec3::new(rng.random(), rng.random(), rng.random())).collect()
}

fn gaussian(rng: &mut Pcg64) -> f32 {
    let (u1, u2): (f32, f32) = (rng.random(), rng.random());
    (-2.0 * (1.0 - u1).ln()).sqrt() * (2.0 * PI * u2).cos()
}

#[test]
fn random_uniform_and_clustered_match_brute_force() {
    let mut rng = Pcg64::seed_from_u64(1);
    for &n in &[2usize, 3, 10, 100, 2000] {
        let pts = uniform(&mut rng, n);
        check_all(&pts, &mut rng, 30);
    }
    let centres = uniform(&mut rng, 5);
    let clustered: Vec<Vec3> = (0..3000)
        .map(|i| centres[i % 5] + 0.02 * Vec3::new(gaussian(&mut rng), gaussian(&mut rng), gaussian(&mut rng)))
        .collect();
    check_all(&clustered, &mut rng, 40);
}

#[test]
fn adversarial_sets_match_brute_force() {
    let mut rng = Pcg64::seed_from_u64(2);
    let one_point = vec![Vec3::new(0.3, 0.4, 0.5); 1000];
    check_all(&one_point, &mut rng, 10);
    let plane: Vec<Vec3> = (0..1500).map(|_| Vec3::new(rng.random(), rng.random(), 0.25)).collect();
    check_all(&plane, &mut rng, 20);
    let line: Vec<Vec3> = (0..1500).map(|_| Vec3::splat(rng.random::<f32>())).collect();
    check_all(&line, &mut rng, 20);
    let grid: Vec<Vec3> =
        (0..1000).map(|i| Vec3::new((i % 10) as f32, (i / 10 % 10) as f32, (i / 100) as f32) * 0.1).collect();
    check_all(&grid, &mut rng, 20);
    let base = uniform(&mut rng, 200);
    let duplicated: Vec<Vec3> = base.iter().flat_map(|&p| [p; 5]).collect();
    check_all(&duplicated, &mut rng, 20);
    check_all(&[Vec3::new(0.5, 0.5, 0.5)], &mut rng, 10);
    check_all(&[], &mut rng, 10);
}

#[test]
fn large_parallel_build_matches_brute_force_and_is_deterministic() {
    let mut rng = Pcg64::seed_from_u64(3);
    let pts = uniform(&mut rng, 60_000);
    let photons: Vec<Photon> = pts.iter().copied().map(photon_at).collect();
    let parallel = PhotonMap::build(photons.clone());
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let serial = pool.install(|| PhotonMap::build(photons));
    assert_eq!(parallel.photons(), serial.photons(), "the build must not depend on the thread count");
    let mut out = Vec::new();
    for _ in 0..20 {
        let p = Vec3::new(rng.random(), rng.random(), rng.random());
        check_knn(&parallel, p, 100, f32::INFINITY, &mut out);
        check_radius(&parallel, p, 0.03);
    }
}

#[test]
fn degenerate_queries_return_nothing_or_everything() {
    let mut rng = Pcg64::seed_from_u64(4);
    let pts = uniform(&mut rng, 500);
    let map = map_of(&pts);
    let mut out = vec![(1.0, 1)];
    for bad in [Vec3::NAN, Vec3::new(0.5, f32::NAN, 0.5), Vec3::INFINITY, Vec3::new(f32::NEG_INFINITY, 0.0, 0.0)] {
        map.k_nearest(bad, 10, f32::INFINITY, &mut out);
        assert!(out.is_empty());
        map.within_radius(bad, f32::INFINITY, |_, _| panic!("NaN query visited a photon"));
    }
    for bad_r in [-1.0, f32::NAN] {
        map.k_nearest(Vec3::splat(0.5), 10, bad_r, &mut out);
        assert!(out.is_empty());
        map.within_radius(Vec3::splat(0.5), bad_r, |_, _| panic!("bad radius visited a photon"));
    }
    map.k_nearest(Vec3::splat(0.5), 0, 1.0, &mut out);
    assert!(out.is_empty());
    // k larger than n and a radius larger than the scene return every photon.
    map.k_nearest(Vec3::splat(0.5), 10_000, 1e3, &mut out);
    assert_eq!(out.len(), 500);
    let mut count = 0;
    map.within_radius(Vec3::new(100.0, -50.0, 3.0), 1e4, |_, _| count += 1);
    assert_eq!(count, 500);
    let empty = PhotonMap::build(Vec::new());
    empty.k_nearest(Vec3::ZERO, 5, f32::INFINITY, &mut out);
    assert!(out.is_empty() && empty.is_empty() && empty.stats().depth == 0);
}

#[test]
fn non_finite_photons_are_dropped() {
    let mut photons = vec![photon_at(Vec3::ZERO), photon_at(Vec3::NAN), photon_at(Vec3::X)];
    photons.push(Photon::new(Vec3::Y, Vec3::Z, Vec3::Z, Vec3::new(f32::INFINITY, 0.0, 0.0)));
    let map = PhotonMap::build(photons);
    assert_eq!(map.len(), 2);
    assert_eq!(map.total_flux(), Vec3::splat(2.0));
}

#[test]
fn photon_is_compact_and_shareable() {
    assert_eq!(std::mem::size_of::<Photon>(), 32);
    fn send_sync<T: Send + Sync>() {}
    send_sync::<PhotonMap>();
    let map = PhotonMap::build(vec![photon_at(Vec3::ZERO); 10]);
    let s = map.stats();
    assert_eq!((s.photons, s.bytes, s.depth), (10, 320, 4));
}

#[test]
fn directions_and_normals_survive_packing() {
    let mut rng = Pcg64::seed_from_u64(5);
    let mut worst = (0.0f32, 0.0f32);
    for i in 0..20_000 {
        let d = caustic::sampling::square_to_uniform_sphere(glam::Vec2::new(rng.random(), rng.random()));
        let d = match i {
            0 => Vec3::Z,
            1 => -Vec3::Z,
            2 => Vec3::X,
            3 => Vec3::new(0.0, -1.0, 0.0),
            _ => d,
        };
        let n = caustic::sampling::square_to_uniform_sphere(glam::Vec2::new(rng.random(), rng.random()));
        let flux = Vec3::new(rng.random(), rng.random(), rng.random());
        let ph = Photon::new(Vec3::ONE, d, n, flux);
        assert_eq!(ph.flux(), flux);
        let n = if n.dot(d) < 0.0 { -n } else { n };
        assert!(ph.normal().dot(ph.wi()) >= -1e-3, "normal must face wi's side");
        assert!(ph.wi().dot(d) > 0.0 && ph.normal().dot(n) > 0.0);
        worst.0 = worst.0.max(ph.wi().cross(d).length());
        worst.1 = worst.1.max(ph.normal().cross(n).length());
    }
    // Octahedral quantisation: 16 bits (wi) and 15 bits (normal) per component; sin of the angular error.
    assert!(worst.0 < 1e-4 && worst.1 < 2e-4, "angular errors {worst:?}");
}
