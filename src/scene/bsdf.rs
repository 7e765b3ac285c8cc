//! BSDF plugins: diffuse, roughdiffuse, conductor (mirror), dielectric, blendbsdf and twosided.

use super::desc::BsdfDesc;
use super::error::Result;
use super::props::{Obj, Props};
use super::values::named_ior;
use super::xml::Ctx;
use glam::Vec3;

/// Builds the BSDF `obj` (nested BSDFs included), as Mitsuba 3 would read it.
pub(crate) fn build_bsdf<'a, 'i>(ctx: &Ctx<'a, 'i>, obj: Obj<'a, 'i>) -> Result<BsdfDesc> {
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    let unit = |c: f32| (0.0..=1.0).contains(&c);
    let bsdf = match p.ty.as_str() {
        "diffuse" => {
            // Mitsuba 3 diffuse.cpp: reflectance defaults to 0.5.
            let reflectance = p.color("reflectance", Vec3::splat(0.5), unit, "in [0, 1]")?;
            p.finish(&["reflectance"])?;
            BsdfDesc::Diffuse { reflectance }
        }
        "roughdiffuse" => {
            // Mitsuba 0.6 roughdiffuse.cpp: reflectance 0.5, alpha 0.2.
            let reflectance = p.color("reflectance", Vec3::splat(0.5), unit, "in [0, 1]")?;
            let alpha = p.float_in("alpha", 0.2, |a| a >= 0.0, "at least 0")?;
            p.finish(&["reflectance", "alpha"])?;
            BsdfDesc::RoughDiffuse { reflectance, alpha }
        }
        "conductor" => {
            for name in ["eta", "k"] {
                if let Some(n) = p.child(name) {
                    return Err(ctx.attr_err(n, "name", format!("conductor `{name}` is not supported; only material=\"none\" (a perfect mirror)")));
                }
            }
            // Mitsuba 3 conductor.cpp: material defaults to "none", a 100% reflecting mirror.
            if let Some((m, n)) = p.string("material")? {
                if m != "none" {
                    return Err(ctx.attr_err(n, "value", format!("conductor material \"{m}\" is not supported; only material=\"none\" (a perfect mirror)")));
                }
            }
            let specular_reflectance = p.color("specular_reflectance", Vec3::ONE, unit, "in [0, 1]")?;
            p.finish(&["material", "specular_reflectance"])?;
            BsdfDesc::Mirror { specular_reflectance }
        }
        "dielectric" => {
            // Mitsuba 3 dielectric.cpp: int_ior "bk7", ext_ior "air", both tints 1.
            let int_ior = ior(&p, "int_ior", "bk7")?;
            let ext_ior = ior(&p, "ext_ior", "air")?;
            let specular_reflectance = p.color("specular_reflectance", Vec3::ONE, unit, "in [0, 1]")?;
            let specular_transmittance = p.color("specular_transmittance", Vec3::ONE, unit, "in [0, 1]")?;
            p.finish(&["int_ior", "ext_ior", "specular_reflectance", "specular_transmittance"])?;
            BsdfDesc::Dielectric { int_ior, ext_ior, specular_reflectance, specular_transmittance }
        }
        "blendbsdf" => {
            // Mitsuba 3 blendbsdf.cpp: `weight` has no default.
            let Some((weight, wn)) = p.float("weight")? else {
                return Err(ctx.err(obj.node, "blendbsdf needs <float name=\"weight\"> in [0, 1]"));
            };
            if !(0.0..=1.0).contains(&weight) {
                return Err(ctx.attr_err(wn, "value", format!("`weight` must be in [0, 1], found {weight}")));
            }
            let inner = p.objects("bsdf");
            let [a, b] = inner.as_slice() else {
                return Err(ctx.err(obj.node, format!("blendbsdf needs exactly two nested BSDFs, found {}", inner.len())));
            };
            let bsdfs = Box::new([build_bsdf(ctx, *a)?, build_bsdf(ctx, *b)?]);
            p.finish(&["weight"])?;
            BsdfDesc::Blend { weight, bsdfs }
        }
        "twosided" => {
            let inner = p.objects("bsdf");
            let inner = match inner.as_slice() {
                [one] => *one,
                [_, second] => {
                    return Err(ctx.err(second.at, "twosided with a different BSDF per side is not supported; give one BSDF"))
                }
                _ => return Err(ctx.err(obj.node, format!("twosided needs exactly one nested BSDF, found {}", inner.len()))),
            };
            let b = build_bsdf(ctx, inner)?;
            p.finish(&[])?;
            BsdfDesc::TwoSided(Box::new(b))
        }
        other => {
            return Err(ctx.attr_err(
                obj.node,
                "type",
                format!("unsupported BSDF type \"{other}\"; expected diffuse, roughdiffuse, conductor, dielectric, blendbsdf or twosided"),
            ))
        }
    };
    Ok(bsdf)
}

/// An index of refraction given as a `<float>` or a material name in a `<string>` (Mitsuba's `lookup_ior`).
fn ior(p: &Props, name: &str, default: &str) -> Result<f32> {
    let is_string = p.child(name).is_some_and(|n| n.tag_name().name() == "string");
    if is_string {
        if let Some((s, n)) = p.string(name)? {
            return named_ior(&s).map_err(|m| p.ctx.attr_err(n, "value", m));
        }
    }
    match p.float(name)? {
        Some((v, _)) if v > 0.0 => Ok(v),
        Some((v, n)) => Err(p.ctx.attr_err(n, "value", format!("`{name}` must be positive, found {v}"))),
        None => named_ior(default).map_err(|m| p.ctx.err(p.node, m)),
    }
}
