//! Scene description, loading and the render-ready scene.

pub mod desc;
