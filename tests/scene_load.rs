//! Every scene in scenes/ loads, with the triangle counts of its meshes and its integrator.

use caustic::geometry::Shape;
use caustic::integrator::PathParams;
use caustic::loader::load_scene;
use caustic::scene::desc::{IntegratorDesc, SceneDesc};
use std::path::{Path, PathBuf};

fn scenes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes")
}

fn load(name: &str) -> SceneDesc {
    let path = scenes_dir().join(name);
    load_scene(&path, &[]).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn triangles(s: &SceneDesc) -> usize {
    s.shapes.iter().map(|sh| if let Shape::Mesh(m) = &sh.shape { m.indices.len() } else { 0 }).sum()
}

#[test]
fn every_scene_file_loads() {
    let mut n = 0;
    for entry in std::fs::read_dir(scenes_dir()).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "xml") {
            let s = load_scene(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
            assert!(!s.shapes.is_empty(), "{}", path.display());
            for sh in &s.shapes {
                assert!(sh.bsdf < s.bsdfs.len());
                assert!(sh.shape.bounds().min.is_finite() && sh.shape.bounds().max.is_finite());
            }
            n += 1;
        }
    }
    assert!(n >= 12, "only {n} scene files");
}

#[test]
fn mesh_scenes_have_the_expected_triangle_counts() {
    // Five rectangles and the light are quads, not triangles.
    assert_eq!(triangles(&load("cornell_cubes.xml")), 24);
    assert_eq!(triangles(&load("cornell_suzanne.xml")), 968);
    assert_eq!(triangles(&load("cornell_bunny.xml")), 3674);
    assert_eq!(triangles(&load("cornell_dragon.xml")), 202_520);
    assert_eq!(triangles(&load("glass_bunny.xml")), 3674);
    assert_eq!(triangles(&load("cornell.xml")), 12);
}

#[test]
fn obj_meshes_get_unit_vertex_normals_as_in_mitsuba() {
    let s = load("cornell_bunny.xml");
    let m = s.shapes.iter().find_map(|sh| if let Shape::Mesh(m) = &sh.shape { Some(m) } else { None }).unwrap();
    let n = m.normals.as_ref().expect("Mitsuba computes vertex normals when the OBJ has none");
    assert_eq!(n.len(), m.positions.len());
    assert!(n.iter().all(|n| (n.length() - 1.0).abs() < 1e-4));
    // The bunny stands on the floor, inside the box.
    let b = s.shapes.iter().find(|sh| matches!(sh.shape, Shape::Mesh(_))).unwrap().shape.bounds();
    assert!((b.min.y + 1.0).abs() < 0.01 && b.max.y < 1.0 && b.min.x > -1.0 && b.max.x < 1.0);
}

#[test]
fn defines_override_defaults() {
    let path = scenes_dir().join("cornell.xml");
    let d = |k: &str, v: &str| (k.to_string(), v.to_string());
    let s = load_scene(&path, &[d("spp", "7"), d("res_x", "40"), d("res_y", "30"), d("integrator", "path")]).unwrap();
    assert_eq!((s.camera.spp, s.camera.film.width, s.camera.film.height), (7, 40, 30));
    assert_eq!(s.integrator, IntegratorDesc::new(PathParams::default()));
    let s = load("cornell.xml");
    assert_eq!((s.camera.spp, s.camera.film.width, s.camera.film.height), (400, 256, 192));
    assert!(s.integrator.plugin() == "fiveterm");
}

#[test]
fn furnace_sphere_faces_inwards_around_the_camera() {
    let s = load("furnace.xml");
    assert_eq!(s.shapes.len(), 1);
    let sh = &s.shapes[0];
    assert!(sh.flip_normals);
    let Shape::Sphere(sp) = sh.shape else { panic!("expected a sphere") };
    assert!(sp.center.distance(s.camera.to_world.translation.into()) < 1e-6 && sp.radius == 1.0);
}

/// The scenes compared with Mitsuba (`tests/scenes/`) load and render at one sample per pixel on the
/// native backends.
#[test]
fn mitsuba_comparison_scenes_load_and_render() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenes");
    let defines = [("res_x", "64"), ("res_y", "48"), ("spp", "1")].map(|(k, v)| (k.to_string(), v.to_string()));
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "xml") {
            let s = load_scene(&path, &defines).unwrap_or_else(|e| panic!("{e}"));
            for backend in [caustic::accel::Backend::Brute, caustic::accel::Backend::Octree] {
                let settings = caustic::pipeline::RenderSettings::on(backend);
                let r = caustic::pipeline::render(&s, &settings, None).unwrap();
                assert_eq!((r.film.width, r.film.height), (s.camera.film.crop.width, s.camera.film.crop.height));
                assert_eq!(r.stats.nan_samples, 0, "{}", path.display());
            }
            n += 1;
        }
    }
    assert!(n >= 14, "only {n} scene files");
}

/// The instancing scene compared with Mitsuba: two shape groups, five instances, and the groups' shapes
/// stored once, in their groups' space.
#[test]
fn instancing_scene_has_its_groups_and_instances() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenes/shape_instance.xml");
    let s = load_scene(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((s.groups.len(), s.instances.len()), (2, 5));
    assert_eq!((s.groups[0].shapes.len(), s.groups[1].shapes.len()), (3, 1));
    assert_eq!(s.instances.iter().filter(|i| i.instance.group == 0).count(), 4);
    assert!(s.instances.iter().any(|i| i.instance.to_world.matrix3.determinant() < 0.0), "a mirroring instance");
    // The room's 10 shapes and the 4 shapes of the groups.
    assert_eq!(s.shapes.len(), 10 + 4);
}

#[test]
fn fiveterm_reads_how_deep_caustics_are_estimated() {
    let xml = |v: &str| {
        format!(
            "<scene version=\"3.0.0\"><integrator type=\"fiveterm\">{v}</integrator><sensor type=\"perspective\"/><shape type=\"sphere\"/></scene>"
        )
    };
    use caustic::integrator::{DeepCaustics, FiveTermDesc};
    let deep = |v: &str| {
        let integrator = caustic::loader::load_scene_str(&xml(v), Path::new("s.xml"), &[]).unwrap().integrator;
        match integrator.get::<FiveTermDesc>() {
            Some(p) => p.deep_caustics,
            None => panic!("expected fiveterm, got {integrator:?}"),
        }
    };
    assert_eq!(deep(""), DeepCaustics::Photons);
    assert_eq!(deep("<string name=\"deep_caustics\" value=\"traced\"/>"), DeepCaustics::Traced);
    assert_eq!(deep("<string name=\"deep_caustics\" value=\"photons\"/>"), DeepCaustics::Photons);
}

#[test]
fn a_shape_without_a_bsdf_is_diffuse_and_black_when_it_emits() {
    // Mitsuba 3's `Shape` constructor: `diffuse` with reflectance 0.5, or 0 on an emitter.
    let xml = r#"<scene version="3.0.0">
        <sensor type="perspective"/>
        <shape type="sphere"/>
        <shape type="sphere"><point name="center" value="3, 0, 0"/><emitter type="area"/></shape>
        <shape type="sphere"><point name="center" value="6, 0, 0"/></shape>
    </scene>"#;
    let s = caustic::loader::load_scene_str(xml, &scenes_dir().join("inline.xml"), &[]).expect("scene");
    let at = caustic::bsdf::ShadingPoint::ZERO;
    let (wo, wi) = (glam::Vec3::Z, glam::Vec3::new(0.6, 0.0, 0.8));
    let f =
        |i: usize| s.bsdfs[s.shapes[i].bsdf].eval(&at, wo, wi, caustic::bsdf::Lobes::NON_DELTA) * std::f32::consts::PI;
    for (i, albedo) in [(0, 0.5), (1, 0.0), (2, 0.5)] {
        assert!((f(i) - caustic::color::Rgb::splat(albedo)).abs().max_element() < 1e-6, "shape {i}: {}", f(i));
    }
    assert_eq!(s.shapes[0].bsdf, s.shapes[2].bsdf, "one default BSDF for the shapes that do not emit");
}
