//! The accelerator hints of a render: the ray count it expects, from which the BVH build quality is chosen.

use crate::accel::BuildHints;
use crate::camera::CameraDesc;
use crate::scene::desc::IntegratorDesc;

/// Rays per five-term sample, a guess for the BVH choice: `scenes/cornell.xml` traces 4.4 with all terms.
pub const FIVETERM_RAYS_PER_SAMPLE: u64 = 5;

/// Rays per path-tracer sample, a guess for the BVH choice: about three segments of a closest-hit and a
/// shadow ray each.
pub const PATH_RAYS_PER_SAMPLE: u64 = 6;

/// The accelerator hints of a render by `integrator` through `camera` with `spp` samples per pixel
/// (`None`: unknown, a time budget): pixels x spp x a rays-per-sample guess.
pub fn build_hints(camera: &CameraDesc, integrator: &IntegratorDesc, spp: Option<u32>) -> BuildHints {
    let per_sample = match integrator {
        IntegratorDesc::FiveTerm(_) => FIVETERM_RAYS_PER_SAMPLE,
        // The camera ray, a shadow ray per light sample and a ray per BSDF sample.
        IntegratorDesc::Direct { emitter_samples, bsdf_samples, .. } => 1 + (*emitter_samples + *bsdf_samples) as u64,
        IntegratorDesc::Path { .. } => PATH_RAYS_PER_SAMPLE,
    };
    let pixels = camera.film.crop.width as u64 * camera.film.crop.height as u64;
    let expected_rays = spp.map(|spp| pixels.saturating_mul(spp as u64).saturating_mul(per_sample));
    BuildHints { expected_rays, ..BuildHints::default() }
}
