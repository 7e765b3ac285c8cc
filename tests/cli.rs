//! The command line as a contract: flags, exit codes, output files and the JSON summary.

use std::path::{Path, PathBuf};
use std::process::Command;

fn caustic() -> Command {
    Command::new(env!("CARGO_BIN_EXE_caustic"))
}

fn scene(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(name)
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("caustic-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

fn small(cmd: &mut Command) -> &mut Command {
    cmd.args(["-D", "res_x=24", "-D", "res_y=16", "--spp", "2", "--quiet"])
}

#[test]
fn render_writes_image_and_stats() {
    for backend in ["octree", "embree"] {
        if backend == "embree" && !cfg!(embree) {
            continue;
        }
        let out = tmp(&format!("cornell-{backend}.exr"));
        let stats = tmp(&format!("stats-{backend}.json"));
        let status = small(caustic().arg("render").arg(scene("cornell.xml")).arg("-o").arg(&out))
            .args(["--backend", backend, "--stats-json"])
            .arg(&stats)
            .status()
            .expect("run caustic");
        assert!(status.success());
        assert!(out.exists());
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&stats).expect("stats")).expect("json");
        for key in ["wall_seconds", "spp", "rays", "mrays_per_second", "nan_samples"] {
            assert!(json.get(key).is_some(), "missing key {key}");
        }
        assert_eq!(json["spp"], 2);
        assert_eq!(json["nan_samples"], 0);
        assert!(json["rays"].as_u64().unwrap_or(0) > 0);
    }
}

#[test]
fn png_output_and_terms() {
    let out = tmp("terms.png");
    let status = small(caustic().arg("render").arg(scene("cornell.xml")).arg("-o").arg(&out))
        .args(["--backend", "octree", "--terms", "1,2", "--no-aa", "--depth", "2"])
        .status()
        .expect("run caustic");
    assert!(status.success());
    let img = image::open(&out).expect("png readable");
    assert_eq!((img.width(), img.height()), (24, 16));
}

#[test]
fn bad_input_fails_cleanly_without_output() {
    let out = tmp("never.exr");
    let cases: Vec<Vec<String>> = vec![
        vec![scene("does-not-exist.xml").display().to_string()],
        vec![scene("cornell.xml").display().to_string(), "--terms".into(), "6".into()],
        vec![scene("cornell.xml").display().to_string(), "--rr".into(), "1.5".into()],
        vec![scene("cornell.xml").display().to_string(), "--threads".into(), "0".into()],
        vec![scene("cornell.xml").display().to_string(), "--backend".into(), "optix".into()],
        vec![scene("cornell.xml").display().to_string(), "-D".into(), "novalue".into()],
        vec![
            scene("cornell.xml").display().to_string(),
            "-D".into(),
            "res_x=1000000".into(),
            "-D".into(),
            "res_y=1000000".into(),
        ],
    ];
    for args in cases {
        let o = caustic().arg("render").args(&args).arg("-o").arg(&out).output().expect("run caustic");
        assert!(!o.status.success(), "{args:?} should fail");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!err.trim().is_empty() && !err.contains("panicked"), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} left an output file");
    }
    let o = small(caustic().arg("render").arg(scene("cornell.xml")).arg("-o").arg("/nonexistent-dir/x.png"))
        .output()
        .expect("run caustic");
    assert!(!o.status.success());
    let o = small(caustic().arg("render").arg(scene("cornell.xml")).arg("-o").arg(tmp("x.jpg"))).output().expect("run");
    assert!(!o.status.success());
}

/// The integrator flags are overrides of the file's parameters, held to the file's rules: where the command
/// line once had a rule of its own (`--terms 1,1` accepted, `--depth 0` refused for the five-term
/// integrator, any `--depth` taken by `path`), the file's rule now decides, and the refusal names the flag.
#[test]
fn integrator_flags_follow_the_files_rules() {
    let out = tmp("rules.png");
    let run = |extra: &[&str]| {
        let o = small(caustic().arg("render").arg(scene("cornell.xml")).arg("-o").arg(&out))
            .args(["--backend", "octree"])
            .args(extra)
            .output()
            .expect("run caustic");
        (o.status.success(), String::from_utf8_lossy(&o.stderr).into_owned())
    };
    let (ok, err) = run(&["--terms", "1,1"]);
    assert!(!ok && err.contains("--terms") && err.contains("listed twice"), "{err}");
    let (ok, err) = run(&["--rr", "1.5"]);
    assert!(!ok && err.contains("--rr 1.5"), "{err}");
    let (ok, err) = run(&["--integrator", "path", "--depth", "3000000000"]);
    assert!(!ok && err.contains("--depth 3000000000"), "{err}");
    let (ok, err) = run(&["--integrator", "path", "--terms", "1"]);
    assert!(!ok && err.contains("fiveterm integrator only"), "{err}");
    // The file's `max_bounces="0"` is the five-term integrator without diffuse bounces; so is `--depth 0`.
    let (ok, err) = run(&["--depth", "0"]);
    assert!(ok, "{err}");
}
