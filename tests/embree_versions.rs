//! `caustic render` of the Cornell scenes on the Embree this build links (3.13 by default, 4.4 with the
//! `embree4` feature; `scripts/test` runs this file on both builds): two runs give byte-identical EXRs, and
//! the image is the octree's render of the same seed, pixel by pixel, up to rounding and the rare path that
//! parts ways where the two backends round a hit differently (a deterministic comparison: same scene, seed
//! and sample count, so no false-rejection rate; a 3% smaller shape in the octree's scene is rejected).
//!
//! Everything compared is rendered in the same run. The octree's image does not depend on which Embree is
//! linked (the same code in both builds), so each Embree passing against it bounds the two Embrees' images
//! against each other too (within twice the tolerance); nothing is read from an earlier run or another build.
#![cfg(embree)]

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The scenes (spheres as user geometry, glass and photons; meshes only), each with a mutation: a text in it
/// and what replaces it, a 3% smaller sphere or cube (the Oren-Nayar sphere, the left cube), which the
/// comparison must tell apart (its power; what an Embree placing a primitive wrongly would do).
const SCENES: [(&str, &str, &str); 2] = [
    ("cornell.xml", r#"<float name="radius" value="0.3"/>"#, r#"<float name="radius" value="0.291"/>"#),
    ("cornell_cubes.xml", r#"<rotate y="1" angle="20"/>"#, r#"<scale value="0.97"/><rotate y="1" angle="20"/>"#),
];
const SPP: u32 = 64;
const SEED: &str = "7";

/// A folder of this test process's own, removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new() -> Self {
        let dir = std::env::temp_dir().join(format!("caustic_embree_versions_{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        Self(dir)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.0).ok();
    }
}

/// Renders the scene file `scene` at 24x16 with `backend` (seed `SEED`, `SPP` samples) to `out`.
fn render(scene: &Path, backend: &str, out: &Path) {
    let status = Command::new(env!("CARGO_BIN_EXE_caustic"))
        .arg("render")
        .arg(scene)
        .args(["-D", "res_x=24", "-D", "res_y=16", "--quiet", "--backend", backend])
        .args(["--spp", &SPP.to_string(), "--seed", SEED, "-o"])
        .arg(out)
        .status()
        .expect("run caustic");
    assert!(status.success(), "{} on {backend}", scene.display());
}

/// The `R`, `G`, `B` and `variance.*` planes of an EXR that `caustic render` wrote.
fn channels(path: &Path) -> HashMap<String, Vec<f32>> {
    let image = exr::prelude::read_all_flat_layers_from_file(path).expect("EXR");
    let layer = &image.layer_data[0];
    layer.channel_data.list.iter().map(|c| (c.name.to_string(), c.sample_data.values_as_f32().collect())).collect()
}

/// How two renders of the same seed compare, per pixel channel.
#[derive(Debug)]
struct Paired {
    /// Pixel channels compared.
    channels: usize,
    /// Pixel channels whose values differ at all.
    differing: usize,
    /// Pixel channels that differ by more than [`allowed`] lets them.
    rejected: usize,
    /// The largest difference over what [`allowed`] lets it be (below 1 passes).
    worst: f64,
}

/// Relative difference rounding may put between two backends' pixels: their hits agree to a relative 1e-4
/// in `t` (`T_TOL`, `tests/common/accel.rs`), which moves a path's value by about as much at each of its few
/// bounces; measured 8e-4 at most over both scenes (Embree 3.13 and 4.4 against the octree), so 1e-2 leaves a
/// factor 12.
const ROUNDING: f64 = 1e-2;
/// Paths per pixel that may part ways: a ray within the accelerator cross-checks' excused margins of an
/// edge or a grazing sphere may hit one primitive on one backend and another one on the other, then follow
/// its own path. Such rays are rare (below 1e-4 of them in the cross-checks, so a handful in the 1e5 rays of
/// a render here), so two in one pixel is already a coincidence.
const PARTED_PATHS: f64 = 2.0;

/// How far a pixel channel of two renders of the same scene, seed and sample count may differ: both draw
/// the same numbers for the same sample, so the per-sample difference is rounding everywhere but on the
/// paths that part ways, and each of those moves the mean by about one sample's spread over the sample
/// count, `sqrt(v_a + v_b) / SPP`, with `v_a`, `v_b` the files' `variance` layers (per-sample variances).
fn allowed(a: f64, b: f64, va: f64, vb: f64) -> f64 {
    ROUNDING * a.abs().max(b.abs()) + PARTED_PATHS * (va + vb).sqrt() / SPP as f64
}

/// Compares two renders of the same seed pixel channel by pixel channel (see [`allowed`]). A backend that
/// places a primitive wrongly changes every path that meets it, which no rounding explains.
fn paired(a: &Path, b: &Path) -> Paired {
    let (a, b) = (channels(a), channels(b));
    let mut p = Paired { channels: 0, differing: 0, rejected: 0, worst: 0.0 };
    for c in ["R", "G", "B"] {
        let var = format!("variance.{c}");
        for i in 0..a[c].len() {
            let (x, y) = (a[c][i] as f64, b[c][i] as f64);
            let over = (x - y).abs() / allowed(x, y, a[&var][i] as f64, b[&var][i] as f64).max(f64::MIN_POSITIVE);
            // A NaN in either image counts as rejected.
            let over = if over.is_nan() { f64::INFINITY } else { over };
            p.channels += 1;
            p.differing += usize::from(x != y);
            p.rejected += usize::from(over > 1.0);
            p.worst = p.worst.max(over);
        }
    }
    p
}

#[test]
fn cornell_renders_on_embree_are_reproducible_and_match_the_octree() {
    let (major, minor, patch) = caustic::accel::embree::Device::new().expect("Embree device").version();
    let tmp = TempDir::new();
    for (scene, from, to) in SCENES {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(scene);
        let stem = scene.trim_end_matches(".xml");
        let out = |what: &str| tmp.0.join(format!("{stem}.{what}.exr"));
        render(&path, "embree", &out("embree"));
        render(&path, "embree", &out("embree.again"));
        let bytes = |p: &Path| std::fs::read(p).expect("EXR bytes");
        assert!(bytes(&out("embree")) == bytes(&out("embree.again")), "{scene}: two runs on Embree differ");

        render(&path, "octree", &out("octree"));
        let z = paired(&out("embree"), &out("octree"));
        println!("{scene}: Embree {major}.{minor}.{patch} against the octree, same seed: {z:?}");
        assert_eq!(z.rejected, 0, "{scene}: Embree {major}.{minor}.{patch} against the octree: {z:?}");

        // The mutation, beside the original so that its relative paths (none today) still resolve.
        let text = std::fs::read_to_string(&path).expect("scene file");
        assert_eq!(text.matches(from).count(), 1, "{scene}: the mutation's text");
        let mutant = tmp.0.join(scene);
        std::fs::write(&mutant, text.replacen(from, to, 1)).expect("mutated scene");
        render(&mutant, "octree", &out("mutant"));
        let m = paired(&out("embree"), &out("mutant"));
        println!("{scene}: Embree against the octree on the mutated scene: {m:?}");
        assert!(m.rejected > 0, "{scene}: the comparison does not tell a 3% smaller shape apart: {m:?}");
    }
}
