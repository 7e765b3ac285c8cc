//! `checkerboard`: Mitsuba 3's procedural checkerboard (`src/textures/checkerboard.cpp`): `color0`
//! (default 0.4) and `color1` (default 0.2), each a colour or a texture, and `to_uv`.

use super::{Texture, Textured, UvTransform};
use crate::color::Rgb;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::Vec2;
use std::sync::Arc;

/// Two patches alternating over each unit square of the (mapped) texture coordinates, four per square.
#[derive(Clone, Debug)]
pub struct Checkerboard {
    /// The patches where the fractional parts of `u` and `v` are on the same side of 1/2.
    pub color0: Textured<Rgb>,
    /// The others.
    pub color1: Textured<Rgb>,
    /// Mitsuba's `to_uv`.
    pub to_uv: UvTransform,
}

impl Checkerboard {
    /// Whether the fractional parts of the mapped `uv` lie on the same side of 1/2.
    #[inline]
    fn same_side(&self, uv: Vec2) -> bool {
        let t = self.to_uv.apply(uv);
        let f = t - t.floor();
        (f.x > 0.5) == (f.y > 0.5)
    }
}

impl Texture for Checkerboard {
    fn eval(&self, uv: Vec2) -> Rgb {
        if self.same_side(uv) {
            self.color0.eval(uv)
        } else {
            self.color1.eval(uv)
        }
    }

    /// Mitsuba's `eval_1` keeps its "legacy scalar convention": `color0` where the sides differ, the
    /// opposite of [`Texture::eval`].
    fn eval_1(&self, uv: Vec2) -> f32 {
        if self.same_side(uv) {
            self.color1.eval_1(uv)
        } else {
            self.color0.eval_1(uv)
        }
    }

    fn mean(&self) -> f32 {
        0.5 * (self.color0.mean() + self.color1.mean())
    }

    fn max(&self) -> f32 {
        self.color0.max().max(self.color1.max())
    }

    fn float_refusal(&self) -> Option<String> {
        [&self.color0, &self.color1].into_iter().find_map(|c| match c {
            Textured::Texture(t) => t.float_refusal(),
            Textured::Constant(_) => None,
        })
    }
}

/// Reads a `<texture type="checkerboard">`.
pub(crate) fn build(p: &Props) -> Result<Arc<dyn Texture>> {
    let any = |_: f32| true;
    let color0 = p.texture_color("color0", Rgb::splat(0.4), any, "finite")?;
    let color1 = p.texture_color("color1", Rgb::splat(0.2), any, "finite")?;
    let to_uv = UvTransform::read(p)?;
    p.finish(&["color0", "color1", "to_uv"])?;
    Ok(Arc::new(Checkerboard { color0, color1, to_uv }))
}
