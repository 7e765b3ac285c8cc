//! Placeholder: replaced by the octree helper.
use super::Accel;
use crate::geometry::{Geometry, Hit, Ray};
/// The native octree.
pub struct Octree;
impl Octree {
    /// Builds the octree.
    pub fn new(_g: &Geometry) -> Self {
        Octree
    }
}
impl Accel for Octree {
    fn intersect(&self, _r: &Ray, _t: f32) -> Option<Hit> {
        None
    }
    fn occluded(&self, _r: &Ray, _t: f32) -> bool {
        false
    }
    fn name(&self) -> &'static str {
        "octree"
    }
}
