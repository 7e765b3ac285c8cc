//! Transforms against hand-computed matrices: order (first to last), rotate, scale, matrix, lookat, and the
//! sphere and camera conventions of Mitsuba 3.

use caustic::geometry::Shape;
use caustic::loader::load_scene_str;
use caustic::scene::desc::SceneDesc;
use glam::Vec3;
use std::path::Path;

const SENSOR: &str = r#"<sensor type="perspective"><float name="fov" value="40"/></sensor>"#;

fn load(body: &str) -> SceneDesc {
    let xml = format!("<scene version=\"3.0.0\">{SENSOR}{body}</scene>");
    load_scene_str(&xml, Path::new("t.xml"), &[]).unwrap_or_else(|e| panic!("{e}"))
}

/// The 8 corners of a `cube` under `transform`, sorted.
fn cube_corners(transform: &str) -> Vec<[i64; 3]> {
    let s = load(&format!("<shape type=\"cube\"><transform name=\"to_world\">{transform}</transform></shape>"));
    let Shape::Mesh(m) = &s.shapes[0].shape else { panic!("cube is a mesh") };
    let mut c: Vec<[i64; 3]> = m.positions.iter().map(|p| (*p * 1000.0).round().as_i64vec3().to_array()).collect();
    c.sort();
    c.dedup();
    c
}

/// Hand-computed corners (x1000) from a list of (x, y, z) given as the transformed images of (±1, ±1, ±1).
fn expected(f: impl Fn(f32, f32, f32) -> [f32; 3]) -> Vec<[i64; 3]> {
    let mut v = Vec::new();
    for x in [-1.0, 1.0] {
        for y in [-1.0, 1.0] {
            for z in [-1.0, 1.0] {
                v.push(f(x, y, z).map(|c| (c * 1000.0).round() as i64));
            }
        }
    }
    v.sort();
    v
}

#[test]
fn transforms_apply_first_to_last() {
    // translate then scale: 2 (p + (1, 0, 0))
    let got = cube_corners(r#"<translate x="1"/><scale value="2"/>"#);
    assert_eq!(got, expected(|x, y, z| [2.0 * (x + 1.0), 2.0 * y, 2.0 * z]));
    // scale then translate: 2 p + (1, 0, 0)
    let got = cube_corners(r#"<scale value="2"/><translate x="1"/>"#);
    assert_eq!(got, expected(|x, y, z| [2.0 * x + 1.0, 2.0 * y, 2.0 * z]));
}

#[test]
fn rotate_is_counter_clockwise_in_degrees() {
    // About z by 90: (x, y, z) -> (-y, x, z); then a non-uniform scale shows the order.
    let got = cube_corners(r#"<scale x="2" y="3" z="4"/><rotate z="1" angle="90"/>"#);
    assert_eq!(got, expected(|x, y, z| [-3.0 * y, 2.0 * x, 4.0 * z]));
    // About x by 90: (x, y, z) -> (x, -z, y); the axis need not be normalised.
    let got = cube_corners(r#"<scale x="2" y="3" z="4"/><rotate x="5" angle="90"/>"#);
    assert_eq!(got, expected(|x, y, z| [2.0 * x, -4.0 * z, 3.0 * y]));
    // About y by 90: (x, y, z) -> (z, y, -x).
    let got = cube_corners(r#"<scale x="2" y="3" z="4"/><rotate y="1" angle="90"/>"#);
    assert_eq!(got, expected(|x, y, z| [4.0 * z, 3.0 * y, -2.0 * x]));
}

#[test]
fn matrix_is_row_major_and_composes_like_the_others() {
    let m = "<matrix value=\"0 -1 0 5  1 0 0 6  0 0 1 7  0 0 0 1\"/>";
    let got = cube_corners(&format!("<scale x=\"2\"/>{m}"));
    assert_eq!(got, expected(|x, y, z| [-y + 5.0, 2.0 * x + 6.0, z + 7.0]));
    let got = cube_corners("<scale value=\"1, 2, 3\"/><matrix value=\"1 0 0 0 1 0 0 0 1\"/>");
    assert_eq!(got, expected(|x, y, z| [x, 2.0 * y, 3.0 * z]));
}

#[test]
fn lookat_matches_mitsubas_left_up_dir_frame() {
    let xml = r#"<scene version="3.0.0"><sensor type="perspective"><transform name="to_world">
        <lookat origin="0, 0, 3.9" target="0, 0, 0" up="0, 1, 0"/></transform></sensor></scene>"#;
    let s = load_scene_str(xml, Path::new("t.xml"), &[]).unwrap();
    let m = s.camera.to_world;
    // dir = (0, 0, -1), left = up x dir = (-1, 0, 0), up' = dir x left = (0, 1, 0)
    assert!(Vec3::from(m.matrix3.x_axis).abs_diff_eq(Vec3::new(-1.0, 0.0, 0.0), 1e-6));
    assert!(Vec3::from(m.matrix3.y_axis).abs_diff_eq(Vec3::Y, 1e-6));
    assert!(Vec3::from(m.matrix3.z_axis).abs_diff_eq(Vec3::NEG_Z, 1e-6));
    assert!(Vec3::from(m.translation).abs_diff_eq(Vec3::new(0.0, 0.0, 3.9), 1e-6));
    // An oblique case: origin (1, 2, 3) looking at (1, 2, 4) with up (1, 1, 0):
    // dir = z, left = normalize((1, 1, 0) x z) = (1, -1, 0)/sqrt2, up' = z x left = (1, 1, 0)/sqrt2.
    let xml = xml.replace("0, 0, 3.9", "1, 2, 3").replace("0, 0, 0\"", "1, 2, 4\"").replace("0, 1, 0", "1, 1, 0");
    let m = load_scene_str(&xml, Path::new("t.xml"), &[]).unwrap().camera.to_world;
    let h = std::f32::consts::FRAC_1_SQRT_2;
    assert!(Vec3::from(m.matrix3.x_axis).abs_diff_eq(Vec3::new(h, -h, 0.0), 1e-6));
    assert!(Vec3::from(m.matrix3.y_axis).abs_diff_eq(Vec3::new(h, h, 0.0), 1e-6));
    assert!(Vec3::from(m.matrix3.z_axis).abs_diff_eq(Vec3::Z, 1e-6));
}

#[test]
fn camera_defaults_are_mitsubas() {
    let s = load_scene_str("<scene version=\"3.0.0\"><sensor type=\"perspective\"/></scene>", Path::new("t.xml"), &[])
        .unwrap();
    let c = s.camera;
    // 50 mm on 35 mm film: 2 atan(sqrt(36^2 + 24^2) / 100) = 46.7930 degrees along the diagonal, so the
    // ray through the film's corner leaves the view axis at half of it.
    let camera = caustic::camera::Camera::new(&c);
    let (corner, _) = camera.ray(glam::Vec2::ZERO, glam::Vec2::ZERO);
    let angle = corner.d.dot(Vec3::Z).acos().to_degrees();
    assert!((angle - 46.793 / 2.0).abs() < 1e-3, "{angle}");
    assert_eq!((c.film.width, c.film.height, c.spp, c.seed), (768, 576, 4, 0));
    assert_eq!((c.film.crop.width, c.film.crop.height, c.film.sample_border), (768, 576, false));
    assert_eq!((c.near_clip, c.far_clip), (1e-2, 1e4));
    // Mitsuba's default filter: a Gaussian of stddev 0.5, cut off at 2 pixels.
    assert!(format!("{:?}", c.film.filter).starts_with("Gaussian"));
    assert_eq!(c.film.filter.radius(), 2.0);
}

#[test]
fn sphere_to_world_and_center_radius_compose() {
    // Mitsuba: to_world * translate(center) * scale(radius).
    let s = load(
        r#"<shape type="sphere"><point name="center" x="1" y="0" z="0"/><float name="radius" value="0.5"/>
        <transform name="to_world"><scale value="2"/><translate y="3"/></transform></shape>"#,
    );
    let Shape::Sphere(sp) = s.shapes[0].shape else { panic!() };
    assert!(sp.center.abs_diff_eq(Vec3::new(2.0, 3.0, 0.0), 1e-6) && (sp.radius - 1.0).abs() < 1e-6);
    assert!(!s.shapes[0].flip_normals);
    // A mirroring scale turns the sphere inside out, as in Mitsuba's sphere update().
    let s = load(r#"<shape type="sphere"><transform name="to_world"><scale value="-2"/></transform></shape>"#);
    let Shape::Sphere(sp) = s.shapes[0].shape else { panic!() };
    assert!(s.shapes[0].flip_normals && (sp.radius - 2.0).abs() < 1e-6);
}

#[test]
fn rectangle_normal_follows_mitsuba() {
    // rotate x by 90 maps +z to -y: the ceiling light faces down.
    let s = load(
        r#"<shape type="rectangle"><transform name="to_world"><rotate x="1" angle="90"/><translate y="1"/></transform></shape>"#,
    );
    let Shape::Quad(q) = s.shapes[0].shape else { panic!() };
    assert!(q.normal().normalize().abs_diff_eq(Vec3::NEG_Y, 1e-6));
    assert!((q.normal().length() - 4.0).abs() < 1e-5);
    let corners = q.corners();
    assert!(corners.iter().all(|c| (c.y - 1.0).abs() < 1e-6 && c.x.abs() <= 1.0 + 1e-6 && c.z.abs() <= 1.0 + 1e-6));
    // flip_normals and a mirroring to_world both reverse it, and together cancel.
    let flip = load(r#"<shape type="rectangle"><boolean name="flip_normals" value="true"/></shape>"#);
    let mirror = load(r#"<shape type="rectangle"><transform name="to_world"><scale x="-1"/></transform></shape>"#);
    let both = load(
        r#"<shape type="rectangle"><boolean name="flip_normals" value="true"/><transform name="to_world"><scale x="-1"/></transform></shape>"#,
    );
    for (s, n) in [(flip, Vec3::NEG_Z), (mirror, Vec3::Z), (both, Vec3::NEG_Z)] {
        let Shape::Quad(q) = s.shapes[0].shape else { panic!() };
        assert!(q.normal().normalize().abs_diff_eq(n, 1e-6), "{:?}", q.normal());
    }
}

#[test]
fn cube_and_disk_wind_outwards() {
    let s = load(r#"<shape type="cube"/><shape type="disk"/>"#);
    let Shape::Mesh(cube) = &s.shapes[0].shape else { panic!() };
    assert_eq!(cube.indices.len(), 12);
    for i in 0..12 {
        let [a, b, c] = cube.triangle(i);
        let n = (b - a).cross(c - a);
        assert!(n.dot((a + b + c) / 3.0) > 0.0, "triangle {i} faces inwards");
    }
    assert!((cube.area() - 24.0).abs() < 1e-4);
    let Shape::Mesh(disk) = &s.shapes[1].shape else { panic!() };
    assert_eq!(disk.indices.len(), 128);
    for i in 0..128 {
        let [a, b, c] = disk.triangle(i);
        assert!((b - a).cross(c - a).z > 0.0);
    }
    // The fan's area approaches pi: 128/2 sin(2 pi/128).
    let fan = 64.0 * (std::f32::consts::TAU / 128.0).sin();
    assert!((disk.area() - fan).abs() < 1e-4);
}

#[test]
fn obj_normals_transform_by_the_inverse_transpose_and_flip() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/case.xml");
    let xml = |extra: &str| {
        format!("<scene version=\"3.0.0\">{SENSOR}<shape type=\"obj\"><string name=\"filename\" value=\"tri_normals.obj\"/>{extra}</shape></scene>")
    };
    let mesh = |extra: &str| {
        let s = load_scene_str(&xml(extra), &dir, &[]).unwrap_or_else(|e| panic!("{e}"));
        let Shape::Mesh(m) = s.shapes[0].shape.clone() else { panic!() };
        m
    };
    // The file's normal (0, 0, 2) under scale (1, 1, 4) stays +z after the inverse transpose and renormalising;
    // under the shear z += x (the plane z = 0 becomes z = x) it becomes (-1, 0, 1)/sqrt2.
    let m = mesh("<transform name=\"to_world\"><scale z=\"4\"/></transform>");
    assert!(m.normals.unwrap().iter().all(|n| n.abs_diff_eq(Vec3::Z, 1e-6)));
    let m = mesh("<transform name=\"to_world\"><matrix value=\"1 0 0 0 0 1 0 0 1 0 1 0 0 0 0 1\"/></transform>");
    let h = std::f32::consts::FRAC_1_SQRT_2;
    assert!(m.normals.unwrap().iter().all(|n| n.abs_diff_eq(Vec3::new(-h, 0.0, h), 1e-6)));
    let m = mesh("<boolean name=\"flip_normals\" value=\"true\"/>");
    assert!(m.normals.as_ref().unwrap().iter().all(|n| n.abs_diff_eq(Vec3::NEG_Z, 1e-6)));
    let [a, b, c] = m.triangle(0);
    assert!((b - a).cross(c - a).z < 0.0);
    assert!(mesh("<boolean name=\"face_normals\" value=\"true\"/>").normals.is_none());
}
