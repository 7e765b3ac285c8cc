//! The brute-force accelerator: every primitive against every ray. The reference for tests.
//!
//! An instance is tested by carrying the ray into its group's space (see [`crate::geometry::Instance`]) and
//! testing every primitive of the group there; the ray parameter needs no conversion.

use super::{intersect_prim, Accel};
use crate::geometry::{Geometry, Hit, Ray, NO_INSTANCE};

/// Tests every primitive of the scene; O(n) per ray.
pub struct BruteForce {
    geometry: Geometry,
    /// The shapes outside every group.
    top: Vec<u32>,
}

impl BruteForce {
    /// Keeps a copy of the geometry.
    pub fn new(geometry: &Geometry) -> Self {
        Self { geometry: geometry.clone(), top: geometry.top_level() }
    }

    /// The closest hit among `shapes` (in the space of `ray`) before `t_max`, or with `ANY` the first.
    fn test<const ANY: bool>(&self, shapes: &[u32], ray: &Ray, t_max: &mut f32, instance: u32) -> Option<Hit> {
        let mut best = None;
        for &si in shapes {
            let shape = &self.geometry.shapes[si as usize];
            for prim in 0..shape.prim_count() {
                if let Some(h) = intersect_prim(shape, prim, ray, *t_max) {
                    *t_max = h.t;
                    best = Some(Hit { t: h.t, shape: si, prim, u: h.u, v: h.v, instance });
                    if ANY {
                        return best;
                    }
                }
            }
        }
        best
    }

    fn query<const ANY: bool>(&self, ray: &Ray, t_max: f32) -> Option<Hit> {
        if !ray.is_valid() {
            return None;
        }
        let mut t_max = t_max;
        let mut best = self.test::<ANY>(&self.top, ray, &mut t_max, NO_INSTANCE);
        if ANY && best.is_some() {
            return best;
        }
        for (i, inst) in self.geometry.instances.iter().enumerate() {
            let Some(group) = self.geometry.groups.get(inst.group as usize) else { continue };
            let local = inst.ray_to_local(ray);
            if !local.is_valid() {
                continue;
            }
            if let Some(h) = self.test::<ANY>(&group.shapes, &local, &mut t_max, i as u32) {
                best = Some(h);
                if ANY {
                    return best;
                }
            }
        }
        best
    }
}

impl Accel for BruteForce {
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Hit> {
        self.query::<false>(ray, t_max)
    }

    fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        self.query::<true>(ray, t_max).is_some()
    }

    fn name(&self) -> &'static str {
        super::Backend::Brute.name()
    }
}
