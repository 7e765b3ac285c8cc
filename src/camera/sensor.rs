//! `<sensor>`: what every projective sensor shares (`to_world`, `near_clip`, `far_clip`, its film and its
//! sampler), then the sensor plugin itself (see [`crate::camera`]).

use super::Projection;
use crate::camera::{build_projection, SensorInput};
use crate::film::hdrfilm::build_film;
use crate::film::FilmDesc;
use crate::filter::default_filter;
use crate::plugin::xml::Ctx;
use crate::plugin::Result;
use crate::plugin::{Obj, Props};
use crate::sampler::SamplerKind;
use glam::{Affine3A, DMat4};
use std::sync::Arc;

/// A projective sensor with its film and sampler.
#[derive(Clone, Debug)]
pub struct CameraDesc {
    /// Camera to world; the camera looks along local +z with +y up (Mitsuba's convention).
    pub to_world: Affine3A,
    /// The sensor plugin's projection.
    pub projection: Arc<dyn Projection>,
    /// Near clip distance.
    pub near_clip: f32,
    /// Far clip distance.
    pub far_clip: f32,
    /// The film.
    pub film: FilmDesc,
    /// Samples per pixel.
    pub spp: u32,
    /// Sampler seed.
    pub seed: u64,
    /// How a pixel's samples are placed.
    pub sampler: crate::sampler::SamplerKind,
}

/// Builds a `<sensor>`.
pub(crate) fn build_camera<'a, 'i>(ctx: &Ctx<'a, 'i>, obj: Obj<'a, 'i>) -> Result<CameraDesc> {
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    let to_world = p.transform("to_world")?.unwrap_or((DMat4::IDENTITY, obj.node));
    // Mitsuba 3 sensor.cpp: near_clip 1e-2, far_clip 1e4.
    let near_clip = p.float_in("near_clip", 1e-2, |v| v > 0.0, "positive")?;
    let far_clip = p.float_in("far_clip", 1e4, |v| v > near_clip, "greater than near_clip")?;
    // Mitsuba 3 sensor.cpp: the shutter opens at 0 and stays open 0. Nothing moves in a caustic scene
    // (`<animation>` is refused), so the shutter only has to be valid.
    let shutter_open = p.float_in("shutter_open", 0.0, |t| t.is_finite(), "finite")?;
    p.float_in("shutter_close", 0.0, |t| t >= shutter_open && t.is_finite(), "at least shutter_open")?;
    let film = match p.object("film")? {
        Some(f) => build_film(ctx, f)?,
        // Mitsuba 3: hdrfilm 768 x 576 with a Gaussian filter.
        None => crate::film::FilmDesc::new(768, 576, default_filter()),
    };
    let (spp, seed, sampler) = match p.object("sampler")? {
        Some(s) => sampler(ctx, s)?,
        // Mitsuba 3 independent.cpp: 4 samples per pixel, seed 0.
        None => (4, 0, SamplerKind::Independent),
    };
    let input = SensorInput { aspect: film.width as f32 / film.height as f32, to_world };
    let (projection, params) = build_projection(&p, &input)?;
    let mut accepted = vec!["to_world", "near_clip", "far_clip", "shutter_open", "shutter_close"];
    accepted.extend_from_slice(params);
    p.finish(&accepted)?;
    Ok(CameraDesc {
        to_world: Affine3A::from_mat4(to_world.0.as_mat4()),
        projection,
        near_clip,
        far_clip,
        film,
        spp,
        seed,
        sampler,
    })
}

/// `<sampler>`: sample_count and seed. `independent` draws independent numbers; Mitsuba's stratified
/// samplers (`ldsampler`, `stratified`, `multijitter`, `orthogonal`) all become our Owen-scrambled
/// Sobol sampler, which stratifies every dimension at any power-of-two sample count.
fn sampler<'a, 'i>(ctx: &Ctx<'a, 'i>, obj: Obj<'a, 'i>) -> Result<(u32, u64, SamplerKind)> {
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
