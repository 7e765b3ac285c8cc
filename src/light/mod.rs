//! Light sources: Lambertian area lights on shapes, point lights (isotropic or spot) and distant lights,
//! chosen in proportion to their power.

mod area;
pub(crate) mod directional;
mod emit;
pub(crate) mod environment;
pub(crate) mod spot;

pub use area::AreaSampler;
pub use directional::Directional;
pub use emit::EmissionSample;
pub use environment::Environment;
pub use spot::Spot;

use crate::geometry::{Geometry, Shape};
use crate::scene::desc::Rgb;
use glam::{Vec2, Vec3};
use std::f32::consts::PI;

/// A light.
#[derive(Clone, Debug)]
pub enum Light {
    /// A one-sided Lambertian emitter covering a shape; emits on the side its normal points to.
    Area {
        /// The shape it covers.
        shape: u32,
        /// Emitted radiance.
        radiance: Rgb,
        /// Uniform area sampling of the shape.
        sampler: AreaSampler,
        /// True when the shape's normals are flipped (emission on the other side).
        flip: bool,
    },
    /// A point light: isotropic, or a spot light with an angular falloff.
    Point {
        /// Position.
        position: Vec3,
        /// Radiant intensity, W/sr (on the axis of a spot light).
        intensity: Rgb,
        /// The spot light's profile.
        spot: Option<Spot>,
    },
    /// A distant light from one direction.
    Directional(Directional),
    /// A constant environment.
    Environment(Environment),
}

/// A point chosen on a light.
#[derive(Clone, Copy, Debug)]
pub struct LightPoint {
    /// Position.
    pub p: Vec3,
    /// Rounding-error bound of `p`.
    pub p_err: Vec3,
    /// Unit normal of the emitting side (the travel direction of a distant light); zero for point lights.
    pub n: Vec3,
    /// Radiance leaving an area light on its front side, the (on-axis) intensity of a point light, or the
    /// irradiance of a distant light.
    pub emission: Rgb,
    /// Area-measure density of `p` (1 for point lights, which are Dirac; over its disk for a distant light).
    pub pdf_area: f32,
}

impl Light {
    /// Emitted flux in watts: `pi L A` for a one-sided Lambertian emitter (the report's equation 13
    /// integrated over the hemisphere), `4 pi I` for a point light.
    pub fn power(&self) -> Rgb {
        match self {
            Light::Area { radiance, sampler, .. } => PI * sampler.area() * *radiance,
            Light::Point { intensity, spot: None, .. } => 4.0 * PI * *intensity,
            Light::Point { intensity, spot: Some(s), .. } => s.weighted_solid_angle() * *intensity,
            Light::Directional(d) => d.disk_area() * d.irradiance,
            Light::Environment(e) => e.power(),
        }
    }

    /// True for lights that cannot be hit by a ray.
    pub fn is_delta(&self) -> bool {
        matches!(self, Light::Point { .. } | Light::Directional(_))
    }

    /// A point on the light, uniform in area.
    pub fn sample_point(&self, geometry: &Geometry, u_pick: f32, u: Vec2) -> LightPoint {
        match self {
            Light::Area { shape, radiance, sampler, flip } => {
                let s = sampler.sample(&geometry.shapes[*shape as usize], u_pick, u);
                let n = if *flip { -s.n } else { s.n };
                LightPoint { p: s.p, p_err: s.p_err, n, emission: *radiance, pdf_area: 1.0 / sampler.area() }
            }
            Light::Point { position, intensity, .. } => {
                LightPoint { p: *position, p_err: Vec3::ZERO, n: Vec3::ZERO, emission: *intensity, pdf_area: 1.0 }
            }
            // The centre of the disk facing a uniform direction, which is the point's normal.
            Light::Environment(e) => {
                let d = crate::sampling::square_to_uniform_sphere(u);
                let disk = e.towards(d);
                LightPoint {
                    p: disk.plane_point(Vec2::ZERO),
                    p_err: Vec3::ZERO,
                    n: d,
                    emission: e.radiance,
                    pdf_area: 1.0 / disk.disk_area(),
                }
            }
            Light::Directional(d) => LightPoint {
                p: d.sample_disk(u),
                p_err: Vec3::ZERO,
                n: d.direction,
                emission: d.irradiance,
                pdf_area: 1.0 / d.disk_area(),
            },
        }
    }
}

/// All lights of a scene with the power-proportional selection distribution.
#[derive(Clone, Debug, Default)]
pub struct LightSet {
    /// The lights.
    pub lights: Vec<Light>,
    cdf: Vec<f32>,
    pmf: Vec<f32>,
    /// The only light with power, which [`LightSet::pick`] returns without searching the CDF.
    single: Option<usize>,
}

/// Scalar power used for light selection: the mean over the RGB channels.
fn scalar(c: Rgb) -> f32 {
    (c.x + c.y + c.z) / 3.0
}

impl LightSet {
    /// Builds the selection distribution; lights of zero power are never chosen.
    pub fn new(lights: Vec<Light>) -> Self {
        let powers: Vec<f32> = lights.iter().map(|l| scalar(l.power()).max(0.0)).collect();
        let total: f32 = powers.iter().sum();
        let pmf: Vec<f32> = if total > 0.0 && total.is_finite() {
            powers.iter().map(|p| p / total).collect()
        } else {
            vec![0.0; lights.len()]
        };
        let mut acc = 0.0;
        let cdf = pmf
            .iter()
            .map(|p| {
                acc += p;
                acc
            })
            .collect();
        let mut with_power = (0..pmf.len()).filter(|&i| pmf[i] > 0.0);
        let single = with_power.next().filter(|_| with_power.next().is_none());
        Self { lights, cdf, pmf, single }
    }

    /// The same set, always picking by the CDF (`--no-skip light-pick`).
    pub fn without_shortcut(self) -> Self {
        Self { single: None, ..self }
    }

    /// The light [`LightSet::pick`] returns without a search, when only one light has power.
    pub fn single(&self) -> Option<usize> {
        self.single
    }

    /// True when no light can contribute.
    pub fn is_empty(&self) -> bool {
        self.pmf.iter().all(|&p| p == 0.0)
    }

    /// Picks a light with probability proportional to its power; returns its index, probability and the
    /// remapped uniform number.
    ///
    /// With one light of positive power the search is skipped: its pmf is `p / p = 1` and the lights
    /// before it have CDF 0, so the CDF would return it with `u` itself, clamped as here.
    pub fn pick(&self, u: f32) -> Option<(usize, f32, f32)> {
        if let Some(i) = self.single {
            return Some((i, self.pmf[i], u.clamp(0.0, 1.0 - f32::EPSILON)));
        }
        if self.is_empty() {
            return None;
        }
        let i = self.cdf.partition_point(|&c| c <= u).min(self.cdf.len() - 1);
        let i = (i..self.pmf.len()).chain((0..i).rev()).find(|&j| self.pmf[j] > 0.0)?;
        let lo = if i == 0 { 0.0 } else { self.cdf[i - 1] };
        let remapped = ((u - lo) / self.pmf[i]).clamp(0.0, 1.0 - f32::EPSILON);
        Some((i, self.pmf[i], remapped))
    }

    /// Probability that [`LightSet::pick`] chooses light `i`.
    pub fn pmf(&self, i: usize) -> f32 {
        self.pmf.get(i).copied().unwrap_or(0.0)
    }

    /// Total emitted flux.
    pub fn total_power(&self) -> Rgb {
        self.lights.iter().map(Light::power).sum()
    }
}

/// True when `shape` can carry an area light.
pub fn can_emit(shape: &Shape) -> bool {
    AreaSampler::new(shape).area() > 0.0
}
