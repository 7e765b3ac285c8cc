//! Caustic correctness: a glass sphere on a diffuse floor lit by an area light, rendered at 24 x 24. The
//! five-term image (all five terms, term 5 from the photon map) agrees with the `path` reference on the
//! caustic, and progressive photon mapping's error falls with the passes where a fixed radius stays biased.

mod common;
use caustic::accel::Backend;
use caustic::film::Film;
use caustic::scene::builtin::glass_sphere_caustic;
use caustic::scene::desc::{FiveTermDesc, IntegratorDesc, SceneDesc};
use common::render_desc;
use std::sync::OnceLock;

const SIZE: u32 = 24;
const PASS_SPP: u32 = 16;

fn desc() -> SceneDesc {
    glass_sphere_caustic(SIZE, SIZE, 1)
}

/// `passes` render passes of 16 spp, each with a new photon map of the pass's radius (`None`: terms 1-4
/// only, no caustic from the map).
fn five_term(params: Option<&FiveTermDesc>, passes: u32, seed: u64) -> Film {
    let mut d = desc();
    let no_caustic = FiveTermDesc { terms: 0b01111, ..FiveTermDesc::default() };
    d.integrator = IntegratorDesc::FiveTerm(params.cloned().unwrap_or(no_caustic));
    render_desc(&d, Backend::Brute, passes * PASS_SPP, seed)
}

/// The path-traced reference and the caustic region's pixels.
type Reference = (Film, Vec<(u32, u32)>);

/// The path-traced reference and the caustic region: pixels where a sharp photon-map caustic exceeds a
/// tenth of its peak.
fn reference() -> &'static Reference {
    static REF: OnceLock<Reference> = OnceLock::new();
    REF.get_or_init(|| {
        let mut path = desc();
        path.integrator = IntegratorDesc::path(-1, 5);
        let film = render_desc(&path, Backend::Brute, 16384, 100);
        let sharp = FiveTermDesc { caustic_photons: 200_000, radius: Some(0.01), k_nearest: 0, ..Default::default() };
        let five = five_term(Some(&sharp), 1, 101);
        let peak = (0..SIZE * SIZE).map(|i| five.group_mean(i % SIZE, i / SIZE, 4).x).fold(0.0, f32::max);
        let region = (0..SIZE * SIZE)
            .map(|i| (i % SIZE, i / SIZE))
            .filter(|&(x, y)| five.group_mean(x, y, 4).x > 0.1 * peak)
            .collect();
        (film, region)
    })
}

/// RMSE against the reference over the caustic region, the mean signed difference, and the region's mean.
fn errors(film: &Film) -> (f64, f64, f64) {
    let (reference, region) = reference();
    let (mut se, mut diff, mut mean) = (0.0, 0.0, 0.0);
    for &(x, y) in region {
        let d = (film.mean(x, y) - reference.mean(x, y)).as_dvec3();
        se += d.length_squared() / 3.0;
        diff += (d.x + d.y + d.z) / 3.0;
        mean += reference.mean(x, y).as_dvec3().element_sum() / 3.0;
    }
    let n = region.len() as f64;
    ((se / n).sqrt(), diff / n, mean / n)
}

#[test]
fn five_terms_with_photon_map_match_the_path_tracer_on_the_caustic() {
    let (reference, region) = reference();
    let params = FiveTermDesc { caustic_photons: 100_000, ..Default::default() };
    let five = five_term(Some(&params), 4, 1);
    let (rmse, diff, mean) = errors(&five);
    // Sampling noise of both images over the region (the photon map's own noise comes on top).
    let noise = (region
        .iter()
        .map(|&(x, y)| {
            (five.variance(x, y) / five.spp as f32 + reference.variance(x, y) / reference.spp as f32).as_dvec3()
        })
        .map(|v| v.element_sum() / 3.0)
        .sum::<f64>()
        / region.len() as f64)
        .sqrt();
    println!(
        "caustic region: {} px, mean {mean:.4}; five-term RMSE {rmse:.4}, mean difference {diff:+.4}, sample noise {noise:.4}",
        region.len()
    );
    assert!(region.len() >= 8, "the caustic covers too few pixels");
    assert!(diff.abs() < 0.03 * mean + 4.0 * noise / (region.len() as f64).sqrt(), "biased caustic");
    assert!(rmse < 0.05 * mean + 2.0 * noise, "RMSE {rmse}");
    // The bound has power: without term 5 the caustic is missing.
    let (rmse_none, diff_none, _) = errors(&five_term(None, 4, 1));
    println!("without term 5: RMSE {rmse_none:.4}, mean difference {diff_none:+.4}");
    assert!(rmse_none > 0.05 * mean + 2.0 * noise);
}

#[test]
fn progressive_error_falls_with_the_passes() {
    // A deliberately large first radius, so the bias of the blurred caustic dominates.
    let prog =
        FiveTermDesc { caustic_photons: 20_000, radius: Some(0.15), k_nearest: 0, alpha: 0.5, ..Default::default() };
    let fixed = FiveTermDesc { alpha: 1.0, ..prog.clone() };
    let e: Vec<f64> = [1, 4, 16].iter().map(|&p| errors(&five_term(Some(&prog), p, 7)).0).collect();
    let e_fixed = errors(&five_term(Some(&fixed), 16, 7)).0;
    println!("progressive RMSE after 1, 4, 16 passes: {e:.4?}; fixed radius after 16: {e_fixed:.4}");
    assert!(e[1] < e[0] && e[2] < e[1], "error does not fall: {e:?}");
    assert!(e[2] < 0.75 * e_fixed, "progressive {} vs fixed {e_fixed}", e[2]);
}
