//! Area lights given by total flux (the report works in watts) emit exactly that flux.

use caustic::accel::Backend;
use caustic::loader::load_scene_str;
use caustic::scene::render_scene::RenderScene;
use std::path::Path;

fn scene(emitter: &str, shape: &str) -> String {
    format!(
        r#"<scene version="3.0.0">
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film>
    </sensor>
    <shape type="{shape}">
        <transform name="to_world"><scale value="0.5"/></transform>
        <emitter type="area">{emitter}</emitter>
    </shape>
</scene>"#
    )
}

#[test]
fn flux_gives_the_stated_power() {
    for shape in ["rectangle", "sphere", "cube"] {
        let desc =
            load_scene_str(&scene(r#"<rgb name="flux" value="10, 20, 30"/>"#, shape), Path::new("flux.xml"), &[])
                .expect("loads");
        let rs = RenderScene::build(&desc, Backend::Brute).expect("builds");
        let p = rs.lights.total_power();
        for (got, want) in p.to_array().into_iter().zip([10.0, 20.0, 30.0]) {
            assert!((got - want).abs() < 1e-4 * want, "{shape}: flux {got}, expected {want}");
        }
    }
}

#[test]
fn flux_and_radiance_together_are_refused() {
    let xml = scene(r#"<rgb name="flux" value="1, 1, 1"/><rgb name="radiance" value="1, 1, 1"/>"#, "rectangle");
    let err = load_scene_str(&xml, Path::new("both.xml"), &[]).expect_err("refused").to_string();
    assert!(err.starts_with("both.xml:8:30:") && err.contains("either `radiance` or `flux`"), "{err}");
}
