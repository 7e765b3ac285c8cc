//! The Embree backend: a safe wrapper over `embree-sys`.
//!
//! A [`Device`] owns the Embree device and its error callback; an editable [`Scene`] is consumed by
//! [`Scene::commit`] into a [`CommittedScene`], the only type that answers queries. Geometry ID is the
//! shape's index in [`Geometry::shapes`], so hits mean the same as in every other backend: meshes are
//! triangle geometry, quads quad geometry (whose u, v are the parallelogram coordinates), spheres user
//! geometry calling the shared analytic test. A scene without spheres has no user geometry.
//!
//! Each shape group is a scene of its own (its shapes keep their shape indices as geometry IDs), and each
//! instance an `RTC_GEOMETRY_TYPE_INSTANCE` geometry of the top scene with ID `shapes.len() + index`;
//! Embree carries the ray into the group's space without renormalising it, so `t` is the world ray's, and
//! the sphere callbacks and mesh filters get the ray in the group's space.

mod device;
mod empty;
mod filter;
mod packet;
mod query;
mod scene;
mod sphere;
mod sys;

pub use device::Device;
pub use scene::{CommittedScene, Scene};

use super::{Accel, AccelError, BuildHints, BuildQuality, RayQuery};
use crate::geometry::{Aabb, Geometry, Hit, Ray, Shape, CONDITION_LIMIT};
use glam::Vec3;
use std::sync::Arc;

/// The Embree accelerator over one [`Geometry`].
pub struct EmbreeAccel {
    scene: CommittedScene,
}

impl EmbreeAccel {
    /// Builds Embree's BVH over `geometry` with Embree's default build quality, medium.
    pub fn new(geometry: &Geometry) -> Result<Self, AccelError> {
        Self::with_hints(geometry, &BuildHints::default())
    }

    /// Builds Embree's BVH over `geometry` with the build quality `hints` choose for its primitive count;
    /// meshes with a triangle conditioned worse than [`CONDITION_LIMIT`] get the exact filter.
    pub fn with_hints(geometry: &Geometry, hints: &BuildHints) -> Result<Self, AccelError> {
        Self::build(geometry, hints, true)
    }

    /// Builds the BVH with Embree's own triangle test and no filter on any mesh: the raw rate that
    /// `caustic bench-rays` reports beside the renderer's.
    pub fn unfiltered(geometry: &Geometry, hints: &BuildHints) -> Result<Self, AccelError> {
        Self::build(geometry, hints, false)
    }

    fn build(geometry: &Geometry, hints: &BuildHints, filtered: bool) -> Result<Self, AccelError> {
        let device = Device::new()?;
        let quality = hints.quality_for(geometry.prim_count() as u64);
        let id_of = |i: usize| {
            u32::try_from(i)
                .ok()
                .filter(|&id| id != sys::RTC_INVALID_GEOMETRY_ID)
                .ok_or_else(|| AccelError::Embree(format!("too many shapes and instances ({i})")))
        };
        let attach = |scene: &mut Scene, i: u32| match &geometry.shapes[i as usize] {
            Shape::Mesh(m) if filtered && m.worst_condition() > CONDITION_LIMIT => scene.attach_mesh(i, m),
            Shape::Mesh(m) => scene.attach_mesh_unfiltered(i, m),
            Shape::Sphere(s) => scene.attach_sphere(i, *s),
            Shape::Quad(q) => scene.attach_quad(i, q),
        };
        id_of(geometry.shapes.len() + geometry.instances.len())?;
        let mut groups = Vec::with_capacity(geometry.groups.len());
        for g in &geometry.groups {
            let mut scene = Scene::new(&device)?;
            scene.set_build_quality(quality)?;
            for &i in &g.shapes {
                attach(&mut scene, i)?;
            }
            groups.push(Arc::new(scene.commit()?));
        }
        let mut scene = Scene::new(&device)?;
        scene.set_build_quality(quality)?;
        for i in geometry.top_level() {
            attach(&mut scene, i)?;
        }
        for (k, inst) in geometry.instances.iter().enumerate() {
            let Some(group) = groups.get(inst.group as usize) else {
                return Err(AccelError::Embree(format!("instance {k} of unknown group {}", inst.group)));
            };
            scene.attach_instance(id_of(geometry.shapes.len() + k)?, group, &inst.to_world)?;
        }
        let has_sphere = geometry.shapes.iter().any(|s| matches!(s, Shape::Sphere(_)));
        if hints.force_user_geometry && !has_sphere {
            let b = geometry.bounds();
            let b = if b.min.cmple(b.max).all() && b.min.is_finite() && b.max.is_finite() {
                b
            } else {
                Aabb::new(Vec3::NEG_ONE, Vec3::ONE)
            };
            scene.attach_empty_user(id_of(geometry.shapes.len() + geometry.instances.len())?, b)?;
        }
        Ok(Self { scene: scene.commit()? })
    }

    /// The build quality the BVH was built with.
    pub fn build_quality(&self) -> BuildQuality {
        self.scene.build_quality()
    }

    /// User geometries attached: one per sphere, plus the empty one `force_user_geometry` may add.
    pub fn user_geometries(&self) -> usize {
        self.scene.user_geometries()
    }
}

impl Accel for EmbreeAccel {
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Hit> {
        self.scene.intersect(ray, t_max)
    }

    fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        self.scene.occluded(ray, t_max)
    }

    fn packet_width(&self) -> usize {
        self.scene.packet_width()
    }

    fn intersect_packet(&self, queries: &[RayQuery], hits: &mut [Option<Hit>]) {
        self.scene.intersect_packet(queries, hits)
    }

    fn occluded_packet(&self, queries: &[RayQuery], occluded: &mut [bool]) {
        self.scene.occluded_packet(queries, occluded)
    }

    fn name(&self) -> &'static str {
        super::Backend::Embree.name()
    }

    fn build_quality(&self) -> Option<BuildQuality> {
        Some(self.scene.build_quality())
    }

    fn user_geometries(&self) -> Option<usize> {
        Some(self.scene.user_geometries())
    }
}
