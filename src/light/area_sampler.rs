//! Uniform sampling of points on shapes by area.

use crate::geometry::aabb::gamma;
use crate::geometry::{Quad, Shape, TriangleMesh};
use crate::sampling::{square_to_triangle, square_to_uniform_sphere};
use glam::{Vec2, Vec3};

/// A sampled surface point.
#[derive(Clone, Copy, Debug)]
pub struct AreaSample {
    /// Position.
    pub p: Vec3,
    /// Rounding-error bound of `p`.
    pub p_err: Vec3,
    /// Unit normal (winding for meshes and quads, outwards for spheres).
    pub n: Vec3,
}

/// Precomputed area distribution of one shape.
#[derive(Clone, Debug)]
pub struct AreaSampler {
    area: f32,
    /// Cumulative triangle areas, normalised, for meshes.
    tri_cdf: Vec<f32>,
    /// Per primitive, the offset Embree's own tests need (see `geometry::foreign_test_error`).
    test_errors: Vec<f32>,
}

impl AreaSampler {
    /// The area distribution of `shape`.
    pub fn new(shape: &Shape) -> Self {
        match shape {
            Shape::Mesh(m) => {
                let mut acc = 0.0f64;
                let mut cdf: Vec<f32> = Vec::with_capacity(m.indices.len());
                for i in 0..m.indices.len() as u32 {
                    let [a, b, c] = m.triangle(i);
                    let area = 0.5 * (b - a).cross(c - a).length() as f64;
                    acc += if area.is_finite() { area } else { 0.0 };
                    cdf.push(acc as f32);
                }
                if acc > 0.0 {
                    cdf.iter_mut().for_each(|c| *c = (*c as f64 / acc) as f32);
                }
                Self { area: acc as f32, tri_cdf: cdf, test_errors: shape.foreign_test_errors() }
            }
            Shape::Sphere(s) => Self {
                area: 4.0 * std::f32::consts::PI * s.radius * s.radius,
                tri_cdf: Vec::new(),
                test_errors: Vec::new(),
            },
            Shape::Quad(q) => {
                Self { area: q.normal().length(), tri_cdf: Vec::new(), test_errors: shape.foreign_test_errors() }
            }
        }
    }

    /// Total area.
    pub fn area(&self) -> f32 {
        self.area
    }

    /// A point uniform in area; `u_pick` chooses the triangle of a mesh.
    pub fn sample(&self, shape: &Shape, u_pick: f32, u: Vec2) -> AreaSample {
        match shape {
            Shape::Mesh(m) => self.mesh_point(m, self.pick(u_pick).0, square_to_triangle(u)),
            Shape::Sphere(s) => {
                let n = square_to_uniform_sphere(u);
                let (p, p_err) = s.point(n);
                AreaSample { p, p_err, n }
            }
            Shape::Quad(q) => self.quad_point(q, u),
        }
    }

    /// The triangle of a mesh that `u_pick` chooses, in proportion to its area, and the probability of that
    /// choice (`(0, 1)` for shapes of one primitive).
    pub fn pick(&self, u_pick: f32) -> (u32, f32) {
        if self.tri_cdf.is_empty() {
            return (0, 1.0);
        }
        let i = self.tri_cdf.partition_point(|&c| c <= u_pick).min(self.tri_cdf.len() - 1);
        (i as u32, self.pick_pmf(i as u32))
    }

    /// The probability with which [`AreaSampler::pick`] chooses primitive `prim`.
    pub fn pick_pmf(&self, prim: u32) -> f32 {
        let i = prim as usize;
        if self.tri_cdf.is_empty() {
            return f32::from(i == 0);
        }
        let lo = if i == 0 { 0.0 } else { self.tri_cdf.get(i - 1).copied().unwrap_or(1.0) };
        self.tri_cdf.get(i).map_or(0.0, |hi| hi - lo)
    }

    /// The point of primitive `prim` at `coords`: barycentrics `(b1, b2)` of a mesh triangle's second and
    /// third vertices, or a quad's edge coordinates `(s, t)`; `None` for a sphere.
    pub fn point(&self, shape: &Shape, prim: u32, coords: Vec2) -> Option<AreaSample> {
        match shape {
            Shape::Mesh(m) => Some(self.mesh_point(m, prim, coords)),
            Shape::Quad(q) => Some(self.quad_point(q, coords)),
            Shape::Sphere(_) => None,
        }
    }

    fn mesh_point(&self, m: &TriangleMesh, prim: u32, bc: Vec2) -> AreaSample {
        let [a, b, c] = m.triangle(prim);
        let b0 = 1.0 - bc.x - bc.y;
        let p = b0 * a + bc.x * b + bc.y * c;
        let p_err = gamma(7) * ((b0 * a).abs() + (bc.x * b).abs() + (bc.y * c).abs())
            + Vec3::splat(self.test_errors.get(prim as usize).copied().unwrap_or(0.0));
        AreaSample { p, p_err, n: (b - a).cross(c - a).normalize_or_zero() }
    }

    fn quad_point(&self, q: &Quad, u: Vec2) -> AreaSample {
        let p = q.origin + u.x * q.edge_u + u.y * q.edge_v;
        let p_err = gamma(4) * (q.origin.abs() + (u.x * q.edge_u).abs() + (u.y * q.edge_v).abs())
            + Vec3::splat(self.test_errors.first().copied().unwrap_or(0.0));
        AreaSample { p, p_err, n: q.normal().normalize_or_zero() }
    }
}
