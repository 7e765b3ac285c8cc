//! `lanczos`: the windowed sinc `sinc(x) sinc(x / lobes)` on `|x| < lobes` (Mitsuba 3: `lobes`, default 3).

use super::Kernel;
use crate::plugin::Props;
use crate::plugin::Result;
use std::f32::consts::PI;
use std::sync::Arc;

/// Lanczos' sinc window with `lobes` side lobes.
#[derive(Debug)]
pub struct Lanczos {
    /// Number of lobes, also the radius in pixels.
    pub lobes: u32,
}

impl Kernel for Lanczos {
    fn radius(&self) -> f32 {
        self.lobes as f32
    }

    fn eval(&self, x: f32) -> f32 {
        let r = self.lobes as f32;
        let x = x.abs();
        if x < f32::EPSILON {
            return 1.0;
        }
        if x > r {
            return 0.0;
        }
        let (x1, x2) = (PI * x, PI * x / r);
        (x1.sin() * x2.sin()) / (x1 * x2)
    }
}

pub(super) fn build(p: &Props) -> Result<Arc<dyn Kernel>> {
    let lobes = p.int_in("lobes", 3, 1, 32)? as u32;
    p.finish(&["lobes"])?;
    Ok(Arc::new(Lanczos { lobes }))
}
