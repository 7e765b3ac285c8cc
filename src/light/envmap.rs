//! `envmap`: Mitsuba 3's environment map, radiance at infinity read from a latitude-longitude image
//! (`filename`, times `scale`, turned by `to_world`).
//!
//! Mapping and lookup as Mitsuba's `envmap.cpp`: the local direction `(sin phi sin theta, cos theta,
//! -cos phi sin theta)` has texture coordinates `(phi / 2 pi, theta / pi)`; pixel column `x` sits at
//! `u = (x + 1/2) / W` and row `y` at `v = y / (H - 1)` (the first row at the +y pole, the last at the -y
//! pole), and radiance is interpolated bilinearly between them, periodically in `u`.
//!
//! Light samples and photons are importance-sampled from a piecewise-constant distribution over the cells
//! between pixel centres: a cell is chosen with probability proportional to its mean luminance times its
//! solid angle (the integral of luminance times `sin theta` over the cell), then a direction uniform in
//! solid angle inside it, so the density is the cell's mean luminance over the map's integral (pbrt-v4's
//! `ImageInfiniteLight`, with the `sin theta` of its equirectangular variant integrated exactly per cell).

use super::{Aim, Directional, EmissionSample, LiSample, Light, LightContext, LightPoint, SceneSphere, ShadowTarget};
use crate::bitmap::Bitmap;
use crate::color::{luminance, Rgb};
use crate::geometry::{Geometry, SurfacePoint};
use crate::plugin::Props;
use crate::plugin::Result;
use crate::sampling::Distribution1d;
use glam::{DMat3, Mat3, Vec2, Vec3};
use std::f32::consts::{PI, TAU};
use std::sync::Arc;

/// The radiance table and its sampling distribution, shared by every copy of the light.
#[derive(Debug)]
pub struct EnvTable {
    /// Columns of the image; the table has one more, repeating the first.
    width: u32,
    /// Rows.
    height: u32,
    /// Radiance (scale applied), `(width + 1) * height`, rows from the +y pole.
    texels: Vec<Rgb>,
    /// Solid angle of the cells of each row.
    cell_solid_angle: Vec<f64>,
    /// Integral of radiance over the sphere.
    radiance_integral: Rgb,
    /// Rows of cells chosen by their summed weight.
    rows: Distribution1d,
    /// Cells of each row.
    columns: Vec<Distribution1d>,
    /// Brightest texel.
    max: f32,
}

impl EnvTable {
    /// The table of a linear-RGB latitude-longitude image of at least 2x3 pixels, multiplied by `scale`.
    pub fn new(image: &Bitmap, scale: f32) -> Self {
        let (w, h) = (image.width, image.height);
        let mut texels = Vec::with_capacity(((w + 1) * h) as usize);
        for y in 0..h {
            texels.extend((0..w).map(|x| image.at(x, y) * scale));
            texels.push(image.at(0, y) * scale);
        }
        let row_cos = |j: u32| (PI * j as f32 / (h - 1) as f32).cos() as f64;
        let (mut cell_solid_angle, mut columns, mut row_weights) = (Vec::new(), Vec::new(), Vec::new());
        let mut radiance_integral = glam::DVec3::ZERO;
        for j in 0..h - 1 {
            let solid_angle = TAU as f64 / w as f64 * (row_cos(j) - row_cos(j + 1)).max(0.0);
            let at = |x: u32, y: u32| texels[(y * (w + 1) + x) as usize].as_dvec3();
            let means: Vec<glam::DVec3> =
                (0..w).map(|i| 0.25 * (at(i, j) + at(i + 1, j) + at(i, j + 1) + at(i + 1, j + 1))).collect();
            let lum: Vec<f64> = means.iter().map(|m| luminance(m.as_vec3()).max(0.0) as f64).collect();
            radiance_integral += means.iter().sum::<glam::DVec3>() * solid_angle;
            row_weights.push(lum.iter().sum::<f64>() * solid_angle);
            columns.push(Distribution1d::new(lum));
            cell_solid_angle.push(solid_angle);
        }
        let max = texels.iter().map(|t| t.max_element()).fold(0.0f32, f32::max);
        Self {
            width: w,
            height: h,
            texels,
            cell_solid_angle,
            radiance_integral: radiance_integral.as_vec3(),
            rows: Distribution1d::new(row_weights),
            columns,
            max,
        }
    }

    /// Radiance along the local direction `d` (unit), bilinear as Mitsuba's `eval_spectrum`.
    pub fn eval(&self, d: Vec3) -> Rgb {
        let (u, v) = direction_to_uv(d);
        let (w, h) = (self.width, self.height);
        let x = (u - 0.5 / w as f32).rem_euclid(1.0) * w as f32;
        let y = v * (h - 1) as f32;
        let (xi, yi) = ((x as u32).min(w - 1), (y as u32).min(h - 2));
        let (fx, fy) = (x - xi as f32, y - yi as f32);
        let at = |x: u32, y: u32| self.texels[(y * (w + 1) + x) as usize];
        let top = (1.0 - fx) * at(xi, yi) + fx * at(xi + 1, yi);
        let bottom = (1.0 - fx) * at(xi, yi + 1) + fx * at(xi + 1, yi + 1);
        (1.0 - fy) * top + fy * bottom
    }

    /// A local direction chosen from the distribution, with its solid-angle density; `None` for a black map.
    pub fn sample(&self, u: Vec2) -> Option<(Vec3, f32)> {
        let (j, uy) = self.rows.sample(u.y)?;
        let (i, ux) = self.columns[j].sample(u.x)?;
        let (w, h) = (self.width, self.height);
        let phi = TAU * ((i as f32 + 0.5 + ux) / w as f32);
        let (c0, c1) = ((PI * j as f32 / (h - 1) as f32).cos(), (PI * (j + 1) as f32 / (h - 1) as f32).cos());
        let cos_theta = (c0 - uy * (c0 - c1)).clamp(-1.0, 1.0);
        let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
        let d = Vec3::new(phi.sin() * sin_theta, cos_theta, -phi.cos() * sin_theta);
        Some((d, self.density(i as u32, j as u32)))
    }

    /// Solid-angle density with which [`EnvTable::sample`] chooses the local direction `d`.
    pub fn pdf(&self, d: Vec3) -> f32 {
        let (u, v) = direction_to_uv(d);
        let (w, h) = (self.width, self.height);
        let i = ((u * w as f32 - 0.5).rem_euclid(w as f32) as u32).min(w - 1);
        let j = ((v * (h - 1) as f32) as u32).min(h - 2);
        self.density(i, j)
    }

    /// Density of the cell `(i, j)`: the probability with which [`EnvTable::sample`] picks it, over its solid
    /// angle (the cell's mean luminance over the map's integral, in the sampler's own numbers).
    fn density(&self, i: u32, j: u32) -> f32 {
        let p = self.rows.pmf(j as usize) * self.columns[j as usize].pmf(i as usize);
        let solid_angle = self.cell_solid_angle[j as usize];
        if p > 0.0 && solid_angle > 0.0 {
            (p / solid_angle) as f32
        } else {
            0.0
        }
    }
}

/// Mitsuba's `direction_to_uv`: `(atan2(x, -z) / 2 pi, acos(y) / pi)`, `u` in `[-1/2, 1/2]`.
fn direction_to_uv(d: Vec3) -> (f32, f32) {
    (d.x.atan2(-d.z) / TAU, d.y.clamp(-1.0, 1.0).acos() / PI)
}

/// An environment map around a scene within `sphere`.
#[derive(Clone, Debug)]
pub struct EnvMap {
    /// The radiance table.
    pub table: Arc<EnvTable>,
    /// Rotation from the map's frame to the world.
    pub to_world: Mat3,
    /// The scene's bounding sphere.
    pub sphere: SceneSphere,
}

impl EnvMap {
    /// Radiance seen looking along the unit world direction `w`.
    fn radiance_from(&self, w: Vec3) -> Rgb {
        self.table.eval(self.to_world.transpose() * w)
    }

    /// A direction towards the map (world space) with its solid-angle density.
    fn sample_wi(&self, u: Vec2) -> Option<(Vec3, f32)> {
        let (d, pdf) = self.table.sample(u)?;
        Some((self.to_world * d, pdf))
    }

    /// The beam of light arriving from `wi`: travelling along `-wi` with its radiance.
    fn beam(&self, wi: Vec3) -> Directional {
        Directional::new(-wi, self.radiance_from(wi), self.sphere)
    }
}

impl Light for EnvMap {
    fn plugin(&self) -> &'static str {
        "envmap"
    }

    /// The radiance over every direction through the disk covering the scene.
    fn power(&self) -> Rgb {
        PI * self.sphere.radius * self.sphere.radius * self.table.radiance_integral
    }

    fn is_environment(&self) -> bool {
        true
    }

    fn placed(&self, sphere: SceneSphere) -> Arc<dyn Light> {
        Arc::new(Self { sphere, ..self.clone() })
    }

    fn scaled(&self, _: f32) -> Arc<dyn Light> {
        Arc::new(self.clone())
    }

    fn sample_li(&self, _: &Geometry, _: &LightContext, _: f32, u: Vec2) -> Option<LiSample> {
        let (wi, pdf) = self.sample_wi(u)?;
        let li = self.radiance_from(wi);
        Some(LiSample { wi, li, pdf, delta: false, target: ShadowTarget::Infinity })
    }

    fn pdf_li(&self, _: &Geometry, _: &LightContext, hit: Option<&SurfacePoint>, wi: Vec3) -> f32 {
        if hit.is_some() {
            0.0
        } else {
            self.table.pdf(self.to_world.transpose() * wi)
        }
    }

    fn radiance_at_infinity(&self, d: Vec3) -> Rgb {
        self.radiance_from(d)
    }

    /// A direction from the distribution, then a uniform point of the disk facing it.
    fn sample_emission(&self, _: &Geometry, _: f32, u_pos: Vec2, u_dir: Vec2) -> EmissionSample {
        let (wi, pdf_dir) = self.sample_wi(u_dir).unwrap_or((Vec3::Y, 0.0));
        let beam = self.beam(wi);
        let point = beam.disk_point(beam.sample_disk(u_pos));
        EmissionSample { point, d: beam.direction, pdf_dir, emitted: beam.irradiance }
    }

    fn aim(&self, _: &Geometry, _: f32, u: Vec2) -> Aim {
        let (wi, pdf_dir) = self.sample_wi(u).unwrap_or((Vec3::Y, 0.0));
        Aim::Parallel { beam: self.beam(wi), pdf_dir }
    }

    fn emitted_toward(&self, point: &LightPoint, _: Vec3) -> Rgb {
        point.emission
    }

    fn radiance_scale(&self, _: f32) -> f32 {
        self.table.max
    }
}

/// Reads a top-level `<emitter type="envmap">`. Pixels that are NaN, infinite or negative are refused
/// (Mitsuba 3 would render them); Mitsuba's `mis_compensation` is read and must be false.
pub(crate) fn build(p: &Props) -> Result<Arc<dyn Light>> {
    let ctx = p.ctx;
    let Some((file, fnode)) = p.string("filename")? else {
        return Err(ctx.err(p.node, "an envmap needs <string name=\"filename\">"));
    };
    let scale = p.float_in("scale", 1.0, |s| s >= 0.0 && s.is_finite(), "a finite number at least 0")?;
    if p.bool_or("mis_compensation", false)? {
        let node = p.child("mis_compensation").unwrap_or(p.node);
        return Err(ctx.attr_err(node, "value", "`mis_compensation` is not supported; leave it false"));
    }
    let to_world = match p.transform("to_world")? {
        None => Mat3::IDENTITY,
        Some((m, node)) => {
            let l = DMat3::from_mat4(m);
            let s = l.x_axis.length();
            let orthogonal =
                (l.transpose() * l - DMat3::IDENTITY * (s * s)).to_cols_array().iter().all(|e| e.abs() < 1e-3 * s * s);
            if !(s > 0.0 && s.is_finite() && orthogonal && l.determinant() > 0.0) {
                return Err(
                    ctx.err(node, "the envmap's `to_world` must be a rotation (it may translate and scale uniformly)")
                );
            }
            (l / s).as_mat3()
        }
    };
    let path = ctx.resolve(&file);
    let image = crate::bitmap::read(&path).map_err(|msg| ctx.attr_err(fnode, "value", msg))?;
    if image.width < 2 || image.height < 3 {
        let msg = format!(
            "the environment map \"{file}\" has {}x{} pixels; it needs at least 2x3",
            image.width, image.height
        );
        return Err(ctx.attr_err(fnode, "value", msg));
    }
    let invalid = |c: &glam::Vec3| !(*c * scale * 4.0).is_finite() || c.min_element() < 0.0;
    let bad = image.pixels.iter().filter(|c| invalid(c)).count();
    if let Some(first) = image.pixels.iter().position(invalid) {
        let (x, y) = (first as u32 % image.width, first as u32 / image.width);
        let c = image.pixels[first];
        let msg = format!(
            "the environment map \"{file}\" has {bad} pixels that are NaN, infinite or negative, the first at ({x}, {y}): {} {} {} (pixels that overflow times `scale` count as infinite)",
            c.x, c.y, c.z
        );
        return Err(ctx.attr_err(fnode, "value", msg));
    }
    p.finish(&["filename", "scale", "to_world", "mis_compensation"])?;
    let table = Arc::new(EnvTable::new(&image, scale));
    Ok(Arc::new(EnvMap { table, to_world, sphere: SceneSphere::default() }))
}
