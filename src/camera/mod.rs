//! Cameras: Mitsuba 3's projective sensors, one file per plugin (`perspective`, `thinlens`,
//! `orthographic`), with the film's crop window, reconstruction filter and sampler.
//!
//! Local camera frame (Mitsuba's `lookat`): the camera looks along +z with +y up and +x towards the image's
//! left. Film positions are in pixels of the full film, origin at its top-left corner.

mod orthographic;
mod perspective;
pub(crate) mod sensor;
mod thinlens;

pub use orthographic::Orthographic;
pub use perspective::Perspective;
pub use sensor::CameraDesc;
pub use thinlens::ThinLens;

use crate::film::Crop;
use crate::film::Reconstruction;
use crate::geometry::Ray;
use crate::plugin::Props;
use crate::plugin::Result;
use crate::sampler::SamplerKind;
use glam::{Affine3A, DMat4, Vec2};
use roxmltree::Node;
use std::fmt::Debug;
use std::sync::Arc;

/// How a sensor turns a film position (and a point on its aperture) into a ray.
pub trait Projection: Send + Sync + Debug {
    /// The world-space ray through normalised full-film position `ndc` (in `[0, 1]^2`, x right, y down)
    /// from aperture sample `lens` (in `[0, 1)^2`), started at the near clip plane, and its largest
    /// parameter (the far clip plane).
    fn ray(&self, view: &View, ndc: Vec2, lens: Vec2) -> (Ray, f32);
    /// Whether [`Projection::ray`] reads its aperture sample.
    fn uses_lens(&self) -> bool {
        false
    }
}

/// What every projective sensor shares: its placement and its clip planes.
#[derive(Clone, Copy, Debug)]
pub struct View {
    /// Camera to world.
    pub to_world: Affine3A,
    /// Near clip distance.
    pub near: f32,
    /// Far clip distance.
    pub far: f32,
    /// Full film width over height.
    pub aspect: f32,
}

impl View {
    /// The ray from local `origin` along local `dir` (z > 0) clipped to the near and far planes measured
    /// along the view axis, as Mitsuba's perspective and thin-lens cameras do.
    pub fn clipped(&self, origin: glam::Vec3, dir: glam::Vec3) -> (Ray, f32) {
        let d = dir.normalize();
        let inv_z = 1.0 / d.z;
        let o = self.to_world.transform_point3(origin);
        let d_world = self.to_world.transform_vector3(d).normalize();
        let t_near = self.near * inv_z;
        (Ray::new(o + t_near * d_world, d_world), (self.far - self.near) * inv_z)
    }
}

type Build = fn(&Props, &SensorInput) -> Result<Arc<dyn Projection>>;

/// What a sensor plugin reads besides its own parameters.
pub(crate) struct SensorInput<'a, 'i> {
    /// Film width over height.
    pub aspect: f32,
    /// The `to_world` transform and where it was given (the sensor element when absent).
    pub to_world: (DMat4, Node<'a, 'i>),
}

/// The sensor plugins by name, with the parameters each reads besides the shared `to_world`,
/// `near_clip` and `far_clip`.
const PLUGINS: &[(&str, Build, &[&str])] = &[
    ("perspective", perspective::build, perspective::PARAMS),
    ("thinlens", thinlens::build, thinlens::PARAMS),
    ("orthographic", orthographic::build, &[]),
];

/// Builds the projection of `<sensor type=...>`; also returns the parameters the plugin reads.
pub(crate) fn build_projection(
    p: &Props,
    input: &SensorInput,
) -> Result<(Arc<dyn Projection>, &'static [&'static str])> {
    let Some((_, build, params)) = PLUGINS.iter().find(|(name, _, _)| *name == p.ty) else {
        let names: Vec<&str> = PLUGINS.iter().map(|(n, _, _)| *n).collect();
        let msg = format!("unsupported sensor type \"{}\"; expected one of: {}", p.ty, names.join(", "));
        return Err(p.ctx.attr_err(p.node, "type", msg));
    };
    Ok((build(p, input)?, params))
}

/// Refuses a `to_world` that scales or shears (Mitsuba 3's perspective and thin-lens cameras).
pub(crate) fn require_rigid(p: &Props, input: &SensorInput) -> Result<()> {
    let (m, node) = input.to_world;
    let l = glam::DMat3::from_mat4(m);
    let cols = [l.x_axis, l.y_axis, l.z_axis];
    let rigid = cols.iter().all(|c| (c.length() - 1.0).abs() < 1e-3)
        && [l.x_axis.dot(l.y_axis), l.y_axis.dot(l.z_axis), l.z_axis.dot(l.x_axis)].iter().all(|d| d.abs() < 1e-3);
    if !rigid {
        return Err(p.ctx.err(
            node,
            format!(
                "the {} sensor's `to_world` must not scale or shear (as in Mitsuba 3); use only rotations, translations and lookat",
                p.ty
            ),
        ));
    }
    Ok(())
}

/// Which image axis `fov` spans (Mitsuba's `fov_axis`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum FovAxis {
    /// Horizontal.
    #[default]
    X,
    /// Vertical.
    Y,
    /// The smaller image axis.
    Smaller,
    /// The larger image axis.
    Larger,
    /// The image diagonal.
    Diagonal,
}

/// Horizontal field of view in degrees from Mitsuba's `fov` and `fov_axis` (Mitsuba 3, `parse_fov`).
pub fn horizontal_fov(fov: f32, axis: FovAxis, aspect: f32) -> f32 {
    let (w, h) = (aspect, 1.0);
    let t = (0.5 * fov.to_radians()).tan();
    let tx = match axis {
        FovAxis::X => t,
        FovAxis::Y => t * w / h,
        FovAxis::Smaller if w > h => t * w / h,
        FovAxis::Smaller => t,
        FovAxis::Larger if w > h => t,
        FovAxis::Larger => t * w / h,
        FovAxis::Diagonal => t * w / (w * w + h * h).sqrt(),
    };
    2.0 * tx.atan().to_degrees()
}

/// The horizontal field of view of a perspective or thin-lens sensor: `fov` with `fov_axis`, or
/// `focal_length` (Mitsuba 3's `parse_fov`).
pub(crate) fn parse_fov(p: &Props, aspect: f32) -> Result<f32> {
    let ctx = p.ctx;
    let fov_given = p.child("fov").is_some();
    if fov_given && p.child("focal_length").is_some() {
        return Err(ctx.err(p.node, "give either `fov` or `focal_length`, not both (as Mitsuba 3)"));
    }
    if fov_given {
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
        return Ok(horizontal_fov(fov, axis, aspect));
    }
    // Mitsuba 3 parse_fov: focal_length defaults to "50mm" on 35 mm film, a diagonal field of view.
    let (f, node) = p.string("focal_length")?.map_or(("50mm".to_string(), None), |(s, n)| (s, Some(n)));
    let mm = f.strip_suffix("mm").unwrap_or(&f).trim().parse::<f64>().ok().filter(|v| v.is_finite() && *v > 0.0);
    let Some(mm) = mm else {
        let at = node.unwrap_or(p.node);
        return Err(ctx.attr_err(
            at,
            "value",
            format!("could not parse focal length \"{f}\"; expected \"<x>mm\" with x > 0"),
        ));
    };
    let diag = (36.0f64 * 36.0 + 24.0 * 24.0).sqrt();
    let fov = (2.0 * (diag / (2.0 * mm)).atan()).to_degrees() as f32;
    Ok(horizontal_fov(fov, FovAxis::Diagonal, aspect))
}

/// A camera ready to generate rays: its projection, its film window and its filter's sampler.
#[derive(Clone, Debug)]
pub struct Camera {
    projection: Arc<dyn Projection>,
    view: View,
    /// Full film width.
    pub width: u32,
    /// Full film height.
    pub height: u32,
    /// The window of the film that is rendered.
    pub crop: Crop,
    /// How the film reconstructs pixels from samples (its filter).
    pub reconstruction: Reconstruction,
    /// Width of the ring of pixels around the crop window in which samples are taken too: with the film's
    /// `sample_border` and a filter wider than a pixel, Mitsuba's `ceil(radius - 1/2)`, else 0.
    pub sample_border: u32,
    /// The channels of the output image.
    pub pixel_format: crate::film::PixelFormat,
    /// Samples per pixel (the sensor's `<sampler>`).
    pub spp: u32,
    /// Sampler seed.
    pub seed: u64,
    /// How a pixel's samples are placed.
    pub sampler: SamplerKind,
}

impl Camera {
    /// The camera a scene describes.
    pub fn new(d: &CameraDesc) -> Self {
        let f = &d.film;
        let reconstruction = Reconstruction::of(&f.filter);
        let splats = matches!(reconstruction, Reconstruction::Splat(_));
        let sample_border = if f.sample_border && splats { (f.filter.radius() - 0.5).ceil() as u32 } else { 0 };
        Self {
            projection: d.projection.clone(),
            view: View {
                to_world: d.to_world,
                near: d.near_clip,
                far: d.far_clip,
                aspect: f.width as f32 / f.height as f32,
            },
            width: f.width,
            height: f.height,
            crop: f.crop,
            reconstruction,
            sample_border,
            pixel_format: f.pixel_format,
            spp: d.spp,
            seed: d.seed,
            sampler: d.sampler,
        }
    }

    /// Whether rays read an aperture sample.
    pub fn uses_lens(&self) -> bool {
        self.projection.uses_lens()
    }

    /// The primary ray through film position `film` (pixels of the full film) from aperture sample `lens`,
    /// and its largest parameter (the far clip plane).
    pub fn ray(&self, film: Vec2, lens: Vec2) -> (Ray, f32) {
        let ndc = film / Vec2::new(self.width as f32, self.height as f32);
        self.projection.ray(&self.view, ndc, lens)
    }
}
