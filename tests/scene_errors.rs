//! Malformed scenes: each gives a located error with the expected text, at the place marked `§` in the input.

use caustic::loader::{load_scene, load_scene_str};
use caustic::plugin::SceneError;
use std::path::{Path, PathBuf};

const MARK: char = '§';

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data")
}

/// A scene with a sensor around `body`.
fn scene(body: &str) -> String {
    format!("<scene version=\"3.0.0\">\n<sensor type=\"perspective\"><float name=\"fov\" value=\"40\"/></sensor>\n{body}\n</scene>\n")
}

fn sphere(params: &str) -> String {
    scene(&format!("<shape type=\"sphere\">\n{params}\n</shape>"))
}

/// Removes the marker and returns the text with the marker's 1-based line and column (in characters).
fn unmark(marked: &str) -> (String, u32, u32) {
    let i = marked.find(MARK).unwrap_or_else(|| panic!("no marker in {marked}"));
    let before = &marked[..i];
    let line = before.matches('\n').count() as u32 + 1;
    let col = before.rsplit('\n').next().unwrap_or("").chars().count() as u32 + 1;
    (marked.replacen(MARK, "", 1), line, col)
}

fn check(marked: &str, expected: &str) {
    let (xml, line, col) = unmark(marked);
    let path = data_dir().join("case.xml");
    let err: SceneError = match load_scene_str(&xml, &path, &[]) {
        Ok(_) => panic!("accepted:\n{xml}"),
        Err(e) => e,
    };
    let shown = err.to_string();
    assert!(shown.contains(expected), "expected \"{expected}\" in\n  {shown}\nfor\n{xml}");
    assert_eq!((err.loc.line, err.loc.col), (line, col), "wrong place: {shown}\nfor\n{xml}");
    assert!(shown.starts_with(&format!("{}:{line}:{col}: ", path.display())), "{shown}");
}

/// Runs [`check`] on every case and reports all the failures together.
fn check_all(cases: &[(String, &str)]) {
    let failures: Vec<String> = cases
        .iter()
        .filter_map(|(m, e)| std::panic::catch_unwind(|| check(m, e)).err())
        .map(|p| p.downcast_ref::<String>().cloned().unwrap_or_default())
        .collect();
    assert!(failures.is_empty(), "{} of {} cases failed:\n{}", failures.len(), cases.len(), failures.join("\n---\n"));
}

#[test]
fn malformed_inputs_give_located_errors() {
    let cases: Vec<(String, &str)> = vec![
        // XML itself
        ("§<scene version=\"3.0.0\"><shape type=\"sphere\">".into(), "malformed XML: the root node was opened but never closed"),
        ("§".into(), "malformed XML"),
        ("<scene version=\"3.0.0\">\n  <shape type=\"sphere\">§</bsdf>\n</scene>".into(), "malformed XML"),
        ("§<scene>\n</scene>".into(), "needs a `version`"),
        ("<scene version=\"§3.0\"/>".into(), "expected a version such as \"3.0.0\""),
        ("§<scene version=\"3.0.0\"/>".into(), "has no <sensor>"),
        ("§<mitsuba version=\"3.0.0\"/>".into(), "expected <scene"),
        // tags, plugins, parameters
        (scene("§<foo/>"), "unsupported tag <foo>"),
        (scene("<shape type=\"§torus\"/>"), "unsupported shape type \"torus\""),
        (scene("§<shape type=\"cylinder\"><point name=\"p1\" value=\"0\"/></shape>"), "`p0` and `p1` coincide"),
        (scene("<shape type=\"sphere\" §foo=\"1\"/>"), "unexpected attribute `foo`"),
        (sphere("<float name=\"§radus\" value=\"1\"/>"), "`radus` is not a parameter of <shape type=\"sphere\">"),
        (sphere("§<floaty name=\"radius\" value=\"1\"/>"), "unknown tag <floaty>"),
        (sphere("§<string name=\"radius\" value=\"1\"/>"), "`radius` must be <float> or <integer>, found <string>"),
        (sphere("<float name=\"radius\" value=\"1\"/>\n<float name=\"§radius\" value=\"2\"/>"), "given twice"),
        (sphere("§<default name=\"r\" value=\"1\"/>"), "only allowed directly inside <scene>"),
        (scene("§<emitter type=\"area\"/>"), "must be nested inside a <shape>"),
        (scene("<integrator type=\"§bdpt\"/>"), "unsupported integrator type \"bdpt\""),
        // values
        (sphere("<float name=\"radius\" value=\"§1.0x\"/>"), "expected a number, found \"1.0x\""),
        (sphere("<float name=\"radius\" value=\"§NaN\"/>"), "expected a finite number"),
        (sphere("<float name=\"radius\" value=\"§inf\"/>"), "expected a finite number"),
        (sphere("<float name=\"radius\" value=\"§1e39\"/>"), "out of range for a 32-bit float"),
        (sphere("<float name=\"radius\" value=\"§-1\"/>"), "`radius` must be positive, found -1"),
        (sphere("<float name=\"radius\" value=\"§$r\"/>"), "parameter `$r` has no value"),
        (sphere("<point name=\"center\" value=\"§1, 2\"/>"), "expected three numbers"),
        (sphere("<boolean name=\"flip_normals\" value=\"§yes\"/>"), "expected \"true\" or \"false\""),
        (sphere("<bsdf type=\"diffuse\"><rgb name=\"reflectance\" value=\"§1.5, 0, 0\"/></bsdf>"), "in [0, 1] in every channel"),
        // transforms
        (sphere("<transform name=\"to_world\">§<rotate angle=\"30\"/></transform>"), "zero-length axis"),
        (sphere("<transform name=\"to_world\"><lookat origin=\"0,0,0\" target=\"0,0,-1\" up=\"§0,0,0\"/></transform>"), "up vector is zero"),
        (sphere("<transform name=\"to_world\"><lookat origin=\"0,0,0\" target=\"0,0,-1\" up=\"§0,0,1\"/></transform>"), "parallel to the view direction"),
        (sphere("<transform name=\"to_world\"><matrix value=\"§1 0 0 0 0 1 0 0 0 0 1 0 0 0 0\"/></transform>"), "needs 16 (or 9) numbers, found 15"),
        (sphere("<transform name=\"to_world\"><matrix value=\"§1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1\"/></transform>"), "must be affine"),
        (sphere("§<transform name=\"to_world\"><scale x=\"2\"/></transform>"), "non-uniform scale or shear"),
        (sphere("§<transform name=\"to_world\"><scale z=\"0\"/></transform>"), "singular"),
        (sphere("<transform name=\"to_world\">§<shear/></transform>"), "unknown transform <shear>"),
        // references
        (sphere("<ref id=\"§nope\"/>"), "reference to unknown id \"nope\""),
        (scene("<bsdf type=\"twosided\" id=\"a\">\n  §<ref id=\"a\"/>\n</bsdf>"), "cyclic reference"),
        (scene("<bsdf type=\"twosided\" id=\"a\"><ref id=\"b\"/></bsdf>\n<bsdf type=\"twosided\" id=\"b\">§<ref id=\"a\"/></bsdf>"), "cyclic reference"),
        (scene("<bsdf type=\"diffuse\" id=\"a\"/>\n<bsdf type=\"diffuse\" id=\"§a\"/>"), "declared twice"),
        (sphere("<ref id=\"e\"/>").replace("<shape", "<emitter type=\"point\" id=\"e\"/>\n<shape").replacen("<ref", "§<ref", 1), "a shape can only carry an \"area\" emitter, found \"point\""),
        // BSDFs
        (sphere("<bsdf type=\"conductor\"><string name=\"material\" value=\"§Unobtainium\"/></bsdf>"), "unknown conductor material \"Unobtainium\""),
        (sphere("<bsdf type=\"conductor\"><string name=\"material\" value=\"§Au\"/><float name=\"eta\" value=\"1\"/></bsdf>"), "either `material` or `eta` and `k`"),
        (sphere("<bsdf type=\"conductor\"><float name=\"k\" value=\"§-1\"/></bsdf>"), "`k` must be finite and >= 0"),
        (sphere("<bsdf type=\"conductor\"><rgb name=\"eta\" value=\"§1, nan, 1\"/></bsdf>"), "`eta`: expected a finite number"),
        (sphere("<bsdf type=\"dielectric\"><string name=\"fresnel\" value=\"§fast\"/></bsdf>"), "unknown fresnel \"fast\""),
        (sphere("<bsdf type=\"thindielectric\"><float name=\"ext_ior\" value=\"§-1\"/></bsdf>"), "`ext_ior` must be positive"),
        (sphere("§<bsdf type=\"plastic\"><float name=\"int_ior\" value=\"1e-45\"/><float name=\"ext_ior\" value=\"3e38\"/></bsdf>"), "not a usable index ratio"),
        (sphere("<bsdf type=\"plastic\"><rgb name=\"diffuse_reflectance\" value=\"§1.5\"/></bsdf>"), "`diffuse_reflectance` must be in [0, 1]"),
        (sphere("<bsdf type=\"plastic\"><boolean name=\"nonlinear\" value=\"§maybe\"/></bsdf>"), "maybe"),
        (sphere("<bsdf type=\"dielectric\"><string name=\"int_ior\" value=\"§glass\"/></bsdf>"), "unknown material \"glass\""),
        (sphere("<bsdf type=\"dielectric\"><float name=\"int_ior\" value=\"§0\"/></bsdf>"), "`int_ior` must be positive"),
        (sphere("<bsdf type=\"blendbsdf\"><float name=\"weight\" value=\"§1.5\"/><bsdf type=\"diffuse\"/><bsdf type=\"diffuse\"/></bsdf>"), "`weight` must be in [0, 1]"),
        (sphere("§<bsdf type=\"blendbsdf\"><float name=\"weight\" value=\"0.5\"/><bsdf type=\"diffuse\"/></bsdf>"), "exactly two nested BSDFs, found 1"),
        (sphere("§<bsdf type=\"twosided\"><bsdf type=\"diffuse\"/><bsdf type=\"diffuse\"/><bsdf type=\"diffuse\"/></bsdf>"), "twosided needs one or two nested BSDFs, found 3"),
        (sphere("§<bsdf type=\"mask\"><float name=\"opacity\" value=\"0.5\"/></bsdf>"), "mask needs exactly one nested BSDF, found 0"),
        (sphere("<bsdf type=\"mask\"><float name=\"opacity\" value=\"§2\"/><bsdf type=\"diffuse\"/></bsdf>"), "`opacity` must be in [0, 1]"),
        (sphere("<bsdf type=\"null\"><float name=\"§opacity\" value=\"1\"/></bsdf>"), "opacity"),
        (sphere("<bsdf type=\"§velvet\"/>"), "unsupported BSDF type \"velvet\""),
        (sphere("<bsdf type=\"roughconductor\"><float name=\"alpha\" value=\"§0\"/></bsdf>"), "`alpha` must be positive, found 0"),
        (sphere("<bsdf type=\"roughconductor\"><float name=\"alpha\" value=\"§-0.1\"/></bsdf>"), "`alpha` must be positive"),
        (sphere("<bsdf type=\"roughconductor\"><float name=\"alpha\" value=\"§NaN\"/></bsdf>"), "expected a finite number"),
        (sphere("<bsdf type=\"roughconductor\"><float name=\"alpha_u\" value=\"0.1\"/><float name=\"alpha_v\" value=\"§0\"/></bsdf>"), "`alpha_v` must be positive"),
        (sphere("<bsdf type=\"roughconductor\">§<float name=\"alpha_u\" value=\"0.1\"/></bsdf>"), "`alpha_u` and `alpha_v` must be given together"),
        (sphere("<bsdf type=\"roughconductor\"><float name=\"alpha\" value=\"0.1\"/>§<float name=\"alpha_u\" value=\"0.1\"/><float name=\"alpha_v\" value=\"0.1\"/></bsdf>"), "either `alpha` or `alpha_u` and `alpha_v`"),
        (sphere("<bsdf type=\"roughconductor\"><string name=\"distribution\" value=\"§phong\"/></bsdf>"), "unknown distribution \"phong\"; expected \"beckmann\" or \"ggx\""),
        (sphere("<bsdf type=\"roughconductor\"><string name=\"material\" value=\"§Unobtainium\"/></bsdf>"), "unknown conductor material \"Unobtainium\""),
        (sphere("<bsdf type=\"roughconductor\"><string name=\"material\" value=\"§Au\"/><rgb name=\"eta\" value=\"1\"/></bsdf>"), "give either `material` or `eta` and `k`, not both"),
        (sphere("<bsdf type=\"roughconductor\"><float name=\"§roughness\" value=\"0.1\"/></bsdf>"), "`roughness` is not a parameter of <bsdf type=\"roughconductor\">"),
        (sphere("<bsdf type=\"roughdielectric\"><string name=\"distribution\" value=\"§phong\"/></bsdf>"), "unknown distribution \"phong\"; expected \"beckmann\" or \"ggx\""),
        (sphere("<bsdf type=\"roughdielectric\"><float name=\"alpha\" value=\"§0\"/></bsdf>"), "`alpha` must be positive, found 0"),
        (sphere("<bsdf type=\"roughdielectric\"><float name=\"alpha\" value=\"0.1\"/>§<float name=\"alpha_u\" value=\"0.1\"/><float name=\"alpha_v\" value=\"0.1\"/></bsdf>"), "either `alpha` or `alpha_u` and `alpha_v`"),
        (sphere("<bsdf type=\"roughdielectric\">§<float name=\"alpha_v\" value=\"0.1\"/></bsdf>"), "`alpha_u` and `alpha_v` must be given together"),
        (sphere("§<bsdf type=\"roughdielectric\"><float name=\"int_ior\" value=\"1.3\"/><float name=\"ext_ior\" value=\"1.3\"/></bsdf>"), "indices of refraction must differ"),
        (sphere("<bsdf type=\"roughdielectric\"><float name=\"§fresnel\" value=\"1\"/></bsdf>"), "`fresnel` is not a parameter of <bsdf type=\"roughdielectric\">"),
        (sphere("<bsdf type=\"roughplastic\"><string name=\"distribution\" value=\"§phong\"/></bsdf>"), "unknown distribution \"phong\"; expected \"beckmann\" or \"ggx\""),
        (sphere("<bsdf type=\"roughplastic\"><float name=\"alpha\" value=\"§-1\"/></bsdf>"), "`alpha` must be positive, found -1"),
        (sphere("<bsdf type=\"roughplastic\"><float name=\"alpha\" value=\"0.1\"/>§<float name=\"alpha_u\" value=\"0.1\"/><float name=\"alpha_v\" value=\"0.1\"/></bsdf>"), "either `alpha` or `alpha_u` and `alpha_v`"),
        (sphere("<bsdf type=\"roughplastic\">§<float name=\"alpha_u\" value=\"0.1\"/><float name=\"alpha_v\" value=\"0.3\"/></bsdf>"), "roughplastic does not support anisotropic roughness"),
        (sphere("<bsdf type=\"roughplastic\">§<texture type=\"checkerboard\" name=\"alpha\"/></bsdf>"), "`alpha` of roughplastic is a float in Mitsuba 3, not a texture"),
        (sphere("<bsdf type=\"roughplastic\"><rgb name=\"diffuse_reflectance\" value=\"§1.5\"/></bsdf>"), "`diffuse_reflectance` must be in [0, 1]"),
        // sensor, film, sampler, integrator
        ("<scene version=\"3.0.0\"><sensor type=\"perspective\"><float name=\"fov\" value=\"§180\"/></sensor></scene>".into(), "`fov` must be in (0, 180)"),
        ("<scene version=\"3.0.0\"><sensor type=\"perspective\">§<transform name=\"to_world\"><scale value=\"2\"/></transform></sensor></scene>".into(), "must not scale"),
        ("<scene version=\"3.0.0\"><sensor type=\"perspective\"><film type=\"hdrfilm\"><integer name=\"width\" value=\"§2.5\"/></film></sensor></scene>".into(), "expected an integer"),
        ("<scene version=\"3.0.0\"><sensor type=\"perspective\"><film type=\"hdrfilm\"><integer name=\"height\" value=\"§0\"/></film></sensor></scene>".into(), "`height` must be in [1, 65536]"),
        ("<scene version=\"3.0.0\"><sensor type=\"perspective\"><film type=\"hdrfilm\"><rfilter type=\"gaussian\"><float name=\"stddev\" value=\"§-1\"/></rfilter></film></sensor></scene>".into(), "`stddev` must be in (0, 16]"),
        ("<scene version=\"3.0.0\"><sensor type=\"perspective\"><film type=\"hdrfilm\"><rfilter type=\"box\"><float name=\"§radius\" value=\"1\"/></rfilter></film></sensor></scene>".into(), "`radius` is not a parameter"),
        ("<scene version=\"3.0.0\"><sensor type=\"perspective\"><film type=\"hdrfilm\"><rfilter type=\"§sinc\"/></film></sensor></scene>".into(), "unsupported rfilter \"sinc\""),
        ("<scene version=\"3.0.0\"><sensor type=\"perspective\"><film type=\"hdrfilm\"><string name=\"pixel_format\" value=\"§rgbw\"/></film></sensor></scene>".into(), "`pixel_format` must be one of"),
        ("<scene version=\"3.0.0\"><sensor type=\"perspective\">§<film type=\"hdrfilm\"><integer name=\"width\" value=\"16\"/><integer name=\"crop_offset_x\" value=\"10\"/></film></sensor></scene>".into(), "reaches beyond the 16x576 film"),
        ("<scene version=\"3.0.0\"><sensor type=\"§radiancemeter\"/></scene>".into(), "unsupported sensor type \"radiancemeter\""),
        ("<scene version=\"3.0.0\">§<sensor type=\"thinlens\"><float name=\"focus_distance\" value=\"1\"/></sensor></scene>".into(), "needs <float name=\"aperture_radius\">"),
        (scene("<include filename=\"§missing.xml\"/>"), "included file \"missing.xml\" not found"),
        (scene("<emitter type=\"spot\"><float name=\"beam_width\" value=\"§30\"/></emitter>"), "`beam_width` must be in [0, cutoff_angle] degrees"),
        (scene("<emitter type=\"§projector\"/>"), "unsupported emitter type \"projector\""),
        (scene("§<emitter type=\"area\" id=\"lonely\"/>"), "an area emitter must be nested inside a <shape> or referenced by one"),
        (scene("<emitter type=\"area\" id=\"e\"><float name=\"§power\" value=\"1\"/></emitter><shape type=\"sphere\"><ref id=\"e\"/></shape>"), "`power` is not a parameter"),
        (scene("<emitter type=\"area\" id=\"e\"/><shape type=\"sphere\"><ref id=\"e\"/></shape><shape type=\"cube\">§<ref id=\"e\"/></shape>"), "already attached to another shape"),
        ("<scene version=\"3.0.0\"><sensor type=\"perspective\"><float name=\"shutter_open\" value=\"1\"/><float name=\"shutter_close\" value=\"§0.5\"/></sensor></scene>".into(), "at least shutter_open"),
        (sphere("§<animation name=\"to_world\"/>"), "<animation> (motion blur) is not supported"),
        (scene("<emitter type=\"constant\"/>\n§<emitter type=\"constant\"/>"), "only one environment emitter"),
        (sphere("<bsdf type=\"diffuse\"><spectrum name=\"reflectance\" value=\"§500:0.2, 450:0.3\"/></bsdf>"), "wavelengths must increase"),
        (sphere("<bsdf type=\"diffuse\"><spectrum name=\"reflectance\" value=\"§500:0.2\"/></bsdf>"), "at least two wavelength:value pairs"),
        (sphere("<bsdf type=\"diffuse\"><spectrum name=\"reflectance\" filename=\"§missing.spd\"/></bsdf>"), "cannot read spectrum file"),
        (scene("<emitter type=\"directional\">§<vector name=\"direction\" value=\"0, 0, 0\"/></emitter>"), "direction is zero"),
        (scene("<path value=\"§no_such_folder\"/>"), "<path>: folder"),
        (scene("<alias id=\"§nothing\" as=\"x\"/>"), "<alias> of unknown id \"nothing\""),
        (sphere("§<path value=\".\"/>"), "<path> is only allowed directly inside <scene>"),
        ("<scene version=\"3.0.0\"><sensor type=\"perspective\"><sampler type=\"§halton\"/></sensor></scene>".into(), "unsupported sampler type"),
        (scene("<integrator type=\"fiveterm\"><float name=\"alpha\" value=\"§0\"/></integrator>"), "`alpha` must be in (0, 1]"),
        (scene("<integrator type=\"fiveterm\"><string name=\"terms\" value=\"§1,6\"/></integrator>"), "expected term numbers 1 to 5"),
        (scene("<integrator type=\"fiveterm\"><float name=\"rr_termination\" value=\"§1\"/></integrator>"), "in (0, 1)"),
        (scene("<integrator type=\"fiveterm\"><string name=\"deep_caustics\" value=\"§gathered\"/></integrator>"), "expected photons or traced"),
        (scene("<integrator type=\"fiveterm\"><string name=\"photon_filter\" value=\"§gauss\"/></integrator>"), "expected box, cone or epanechnikov"),
        (scene("<integrator type=\"path\"><integer name=\"max_depth\" value=\"§-2\"/></integrator>"), "`max_depth` must be in [-1,"),
        // meshes
        (scene("<shape type=\"obj\"><string name=\"filename\" value=\"§missing.obj\"/></shape>"), "cannot read mesh file"),
        (scene("<shape type=\"obj\"><string name=\"filename\" value=\"§bad_index.obj\"/></shape>"), "bad_index.obj:4: face refers to vertex 9, but only 3 are defined"),
        (scene("<shape type=\"obj\"><string name=\"filename\" value=\"§zero_index.obj\"/></shape>"), "zero_index.obj:4: face refers to vertex 0"),
        (scene("<shape type=\"obj\"><string name=\"filename\" value=\"§bad_normal.obj\"/></shape>"), "bad_normal.obj:5: face refers to normal 2, but only 1"),
        (scene("<shape type=\"obj\"><string name=\"filename\" value=\"§short_face.obj\"/></shape>"), "short_face.obj:4: a face needs at least three vertices"),
        (scene("<shape type=\"obj\"><string name=\"filename\" value=\"§nan_vertex.obj\"/></shape>"), "nan_vertex.obj:2: expected a finite number"),
        (scene("<shape type=\"obj\"><string name=\"filename\" value=\"§empty.obj\"/></shape>"), "has no faces"),
        (scene("<shape type=\"obj\"><string name=\"filename\" value=\"§binary.obj\"/></shape>"), "is not a text OBJ file"),
        (scene("§<shape type=\"obj\"/>"), "needs <string name=\"filename\">"),
        (scene("<shape type=\"serialized\"><string name=\"filename\" value=\"§shapes.serialized\"/><integer name=\"shape_index\" value=\"5\"/></shape>"), "shape_index 5 is out of range: the file holds 2 shape(s)"),
        (scene("<shape type=\"serialized\"><string name=\"filename\" value=\"§corrupt.serialized\"/></shape>"), "corrupt or truncated shape data"),
        (scene("<shape type=\"serialized\"><string name=\"filename\" value=\"§bad_face.ply\"/></shape>"), "bad magic number"),
        (scene("<shape type=\"ply\"><string name=\"filename\" value=\"§bad_face.ply\"/></shape>"), "face refers to vertex 5, but only 3 are defined"),
        (scene("<shape type=\"ply\"><string name=\"filename\" value=\"§empty.obj\"/></shape>"), "not a PLY file"),
    ];
    assert!(cases.len() >= 30);
    check_all(&cases);
}

/// Environment maps that cannot be used: each a located error, before anything renders.
#[test]
fn bad_environment_maps_give_located_errors() {
    let dir = std::env::temp_dir().join(format!("caustic-bad-envmaps-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch folder");
    let exr = |name: &str, w: usize, h: usize, v: f32| {
        let path = dir.join(name);
        exr::prelude::write_rgb_file(&path, w, h, |x, _| (if x == 1 { v } else { 0.5 }, 0.5, 0.5)).expect("exr");
        path.display().to_string()
    };
    let text = dir.join("text.exr");
    std::fs::write(&text, "not an image\n").expect("text file");
    let (nan, inf, negative, small, good) = (
        exr("nan.exr", 4, 3, f32::NAN),
        exr("inf.exr", 4, 3, f32::INFINITY),
        exr("neg.exr", 4, 3, -1.0),
        exr("small.exr", 4, 2, 1.0),
        exr("good.exr", 4, 3, 1.0),
    );
    let env = |params: &str| scene(&format!("<emitter type=\"envmap\">{params}</emitter>"));
    let file = |f: &str| format!("<string name=\"filename\" value=\"§{f}\"/>");
    let cases = [
        (scene("§<emitter type=\"envmap\"><float name=\"scale\" value=\"2\"/></emitter>"), "an envmap needs <string name=\"filename\">".to_string()),
        (env(&file(&text.display().to_string())), "is not an image of a known format".into()),
        (env(&file(&dir.join("missing.exr").display().to_string())), "cannot read image".into()),
        (env(&file(&nan)), "3 pixels that are NaN, infinite or negative, the first at (1, 0)".into()),
        (env(&file(&inf)), "NaN, infinite or negative".into()),
        (env(&file(&negative)), "NaN, infinite or negative".into()),
        (env(&file(&small)), "has 4x2 pixels; it needs at least 2x3".into()),
        (env(&format!("<string name=\"filename\" value=\"{good}\"/>§<transform name=\"to_world\"><scale x=\"2\"/></transform>")), "must be a rotation".into()),
        (env(&format!("<string name=\"filename\" value=\"{good}\"/><boolean name=\"mis_compensation\" value=\"§true\"/>")), "`mis_compensation` is not supported".into()),
        (env(&format!("<string name=\"filename\" value=\"{good}\"/><float name=\"scale\" value=\"§-1\"/>")), "`scale` must be".into()),
        (scene(&format!("<emitter type=\"constant\"/>\n§<emitter type=\"envmap\"><string name=\"filename\" value=\"{good}\"/></emitter>")), "only one environment emitter".into()),
    ];
    for (marked, expected) in &cases {
        check(marked, expected);
    }
}

#[test]
fn deep_nesting_is_bounded() {
    let n = 100;
    let mut body = String::new();
    for i in 0..n {
        // The shape is the first of the 64 levels.
        if i == 63 {
            body.push(MARK);
        }
        body.push_str("<bsdf type=\"twosided\">");
    }
    body.push_str("<bsdf type=\"diffuse\"/>");
    body.push_str(&"</bsdf>".repeat(n));
    check(&sphere(&body), "nested more than 64 deep");
}

#[test]
fn very_deep_xml_does_not_crash() {
    let n = 100_000;
    let xml = format!("<scene version=\"3.0.0\">{}{}</scene>", "<shape type=\"cube\">".repeat(n), "</shape>".repeat(n));
    assert!(load_scene_str(&xml, Path::new("deep.xml"), &[]).is_err());
}

#[test]
fn binary_and_missing_scene_files_are_located_errors() {
    let e = load_scene(&data_dir().join("binary.xml"), &[]).unwrap_err();
    assert!(e.to_string().ends_with("binary.xml:1:1: not a text file: invalid UTF-8 at byte 1"), "{e}");
    let e = load_scene(&data_dir().join("no_such_scene.xml"), &[]).unwrap_err();
    assert!(e.to_string().contains("no_such_scene.xml:1:1: cannot read scene file"), "{e}");
}

#[test]
fn a_define_without_value_is_an_error_and_defines_win_over_defaults() {
    let xml = scene(
        "<default name=\"r\" value=\"-1\"/>\n<shape type=\"sphere\"><float name=\"radius\" value=\"$r\"/></shape>",
    );
    assert!(load_scene_str(&xml, Path::new("d.xml"), &[]).unwrap_err().to_string().contains("must be positive"));
    let s = load_scene_str(&xml, Path::new("d.xml"), &[("r".into(), "2".into())]).unwrap();
    assert_eq!(s.shapes.len(), 1);
}

/// Shape groups and instances (Mitsuba 3's `shapegroup` and `instance`): what Mitsuba refuses is refused
/// here too, each at its place, and nothing panics.
#[test]
fn instancing_errors_are_located() {
    let group = "<shape type=\"shapegroup\" id=\"g\"><shape type=\"sphere\"/></shape>\n";
    let cases: Vec<(String, &str)> = vec![
        (scene("<shape type=\"instance\"><ref id=\"§nope\"/></shape>"), "reference to unknown id \"nope\""),
        (scene("<bsdf type=\"diffuse\" id=\"b\"/>\n<shape type=\"instance\">§<ref id=\"b\"/></shape>"), "an instance can only hold a <shape type=\"shapegroup\">; found a <bsdf type=\"diffuse\">"),
        (scene("<shape type=\"sphere\" id=\"s\"/>\n<shape type=\"instance\">§<ref id=\"s\"/></shape>"), "found a <shape type=\"sphere\">"),
        (scene("§<shape type=\"instance\"/>"), "an instance needs the shape group it places"),
        (scene(&format!("{group}§<shape type=\"instance\">\n<transform name=\"to_world\"><translate x=\"1\"/></transform>\n</shape>")), "an instance needs the shape group"),
        (scene(&format!("{group}<shape type=\"instance\"><ref id=\"g\"/>§<ref id=\"g\"/></shape>")), "exactly one shape group"),
        (scene(&format!("{group}<shape type=\"instance\"><ref id=\"g\"/>§<bsdf type=\"diffuse\"/></shape>")), "found a <bsdf type=\"diffuse\">"),
        (scene(&format!("{group}<shape type=\"instance\"><ref id=\"g\"/><float name=\"§radius\" value=\"1\"/></shape>")), "`radius` is not a parameter of <shape type=\"instance\">; expected one of: to_world"),
        (scene(&format!("{group}<shape type=\"instance\"><ref id=\"g\"/>§<transform name=\"to_world\"><scale y=\"0\"/></transform></shape>")), "`to_world` is singular"),
        (scene("<shape type=\"shapegroup\" id=\"g\"><shape type=\"sphere\">§<emitter type=\"area\"/></shape></shape>"), "cannot carry an emitter (instancing of emitters is not supported"),
        (scene("<shape type=\"disk\"><emitter type=\"area\" id=\"e\"/></shape>\n<shape type=\"shapegroup\"><shape type=\"cube\">§<ref id=\"e\"/></shape></shape>"), "cannot carry an emitter"),
        (scene("<shape type=\"shapegroup\" id=\"g\">§<shape type=\"shapegroup\"/></shape>"), "cannot hold another shape group"),
        (scene("<shape type=\"shapegroup\" id=\"g\">§<ref id=\"g\"/></shape>"), "cannot hold another shape group"),
        (scene(&format!("{group}<shape type=\"shapegroup\">§<shape type=\"instance\"><ref id=\"g\"/></shape></shape>")), "cannot hold an instance (nested instancing"),
        (scene("<shape type=\"shapegroup\"><float name=\"§scale\" value=\"1\"/></shape>"), "`scale` is not a parameter of <shape type=\"shapegroup\">"),
        (scene("<shape type=\"shapegroup\">§<bsdf type=\"diffuse\"/></shape>"), "a <bsdf> is not allowed inside <shape type=\"shapegroup\">"),
        (scene("<shape type=\"shapegroup\"><shape type=\"sphere\"><float name=\"radius\" value=\"§-1\"/></shape></shape>"), "`radius` must be positive"),
        (scene("<shape type=\"shapegroup\" id=\"g\"><shape type=\"§torus\"/></shape>"), "unsupported shape type \"torus\""),
        (scene("<shape type=\"instance\">§<shape type=\"shapegroup\"><shape type=\"sphere\"/></shape></shape>"), "a shape group cannot be written inside an instance"),
    ];
    check_all(&cases);
}

/// A group declared after the instances that use it is built once; a group that no instance places
/// renders nothing.
#[test]
fn shape_groups_are_built_once_and_seen_only_through_instances() {
    let xml = scene(concat!(
        "<shape type=\"instance\"><ref id=\"g\"/></shape>\n",
        "<shape type=\"shapegroup\" id=\"g\"><shape type=\"sphere\"/><shape type=\"cube\"/></shape>\n",
        "<shape type=\"instance\"><ref id=\"g\"/><transform name=\"to_world\"><translate x=\"3\"/></transform></shape>\n",
        "<shape type=\"shapegroup\" id=\"h\"><shape type=\"rectangle\"/></shape>\n",
        "<shape type=\"instance\"><ref id=\"h\"/></shape>\n",
        "<shape type=\"shapegroup\" id=\"unused\"><shape type=\"sphere\"/></shape>\n",
        "<shape type=\"disk\"/>",
    ));
    let s = load_scene_str(&xml, Path::new("g.xml"), &[]).unwrap();
    assert_eq!((s.shapes.len(), s.groups.len(), s.instances.len()), (5, 3, 3));
    assert_eq!(s.instances.iter().map(|i| i.instance.group).collect::<Vec<_>>(), [0, 0, 1]);
    assert_eq!(s.groups[0].shapes, [0, 1]);
    assert_eq!(s.groups[1].shapes, [2]);
    assert_eq!(s.groups[2].shapes, [3]);
    assert_eq!(s.instances[1].instance.to_world.translation.x, 3.0);
    let scene = caustic::scene::render_scene::RenderScene::build(&s, caustic::accel::Backend::Octree).unwrap();
    // The disk, and the three instances: the unused group's sphere is nowhere.
    assert_eq!(scene.geometry.placed().len(), 1 + 2 * 2 + 1);
}
