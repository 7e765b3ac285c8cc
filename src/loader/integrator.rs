//! Reading an `<integrator>`: the plugin named by its `type`, from `integrator::PLUGINS`, with the
//! integrator nested in it (for `moment`).

use crate::integrator::PLUGINS;
use crate::plugin::xml::Ctx;
use crate::plugin::{Obj, Props, Result};
use crate::scene::desc::IntegratorDesc;

/// Builds an `<integrator>`.
pub(crate) fn build_integrator<'a, 'i>(ctx: &Ctx<'a, 'i>, obj: Obj<'a, 'i>) -> Result<IntegratorDesc> {
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    let plugin = p.plugin(PLUGINS, |ty, names| format!("unsupported integrator type \"{ty}\"; expected {names}"))?;
    (plugin.read)(&p, &mut |inner| build_integrator(ctx, inner))
}
