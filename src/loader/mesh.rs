//! Triangle meshes made by the loader: Mitsuba's `cube` and `disk`, transforms, flips and smooth normals.

use crate::geometry::TriangleMesh;
use glam::{DMat3, DMat4, Vec2, Vec3};

/// Segments of the triangle fan that stands for Mitsuba's analytic `disk` (caustic has no disk shape).
pub(crate) const DISK_SEGMENTS: u32 = 128;

/// Mitsuba's `cube`: `[-1, 1]^3`, 12 triangles wound counter-clockwise seen from outside, flat shaded, four
/// vertices per face carrying Mitsuba's texture coordinates (`src/shapes/cube.cpp`: every face maps onto
/// `[0, 1]^2`, affinely, so they interpolate exactly over any split of the face).
pub(crate) fn cube() -> TriangleMesh {
    // (normal axis, sign, tangent 1, tangent 2) with t1 x t2 = normal
    let faces = [(0, 1.0, 1, 2), (0, -1.0, 2, 1), (1, 1.0, 2, 0), (1, -1.0, 0, 2), (2, 1.0, 0, 1), (2, -1.0, 1, 0)];
    let (mut positions, mut uvs, mut indices) =
        (Vec::with_capacity(24), Vec::with_capacity(24), Vec::with_capacity(12));
    for (axis, s, t1, t2) in faces {
        let base = positions.len() as u32;
        for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            let mut p = Vec3::ZERO;
            p[axis] = s;
            p[t1] = a;
            p[t2] = b;
            positions.push(p);
            uvs.push(cube_face_uv(axis, s, p));
        }
        indices.push([base, base + 1, base + 2]);
        indices.push([base, base + 2, base + 3]);
    }
    TriangleMesh { positions, indices, normals: None, uvs: Some(uvs) }
}

/// Mitsuba's texture coordinates of point `p` on the cube face of normal `sign` along `axis`: each
/// coordinate is `(1 + c) / 2` or `(1 - c) / 2` of one tangent coordinate `c` (read off the vertex
/// and texture-coordinate tables of `src/shapes/cube.cpp`).
fn cube_face_uv(axis: usize, sign: f32, p: Vec3) -> Vec2 {
    // (u's axis and sign, v's axis and sign) per face
    let ((ua, us), (va, vs)) = match (axis, sign > 0.0) {
        (0, true) => ((1, 1.0), (2, -1.0)),
        (0, false) => ((1, 1.0), (2, 1.0)),
        (1, true) => ((0, -1.0), (2, -1.0)),
        (1, false) => ((2, 1.0), (0, 1.0)),
        (_, true) => ((1, 1.0), (0, 1.0)),
        (_, false) => ((1, -1.0), (0, 1.0)),
    };
    Vec2::new(0.5 * (1.0 + us * p[ua]), 0.5 * (1.0 + vs * p[va]))
}

/// Mitsuba's `disk` (unit radius in z = 0, normal +z) as a fan of [`DISK_SEGMENTS`] triangles.
pub(crate) fn disk() -> TriangleMesh {
    let mut positions = vec![Vec3::ZERO];
    for i in 0..DISK_SEGMENTS {
        let phi = std::f32::consts::TAU * i as f32 / DISK_SEGMENTS as f32;
        positions.push(Vec3::new(phi.cos(), phi.sin(), 0.0));
    }
    let indices = (0..DISK_SEGMENTS).map(|i| [0, 1 + i, 1 + (i + 1) % DISK_SEGMENTS]).collect();
    TriangleMesh { positions, indices, normals: None, uvs: None }
}

/// Most segments around a tessellated `cylinder`: the polygon then lies within `1 - cos(pi / 512)`, 1.9e-5
/// of the radius, of the circle; the radial vertex normals are exact.
const CYLINDER_SEGMENTS: u32 = 512;

/// Fewest segments, for cylinders so thin and long that 512 would need too many rings (the polygon within
/// 1.2e-3 of the radius).
const CYLINDER_MIN_SEGMENTS: u32 = 64;

/// Longest over shortest side of the tessellation's quads. Slivers make every f32 ray-triangle test
/// inaccurate: the cross product of two nearly parallel edges loses about `aspect` ulps of the normal's
/// direction, which at grazing incidence moves the hit by `aspect eps / |cos|`. Measured on the backend
/// cross-check (`tests/accel_crosscheck.rs`, `cylinders`): tubes of 1000:1 quads had Embree and the octree
/// disagree on 1 ray in 3000 (1 in 80 for rays leaving their surface), 16:1 on 1 in 30000, 8:1 on none of
/// 360000, as on the real meshes.
const CYLINDER_ASPECT: f64 = 8.0;

/// Most triangles of one tessellated cylinder.
const CYLINDER_MAX_TRIANGLES: u64 = 1 << 18;

/// Segments and rings for a cylinder of world-space `length` and `radius`: 512 segments, fewer for thin
/// long tubes, and rings along the axis so that no quad is longer than [`CYLINDER_ASPECT`] times its width
/// (up to the triangle cap, reached past a length of about 1600 radii; quads of tubes shorter than their
/// segments are wide are not bounded, nor is the stretch of an instance's `to_world`).
pub(crate) fn cylinder_tessellation(length: f64, radius: f64) -> (u32, u32) {
    let rings = |n: u32| {
        let width = std::f64::consts::TAU * radius / n as f64;
        (length / (CYLINDER_ASPECT * width)).ceil().clamp(1.0, 1e9) as u64
    };
    let mut n = CYLINDER_SEGMENTS;
    while n > CYLINDER_MIN_SEGMENTS && 2 * n as u64 * rings(n) > CYLINDER_MAX_TRIANGLES {
        n /= 2;
    }
    (n, rings(n).min(CYLINDER_MAX_TRIANGLES / (2 * n as u64)) as u32)
}

/// Mitsuba's `cylinder` in its local frame: the open tube of radius 1 from z = 0 to z = 1 in `segments`
/// around and `rings` along, wound and with vertex normals facing outwards.
pub(crate) fn cylinder(segments: u32, rings: u32) -> TriangleMesh {
    let (n, rows) = (segments, rings + 1);
    let mut positions = Vec::with_capacity((n * rows) as usize);
    let mut normals = Vec::with_capacity((n * rows) as usize);
    for i in 0..n {
        let phi = std::f64::consts::TAU * i as f64 / n as f64;
        let (s, c) = (phi.sin() as f32, phi.cos() as f32);
        for k in 0..rows {
            positions.push(Vec3::new(c, s, (k as f64 / rings as f64) as f32));
            normals.push(Vec3::new(c, s, 0.0));
        }
    }
    let at = |i: u32, k: u32| (i % n) * rows + k;
    let indices = (0..n)
        .flat_map(|i| {
            (0..rings).flat_map(move |k| {
                let (b0, t0, b1, t1) = (at(i, k), at(i, k + 1), at(i + 1, k), at(i + 1, k + 1));
                [[b0, b1, t1], [b0, t1, t0]]
            })
        })
        .collect();
    TriangleMesh { positions, indices, normals: Some(normals), uvs: None }
}

/// Applies `m` to positions and its inverse transpose to normals (renormalised).
pub(crate) fn transform_mesh(mesh: &mut TriangleMesh, m: &DMat4) {
    for p in &mut mesh.positions {
        *p = m.transform_point3(p.as_dvec3()).as_vec3();
    }
    if let Some(normals) = &mut mesh.normals {
        let inv_t = DMat3::from_mat4(*m).inverse().transpose();
        for n in normals {
            *n = (inv_t * n.as_dvec3()).normalize_or_zero().as_vec3();
        }
    }
}

/// Reverses the winding and the vertex normals (Mitsuba's `flip_normals`).
pub(crate) fn flip(mesh: &mut TriangleMesh) {
    for t in &mut mesh.indices {
        t.swap(1, 2);
    }
    if let Some(normals) = &mut mesh.normals {
        for n in normals {
            *n = -*n;
        }
    }
}

/// Angle-weighted vertex normals, as Mitsuba 3's `Mesh::recompute_vertex_normals`
/// (Thürmer and Wüthrich, "Computing Vertex Normals from Polygonal Facets", JGT 1998).
pub(crate) fn vertex_normals(positions: &[Vec3], indices: &[[u32; 3]]) -> Vec<Vec3> {
    let mut acc = vec![Vec3::ZERO; positions.len()];
    for tri in indices {
        let p = tri.map(|i| positions.get(i as usize).copied().unwrap_or(Vec3::ZERO));
        let n = (p[1] - p[0]).cross(p[2] - p[0]);
        if n.length_squared() <= 0.0 || n.is_nan() {
            continue;
        }
        let n = n.normalize();
        for i in 0..3 {
            let d0 = (p[(i + 1) % 3] - p[i]).normalize_or_zero();
            let d1 = (p[(i + 2) % 3] - p[i]).normalize_or_zero();
            let angle = d0.dot(d1).clamp(-1.0, 1.0).acos();
            if let Some(a) = acc.get_mut(tri[i] as usize) {
                *a += n * angle;
            }
        }
    }
    // A vertex of degenerate triangles only gets (1, 0, 0), as in Mitsuba.
    acc.into_iter().map(|n| if n.length_squared() > 0.0 { n.normalize() } else { Vec3::X }).collect()
}
