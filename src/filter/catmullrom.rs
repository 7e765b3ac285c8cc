//! `catmullrom`: the Catmull-Rom spline, the Mitchell-Netravali cubic with `B = 0`, `C = 1/2` (Mitsuba 3:
//! radius 2 pixels, no parameters).

use super::mitchell::Mitchell;
use super::Kernel;
use crate::plugin::Props;
use crate::plugin::Result;
use std::sync::Arc;

/// The Catmull-Rom member of the Mitchell-Netravali family.
pub const CATMULL_ROM: Mitchell = Mitchell { b: 0.0, c: 0.5 };

pub(super) fn build(p: &Props) -> Result<Arc<dyn Kernel>> {
    p.finish(&["(none)"])?;
    Ok(Arc::new(CATMULL_ROM))
}
