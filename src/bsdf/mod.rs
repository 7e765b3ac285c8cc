//! Scattering functions with lobe masks.
//!
//! Conventions (pbrt's): `wo` points to the viewer, `wi` to the light or the sampled direction, both in
//! the local shading frame where `z` is the normal. [`Bsdf::eval`] returns `f` without the cosine;
//! [`Bsdf::sample`] returns the weight `f |cos theta_i| / pdf`, so Dirac lobes are never evaluated.
//! A [`Lobes`] mask restricts every query to some lobes: that is how the five terms of the report's
//! equation 12 stay disjoint and sum to the whole.
//!
//! Reflective BSDFs are one-sided like Mitsuba's (black when `wo.z <= 0` or `wi.z <= 0`); [`TwoSided`] mirrors
//! the back face onto the front. [`Dielectric`] and [`RoughDielectric`] are two-sided by nature, `wo.z < 0` being their interior side.
//! [`Bsdf::pdf`] and [`BsdfSample::pdf`] include the probability of selecting the lobe or component.
//!
//! Every query names the [`ShadingPoint`] it is made at: a parameter that Mitsuba lets be a texture is a
//! [`Textured`] value here, evaluated at the point's texture coordinates (a constant costs one branch).

use crate::color::Rgb;
use crate::plugin::Result;
use crate::plugin::{Obj, Props};
pub use crate::texture::Textured;
use glam::{Vec2, Vec3};
use std::ops::BitOr;
use std::sync::Arc;

mod blend;
mod bumpmap;
mod conductor;
mod conductor_data;
mod dielectric;
pub mod fresnel;
mod lambertian;
mod mask;
pub mod microfacet;
mod normalmap;
mod null;
mod oren_nayar;
pub mod perturbed;
mod plastic;
mod roughconductor;
mod roughdielectric;
mod roughplastic;
mod thin_dielectric;
mod twosided;

pub use blend::Blend;
pub use bumpmap::BumpMap;
pub use conductor::{reflect, ComplexIor, Conductor, ConductorIor};
pub use dielectric::{refract, Dielectric, FresnelModel};
pub use lambertian::Lambertian;
pub use microfacet::{Microfacet, MicrofacetType, Roughness};
pub use normalmap::NormalMap;
pub use null::Null;
pub use oren_nayar::OrenNayar;
pub use perturbed::Perturbed;
pub use plastic::Plastic;
pub use roughconductor::RoughConductor;
pub use roughdielectric::RoughDielectric;
pub use roughplastic::RoughPlastic;
pub use thin_dielectric::ThinDielectric;
pub use twosided::TwoSided;

/// A set of lobes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Hash)]
pub struct Lobes(pub u8);

impl Lobes {
    /// No lobe.
    pub const NONE: Lobes = Lobes(0);
    /// Diffuse reflection (Lambertian, Oren-Nayar).
    pub const DIFFUSE: Lobes = Lobes(1);
    /// Perfect specular reflection.
    pub const SPECULAR_REFLECTION: Lobes = Lobes(2);
    /// Perfect specular transmission.
    pub const SPECULAR_TRANSMISSION: Lobes = Lobes(4);
    /// Both Dirac lobes.
    pub const SPECULAR: Lobes = Lobes(6);
    /// Glossy (non-delta, directional) reflection: microfacet models (`roughconductor`, `roughdielectric`,
    /// `roughplastic`).
    pub const GLOSSY_REFLECTION: Lobes = Lobes(8);
    /// Glossy transmission (a rough dielectric's refraction).
    pub const GLOSSY_TRANSMISSION: Lobes = Lobes(16);
    /// Both glossy lobes.
    pub const GLOSSY: Lobes = Lobes(24);
    /// Every lobe with a density (diffuse and glossy): what light sampling, indirect sampling and the photon
    /// gather reach; the rest ([`Lobes::SPECULAR`]) are Dirac lobes.
    pub const NON_DELTA: Lobes = Lobes(25);
    /// Every lobe.
    pub const ALL: Lobes = Lobes(31);

    /// True when the two sets share a lobe.
    pub fn intersects(self, o: Lobes) -> bool {
        self.0 & o.0 != 0
    }

    /// True when every lobe of `o` is in `self`.
    pub fn contains(self, o: Lobes) -> bool {
        self.0 & o.0 == o.0
    }

    /// Lobes in both sets.
    pub fn and(self, o: Lobes) -> Lobes {
        Lobes(self.0 & o.0)
    }

    /// True for the empty set.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }
}

impl BitOr for Lobes {
    type Output = Lobes;
    fn bitor(self, o: Lobes) -> Lobes {
        Lobes(self.0 | o.0)
    }
}

/// What is carried along a path: radiance from the camera, importance (photons) from the lights.
///
/// Refraction scales radiance by `1 / eta^2` but leaves importance alone (Veach's thesis, section 5.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Transport {
    /// Camera paths.
    Radiance,
    /// Light paths (photons).
    Importance,
}

/// A sampled direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BsdfSample {
    /// Sampled direction, local frame.
    pub wi: Vec3,
    /// `f |cos theta_i| / pdf` for the masked BSDF, including the lobe selection probability.
    pub weight: Rgb,
    /// Solid-angle pdf of `wi` (for Dirac lobes: the discrete probability of choosing that lobe).
    pub pdf: f32,
    /// The single lobe that was sampled.
    pub lobe: Lobes,
    /// The index of refraction on `wi`'s side over `wo`'s (1 unless the sample refracted), Mitsuba's
    /// `BSDFSample3f::eta`: radiance crossing into a denser medium is scaled by `1 / eta^2`.
    pub eta: f32,
}

/// Where on a surface a BSDF is queried: what its textured parameters and the frame-perturbing adapters
/// (`normalmap`, `bumpmap`) read besides the two directions (the part of Mitsuba's
/// `SurfaceInteraction3f` its BSDFs use). The vectors are in the local shading frame, like `wo` and `wi`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShadingPoint {
    /// Texture coordinates ([`crate::geometry::SurfacePoint::uv`]).
    pub uv: Vec2,
    /// `dp_du`, not normalised; zero where the scene computes no tangents.
    pub dp_du: Vec3,
    /// `dp_dv`, not normalised; zero where `dp_du` is.
    pub dp_dv: Vec3,
    /// The geometric normal (Mitsuba's `si.n`); zero where `dp_du` is.
    pub ng: Vec3,
}

impl ShadingPoint {
    /// Texture coordinates `(0, 0)`: where an untextured BSDF is queried outside a scene (tests, tables).
    pub const ZERO: Self = Self { uv: Vec2::ZERO, dp_du: Vec3::ZERO, dp_dv: Vec3::ZERO, ng: Vec3::ZERO };

    /// The shading point of a surface hit whose shading frame is `frame` ([`SurfacePoint::frame`]).
    ///
    /// [`SurfacePoint::frame`]: crate::geometry::SurfacePoint::frame
    #[inline]
    pub fn at(sp: &crate::geometry::SurfacePoint, frame: &crate::geometry::Frame) -> Self {
        if sp.dpdu == Vec3::ZERO {
            return Self { uv: sp.uv, ..Self::ZERO };
        }
        Self { uv: sp.uv, dp_du: frame.to_local(sp.dpdu), dp_dv: frame.to_local(sp.dpdv), ng: frame.to_local(sp.ng) }
    }

    /// A point with texture coordinates `uv` and no tangents.
    pub fn with_uv(uv: Vec2) -> Self {
        Self { uv, ..Self::ZERO }
    }
}

/// A BSDF: immutable, shared by all threads.
pub trait Bsdf: std::any::Any + Send + Sync + std::fmt::Debug {
    /// The lobes this BSDF has.
    fn lobes(&self) -> Lobes;
    /// `f(wo, wi)` of the non-delta lobes in `mask`, without the cosine.
    fn eval(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb;
    /// Solid-angle pdf with which [`Bsdf::sample`] with the same mask returns `wi` (non-delta lobes only).
    fn pdf(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> f32;
    /// Samples `wi` from the lobes in `mask`; `u_lobe` picks a lobe, `u` the direction.
    fn sample(
        &self,
        at: &ShadingPoint,
        wo: Vec3,
        u_lobe: f32,
        u: Vec2,
        mask: Lobes,
        mode: Transport,
    ) -> Option<BsdfSample>;
    /// The non-delta lobes' `f(wo, wi)` when it is one value for every `wi` on `wo`'s side of the surface
    /// and zero on the other (Lambertian), so that sums over many `wi` (a photon gather) evaluate it once;
    /// `None` when it varies with `wi` (glossy lobes always do).
    fn diffuse_constant(&self, _at: &ShadingPoint, _wo: Vec3) -> Option<Rgb> {
        None
    }
}

/// Builds a BSDF nested in the one being read (`blendbsdf`, `twosided`).
pub(crate) type Nested<'n, 'a, 'i> = dyn FnMut(Obj<'a, 'i>) -> Result<Arc<dyn Bsdf>> + 'n;

/// The one nested BSDF of an adapter (`mask`, `normalmap`, `bumpmap`), built through the loader.
pub(crate) fn one_nested<'a, 'i>(p: &Props<'_, 'a, 'i>, nested: &mut Nested<'_, 'a, 'i>) -> Result<Arc<dyn Bsdf>> {
    let inner = p.objects("bsdf");
    let [one] = inner.as_slice() else {
        return Err(p.ctx.err(p.node, format!("{} needs exactly one nested BSDF, found {}", p.ty, inner.len())));
    };
    nested(*one)
}

/// Reads one `<bsdf>` of a plugin, its nested BSDFs through the loader.
pub(crate) type BuildFn =
    for<'p, 'c, 'a, 'i, 'n> fn(&'p Props<'c, 'a, 'i>, &mut Nested<'n, 'a, 'i>) -> Result<Arc<dyn Bsdf>>;

/// The BSDF plugins, by Mitsuba name.
pub(crate) const PLUGINS: &[(&str, BuildFn)] = &[
    ("diffuse", lambertian::build),
    ("roughdiffuse", oren_nayar::build),
    ("conductor", conductor::build),
    ("roughconductor", roughconductor::build),
    ("dielectric", dielectric::build),
    ("roughdielectric", roughdielectric::build),
    ("thindielectric", thin_dielectric::build),
    ("plastic", plastic::build),
    ("roughplastic", roughplastic::build),
    ("blendbsdf", blend::build),
    ("twosided", twosided::build),
    ("mask", mask::build),
    ("null", null::build),
    ("normalmap", normalmap::build),
    ("bumpmap", bumpmap::build),
];

/// Reflectances and tints lie in `[0, 1]`.
pub(crate) fn unit(c: f32) -> bool {
    (0.0..=1.0).contains(&c)
}
