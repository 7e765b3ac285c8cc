//! Microfacet normal distributions, Mitsuba 3's `MicrofacetDistribution`: Beckmann and GGX
//! (Trowbridge-Reitz), anisotropic, with Smith's separable shadowing-masking and two sampling strategies.
//!
//! Directions are in the local shading frame (`z` the macro-normal, `x` the direction of `alpha_u`). `v` in
//! [`Microfacet::sample`] and [`Microfacet::pdf`] is the direction the normals are seen from: the viewer's
//! `wo` of a BSDF (Mitsuba's `wi`). With `sample_visible` the normals are drawn from the distribution of
//! normals visible from `v`, `D_v(m) = G1(v, m) max(0, v.m) D(m) / cos theta_v` (Heitz and d'Eon 2014),
//! else from `D(m) cos theta_m` (Walter et al. 2007).

use super::{ShadingPoint, Textured};
use crate::plugin::Props;
use crate::plugin::Result;
use crate::special::{erf, erfinv};
use glam::{Vec2, Vec3};
use std::f32::consts::{PI, TAU};

/// Smallest roughness: Mitsuba clamps smaller ones to it.
pub const MIN_ALPHA: f32 = 1e-4;

/// Which normal distribution function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MicrofacetType {
    /// Beckmann: the slopes of a Gaussian random surface (Walter et al. 2007, equation 25).
    Beckmann,
    /// GGX, or Trowbridge-Reitz: a longer tail (Walter et al. 2007, equation 33).
    Ggx,
}

impl MicrofacetType {
    /// The type of a Mitsuba `distribution` name (case-insensitive, as Mitsuba lowercases it).
    pub fn from_name(name: &str) -> Option<Self> {
        match name.to_ascii_lowercase().as_str() {
            "beckmann" => Some(Self::Beckmann),
            "ggx" => Some(Self::Ggx),
            _ => None,
        }
    }
}

/// An anisotropic microfacet distribution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Microfacet {
    /// The distribution function.
    pub kind: MicrofacetType,
    /// Roughness along the frame's `x` axis (the tangent).
    pub alpha_u: f32,
    /// Roughness along the frame's `y` axis (the bitangent).
    pub alpha_v: f32,
    /// Sample the visible normals (true) or the whole distribution `D(m) cos theta_m` (false).
    pub sample_visible: bool,
}

impl Microfacet {
    /// The distribution; roughness below [`MIN_ALPHA`] is raised to it, as Mitsuba does.
    pub fn new(kind: MicrofacetType, alpha_u: f32, alpha_v: f32, sample_visible: bool) -> Self {
        Self { kind, alpha_u: alpha_u.max(MIN_ALPHA), alpha_v: alpha_v.max(MIN_ALPHA), sample_visible }
    }

    /// `D(m)`: the density of microfacet normals per projected area (zero below the horizon).
    pub fn d(&self, m: Vec3) -> f32 {
        let (au, av) = (self.alpha_u, self.alpha_v);
        let cos2 = m.z * m.z;
        let (x, y) = (m.x / au, m.y / av);
        let result = match self.kind {
            // Walter et al. 2007, equation 25, anisotropic.
            MicrofacetType::Beckmann => (-(x * x + y * y) / cos2).exp() / (PI * au * av * cos2 * cos2),
            // Walter et al. 2007, equation 33, anisotropic.
            MicrofacetType::Ggx => {
                let t = x * x + y * y + cos2;
                1.0 / (PI * au * av * t * t)
            }
        };
        // As Mitsuba: values too small to matter (and every value below the horizon) are zero.
        if result * m.z > 1e-20 {
            result
        } else {
            0.0
        }
    }

    /// Smith's masking of microfacets with normal `m` seen from `v`: zero when `v` sees the back of `m`.
    pub fn g1(&self, v: Vec3, m: Vec3) -> f32 {
        if v.dot(m) * v.z <= 0.0 {
            return 0.0;
        }
        let xy = (self.alpha_u * v.x).powi(2) + (self.alpha_v * v.y).powi(2);
        if xy == 0.0 {
            return 1.0;
        }
        let tan2 = xy / (v.z * v.z);
        match self.kind {
            // Walter et al. 2007, equation 27: the rational fit of Beckmann's G1 (error below 0.35%).
            MicrofacetType::Beckmann => {
                let a = 1.0 / tan2.sqrt();
                if a >= 1.6 {
                    1.0
                } else {
                    (3.535 * a + 2.181 * a * a) / (1.0 + 2.276 * a + 2.577 * a * a)
                }
            }
            // Walter et al. 2007, equation 34.
            MicrofacetType::Ggx => 2.0 / (1.0 + (1.0 + tan2).sqrt()),
        }
    }

    /// Smith's separable shadowing-masking `G1(a, m) G1(b, m)` (Walter et al. 2007, equation 23).
    pub fn g(&self, a: Vec3, b: Vec3, m: Vec3) -> f32 {
        self.g1(a, m) * self.g1(b, m)
    }

    /// Solid-angle density of normal `m` from [`Microfacet::sample`] seen from `v`.
    pub fn pdf(&self, v: Vec3, m: Vec3) -> f32 {
        if self.sample_visible {
            // Heitz and d'Eon 2014, equation 2.
            if v.z <= 0.0 {
                return 0.0;
            }
            self.d(m) * self.g1(v, m) * v.dot(m).abs() / v.z
        } else {
            self.d(m) * m.z
        }
    }

    /// A microfacet normal seen from `v` (which must lie above the surface when sampling visible normals)
    /// and its density ([`Microfacet::pdf`]); `u` in the unit square.
    pub fn sample(&self, v: Vec3, u: Vec2) -> (Vec3, f32) {
        let m = if self.sample_visible { self.sample_visible_normal(v, u) } else { self.sample_all(u) };
        (m, self.pdf(v, m))
    }

    /// Solid-angle density of `wi` when it is `wo` mirrored about a normal [`Microfacet::sample`] draws seen
    /// from `wo`, both above the surface: the normal's density times the Jacobian of reflection `1 / (4 wi.h)`
    /// (Walter et al. 2007, equation 14).
    pub fn reflection_pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return 0.0;
        }
        let h = (wo + wi).normalize();
        let (oh, ih) = (wo.dot(h), wi.dot(h));
        if !(oh > 0.0 && ih > 0.0) {
            return 0.0;
        }
        if self.sample_visible {
            self.d(h) * self.g1(wo, h) / (4.0 * wo.z)
        } else {
            self.pdf(wo, h) / (4.0 * ih)
        }
    }

    /// `wo` (above the surface) mirrored about a normal drawn by [`Microfacet::sample`]: the direction, the
    /// normal and the direction's density ([`Microfacet::reflection_pdf`]); `None` below the surface.
    pub fn sample_reflection(&self, wo: Vec3, u: Vec2) -> Option<(Vec3, Vec3, f32)> {
        let (m, pdf_m) = self.sample(wo, u);
        let om = wo.dot(m);
        let wi = 2.0 * om * m - wo;
        (pdf_m > 0.0 && om > 0.0 && wi.z > 0.0).then(|| (wi, m, pdf_m / (4.0 * om)))
    }

    /// A normal from `D(m) cos theta_m`: the azimuth, then the polar angle from the inverted marginal
    /// (Walter et al. 2007, equations 28-29 and 35-36, with the anisotropic azimuth
    /// `tan phi = alpha_v / alpha_u tan(2 pi u)`).
    fn sample_all(&self, u: Vec2) -> Vec3 {
        let (au, av) = (self.alpha_u, self.alpha_v);
        let (sin_phi, cos_phi) = (TAU * u.y).sin_cos();
        // Same quadrant as 2 pi u, scaled by the roughness along each axis.
        let dir = Vec2::new(au * cos_phi, av * sin_phi).normalize();
        // Roughness along the sampled azimuth.
        let alpha2 = 1.0 / ((dir.x / au).powi(2) + (dir.y / av).powi(2));
        let tan2 = match self.kind {
            MicrofacetType::Beckmann => -alpha2 * (1.0 - u.x).ln(),
            MicrofacetType::Ggx => alpha2 * u.x / (1.0 - u.x),
        };
        let cos_theta = 1.0 / (1.0 + tan2).sqrt();
        let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
        Vec3::new(dir.x * sin_theta, dir.y * sin_theta, cos_theta)
    }

    /// A normal from the distribution of normals visible from `v`.
    fn sample_visible_normal(&self, v: Vec3, u: Vec2) -> Vec3 {
        let (au, av) = (self.alpha_u, self.alpha_v);
        match self.kind {
            MicrofacetType::Ggx => ggx_visible(v, au, av, u),
            MicrofacetType::Beckmann => {
                // Heitz and d'Eon 2014, section 4: stretch to roughness 1, sample the slopes there, rotate
                // and unstretch.
                let s = Vec3::new(au * v.x, av * v.y, v.z).normalize();
                let r = s.truncate().length();
                let (cos_phi, sin_phi) = if r > 0.0 { (s.x / r, s.y / r) } else { (1.0, 0.0) };
                let slope = beckmann_visible_slopes_11(s.z, u);
                let sx = (cos_phi * slope.x - sin_phi * slope.y) * au;
                let sy = (sin_phi * slope.x + cos_phi * slope.y) * av;
                Vec3::new(-sx, -sy, 1.0).normalize()
            }
        }
    }
}

/// A GGX normal visible from `v` (Heitz 2018, "Sampling the GGX Distribution of Visible Normals", listing 1):
/// the hemisphere configuration of roughness 1, where visible normals are uniform on the projected disk of
/// half a sphere, sampled as a disk warped onto that projection; then unstretched.
fn ggx_visible(v: Vec3, au: f32, av: f32, u: Vec2) -> Vec3 {
    let vh = Vec3::new(au * v.x, av * v.y, v.z).normalize();
    let len2 = vh.x * vh.x + vh.y * vh.y;
    let t1 = if len2 > 0.0 { Vec3::new(-vh.y, vh.x, 0.0) / len2.sqrt() } else { Vec3::X };
    let t2 = vh.cross(t1);
    // A uniform disk point, squeezed onto the part of the disk the visible half-sphere projects to.
    let d = crate::sampling::square_to_disk(u);
    let s = 0.5 * (1.0 + vh.z);
    let p1 = d.x;
    let p2 = (1.0 - s) * (1.0 - p1 * p1).max(0.0).sqrt() + s * d.y;
    let nh = p1 * t1 + p2 * t2 + (1.0 - p1 * p1 - p2 * p2).max(0.0).sqrt() * vh;
    Vec3::new(au * nh.x, av * nh.y, nh.z.max(0.0)).normalize()
}

/// Slopes of Beckmann normals of roughness 1 visible from a direction at `cos_theta` from the normal, in the
/// frame where that direction has azimuth 0 (Jakob 2014, "An Improved Visible Normal Sampling Routine for
/// the Beckmann Distribution"): the first slope inverts its marginal CDF by Newton's method in the `erf`
/// domain, the second is an independent Gaussian slope.
fn beckmann_visible_slopes_11(cos_theta: f32, u: Vec2) -> Vec2 {
    let c = (cos_theta as f64).clamp(-1.0, 1.0);
    let tan = (1.0 - c * c).max(0.0).sqrt() / c;
    let cot = 1.0 / tan;
    let inv_sqrt_pi = 1.0 / std::f64::consts::PI.sqrt();
    let u = (u.as_dvec2()).clamp(glam::DVec2::splat(1e-6), glam::DVec2::splat(1.0 - 1e-6));
    // In t = erf(slope) the unnormalised CDF is 1 + t + tan / sqrt(pi) exp(-slope^2), for slopes up to cot.
    let t_max = erf(cot);
    let tail = if tan > 0.0 { inv_sqrt_pi * tan * (-cot * cot).exp() } else { 0.0 };
    let target = u.x * (1.0 + t_max + tail);
    // Start from the exact solution at grazing view, the most nonlinear case.
    let mut t = t_max - (t_max + 1.0) * erf((-u.x.ln()).sqrt());
    for _ in 0..6 {
        let slope = erfinv(t);
        let value = 1.0 + t + inv_sqrt_pi * tan * (-slope * slope).exp() - target;
        let derivative = 1.0 - slope * tan;
        let step = value / derivative;
        if !step.is_finite() {
            break;
        }
        t = (t - step).clamp(-1.0 + 1e-12, t_max.min(1.0 - 1e-12));
        if step.abs() < 1e-12 {
            break;
        }
    }
    Vec2::new(erfinv(t) as f32, erfinv(2.0 * u.y - 1.0) as f32)
}

/// A microfacet distribution whose roughness may vary over the surface, as Mitsuba's rough BSDFs hold it:
/// `alpha_u` and `alpha_v` are float textures, and the distribution at a point is [`Roughness::at`].
#[derive(Clone, Debug, PartialEq)]
pub struct Roughness {
    /// The distribution function.
    pub kind: MicrofacetType,
    /// Roughness along the tangent.
    pub alpha_u: Textured<f32>,
    /// Roughness along the bitangent.
    pub alpha_v: Textured<f32>,
    /// Sample the visible normals.
    pub sample_visible: bool,
}

impl Roughness {
    /// The distribution at `at`.
    #[inline]
    pub fn at(&self, at: &ShadingPoint) -> Microfacet {
        Microfacet::new(self.kind, self.alpha_u.eval(at.uv), self.alpha_v.eval(at.uv), self.sample_visible)
    }

    /// The parameters [`Roughness::read`] reads.
    pub(crate) const PARAMS: [&'static str; 5] = ["distribution", "alpha", "alpha_u", "alpha_v", "sample_visible"];

    /// Reads Mitsuba's `distribution` (default `beckmann`), `sample_visible` (default true) and either
    /// `alpha` or both of `alpha_u` and `alpha_v` (default 0.1), each a positive float or a float texture.
    pub(crate) fn read(p: &Props) -> Result<Self> {
        let kind = match p.string("distribution")? {
            None => MicrofacetType::Beckmann,
            Some((name, n)) => MicrofacetType::from_name(&name).ok_or_else(|| {
                p.ctx.attr_err(n, "value", format!("unknown distribution \"{name}\"; expected \"beckmann\" or \"ggx\""))
            })?,
        };
        let alpha = |name: &str| p.texture_float(name, 0.1, |a| a > 0.0, "positive");
        let (has_u, has_v) = (p.given("alpha_u"), p.given("alpha_v"));
        let (alpha_u, alpha_v) = match (p.given("alpha"), has_u.or(has_v)) {
            (Some(_), Some(n)) => return Err(p.ctx.err(n, "give either `alpha` or `alpha_u` and `alpha_v`, not both")),
            (_, None) => {
                let a = alpha("alpha")?;
                (a.clone(), a)
            }
            (None, Some(n)) if has_u.is_none() || has_v.is_none() => {
                return Err(p.ctx.err(n, "`alpha_u` and `alpha_v` must be given together"));
            }
            (None, Some(_)) => (alpha("alpha_u")?, alpha("alpha_v")?),
        };
        let sample_visible = p.bool_or("sample_visible", true)?;
        if alpha_u != alpha_v {
            // Anisotropy follows the tangent dp_du.
            p.ctx.textures.need_uv();
        }
        Ok(Self { kind, alpha_u, alpha_v, sample_visible })
    }
}

impl From<Microfacet> for Roughness {
    fn from(m: Microfacet) -> Self {
        Self { kind: m.kind, alpha_u: m.alpha_u.into(), alpha_v: m.alpha_v.into(), sample_visible: m.sample_visible }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both distributions are normalised: `integral D(m) cos theta_m dm = 1` (Walter et al. 2007, equation 4),
    /// by midpoint quadrature in `(cos theta, phi)`.
    #[test]
    fn projected_area_is_one() {
        for kind in [MicrofacetType::Beckmann, MicrofacetType::Ggx] {
            for (au, av) in [(0.3, 0.3), (0.2, 0.6), (0.9, 0.5)] {
                let d = Microfacet::new(kind, au, av, true);
                let (nz, np) = (2000, 400);
                let mut sum = 0.0f64;
                for i in 0..nz {
                    let z = (i as f64 + 0.5) / nz as f64;
                    for j in 0..np {
                        let phi = (j as f64 + 0.5) / np as f64 * std::f64::consts::TAU;
                        let r = (1.0 - z * z).sqrt();
                        let m = Vec3::new((r * phi.cos()) as f32, (r * phi.sin()) as f32, z as f32);
                        sum += d.d(m) as f64 * z;
                    }
                }
                let integral = sum / nz as f64 * std::f64::consts::TAU / np as f64;
                assert!((integral - 1.0).abs() < 2e-3, "{kind:?} {au} {av}: {integral}");
            }
        }
    }

    #[test]
    fn names() {
        assert_eq!(MicrofacetType::from_name("GGX"), Some(MicrofacetType::Ggx));
        assert_eq!(MicrofacetType::from_name("beckmann"), Some(MicrofacetType::Beckmann));
        assert_eq!(MicrofacetType::from_name("phong"), None);
    }
}
