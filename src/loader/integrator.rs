//! Integrator plugins: Mitsuba's `path`, `direct` and `moment` (which renders its nested integrator; the
//! moment images are not made), `volpath` and `volpathmis` (which are `path` in a scene without media, and
//! caustic refuses every `<medium>`), and the project's own `fiveterm`.

use crate::plugin::xml::Ctx;
use crate::plugin::Result;
use crate::plugin::{Obj, Props};
use crate::scene::desc::{DeepCaustics, FiveTermDesc, IntegratorDesc, PhotonFilter};

/// Builds an `<integrator>`.
pub(crate) fn build_integrator<'a, 'i>(ctx: &Ctx<'a, 'i>, obj: Obj<'a, 'i>) -> Result<IntegratorDesc> {
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    match p.ty.as_str() {
        "path" | "volpath" | "volpathmis" => {
            // Mitsuba 3 path.cpp and volpath.cpp: max_depth -1 (unlimited), rr_depth 5.
            let max_depth = p.int_in("max_depth", -1, -1, i32::MAX as i64)? as i32;
            let rr_depth = p.int_in("rr_depth", 5, 1, i32::MAX as i64)? as i32;
            let hide_emitters = p.bool_or("hide_emitters", false)?;
            p.finish(&["max_depth", "rr_depth", "hide_emitters"])?;
            Ok(IntegratorDesc::Path { max_depth, rr_depth, hide_emitters })
        }
        "direct" => {
            // Mitsuba 3 direct.cpp: `shading_samples` (default 1) sets both counts unless they are given.
            let shading = p.int_in("shading_samples", 1, 0, 1 << 20)?;
            let emitter_samples = p.int_in("emitter_samples", shading, 0, 1 << 20)? as u32;
            let bsdf_samples = p.int_in("bsdf_samples", shading, 0, 1 << 20)? as u32;
            let hide_emitters = p.bool_or("hide_emitters", false)?;
            p.finish(&["shading_samples", "emitter_samples", "bsdf_samples", "hide_emitters"])?;
            Ok(IntegratorDesc::Direct { emitter_samples, bsdf_samples, hide_emitters })
        }
        "moment" => {
            let nested = p.objects("integrator");
            let [inner] = nested.as_slice() else {
                let msg = format!(
                    "moment needs exactly one nested integrator here (caustic renders one image), found {}",
                    nested.len()
                );
                return Err(ctx.err(obj.node, msg));
            };
            let inner = build_integrator(ctx, *inner)?;
            p.finish(&[])?;
            Ok(inner)
        }
        "fiveterm" => {
            let d = FiveTermDesc::default();
            let max_bounces = p.int_in("max_bounces", -1, -1, u32::MAX as i64)?;
            let rr_termination = match p.child("rr_termination") {
                Some(_) => Some(p.float_in("rr_termination", 0.2, |v| v > 0.0 && v < 1.0, "in (0, 1)")?),
                None => d.rr_termination,
            };
            let terms = match p.string("terms")? {
                None => d.terms,
                Some((s, n)) => parse_terms(&s).map_err(|m| ctx.attr_err(n, "value", m))?,
            };
            let shadow_rays = p.int_in("shadow_rays", d.shadow_rays as i64, 1, u32::MAX as i64)? as u32;
            let caustic_photons = p.int_in("caustic_photons", d.caustic_photons as i64, 0, u32::MAX as i64)? as u32;
            let radius = match p.float("radius")? {
                None => None,
                Some((r, _)) if r > 0.0 => Some(r),
                Some((r, n)) => return Err(ctx.attr_err(n, "value", format!("`radius` must be positive, found {r}"))),
            };
            let k_nearest = p.int_in("k_nearest", d.k_nearest as i64, 1, u32::MAX as i64)? as u32;
            let alpha = p.float_in("alpha", d.alpha, |a| a > 0.0 && a <= 1.0, "in (0, 1]")?;
            let filter = named(&p, "photon_filter", &PhotonFilter::NAMES, PhotonFilter::from_name)?.unwrap_or(d.filter);
            let deep_caustics =
                named(&p, "deep_caustics", &DeepCaustics::NAMES, DeepCaustics::from_name)?.unwrap_or(d.deep_caustics);
            p.finish(&[
                "max_bounces",
                "rr_termination",
                "terms",
                "shadow_rays",
                "caustic_photons",
                "radius",
                "k_nearest",
                "alpha",
                "photon_filter",
                "deep_caustics",
            ])?;
            let max_bounces = u32::try_from(max_bounces).ok();
            Ok(IntegratorDesc::FiveTerm(FiveTermDesc {
                max_bounces,
                rr_termination,
                terms,
                shadow_rays,
                caustic_photons,
                radius,
                k_nearest,
                alpha,
                filter,
                deep_caustics,
            }))
        }
        other => Err(ctx.attr_err(
            obj.node,
            "type",
            format!("unsupported integrator type \"{other}\"; expected path, volpath, volpathmis, direct, moment or fiveterm"),
        )),
    }
}

/// The `<string>` `name` read by `from_name`, one of `names`; `None` when absent.
fn named<T>(p: &Props, name: &str, names: &[&str], from_name: impl Fn(&str) -> Option<T>) -> Result<Option<T>> {
    let Some((s, n)) = p.string(name)? else { return Ok(None) };
    let expected = match names.split_last() {
        Some((last, [])) => last.to_string(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    };
    let unknown = || p.ctx.attr_err(n, "value", format!("unknown {name} \"{s}\"; expected {expected}"));
    from_name(&s).map(Some).ok_or_else(unknown)
}

/// `"1,2,5"` to the bit mask of terms 1..=5.
fn parse_terms(s: &str) -> std::result::Result<u8, String> {
    let mut mask = 0u8;
    for t in s.split(|c: char| c == ',' || c.is_whitespace()).filter(|t| !t.is_empty()) {
        match t.parse::<u8>() {
            Ok(k @ 1..=5) if mask & (1 << (k - 1)) == 0 => mask |= 1 << (k - 1),
            Ok(k @ 1..=5) => return Err(format!("term {k} is listed twice in \"{s}\"")),
            _ => return Err(format!("expected term numbers 1 to 5 such as \"1,2,3,4,5\", found \"{t}\"")),
        }
    }
    if mask == 0 {
        return Err("`terms` lists no term; expected e.g. \"1,2,3,4,5\"".to_string());
    }
    Ok(mask)
}
