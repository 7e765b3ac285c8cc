//! `moment`: Mitsuba 3's integrator that renders its nested integrator and the moments of its samples;
//! caustic renders the nested integrator's image (the moment images are not made).

use super::Nested;
use crate::plugin::{Props, Result};
use crate::scene::desc::IntegratorDesc;

/// Reads `<integrator type="moment">`: the one nested integrator, which renders.
pub(super) fn read<'a, 'i>(p: &Props<'_, 'a, 'i>, nested: &mut Nested<'_, 'a, 'i>) -> Result<IntegratorDesc> {
    let inner = p.objects("integrator");
    let [inner] = inner.as_slice() else {
        let msg = format!(
            "moment needs exactly one nested integrator here (caustic renders one image), found {}",
            inner.len()
        );
        return Err(p.ctx.err(p.node, msg));
    };
    let desc = nested(*inner)?;
    p.finish(&[])?;
    Ok(desc)
}
