//! Furnace tests: inside a closed diffuse sphere of albedo 0.5 emitting 0.5 the radiance is exactly 1,
//! and with a fixed depth the partial sums are the closed-form geometric series.

mod common;
use caustic::accel::Backend;
use caustic::scene::builtin::furnace;
use caustic::scene::desc::{FiveTermDesc, IntegratorDesc};
use common::{image_mean, render_desc};

const SPP: u32 = 64;

fn check(label: &str, integrator: IntegratorDesc, expected: f32) {
    let mut desc = furnace(0.5, 0.5, 16, 16);
    desc.integrator = integrator;
    let film = render_desc(&desc, Backend::Brute, SPP, 7);
    let m = image_mean(&film);
    for c in 0..3 {
        let rel = (m[c] - expected).abs() / expected;
        assert!(rel < 0.01, "{label}: mean {} expected {expected} (relative error {rel})", m[c]);
    }
    assert_eq!(film.saturated, 0);
}

#[test]
fn path_tracer_converges_to_one() {
    check("path", IntegratorDesc::Path { max_depth: -1, rr_depth: 5 }, 1.0);
}

#[test]
fn five_terms_sum_to_one() {
    check("fiveterm", IntegratorDesc::FiveTerm(FiveTermDesc::default()), 1.0);
}

#[test]
fn fixed_depth_gives_geometric_partial_sums() {
    // Path with max_depth d counts d segments: sum_{k<d} 0.5^(k+1) = 1 - 0.5^d.
    for d in 1..=4 {
        check(&format!("path depth {d}"), IntegratorDesc::Path { max_depth: d, rr_depth: 100 }, 1.0 - 0.5f32.powi(d));
    }
    // Five-term with n diffuse vertices: emission plus n reflections, 1 - 0.5^(n+1).
    for n in 1..=4u32 {
        let p = FiveTermDesc { max_bounces: Some(n), ..FiveTermDesc::default() };
        check(&format!("fiveterm bounces {n}"), IntegratorDesc::FiveTerm(p), 1.0 - 0.5f32.powi(n as i32 + 1));
    }
}

#[test]
fn each_term_matches_its_share() {
    // Term 1 sees the emission 0.5, term 2 one reflection of it (0.25), term 3 the rest (0.25).
    for (term, expected) in [(1u8, 0.5f32), (2, 0.25), (3, 0.25)] {
        let p = FiveTermDesc { terms: 1 << (term - 1), ..FiveTermDesc::default() };
        check(&format!("term {term}"), IntegratorDesc::FiveTerm(p), expected);
    }
}
