//! Unit tests of the probe on fake directory layouts.

use crate::probe::{find_embree, find_libclang, multiarch, ProbeError, INSTALL_HINT};
use std::fs;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, Ordering};

/// A fresh empty directory under the system temp dir, removed on drop.
struct TempDir(PathBuf);

impl TempDir {
    fn new() -> Self {
        static N: AtomicU32 = AtomicU32::new(0);
        let n = N.fetch_add(1, Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!("embree-sys-probe-{}-{n}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }

    fn touch(&self, rel: &str) -> PathBuf {
        let p = self.0.join(rel);
        fs::create_dir_all(p.parent().unwrap()).unwrap();
        fs::write(&p, b"").unwrap();
        p
    }

    fn path(&self, rel: &str) -> PathBuf {
        self.0.join(rel)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

fn dirs(t: &TempDir) -> (Vec<PathBuf>, Vec<PathBuf>) {
    (
        vec![t.path("usr/local/include"), t.path("usr/include")],
        vec![t.path("usr/lib/x86_64-linux-gnu"), t.path("usr/lib")],
    )
}

#[test]
fn embree4_preferred_over_embree3() {
    let t = TempDir::new();
    t.touch("usr/include/embree3/rtcore.h");
    t.touch("usr/lib/x86_64-linux-gnu/libembree3.so");
    t.touch("usr/local/include/embree4/rtcore.h");
    t.touch("usr/lib/libembree4.so");
    let (inc, lib) = dirs(&t);
    let found = find_embree(None, &inc, &lib).unwrap();
    assert_eq!(found.version, 4);
    assert_eq!(found.include_dir, t.path("usr/local/include"));
    assert_eq!(found.lib_dir, t.path("usr/lib"));
    assert_eq!(found.lib_name(), "embree4");
    assert!(found.header().ends_with("embree4/rtcore.h"));
}

#[test]
fn embree3_fallback() {
    let t = TempDir::new();
    t.touch("usr/include/embree3/rtcore.h");
    t.touch("usr/lib/x86_64-linux-gnu/libembree3.so");
    // Embree 4 headers without the library are not an install.
    t.touch("usr/local/include/embree4/rtcore.h");
    let (inc, lib) = dirs(&t);
    let found = find_embree(None, &inc, &lib).unwrap();
    assert_eq!(found.version, 3);
    assert_eq!(found.include_dir, t.path("usr/include"));
    assert_eq!(found.lib_dir, t.path("usr/lib/x86_64-linux-gnu"));
}

#[test]
fn runtime_only_package_is_not_enough() {
    let t = TempDir::new();
    t.touch("usr/include/embree3/rtcore.h");
    t.touch("usr/lib/x86_64-linux-gnu/libembree3.so.3");
    let (inc, lib) = dirs(&t);
    assert!(matches!(find_embree(None, &inc, &lib), Err(ProbeError::EmbreeMissing { .. })));
}

#[test]
fn env_override_wins_and_never_falls_back() {
    let sys = TempDir::new();
    sys.touch("usr/include/embree4/rtcore.h");
    sys.touch("usr/lib/libembree4.so");
    let custom = TempDir::new();
    custom.touch("include/embree3/rtcore.h");
    custom.touch("lib64/libembree3.so");
    let (inc, lib) = dirs(&sys);
    let found = find_embree(Some(&custom.0), &inc, &lib).unwrap();
    assert_eq!(found.version, 3);
    assert_eq!(found.include_dir, custom.path("include"));
    assert_eq!(found.lib_dir, custom.path("lib64"));

    let empty = TempDir::new();
    let err = find_embree(Some(&empty.0), &inc, &lib).unwrap_err();
    let msg = err.to_string();
    assert!(msg.contains("EMBREE_DIR"), "{msg}");
    assert!(msg.contains(&empty.0.display().to_string()), "{msg}");
}

#[test]
fn missing_embree_message_names_the_debian_packages() {
    let t = TempDir::new();
    let (inc, lib) = dirs(&t);
    let msg = find_embree(None, &inc, &lib).unwrap_err().to_string();
    assert!(msg.contains("libembree-dev"), "{msg}");
    assert!(msg.contains("libclang-dev"), "{msg}");
    assert!(msg.contains(INSTALL_HINT), "{msg}");
    assert!(!msg.contains('\n'), "one line: {msg}");
}

#[test]
fn libclang_probe() {
    let t = TempDir::new();
    let d = t.path("usr/lib/llvm-14/lib");
    t.touch("usr/lib/llvm-14/lib/libclang-cpp.so.14");
    t.touch("usr/lib/llvm-14/lib/libclangAST.a");
    let err = find_libclang(None, std::slice::from_ref(&d)).unwrap_err();
    let msg = err.to_string();
    assert!(msg.contains("libclang-dev") && msg.contains("libembree-dev"), "{msg}");
    let so = t.touch("usr/lib/llvm-14/lib/libclang-14.so.1");
    assert_eq!(find_libclang(None, &[d.clone()]).unwrap(), so);
    // LIBCLANG_PATH as a directory or as the file itself.
    let other = TempDir::new();
    assert!(find_libclang(Some(&other.0), &[d]).is_err());
    let f = other.touch("libclang.so");
    assert_eq!(find_libclang(Some(&other.0), &[]).unwrap(), f);
    assert_eq!(find_libclang(Some(Path::new(&f)), &[]).unwrap(), f);
}

#[test]
fn multiarch_names() {
    assert_eq!(multiarch("x86_64-unknown-linux-gnu").as_deref(), Some("x86_64-linux-gnu"));
    assert_eq!(multiarch("aarch64-unknown-linux-gnu").as_deref(), Some("aarch64-linux-gnu"));
    assert_eq!(multiarch("i686-unknown-linux-gnu").as_deref(), Some("i386-linux-gnu"));
    assert_eq!(multiarch("x86_64-apple-darwin"), None);
}
