//! A scattering point of a path: the intersection with its shading frame, the direction back along the
//! path and the BSDF, as each vertex of a camera path or a photon path sets them up.

use crate::bsdf::{Bsdf, Lobes, ShadingPoint};
use crate::geometry::{Frame, Ray};
use crate::scene::render_scene::{Intersection, RenderScene};
use glam::Vec3;

/// An intersection set up for scattering.
pub struct Vertex<'a> {
    /// The intersection.
    pub its: Intersection,
    /// The shading frame ([`crate::geometry::SurfacePoint::frame`]).
    pub frame: Frame,
    /// Direction to the previous vertex, local frame.
    pub wo: Vec3,
    /// Where the BSDF is queried.
    pub at: ShadingPoint,
    /// The surface's BSDF.
    pub bsdf: &'a dyn Bsdf,
}

impl<'a> Vertex<'a> {
    /// The vertex where `ray` hit `its`.
    pub fn new(scene: &'a RenderScene, its: Intersection, ray: &Ray) -> Self {
        let frame = its.sp.frame();
        Self { its, frame, wo: frame.to_local(-ray.d), at: ShadingPoint::at(&its.sp, &frame), bsdf: scene.bsdf(&its) }
    }

    /// True when the BSDF has any of `lobes`.
    pub fn has(&self, lobes: Lobes) -> bool {
        self.bsdf.lobes().intersects(lobes)
    }

    /// The ray leaving the vertex along `wi` (local frame), its origin offset off the surface.
    pub fn spawn(&self, wi: Vec3) -> Ray {
        self.its.sp.spawn(self.frame.to_world(wi))
    }
}
