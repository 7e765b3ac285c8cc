//! The corpus the fuzzers built (tests/data/fuzz/) and hand-made nasty inputs: each is loaded or refused with a
//! located error, never a panic.

use caustic::loader::load_scene_str;
use std::path::{Path, PathBuf};

fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/fuzz")
}

/// Loads `xml` and checks that an error, if any, names the virtual file with a line and column.
fn survives(xml: &str, path: &Path) {
    if let Err(e) = load_scene_str(xml, path, &[]) {
        let shown = e.to_string();
        assert!(shown.starts_with(&format!("{}:", path.display())) && e.loc.line >= 1, "unlocated: {shown}");
    }
}

/// The OBJ target's harness: the bytes as mesh.obj beside a scene that loads it.
fn survives_obj(obj: &[u8], tag: &str) {
    let dir = std::env::temp_dir().join(format!("caustic-fuzz-regress-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    std::fs::write(dir.join("mesh.obj"), obj).expect("write obj");
    let xml = r#"<scene version="3.0.0"><sensor type="perspective"/>
<shape type="obj"><string name="filename" value="mesh.obj"/></shape></scene>"#;
    survives(xml, &dir.join("scene.xml"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// The corpus of each fuzz target and its number of inputs: `cargo fuzz run` seeded with the repository's
/// scenes and meshes (two runs of 240 s each: 6.4M XML and 123k OBJ executions, no crash), then `cargo fuzz
/// cmin -- -set_cover_merge=1 -use_counters=0`. A missing, emptied or partly lost folder fails here.
const SAVED: [(&str, usize); 2] = [("xml", 403), ("obj", 54)];

#[test]
fn saved_fuzz_inputs() {
    for (sub, expected) in SAVED {
        let dir = fuzz_dir().join(sub);
        let entries = std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        let mut files: Vec<PathBuf> = entries.map(|e| e.expect("directory entry").path()).collect();
        files.sort();
        assert_eq!(files.len(), expected, "{}: the saved inputs", dir.display());
        for file in &files {
            let bytes = std::fs::read(file).expect("read input");
            if sub == "obj" {
                survives_obj(&bytes, "saved");
            } else {
                // At the target's path, so a file named by the input never resolves against the work tree;
                // bytes that are not UTF-8 (which the target skips) become U+FFFD.
                survives(&String::from_utf8_lossy(&bytes), Path::new("/nonexistent/fuzz.xml"));
            }
        }
    }
}

#[test]
fn hand_made_nasty_xml() {
    let s = |body: &str| format!("<scene version=\"3.0.0\"><sensor type=\"perspective\"/>{body}</scene>");
    let cases = [
        String::new(),
        "<".into(),
        "<scene".into(),
        "<scene version=\"3\">".into(),
        "<scene version=\"99999999999999999999.0\"/>".into(),
        "<?xml version=\"1.0\"?><!DOCTYPE x [<!ENTITY a \"aaaa\">]><scene version=\"3.0.0\">&a;</scene>".into(),
        s("<default name=\"x\" value=\"$x\"/><shape type=\"sphere\"><float name=\"radius\" value=\"$x\"/></shape>"),
        s("<shape type=\"sphere\"><float name=\"radius\" value=\"1e-45\"/></shape>"),
        s("<shape type=\"sphere\"><transform name=\"to_world\"><scale value=\"1e38\"/><scale value=\"1e38\"/></transform></shape>"),
        s("<shape type=\"sphere\"><transform name=\"to_world\"><scale value=\"1e-38\"/><scale value=\"1e-38\"/></transform></shape>"),
        s("<shape type=\"rectangle\"><transform name=\"to_world\"><rotate x=\"1e-45\" angle=\"90\"/></transform></shape>"),
        s("<shape type=\"rectangle\"><transform name=\"to_world\"><rotate x=\"1\" angle=\"3e38\"/></transform></shape>"),
        s("<shape type=\"rectangle\"><transform name=\"to_world\"><translate x=\"3e38\"/><translate x=\"3e38\"/></transform></shape>"),
        s("<shape type=\"rectangle\"><transform name=\"to_world\"><lookat origin=\"0,0,0\" target=\"0,0,1e-45\" up=\"0,1,0\"/></transform></shape>"),
        s("<shape type=\"rectangle\"><transform name=\"to_world\"><matrix value=\"1e30 0 0 0 0 1e30 0 0 0 0 1e30 0 0 0 0 1\"/></transform></shape>"),
        s("<shape type=\"cube\"><transform name=\"to_world\"><matrix value=\"3e38 0 0 3e38 0 1 0 0 0 0 1 0 0 0 0 1\"/></transform></shape>"),
        s("<shape type=\"obj\"><string name=\"filename\" value=\"\"/></shape>"),
        s("<shape type=\"obj\"><string name=\"filename\" value=\"/\"/></shape>"),
        s("<shape type=\"obj\"><string name=\"filename\" value=\"/dev/null\"/></shape>"),
        s("<bsdf type=\"dielectric\"><float name=\"int_ior\" value=\"1e-45\"/><float name=\"ext_ior\" value=\"3e38\"/></bsdf>"),
        s("<emitter type=\"point\"><rgb name=\"intensity\" value=\"3e38, 3e38, 3e38\"/></emitter>"),
        "<scene version=\"3.0.0\"><sensor type=\"perspective\"><float name=\"fov\" value=\"1e-45\"/><film type=\"hdrfilm\"><integer name=\"width\" value=\"65536\"/><integer name=\"height\" value=\"1\"/></film></sensor></scene>".into(),
        "<scene version=\"3.0.0\"><sensor type=\"perspective\"><float name=\"near_clip\" value=\"3e38\"/><float name=\"far_clip\" value=\"1e-45\"/></sensor></scene>".into(),
        "<scene version=\"3.0.0\"><sensor type=\"perspective\"><sampler type=\"independent\"><integer name=\"seed\" value=\"-9223372036854775808\"/></sampler></sensor></scene>".into(),
        s(&"<bsdf type=\"twosided\" id=\"a\"><ref id=\"a\"/></bsdf>".repeat(2)),
        s("<bsdf type=\"blendbsdf\" id=\"b\"><ref id=\"b\"/><ref id=\"b\"/></bsdf>"),
        s("\u{feff}\u{0}"),
    ];
    for xml in &cases {
        survives(xml, Path::new("nasty.xml"));
    }
}

#[test]
fn hand_made_nasty_obj() {
    let cases: [&[u8]; 12] = [
        b"",
        b"f",
        b"v 1 2 3\nf 1 1 1\n",
        b"v 1 2 3\nv 1 2 3\nv 1 2 3\nf -1 -2 -3\n",
        b"v 1 2 3\nf -9223372036854775808 1 1\n",
        b"v 1 2 3\nf 99999999999999999999 1 1\n",
        b"v 3e38 3e38 3e38\nv -3e38 -3e38 -3e38\nv 3e38 -3e38 0\nf 1 2 3\n",
        b"v 1e-45 0 0\nv 0 1e-45 0\nv 0 0 1e-45\nvn 1e-45 0 0\nf 1//1 2//1 3//1\n",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1/ 2/1/ 3/1/\n",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2/ 3/\nf 1//// 2 3\n",
        b"mtllib /etc/passwd\nusemtl x\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
        b"v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3 1 2 3 1 2 3\r\n",
    ];
    for (i, obj) in cases.iter().enumerate() {
        survives_obj(obj, &format!("h{i}"));
    }
}
