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

/// How `scene` picks the light of a shadow ray, and why: `tree (5 lights with power, 4 with bounds)`,
/// `power (one light with power)`, `power (no light with bounds)` or `power (--no-skip light-tree)`.
pub fn light_pick(scene: &RenderScene, no_skip: SkipSet) -> String {
    let lights = &scene.lights;
    let with_power = (0..lights.lights.len()).filter(|&i| lights.pmf(i) > 0.0).count();
    let noun = |n: usize| if n == 1 { "light" } else { "lights" };
    if let Some(tree) = lights.tree() {
        return format!("tree ({with_power} {} with power, {} with bounds)", noun(with_power), tree.len());
    }
    if no_skip.contains(SkipKind::LightTree) {
        return "power (--no-skip light-tree)".into();
    }
    if with_power < crate::light::TREE_MIN_LIGHTS {
        let n = if with_power == 0 { "no".to_string() } else { with_power.to_string() };
        return format!("power ({n} {} with power)", noun(with_power));
    }
    "power (no light with bounds)".into()
}
