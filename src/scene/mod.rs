//! Scene description, loading and the render-ready scene.

pub mod builtin;
pub mod desc;
pub mod render_scene;

/// TEMPORARY until the loader lands.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct SceneError(pub String);

/// TEMPORARY until the loader lands: `builtin:cornell` only.
pub fn load_scene(path: &std::path::Path, _d: &[(String, String)]) -> Result<desc::SceneDesc, SceneError> {
    if path.to_str() == Some("builtin:cornell") {
        Ok(builtin::cornell_box(256, 256, 16))
    } else {
        Err(SceneError(format!("{}: no loader yet", path.display())))
    }
}
