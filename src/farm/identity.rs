//! What identifies a render: two parts merge only when every line of their identities agrees.

use crate::pipeline::RenderSettings;
use crate::scene::desc::SceneDesc;
use sha2::{Digest, Sha256};
use std::fmt;
use std::path::{Path, PathBuf};

/// The render a part belongs to, as `key: value` lines: the `caustic` version, a SHA-256 of the scene file
/// and of every file it reads, and every setting that changes the image.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RenderIdentity {
    /// The lines, in a fixed order.
    pub lines: Vec<(String, String)>,
}

/// A file of the scene could not be read to be hashed.
#[derive(Debug, thiserror::Error)]
#[error("{path}: cannot read to identify the render: {msg}")]
pub struct IdentityError {
    /// The file.
    pub path: PathBuf,
    /// Why.
    pub msg: String,
}

/// SHA-256 of the files' contents, each preceded by its length, in order (names are left out, so a
/// scene copied to another folder or machine keeps its identity).
pub fn hash_files(files: &[PathBuf]) -> Result<String, IdentityError> {
    let mut h = Sha256::new();
    for f in files {
        let bytes = std::fs::read(f).map_err(|e| IdentityError { path: f.clone(), msg: e.to_string() })?;
        h.update((bytes.len() as u64).to_le_bytes());
        h.update(&bytes);
    }
    Ok(h.finalize().iter().map(|b| format!("{b:02x}")).collect())
}

impl RenderIdentity {
    /// The identity of a render of `desc` (loaded from `scene`, which read `files`, with `defines`) with
    /// `settings`; the sample count is the camera's (the whole render's, not a range's).
    pub fn new(
        scene: &Path,
        files: &[PathBuf],
        defines: &[(String, String)],
        desc: &SceneDesc,
        settings: &RenderSettings,
    ) -> Result<Self, IdentityError> {
        let mut all = vec![scene.to_path_buf()];
        all.extend(files.iter().cloned());
        let cam = &desc.camera;
        let crop = cam.film.crop;
        let o = &settings.render;
        let lines = [
            ("caustic", env!("CARGO_PKG_VERSION").to_string()),
            ("scene sha256", hash_files(&all)?),
            ("files read", files.len().to_string()),
            ("seed", cam.seed.to_string()),
            ("spp", cam.spp.to_string()),
            ("resolution", format!("{}x{}", cam.film.width, cam.film.height)),
            ("crop", format!("{}x{} at {},{}", crop.width, crop.height, crop.x, crop.y)),
            ("backend", settings.backend.name().to_string()),
            ("sampler", format!("{:?}", cam.sampler)),
            ("integrator", format!("{:?}", desc.integrator)),
            ("camera", format!("{cam:?}")),
            ("antialias", o.antialias.to_string()),
            ("clamp", format!("{:?}", o.clamp)),
            ("packets", format!("{:?}", o.packets)),
            ("no-skip", format!("{:?}", settings.no_skip)),
            ("bvh quality", format!("{:?}", settings.bvh_quality)),
            ("defines", format!("{defines:?}")),
        ];
        Ok(Self { lines: lines.into_iter().map(|(k, v)| (k.to_string(), v)).collect() })
    }

    /// The value of `key`, if the identity has it.
    pub fn get(&self, key: &str) -> Option<&str> {
        self.lines.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }

    /// The first line on which `self` and `other` differ: key, this value, the other's value.
    pub fn difference<'a>(&'a self, other: &'a RenderIdentity) -> Option<(&'a str, &'a str, &'a str)> {
        let missing = "(missing)";
        let keys = self.lines.iter().chain(&other.lines).map(|(k, _)| k.as_str());
        keys.into_iter().find_map(|k| {
            let (a, b) = (self.get(k).unwrap_or(missing), other.get(k).unwrap_or(missing));
            (a != b).then_some((k, a, b))
        })
    }

    /// The identity as text, one `key: value` line each.
    pub fn to_text(&self) -> String {
        self.lines.iter().map(|(k, v)| format!("{k}: {v}\n")).collect()
    }

    /// Reads [`RenderIdentity::to_text`]'s text back; `None` if a line has no `: `.
    pub fn from_text(text: &str) -> Option<Self> {
        let lines = text
            .lines()
            .map(|l| l.split_once(": ").map(|(k, v)| (k.to_string(), v.to_string())))
            .collect::<Option<Vec<_>>>()?;
        Some(Self { lines })
    }
}

impl fmt::Display for RenderIdentity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_text())
    }
}
