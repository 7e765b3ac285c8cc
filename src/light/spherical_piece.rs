//! A rectangle, or one triangle of a mesh, of an area light sampled by the solid angle it subtends at the
//! receiver (pbrt-v4's `BilinearPatch::Sample` and `Triangle::Sample` with a context, section 6.5.4):
//! uniformly, or warped towards the receiver's cosine when it has a normal. Area sampling stays where the
//! solid angle is out of `in_spherical_range`, the receiver lies in the piece's plane, or a quad is not a
//! rectangle.

use super::spherical_tri::{sample_spherical_triangle_unbounded, spherical_triangle_corners};
use super::{in_spherical_range, invert_spherical_triangle_sample, triangle_solid_angle, LightContext, SphericalRect};
use crate::geometry::Shape;
use crate::sampling::{bilinear_pdf, cosine_warp_weights, sample_bilinear};
use glam::{Vec2, Vec3};

/// The spherical polygon a planar piece of an area light subtends at a receiver.
#[derive(Clone, Copy, Debug)]
pub(super) struct SphericalPiece {
    domain: Domain,
    /// Solid angle, in steradians.
    omega: f32,
    /// Corner weights of the receiver-cosine warp, when the receiver has a normal.
    warp: Option<[f32; 4]>,
}

#[derive(Clone, Copy, Debug)]
enum Domain {
    Rect(SphericalRect),
    /// A triangle and the receiver.
    Tri([Vec3; 3], Vec3),
}

impl SphericalPiece {
    /// Primitive `prim` of `shape` seen from `ctx`, when it is sampled by solid angle.
    pub(super) fn new(shape: &Shape, prim: u32, ctx: &LightContext) -> Option<Self> {
        let (domain, omega, corners) = match shape {
            Shape::Quad(q) => {
                let rect = SphericalRect::new(ctx.p, q.origin, q.edge_u, q.edge_v)?;
                (Domain::Rect(rect), rect.solid_angle(), rect.corners())
            }
            Shape::Mesh(m) if (prim as usize) < m.indices.len() => {
                let tri = m.triangle(prim);
                let omega = triangle_solid_angle(tri, ctx.p);
                if !in_spherical_range(omega) {
                    return None;
                }
                (Domain::Tri(tri, ctx.p), omega, spherical_triangle_corners(tri, ctx.p))
            }
            _ => return None,
        };
        let warp = (ctx.n != Vec3::ZERO).then(|| cosine_warp_weights(ctx.n, corners));
        Some(Self { domain, omega, warp })
    }

    /// The coordinates (`AreaSampler::point`'s) of the point `u` maps to.
    pub(super) fn sample(&self, u: Vec2) -> Option<Vec2> {
        let u = self.warp.map_or(u, |w| sample_bilinear(u, w));
        match self.domain {
            Domain::Rect(rect) => Some(rect.sample_st(u)),
            Domain::Tri(tri, p) => sample_spherical_triangle_unbounded(tri, p, u).map(|b| Vec2::new(b.y, b.z)),
        }
    }

    /// Solid-angle density of the direction towards the point `q` of the piece: the warp's density at the
    /// `u` that maps to `q`, over the solid angle. Light samples and hits take it from the point alike, so
    /// that the two agree.
    pub(super) fn pdf(&self, q: Vec3) -> f32 {
        let Some(w) = self.warp else { return 1.0 / self.omega };
        let u = match self.domain {
            Domain::Rect(rect) => rect.invert(q),
            Domain::Tri(tri, p) => invert_spherical_triangle_sample(tri, p, (q - p).normalize_or_zero()),
        };
        bilinear_pdf(u, w) / self.omega
    }
}
