//! Passes the Embree major version found by embree-sys (`DEP_EMBREE_VERSION`) on as `cfg(embree4)`.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-env-changed=DEP_EMBREE_VERSION");
    println!("cargo:rustc-check-cfg=cfg(embree4)");
    if std::env::var("DEP_EMBREE_VERSION").as_deref() == Ok("4") {
        println!("cargo:rustc-cfg=embree4");
    }
}
