//! The Embree backend: a safe wrapper over `embree-sys`.
//!
//! A [`Device`] owns the Embree device and its error callback; an editable [`Scene`] is consumed by
//! [`Scene::commit`] into a [`CommittedScene`], the only type that answers queries. Geometry ID is the
//! shape's index in [`Geometry::shapes`], so hits mean the same as in every other backend: meshes are
//! triangle geometry, quads quad geometry (whose u, v are the parallelogram coordinates), spheres user
//! geometry calling the shared analytic test.

mod device;
mod filter;
mod query;
mod scene;
mod sphere;

pub use device::Device;
pub use scene::{CommittedScene, Scene};

use super::{Accel, AccelError};
use crate::geometry::{Geometry, Hit, Ray, Shape};

/// The Embree accelerator over one [`Geometry`].
pub struct EmbreeAccel {
    scene: CommittedScene,
}

impl EmbreeAccel {
    /// Builds Embree's BVH over `geometry`.
    pub fn new(geometry: &Geometry) -> Result<Self, AccelError> {
        Self::build(geometry, true)
    }

    /// Builds the BVH with Embree's own triangle test and no filter: the raw single-ray rate that
    /// `caustic bench-rays` reports beside the renderer's.
    pub fn unfiltered(geometry: &Geometry) -> Result<Self, AccelError> {
        Self::build(geometry, false)
    }

    fn build(geometry: &Geometry, filtered: bool) -> Result<Self, AccelError> {
        let device = Device::new()?;
        let mut scene = Scene::new(&device)?;
        for (i, shape) in geometry.shapes.iter().enumerate() {
            let id = u32::try_from(i)
                .ok()
                .filter(|&id| id != embree_sys::RTC_INVALID_GEOMETRY_ID)
                .ok_or_else(|| AccelError::Embree(format!("too many shapes ({})", geometry.shapes.len())))?;
            match shape {
                Shape::Mesh(m) if filtered => scene.attach_mesh(id, m)?,
                Shape::Mesh(m) => scene.attach_mesh_unfiltered(id, m)?,
                Shape::Sphere(s) => scene.attach_sphere(id, *s)?,
                Shape::Quad(q) => scene.attach_quad(id, q)?,
            }
        }
        Ok(Self { scene: scene.commit()? })
    }
}

impl Accel for EmbreeAccel {
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Hit> {
        self.scene.intersect(ray, t_max)
    }

    fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        self.scene.occluded(ray, t_max)
    }

    fn name(&self) -> &'static str {
        "embree"
    }
}
