//! `tent`: the triangle filter `max(0, 1 - |x| / radius)` (Mitsuba 3: `radius`, default 1 pixel).

use super::Kernel;
use crate::plugin::Props;
use crate::plugin::Result;
use std::sync::Arc;

/// Linear fall-off to zero at `radius`.
#[derive(Debug)]
pub struct Tent {
    /// Support radius in pixels.
    pub radius: f32,
}

impl Kernel for Tent {
    fn radius(&self) -> f32 {
        self.radius
    }

    fn eval(&self, x: f32) -> f32 {
        (1.0 - x.abs() / self.radius).max(0.0)
    }
}

pub(super) fn build(p: &Props) -> Result<Arc<dyn Kernel>> {
    let radius = p.float_in("radius", 1.0, |r| r > 0.0 && r <= 64.0, "in (0, 64] pixels")?;
    p.finish(&["radius"])?;
    Ok(Arc::new(Tent { radius }))
}
