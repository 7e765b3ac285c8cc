//! Generates the Embree bindings with bindgen over the installed headers: Embree 4 when present, else
//! Embree 3; `EMBREE_DIR` (with `include/` and `lib/`) points at another install. Any failure ends the build
//! with one message naming the Debian packages to install.

#[allow(dead_code)]
#[path = "src/probe.rs"]
mod probe;

use probe::{Install, ProbeError};
use std::path::{Path, PathBuf};

fn main() {
    println!("cargo:rerun-if-env-changed=EMBREE_DIR");
    println!("cargo:rerun-if-env-changed=LIBCLANG_PATH");
    println!("cargo:rerun-if-changed=src/probe.rs");
    println!("cargo:rustc-check-cfg=cfg(embree4)");
    if let Err(e) = run() {
        println!("cargo::error={e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), ProbeError> {
    let target = std::env::var("TARGET").unwrap_or_default();
    let env_dir = std::env::var_os("EMBREE_DIR").filter(|s| !s.is_empty()).map(PathBuf::from);
    let install =
        probe::find_embree(env_dir.as_deref(), &probe::default_include_dirs(), &probe::default_lib_dirs(&target))?;
    let libclang_path = std::env::var_os("LIBCLANG_PATH").filter(|s| !s.is_empty()).map(PathBuf::from);
    probe::find_libclang(libclang_path.as_deref(), &probe::default_libclang_dirs(&target))?;

    let out =
        PathBuf::from(std::env::var_os("OUT_DIR").ok_or_else(|| ProbeError::Bindgen("OUT_DIR is not set".into()))?);
    generate(&install, &out.join("bindings.rs"))?;

    println!("cargo:rustc-link-search=native={}", install.lib_dir.display());
    println!("cargo:rustc-link-lib=dylib={}", install.lib_name());
    println!("cargo:version={}", install.version);
    println!("cargo:include={}", install.include_dir.display());
    if install.version == 4 {
        println!("cargo:rustc-cfg=embree4");
    }
    Ok(())
}

/// Runs bindgen, turning both its errors and its panics (for instance an unloadable libclang) into one
/// short message.
fn generate(install: &Install, out: &Path) -> Result<(), ProbeError> {
    let header = format!("#include <embree{}/rtcore.h>\n", install.version);
    let include = format!("-I{}", install.include_dir.display());
    std::panic::set_hook(Box::new(|_| {}));
    let result = std::panic::catch_unwind(|| {
        bindgen::Builder::default()
            .header_contents("embree_sys_wrapper.h", &header)
            .clang_arg(include)
            .allowlist_function("rtc.*")
            .allowlist_type("RTC.*")
            .allowlist_var("RTC.*")
            .default_enum_style(bindgen::EnumVariation::Rust { non_exhaustive: false })
            // Flag enums are OR-ed together, so they become bit-field newtypes.
            .bitfield_enum("RTC.*Flags")
            // Error codes arrive from C (the error callback), so an unknown value must not be UB.
            .newtype_enum("RTCError")
            .derive_default(true)
            .derive_debug(true)
            .generate_comments(false)
            .parse_callbacks(Box::new(bindgen::CargoCallbacks::new()))
            .generate()
    });
    let _ = std::panic::take_hook();
    let bindings = match result {
        Ok(Ok(b)) => b,
        Ok(Err(e)) => return Err(ProbeError::Bindgen(first_line(&e.to_string()))),
        Err(payload) => {
            let msg = payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "bindgen panicked".into());
            return Err(ProbeError::Bindgen(first_line(&msg)));
        }
    };
    bindings.write_to_file(out).map_err(|e| ProbeError::Bindgen(format!("writing {}: {e}", out.display())))
}

fn first_line(s: &str) -> String {
    s.lines().next().unwrap_or("").trim().to_string()
}
