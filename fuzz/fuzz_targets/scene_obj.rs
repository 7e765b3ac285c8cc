//! Fuzzes the OBJ path: the input is written as an OBJ file and loaded through a scene, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

const SCENE: &str = r#"<scene version="3.0.0"><sensor type="perspective"/>
<shape type="obj"><string name="filename" value="mesh.obj"/></shape></scene>"#;

fuzz_target!(|data: &[u8]| {
    let dir = std::env::temp_dir().join(format!("caustic-fuzz-obj-{}", std::process::id()));
    if std::fs::create_dir_all(&dir).is_err() || std::fs::write(dir.join("mesh.obj"), data).is_err() {
        return;
    }
    let _ = caustic::loader::load_scene_str(SCENE, &dir.join("scene.xml"), &[]);
});
