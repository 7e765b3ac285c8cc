//! The backend-neutral shape description that every accelerator is built from.

use super::instance::{Group, Instance, PlacedShape, NO_INSTANCE};
use super::uv::UvMap;
use super::Aabb;
use glam::{Vec2, Vec3};

/// A triangle mesh in world space.
#[derive(Clone, Debug, Default)]
pub struct TriangleMesh {
    /// Vertex positions.
    pub positions: Vec<Vec3>,
    /// Vertex indices, three per triangle.
    pub indices: Vec<[u32; 3]>,
    /// Optional per-vertex shading normals (same length as `positions`).
    pub normals: Option<Vec<Vec3>>,
    /// Optional per-vertex texture coordinates (same length as `positions`), as Mitsuba stores them
    /// (the OBJ loader's `flip_tex_coords` already applied).
    pub uvs: Option<Vec<Vec2>>,
}

impl TriangleMesh {
    /// The three corners of triangle `i`.
    #[inline]
    pub fn triangle(&self, i: u32) -> [Vec3; 3] {
        let [a, b, c] = self.indices[i as usize];
        [self.positions[a as usize], self.positions[b as usize], self.positions[c as usize]]
    }

    /// Bounds of triangle `i`.
    pub fn triangle_bounds(&self, i: u32) -> Aabb {
        Aabb::from_points(self.triangle(i))
    }

    /// The worst [`super::interaction::triangle_condition`] of its non-degenerate triangles (1 when empty;
    /// triangles indexing past the vertices are left out).
    pub fn worst_condition(&self) -> f32 {
        self.indices
            .iter()
            .filter_map(|t| {
                let [a, b, c] = t.map(|i| self.positions.get(i as usize));
                Some(super::interaction::triangle_condition(*a?, *b?, *c?))
            })
            .filter(|c| c.is_finite())
            .fold(1.0, f32::max)
    }

    /// Surface area of the whole mesh.
    pub fn area(&self) -> f32 {
        (0..self.indices.len() as u32)
            .map(|i| {
                let [a, b, c] = self.triangle(i);
                0.5 * (b - a).cross(c - a).length()
            })
            .sum()
    }
}

/// An analytic sphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    /// Centre.
    pub center: Vec3,
    /// Radius (positive).
    pub radius: f32,
}

impl Sphere {
    /// The point of the sphere with outward unit normal `n`, and its rounding-error bound: the re-projection
    /// error (pbrt-v4 equation 6.24) plus the rounding of the centre offset.
    pub fn point(&self, n: Vec3) -> (Vec3, Vec3) {
        let p = self.center + self.radius * n;
        (p, super::aabb::gamma(5) * (self.radius * n).abs() + super::aabb::gamma(1) * p.abs())
    }
}

/// A parallelogram `origin + u edge_u + v edge_v`, `u, v` in `[0, 1]`, normal `edge_u x edge_v`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quad {
    /// Corner at `u = v = 0`.
    pub origin: Vec3,
    /// Edge along `u`.
    pub edge_u: Vec3,
    /// Edge along `v`.
    pub edge_v: Vec3,
}

impl Quad {
    /// The four corners in order (0,0), (1,0), (1,1), (0,1): the order Embree's quad geometry expects.
    pub fn corners(&self) -> [Vec3; 4] {
        let o = self.origin;
        [o, o + self.edge_u, o + self.edge_u + self.edge_v, o + self.edge_v]
    }

    /// Unnormalised normal; its length is the area.
    pub fn normal(&self) -> Vec3 {
        self.edge_u.cross(self.edge_v)
    }

    /// [`super::interaction::foreign_test_error`] of the two triangles Embree splits the quad into.
    pub fn foreign_test_error(&self) -> f32 {
        let [p0, p1, p2, p3] = self.corners();
        super::interaction::foreign_test_error(p0, p1, p3).max(super::interaction::foreign_test_error(p2, p3, p1))
    }
}

/// One shape of the scene.
#[derive(Clone, Debug)]
pub enum Shape {
    /// A triangle mesh.
    Mesh(TriangleMesh),
    /// An analytic sphere.
    Sphere(Sphere),
    /// An analytic parallelogram.
    Quad(Quad),
}

impl Shape {
    /// Number of primitives the accelerators see.
    pub fn prim_count(&self) -> u32 {
        match self {
            Shape::Mesh(m) => m.indices.len() as u32,
            Shape::Sphere(_) | Shape::Quad(_) => 1,
        }
    }

    /// Bounds of primitive `prim`.
    pub fn prim_bounds(&self, prim: u32) -> Aabb {
        match self {
            Shape::Mesh(m) => m.triangle_bounds(prim),
            Shape::Sphere(s) => Aabb::new(s.center - Vec3::splat(s.radius), s.center + Vec3::splat(s.radius)),
            Shape::Quad(q) => Aabb::from_points(q.corners()),
        }
    }

    /// [`super::interaction::foreign_test_error`] at points of primitive `prim` (zero for spheres, whose
    /// test is ours everywhere).
    pub fn foreign_test_error(&self, prim: u32) -> f32 {
        match self {
            Shape::Mesh(m) => {
                let [a, b, c] = m.triangle(prim);
                super::interaction::foreign_test_error(a, b, c)
            }
            Shape::Quad(q) => q.foreign_test_error(),
            Shape::Sphere(_) => 0.0,
        }
    }

    /// [`Shape::foreign_test_error`] of every primitive, in order.
    pub fn foreign_test_errors(&self) -> Vec<f32> {
        (0..self.prim_count()).map(|p| self.foreign_test_error(p)).collect()
    }

    /// Bounds of the whole shape.
    pub fn bounds(&self) -> Aabb {
        match self {
            Shape::Mesh(m) => Aabb::from_points(m.positions.iter().copied()),
            _ => self.prim_bounds(0),
        }
    }
}

/// Every shape of a scene; the index of a shape is its id in every backend's [`super::Hit`].
///
/// A shape listed in one of the `groups` is in that group's space and is seen only through the
/// `instances` of the group (two-level instancing: groups hold no instances); every other shape is in world
/// space. Per-shape data (materials, precomputed errors) is indexed by shape either way.
#[derive(Clone, Debug, Default)]
pub struct Geometry {
    /// The shapes.
    pub shapes: Vec<Shape>,
    /// Shape groups (Mitsuba's `shapegroup`).
    pub groups: Vec<Group>,
    /// Placements of the groups (Mitsuba's `instance`).
    pub instances: Vec<Instance>,
    /// Per shape, how its texture coordinates are found (indexed like `shapes`; a shape past the end of
    /// the list, as in geometry made without a scene, uses [`UvMap::Primitive`]).
    pub uv_maps: Vec<UvMap>,
    /// Whether surface points get texture coordinates and `dp_du` (else both are zero): they cost about 2%
    /// of a render's instructions, so a scene that reads no texture goes without (see
    /// `SceneDesc::textured`).
    pub with_uv: bool,
}

impl Geometry {
    /// World-space shapes without groups or instances, with their primitives' own texture coordinates.
    pub fn new(shapes: Vec<Shape>) -> Self {
        Self { shapes, groups: Vec::new(), instances: Vec::new(), uv_maps: Vec::new(), with_uv: true }
    }

    /// Indices of the shapes outside every group, in order.
    pub fn top_level(&self) -> Vec<u32> {
        let mut grouped = vec![false; self.shapes.len()];
        for &s in self.groups.iter().flat_map(|g| &g.shapes) {
            if let Some(g) = grouped.get_mut(s as usize) {
                *g = true;
            }
        }
        (0..self.shapes.len() as u32).filter(|&i| !grouped[i as usize]).collect()
    }

    /// Bounds of group `group` in its own space (empty for an unknown group).
    pub fn group_bounds(&self, group: u32) -> Aabb {
        let Some(g) = self.groups.get(group as usize) else { return Aabb::EMPTY };
        g.shapes.iter().filter_map(|&s| self.shapes.get(s as usize)).fold(Aabb::EMPTY, |b, s| b.union(s.bounds()))
    }

    /// World bounds of instance `instance`.
    pub fn instance_bounds(&self, instance: u32) -> Aabb {
        match self.instances.get(instance as usize) {
            Some(i) => i.bounds_to_world(&self.group_bounds(i.group)),
            None => Aabb::EMPTY,
        }
    }

    /// Every shape as it appears in the world: the shapes outside groups, then each instance's shapes.
    pub fn placed(&self) -> Vec<PlacedShape> {
        let mut out: Vec<PlacedShape> =
            self.top_level().into_iter().map(|shape| PlacedShape { shape, instance: NO_INSTANCE }).collect();
        for (i, inst) in self.instances.iter().enumerate() {
            let shapes = self.groups.get(inst.group as usize).map_or(&[][..], |g| &g.shapes[..]);
            out.extend(shapes.iter().map(|&shape| PlacedShape { shape, instance: i as u32 }));
        }
        out
    }

    /// World bounds of a placed shape: those of its mapped vertices (corners for a quad; an ellipsoid's for
    /// a sphere), so a placed shape has the bounds of the same shape written in world space.
    pub fn placed_bounds(&self, p: PlacedShape) -> Aabb {
        let Some(shape) = self.shapes.get(p.shape as usize) else { return Aabb::EMPTY };
        let Some(i) = self.instances.get(p.instance as usize) else { return shape.bounds() };
        match shape {
            Shape::Mesh(m) => i.points_to_world_bounds(m.positions.iter().copied()),
            Shape::Quad(q) => i.points_to_world_bounds(q.corners()),
            Shape::Sphere(s) => i.ellipsoid_bounds(s.center, s.radius),
        }
    }

    /// World bounds of all shapes: those outside groups and every instance.
    pub fn bounds(&self) -> Aabb {
        let top = self.top_level().into_iter().fold(Aabb::EMPTY, |b, s| b.union(self.shapes[s as usize].bounds()));
        (0..self.instances.len() as u32).fold(top, |b, i| b.union(self.instance_bounds(i)))
    }

    /// Total number of primitives stored (a group's primitives count once, however often it is instanced).
    pub fn prim_count(&self) -> usize {
        self.shapes.iter().map(|s| s.prim_count() as usize).sum()
    }
}
