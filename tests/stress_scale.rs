//! Scale sweep: the Cornell box scaled by 1e-4, 1e3 and 1e5 renders the image of the unscaled box, within
//! noise, on every backend (no fixed epsilon anywhere in ray spawning).

mod common;

use caustic::accel::Backend;
use caustic::film::Film;
use caustic::scene::builtin::cornell_box;
use common::stress::scale;
use common::{backends, image_mean, render_desc, z_test};

const RES: u32 = 24;
const SPP: u32 = 64;

#[test]
fn cornell_box_renders_the_same_at_every_scale() {
    let base = cornell_box(RES, RES, SPP);
    let reference = render_desc(&base, Backend::Brute, SPP, 1);
    let m_ref = image_mean(&reference);
    assert!(m_ref.min_element() > 0.01, "reference is too dark: {m_ref}");
    for backend in backends() {
        for (i, &k) in [1e-4f32, 1.0, 1e3, 1e5].iter().enumerate() {
            let film = render_desc(&scale(&base, k), backend, SPP, 100 + i as u64);
            let z = z_test(&reference, &film, 0.01);
            let m = image_mean(&film);
            println!("{backend} x{k:e}: mean {m} (reference {m_ref}), min p {:.3e}, {} rejected", z.min_p, z.rejected);
            assert_eq!(z.rejected, 0, "{backend} at scale {k}: {z:?}");
            // The image means agree within 4.5 standard errors (from the films' own variance estimates).
            let bound = 4.5 * (mean_variance(&reference) + mean_variance(&film)).map(f32::sqrt);
            assert!(
                (m - m_ref).abs().cmple(bound).all(),
                "{backend} at scale {k}: image mean {m} vs {m_ref} (bound {bound})"
            );
        }
    }
}

/// Variance of a film's image mean: the sum of its pixels' variances of the mean over the pixel count squared.
fn mean_variance(f: &Film) -> glam::Vec3 {
    let mut v = glam::DVec3::ZERO;
    for y in 0..f.height {
        for x in 0..f.width {
            v += f.variance(x, y).as_dvec3() / f.spp as f64;
        }
    }
    (v / ((f.width * f.height) as f64).powi(2)).as_vec3()
}
