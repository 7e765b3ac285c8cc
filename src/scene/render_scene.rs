//! The render-ready scene: built once from a [`SceneDesc`], immutable, shared by all threads.

use super::desc::SceneDesc;
use crate::accel;
use crate::accel::{Accel, AccelError, Backend, BuildHints, BuildQuality};
use crate::bsdf::{Bsdf, Lobes};
use crate::camera::Camera;
use crate::color::Rgb;
use crate::geometry::{Aabb, Geometry, Group, Hit, Ray, Shape, SurfacePoint};
use crate::light::{AreaLight, Light, LightContext, LightSet, SceneSphere};
use crate::skip::{SkipKind, SkipSet};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Per-shape render data (a group's shape has one, shared by all its instances).
#[derive(Clone, Copy, Debug)]
pub struct ShapeInfo {
    /// Index into [`RenderScene::bsdfs`].
    pub bsdf: u32,
    /// Index into the light set when the shape emits.
    pub light: Option<u32>,
    /// Normals point inwards.
    pub flip: bool,
}

/// A scene ready for rendering.
pub struct RenderScene {
    /// The shapes, in world space or in their group's space, with the groups and their instances.
    pub geometry: Geometry,
    /// The intersection backend.
    pub accel: Box<dyn Accel>,
    /// All BSDFs.
    pub bsdfs: Vec<Arc<dyn Bsdf>>,
    /// Per-shape data, indexed like `geometry.shapes`.
    pub shapes: Vec<ShapeInfo>,
    /// The lights.
    pub lights: LightSet,
    /// The camera.
    pub camera: Camera,
    /// Bounds of all shapes.
    pub bounds: Aabb,
    /// Time spent building the accelerator.
    pub accel_build_time: Duration,
    /// Per shape and primitive, the offset Embree's own tests need (see `geometry::foreign_test_error`).
    test_errors: Vec<Vec<f32>>,
}

/// An intersection with everything the integrators need.
#[derive(Clone, Copy, Debug)]
pub struct Intersection {
    /// The raw hit.
    pub hit: Hit,
    /// The rebuilt surface point, with normals flipped for shapes with inward normals.
    pub sp: SurfacePoint,
    /// Per-shape data.
    pub info: ShapeInfo,
}

impl Intersection {
    /// The point as light sampling sees it: position and shading normal.
    pub fn light_context(&self) -> LightContext {
        LightContext::on_surface(self.sp.p, self.sp.ns)
    }
}

impl RenderScene {
    /// Builds the scene with the chosen intersection backend.
    pub fn build(desc: &SceneDesc, backend: Backend) -> Result<Self, AccelError> {
        Self::build_with(desc, backend, &BuildHints::default(), SkipSet::NONE)
    }

    /// Builds the scene with accelerator hints, and with the skips in `no_skip` that concern the scene
    /// (light selection, user geometry, BVH quality, light tree) turned off.
    pub fn build_with(
        desc: &SceneDesc,
        backend: Backend,
        hints: &BuildHints,
        no_skip: SkipSet,
    ) -> Result<Self, AccelError> {
        let geometry = Geometry {
            shapes: desc.shapes.iter().map(|s| s.shape.clone()).collect(),
            groups: desc
                .groups
                .iter()
                .map(|g| Group { shapes: g.shapes.iter().map(|&s| s as u32).collect() })
                .collect(),
            instances: desc.instances.iter().map(|i| i.instance).collect(),
            uv_maps: desc.shapes.iter().map(|s| s.uv).collect(),
            with_uv: desc.with_uv,
        };
        let mut hints = *hints;
        if no_skip.contains(SkipKind::BvhQuality) {
            hints.quality = Some(BuildQuality::Medium);
        }
        hints.force_user_geometry |= no_skip.contains(SkipKind::UserGeometry);
        let start = Instant::now();
        let accel = accel::build_with(backend, &geometry, &hints)?;
        let accel_build_time = start.elapsed();
        let bsdfs = desc.bsdfs.clone();
        let mut lights: Vec<Arc<dyn Light>> = Vec::new();
        let mut shapes = Vec::with_capacity(desc.shapes.len());
        for (i, s) in desc.shapes.iter().enumerate() {
            let light = s.emitter.as_ref().map(|e| {
                lights.push(Arc::new(AreaLight::new(i as u32, &s.shape, e.radiance, s.flip_normals)));
                (lights.len() - 1) as u32
            });
            shapes.push(ShapeInfo { bsdf: s.bsdf as u32, light, flip: s.flip_normals });
        }
        let bounds = geometry.bounds();
        let sphere =
            SceneSphere { centre: bounds.center(), radius: (0.5 * bounds.extent().length()).max(f32::MIN_POSITIVE) };
        lights.extend(desc.emitters.iter().map(|e| e.light.placed(sphere)));
        let lights = LightSet::new(lights);
        let lights = if no_skip.contains(SkipKind::LightSelection) { lights.without_shortcut() } else { lights };
        let lights = if no_skip.contains(SkipKind::LightTree) { lights } else { lights.with_tree_if_many(&geometry) };
        let test_errors = geometry.shapes.iter().map(Shape::foreign_test_errors).collect();
        let camera = Camera::new(&desc.camera);
        Ok(Self { geometry, accel, bsdfs, shapes, lights, camera, bounds, accel_build_time, test_errors })
    }

    /// The closest intersection along `ray` before `t_max`.
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Intersection> {
        let hit = self.accel.intersect(ray, t_max)?;
        Some(self.intersection(ray, &hit))
    }

    /// The intersection an accelerator's `hit` of `ray` stands for, in world space (an instanced hit
    /// too: its shape indexes the per-shape data, its instance places the surface point).
    pub fn intersection(&self, ray: &Ray, hit: &Hit) -> Intersection {
        let hit = *hit;
        let test_err = self.test_errors[hit.shape as usize].get(hit.prim as usize).copied().unwrap_or(0.0);
        let mut sp = self.geometry.surface_point_with(ray, &hit, test_err);
        let info = self.shapes[hit.shape as usize];
        if info.flip {
            sp.ng = -sp.ng;
            sp.ns = -sp.ns;
        }
        Intersection { hit, sp, info }
    }

    /// The BSDF of an intersection.
    pub fn bsdf(&self, its: &Intersection) -> &dyn Bsdf {
        self.bsdfs[its.info.bsdf as usize].as_ref()
    }

    /// Radiance emitted by the intersected surface towards `w` (a unit vector pointing away from it).
    pub fn emitted(&self, its: &Intersection, w: glam::Vec3) -> Rgb {
        match its.info.light {
            Some(l) => self.lights.get(l as usize).emitted(its.sp.ng, w),
            None => Rgb::ZERO,
        }
    }

    /// The lobes of every shape the scene places (top-level shapes, and group shapes once per instance).
    fn placed_lobes(&self) -> impl Iterator<Item = Lobes> + '_ {
        self.geometry.placed().into_iter().map(|p| self.bsdfs[self.shapes[p.shape as usize].bsdf as usize].lobes())
    }

    /// True when some placed shape has a specular lobe (a potential caustic caster).
    pub fn has_specular(&self) -> bool {
        self.placed_lobes().any(|l| l.intersects(Lobes::SPECULAR))
    }

    /// Placed shapes whose BSDF has no non-delta lobe: shadow rays from them could only meet a zero BSDF.
    pub fn purely_specular_shapes(&self) -> usize {
        self.placed_lobes().filter(|l| !l.intersects(Lobes::NON_DELTA)).count()
    }

    /// The brightest emitted radiance or point intensity over the scene's size squared: the film's
    /// fixed-point reference.
    pub fn radiance_scale(&self) -> f32 {
        let diag = self.bounds.extent().length().max(f32::MIN_POSITIVE);
        self.lights.lights.iter().map(|l| l.radiance_scale(diag)).filter(|v| v.is_finite()).fold(0.0f32, f32::max)
    }
}
