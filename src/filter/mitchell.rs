//! `mitchell`: the Mitchell-Netravali cubic (Mitchell and Netravali 1988, "Reconstruction filters in
//! computer graphics", eq. 8), radius 2 pixels, parameters `B` and `C` (default 1/3 each, as Mitsuba 3).

use super::Kernel;
use crate::plugin::Props;
use crate::plugin::Result;
use std::sync::Arc;

/// The two-parameter family of piecewise cubics; negative lobes for `C > 0`.
#[derive(Debug)]
pub struct Mitchell {
    /// The paper's `B`.
    pub b: f32,
    /// The paper's `C`.
    pub c: f32,
}

impl Kernel for Mitchell {
    fn radius(&self) -> f32 {
        2.0
    }

    fn eval(&self, x: f32) -> f32 {
        let (b, c) = (self.b, self.c);
        let x = x.abs();
        let (x2, x3) = (x * x, x * x * x);
        let v = if x < 1.0 {
            (12.0 - 9.0 * b - 6.0 * c) * x3 + (-18.0 + 12.0 * b + 6.0 * c) * x2 + (6.0 - 2.0 * b)
        } else if x < 2.0 {
            (-b - 6.0 * c) * x3 + (6.0 * b + 30.0 * c) * x2 + (-12.0 * b - 48.0 * c) * x + (8.0 * b + 24.0 * c)
        } else {
            0.0
        };
        v / 6.0
    }
}

pub(super) fn build(p: &Props) -> Result<Arc<dyn Kernel>> {
    let b = p.float_in("B", 1.0 / 3.0, f32::is_finite, "finite")?;
    let c = p.float_in("C", 1.0 / 3.0, f32::is_finite, "finite")?;
    p.finish(&["B", "C"])?;
    Ok(Arc::new(Mitchell { b, c }))
}
