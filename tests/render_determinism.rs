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

#[test]
fn progressive_caustic_ranges_merge_into_the_full_render() {
    use caustic::integrator::{FiveTerm, Integrator};
    use caustic::photon::ProgressiveCaustics;
    use caustic::render::{render, RenderOptions};
    use caustic::scene::desc::IntegratorDesc;
    use caustic::scene::render_scene::RenderScene;
    use std::sync::Arc;

    let mut desc = caustic::scene::builtin::glass_sphere_caustic(12, 12, 0);
    let IntegratorDesc::FiveTerm(params) = &mut desc.integrator else { panic!("five-term scene") };
    params.caustic_photons = 4000;
    let params = params.clone();
    let scene = RenderScene::build(&desc, Backend::Brute).expect("scene");
    let caustics = ProgressiveCaustics::new(&scene, &params, 9).expect("the scene has caustics");
    let run = |first: u32, spp: u32| {
        let mut make = |pass: u32| -> Arc<dyn Integrator> {
            let (map, _) = caustics.pass(&scene, pass);
            Arc::new(FiveTerm::new(params.clone(), Some(Arc::new(map))))
        };
        let opts = RenderOptions {
            spp,
            first_sample: first,
            time_limit: None,
            seed: 9,
            sampler: caustic::sampler::SamplerKind::Independent,
            antialias: true,
            filter: desc.camera.filter,
            clamp: None,
        };
        render(&scene, &mut make, &opts, None)
    };
    let (full, stats) = run(0, 40);
    assert_eq!(stats.passes, 3, "40 samples span passes 0, 1 and 2");
    // Split inside a pass: the second range must pick up pass 1's photon map where the full render did.
    let (mut a, _) = run(0, 21);
    let (b, _) = run(21, 19);
    a.merge(&b);
    assert_identical(&full, &a);
}
