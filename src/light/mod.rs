//! Light sources behind one trait, one file per Mitsuba emitter plugin, chosen in proportion to their
//! power or, in scenes with many, by a light tree from the receiving point ([`LightSet::pick_at`]).
//!
//! A light answers the four questions the integrators ask (pbrt-v4's `Light` interface, Mitsuba 3's
//! `Emitter`): light arriving at a point from a sampled direction ([`Light::sample_li`]) and the density of
//! that choice ([`Light::pdf_li`]); the radiance a ray finds on it ([`Light::emitted`] on a surface,
//! [`Light::radiance_at_infinity`] when it leaves the scene); where its photons start
//! ([`Light::sample_emission`], [`Light::aim`]); and its power. Adding an emitter is its own file plus its
//! `mod` line and its row in `PLUGINS`.

pub(crate) mod area;
mod area_sampler;
mod bounds;
mod cone;
mod constant;
mod directional;
mod emit;
mod envmap;
mod point;
mod set;
mod sphere_cone;
mod spherical;
mod spherical_piece;
mod spherical_rect;
mod spherical_tri;
mod spot;
mod tree;

pub use area::{AreaEmitterDesc, AreaLight};
pub use area_sampler::{AreaSample, AreaSampler};
pub use bounds::LightBounds;
pub use cone::DirectionCone;
pub use constant::Constant;
pub use directional::Directional;
pub use emit::{Aim, EmissionSample};
pub use envmap::{EnvMap, EnvTable};
pub use point::PointLight;
pub use set::{LightSet, TREE_MIN_LIGHTS};
pub use sphere_cone::{ConeSample, SphereCone};
pub use spherical::{in_spherical_range, triangle_solid_angle, MAX_SPHERICAL_SOLID_ANGLE, MIN_SPHERICAL_SOLID_ANGLE};
pub use spherical_rect::{SphericalRect, RECT_SKEW_TOLERANCE};
pub use spherical_tri::{
    invert_spherical_triangle_sample, sample_spherical_triangle, sample_spherical_triangle_unbounded,
    spherical_triangle_area, spherical_triangle_corners,
};
pub use spot::{Spot, SpotLight};
pub use tree::LightTree;

use crate::color::Rgb;
use crate::geometry::{Geometry, Shape, SurfacePoint};
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{Vec2, Vec3};
use std::fmt::Debug;
use std::sync::Arc;

/// The bounding sphere of a scene, which lights at infinity need to place their photons
/// (Mitsuba 3's `Emitter::set_scene`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneSphere {
    /// Centre.
    pub centre: Vec3,
    /// Radius, positive.
    pub radius: f32,
}

impl Default for SceneSphere {
    fn default() -> Self {
        Self { centre: Vec3::ZERO, radius: 1.0 }
    }
}

/// The point a light is sampled from (pbrt-v4's `LightSampleContext`): its position and, on a surface, its
/// unit shading normal, which samplers may use to favour directions the surface's cosine weights more.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LightContext {
    /// Position.
    pub p: Vec3,
    /// Unit shading normal; zero away from surfaces.
    pub n: Vec3,
}

impl LightContext {
    /// A point on a surface with unit shading normal `n`.
    pub fn on_surface(p: Vec3, n: Vec3) -> Self {
        Self { p, n }
    }

    /// A point away from surfaces.
    pub fn at(p: Vec3) -> Self {
        Self { p, n: Vec3::ZERO }
    }
}

/// Where a sampled light path must arrive for a light sample to count.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShadowTarget {
    /// A point: on a surface (with its rounding-error bound and normal), or exact (`n` zero).
    Point {
        /// Position.
        p: Vec3,
        /// Rounding-error bound of `p`.
        p_err: Vec3,
        /// Unit normal at `p`; zero for points not on a surface.
        n: Vec3,
    },
    /// Infinitely far away along the sampled direction.
    Infinity,
}

/// Light arriving at a point from one sampled direction.
#[derive(Clone, Copy, Debug)]
pub struct LiSample {
    /// Unit direction towards the light, world space.
    pub wi: Vec3,
    /// Incident radiance; for delta lights the irradiance on a surface facing them (`I / d^2`, `E`).
    pub li: Rgb,
    /// Solid-angle density of `wi`, the choice of the light excluded (1 for delta lights).
    pub pdf: f32,
    /// True for lights that no ray can hit (point, spot, directional).
    pub delta: bool,
    /// Where the shadow ray ends.
    pub target: ShadowTarget,
}

/// A point chosen on a light.
#[derive(Clone, Copy, Debug)]
pub struct LightPoint {
    /// Position.
    pub p: Vec3,
    /// Rounding-error bound of `p`.
    pub p_err: Vec3,
    /// Unit normal of the emitting side (the travel direction of a distant light); zero for point lights.
    pub n: Vec3,
    /// True on a surface, so that rays leaving it are offset past its rounding error.
    pub on_surface: bool,
    /// Radiance leaving an area light on its front side, the (on-axis) intensity of a point light, or the
    /// irradiance of a distant light.
    pub emission: Rgb,
    /// Area-measure density of `p` (1 for point lights, which are Dirac; over its disk for a distant light).
    pub pdf_area: f32,
}

/// A light source.
pub trait Light: Send + Sync + Debug {
    /// The Mitsuba plugin it reads as (`area`, `point`, `spot`, `directional`, `constant`, `envmap`).
    fn plugin(&self) -> &'static str;

    /// Emitted flux in watts (for lights at infinity: what crosses the disk covering the scene).
    fn power(&self) -> Rgb;

    /// True for a light surrounding the scene that rays leaving it see (`constant`, `envmap`).
    fn is_environment(&self) -> bool {
        false
    }

    /// The light as placed in a scene bounded by `sphere` (Mitsuba's `set_scene`): lights at infinity
    /// size the disk their photons leave from it.
    fn placed(&self, sphere: SceneSphere) -> Arc<dyn Light>;

    /// The light of the scene scaled by `k` about the origin, giving the same irradiance where the scaled
    /// scene puts its points (stress tests of scale invariance).
    fn scaled(&self, k: f32) -> Arc<dyn Light>;

    /// Light arriving at `p` from a direction chosen with `u_pick` and `u`; `None` when none can.
    fn sample_li(&self, geometry: &Geometry, ctx: &LightContext, u_pick: f32, u: Vec2) -> Option<LiSample>;

    /// Solid-angle density with which [`Light::sample_li`] at `ctx` chooses the unit direction `wi`, which
    /// meets the light at `hit` (a point on an area light) or at infinity (`None`); 0 for delta lights.
    fn pdf_li(&self, geometry: &Geometry, ctx: &LightContext, hit: Option<&SurfacePoint>, wi: Vec3) -> f32;

    /// Radiance leaving a point of an area light with geometric normal `ng` towards the unit direction `w`.
    fn emitted(&self, ng: Vec3, w: Vec3) -> Rgb {
        let _ = (ng, w);
        Rgb::ZERO
    }

    /// Radiance that a ray travelling along the unit direction `d` finds when it leaves the scene.
    fn radiance_at_infinity(&self, d: Vec3) -> Rgb {
        let _ = d;
        Rgb::ZERO
    }

    /// An emitted photon: a point and a direction leaving it, from three uniform numbers.
    fn sample_emission(&self, geometry: &Geometry, u_pick: f32, u_pos: Vec2, u_dir: Vec2) -> EmissionSample;

    /// Where photons aimed at the caustic casters start (see `photon::emit`).
    fn aim(&self, geometry: &Geometry, u_pick: f32, u: Vec2) -> Aim;

    /// Radiance times the cosine at the emitter (area lights) or intensity (point lights) leaving `point`,
    /// from [`Light::aim`], along the unit direction `d`.
    fn emitted_toward(&self, point: &LightPoint, d: Vec3) -> Rgb;

    /// The brightest radiance this light puts on the film, with `diagonal` the scene's size (the film's
    /// fixed-point reference).
    fn radiance_scale(&self, diagonal: f32) -> f32;

    /// Where and how it emits, for the light tree; `None` for lights at infinity, which are sampled apart
    /// (pbrt-v4's `Light::Bounds`).
    fn bounds(&self, geometry: &Geometry) -> Option<LightBounds> {
        let _ = geometry;
        None
    }
}

/// Reads one `<emitter>` of a plugin: the light, not yet placed in its scene.
pub(crate) type BuildFn = fn(&Props) -> Result<Arc<dyn Light>>;

/// The emitter plugins, by Mitsuba name (`area` is read inside shapes, by [`AreaLight`]).
pub(crate) const PLUGINS: &[(&str, BuildFn)] = &[
    ("point", point::build),
    ("spot", spot::build),
    ("directional", directional::build),
    ("constant", constant::build),
    ("envmap", envmap::build),
];

/// True when `shape` can carry an area light.
pub fn can_emit(shape: &Shape) -> bool {
    AreaSampler::new(shape).area() > 0.0
}
