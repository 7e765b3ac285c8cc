//! Determinism: the same image bit for bit on 1 and 2 threads, and sample ranges that merge into exactly
//! the full render.

mod common;
use caustic::accel::Backend;
use caustic::film::Film;
use caustic::scene::builtin::cornell_box;
use caustic::scene::desc::IntegratorDesc;
use common::render_range;

fn assert_identical(a: &Film, b: &Film) {
    assert_eq!(a.spp, b.spp);
    for y in 0..a.height {
        for x in 0..a.width {
            assert_eq!(a.mean(x, y).to_array().map(f32::to_bits), b.mean(x, y).to_array().map(f32::to_bits));
            assert_eq!(a.variance(x, y).to_array().map(f32::to_bits), b.variance(x, y).to_array().map(f32::to_bits));
            for g in 0..a.groups {
                assert_eq!(a.group_mean(x, y, g), b.group_mean(x, y, g));
            }
        }
    }
}

#[test]
fn thread_count_does_not_change_the_image() {
    for integrator in [None, Some(IntegratorDesc::Path { max_depth: -1, rr_depth: 5 })] {
        let mut desc = cornell_box(24, 20, 0);
        if let Some(i) = integrator {
            desc.integrator = i;
        }
        let one = render_range(&desc, Backend::Brute, 0, 6, 11, 1);
        let two = render_range(&desc, Backend::Brute, 0, 6, 11, 2);
        assert_identical(&one, &two);
    }
}

#[test]
fn sample_ranges_merge_into_the_full_render() {
    let desc = cornell_box(20, 20, 0);
    let full = render_range(&desc, Backend::Brute, 0, 12, 3, 2);
    let mut first = render_range(&desc, Backend::Brute, 0, 5, 3, 2);
    let second = render_range(&desc, Backend::Brute, 5, 7, 3, 1);
    first.merge(&second);
    assert_identical(&full, &first);
}

#[test]
fn different_seeds_give_different_images() {
    let desc = cornell_box(8, 8, 0);
    let a = render_range(&desc, Backend::Brute, 0, 2, 1, 2);
    let b = render_range(&desc, Backend::Brute, 0, 2, 2, 2);
    assert!((0..8).any(|y| (0..8).any(|x| a.mean(x, y) != b.mean(x, y))));
}
