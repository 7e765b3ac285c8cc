//! Reading a `<bsdf>`: the plugin named by its `type`, from `bsdf::PLUGINS`, with its nested BSDFs.

use crate::bsdf::{Bsdf, PLUGINS};
use crate::plugin::xml::Ctx;
use crate::plugin::Result;
use crate::plugin::{Obj, Props};
use std::sync::Arc;

/// Builds the BSDF `obj` (nested BSDFs included), as Mitsuba 3 would read it.
pub(crate) fn build_bsdf<'a, 'i>(ctx: &Ctx<'a, 'i>, obj: Obj<'a, 'i>) -> Result<Arc<dyn Bsdf>> {
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    let build = p.plugin(PLUGINS, |ty, names| format!("unsupported BSDF type \"{ty}\"; expected {names}"))?;
    build(&p, &mut |inner| build_bsdf(ctx, inner))
}
