//! The record of what a render skipped, for the summary.

use crate::integrator::plugin_of;
use crate::scene::desc::IntegratorDesc;
use crate::scene::render_scene::RenderScene;
use crate::skip::{SkipKind, SkipSet, Skipped};

/// What a render of `scene` with `integrator` skipped, given the skips `no_skip` turned off; `photons` is
/// why the five-term integrator's photon pass was skipped, if it was.
pub fn record(
    scene: &RenderScene,
    integrator: &IntegratorDesc,
    photons: Option<crate::photon::Skip>,
    no_skip: SkipSet,
) -> Vec<Skipped> {
    let mut out = Vec::new();
    if let Some(why) = photons {
        out.push(Skipped::new(SkipKind::PhotonPass, why.reason()));
    }
    let specular = scene.purely_specular_shapes();
    if specular > 0 && !no_skip.contains(SkipKind::SpecularShadowRays) {
        let why = if specular == 1 {
            "1 surface without a diffuse or glossy lobe".into()
        } else {
            format!("{specular} surfaces without a diffuse or glossy lobe")
        };
        out.push(Skipped::new(SkipKind::SpecularShadowRays, why));
    }
    if scene.lights.single().is_some() {
        let why = if scene.lights.lights.len() == 1 { "one light" } else { "one light with power" };
        out.push(Skipped::new(SkipKind::LightSelection, why));
    }
    if scene.accel.user_geometries() == Some(0) {
        out.push(Skipped::new(SkipKind::UserGeometry, "no spheres"));
    }
    out.extend(plugin_of(integrator).skipped(integrator, no_skip));
    out
}
