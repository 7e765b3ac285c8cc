//! `--checkpoint`, `--resume` and signals: a render stopped by SIGINT or SIGTERM leaves a valid checkpoint
//! holding the samples done so far, says how to resume, and the resumed render equals the uninterrupted one
//! byte for byte.

mod common;
use common::cli_backend;

use caustic::farm::Part;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn caustic() -> Command {
    Command::new(env!("CARGO_BIN_EXE_caustic"))
}

fn scene() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join("cornell.xml")
}

fn dir(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("caustic-ckpt-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// Samples per pixel of the render.
const SPP: u32 = 512;

/// A deadline against a hung render, not a measure of speed.
const DEADLINE: Duration = Duration::from_secs(600);

/// The render: SPP samples in chunks of 16, each chunk ending with a checkpoint (`--checkpoint-every 0`).
/// The interrupted runs render on one thread (the image and the checkpoint do not depend on the thread
/// count), the others on two.
fn flags(integrator: &str) -> Vec<String> {
    let mut v: Vec<String> =
        ["-D", "res_x=32", "-D", "res_y=24", "--quiet", "--integrator", integrator, "--backend", cli_backend()]
            .iter()
            .map(|s| s.to_string())
            .collect();
    v.extend(["--spp".to_string(), SPP.to_string()]);
    if integrator == "fiveterm" {
        v.extend(["--photons", "5000"].map(String::from));
    }
    v
}

/// The samples the checkpoint `path` holds, if it is there.
fn held(path: &Path) -> Option<Range<u32>> {
    path.exists().then(|| Part::read(path).expect("a checkpoint that reads").range)
}

/// Starts `caustic render` with `extra`, waits for a checkpoint holding more samples than `before`, sends
/// `signal`, and checks that the render stopped early: non-zero, the resume hint naming the checkpoint, no
/// image, and a checkpoint of samples `0..k`, `before.end < k < SPP`. Returns `0..k`.
///
/// The render cannot end before the signal arrives: when the checkpoint appears, 30 or more chunks are left
/// (about 2 s on one thread of this 2-core machine under load), each of which costs the render more than
/// noticing the file and sending the signal (a 10 ms poll, a read, a `kill`) costs the test; the signal
/// has been seen to land within the next chunk.
fn interrupt(d: &Path, flags: &[String], extra: &[&str], signal: &str, before: Range<u32>) -> Range<u32> {
    let ckpt = d.join("render.ckpt");
    let mut child = caustic()
        .arg("render")
        .arg(scene())
        .args(flags)
        .arg("-o")
        .arg(d.join("out.exr"))
        .arg("--checkpoint")
        .arg(&ckpt)
        .args(["--checkpoint-every", "0", "--threads", "1"])
        .args(extra)
        .stderr(Stdio::piped())
        .spawn()
        .expect("start caustic");
    // A new checkpoint means the signal handlers are installed and samples are done.
    let start = Instant::now();
    while held(&ckpt).is_none_or(|r| r.end <= before.end) {
        assert!(child.try_wait().expect("poll caustic").is_none(), "caustic ended before a new checkpoint was seen");
        assert!(start.elapsed() < DEADLINE, "no checkpoint within {DEADLINE:?}");
        std::thread::sleep(Duration::from_millis(10));
    }
    let _ = Command::new("kill").args([signal, &child.id().to_string()]).status();
    let out = child.wait_with_output().expect("wait");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "the render finished before the {signal} signal: {stderr}");
    assert_eq!(out.status.code(), Some(1), "not stopped through the checkpoint: {stderr}");
    assert!(stderr.contains("--resume"), "no resume hint: {stderr}");
    assert!(stderr.contains(&ckpt.display().to_string()), "the hint does not name the checkpoint: {stderr}");
    assert!(!d.join("out.exr").exists(), "an interrupted render wrote its image");
    let range = held(&ckpt).expect("the checkpoint");
    assert!(
        range.start == 0 && before.end < range.end && range.end < SPP,
        "after {signal}, the checkpoint holds samples {range:?}, not 0..k with {} < k < {SPP}",
        before.end
    );
    range
}

fn check_resume(test: &str, integrator: &str) {
    let d = dir(test);
    let flags = flags(integrator);
    let full = d.join("full.exr");
    let two = ["--threads", "2"];
    let o = caustic().arg("render").arg(scene()).args(&flags).args(two).arg("-o").arg(&full).output().expect("run");
    assert!(o.status.success());
    // Interrupted by SIGINT, resumed with checkpoints and interrupted again by SIGTERM, then resumed to the end.
    let ck = d.join("render.ckpt").display().to_string();
    let first = interrupt(&d, &flags, &[], "-INT", 0..0);
    interrupt(&d, &flags, &["--resume", &ck], "-TERM", first);
    let o = caustic()
        .arg("render")
        .arg(scene())
        .args(&flags)
        .args(two)
        .arg("-o")
        .arg(d.join("out.exr"))
        .args(["--resume", &ck])
        .output()
        .expect("run");
    assert!(o.status.success(), "resume failed: {}", String::from_utf8_lossy(&o.stderr));
    assert!(
        std::fs::read(&full).expect("full") == std::fs::read(d.join("out.exr")).expect("out"),
        "{test}: resumed image differs"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn path_resume_equals_uninterrupted() {
    check_resume("path", "path");
}

#[test]
fn fiveterm_resume_equals_uninterrupted() {
    check_resume("fiveterm", "fiveterm");
}

#[test]
fn resume_refuses_another_render() {
    let d = dir("refuse");
    let flags = flags("path");
    interrupt(&d, &flags, &[], "-INT", 0..0);
    let ck = d.join("render.ckpt").display().to_string();
    let o = caustic()
        .arg("render")
        .arg(scene())
        .args(&flags)
        .args(["--seed", "3", "--resume", &ck, "-o"])
        .arg(d.join("x.exr"))
        .output()
        .expect("run");
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("seed"));
    assert!(!d.join("x.exr").exists());
    let _ = std::fs::remove_dir_all(&d);
}
