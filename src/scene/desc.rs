//! The plain scene description a loader produces and no backend owns.
//!
//! Everything is already in world space (a group's shapes in the group's space) and validated: the render-ready scene is built from it without
//! further checks on user input. Each node keeps the place in the scene file it came from.

use crate::geometry::{Instance, Shape};

use crate::camera::CameraDesc;
use crate::light::AreaEmitterDesc;
use crate::plugin::SourceLoc;

/// One shape with its material.
#[derive(Clone, Debug)]
pub struct ShapeDesc {
    /// Geometry, in world space (in its group's space for a shape of a group).
    pub shape: Shape,
    /// Index into [`SceneDesc::bsdfs`].
    pub bsdf: usize,
    /// Area emitter attached to this shape.
    pub emitter: Option<AreaEmitterDesc>,
    /// For a sphere: normals point inwards (Mitsuba's `flip_normals`, or a mirroring `to_world`).
    /// Always false for meshes and quads, whose orientation is in their winding.
    pub flip_normals: bool,
    /// How its texture coordinates are found (Mitsuba's parameterisation of the shape it stands for).
    pub uv: crate::geometry::UvMap,
    /// Where it was declared.
    pub loc: SourceLoc,
}

/// A shape group (Mitsuba's `shapegroup`): shapes seen only through the instances of the group.
#[derive(Clone, Debug)]
pub struct GroupDesc {
    /// Indices into [`SceneDesc::shapes`] of its shapes, which are in the group's space.
    pub shapes: Vec<usize>,
    /// Where it was declared.
    pub loc: SourceLoc,
}

/// A placement of a shape group (Mitsuba's `instance`).
#[derive(Clone, Debug)]
pub struct InstanceDesc {
    /// The group (an index into [`SceneDesc::groups`]) and its placement.
    pub instance: Instance,
    /// Where it was declared.
    pub loc: SourceLoc,
}

/// A light that is not on a shape (`point`, `spot`, `directional`, `constant`, `envmap`), not yet placed
/// in its scene.
#[derive(Clone, Debug)]
pub struct EmitterDesc {
    /// The light.
    pub light: std::sync::Arc<dyn crate::light::Light>,
    /// Where it was declared.
    pub loc: SourceLoc,
}

impl EmitterDesc {
    /// A light declared nowhere (scenes built in code).
    pub fn new(light: impl crate::light::Light + 'static) -> Self {
        Self { light: std::sync::Arc::new(light), loc: SourceLoc::default() }
    }
}

/// Pixel filter kernel for the photon radiance estimate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum PhotonFilter {
    /// Constant kernel (the report's equation 16).
    #[default]
    Box,
    /// Jensen's cone filter, k = 1.
    Cone,
    /// Epanechnikov kernel.
    Epanechnikov,
}

impl PhotonFilter {
    /// The names the scene file's `photon_filter` and `--photon-filter` take.
    pub const NAMES: [&'static str; 3] = ["box", "cone", "epanechnikov"];

    /// The kernel called `name`.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "box" => Some(Self::Box),
            "cone" => Some(Self::Cone),
            "epanechnikov" => Some(Self::Epanechnikov),
            _ => None,
        }
    }
}

/// Parameters of the five-term integrator (`<integrator type="fiveterm">`).
#[derive(Clone, Debug, PartialEq)]
pub struct FiveTermDesc {
    /// Fixed number of diffuse bounces; `None` uses Russian roulette.
    pub max_bounces: Option<u32>,
    /// Russian roulette: a fixed termination probability at every diffuse vertex (the report's 0.2), or
    /// `None` for roulette on the path throughput from the third diffuse vertex on (pbrt's and Mitsuba's
    /// rule), which spends fewer rays on paths that carry little.
    pub rr_termination: Option<f32>,
    /// Which of the five terms to render (bit `i` is term `i + 1`).
    pub terms: u8,
    /// Shadow rays per diffuse hit.
    pub shadow_rays: u32,
    /// Caustic photons per pass.
    pub caustic_photons: u32,
    /// Initial gather radius; `None` picks one from the scene size.
    pub radius: Option<f32>,
    /// Photons per k-nearest query.
    pub k_nearest: u32,
    /// Progressive radius reduction alpha (Knaus and Zwicker).
    pub alpha: f32,
    /// Density-estimation kernel.
    pub filter: PhotonFilter,
    /// How caustic light reaches the diffuse vertices behind the first.
    pub deep_caustics: DeepCaustics,
}

impl FiveTermDesc {
    /// True when the terms asked for look caustic light up behind the first vertex (terms 3 and 4 with
    /// [`DeepCaustics::Photons`]).
    pub fn deep_lookup(&self) -> bool {
        self.deep_caustics == DeepCaustics::Photons && self.terms & 0b01100 != 0
    }

    /// True when the terms asked for read a photon map: term 5, term 4 (at the first vertex it sees through
    /// specular ones) or, with [`FiveTermDesc::deep_lookup`], term 3.
    pub fn needs_photons(&self) -> bool {
        self.terms & 0b11000 != 0 || self.deep_lookup()
    }
}

/// How the five-term integrator estimates caustic light (`N S+ L`) at the non-delta vertices behind the
/// first, where term 5's gather does not serve.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DeepCaustics {
    /// From a coarse gather over a thinned copy of the photon map (see
    /// [`crate::photon::CausticMap::with_deep`]).
    #[default]
    Photons,
    /// By the specular chain of the vertex's BSDF sample reaching an emitter.
    Traced,
}

impl DeepCaustics {
    /// The names the scene file's `deep_caustics` and `--deep-caustics` take.
    pub const NAMES: [&'static str; 2] = ["photons", "traced"];

    /// The estimator called `name`.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "photons" => Some(Self::Photons),
            "traced" => Some(Self::Traced),
            _ => None,
        }
    }
}

impl Default for FiveTermDesc {
    fn default() -> Self {
        Self {
            max_bounces: None,
            rr_termination: None,
            terms: 0b11111,
            shadow_rays: 1,
            caustic_photons: 200_000,
            radius: None,
            k_nearest: 64,
            alpha: 2.0 / 3.0,
            filter: PhotonFilter::Box,
            deep_caustics: DeepCaustics::Photons,
        }
    }
}

/// The integrator the scene asks for.
#[derive(Clone, Debug, PartialEq)]
pub enum IntegratorDesc {
    /// Mitsuba's `path`: unbiased path tracing with NEE and MIS.
    Path {
        /// Longest path in segments; -1 is unlimited (Mitsuba's meaning).
        max_depth: i32,
        /// Depth at which Russian roulette starts.
        rr_depth: i32,
        /// Emitters hit by camera rays are not seen (Mitsuba's `hide_emitters`).
        hide_emitters: bool,
    },
    /// Mitsuba's `direct`: light from emitters at the first vertex only, by light and BSDF samples weighted
    /// by multiple importance sampling.
    Direct {
        /// Light samples per camera sample.
        emitter_samples: u32,
        /// BSDF samples per camera sample.
        bsdf_samples: u32,
        /// Emitters hit by camera rays are not seen.
        hide_emitters: bool,
    },
    /// The report's five-term split.
    FiveTerm(FiveTermDesc),
}

impl IntegratorDesc {
    /// Mitsuba's `path` with these depths, emitters visible.
    pub fn path(max_depth: i32, rr_depth: i32) -> Self {
        IntegratorDesc::Path { max_depth, rr_depth, hide_emitters: false }
    }
}

impl Default for IntegratorDesc {
    fn default() -> Self {
        IntegratorDesc::path(-1, 5)
    }
}

/// A whole scene as loaded.
#[derive(Clone, Debug)]
pub struct SceneDesc {
    /// Shapes with their materials: those outside groups, and those of the groups.
    pub shapes: Vec<ShapeDesc>,
    /// Shape groups.
    pub groups: Vec<GroupDesc>,
    /// Instances of the groups.
    pub instances: Vec<InstanceDesc>,
    /// BSDFs referenced by the shapes.
    pub bsdfs: Vec<std::sync::Arc<dyn crate::bsdf::Bsdf>>,
    /// The lights that are not on shapes.
    pub emitters: Vec<EmitterDesc>,
    /// The sensor.
    pub camera: CameraDesc,
    /// The integrator.
    pub integrator: IntegratorDesc,
    /// Some plugin reads texture coordinates or the tangent `dp_du` (a texture, an anisotropic roughness):
    /// surface points then carry both (see [`crate::geometry::Geometry::with_uv`]).
    pub with_uv: bool,
}
