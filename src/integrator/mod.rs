//! Integrator plugins: Mitsuba's `path` (which also reads `volpath` and `volpathmis`), `direct` and
//! `moment`, and the project's own `fiveterm`, one file (or folder) each, registered in `PLUGINS`.
//!
//! Each plugin owns its parameters (an [`crate::scene::desc::IntegratorParams`] type that [`IntegratorDesc`] carries), their
//! defaults and checks, which the scene file and the command line's overrides both go through
//! ([`params`]), and the render of a built scene with them ([`IntegratorPlugin::render`]). The
//! estimators themselves are written against [`crate::render::integrator::Integrator`], the interface the
//! sample loop drives. Adding an integrator is its file plus its row in `PLUGINS`.

mod direct;
mod fiveterm;
mod moment;
mod nee;
pub mod params;
mod path;

pub use crate::render::integrator::{Integrator, Shading, ShadowRay, Walker, ROLE_MAIN};
pub use direct::DirectLighting;
pub use fiveterm::{DeepCaustics, FiveTerm, FiveTermDesc, FiveTermState};
pub use nee::{found_emission, light_pdf, sample_light, LightSample};
pub use params::Overrides;
pub use path::{PathParams, PathState, PathTracer};

use crate::film::Film;
use crate::photon::{CausticTotals, Skip};
use crate::plugin::{Obj, Props, Result};
use crate::render::{Progress, RenderOptions, RenderStats};
use crate::scene::desc::{IntegratorDesc, IntegratorParams};
use crate::scene::render_scene::RenderScene;
use crate::skip::{SkipSet, Skipped};

/// Reads an integrator nested in the element being read (for `moment`), through the loader.
pub(crate) type Nested<'n, 'a, 'i> = dyn FnMut(Obj<'a, 'i>) -> Result<IntegratorDesc> + 'n;

/// Reads one `<integrator>` element.
pub(crate) type ReadFn =
    for<'p, 'c, 'a, 'i, 'n> fn(&'p Props<'c, 'a, 'i>, &mut Nested<'n, 'a, 'i>) -> Result<IntegratorDesc>;

/// What renders with an integrator's parameters: one per plugin whose parameters a scene can carry.
pub trait IntegratorPlugin: Sync {
    /// The command line's overrides applied to `desc` (this plugin's parameters), checked as the scene
    /// file's values are; a message naming the flag when one is refused or does not apply.
    fn apply(&self, desc: &mut IntegratorDesc, overrides: &Overrides) -> std::result::Result<(), String>;

    /// Rays a sample traces, a guess for the BVH build quality.
    fn rays_per_sample(&self, desc: &IntegratorDesc) -> u64;

    /// The terms an output image has layers for (bit `i`: term `i + 1`); 0 for one RGB image.
    fn terms(&self, _desc: &IntegratorDesc) -> u8 {
        0
    }

    /// Whether the integrator traces photons (the summary says so otherwise).
    fn uses_photons(&self) -> bool {
        false
    }

    /// Work its parameters leave out, for the summary (given the skips `no_skip` turned off).
    fn skipped(&self, _desc: &IntegratorDesc, _no_skip: SkipSet) -> Option<Skipped> {
        None
    }

    /// Renders `job` with the parameters `desc`.
    fn render(&self, desc: &IntegratorDesc, job: &RenderJob) -> Rendering;
}

/// One row of [`PLUGINS`]: how the element is read and, unless the plugin stands for another one (as
/// `moment` for its nested integrator), what renders with what it reads.
#[derive(Clone, Copy)]
pub(crate) struct Plugin {
    /// Reads the element.
    pub read: ReadFn,
    /// Renders with the parameters read.
    pub renderer: Option<&'static dyn IntegratorPlugin>,
}

/// The integrator plugins, by Mitsuba name.
pub(crate) const PLUGINS: &[(&str, Plugin)] = &[
    ("path", Plugin { read: path::read, renderer: Some(&path::PLUGIN) }),
    // Mitsuba's volumetric path tracers are `path` in a scene without media (caustic refuses `<medium>`).
    ("volpath", Plugin { read: path::read, renderer: None }),
    ("volpathmis", Plugin { read: path::read, renderer: None }),
    ("direct", Plugin { read: direct::read, renderer: Some(&direct::PLUGIN) }),
    ("moment", Plugin { read: moment::read, renderer: None }),
    ("fiveterm", Plugin { read: fiveterm::read, renderer: Some(&fiveterm::PLUGIN) }),
];

/// The parameters `desc` carries, which the plugin of `T` renders: the registry pairs a plugin with its
/// parameters by name, so another type here is a wrong row in [`PLUGINS`], not bad input.
pub(crate) fn params<T: IntegratorParams>(desc: &IntegratorDesc) -> &T {
    desc.get().unwrap_or_else(|| panic!("the {} plugin renders its own parameters", T::PLUGIN))
}

/// [`params`], to change.
pub(crate) fn params_mut<T: IntegratorParams>(desc: &mut IntegratorDesc) -> &mut T {
    desc.get_mut().unwrap_or_else(|| panic!("the {} plugin renders its own parameters", T::PLUGIN))
}

/// What renders with `desc`.
pub fn plugin_of(desc: &IntegratorDesc) -> &'static dyn IntegratorPlugin {
    PLUGINS
        .iter()
        .find(|(name, _)| *name == desc.plugin())
        .and_then(|(_, p)| p.renderer)
        .expect("every IntegratorParams::PLUGIN names a row of PLUGINS with a renderer")
}

/// A built scene to render, and how.
pub struct RenderJob<'a> {
    /// The scene.
    pub scene: &'a RenderScene,
    /// The sample loop's options.
    pub opts: &'a RenderOptions,
    /// Progress in pixel-samples.
    pub progress: Option<Progress<'a>>,
    /// Skips turned off.
    pub no_skip: SkipSet,
    /// The sampler seed (the photon passes draw from it too).
    pub seed: u64,
}

/// What an integrator's render gives back.
pub struct Rendering {
    /// The image.
    pub film: Film,
    /// The sample loop's counters and time (photon passes inside the loop excluded).
    pub stats: RenderStats,
    /// Photon work over all passes.
    pub photons: CausticTotals,
    /// Why no photon pass ran, when the integrator traces photons and none did.
    pub photon_skip: Option<Skip>,
}

impl Rendering {
    /// A render without photons.
    pub fn without_photons((film, stats): (Film, RenderStats)) -> Self {
        Self { film, stats, photons: CausticTotals::default(), photon_skip: None }
    }
}
