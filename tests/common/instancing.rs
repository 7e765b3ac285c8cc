//! Instanced test geometry (shape groups placed by random affine maps) and its flattened twin: the same
//! shapes mapped into world space one by one.

use super::accel::{load_mesh, point_in, random_dir};
use super::rng;
use caustic::geometry::{Geometry, Group, Instance, ObjectMap, PlacedShape, Quad, Shape, Sphere, TriangleMesh, UvMap};
use glam::{DMat4, DVec3, Mat4, Vec3};
use rand::Rng;
use rand_pcg::Pcg64;

/// A random affine map: a non-uniform scale in `[0.4, 1.8]` per axis (the same on every axis when
/// `similar`, negative on one axis when `mirror`), a random rotation, and a translation in `[-7, 7]^3`.
fn random_map(r: &mut Pcg64, similar: bool, mirror: bool) -> DMat4 {
    let s = r.random_range(0.4..1.8);
    let mut scale =
        if similar { DVec3::splat(s) } else { DVec3::new(s, r.random_range(0.4..1.8), r.random_range(0.4..1.8)) };
    if mirror {
        scale.y = -scale.y;
    }
    let axis = random_dir(r).as_dvec3();
    let angle = r.random_range(0.0..std::f64::consts::TAU);
    let t = point_in(r, Vec3::splat(-7.0), Vec3::splat(7.0)).as_dvec3();
    DMat4::from_translation(t) * DMat4::from_axis_angle(axis, angle) * DMat4::from_scale(scale)
}

/// A floor quad and a sphere outside groups; a mesh group (Suzanne, 968 triangles, over a quad) placed 4
/// times (once mirrored) and a sphere group (three spheres and a small quad) placed 4 times, all with
/// rotations, scales and translations. With `similar_spheres` the sphere group's instances scale uniformly
/// (so the scene can be flattened, [`flattened`]); otherwise non-uniformly (its spheres become ellipsoids).
pub fn instanced(seed: u64, similar_spheres: bool) -> Geometry {
    let mut r = rng(seed);
    let floor = Quad { origin: Vec3::new(-12.0, -9.0, -12.0), edge_u: Vec3::Z * 24.0, edge_v: Vec3::X * 24.0 };
    let mut shapes = vec![Shape::Quad(floor), Shape::Sphere(Sphere { center: Vec3::new(0.5, 0.3, -0.2), radius: 1.2 })];
    // Group 0: Suzanne above a quad.
    shapes.push(Shape::Mesh(load_mesh("suzanne.obj")));
    shapes.push(Shape::Quad(Quad {
        origin: Vec3::new(-1.5, -1.2, -1.5),
        edge_u: Vec3::new(0.0, 0.2, 3.0),
        edge_v: Vec3::new(3.0, 0.0, 0.0),
    }));
    // Group 1: three spheres and a small quad.
    shapes.push(Shape::Sphere(Sphere { center: Vec3::ZERO, radius: 1.0 }));
    shapes.push(Shape::Sphere(Sphere { center: Vec3::new(1.6, 0.4, 0.0), radius: 0.5 }));
    shapes.push(Shape::Sphere(Sphere { center: Vec3::new(-0.9, 1.1, 0.6), radius: 0.3 }));
    shapes.push(Shape::Quad(Quad { origin: Vec3::new(-1.0, -1.5, 1.2), edge_u: Vec3::X * 2.0, edge_v: Vec3::Y }));
    let groups = vec![Group { shapes: vec![2, 3] }, Group { shapes: vec![4, 5, 6, 7] }];
    let mut instances = Vec::new();
    for k in 0..4 {
        let m = random_map(&mut r, false, k == 3);
        instances.push(Instance::new(0, &m).expect("invertible"));
        let m = random_map(&mut r, similar_spheres, false);
        instances.push(Instance::new(1, &m).expect("invertible"));
    }
    Geometry { shapes, groups, instances, ..Geometry::new(Vec::new()) }
}

/// The world-space copy of every placed shape of `g`, in the order of [`Geometry::placed`] (so shape `k`
/// of the copy is placed shape `k`). Panics on a sphere whose instance does not map it to a sphere. An
/// instanced sphere's texture coordinates come from its group's space, so its copy gets the object space
/// of the instance's map (the instances of `g` carry no other parameterisation).
pub fn flattened(g: &Geometry) -> Geometry {
    let placed = g.placed();
    let shapes = placed.iter().map(|&p| flatten(g, p)).collect();
    let uv_maps = placed
        .iter()
        .map(|p| match (&g.shapes[p.shape as usize], g.instances.get(p.instance as usize)) {
            (Shape::Sphere(s), Some(inst)) => {
                let to_world = Mat4::from(inst.to_world).as_dmat4()
                    * DMat4::from_translation(s.center.as_dvec3())
                    * DMat4::from_scale(DVec3::splat(s.radius as f64));
                UvMap::Sphere(ObjectMap::new(&to_world))
            }
            _ => g.uv_maps.get(p.shape as usize).copied().unwrap_or_default(),
        })
        .collect();
    Geometry { uv_maps, ..Geometry::new(shapes) }
}

fn flatten(g: &Geometry, p: PlacedShape) -> Shape {
    let shape = g.shapes[p.shape as usize].clone();
    let Some(inst) = g.instances.get(p.instance as usize) else { return shape };
    let m = inst.to_world;
    match shape {
        Shape::Mesh(mesh) => Shape::Mesh(TriangleMesh {
            positions: mesh.positions.iter().map(|&v| m.transform_point3(v)).collect(),
            indices: mesh.indices,
            normals: mesh.normals.map(|n| n.iter().map(|&n| inst.normal_to_world(n).normalize()).collect()),
            uvs: mesh.uvs,
        }),
        Shape::Quad(q) => Shape::Quad(Quad {
            origin: m.transform_point3(q.origin),
            edge_u: m.transform_vector3(q.edge_u),
            edge_v: m.transform_vector3(q.edge_v),
        }),
        Shape::Sphere(s) => {
            let l = m.matrix3;
            let r = l.x_axis.length();
            assert!(
                (l.y_axis.length() - r).abs() < 1e-5 * r && (l.z_axis.length() - r).abs() < 1e-5 * r,
                "only a similarity maps a sphere to a sphere"
            );
            Shape::Sphere(Sphere { center: m.transform_point3(s.center), radius: s.radius * r })
        }
    }
}

/// The placed shape standing for shape `flat_shape` of [`flattened`]`(g)`.
pub fn placed_of(g: &Geometry, flat_shape: u32) -> PlacedShape {
    g.placed()[flat_shape as usize]
}
