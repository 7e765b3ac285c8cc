//! Scale sweep: the Cornell box scaled by 1e-4, 1e3 and 1e5 renders the image of the unscaled box, within
//! noise, on every backend (no fixed epsilon anywhere in ray spawning).

mod common;

use caustic::accel::Backend;
use caustic::builtin::cornell_box;
use caustic::film::Film;
use common::backends;
use common::stats::{compare_renders, scale_weights, sidak, traces_no_photons, Batches, Comparison, PixelNoise};
use common::stress::scale;

const RES: u32 = 24;
const SPP: u32 = 128;
/// The reference has four times the samples of a scaled render, so that its noise adds a quarter.
const REFERENCE_SPP: u32 = 512;
const SCALES: [f32; 4] = [1e-4, 1.0, 1e3, 1e5];

/// False-rejection rate of the whole sweep (every backend and scale: per pixel channel, the image mean per
/// channel and the scale test, Sidak-corrected over all of them): 1e-4.
const ALPHA: f64 = 1e-4;

/// One render of the sweep against the unscaled reference, at the sweep's Sidak share: per pixel channel,
/// the image mean and the scale test (weighted by `pilot`, the sweep's other renders), from the films' own
/// variances (the box traces no photons, checked, so samples and pixels are independent).
fn scale_verdict(film: &Film, reference: &Film, pilot: &[&Film]) -> Comparison {
    let level = sidak(ALPHA, backends().len() * SCALES.len());
    let weights = scale_weights(pilot, pilot);
    let (a, b) = (Batches { films: vec![film.clone()] }, Batches { films: vec![reference.clone()] });
    compare_renders(&a, &b, PixelNoise::Samples, level, Some(&weights))
}

#[test]
fn cornell_box_renders_the_same_at_every_scale() {
    let base = cornell_box(RES, RES, SPP);
    assert!(traces_no_photons(&base));
    let reference = common::render_desc(&base, Backend::Brute, REFERENCE_SPP, 1);
    let mut cells: Vec<(Backend, f32, Film)> = Vec::new();
    // A seed per cell: the backends render the same image from the same seed, and the scale test's weights
    // for a cell must come from renders independent of it.
    for (b, backend) in backends().into_iter().enumerate() {
        for (i, &k) in SCALES.iter().enumerate() {
            cells.push((
                backend,
                k,
                common::render_desc(&scale(&base, k), backend, SPP, 100 + 10 * b as u64 + i as u64),
            ));
        }
    }
    let pilot = |skip: usize| -> Vec<&Film> {
        cells.iter().enumerate().filter(|(j, _)| *j != skip).map(|(_, c)| &c.2).collect()
    };
    for (i, (backend, k, film)) in cells.iter().enumerate() {
        let v = scale_verdict(film, &reference, &pilot(i));
        println!("{backend} x{k:e}: {v:?}");
        assert!(!v.rejects(), "{backend} at scale {k}: {v:?}");
    }
    // The check has power: the largest scale with its light 2% too bright is rejected.
    let mut bright = scale(&base, 1e5);
    bright.shapes.iter_mut().filter_map(|s| s.emitter.as_mut()).for_each(|e| e.radiance *= 1.02);
    let mutant = scale_verdict(&common::render_desc(&bright, Backend::Brute, SPP, 200), &reference, &pilot(usize::MAX));
    println!("light 2% too bright: {mutant:?}");
    assert!(mutant.rejects(), "a light 2% too bright passes: {mutant:?}");
}
