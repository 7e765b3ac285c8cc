//! The scene: its plain description ([`desc::SceneDesc`], what the loader or code produces) and the
//! render-ready scene built from it ([`render_scene::RenderScene`]), which the integrators render.

pub mod desc;
pub mod render_scene;
