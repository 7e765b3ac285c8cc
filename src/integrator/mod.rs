//! Integrators: the report's five-term split and the reference path tracer.

mod direct;
mod fiveterm;
mod path;

pub use direct::{sample_light, LightSample};
pub use fiveterm::{CausticLookup, FiveTerm};
pub use path::PathTracer;

use crate::geometry::Ray;
use crate::geometry::SurfacePoint;
use crate::sampler::SampleStream;
use crate::scene::desc::Rgb;
use crate::scene::render_scene::{Intersection, RenderScene};
use glam::Vec3;

/// Traces rays through a scene and counts them.
pub struct Tracer<'a> {
    /// The scene.
    pub scene: &'a RenderScene,
    /// Rays traced so far (closest-hit and shadow).
    pub rays: u64,
}

impl<'a> Tracer<'a> {
    /// A tracer with a zero ray count.
    pub fn new(scene: &'a RenderScene) -> Self {
        Self { scene, rays: 0 }
    }

    /// Closest hit.
    pub fn intersect(&mut self, ray: &Ray, t_max: f32) -> Option<Intersection> {
        self.rays += 1;
        self.scene.intersect(ray, t_max)
    }

    /// True when nothing blocks the segment from `from` to `to` (with error bound `to_err` and normal
    /// `to_n`, zero for a point light).
    pub fn unoccluded(&mut self, from: &SurfacePoint, to: Vec3, to_err: Vec3, to_n: Vec3) -> bool {
        self.rays += 1;
        let (ray, t_max) = from.spawn_to(to, to_err, to_n);
        !self.scene.accel.occluded(&ray, t_max)
    }
}

/// An estimator of the radiance along camera rays.
pub trait Integrator: Send + Sync {
    /// Number of separately accumulated outputs: 1, or 5 for the five terms.
    fn groups(&self) -> usize;
    /// Estimates the radiance along `ray` (valid up to `t_max`) into `out` (length [`Integrator::groups`],
    /// zeroed by the caller).
    fn sample(&self, tracer: &mut Tracer, ray: Ray, t_max: f32, rng: &mut SampleStream, out: &mut [Rgb]);
}
