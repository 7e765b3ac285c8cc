//! `<transform>`: translate, rotate, scale, matrix and lookat, applied first to last as in Mitsuba 3.

use super::values::{parse_f32, parse_list, parse_vec3};
use super::xml::Ctx;
use crate::plugin::Result;
use glam::{DMat3, DMat4, DVec3, DVec4, Vec3};
use roxmltree::Node;

/// The matrix of a `<transform>` element: each child `T` makes the current matrix `T * M`.
pub(crate) fn parse_transform<'a, 'i>(ctx: &Ctx<'a, 'i>, node: Node<'a, 'i>) -> Result<DMat4> {
    ctx.check_attrs(node, &["name"])?;
    let mut m = DMat4::IDENTITY;
    for c in ctx.children(node) {
        if c.is_text() && c.text().is_some_and(|t| !t.trim().is_empty()) {
            return Err(ctx.err(c, "unexpected text inside <transform>"));
        }
        if !c.is_element() {
            continue;
        }
        let t = match c.tag_name().name() {
            "translate" => DMat4::from_translation(xyz(ctx, c, 0.0)?),
            "scale" => scale(ctx, c)?,
            "rotate" => rotate(ctx, c)?,
            "matrix" => matrix(ctx, c)?,
            "lookat" => look_at(ctx, c)?,
            // Mitsuba 3 upgrades the `lookAt` of files older than 2.0.
            "lookAt" if ctx.legacy(c) => look_at(ctx, c)?,
            other => {
                return Err(ctx.err(
                    c,
                    format!("unknown transform <{other}>; expected translate, rotate, scale, matrix or lookat"),
                ))
            }
        };
        m = t * m;
    }
    if !m.is_finite() {
        return Err(ctx.err(node, "the composed transform is not finite"));
    }
    Ok(m)
}

fn num(ctx: &Ctx, n: Node, attr: &str) -> Result<Option<f64>> {
    match ctx.attr(n, attr)? {
        None => Ok(None),
        Some(v) => parse_f32(&v).map(|x| Some(x as f64)).map_err(|m| ctx.attr_err(n, attr, m)),
    }
}

/// `value="x, y, z"` or `x`, `y`, `z` attributes, missing ones taking `default`.
fn xyz(ctx: &Ctx, n: Node, default: f64) -> Result<DVec3> {
    ctx.check_attrs(n, &["value", "x", "y", "z"])?;
    if let Some(v) = ctx.attr(n, "value")? {
        if n.has_attribute("x") || n.has_attribute("y") || n.has_attribute("z") {
            return Err(ctx.err(n, "give either `value` or x, y, z, not both"));
        }
        return parse_vec3(&v).map(|p| Vec3::from(p).as_dvec3()).map_err(|m| ctx.attr_err(n, "value", m));
    }
    Ok(DVec3::new(
        num(ctx, n, "x")?.unwrap_or(default),
        num(ctx, n, "y")?.unwrap_or(default),
        num(ctx, n, "z")?.unwrap_or(default),
    ))
}

/// `<scale value="s"/>` (uniform), `value="x, y, z"`, or x/y/z attributes defaulting to 1.
fn scale(ctx: &Ctx, n: Node) -> Result<DMat4> {
    ctx.check_attrs(n, &["value", "x", "y", "z"])?;
    let s = match ctx.attr(n, "value")? {
        Some(v) if parse_list(&v).is_ok_and(|l| l.len() == 1) => DVec3::splat(num(ctx, n, "value")?.unwrap_or(1.0)),
        _ => xyz(ctx, n, 1.0)?,
    };
    Ok(DMat4::from_scale(s))
}

/// `<rotate x= y= z= angle=/>`: a counter-clockwise rotation by `angle` degrees about the axis.
fn rotate(ctx: &Ctx, n: Node) -> Result<DMat4> {
    ctx.check_attrs(n, &["value", "x", "y", "z", "angle"])?;
    let angle = num(ctx, n, "angle")?.ok_or_else(|| ctx.err(n, "<rotate> needs an `angle` in degrees"))?;
    let axis = match ctx.attr(n, "value")? {
        Some(v) => parse_vec3(&v).map(|p| Vec3::from(p).as_dvec3()).map_err(|e| ctx.attr_err(n, "value", e))?,
        None => DVec3::new(
            num(ctx, n, "x")?.unwrap_or(0.0),
            num(ctx, n, "y")?.unwrap_or(0.0),
            num(ctx, n, "z")?.unwrap_or(0.0),
        ),
    };
    let len = axis.length();
    if len <= 0.0 || len.is_nan() {
        return Err(ctx.err(n, "<rotate> has a zero-length axis; expected a nonzero x, y or z"));
    }
    Ok(DMat4::from_axis_angle(axis / len, angle.to_radians()))
}

/// `<matrix value="16 numbers"/>` (row-major, last row 0 0 0 1) or 9 numbers (a 3x3 linear part).
fn matrix(ctx: &Ctx, n: Node) -> Result<DMat4> {
    ctx.check_attrs(n, &["value"])?;
    let v = ctx.req_attr(n, "value")?;
    let l: Vec<f64> = parse_list(&v).map_err(|m| ctx.attr_err(n, "value", m))?.into_iter().map(f64::from).collect();
    let m = match l.len() {
        16 => DMat4::from_cols_array(&[
            l[0], l[4], l[8], l[12], l[1], l[5], l[9], l[13], l[2], l[6], l[10], l[14], l[3], l[7], l[11], l[15],
        ]),
        9 => DMat4::from_mat3(DMat3::from_cols_array(&[l[0], l[3], l[6], l[1], l[4], l[7], l[2], l[5], l[8]])),
        k => return Err(ctx.attr_err(n, "value", format!("<matrix> needs 16 (or 9) numbers, found {k}"))),
    };
    if m.row(3) != DVec4::W {
        return Err(ctx.attr_err(n, "value", "<matrix> must be affine: its last row must be 0 0 0 1"));
    }
    Ok(m)
}

/// Mitsuba's `look_at`: columns (left, up', dir, origin) with `left = up x dir`, `up' = dir x left`.
fn look_at(ctx: &Ctx, n: Node) -> Result<DMat4> {
    ctx.check_attrs(n, &["origin", "target", "up"])?;
    let get = |a: &str| -> Result<DVec3> {
        let v = ctx.attr(n, a)?.ok_or_else(|| ctx.err(n, format!("<lookat> needs `{a}` (\"x, y, z\")")))?;
        parse_vec3(&v).map(|p| Vec3::from(p).as_dvec3()).map_err(|m| ctx.attr_err(n, a, m))
    };
    let (origin, target, up) = (get("origin")?, get("target")?, get("up")?);
    let dir = target - origin;
    if dir.length() <= 0.0 {
        return Err(ctx.attr_err(n, "target", "<lookat> target equals origin; expected a view direction"));
    }
    let dir = dir.normalize();
    let left = up.cross(dir);
    if up.length() == 0.0 || left.length() <= 1e-9 * up.length() {
        return Err(ctx.attr_err(n, "up", "<lookat> up vector is zero or parallel to the view direction"));
    }
    let left = left.normalize();
    let new_up = dir.cross(left);
    Ok(DMat4::from_cols(left.extend(0.0), new_up.extend(0.0), dir.extend(0.0), origin.extend(1.0)))
}
