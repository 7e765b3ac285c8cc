//! The floor under the plugins: what every plugin reads its parameters with. It sits below every plugin
//! kind, and the loader sits above them all (the shape of Mitsuba 3's `Properties` and object model).
//!
//! `Props` holds one plugin element's parameters and nested objects; `xml::Ctx` is the parsed
//! documents with `$name` substitution, ids and the file resolver; `values` and `transform` read
//! literal values; [`SceneError`] is the located error every reader returns; [`texture`] is the interface
//! of textures, which a plugin's parameter may be. Nested objects are built by the loader: nested textures
//! through the hook it installs in `xml::Ctx::texture_builder`, nested BSDFs through the closure it
//! hands the BSDF plugins.

mod error;
pub(crate) mod props;
pub mod texture;
pub(crate) mod transform;
pub(crate) mod values;
pub(crate) mod xml;

pub use error::{Result, SceneError, SourceLoc};
pub(crate) use props::{Obj, Props};
pub use texture::{Texture, Textured};
