//! Rays, hits, bounding boxes and the backend-neutral description of the shapes.
//!
//! Every accelerator (Embree, the octree, brute force) is built from the same [`Geometry`], and every one
//! of them answers with the same [`Hit`], so shading never depends on which backend found the hit.

pub(crate) mod aabb;
mod frame;
mod instance;
pub(crate) mod interaction;
pub mod intersect;
mod shape;
pub mod uv;

pub use aabb::Aabb;
pub use frame::Frame;
pub use instance::{Group, Instance, PlacedShape, NO_INSTANCE};
pub use interaction::{
    foreign_test_error, offset_origin, triangle_condition, SurfacePoint, CONDITION_LIMIT, SHADOW_EPSILON,
};
pub use shape::{Geometry, Quad, Shape, Sphere, TriangleMesh};
pub use uv::{ObjectMap, UvMap};

use glam::Vec3;

/// A ray `o + t d`; `d` need not be normalised (t is measured in units of `|d|`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Origin.
    pub o: Vec3,
    /// Direction.
    pub d: Vec3,
}

impl Ray {
    /// A ray from `o` along `d`.
    pub fn new(o: Vec3, d: Vec3) -> Self {
        Self { o, d }
    }

    /// The point at parameter `t`.
    pub fn at(&self, t: f32) -> Vec3 {
        self.o + t * self.d
    }

    /// True when origin and direction are finite and the direction is not zero.
    pub fn is_valid(&self) -> bool {
        self.o.is_finite() && self.d.is_finite() && self.d != Vec3::ZERO
    }
}

/// The closest intersection an accelerator found, identified by shape, primitive and instance.
///
/// `u`, `v` are the barycentrics of vertices 1 and 2 for triangles (Embree's convention), the parallelogram
/// coordinates along the two edges for quads, and zero for spheres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Ray parameter of the hit, in `(0, t_max)`.
    pub t: f32,
    /// Index of the shape in [`Geometry::shapes`].
    pub shape: u32,
    /// Triangle index inside a mesh; 0 for spheres and quads.
    pub prim: u32,
    /// First surface coordinate.
    pub u: f32,
    /// Second surface coordinate.
    pub v: f32,
    /// Index in [`Geometry::instances`] of the instance hit, or [`NO_INSTANCE`] for a shape outside every
    /// group. `t` is the same for the world ray and for the ray carried into the group's space (see
    /// [`Instance`]); `u` and `v` are the coordinates on the group's shape.
    pub instance: u32,
}
