//! Bad input through the binary: each case exits non-zero with one located error line and writes no
//! output file; rays with NaN or infinite components never crash a backend.

mod common;
use common::cli_backend;

use caustic::accel;
use caustic::builtin::cornell_box;
use caustic::geometry::{Geometry, Ray};
use common::backends;
use glam::Vec3;
use std::path::PathBuf;
use std::process::Command;

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("caustic-stress-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn scene(body: &str) -> String {
    format!(
        "<scene version=\"3.0.0\">\n<sensor type=\"perspective\"><film type=\"hdrfilm\"><integer name=\"width\" value=\"8\"/><integer name=\"height\" value=\"8\"/></film></sensor>\n{body}\n</scene>\n"
    )
}

fn obj_scene() -> String {
    scene("<shape type=\"obj\"><string name=\"filename\" value=\"mesh.obj\"/></shape>")
}

/// Runs `caustic render` on `xml` (with `obj` as mesh.obj beside it) and checks the failure contract.
fn fails(name: &str, xml: &[u8], obj: Option<&[u8]>, extra: &[&str], expected: &str) {
    let d = dir().join(name);
    std::fs::create_dir_all(&d).expect("case dir");
    let file = d.join("scene.xml");
    std::fs::write(&file, xml).expect("write scene");
    if let Some(o) = obj {
        std::fs::write(d.join("mesh.obj"), o).expect("write obj");
    }
    let out = d.join("out.exr");
    let o = Command::new(env!("CARGO_BIN_EXE_caustic"))
        .arg("render")
        .arg(&file)
        .arg("-o")
        .arg(&out)
        .args(["--quiet", "--backend", "embree"])
        .args(extra)
        .output()
        .expect("run caustic");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{name}: accepted");
    assert!(!out.exists(), "{name}: left an output file");
    assert_eq!(err.trim().lines().count(), 1, "{name}: expected one error line, got\n{err}");
    assert!(!err.contains("panicked"), "{name}: {err}");
    assert!(err.contains(expected), "{name}: expected \"{expected}\" in {err}");
    // file:line:col of the scene file.
    let located = format!("{}:", file.display());
    let at = err.find(&located).unwrap_or_else(|| panic!("{name}: no location in {err}"));
    let rest: Vec<&str> = err[at + located.len()..].splitn(3, ':').collect();
    assert!(rest.len() == 3 && rest[0].parse::<u32>().is_ok() && rest[1].parse::<u32>().is_ok(), "{name}: {err}");
}

#[test]
fn bad_obj_vertices_and_normals() {
    let tri = "f 1 2 3\n";
    for (name, v, expected) in [
        ("obj_nan", "v nan 0 0\nv 1 0 0\nv 0 1 0\n", "mesh.obj:1: expected a finite number"),
        ("obj_inf", "v 0 0 0\nv inf 0 0\nv 0 1 0\n", "mesh.obj:2: expected a finite number"),
        ("obj_neg_inf", "v 0 0 0\nv 1 0 0\nv 0 -inf 0\n", "mesh.obj:3: expected a finite number"),
        ("obj_1e39", "v 0 0 0\nv 1e39 0 0\nv 0 1 0\n", "mesh.obj:2: \"1e39\" is out of range"),
        ("obj_vn_nan", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 NaN\n", "mesh.obj:4: expected a finite number"),
        ("obj_truncated", "v 0 0 0\nv 1 0 0\nv 0 1", "mesh.obj:3: expected a number, found \"1f\""),
    ] {
        fails(name, obj_scene().as_bytes(), Some(format!("{v}{tri}").as_bytes()), &[], expected);
    }
    let zero_n = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n";
    fails("obj_zero_normal", obj_scene().as_bytes(), Some(zero_n.as_bytes()), &[], "zero or invalid vertex normal");
    // Finite in the file, infinite after to_world.
    let big = "v 0 0 0\nv 3e38 0 0\nv 0 1 0\nf 1 2 3\n";
    let xml = scene("<shape type=\"obj\"><string name=\"filename\" value=\"mesh.obj\"/><transform name=\"to_world\"><scale value=\"10\"/></transform></shape>");
    fails("obj_overflow", xml.as_bytes(), Some(big.as_bytes()), &[], "not finite after `to_world`");
    fails("obj_empty", obj_scene().as_bytes(), Some(b""), &[], "has no faces");
    // Control characters are text: an unknown line, ignored as OBJ readers do; bytes that are not UTF-8 are
    // refused at the first one (byte 10, after the 8 bytes of `v 0 0 0\n` and the two control characters).
    fails("obj_control", obj_scene().as_bytes(), Some(b"v 0 0 0\n\x00\x01"), &[], "mesh.obj\" has no faces");
    let binary = b"v 0 0 0\n\x00\x01\xff\xfe\x89PNG";
    fails("obj_binary", obj_scene().as_bytes(), Some(binary), &[], "not a text OBJ file (invalid UTF-8 at byte 10)");
}

#[test]
fn bad_scene_files_through_the_binary() {
    let sphere = |p: &str| scene(&format!("<shape type=\"sphere\">{p}</shape>"));
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("xml_nan", sphere("<float name=\"radius\" value=\"NaN\"/>").into(), "expected a finite number"),
        ("xml_inf", sphere("<point name=\"center\" value=\"0, inf, 0\"/>").into(), "expected a finite number"),
        ("xml_1e39", sphere("<float name=\"radius\" value=\"1e39\"/>").into(), "out of range"),
        ("radius_zero", sphere("<float name=\"radius\" value=\"0\"/>").into(), "must be positive"),
        ("radius_negative", sphere("<float name=\"radius\" value=\"-2\"/>").into(), "must be positive"),
        ("up_zero", scene("<shape type=\"rectangle\"><transform name=\"to_world\"><lookat origin=\"0,0,0\" target=\"0,0,1\" up=\"0,0,0\"/></transform></shape>").into(), "up vector is zero"),
        ("empty", Vec::new(), "malformed XML"),
        ("binary", vec![0x89, b'P', b'N', b'G', 0, 0xff, 0xfe], "not a text file"),
        ("truncated", scene("<shape type=\"sphere\"/>")[..60].into(), "malformed XML"),
        ("cyclic", scene("<bsdf type=\"twosided\" id=\"a\"><ref id=\"b\"/></bsdf><bsdf type=\"twosided\" id=\"b\"><ref id=\"a\"/></bsdf>").into(), "cyclic reference"),
        ("deep", scene(&format!("{}{}", "<bsdf type=\"twosided\">".repeat(200), "</bsdf>".repeat(200))).into(), "nested more than"),
        ("huge_spp", scene("").replace("</sensor>", "<sampler type=\"independent\"><integer name=\"sample_count\" value=\"99999999999\"/></sampler></sensor>").into(), "sample_count"),
        ("huge_film", scene("").replace("value=\"8\"", "value=\"65536\"").into(), "GiB of memory"),
    ];
    for (name, xml, expected) in cases {
        fails(name, &xml, None, &[], expected);
    }
}

#[test]
fn missing_scene_file_writes_nothing() {
    let out = dir().join("missing.exr");
    let o = Command::new(env!("CARGO_BIN_EXE_caustic"))
        .args(["render", "/nonexistent/scene.xml", "--quiet", "-o"])
        .arg(&out)
        .output()
        .expect("run caustic");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && !out.exists());
    assert!(err.contains("/nonexistent/scene.xml:1:1: cannot read scene file"), "{err}");
}

#[test]
fn huge_spp_on_the_command_line_is_bounded_by_time() {
    let d = dir().join("huge_spp_time");
    std::fs::create_dir_all(&d).expect("dir");
    let file = d.join("scene.xml");
    std::fs::write(&file, scene("<shape type=\"sphere\"/>")).expect("write");
    let out = d.join("out.exr");
    let o = Command::new(env!("CARGO_BIN_EXE_caustic"))
        .arg("render")
        .arg(&file)
        .args(["--quiet", "--spp", "4294967295", "--time", "0.3", "--backend", cli_backend(), "-o"])
        .arg(&out)
        .output()
        .expect("run caustic");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(out.exists());
    let o = Command::new(env!("CARGO_BIN_EXE_caustic"))
        .arg("render")
        .arg(&file)
        .args(["--quiet", "--spp", "99999999999", "-o"])
        .arg(d.join("never.exr"))
        .output()
        .expect("run caustic");
    assert!(!o.status.success() && !d.join("never.exr").exists());
}

/// The valid rays below that reach the Cornell box (walls at +-1, open at z = 1, the light at y = 0.99 in
/// |x|, |z| <= 0.25) at a t an f32 holds, as (ray kind, x, shapes it may hit, t): from the centre along
/// (0, MAX, 1) to the light (shape 5) at t = 0.99 / MAX; along (x, x, 0) to the edge of the ceiling (shape 1)
/// and the green wall (shape 4) at t = 1 / x; from (x, x, x) along (x, x, x) to their corner at
/// t = (1 - x) / x. The others miss: kind 0 and kind 1 with x <= MIN_POSITIVE leave through the open front
/// far from its rim, the x = MAX origins lie 3e38 away and move away, and x = 1e-45 would need
/// t = 1 / x = 7e44 > f32::MAX; t_max = 1e-45 is shorter than every hit.
fn expected_hits() -> Vec<(usize, f32, &'static [u32], f32)> {
    let (max, min) = (f32::MAX, f32::MIN_POSITIVE);
    let edge: &[u32] = &[1, 4];
    vec![
        (1, max, &[5], 0.99 / max),
        (3, max, edge, 1.0 / max),
        (3, min, edge, 1.0 / min),
        (2, min, edge, (1.0 - min) / min),
    ]
}

#[test]
fn rays_with_nan_or_infinite_components_never_crash_a_backend() {
    let g = Geometry::new(cornell_box(4, 4, 1).shapes.into_iter().map(|s| s.shape).collect());
    let bad = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, f32::MAX, f32::MIN_POSITIVE, 1e-45, 0.0];
    let expected = expected_hits();
    for backend in backends() {
        let a = accel::build(backend, &g).expect("backend");
        let mut hits = Vec::new();
        for &x in &bad {
            let rays = [
                (Vec3::new(x, 0.0, 0.0), Vec3::Z),
                (Vec3::ZERO, Vec3::new(0.0, x, 1.0)),
                (Vec3::splat(x), Vec3::splat(x)),
                (Vec3::ZERO, Vec3::new(x, x, 0.0)),
            ];
            for (kind, (o, d)) in rays.into_iter().enumerate() {
                for t_max in [f32::INFINITY, f32::NAN, -1.0, 0.0, 1e-45, f32::MAX] {
                    let ray = Ray::new(o, d);
                    let h = a.intersect(&ray, t_max);
                    let occ = a.occluded(&ray, t_max);
                    if !ray.is_valid() || t_max.is_nan() || t_max <= 0.0 {
                        assert!(h.is_none() && !occ, "{backend}: {ray:?} t_max {t_max} hit");
                    }
                    assert_eq!(h.is_some(), occ, "{backend}: {ray:?} t_max {t_max}: intersect and occluded disagree");
                    if let Some(h) = h {
                        let known = expected.iter().find(|e| e.0 == kind && e.1 == x);
                        let right = known.is_some_and(|e| e.2.contains(&h.shape) && (h.t - e.3).abs() <= 1e-5 * e.3);
                        assert!(right, "{backend}: {ray:?} t_max {t_max}: a hit that is not there: {h:?}");
                        hits.push((kind, x.to_bits(), t_max.to_bits()));
                    }
                }
            }
        }
        // Brute force and the octree find every one, for t_max = inf and MAX. Embree misses them all (and
        // (0, 1e30, 1) too), directions this far from unit length being past its traversal's precision; it
        // may miss them, but must not invent a hit.
        let all = 2 * expected.len();
        match backend {
            accel::Backend::Embree => assert!(hits.len() <= all, "{backend}: {} hits", hits.len()),
            _ => assert_eq!(hits.len(), all, "{backend}: hits {hits:?}"),
        }
    }
}
