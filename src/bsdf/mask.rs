//! `mask`: Mitsuba 3's opacity mask over one nested BSDF, `f = opacity f_nested`, the rest of the light
//! passing straight through (`opacity` default 0.5). It is the blend of the nested BSDF and [`Null`] with
//! weight `1 - opacity` on the null part, which samples them as Mitsuba does: the nested BSDF with
//! probability `opacity`, else straight on.

use super::{Blend, Bsdf, Null};
use crate::plugin::Props;
use crate::plugin::Result;
use std::sync::Arc;

/// Reads a `<bsdf type="mask">` and its nested BSDF.
pub(crate) fn build<'a, 'i>(p: &Props<'_, 'a, 'i>, nested: &mut super::Nested<'_, 'a, 'i>) -> Result<Arc<dyn Bsdf>> {
    let opacity = p.texture_float("opacity", 0.5, super::unit, "in [0, 1]")?;
    let b = super::one_nested(p, nested)?;
    p.finish(&["opacity"])?;
    Ok(Arc::new(Blend::new(opacity, Arc::new(Null), b)))
}
