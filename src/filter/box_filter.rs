//! `box`: the one-pixel box filter (Mitsuba 3: radius 0.5, no parameters).

use super::Kernel;
use crate::plugin::Props;
use crate::plugin::Result;
use std::sync::Arc;

/// Constant over the pixel.
#[derive(Debug)]
pub struct BoxFilter;

impl Kernel for BoxFilter {
    fn radius(&self) -> f32 {
        0.5
    }

    fn eval(&self, x: f32) -> f32 {
        if x.abs() <= 0.5 {
            1.0
        } else {
            0.0
        }
    }

    fn is_constant(&self) -> bool {
        true
    }
}

pub(super) fn build(p: &Props) -> Result<Arc<dyn Kernel>> {
    p.finish(&["(none)"])?;
    Ok(Arc::new(BoxFilter))
}
