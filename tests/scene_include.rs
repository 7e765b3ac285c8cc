//! Scenes split over files: `<include>`, `<path>`, `<alias>`, `<default>`s of included files, and files
//! written for Mitsuba before 2.0 (camelCase names, upgraded as Mitsuba 3 does).

use caustic::bsdf::{Bsdf, Dielectric, Lambertian};
use caustic::integrator::{DirectLighting, PathParams};
use caustic::loader::load_scene_str;
use caustic::scene::desc::{IntegratorDesc, SceneDesc};
use glam::Vec3;
use std::path::{Path, PathBuf};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(name)
}

const SENSOR: &str = r#"<sensor type="perspective"><float name="fov" value="40"/></sensor>"#;

fn load(body: &str) -> Result<SceneDesc, caustic::plugin::SceneError> {
    load_scene_str(&format!("<scene version=\"3.0.0\">{SENSOR}{body}</scene>"), &data("main.xml"), &[])
}

/// The albedo of a Lambertian BSDF.
fn albedo(b: &dyn Bsdf) -> Option<Vec3> {
    (b as &dyn std::any::Any).downcast_ref::<Lambertian>().and_then(|l| l.reflectance.constant())
}

#[test]
fn included_objects_defaults_and_nested_includes_are_spliced_in() {
    let s = load(
        r#"<include filename="include/materials.xml"/>
           <shape type="sphere"><ref id="grey"/></shape>"#,
    )
    .unwrap();
    // The rectangle light of the nested include, then the sphere with the included BSDF.
    assert_eq!(s.shapes.len(), 2);
    assert_eq!(s.shapes[0].emitter.as_ref().unwrap().radiance, Vec3::splat(4.0));
    assert_eq!(albedo(s.bsdfs[s.shapes[1].bsdf].as_ref()), Some(Vec3::splat(0.25)));
    // A -D value (or the including file's own <default>) wins over the included file's default.
    let xml = format!(
        "<scene version=\"3.0.0\">{SENSOR}<include filename=\"include/materials.xml\"/><shape type=\"sphere\"><ref id=\"grey\"/></shape></scene>"
    );
    let s = load_scene_str(&xml, &data("main.xml"), &[("albedo".into(), "0.5".into())]).unwrap();
    assert_eq!(albedo(s.bsdfs[s.shapes[1].bsdf].as_ref()), Some(Vec3::splat(0.5)));
}

#[test]
fn an_included_object_takes_the_place_of_the_include() {
    let s = load(r#"<shape type="sphere"><include filename="include/bsdf_only.xml"/></shape>"#).unwrap();
    assert_eq!(albedo(s.bsdfs[s.shapes[0].bsdf].as_ref()), Some(Vec3::new(0.5, 0.25, 0.125)));
}

#[test]
fn path_adds_a_search_folder_for_later_file_names() {
    let mesh = r#"<shape type="obj"><string name="filename" value="tri.obj"/></shape>"#;
    let err = load(mesh).unwrap_err().to_string();
    assert!(err.contains("cannot read mesh file"), "{err}");
    let s = load(&format!(r#"<path value="include/meshes"/>{mesh}"#)).unwrap();
    assert_eq!(s.shapes.len(), 1);
    // Includes are found through the search folders too.
    let s = load(r#"<path value="include"/><include filename="light.xml"/>"#).unwrap();
    assert_eq!(s.shapes.len(), 1);
}

#[test]
fn alias_names_an_object_twice() {
    let s = load(
        r#"<bsdf type="diffuse" id="a"><rgb name="reflectance" value="0.1"/></bsdf>
           <alias id="a" as="b"/>
           <shape type="sphere"><ref id="b"/></shape>
           <shape type="sphere"><ref id="a"/></shape>"#,
    )
    .unwrap();
    assert_eq!(s.shapes[0].bsdf, s.shapes[1].bsdf, "one BSDF under two names");
    let err = load(r#"<bsdf type="diffuse" id="a"/><bsdf type="diffuse" id="b"/><alias id="a" as="b"/>"#).unwrap_err();
    assert!(err.to_string().contains("id \"b\" is declared twice"), "{err}");
}

#[test]
fn include_cycles_and_errors_inside_included_files_are_located_there() {
    let err = load(r#"<include filename="include/cycle_a.xml"/>"#).unwrap_err();
    let shown = err.to_string();
    assert!(shown.contains("<include> cycle"), "{shown}");
    assert!(err.loc.file.ends_with("include/cycle_b.xml") && err.loc.line == 2, "{shown}");
    let err = load(r#"<include filename="include/bad_inner.xml"/>"#).unwrap_err();
    assert!(err.loc.file.ends_with("include/bad_inner.xml") && err.loc.line == 3, "{err}");
    assert!(err.to_string().contains("`radius` must be positive"), "{err}");
    let err = load(r#"<include filename="include/light.xml"/><include filename="include/light.xml"/>"#);
    assert_eq!(err.unwrap().shapes.len(), 2, "including one file twice is not a cycle");
}

#[test]
fn files_older_than_mitsuba_2_are_upgraded() {
    let xml = r#"<scene version="0.5.0">
        <sensor type="perspective">
            <float name="fov" value="40"/>
            <float name="nearClip" value="0.5"/>
            <transform name="toWorld"><lookAt origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
            <sampler type="independent"><integer name="sampleCount" value="9"/></sampler>
        </sensor>
        <shape type="sphere">
            <bsdf type="diffuse"><rgb name="diffuseReflectance" value="0.3"/></bsdf>
        </shape>
        <shape type="sphere">
            <bsdf type="dielectric"><float name="intIOR" value="1.33"/></bsdf>
        </shape>
    </scene>"#;
    let s = load_scene_str(xml, &data("old.xml"), &[]).unwrap();
    assert_eq!((s.camera.spp, s.camera.near_clip), (9, 0.5));
    assert!(Vec3::from(s.camera.to_world.translation).abs_diff_eq(Vec3::new(0.0, 0.0, 5.0), 1e-6));
    assert_eq!(albedo(s.bsdfs[s.shapes[0].bsdf].as_ref()), Some(Vec3::splat(0.3)));
    let glass = (s.bsdfs[s.shapes[1].bsdf].as_ref() as &dyn std::any::Any).downcast_ref::<Dielectric>();
    // Mitsuba's default exterior is air, 1.000277.
    assert!(glass.is_some_and(|g| (g.eta - 1.33 / 1.000_277).abs() < 1e-6), "{glass:?}");
    // A current file is not upgraded: camelCase names stay unknown parameters.
    let err = load(r#"<shape type="sphere"><float name="radiusScale" value="1"/></shape>"#).unwrap_err();
    assert!(err.to_string().contains("`radiusScale` is not a parameter"), "{err}");
}

#[test]
fn integrators_read_mitsubas_parameters() {
    let integrator = |body: &str| load(body).map(|s| s.integrator);
    let d = integrator(
        r#"<integrator type="direct"><integer name="shading_samples" value="4"/><integer name="bsdf_samples" value="2"/></integrator>"#,
    );
    assert_eq!(
        d.unwrap(),
        IntegratorDesc::new(DirectLighting { emitter_samples: 4, bsdf_samples: 2, hide_emitters: false })
    );
    let m = integrator(
        r#"<integrator type="moment"><integrator type="path"><boolean name="hide_emitters" value="true"/></integrator></integrator>"#,
    );
    assert_eq!(m.unwrap(), IntegratorDesc::new(PathParams { max_depth: -1, rr_depth: 5, hide_emitters: true }));
    let two =
        integrator(r#"<integrator type="moment"><integrator type="path"/><integrator type="direct"/></integrator>"#);
    assert!(two.unwrap_err().to_string().contains("exactly one nested integrator"));
}

/// Mitsuba's documentation scenes declare an area emitter at the top with an id and give it to shapes by
/// `<ref>`; `volpath` and `volpathmis` read as `path` (caustic has no media); a shutter is read.
#[test]
fn referenced_area_emitters_volpath_and_shutters_read_as_in_mitsuba() {
    let s = load(
        r#"<emitter type="area" id="glow"><rgb name="radiance" value="2, 3, 4"/></emitter>
           <emitter type="area" id="dim"><rgb name="radiance" value="0.5"/></emitter>
           <shape type="sphere"><ref id="glow"/></shape>
           <shape type="rectangle"><ref id="dim"/></shape>
           <shape type="cube"/>
           <integrator type="volpath"><integer name="max_depth" value="7"/><boolean name="hide_emitters" value="true"/></integrator>"#,
    )
    .unwrap();
    let radiance: Vec<Option<Vec3>> = s.shapes.iter().map(|x| x.emitter.as_ref().map(|e| e.radiance)).collect();
    assert_eq!(radiance, vec![Some(Vec3::new(2.0, 3.0, 4.0)), Some(Vec3::splat(0.5)), None]);
    assert_eq!(s.integrator, IntegratorDesc::new(PathParams { max_depth: 7, rr_depth: 5, hide_emitters: true }));
    let s = load(r#"<integrator type="volpathmis"/>"#).unwrap();
    assert_eq!(s.integrator, IntegratorDesc::new(PathParams::default()));
    let xml = r#"<scene version="3.0.0"><sensor type="perspective"><float name="shutter_open" value="0.2"/><float name="shutter_close" value="0.5"/></sensor></scene>"#;
    assert!(load_scene_str(xml, &data("main.xml"), &[]).is_ok());
}
