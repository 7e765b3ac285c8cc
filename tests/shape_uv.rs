//! Texture coordinates at hits follow Mitsuba 3's parameterisation of each shape (its
//! `compute_surface_interaction`), on every backend, at points whose `uv` is worked out by hand: the
//! rectangle's `((x + 1) / 2, (y + 1) / 2)`, the disk's `(r, phi / 2 pi)`, the cylinder's `(phi / 2 pi, z)`
//! in its `coordinate_system` frame, the sphere's `(phi / 2 pi, theta / pi)` in its object space, the
//! cube's per-face table, and the mesh files' texture coordinates (OBJ flipped vertically by default,
//! PLY not) or barycentrics.

mod common;

use caustic::geometry::Ray;
use caustic::loader::load_scene_str;
use caustic::scene::render_scene::RenderScene;
use glam::{Vec2, Vec3};
use std::path::Path;

/// A scene of `shapes` (XML) with a camera that is never used.
fn scene(shapes: &str, dir: &Path) -> caustic::scene::desc::SceneDesc {
    let xml = format!(r#"<scene version="3.0.0"><sensor type="perspective"/>{shapes}</scene>"#);
    let mut desc = load_scene_str(&xml, &dir.join("uv.xml"), &[]).unwrap_or_else(|e| panic!("{e}"));
    // As when a plugin reads a texture: surface points then carry texture coordinates.
    desc.with_uv = true;
    desc
}

/// Casts `(origin, direction, expected uv, expected direction of dp_du or zero)` on every backend.
fn check(shapes: &str, cases: &[(Vec3, Vec3, Vec2, Vec3)]) {
    check_in(shapes, Path::new("."), cases)
}

fn check_in(shapes: &str, dir: &Path, cases: &[(Vec3, Vec3, Vec2, Vec3)]) {
    let desc = scene(shapes, dir);
    for backend in common::backends() {
        let s = RenderScene::build(&desc, backend).unwrap_or_else(|e| panic!("{backend}: {e}"));
        for &(o, d, uv, dpdu) in cases {
            let its =
                s.intersect(&Ray::new(o, d), f32::INFINITY).unwrap_or_else(|| panic!("{backend}: {o} {d} misses"));
            let got = its.sp.uv;
            assert!((got - uv).abs().max_element() < 2e-4, "{backend}: ray {o} {d}: uv {got}, expected {uv}");
            if dpdu != Vec3::ZERO {
                let t = its.sp.dpdu.normalize_or_zero();
                assert!(
                    t.dot(dpdu.normalize()) > 1.0 - 1e-4,
                    "{backend}: ray {o} {d}: dp_du {}, expected along {dpdu}",
                    its.sp.dpdu
                );
            }
        }
    }
}

const DOWN: Vec3 = Vec3::new(0.0, 0.0, -1.0);

fn above(x: f32, y: f32) -> Vec3 {
    Vec3::new(x, y, 3.0)
}

#[test]
fn rectangle_maps_its_object_square_onto_the_unit_square() {
    let plain = r#"<shape type="rectangle"><transform name="to_world"><scale x="2" y="0.5"/><translate x="1"/></transform></shape>"#;
    // World (x, y) is object ((x - 1) / 2, 2 y).
    check(
        plain,
        &[
            (above(1.0, 0.0), DOWN, Vec2::new(0.5, 0.5), Vec3::X),
            (above(2.0, 0.25), DOWN, Vec2::new(0.75, 0.75), Vec3::X),
            (above(-0.6, -0.4), DOWN, Vec2::new(0.1, 0.1), Vec3::X),
        ],
    );
    // A mirror swaps the edges here; the texture coordinates stay Mitsuba's, and so does dp_du.
    let mirrored = r#"<shape type="rectangle"><transform name="to_world"><scale x="-2" y="0.5"/></transform></shape>"#;
    check(mirrored, &[(above(1.0, 0.25), DOWN, Vec2::new(0.25, 0.75), -Vec3::X)]);
    let flipped = r#"<shape type="rectangle"><boolean name="flip_normals" value="true"/></shape>"#;
    check(flipped, &[(above(0.5, -0.5), DOWN, Vec2::new(0.75, 0.25), Vec3::X)]);
}

#[test]
fn disk_is_parameterised_by_radius_and_angle() {
    let disk = r#"<shape type="disk"><transform name="to_world"><scale value="2"/></transform></shape>"#;
    // Object points (0.3, 0.4), (-0.4, -0.3), (0.1, 0.7): r = 0.5, 0.5, sqrt(0.5); phi / 2 pi =
    // atan2(4, 3) / 2 pi = 0.1475836, 0.5 + the same = 0.6024164, atan2(7, 1) / 2 pi = 0.2274164 (none on
    // an edge of the fan that stands for the disk).
    check(
        disk,
        &[
            (above(0.6, 0.8), DOWN, Vec2::new(0.5, 0.147_583_6), Vec3::new(0.6, 0.8, 0.0)),
            (above(-0.8, -0.6), DOWN, Vec2::new(0.5, 0.602_416_4), Vec3::new(-0.8, -0.6, 0.0)),
            (above(0.2, 1.4), DOWN, Vec2::new(0.5f32.sqrt(), 0.227_416_4), Vec3::new(0.1, 0.7, 0.0)),
        ],
    );
    // flip_normals scales z by -1 in Mitsuba: (x, y) and the texture coordinates stay.
    let flipped = r#"<shape type="disk"><boolean name="flip_normals" value="true"/></shape>"#;
    check(flipped, &[(above(0.3, 0.4), DOWN, Vec2::new(0.5, 0.147_583_6), Vec3::new(0.3, 0.4, 0.0))]);
}

#[test]
fn cylinder_follows_mitsubas_frame_around_its_axis() {
    // Rays towards the axis at azimuths 0.3, pi / 2 + 0.3, pi + 0.3 (off the tessellation's vertices):
    // u = 0.3 / 2 pi = 0.0477465, 0.2977465, 0.5477465; dp_du along (-sin phi, cos phi, 0).
    let (c, s) = (0.3f32.cos(), 0.3f32.sin());
    let u = 0.047_746_48;
    // The default axis +z: Mitsuba's frame is the identity.
    check(
        "<shape type=\"cylinder\"/>",
        &[
            (Vec3::new(3.0 * c, 3.0 * s, 0.25), -Vec3::new(c, s, 0.0), Vec2::new(u, 0.25), Vec3::new(-s, c, 0.0)),
            (
                Vec3::new(-3.0 * s, 3.0 * c, 0.5),
                -Vec3::new(-s, c, 0.0),
                Vec2::new(u + 0.25, 0.5),
                Vec3::new(-c, -s, 0.0),
            ),
            (
                Vec3::new(-3.0 * c, -3.0 * s, 0.75),
                Vec3::new(c, s, 0.0),
                Vec2::new(u + 0.5, 0.75),
                Vec3::new(s, -c, 0.0),
            ),
        ],
    );
    // Axis +x of length 2, radius 0.5: coordinate_system((1, 0, 0)) = ((0, 0, -1), (0, 1, 0)), so
    // azimuth phi points along (0, sin phi, -cos phi); v = x / 2.
    let along_x =
        r#"<shape type="cylinder"><point name="p1" value="2, 0, 0"/><float name="radius" value="0.5"/></shape>"#;
    let dir = |phi: f32| Vec3::new(0.0, phi.sin(), -phi.cos());
    let tangent = |phi: f32| Vec3::new(0.0, phi.cos(), phi.sin());
    let at = |x: f32, phi: f32| (Vec3::new(x, 0.0, 0.0) + 3.0 * dir(phi), -dir(phi));
    let cases: Vec<_> =
        [(0.5, 0.3, u), (1.0, 0.3 + std::f32::consts::FRAC_PI_2, u + 0.25), (1.5, 0.3 + std::f32::consts::PI, u + 0.5)]
            .into_iter()
            .map(|(x, phi, u)| {
                let (o, d) = at(x, phi);
                (o, d, Vec2::new(u, x / 2.0), tangent(phi))
            })
            .collect();
    check(along_x, &cases);
}

#[test]
fn sphere_uses_the_direction_in_its_object_space() {
    // Rotated 90 degrees about z: the world's +y is the object's +x, the world's +x the object's -y.
    let rotated = r#"<shape type="sphere"><transform name="to_world"><rotate z="1" angle="90"/><scale value="2"/></transform></shape>"#;
    check(
        rotated,
        &[
            (Vec3::new(0.0, 5.0, 0.0), -Vec3::Y, Vec2::new(0.0, 0.5), -Vec3::X),
            (Vec3::new(5.0, 0.0, 0.0), -Vec3::X, Vec2::new(0.75, 0.5), Vec3::Y),
        ],
    );
    // Centre and radius only: object space is the sphere's own frame; flip_normals changes nothing.
    let plain = r#"<shape type="sphere"><point name="center" value="1, 0, 0"/><boolean name="flip_normals" value="true"/></shape>"#;
    let d = Vec3::new(-1.0, -1.0, -2f32.sqrt()).normalize();
    // Direction (1, 1, sqrt 2) / 2 from the centre: phi = pi / 4, theta = pi / 4.
    check(plain, &[(Vec3::new(1.0, 0.0, 0.0) - 5.0 * d, d, Vec2::new(0.125, 0.25), Vec3::new(-1.0, 1.0, 0.0))]);
}

#[test]
fn cube_faces_each_cover_the_unit_square() {
    let cube = r#"<shape type="cube"><transform name="to_world"><scale value="0.5"/></transform></shape>"#;
    // Face by face, (u, v) from Mitsuba's vertex and texture-coordinate tables (src/shapes/cube.cpp).
    check(
        cube,
        &[
            (Vec3::new(0.25, -0.25, 3.0), -Vec3::Z, Vec2::new(0.25, 0.75), Vec3::Y),
            (Vec3::new(0.25, -0.25, -3.0), Vec3::Z, Vec2::new(0.75, 0.75), -Vec3::Y),
            (Vec3::new(3.0, 0.25, -0.1), -Vec3::X, Vec2::new(0.75, 0.6), Vec3::Y),
            (Vec3::new(-3.0, 0.25, -0.1), Vec3::X, Vec2::new(0.75, 0.4), Vec3::Y),
            (Vec3::new(0.25, 3.0, -0.25), -Vec3::Y, Vec2::new(0.25, 0.75), -Vec3::X),
            (Vec3::new(0.25, -3.0, -0.25), Vec3::Y, Vec2::new(0.25, 0.75), Vec3::Z),
        ],
    );
}

#[test]
fn mesh_files_carry_their_texture_coordinates() {
    let dir = std::env::temp_dir().join(format!("caustic_uv_{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    // The square [0, 1]^2 in z = 0 with (u, v) = (x, y) as written in the file.
    let obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n";
    std::fs::write(dir.join("square.obj"), obj).expect("write obj");
    let ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty float s\nproperty float t\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 0 0\n1 0 0 1 0\n1 1 0 1 1\n0 1 0 0 1\n4 0 1 2 3\n";
    std::fs::write(dir.join("square.ply"), ply).expect("write ply");
    let p = Vec3::new(0.3, 0.8, 3.0);
    // OBJ: flip_tex_coords is true by default (v = 1 - y); PLY: false.
    check_in(
        r#"<shape type="obj"><string name="filename" value="square.obj"/></shape>"#,
        &dir,
        &[(p, DOWN, Vec2::new(0.3, 0.2), Vec3::X)],
    );
    let unflipped = r#"<shape type="obj"><string name="filename" value="square.obj"/><boolean name="flip_tex_coords" value="false"/></shape>"#;
    check_in(unflipped, &dir, &[(p, DOWN, Vec2::new(0.3, 0.8), Vec3::X)]);
    check_in(
        r#"<shape type="ply"><string name="filename" value="square.ply"/></shape>"#,
        &dir,
        &[(p, DOWN, Vec2::new(0.3, 0.8), Vec3::X)],
    );
    let flipped = r#"<shape type="ply"><string name="filename" value="square.ply"/><boolean name="flip_tex_coords" value="true"/><boolean name="flip_normals" value="true"/></shape>"#;
    check_in(flipped, &dir, &[(p, DOWN, Vec2::new(0.3, 0.2), Vec3::X)]);
    // Without texture coordinates: the barycentrics (b1, b2) of the file's triangle (1, 2, 3) of the fan,
    // also when flip_normals has reversed the winding here.
    let bare = "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n";
    std::fs::write(dir.join("bare.obj"), bare).expect("write obj");
    // (0.6, 0.2) = b1 (1, 0) + b2 (1, 1) with b2 = 0.2, b1 = 0.4.
    let q = Vec3::new(0.6, 0.2, 3.0);
    check_in(
        r#"<shape type="obj"><string name="filename" value="bare.obj"/></shape>"#,
        &dir,
        &[(q, DOWN, Vec2::new(0.4, 0.2), Vec3::ZERO)],
    );
    let bare_flipped = r#"<shape type="obj"><string name="filename" value="bare.obj"/><boolean name="flip_normals" value="true"/></shape>"#;
    check_in(bare_flipped, &dir, &[(q, DOWN, Vec2::new(0.4, 0.2), Vec3::ZERO)]);
    // Texture coordinates on some face vertices only, and a `vt` line with one number: refused.
    let partial = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 1 3 4\n";
    std::fs::write(dir.join("partial.obj"), partial).expect("write obj");
    std::fs::write(dir.join("short_vt.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0.5\nf 1 2 3\n").expect("write obj");
    for (file, want) in
        [("partial.obj", "some face vertices but not for others"), ("short_vt.obj", "`vt` needs two numbers")]
    {
        let xml = format!(
            r#"<scene version="3.0.0"><sensor type="perspective"/><shape type="obj"><string name="filename" value="{file}"/></shape></scene>"#
        );
        let e = load_scene_str(&xml, &dir.join("uv.xml"), &[]).expect_err("refused").to_string();
        assert!(e.contains(want), "{file}: {e}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn instanced_shapes_keep_their_group_space_coordinates() {
    // The group's sphere is unrotated; the instance turns it 90 degrees about z and moves it, so the
    // world's +y direction from its centre is the group's +x: u = 0. The instance's dp_du is the group's
    // (0, 2 pi r, 0) turned: along the world's -x.
    let shapes = r#"
        <shape type="shapegroup" id="g"><shape type="sphere"/><shape type="rectangle"><transform name="to_world"><translate z="-3"/></transform></shape></shape>
        <shape type="instance"><ref id="g"/><transform name="to_world"><rotate z="1" angle="90"/><translate x="5"/></transform></shape>"#;
    check(
        shapes,
        &[
            (Vec3::new(5.0, 5.0, 0.0), -Vec3::Y, Vec2::new(0.0, 0.5), -Vec3::X),
            // The rectangle: world (5 - y_g, x_g) at z = -3, so world (4.1, 0.8) is group (0.8, 0.9), beside
            // the sphere; its dp_du, the group's (2, 0, 0), turns to the world's +y.
            (Vec3::new(4.1, 0.8, 0.0), DOWN, Vec2::new(0.9, 0.95), Vec3::Y),
        ],
    );
}

/// `dp_du` and `dp_dv` in full (length and direction) at hits Mitsuba 3.9.1 computed (`scalar_rgb`,
/// `scene.ray_intersect(ray).dp_du, .dp_dv` on the same shapes and rays): what a bump map's slope is
/// measured against. The disk and cylinder are tessellated here, so their points, and tangents, are
/// off by up to the tessellation's sagitta.
#[test]
fn tangents_match_mitsuba() {
    let cases: &[(&str, Vec3, Vec3, Vec3, Vec3, f32)] = &[
        (
            r#"<shape type="rectangle"><transform name="to_world"><scale x="2" y="0.5"/><translate x="1"/></transform></shape>"#,
            above(2.0, 0.25),
            DOWN,
            Vec3::new(4.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
            1e-5,
        ),
        (
            r#"<shape type="disk"><transform name="to_world"><scale value="2"/></transform></shape>"#,
            above(0.6, 0.8),
            DOWN,
            Vec3::new(1.2, 1.6, 0.0),
            Vec3::new(-5.026549, 3.769912, 0.0),
            1e-4,
        ),
        (
            r#"<shape type="disk"><transform name="to_world"><scale value="2"/></transform></shape>"#,
            above(0.2, 1.4),
            DOWN,
            Vec3::new(0.282843, 1.979899, 0.0),
            Vec3::new(-8.796457, 1.256637, 0.0),
            1e-4,
        ),
        (
            r#"<shape type="cylinder"><point name="p0" value="0, 0, -1"/><point name="p1" value="0, 0, 1"/><float name="radius" value="0.5"/></shape>"#,
            Vec3::new(3.0, 0.2, 0.3),
            -Vec3::X,
            Vec3::new(-1.256637, 2.879318, 0.0),
            Vec3::new(0.0, 0.0, 2.0),
            5e-3,
        ),
        (
            r#"<shape type="sphere"><float name="radius" value="0.5"/></shape>"#,
            above(0.1, 0.2),
            DOWN,
            Vec3::new(-1.256637, 0.628318, 0.0),
            Vec3::new(0.628318, 1.256637, -0.702481),
            1e-4,
        ),
        (
            r#"<shape type="sphere"><transform name="to_world"><scale value="0.5"/><rotate x="1" angle="90"/></transform></shape>"#,
            Vec3::new(3.0, 0.1, -0.2),
            -Vec3::X,
            Vec3::new(1.256637, 0.0, 2.809925),
            Vec3::new(-0.286787, 1.539059, 0.128255),
            1e-4,
        ),
        // A sloped triangle with sheared texture coordinates (solved from the coordinates' differences).
        (
            r#"<shape type="obj"><string name="filename" value="tri.obj"/><boolean name="flip_tex_coords" value="false"/></shape>"#,
            Vec3::new(0.5, 0.3, 3.0),
            DOWN,
            Vec3::new(2.285714, -0.571429, -0.285714),
            Vec3::new(-0.571429, 1.142857, 0.571429),
            1e-5,
        ),
        (
            r#"<shape type="obj"><string name="filename" value="tri.obj"/></shape>"#,
            Vec3::new(0.5, 0.3, 3.0),
            DOWN,
            Vec3::new(2.285714, -0.571429, -0.285714),
            Vec3::new(0.571429, -1.142857, -0.571429),
            1e-5,
        ),
    ];
    let dir = std::env::temp_dir().join(format!("caustic_tangents_{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    std::fs::write(dir.join("tri.obj"), "v 0 0 0\nv 2 0 0\nv 0 1 0.5\nvt 0 0\nvt 1 0.5\nvt 0.25 1\nf 1/1 2/2 3/3\n")
        .expect("write obj");
    for &(shape, o, d, dpdu, dpdv, tol) in cases {
        let desc = scene(shape, &dir);
        for backend in common::backends() {
            let s = RenderScene::build(&desc, backend).unwrap_or_else(|e| panic!("{backend}: {e}"));
            let its =
                s.intersect(&Ray::new(o, d), f32::INFINITY).unwrap_or_else(|| panic!("{backend}: {shape} missed"));
            for (name, got, want) in [("dp_du", its.sp.dpdu, dpdu), ("dp_dv", its.sp.dpdv, dpdv)] {
                let err = (got - want).length() / want.length();
                assert!(err <= tol, "{backend}: {shape}: {name} {got}, Mitsuba's {want} (relative error {err:.2e})");
            }
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}
