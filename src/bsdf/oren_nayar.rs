//! `roughdiffuse`: the Oren-Nayar rough diffuse BRDF, as Mitsuba 0.6's (`reflectance` 0.5, `alpha` 0.2).

use super::lambertian::{diffuse_lobe_pdf, sample_diffuse_lobe};
use super::{Bsdf, BsdfSample, Lobes, ShadingPoint, Textured, Transport};
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{Vec2, Vec3};
use std::f32::consts::{FRAC_1_PI, FRAC_2_PI};
use std::sync::Arc;

/// Below this `sin theta` the azimuth of a direction is undefined (Mitsuba's `Epsilon`).
const SIN_EPS: f32 = 1e-4;
/// Floor of the cosines in the model's tangents, so `f` stays finite on the horizon where it diverges.
const COS_EPS: f32 = 1e-7;

/// Rough diffuse reflection: the full Oren-Nayar model with the interreflection term (Oren and Nayar 1994,
/// equations 27-30), one-sided, sampled cosine-weighted.
///
/// Mitsuba 0.6 maps its Beckmann RMS slope `alpha` to the Oren-Nayar standard deviation
/// `sigma = alpha / sqrt 2`. `alpha = 0` gives exactly the Lambertian `f`. The model can dip below zero for
/// very rough surfaces in forward scattering; `f` is clamped to zero there. Like Mitsuba's, the model is not
/// energy-conserving at grazing view: with white albedo its directional albedo reaches about 1.05
/// (alpha 0.5, `theta_o` near 90 degrees), from the interreflection term.
#[derive(Clone, Debug, PartialEq)]
pub struct OrenNayar {
    /// Albedo.
    pub reflectance: Textured<Rgb>,
    c1: f32,
    /// `sigma^2 / (sigma^2 + 0.09)`, shared by C2 and C3.
    t09: f32,
    c4: f32,
}

/// `s / (s + k)`, which stays 1 for `s = inf` and 0 for `s = 0`.
fn ratio(s: f32, k: f32) -> f32 {
    1.0 / (1.0 + k / s)
}

impl OrenNayar {
    /// An Oren-Nayar BRDF with Mitsuba 0.6's roughness `alpha >= 0` (may be infinite).
    pub fn new(reflectance: impl Into<Textured<Rgb>>, alpha: f32) -> Self {
        debug_assert!(alpha >= 0.0, "alpha must be non-negative, got {alpha}");
        let sigma = alpha * std::f32::consts::FRAC_1_SQRT_2;
        let s2 = sigma * sigma;
        Self {
            reflectance: reflectance.into(),
            c1: 1.0 - 0.5 * ratio(s2, 0.33),
            t09: ratio(s2, 0.09),
            c4: 0.17 * ratio(s2, 0.13),
        }
    }

    fn f(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3) -> Rgb {
        let sin_o = (1.0 - wo.z * wo.z).max(0.0).sqrt();
        let sin_i = (1.0 - wi.z * wi.z).max(0.0).sqrt();
        let cos_phi = if sin_o > SIN_EPS && sin_i > SIN_EPS {
            ((wo.x * wi.x + wo.y * wi.y) / (sin_o * sin_i)).clamp(-1.0, 1.0)
        } else {
            0.0
        };
        let theta_o = wo.z.min(1.0).acos();
        let theta_i = wi.z.min(1.0).acos();
        let alpha = theta_o.max(theta_i);
        let beta = theta_o.min(theta_i);
        // alpha belongs to the direction of smaller cosine, beta to the larger one.
        let (sin_a, cos_a, sin_b, cos_b) =
            if wi.z > wo.z { (sin_o, wo.z, sin_i, wi.z) } else { (sin_i, wi.z, sin_o, wo.z) };
        let tan_b = sin_b / cos_b.max(COS_EPS);
        let t2 = (4.0 * FRAC_1_PI * FRAC_1_PI) * alpha * beta;
        let t3 = FRAC_2_PI * beta;
        let c2 = 0.45 * self.t09 * if cos_phi > 0.0 { sin_a } else { sin_a - t3 * t3 * t3 };
        let c3 = 0.125 * self.t09 * t2 * t2;
        // tan((alpha + beta) / 2) by the half-angle formula.
        let tan_half = (sin_a + sin_b) / (cos_a + cos_b).max(COS_EPS);
        let single = self.c1 + cos_phi * c2 * tan_b + (1.0 - cos_phi.abs()) * c3 * tan_half;
        let double = self.c4 * (1.0 - cos_phi * t3 * t3);
        let rho = self.reflectance.eval(at.uv);
        ((rho * single + rho * rho * double) * FRAC_1_PI).max(Rgb::ZERO)
    }
}

impl Bsdf for OrenNayar {
    fn lobes(&self) -> Lobes {
        Lobes::DIFFUSE
    }

    fn eval(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        if !mask.intersects(Lobes::DIFFUSE) || wo.z <= 0.0 || wi.z <= 0.0 {
            return Rgb::ZERO;
        }
        self.f(at, wo, wi)
    }

    fn pdf(&self, _at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        diffuse_lobe_pdf(wo, wi, mask)
    }

    fn sample(
        &self,
        at: &ShadingPoint,
        wo: Vec3,
        _u_lobe: f32,
        u: Vec2,
        mask: Lobes,
        _mode: Transport,
    ) -> Option<BsdfSample> {
        let (wi, pdf) = sample_diffuse_lobe(wo, u, mask)?;
        let weight = self.f(at, wo, wi) * wi.z / pdf;
        weight.is_finite().then_some(BsdfSample { wi, weight, pdf, lobe: Lobes::DIFFUSE, eta: 1.0 })
    }
}

/// Reads a `<bsdf type="roughdiffuse">`.
pub(crate) fn build(p: &Props, _: &mut super::Nested) -> Result<Arc<dyn Bsdf>> {
    let reflectance = p.texture_color("reflectance", Vec3::splat(0.5), super::unit, "in [0, 1]")?;
    let alpha = p.float_in("alpha", 0.2, |a| a >= 0.0, "at least 0")?;
    p.finish(&["reflectance", "alpha"])?;
    Ok(Arc::new(OrenNayar::new(reflectance, alpha)))
}
