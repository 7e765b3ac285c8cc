//! The accelerator hints of a render: the ray count it expects, from which the BVH build quality is chosen.

use crate::accel::BuildHints;
use crate::camera::CameraDesc;
use crate::integrator::plugin_of;
use crate::scene::desc::IntegratorDesc;

/// The accelerator hints of a render by `integrator` through `camera` with `spp` samples per pixel
/// (`None`: unknown, a time budget): pixels x spp x a rays-per-sample guess.
pub fn build_hints(camera: &CameraDesc, integrator: &IntegratorDesc, spp: Option<u32>) -> BuildHints {
    let per_sample = plugin_of(integrator).rays_per_sample(integrator);
    let pixels = camera.film.crop.width as u64 * camera.film.crop.height as u64;
    let expected_rays = spp.map(|spp| pixels.saturating_mul(spp as u64).saturating_mul(per_sample));
    BuildHints { expected_rays, ..BuildHints::default() }
}
