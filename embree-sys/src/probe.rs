//! Finds an installed Embree (headers and library) and libclang, with std only, so the build script and
//! the unit tests share one decision.

use std::fmt;
use std::path::{Path, PathBuf};

/// The Debian command that installs everything the build needs.
pub const INSTALL_HINT: &str = "sudo apt-get install libembree-dev libclang-dev";

/// An Embree installation the build can use.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Install {
    /// Major version, 3 or 4.
    pub version: u32,
    /// Directory holding `embreeN/rtcore.h`.
    pub include_dir: PathBuf,
    /// Directory holding `libembreeN.so`.
    pub lib_dir: PathBuf,
}

impl Install {
    /// The main header, `include_dir/embreeN/rtcore.h`.
    pub fn header(&self) -> PathBuf {
        self.include_dir.join(format!("embree{}", self.version)).join("rtcore.h")
    }

    /// The library name to link, `embreeN`.
    pub fn lib_name(&self) -> String {
        format!("embree{}", self.version)
    }
}

/// Why the build cannot go on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ProbeError {
    /// No usable Embree headers and library in the searched directories.
    EmbreeMissing {
        /// Where the probe looked.
        searched: Vec<PathBuf>,
        /// The `EMBREE_DIR` override, if it was set.
        env_dir: Option<PathBuf>,
    },
    /// No libclang for bindgen.
    LibclangMissing {
        /// Where the probe looked.
        searched: Vec<PathBuf>,
    },
    /// bindgen ran but failed.
    Bindgen(String),
}

impl fmt::Display for ProbeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let list = |dirs: &[PathBuf]| dirs.iter().map(|d| d.display().to_string()).collect::<Vec<_>>().join(", ");
        match self {
            ProbeError::EmbreeMissing { searched, env_dir: Some(dir) } => write!(
                f,
                "no Embree 4 or 3 under EMBREE_DIR={} (looked for include/embree4/rtcore.h or \
                 include/embree3/rtcore.h and lib/libembree4.so or lib/libembree3.so in {}). Unset EMBREE_DIR to use \
                 the system's Embree, installed on Debian/Ubuntu with: {INSTALL_HINT}",
                dir.display(),
                list(searched)
            ),
            ProbeError::EmbreeMissing { searched, env_dir: None } => write!(
                f,
                "Embree was not found (no embree4/rtcore.h or embree3/rtcore.h with libembree4.so or \
                 libembree3.so in {}). Install it on Debian/Ubuntu with: {INSTALL_HINT} (or set EMBREE_DIR to an \
                 install with include/ and lib/, or build without Embree: --no-default-features)",
                list(searched)
            ),
            ProbeError::LibclangMissing { searched } => write!(
                f,
                "libclang, which bindgen needs, was not found (looked in {}; set LIBCLANG_PATH to \
                 override). Install it on Debian/Ubuntu with: {INSTALL_HINT}",
                list(searched)
            ),
            ProbeError::Bindgen(msg) => write!(
                f,
                "bindgen could not read the Embree headers ({msg}). Check the install, on \
                 Debian/Ubuntu: {INSTALL_HINT}"
            ),
        }
    }
}

/// Debian's multiarch directory name for a Rust target triple (`x86_64-unknown-linux-gnu` ->
/// `x86_64-linux-gnu`), or `None` off Linux.
pub fn multiarch(target: &str) -> Option<String> {
    let parts: Vec<&str> = target.split('-').collect();
    let (arch, os, env) = match parts.as_slice() {
        [arch, _vendor, os, env] => (*arch, *os, *env),
        [arch, os, env] => (*arch, *os, *env),
        _ => return None,
    };
    if os != "linux" {
        return None;
    }
    let arch = match arch {
        "i586" | "i686" => "i386",
        a if a.starts_with("armv7") => "arm",
        a => a,
    };
    Some(format!("{arch}-linux-{env}"))
}

/// Standard include directories, most specific first.
pub fn default_include_dirs() -> Vec<PathBuf> {
    ["/usr/local/include", "/usr/include"].iter().map(PathBuf::from).collect()
}

/// Standard library directories for `target`, most specific first.
pub fn default_lib_dirs(target: &str) -> Vec<PathBuf> {
    let mut dirs = Vec::new();
    if let Some(m) = multiarch(target) {
        dirs.push(PathBuf::from(format!("/usr/local/lib/{m}")));
        dirs.push(PathBuf::from(format!("/usr/lib/{m}")));
    }
    dirs.extend(["/usr/local/lib", "/usr/lib", "/usr/lib64", "/usr/local/lib64"].iter().map(PathBuf::from));
    dirs
}

/// Directories that may hold libclang (after `LIBCLANG_PATH`).
pub fn default_libclang_dirs(target: &str) -> Vec<PathBuf> {
    let mut dirs = default_lib_dirs(target);
    // Debian keeps libclang.so under /usr/lib/llvm-N/lib; newest first.
    if let Ok(entries) = std::fs::read_dir("/usr/lib") {
        let mut llvm: Vec<PathBuf> = entries
            .flatten()
            .filter(|e| e.file_name().to_string_lossy().starts_with("llvm"))
            .map(|e| e.path().join("lib"))
            .collect();
        llvm.sort();
        llvm.reverse();
        dirs.extend(llvm);
    }
    dirs
}

fn has_lib(dir: &Path, name: &str) -> bool {
    ["so", "dylib"].iter().any(|ext| dir.join(format!("lib{name}.{ext}")).is_file())
}

/// Picks Embree 4 when its headers and library are both found, else Embree 3.
///
/// With `env_dir` (the `EMBREE_DIR` variable) only `env_dir/include` and `env_dir/lib` (and `lib64`) are
/// searched, so an override never silently falls back to the system copy.
pub fn find_embree(
    env_dir: Option<&Path>,
    include_dirs: &[PathBuf],
    lib_dirs: &[PathBuf],
) -> Result<Install, ProbeError> {
    let (includes, libs) = match env_dir {
        Some(dir) => (vec![dir.join("include")], vec![dir.join("lib"), dir.join("lib64")]),
        None => (include_dirs.to_vec(), lib_dirs.to_vec()),
    };
    for version in [4, 3] {
        let header = |d: &&PathBuf| d.join(format!("embree{version}")).join("rtcore.h").is_file();
        let lib = |d: &&PathBuf| has_lib(d, &format!("embree{version}"));
        if let (Some(inc), Some(lib)) = (includes.iter().find(header), libs.iter().find(lib)) {
            return Ok(Install { version, include_dir: inc.clone(), lib_dir: lib.clone() });
        }
    }
    let mut searched = includes;
    searched.extend(libs);
    Err(ProbeError::EmbreeMissing { searched, env_dir: env_dir.map(Path::to_path_buf) })
}

fn is_libclang(name: &str) -> bool {
    // libclang.so, libclang-14.so, libclang.so.1, libclang-14.so.1 (what clang-sys loads); not libclang-cpp.
    let Some(rest) = name.strip_prefix("libclang") else { return false };
    !rest.starts_with("-cpp") && (rest.starts_with(".so") || (rest.starts_with('-') && rest.contains(".so")))
        || rest.starts_with(".dylib")
}

/// Finds a libclang shared library in `libclang_path` (the `LIBCLANG_PATH` variable: a directory or the
/// file itself) or else in `dirs`.
pub fn find_libclang(libclang_path: Option<&Path>, dirs: &[PathBuf]) -> Result<PathBuf, ProbeError> {
    let dirs: Vec<PathBuf> = match libclang_path {
        Some(p) if p.is_file() => return Ok(p.to_path_buf()),
        Some(p) => vec![p.to_path_buf()],
        None => dirs.to_vec(),
    };
    for dir in &dirs {
        let Ok(entries) = std::fs::read_dir(dir) else { continue };
        let mut found: Vec<PathBuf> =
            entries.flatten().filter(|e| is_libclang(&e.file_name().to_string_lossy())).map(|e| e.path()).collect();
        found.sort();
        if let Some(p) = found.into_iter().next() {
            return Ok(p);
        }
    }
    Err(ProbeError::LibclangMissing { searched: dirs })
}
