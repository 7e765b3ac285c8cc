//! The skips on the command line: the summary and `--stats-json` say what was skipped and which BVH
//! quality was built, and the hidden `--no-skip LIST` forces the work and leaves the image file
//! byte-identical.

mod common;
use common::cli_backend;

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

fn caustic() -> Command {
    Command::new(env!("CARGO_BIN_EXE_caustic"))
}

fn scene(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(name)
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("caustic-cli-skip-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

fn backends() -> Vec<&'static str> {
    if cfg!(embree) {
        vec!["octree", "embree"]
    } else {
        vec!["octree"]
    }
}

/// Renders `file` small with `args`; returns the stats JSON and the image bytes.
fn run(file: &str, tag: &str, args: &[&str]) -> (Value, Vec<u8>) {
    let (out, stats) = (tmp(&format!("{tag}.exr")), tmp(&format!("{tag}.json")));
    let o = caustic()
        .arg("render")
        .arg(scene(file))
        .args(["-D", "res_x=24", "-D", "res_y=16", "--spp", "2", "--photons", "4000", "--quiet", "-o"])
        .arg(&out)
        .arg("--stats-json")
        .arg(&stats)
        .args(args)
        .output()
        .expect("run caustic");
    assert!(o.status.success(), "{file} {args:?}: {}", String::from_utf8_lossy(&o.stderr));
    let json = serde_json::from_str(&std::fs::read_to_string(&stats).expect("stats")).expect("json");
    (json, std::fs::read(&out).expect("image"))
}

/// The labels of the `skipped` entries (the text before the parenthesis).
fn skipped(json: &Value) -> Vec<String> {
    let list = json["skipped"].as_array().expect("a skipped array");
    list.iter().map(|s| s.as_str().expect("a string").split(" (").next().unwrap_or_default().to_string()).collect()
}

#[test]
fn the_summary_lists_what_was_skipped() {
    for backend in backends() {
        // Diffuse cubes under one light: no caster, no sphere.
        let (json, _) = run("cornell_cubes.xml", &format!("cubes-{backend}"), &["--backend", backend]);
        let mut expected = vec!["photon pass", "light selection"];
        if backend == "embree" {
            expected.push("user geometry");
            assert_eq!(json["bvh_quality"], "medium", "{json}");
        } else {
            assert!(json["bvh_quality"].is_null());
        }
        assert_eq!(skipped(&json), expected, "{backend}");
        assert_eq!(json["photons_emitted"], 0);
        // Mirror and glass spheres: photons are traced, spheres are user geometry, terms 3-5 are left out.
        let args = ["--backend", backend, "--terms", "1,2,4"];
        let (json, _) = run("cornell.xml", &format!("cornell-{backend}"), &args);
        assert_eq!(skipped(&json), ["shadow rays at specular hits", "light selection", "terms"], "{backend}");
        assert!(json["photons_emitted"].as_u64().unwrap_or(0) > 0, "term 4 needs the photon map");
        assert_eq!(json["skipped"][2], "terms (3, 5 not asked for)");
    }
    let o = caustic().args(["render", "--help"]).output().expect("run caustic");
    assert!(!String::from_utf8_lossy(&o.stdout).contains("no-skip"), "--no-skip is hidden");
}

#[test]
fn no_skip_forces_the_work_and_keeps_the_image() {
    let backend = cli_backend();
    let cases = [
        ("cornell_cubes.xml", "photons", "photons_emitted"),
        ("cornell_cubes.xml", "light-pick", ""),
        ("cornell_cubes.xml", "user-geometry", ""),
        ("cornell.xml", "specular-shadow", "rays"),
        ("cornell.xml", "terms", "rays"),
        ("cornell.xml", "all", "rays"),
    ];
    for (file, name, grows) in cases {
        let args = ["--backend", backend, "--terms", "1,2,4"];
        let (skip, image) = run(file, &format!("{name}-skip"), &args);
        let forced_args = [&args[..], &["--no-skip", name]].concat();
        let (forced, forced_image) = run(file, &format!("{name}-forced"), &forced_args);
        assert!(image == forced_image, "{file} --no-skip {name}: the image changed");
        let label = match name {
            "all" => None,
            n => Some(n.parse::<caustic::skip::SkipKind>().expect("a skip name").label().to_string()),
        };
        if let Some(l) = &label {
            assert!(skipped(&skip).contains(l) || (l == "user geometry" && backend == "octree"), "{file}: {l}");
        }
        assert!(label.is_none_or(|l| !skipped(&forced).contains(&l)), "{name} still listed");
        if name == "all" {
            assert_eq!(skipped(&forced), Vec::<String>::new());
        }
        if !grows.is_empty() {
            let (a, b) = (skip[grows].as_u64().unwrap_or(0), forced[grows].as_u64().unwrap_or(0));
            assert!(b > a, "{file} --no-skip {name}: {grows} {a} -> {b}");
        }
    }
}

#[test]
fn unknown_skip_names_are_refused() {
    let out = tmp("never.exr");
    let o = caustic()
        .arg("render")
        .arg(scene("cornell.xml"))
        .args(["--no-skip", "photons,shadows", "-o"])
        .arg(&out)
        .output()
        .expect("run caustic");
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("unknown skip 'shadows'") && err.lines().count() == 1, "{err}");
    assert!(!out.exists());
}
