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

/// How `scene` picks the light of a shadow ray, and why: `tree (300 lights with bounds, at least 16)`,
/// `power (2 lights with bounds, fewer than 16)`, or `power (--no-skip light-tree)`.
pub fn light_pick(scene: &RenderScene, no_skip: SkipSet) -> String {
    let min = crate::light::TREE_MIN_LIGHTS;
    if let Some(tree) = scene.lights.tree() {
        return format!("tree ({} lights with bounds, at least {min})", tree.len());
    }
    if no_skip.contains(SkipKind::LightTree) {
        return "power (--no-skip light-tree)".into();
    }
    let bounded = (0..scene.lights.lights.len())
        .filter(|&i| scene.lights.pmf(i) > 0.0 && scene.lights.get(i).bounds(&scene.geometry).is_some())
        .count();
    let noun = if bounded == 1 { "light" } else { "lights" };
    format!("power ({bounded} {noun} with bounds, fewer than {min})")
}
