//! Embree against brute force on seeded random rays over Suzanne, spheres and quads.
#![cfg(feature = "embree")]

mod common;

use caustic::accel::embree::EmbreeAccel;
use caustic::accel::BruteForce;
use common::{compare, mixed_scene, random_rays, rng};

#[test]
fn embree_agrees_with_brute_force() {
    let mut rng = rng(0x5eed_0001);
    let g = mixed_scene(&mut rng);
    let embree = EmbreeAccel::new(&g).expect("embree builds");
    let brute = BruteForce::new(&g);
    let rays = random_rays(&g, &mut rng, 300_000);
    let (bad, excused, hits) = compare(&g, &embree, &brute, &rays);
    let rate = bad as f64 / rays.len() as f64;
    println!(
        "{} rays, {hits} brute-force hits, {excused} excused near edges, {bad} disagreements (rate {rate:.2e})",
        rays.len()
    );
    assert!(hits > rays.len() / 5, "the rays must mostly hit something: {hits}");
    assert_eq!(bad, 0);
}
