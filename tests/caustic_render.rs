//! Caustic correctness: a glass sphere on a diffuse floor lit by an area light, rendered at 24 x 24. The
//! five-term image (all five terms, term 5 from the photon map) agrees with the `path` reference on the
//! caustic, and progressive photon mapping's error falls with the passes where a fixed radius stays biased.

mod common;
use caustic::accel::Backend;
use caustic::builtin::glass_sphere_caustic;
use caustic::film::Crop;
use caustic::film::Film;
use caustic::integrator::FiveTermDesc;
use caustic::integrator::PathParams;
use caustic::scene::desc::{IntegratorDesc, SceneDesc};
use common::render_desc;
use common::stats::{mean_and_variance, render_with_photons_of, sidak, welch_p, Batches};
use std::sync::OnceLock;

const SIZE: u32 = 24;
const PASS_SPP: u32 = 16;

fn desc() -> SceneDesc {
    glass_sphere_caustic(SIZE, SIZE, 1)
}

/// `passes` render passes of 16 spp, each with a new photon map of the pass's radius (`None`: terms 1-4
/// only, no caustic from the map).
fn five_term(params: Option<&FiveTermDesc>, passes: u32, seed: u64) -> Film {
    render_desc(&five_term_desc(params), Backend::Brute, passes * PASS_SPP, seed)
}

/// Pass `pass` alone of [`five_term`].
fn five_term_range(params: Option<&FiveTermDesc>, pass: u32, seed: u64) -> Film {
    common::render_range(
        &five_term_desc(params),
        Backend::Brute,
        pass * PASS_SPP,
        PASS_SPP,
        seed,
        rayon::current_num_threads(),
    )
}

fn five_term_desc(params: Option<&FiveTermDesc>) -> SceneDesc {
    let mut d = desc();
    let no_caustic = FiveTermDesc { terms: 0b01111, ..FiveTermDesc::default() };
    d.integrator = IntegratorDesc::new(params.cloned().unwrap_or(no_caustic));
    d
}

/// The caustic region: pixels where a sharp photon-map caustic (its own render and seed, not the render
/// under test) exceeds a tenth of its peak.
fn region() -> &'static Vec<(u32, u32)> {
    static REGION: OnceLock<Vec<(u32, u32)>> = OnceLock::new();
    REGION.get_or_init(|| {
        let sharp = FiveTermDesc { caustic_photons: 200_000, radius: Some(0.01), k_nearest: 0, ..Default::default() };
        let five = five_term(Some(&sharp), 1, 101);
        let peak = (0..SIZE * SIZE).map(|i| five.group_mean(i % SIZE, i / SIZE, 4).x).fold(0.0, f32::max);
        (0..SIZE * SIZE)
            .map(|i| (i % SIZE, i / SIZE))
            .filter(|&(x, y)| five.group_mean(x, y, 4).x > 0.1 * peak)
            .collect()
    })
}

/// Batches of the path-traced reference over the bounding box of the region (the film cropped to it, so
/// that its samples go where they are compared), and the box's corner.
fn reference() -> &'static (Batches, (u32, u32)) {
    static REF: OnceLock<(Batches, (u32, u32))> = OnceLock::new();
    REF.get_or_init(|| {
        let r = region();
        let (x0, y0) = (r.iter().map(|p| p.0).min().expect("a region"), r.iter().map(|p| p.1).min().expect("a region"));
        let (x1, y1) = (r.iter().map(|p| p.0).max().expect("a region"), r.iter().map(|p| p.1).max().expect("a region"));
        let mut path = desc();
        path.integrator = IntegratorDesc::new(PathParams::default());
        path.camera.film.crop = Crop { x: x0, y: y0, width: x1 - x0 + 1, height: y1 - y0 + 1 };
        (Batches::render(&path, Backend::Brute, REFERENCE_BATCHES, REFERENCE_SPP, 100), (x0, y0))
    })
}

/// Reference batches and samples per batch: 2^21 samples per pixel of the region's box.
const REFERENCE_BATCHES: u32 = 16;
const REFERENCE_SPP: u32 = 8192;

/// False-rejection rate of the caustic check: 1e-4, half for the region's mean and half for its pixels'
/// channels (Sidak-corrected over them).
const ALPHA: f64 = 1e-4;

/// The caustic check of five-term batches (one photon pass each, so independent: each pass traces its own
/// photons) against the path-traced reference: Welch's t on the region's mean over the batches, and on every
/// region pixel channel's batch means (the five-term pixels share each pass's photons, so their own
/// per-sample variance would understate their noise). `Err` when rejected, with the numbers.
fn caustic_verdict(five: &Batches) -> Result<String, String> {
    let ((reference, (x0, y0)), region) = (reference(), region());
    let half = sidak(ALPHA, 2);
    let mean = |f: &Film, dx: u32, dy: u32| {
        region.iter().map(|&(x, y)| f.mean(x - dx, y - dy).as_dvec3().element_sum() / 3.0).sum::<f64>()
            / region.len() as f64
    };
    let (qa, qb) = (five.values(|f| mean(f, 0, 0)), reference.values(|f| mean(f, *x0, *y0)));
    let p_region = welch_p(&qa, &qb);
    let pixel_level = sidak(half, 3 * region.len());
    let mut worst = (1.0f64, (0, 0));
    for &(x, y) in region {
        for c in 0..3 {
            let p = welch_p(
                &five.values(|f| f.mean(x, y)[c] as f64),
                &reference.values(|f| f.mean(x - x0, y - y0)[c] as f64),
            );
            if p < worst.0 {
                worst = (p, (x, y));
            }
        }
    }
    let ((ma, va), (mb, vb)) = (mean_and_variance(&qa), mean_and_variance(&qb));
    let note = format!(
        "caustic region ({} px): five-term {ma:.4} +- {:.4}, path {mb:.4} +- {:.4}, p = {p_region:.2e} (level {half:.1e}); worst pixel {:?} p = {:.2e} (level {pixel_level:.1e})",
        region.len(),
        va.sqrt(),
        vb.sqrt(),
        worst.1,
        worst.0
    );
    if p_region < half || worst.0 < pixel_level {
        Err(note)
    } else {
        Ok(note)
    }
}

/// RMSE over the caustic region against the reference (all its batches).
fn rmse(film: &Film) -> f64 {
    let ((reference, (x0, y0)), region) = (reference(), region());
    let whole = reference.whole();
    let se: f64 = region
        .iter()
        .map(|&(x, y)| (film.mean(x, y) - whole.mean(x - x0, y - y0)).as_dvec3().length_squared() / 3.0)
        .sum();
    (se / region.len() as f64).sqrt()
}

/// Photon passes of the caustic check.
const PASSES: u32 = 32;

#[test]
fn five_terms_with_photon_map_match_the_path_tracer_on_the_caustic() {
    assert!(region().len() >= 8, "the caustic covers too few pixels");
    let mut five = desc();
    five.integrator = IntegratorDesc::new(FiveTermDesc { caustic_photons: 100_000, ..Default::default() });
    let batches = |photons: &SceneDesc| Batches {
        films: (0..PASSES).map(|k| render_with_photons_of(&five, photons, k * PASS_SPP, PASS_SPP, 1)).collect(),
    };
    let verdict = caustic_verdict(&batches(&five));
    println!("{verdict:?}");
    assert!(verdict.is_ok(), "{verdict:?}");
    // The check has power: photons carrying 3% too much flux (traced from the light 3% brighter, the rest
    // of the image unchanged) are rejected, and so is the image without term 5.
    let mut bright = five.clone();
    bright.shapes.iter_mut().filter_map(|s| s.emitter.as_mut()).for_each(|e| e.radiance *= 1.03);
    let mutant = caustic_verdict(&batches(&bright));
    println!("photon flux 3% too high: {mutant:?}");
    assert!(mutant.is_err(), "a photon flux 3% off passes: {mutant:?}");
    let none = Batches { films: (0..8).map(|k| five_term_range(None, k, 1)).collect() };
    let without = caustic_verdict(&none);
    println!("without term 5: {without:?}");
    assert!(without.is_err(), "the caustic without term 5 passes: {without:?}");
}

#[test]
fn progressive_error_falls_with_the_passes() {
    // A deliberately large first radius, so the bias of the blurred caustic dominates.
    let prog =
        FiveTermDesc { caustic_photons: 20_000, radius: Some(0.15), k_nearest: 0, alpha: 0.5, ..Default::default() };
    let fixed = FiveTermDesc { alpha: 1.0, ..prog.clone() };
    let e: Vec<f64> = [1, 4, 16].iter().map(|&p| rmse(&five_term(Some(&prog), p, 7))).collect();
    let e_fixed = rmse(&five_term(Some(&fixed), 16, 7));
    println!("progressive RMSE after 1, 4, 16 passes: {e:.4?}; fixed radius after 16: {e_fixed:.4}");
    assert!(e[1] < e[0] && e[2] < e[1], "error does not fall: {e:?}");
    assert!(e[2] < 0.75 * e_fixed, "progressive {} vs fixed {e_fixed}", e[2]);
}
