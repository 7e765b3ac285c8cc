//! Every scene in `scenes/` renders through the command line, photon pass included, with no NaN or
//! infinite sample and no sample outside the film's range, with both integrators.

use std::path::Path;
use std::process::Command;

#[test]
fn every_shipped_scene_renders_without_nan() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
    let out_dir = std::env::temp_dir().join(format!("caustic-shipped-{}", std::process::id()));
    std::fs::create_dir_all(&out_dir).expect("temp dir");
    let mut scenes: Vec<_> = std::fs::read_dir(&dir)
        .expect("scenes/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "xml"))
        .collect();
    scenes.sort();
    assert!(scenes.len() >= 10, "expected the shipped scenes, found {}", scenes.len());
    for scene in &scenes {
        let text = std::fs::read_to_string(scene).expect("scene text");
        let mut defines = Vec::new();
        if text.contains("name=\"res_x\"") {
            defines.extend(["-D", "res_x=32", "-D", "res_y=24"]);
        }
        if text.contains("name=\"res\"") {
            defines.extend(["-D", "res=16"]);
        }
        for integrator in ["fiveterm", "path"] {
            let stats = out_dir.join("stats.json");
            let out = out_dir.join("image.exr");
            let status = Command::new(env!("CARGO_BIN_EXE_caustic"))
                .arg("render")
                .arg(scene)
                .args(&defines)
                .args(["--spp", "4", "--integrator", integrator, "--quiet", "--backend", "octree", "-o"])
                .arg(&out)
                .arg("--stats-json")
                .arg(&stats)
                .args(if integrator == "fiveterm" { &["--photons", "20000"][..] } else { &[][..] })
                .status()
                .expect("run caustic");
            assert!(status.success(), "{} ({integrator}) failed", scene.display());
            let json: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(&stats).expect("stats")).expect("json");
            assert_eq!(json["nan_samples"], 0, "{} ({integrator}): NaN samples", scene.display());
            assert_eq!(json["saturated_samples"], 0, "{} ({integrator}): saturated samples", scene.display());
            assert_eq!(json["spp"], 4);
        }
    }
}
