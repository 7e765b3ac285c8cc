//! The `perspective` sensor with its `hdrfilm` film, reconstruction filter and `independent` sampler.

use super::desc::{CameraDesc, FilterDesc, FovAxis};
use super::error::Result;
use super::props::{Obj, Props};
use super::xml::Ctx;
use crate::sampler::SamplerKind;
use glam::{Affine3A, DMat3, DMat4};

/// Builds `<sensor type="perspective">`.
pub(crate) fn build_camera(ctx: &Ctx, obj: Obj) -> Result<CameraDesc> {
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    if p.ty != "perspective" {
        return Err(ctx.attr_err(
            obj.node,
            "type",
            format!("unsupported sensor type \"{}\"; expected \"perspective\"", p.ty),
        ));
    }
    let (to_world, tnode) = p.transform("to_world")?.unwrap_or((DMat4::IDENTITY, obj.node));
    let l = DMat3::from_mat4(to_world);
    let cols = [l.x_axis, l.y_axis, l.z_axis];
    let rigid = cols.iter().all(|c| (c.length() - 1.0).abs() < 1e-3)
        && [l.x_axis.dot(l.y_axis), l.y_axis.dot(l.z_axis), l.z_axis.dot(l.x_axis)].iter().all(|d| d.abs() < 1e-3);
    if !rigid {
        return Err(ctx.err(tnode, "the sensor's `to_world` must not scale or shear (as in Mitsuba 3); use only rotations, translations and lookat"));
    }
    let fov_given = p.child("fov").is_some();
    if fov_given && p.child("focal_length").is_some() {
        return Err(ctx.err(obj.node, "give either `fov` or `focal_length`, not both (as Mitsuba 3)"));
    }
    let (fov, fov_axis) = if fov_given {
        let fov = p.float_in("fov", 0.0, |f| f > 0.0 && f < 180.0, "in (0, 180) degrees")?;
        // Mitsuba 3 perspective: fov_axis defaults to "x".
        let axis = match p.string("fov_axis")? {
            None => FovAxis::X,
            Some((s, n)) => match s.to_ascii_lowercase().as_str() {
                "x" => FovAxis::X,
                "y" => FovAxis::Y,
                "smaller" => FovAxis::Smaller,
                "larger" => FovAxis::Larger,
                "diagonal" => FovAxis::Diagonal,
                _ => {
                    return Err(ctx.attr_err(
                        n,
                        "value",
                        format!("unknown fov_axis \"{s}\"; expected x, y, smaller, larger or diagonal"),
                    ))
                }
            },
        };
        (fov, axis)
    } else {
        // Mitsuba 3 parse_fov: focal_length defaults to "50mm" on 35 mm film, a diagonal field of view.
        let (f, node) = p.string("focal_length")?.map_or(("50mm".to_string(), None), |(s, n)| (s, Some(n)));
        let mm = f.strip_suffix("mm").unwrap_or(&f).trim().parse::<f64>().ok().filter(|v| v.is_finite() && *v > 0.0);
        let Some(mm) = mm else {
            let at = node.unwrap_or(obj.node);
            return Err(ctx.attr_err(
                at,
                "value",
                format!("could not parse focal length \"{f}\"; expected \"<x>mm\" with x > 0"),
            ));
        };
        let diag = (36.0f64 * 36.0 + 24.0 * 24.0).sqrt();
        ((2.0 * (diag / (2.0 * mm)).atan()).to_degrees() as f32, FovAxis::Diagonal)
    };
    // Mitsuba 3 sensor.cpp: near_clip 1e-2, far_clip 1e4.
    let near_clip = p.float_in("near_clip", 1e-2, |v| v > 0.0, "positive")?;
    let far_clip = p.float_in("far_clip", 1e4, |v| v > near_clip, "greater than near_clip")?;
    let (width, height, filter) = match p.object("film")? {
        Some(f) => film(ctx, f)?,
        // Mitsuba 3: hdrfilm 768 x 576 with a Gaussian filter.
        None => (768, 576, FilterDesc::Gaussian),
    };
    let (spp, seed, sampler) = match p.object("sampler")? {
        Some(s) => sampler(ctx, s)?,
        // Mitsuba 3 independent.cpp: 4 samples per pixel, seed 0.
        None => (4, 0, SamplerKind::Independent),
    };
    let accepted = if fov_given {
        &["fov", "fov_axis", "near_clip", "far_clip", "to_world"][..]
    } else {
        &["focal_length", "near_clip", "far_clip", "to_world"][..]
    };
    p.finish(accepted)?;
    Ok(CameraDesc {
        to_world: Affine3A::from_mat4(to_world.as_mat4()),
        fov,
        fov_axis,
        near_clip,
        far_clip,
        width,
        height,
        filter,
        spp,
        seed,
        sampler,
    })
}

/// `<film type="hdrfilm">`: width, height and an optional `<rfilter>`.
fn film(ctx: &Ctx, obj: Obj) -> Result<(u32, u32, FilterDesc)> {
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    if p.ty != "hdrfilm" {
        return Err(ctx.attr_err(
            obj.node,
            "type",
            format!("unsupported film type \"{}\"; expected \"hdrfilm\"", p.ty),
        ));
    }
    // Mitsuba 3 film.cpp: width 768, height 576.
    let width = p.int_in("width", 768, 1, 1 << 16)? as u32;
    let height = p.int_in("height", 576, 1, 1 << 16)? as u32;
    let filter = match p.object("rfilter")? {
        // Mitsuba 3 film.cpp: a Gaussian filter if none is given.
        None => FilterDesc::Gaussian,
        Some(f) => {
            let _guard = ctx.enter(f.node, f.at)?;
            let fp = Props::new(ctx, f.node)?;
            let filter = match fp.ty.as_str() {
                "box" => FilterDesc::Box,
                "tent" => FilterDesc::Tent,
                "gaussian" => FilterDesc::Gaussian,
                other => {
                    return Err(ctx.attr_err(
                        f.node,
                        "type",
                        format!("unsupported rfilter \"{other}\"; expected box, tent or gaussian"),
                    ))
                }
            };
            fp.finish(&["(none: only Mitsuba's default radius and stddev are supported)"])?;
            filter
        }
    };
    p.finish(&["width", "height"])?;
    let bytes = crate::film::Film::bytes_needed(width, height, crate::film::TERMS);
    if bytes > crate::film::MAX_FILM_BYTES {
        return Err(ctx.err(
            obj.at,
            format!(
                "a {width}x{height} film would need {:.1} GiB of memory (at most {} GiB)",
                bytes as f64 / (1u64 << 30) as f64,
                crate::film::MAX_FILM_BYTES >> 30
            ),
        ));
    }
    Ok((width, height, filter))
}

/// `<sampler>`: sample_count and seed. `independent` draws independent numbers; Mitsuba's stratified
/// samplers (`ldsampler`, `stratified`, `multijitter`, `orthogonal`) all become our Owen-scrambled
/// Sobol sampler, which stratifies every dimension at any power-of-two sample count.
fn sampler(ctx: &Ctx, obj: Obj) -> Result<(u32, u64, SamplerKind)> {
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    let kind = match p.ty.as_str() {
        "independent" => SamplerKind::Independent,
        "ldsampler" | "stratified" | "multijitter" | "orthogonal" => SamplerKind::Sobol,
        other => {
            return Err(ctx.attr_err(
                obj.node,
                "type",
                format!(
                    "unsupported sampler type \"{other}\"; expected \"independent\", \"ldsampler\", \
                     \"stratified\", \"multijitter\" or \"orthogonal\""
                ),
            ))
        }
    };
    let spp = p.int_in("sample_count", 4, 1, u32::MAX as i64)? as u32;
    let seed = p.int_in("seed", 0, 0, i64::MAX)? as u64;
    // Mitsuba's jitter switch of `stratified` and `multijitter`; our points are always scrambled.
    let accepted: &[&str] =
        if kind == SamplerKind::Sobol { &["sample_count", "seed", "jitter"] } else { &["sample_count", "seed"] };
    p.finish(accepted)?;
    Ok((spp, seed, kind))
}
