//! `caustic render --samples A..B --partial` and `caustic merge`: the parts of a render merge into exactly
//! the file `caustic render` writes, and parts that do not make one render are refused.

mod common;
use common::cli_backend;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn caustic() -> Command {
    Command::new(env!("CARGO_BIN_EXE_caustic"))
}

fn scene(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(name)
}

/// A fresh directory for one test.
fn dir(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("caustic-farm-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// The flags every render of a test shares: a small Cornell box with few photons per pass.
fn common(extra: &[&str]) -> Vec<String> {
    let mut v: Vec<String> = ["-D", "res_x=24", "-D", "res_y=16", "--quiet", "--backend", cli_backend()]
        .iter()
        .map(|s| s.to_string())
        .collect();
    v.extend(extra.iter().map(|s| s.to_string()));
    v
}

fn run(cmd: &mut Command) -> Output {
    cmd.output().expect("run caustic")
}

fn ok(out: Output) {
    assert!(out.status.success(), "caustic failed: {}", String::from_utf8_lossy(&out.stderr));
}

/// Renders `file` with `flags` and `--spp spp` into the parts of `ranges` (on 2 threads each) in `d`.
fn parts(d: &Path, file: &str, flags: &[String], spp: u32, ranges: &[&str]) -> Vec<PathBuf> {
    ranges
        .iter()
        .map(|r| {
            let part = d.join(format!("{file}-{r}.part"));
            ok(run(caustic()
                .arg("render")
                .arg(scene(file))
                .args(flags)
                .args(["--spp", &spp.to_string(), "--threads", "2", "--samples", r, "--partial"])
                .arg(&part)));
            part
        })
        .collect()
}

fn merge(out: &Path, parts: &[PathBuf], extra: &[&str]) -> Output {
    run(caustic().arg("merge").arg(out).args(parts).args(extra).arg("--quiet"))
}

fn bytes(p: &Path) -> Vec<u8> {
    std::fs::read(p).expect("read file")
}

/// Merging the parts of `ranges` gives the bytes of the single render, in EXR and PNG.
fn check_identical(test: &str, flags: &[String], ranges: &[&str]) {
    let d = dir(test);
    let spp = 64;
    for ext in ["exr", "png"] {
        let full = d.join(format!("full.{ext}"));
        ok(run(caustic()
            .arg("render")
            .arg(scene("cornell.xml"))
            .args(flags)
            .args(["--spp", "64", "--threads", "1", "-o"])
            .arg(&full)));
        let p = parts(&d, "cornell.xml", flags, spp, ranges);
        // Given in reverse order: the order of the parts does not matter.
        let rev: Vec<PathBuf> = p.iter().rev().cloned().collect();
        let merged = d.join(format!("merged.{ext}"));
        ok(merge(&merged, &rev, &[]));
        assert!(bytes(&full) == bytes(&merged), "{test}: merged {ext} differs from the single render");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn fiveterm_ranges_cutting_photon_passes_merge_bit_identical() {
    check_identical(
        "fiveterm-cut",
        &common(&["--integrator", "fiveterm", "--photons", "20000"]),
        &["0..10", "10..40", "40..64"],
    );
}

#[test]
fn fiveterm_ranges_on_pass_boundaries_merge_bit_identical() {
    check_identical(
        "fiveterm-aligned",
        &common(&["--integrator", "fiveterm", "--photons", "20000"]),
        &["0..16", "16..48", "48..64"],
    );
}

#[test]
fn path_ranges_merge_bit_identical() {
    check_identical("path-cut", &common(&["--integrator", "path"]), &["0..10", "10..40", "40..64"]);
    check_identical("path-aligned", &common(&["--integrator", "path"]), &["0..32", "32..64"]);
}

/// Two parts of a 16-spp render, and the parts' directory.
fn two_parts(test: &str, extra: &[&str]) -> (PathBuf, Vec<PathBuf>) {
    let d = dir(test);
    let flags = common(&["--integrator", "path"]);
    let mut flags = flags;
    flags.extend(extra.iter().map(|s| s.to_string()));
    let p = parts(&d, "cornell.xml", &flags, 16, &["0..6", "6..16"]);
    (d, p)
}

/// `merge` refuses, naming `culprit` (when one part is to blame), and writes nothing.
fn refused(d: &Path, parts: &[PathBuf], culprit: Option<&Path>, what: &str) {
    let out = d.join("refused.exr");
    let o = merge(&out, parts, &[]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{what}: merge accepted");
    if let Some(culprit) = culprit {
        let name = culprit.display().to_string();
        assert!(stderr.contains(&name), "{what}: the message does not name {name}: {stderr}");
    }
    assert!(!out.exists(), "{what}: an image was written");
    assert_eq!(
        std::fs::read_dir(d)
            .expect("dir")
            .filter(|e| e.as_ref().is_ok_and(|e| e.path().extension().is_some_and(|x| x == "exr")))
            .count(),
        0,
        "{what}: a temporary image was left"
    );
}

#[test]
fn overlapping_ranges_are_refused() {
    let (d, mut p) = two_parts("overlap", &[]);
    let flags = common(&["--integrator", "path"]);
    p.extend(parts(&d, "cornell.xml", &flags, 16, &["4..8"]));
    refused(&d, &p, Some(&p[2]), "overlap");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn parts_of_other_scenes_or_seeds_are_refused() {
    let (d, mut p) = two_parts("identity", &[]);
    let flags = common(&["--integrator", "path"]);
    let other_scene = parts(&d, "cornell_diffuse.xml", &flags, 16, &["6..16"]);
    refused(&d, &[p[0].clone(), other_scene[0].clone()], Some(&other_scene[0]), "other scene");
    let mut seeded = flags.clone();
    seeded.extend(["--seed", "7"].map(String::from));
    let dd = d.join("seed");
    std::fs::create_dir_all(&dd).expect("dir");
    let other_seed = parts(&dd, "cornell.xml", &seeded, 16, &["6..16"]);
    refused(&d, &[p[0].clone(), other_seed[0].clone()], Some(&other_seed[0]), "other seed");
    let stderr = String::from_utf8_lossy(&merge(&d.join("x.exr"), &[p[0].clone(), other_seed[0].clone()], &[]).stderr)
        .into_owned();
    assert!(stderr.contains("seed"), "the message does not say the seeds differ: {stderr}");
    // Another N (spp) is another render too.
    let other_n = parts(&dd, "cornell.xml", &flags, 32, &["6..16"]);
    p.truncate(1);
    p.push(other_n[0].clone());
    refused(&d, &p, Some(&other_n[0]), "other spp");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn damaged_parts_are_refused() {
    let (d, p) = two_parts("damaged", &[]);
    let good = bytes(&p[1]);
    let damaged = d.join("damaged.part");
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("truncated", good[..good.len() - 100].to_vec(), "truncated"),
        ("header only", good[..10].to_vec(), "truncated"),
        ("empty", Vec::new(), "magic"),
        ("flipped payload byte", flip(&good, good.len() / 2), "checksum"),
        ("flipped last byte", flip(&good, good.len() - 1), "checksum"),
        ("flipped magic", flip(&good, 0), "magic"),
        ("other version", flip(&good, 8), "version"),
        ("extended", [good.clone(), vec![0; 8]].concat(), "extended"),
    ];
    for (what, data, word) in cases {
        std::fs::write(&damaged, &data).expect("write");
        refused(&d, &[p[0].clone(), damaged.clone()], Some(&damaged), what);
        let o = merge(&d.join("x.exr"), &[p[0].clone(), damaged.clone()], &[]);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(stderr.contains(word), "{what}: expected \"{word}\" in: {stderr}");
    }
    refused(&d, &[p[0].clone(), d.join("missing.part")], Some(&d.join("missing.part")), "missing");
    let _ = std::fs::remove_dir_all(&d);
}

fn flip(b: &[u8], i: usize) -> Vec<u8> {
    let mut v = b.to_vec();
    v[i] ^= 0x10;
    v
}

#[test]
fn gaps_need_partial_ok_and_are_noted() {
    let (d, p) = two_parts("gap", &[]);
    refused(&d, &p[1..], None, "gap");
    let o = merge(&d.join("refused.exr"), &p[1..], &[]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("--partial-ok"));
    let out = d.join("partial.exr");
    let stats = d.join("stats.json");
    let o =
        run(caustic().arg("merge").arg(&out).arg(&p[1]).args(["--partial-ok", "--quiet", "--stats-json"]).arg(&stats));
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("warning"), "no warning on stderr");
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&stats).expect("stats")).expect("json");
    assert_eq!(json["spp"], 10);
    assert_eq!(json["render_spp"], 16);
    assert_eq!(json["gaps"][0], "0..6");
    assert!(json["part_seconds"].as_f64().is_some_and(|s| s > 0.0), "no part seconds: {json}");
    let image = exr::prelude::read_all_data_from_file(&out).expect("exr");
    let note = |name: &str| {
        image.layer_data[0].attributes.other.iter().find(|(k, _)| *k == name).map(|(_, v)| format!("{v:?}"))
    };
    assert!(note("caustic_spp").is_some_and(|v| v.contains("10")), "no caustic_spp attribute");
    assert!(note("caustic_samples").is_some_and(|v| v.contains("6..16 of 16")), "no caustic_samples attribute");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn bad_ranges_are_refused() {
    let d = dir("ranges");
    for (range, word) in [("5..5", "empty"), ("0..17", "past"), ("3", "A..B"), ("a..4", "A")] {
        let part = d.join("p.part");
        let o = run(caustic()
            .arg("render")
            .arg(scene("cornell.xml"))
            .args(common(&["--spp", "16", "--samples", range, "--partial"]))
            .arg(&part));
        assert!(!o.status.success(), "--samples {range} accepted");
        assert!(String::from_utf8_lossy(&o.stderr).contains(word), "--samples {range}: no \"{word}\"");
        assert!(!part.exists());
    }
    let o = run(caustic().arg("render").arg(scene("cornell.xml")).args(common(&["--samples", "0..1"])));
    assert!(!o.status.success(), "--samples without --partial accepted");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn files_lists_the_scene_and_the_files_it_reads() {
    let o = run(caustic().arg("files").arg(scene("cornell_bunny.xml")).args(["--spp", "4"]));
    ok(o.clone());
    let out = String::from_utf8_lossy(&o.stdout);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 2, "{out}");
    assert!(lines[0].ends_with("cornell_bunny.xml") && lines[1].ends_with("bunny.obj"), "{out}");
    // The flags are checked as `caustic render` checks them.
    let o = run(caustic().arg("files").arg(scene("cornell.xml")).args(["--integrator", "path", "--photons", "5"]));
    assert!(!o.status.success(), "--photons with the path integrator accepted");
    assert!(String::from_utf8_lossy(&o.stderr).contains("--photons"));
}

#[test]
fn version_1_parts_without_seconds_are_still_read() {
    use caustic::farm::Part;
    let (d, p) = two_parts("version1", &[]);
    let part = Part::read(&p[0]).expect("a part");
    assert!(part.seconds > 0.0, "a new part carries no seconds");
    let v2 = part.to_bytes();
    // Version 1 is version 2 without the 8 bytes of seconds after the largest sample.
    let id_len = u32::from_le_bytes(v2[24..28].try_into().expect("4 bytes")) as usize;
    let at = 24 + 4 + id_len + 12 + 2 + 24 + 4;
    let payload = [&v2[24..at], &v2[at + 8..]].concat();
    let mut v1 = b"CAUSTPRT".to_vec();
    v1.extend_from_slice(&1u32.to_le_bytes());
    v1.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    v1.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
    v1.extend_from_slice(&payload);
    let old = Part::from_bytes(&v1).expect("a version 1 part reads");
    assert_eq!(old.seconds, 0.0);
    assert_eq!(old.range, part.range);
    let mut back = old.clone();
    back.seconds = part.seconds;
    assert!(back.to_bytes() == v2, "the version 1 part decodes to other sums");
    let _ = std::fs::remove_dir_all(&d);
}
