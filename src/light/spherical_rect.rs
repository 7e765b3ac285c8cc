//! Uniform sampling of the solid angle a rectangle subtends, and its inverse (Urena, Fajardo and King 2013,
//! "An Area-Preserving Parametrization for Spherical Rectangles", algorithm 1; pbrt-v4's
//! `SampleSphericalRectangle` and `InvertSphericalRectangleSample`).
//!
//! The map runs in `f64`: its angle sums exceed `2 pi` by the solid angle, which `f32` loses (a map error of
//! 1e-3 in `u` at 3e-4 sr); in `f64` it stays below 1e-6 over the whole range (`tests/light_spherical.rs`).

use super::spherical::{angle_between, in_spherical_range};
use glam::{DVec3, Vec2, Vec3};
use std::f64::consts::PI;

/// Largest `|edge_u . edge_v| / |edge_u|^2` accepted as a rectangle: the sampled rectangle, spanned by
/// `edge_u` and the part of `edge_v` orthogonal to it, then differs from the parallelogram by that fraction
/// of its area at most (the shear moves the far edge by `edge_v . edge_u / |edge_u|`); samples are placed
/// on the parallelogram at the rectangle's edge coordinates, so they never leave the light.
pub const RECT_SKEW_TOLERANCE: f32 = 1e-5;

/// The spherical rectangle a rectangle subtends at a point, ready to be sampled uniformly in solid angle.
#[derive(Clone, Copy, Debug)]
pub struct SphericalRect {
    /// The rectangle's corner at `u = (0, 0)` and its edges.
    origin: Vec3,
    edge_u: Vec3,
    edge_v: Vec3,
    /// Unit vectors of the local frame: along `edge_u`, across it in the rectangle's plane, and towards the
    /// receiver's side turned away (the paper's `z`, chosen so that `z0 < 0`).
    x: DVec3,
    y: DVec3,
    z: DVec3,
    /// Local coordinates of the rectangle, receiver at the origin.
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
    z0: f64,
    /// `n0.z` and `n2.z` of the paper's edge-plane normals.
    b0: f64,
    b1: f64,
    /// `2 pi - g2 - g3`, the paper's `k`.
    k: f64,
    /// The solid angle as the sum of the interior angles (`g0 + g1 - k`), which the map spreads `u.x` over.
    angles: f64,
    /// The solid angle as two Van Oosterom-Strackee triangles, accurate for tiny rectangles.
    omega: f64,
}

impl SphericalRect {
    /// The rectangle `origin + s edge_u + t edge_v`, `s, t` in `[0, 1]`, seen from `p`; `None` when `p` lies
    /// in its plane, the rectangle is degenerate, its edges are not orthogonal (within
    /// [`RECT_SKEW_TOLERANCE`]) or its solid angle falls outside the accurate range (`in_spherical_range`).
    pub fn new(p: Vec3, origin: Vec3, edge_u: Vec3, edge_v: Vec3) -> Option<Self> {
        Self::unbounded(p, origin, edge_u, edge_v).filter(|r| in_spherical_range(r.solid_angle()))
    }

    /// [`SphericalRect::new`] without the range check on the solid angle (for measuring the map's accuracy).
    pub fn unbounded(p: Vec3, origin: Vec3, edge_u: Vec3, edge_v: Vec3) -> Option<Self> {
        let (eu, ev) = (edge_u.as_dvec3(), edge_v.as_dvec3());
        let w = eu.length();
        let x = eu / w;
        let v_perp = ev - ev.dot(x) * x;
        let h = v_perp.length();
        if !(w > 0.0 && h > 0.0 && w.is_finite() && h.is_finite())
            || eu.dot(ev).abs() > f64::from(RECT_SKEW_TOLERANCE) * w * w
        {
            return None;
        }
        let y = v_perp / h;
        let d = origin.as_dvec3() - p.as_dvec3();
        let n = x.cross(y);
        let z = if d.dot(n) > 0.0 { -n } else { n };
        let (x0, y0, z0) = (d.dot(x), d.dot(y), d.dot(z));
        if !(z0 < 0.0) || !d.is_finite() {
            return None;
        }
        let (x1, y1) = (x0 + w, y0 + h);
        // Edge-plane normals of the paper, in closed form in the local frame.
        let n0 = DVec3::new(0.0, z0, -y0).normalize();
        let n1 = DVec3::new(-z0, 0.0, x1).normalize();
        let n2 = DVec3::new(0.0, -z0, y1).normalize();
        let n3 = DVec3::new(z0, 0.0, -x0).normalize();
        let (g0, g1) = (angle_between(-n0, n1), angle_between(-n1, n2));
        let (g2, g3) = (angle_between(-n2, n3), angle_between(-n3, n0));
        let k = 2.0 * PI - g2 - g3;
        let omega = rect_solid_angle(x0, x1, y0, y1, z0);
        let rect = Self {
            origin,
            edge_u,
            edge_v,
            x,
            y,
            z,
            x0,
            x1,
            y0,
            y1,
            z0,
            b0: n0.z,
            b1: n2.z,
            k,
            angles: g0 + g1 - k,
            omega,
        };
        (rect.angles > 0.0 && omega > 0.0 && omega.is_finite()).then_some(rect)
    }

    /// Solid angle subtended, in steradians (the sampled directions' density is its inverse).
    pub fn solid_angle(&self) -> f32 {
        self.omega as f32
    }

    /// Unit directions from the receiver to the corners at `u = (0,0), (1,0), (0,1), (1,1)`, the order of
    /// `sampling::cosine_warp_weights`.
    pub fn corners(&self) -> [Vec3; 4] {
        [(self.x0, self.y0), (self.x1, self.y0), (self.x0, self.y1), (self.x1, self.y1)]
            .map(|(a, b)| (a * self.x + b * self.y + self.z0 * self.z).normalize().as_vec3())
    }

    /// The point of the rectangle that `u` maps to; the direction to it is uniform in the solid angle.
    pub fn sample(&self, u: Vec2) -> Vec3 {
        let st = self.sample_st(u);
        self.origin + st.x * self.edge_u + st.y * self.edge_v
    }

    /// [`SphericalRect::sample`] as the point's edge coordinates `(s, t)`.
    pub fn sample_st(&self, u: Vec2) -> Vec2 {
        let (ux, uy) = (f64::from(u.x), f64::from(u.y));
        // Algorithm 1: u.x chooses the sub-rectangle [x0, xu] of solid angle u.x * omega.
        let au = ux * self.angles + self.k;
        let fu = (au.cos() * self.b0 - self.b1) / au.sin();
        let cu = (1.0 / (fu * fu + self.b0 * self.b0).sqrt()).copysign(fu).clamp(-1.0, 1.0);
        let xu = (-(cu * self.z0) / (1.0 - cu * cu).max(0.0).sqrt()).clamp(self.x0, self.x1);
        // u.y is uniform in h = sin(elevation) along the line x = xu.
        let dd = (xu * xu + self.z0 * self.z0).sqrt();
        let h0 = self.y0 / (dd * dd + self.y0 * self.y0).sqrt();
        let h1 = self.y1 / (dd * dd + self.y1 * self.y1).sqrt();
        let hv = h0 + uy * (h1 - h0);
        let yv = if hv * hv < 1.0 { hv * dd / (1.0 - hv * hv).sqrt() } else { self.y1 };
        let yv = yv.clamp(self.y0, self.y1);
        let (s, t) = ((xu - self.x0) / (self.x1 - self.x0), (yv - self.y0) / (self.y1 - self.y0));
        Vec2::new(s.clamp(0.0, 1.0) as f32, t.clamp(0.0, 1.0) as f32)
    }

    /// The `u` that [`SphericalRect::sample`] maps to the point `q` of the rectangle: the fraction of the
    /// solid angle left of `q` and the fraction of `h` below it on its line.
    pub fn invert(&self, q: Vec3) -> Vec2 {
        let d = (q - self.origin).as_dvec3();
        let xu = (self.x0 + d.dot(self.x)).clamp(self.x0, self.x1);
        let yv = (self.y0 + d.dot(self.y)).clamp(self.y0, self.y1);
        let u0 = rect_solid_angle(self.x0, xu, self.y0, self.y1, self.z0) / self.omega;
        let ddsq = xu * xu + self.z0 * self.z0;
        let h = |y: f64| y / (ddsq + y * y).sqrt();
        let (h0, h1) = (h(self.y0), h(self.y1));
        let u1 = if h1 > h0 { (h(yv) - h0) / (h1 - h0) } else { 0.5 };
        Vec2::new(u0.clamp(0.0, 1.0) as f32, u1.clamp(0.0, 1.0) as f32)
    }
}

/// Solid angle of `[x0, x1] x [y0, y1]` in the plane `z = z0` seen from the origin: two triangles by Van
/// Oosterom and Strackee, whose triple products are exactly `|z0| (x1 - x0) (y1 - y0)`.
fn rect_solid_angle(x0: f64, x1: f64, y0: f64, y1: f64, z0: f64) -> f64 {
    let v = |x: f64, y: f64| DVec3::new(x, y, z0);
    let (a, b, c, d) = (v(x0, y0), v(x1, y0), v(x1, y1), v(x0, y1));
    let triple = z0.abs() * (x1 - x0) * (y1 - y0);
    let tri = |a: DVec3, b: DVec3, c: DVec3| {
        let (la, lb, lc) = (a.length(), b.length(), c.length());
        2.0 * triple.atan2(la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la)
    };
    tri(a, b, c) + tri(a, c, d)
}
