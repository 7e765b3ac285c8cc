//! Determinism: the same image bit for bit on 1 and 2 threads and for any batch size, and sample ranges
//! that merge into exactly the full render.

mod common;
use caustic::accel::Backend;
use caustic::builtin::cornell_box;
use caustic::film::Crop;
use caustic::film::Film;
use caustic::filter::Gaussian;
use caustic::integrator::FiveTermDesc;
use caustic::integrator::PathParams;
use caustic::pipeline::RenderSettings;
use caustic::render::PacketPolicy;
use caustic::scene::desc::{IntegratorDesc, SceneDesc};
use common::{render_range, render_with};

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
    for integrator in [None, Some(IntegratorDesc::new(PathParams::default()))] {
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
    let mut desc = caustic::builtin::glass_sphere_caustic(12, 12, 0);
    let Some(params) = desc.integrator.get_mut::<FiveTermDesc>() else { panic!("five-term scene") };
    params.caustic_photons = 4000;
    desc.camera.seed = 9;
    let run = |first: u32, spp: u32| {
        let settings = RenderSettings::on(Backend::Brute).samples(first, spp);
        let r = render_with(&desc, &settings);
        (r.film, r.stats)
    };
    let (full, stats) = run(0, 40);
    assert_eq!(stats.passes, 3, "40 samples span passes 0, 1 and 2");
    // Split inside a pass: the second range must pick up pass 1's photon map where the full render did.
    let (mut a, _) = run(0, 21);
    let (b, _) = run(21, 19);
    a.merge(&b);
    assert_identical(&full, &a);
}

/// The scenes of the batch tests: the box with its mirror and glass spheres (five-term, with photons) and
/// the same box path-traced.
fn specular_boxes() -> Vec<SceneDesc> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/cornell.xml");
    let defines = [("res_x", "21"), ("res_y", "14")].map(|(k, v)| (k.to_string(), v.to_string()));
    let mut five = caustic::loader::load_scene(&path, &defines).expect("cornell.xml");
    if let Some(p) = five.integrator.get_mut::<FiveTermDesc>() {
        p.caustic_photons = 2000;
    }
    let mut path_traced = five.clone();
    path_traced.integrator = IntegratorDesc::new(PathParams::default());
    vec![five, path_traced]
}

/// The batch size (paths traced together) and the thread count never change the image, on every backend:
/// packets are made from what a sample group alone decides.
#[test]
fn batch_size_and_threads_do_not_change_the_image() {
    for backend in common::backends() {
        for desc in specular_boxes() {
            let render = |batch: u32, threads: usize| {
                let settings = RenderSettings::on(backend).spp(18).batch(batch).threads(threads);
                render_with(&desc, &settings).film
            };
            let reference = render(1024, 2);
            for (batch, threads) in [(1, 1), (16, 2), (37, 1), (100_000, 2)] {
                assert_identical(&reference, &render(batch, threads));
            }
        }
    }
}

/// Packets change no answer of the native backends, so there the image is the same with packets for
/// every kind of query or none.
#[test]
fn packet_policy_does_not_change_the_image_on_the_octree() {
    for desc in specular_boxes() {
        let render = |packets: PacketPolicy| {
            let mut settings = RenderSettings::on(Backend::Octree).spp(6);
            settings.render.packets = packets;
            render_with(&desc, &settings).film
        };
        let all = PacketPolicy { camera: true, bounce: true, shadow: true, ..PacketPolicy::default() };
        assert_identical(&render(PacketPolicy::NONE), &render(all));
    }
}

/// A box with a wide Gaussian filter (splatted) and a crop window.
fn splatting_box(crop: Option<Crop>, sample_border: bool) -> SceneDesc {
    let mut desc = cornell_box(24, 20, 0);
    desc.camera.film.filter = Gaussian::shared(1.0);
    desc.camera.film.sample_border = sample_border;
    if let Some(c) = crop {
        desc.camera.film.crop = c;
    }
    desc
}

/// Splatted samples reach pixels of other tiles: the image still does not depend on threads, batches or
/// sample ranges.
#[test]
fn splatting_films_do_not_depend_on_threads_batches_or_ranges() {
    let desc = splatting_box(None, false);
    let render = |batch: u32, threads: usize, first: u32, spp: u32| {
        let settings = RenderSettings::on(Backend::Brute).samples(first, spp).batch(batch).threads(threads);
        render_with(&desc, &settings).film
    };
    let reference = render(1024, 2, 0, 9);
    for (batch, threads) in [(1, 1), (37, 2), (100_000, 1)] {
        assert_identical(&reference, &render(batch, threads, 0, 9));
    }
    let mut a = render(64, 1, 0, 4);
    a.merge(&render(64, 2, 4, 5));
    assert_identical(&reference, &a);
}

/// The box path-traced, with a crop window.
fn path_box(crop: Option<Crop>) -> SceneDesc {
    let mut desc = cornell_box(24, 20, 0);
    desc.integrator = IntegratorDesc::new(PathParams::default());
    if let Some(c) = crop {
        desc.camera.film.crop = c;
    }
    desc
}

/// A crop window renders exactly the full render's pixels: all of them with the sample border, those
/// beyond the filter's reach of the window's edge without it (Mitsuba's meaning of `sample_border`).
#[test]
fn crop_windows_are_windows_of_the_full_render() {
    let crop = Crop { x: 5, y: 3, width: 13, height: 11 };
    let render = |desc: &SceneDesc| render_with(desc, &RenderSettings::on(Backend::Brute).spp(6)).film;
    for (full, cropped, inset) in [
        (path_box(None), path_box(Some(crop)), 0),
        (splatting_box(None, true), splatting_box(Some(crop), true), 0),
        (splatting_box(None, false), splatting_box(Some(crop), false), 4),
    ] {
        let (a, b) = (render(&full), render(&cropped));
        assert_eq!((b.width, b.height), (crop.width, crop.height));
        let mut differ = 0;
        for y in 0..crop.height {
            for x in 0..crop.width {
                let same = a.mean(crop.x + x, crop.y + y) == b.mean(x, y);
                let inside = (inset..crop.width - inset).contains(&x) && (inset..crop.height - inset).contains(&y);
                assert!(
                    same || !inside,
                    "pixel ({x}, {y}) of the window differs (inset {inset}): {} vs {}",
                    a.mean(crop.x + x, crop.y + y),
                    b.mean(x, y)
                );
                differ += !same as u32;
            }
        }
        assert_eq!(differ > 0, inset > 0, "without the sample border the window's edge misses outside samples");
    }
}
