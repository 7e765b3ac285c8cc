//! The five terms partition path space: on a Cornell box without caustic casters their sum agrees with
//! the reference path tracer (per-pixel Z-test), each term is non-negative, a term rendered alone equals
//! that term of the full render, and the terms add up to the beauty image.

mod common;
use caustic::accel::Backend;
use caustic::scene::builtin::cornell_box;
use caustic::scene::desc::{FiveTermDesc, IntegratorDesc};
use common::{render_desc, z_test};

#[test]
fn five_term_sum_matches_path_tracer() {
    let mut five = cornell_box(20, 20, 0);
    five.integrator = IntegratorDesc::FiveTerm(FiveTermDesc::default());
    let mut path = five.clone();
    path.integrator = IntegratorDesc::path(-1, 5);
    let a = render_desc(&five, Backend::Brute, 1024, 1);
    let b = render_desc(&path, Backend::Brute, 1024, 2);
    let z = z_test(&a, &b, 0.01);
    println!("Z-test: {} channels, min p = {:.3e}, rejected {}", z.tests, z.min_p, z.rejected);
    assert_eq!(z.rejected, 0, "{z:?}");
    // The test has power: a 10% brighter light must be rejected.
    let mut dim = five.clone();
    dim.shapes[5].emitter.as_mut().expect("light").radiance *= 1.1;
    let c = render_desc(&dim, Backend::Brute, 1024, 3);
    assert!(z_test(&c, &b, 0.01).rejected > 0, "the Z-test cannot tell a 10% change apart");
}

#[test]
fn terms_are_disjoint_and_sum_to_the_whole() {
    let desc = cornell_box(16, 16, 0);
    let full = render_desc(&desc, Backend::Brute, 8, 5);
    for term in 1..=5u8 {
        let mut single = desc.clone();
        single.integrator =
            IntegratorDesc::FiveTerm(FiveTermDesc { terms: 1 << (term - 1), ..FiveTermDesc::default() });
        let alone = render_desc(&single, Backend::Brute, 8, 5);
        for y in 0..16 {
            for x in 0..16 {
                let g = full.group_mean(x, y, term as usize - 1);
                assert!(g.min_element() >= 0.0, "term {term} negative at ({x}, {y}): {g}");
                assert_eq!(alone.mean(x, y), g, "term {term} alone differs from the full render at ({x}, {y})");
            }
        }
    }
    for y in 0..16 {
        for x in 0..16 {
            let sum: glam::Vec3 = (0..5).map(|g| full.group_mean(x, y, g)).sum();
            let m = full.mean(x, y);
            assert!((sum - m).abs().max_element() <= 1e-5 * m.max_element().max(1e-3), "({x}, {y}): {sum} vs {m}");
        }
    }
}
