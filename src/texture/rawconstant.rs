//! `rawconstant`: Mitsuba 3's constant texture without colour processing (`src/spectra/rawconstant.cpp`):
//! a required `value`, one `<float>` (replicated on every channel) or a 3-vector.

use super::Texture;
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::Vec2;
use std::sync::Arc;

/// The same value everywhere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RawConstant {
    /// The value on every channel.
    pub value: Rgb,
    /// Given as one float (else as a 3-vector, which has no float value).
    pub scalar: bool,
}

impl Texture for RawConstant {
    fn eval(&self, _uv: Vec2) -> Rgb {
        self.value
    }

    fn eval_1(&self, _uv: Vec2) -> f32 {
        // A 3-vector is refused where a float is expected (`float_refusal`); its mean stands in here.
        if self.scalar {
            self.value.x
        } else {
            (self.value.x + self.value.y + self.value.z) / 3.0
        }
    }

    fn eval_1_grad(&self, _uv: Vec2) -> Option<Vec2> {
        Some(Vec2::ZERO)
    }

    fn mean(&self) -> f32 {
        (self.value.x + self.value.y + self.value.z) / 3.0
    }

    fn max(&self) -> f32 {
        self.value.max_element()
    }

    fn is_spatially_varying(&self) -> bool {
        false
    }

    fn float_refusal(&self) -> Option<String> {
        (!self.scalar).then(|| {
            "a rawconstant with a 3-vector `value` has no float value (Mitsuba's eval_1 is undefined for it)".into()
        })
    }
}

/// Reads a `<texture type="rawconstant">`.
pub(crate) fn build(p: &Props) -> Result<Arc<dyn Texture>> {
    let tex = match p.child("value").map(|n| n.tag_name().name()) {
        Some("point" | "vector") => match p.point("value")? {
            Some((v, _)) => RawConstant { value: v, scalar: false },
            None => unreachable_value(p)?,
        },
        Some(_) => match p.float("value")? {
            Some((v, _)) => RawConstant { value: Rgb::splat(v), scalar: true },
            None => unreachable_value(p)?,
        },
        None => {
            return Err(p.ctx.err(p.node, "a rawconstant texture needs `value`: a <float> or a 3D <vector>"));
        }
    };
    p.finish(&["value"])?;
    Ok(Arc::new(tex))
}

/// The error for a `value` that was seen and then not found (it cannot happen: kept as an error, not a
/// panic).
fn unreachable_value(p: &Props) -> Result<RawConstant> {
    Err(p.ctx.err(p.node, "a rawconstant texture needs `value`: a <float> or a 3D <vector>"))
}
