//! `area`: Mitsuba 3's area light, a one-sided Lambertian emitter of radiance `radiance` covering its
//! shape, emitting on the side its normal points to (the other side with `flip_normals`).

use super::spherical_piece::SphericalPiece;
use super::{
    Aim, AreaSampler, EmissionSample, LiSample, Light, LightContext, LightPoint, SceneSphere, ShadowTarget, SphereCone,
};
use crate::color::Rgb;
use crate::geometry::{Frame, Geometry, Shape, Sphere, SurfacePoint};
use crate::plugin::Props;
use crate::plugin::Result;
use crate::sampling::{cosine_hemisphere_pdf, square_to_cosine_hemisphere};
use glam::{Vec2, Vec3};
use std::f32::consts::PI;
use std::sync::Arc;

/// What a shape emits.
#[derive(Clone, Debug, PartialEq)]
pub struct AreaEmitterDesc {
    /// Lambertian emitted radiance.
    pub radiance: Rgb,
}

/// An area light on shape `shape` of the scene's geometry.
#[derive(Clone, Debug)]
pub struct AreaLight {
    /// The shape it covers.
    pub shape: u32,
    /// Emitted radiance.
    pub radiance: Rgb,
    /// Uniform area sampling of the shape.
    pub sampler: AreaSampler,
    /// True when the shape's normals are flipped (emission on the other side).
    pub flip: bool,
    /// The shape when it is a sphere, which points outside it sample by the cone it subtends.
    sphere: Option<Sphere>,
}

impl AreaLight {
    /// The light of radiance `radiance` covering `shape`, shape `index` of the scene's geometry.
    pub fn new(index: u32, shape: &Shape, radiance: Rgb, flip: bool) -> Self {
        let sphere = match shape {
            Shape::Sphere(s) => Some(*s),
            _ => None,
        };
        Self { shape: index, radiance, sampler: AreaSampler::new(shape), flip, sphere }
    }

    /// A point uniform in area.
    fn sample_point(&self, geometry: &Geometry, u_pick: f32, u: Vec2) -> LightPoint {
        let s = self.sampler.sample(&geometry.shapes[self.shape as usize], u_pick, u);
        let n = if self.flip { -s.n } else { s.n };
        LightPoint {
            p: s.p,
            p_err: s.p_err,
            n,
            on_surface: true,
            emission: self.radiance,
            pdf_area: 1.0 / self.sampler.area(),
        }
    }
}

impl AreaLight {
    /// The cone the light's sphere subtends at `ctx`, when it is a sphere and `ctx` is outside it.
    fn cone(&self, ctx: &LightContext) -> Option<SphereCone> {
        self.sphere.as_ref().and_then(|s| SphereCone::new(s, ctx.p))
    }
}

impl Light for AreaLight {
    fn plugin(&self) -> &'static str {
        "area"
    }

    /// `pi L A`: the report's equation 13 integrated over the hemisphere and the area.
    fn power(&self) -> Rgb {
        PI * self.sampler.area() * self.radiance
    }

    fn placed(&self, _: SceneSphere) -> Arc<dyn Light> {
        Arc::new(self.clone())
    }

    fn scaled(&self, _: f32) -> Arc<dyn Light> {
        Arc::new(self.clone())
    }

    /// Outside a sphere, a point of the cap it sees, by the cone it subtends ([`SphereCone`]). A rectangle,
    /// or the triangle of a mesh picked by area, by the solid angle it subtends where that is in range
    /// ([`SphericalPiece`]), its density the pick's probability times the piece's. Elsewhere a point
    /// uniform in area: the solid angle of the area element is `dA cos(alpha) / d^2` (the report's
    /// equation 14), so the density of its direction is `d^2 / (A cos(alpha))` (its equation 15).
    fn sample_li(&self, geometry: &Geometry, ctx: &LightContext, u_pick: f32, u: Vec2) -> Option<LiSample> {
        let shape = geometry.shapes.get(self.shape as usize)?;
        let (p, p_err, n, pdf) = match self.cone(ctx) {
            Some(cone) => {
                let s = cone.sample(u);
                (s.p, s.p_err, s.n, Some(cone.pdf()))
            }
            None => {
                let (prim, pick) = self.sampler.pick(u_pick);
                match SphericalPiece::new(shape, prim, ctx) {
                    Some(piece) => {
                        let s = self.sampler.point(shape, prim, piece.sample(u)?)?;
                        (s.p, s.p_err, s.n, Some(pick * piece.pdf(s.p)))
                    }
                    None => {
                        let s = self.sampler.sample(shape, u_pick, u);
                        (s.p, s.p_err, s.n, None)
                    }
                }
            }
        };
        let n = if self.flip { -n } else { n };
        let d = p - ctx.p;
        let dist2 = d.length_squared();
        if !(dist2 > 0.0) || !dist2.is_finite() {
            return None;
        }
        let wi = d / dist2.sqrt();
        let cos_l = -wi.dot(n);
        if !(cos_l > 0.0) {
            return None;
        }
        let pdf = pdf.unwrap_or(1.0 / self.sampler.area() * dist2 / cos_l);
        let target = ShadowTarget::Point { p, p_err, n };
        Some(LiSample { wi, li: self.radiance, pdf, delta: false, target })
    }

    fn pdf_li(&self, geometry: &Geometry, ctx: &LightContext, hit: Option<&SurfacePoint>, _: Vec3) -> f32 {
        let Some(sp) = hit else { return 0.0 };
        if let Some(cone) = self.cone(ctx) {
            return cone.pdf();
        }
        let piece = geometry.shapes.get(self.shape as usize).and_then(|s| SphericalPiece::new(s, sp.prim, ctx));
        if let Some(piece) = piece {
            return self.sampler.pick_pmf(sp.prim) * piece.pdf(sp.p);
        }
        let d = sp.p - ctx.p;
        let cos_l = d.normalize_or_zero().dot(sp.ng).abs();
        if !(cos_l > 0.0) {
            return 0.0;
        }
        d.length_squared() / (self.sampler.area() * cos_l)
    }

    fn emitted(&self, ng: Vec3, w: Vec3) -> Rgb {
        if ng.dot(w) > 0.0 {
            self.radiance
        } else {
            Rgb::ZERO
        }
    }

    /// A uniform point, then a direction cosine-distributed about the emitting normal.
    fn sample_emission(&self, geometry: &Geometry, u_pick: f32, u_pos: Vec2, u_dir: Vec2) -> EmissionSample {
        let point = self.sample_point(geometry, u_pick, u_pos);
        let local = square_to_cosine_hemisphere(u_dir);
        let d = Frame::from_normal(point.n).to_world(local);
        EmissionSample { point, d, pdf_dir: cosine_hemisphere_pdf(local.z), emitted: self.emitted_toward(&point, d) }
    }

    fn aim(&self, geometry: &Geometry, u_pick: f32, u: Vec2) -> Aim {
        if let (Some(sphere), false) = (self.sphere, self.flip) {
            return Aim::FromSphere { sphere, radiance: self.radiance };
        }
        let point = self.sample_point(geometry, u_pick, u);
        Aim::FromPoint { point, horizon: Some(point.n) }
    }

    fn emitted_toward(&self, point: &LightPoint, d: Vec3) -> Rgb {
        point.emission * point.n.dot(d).max(0.0)
    }

    fn radiance_scale(&self, _: f32) -> f32 {
        self.radiance.max_element()
    }

    /// Its whole shape, in world space: the loader rejects emitters inside shape groups.
    fn bounds(&self, geometry: &Geometry) -> Option<super::LightBounds> {
        let shape = geometry.shapes.get(self.shape as usize)?;
        Some(super::bounds::of_shape(shape, super::bounds::scalar_power(self.power()), self.flip))
    }
}

/// Reads an `<emitter type="area">` nested in `shape`. Besides Mitsuba's `radiance` (default 1), caustic
/// accepts `flux`, the total emitted power in watts (the report works in flux), turned into the radiance
/// `flux / (pi A)` of a one-sided Lambertian emitter of area `A`; Mitsuba 3 does not know this parameter.
pub(crate) fn build(p: &Props, shape: &crate::geometry::Shape) -> Result<AreaEmitterDesc> {
    let radiance = match p.child("flux") {
        Some(node) => {
            if p.child("radiance").is_some() {
                return Err(p.ctx.err(node, "give the area emitter either `radiance` or `flux`, not both"));
            }
            let flux = p.color("flux", Vec3::ZERO, |c| c >= 0.0, "at least 0")?;
            let area = AreaSampler::new(shape).area();
            if !(area > 0.0 && area.is_finite()) {
                return Err(p.ctx.err(node, "`flux` needs a shape of non-zero, finite area"));
            }
            flux / (PI * area)
        }
        None => p.color("radiance", Vec3::ONE, |c| c >= 0.0, "at least 0")?,
    };
    p.finish(&["radiance", "flux"])?;
    Ok(AreaEmitterDesc { radiance })
}
