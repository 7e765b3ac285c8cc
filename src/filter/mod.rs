//! Reconstruction filters (Mitsuba 3's `rfilter` plugins) and their importance sampling.
//!
//! Each plugin file owns its parameters and its 1D profile; the 2D filter is the product of the profile
//! in x and in y, as Mitsuba's image block applies it when the film splats a sample into the pixels
//! around it (see [`crate::film`]).

mod box_filter;
mod catmullrom;
mod gaussian;
mod lanczos;
mod mitchell;
mod tent;

pub use box_filter::BoxFilter;
pub use catmullrom::CATMULL_ROM;
pub use gaussian::Gaussian;
pub use lanczos::Lanczos;
pub use mitchell::Mitchell;
pub use tent::Tent;

use crate::plugin::xml::Ctx;
use crate::plugin::Result;
use crate::plugin::{Obj, Props};
use std::fmt::Debug;
use std::sync::Arc;

/// A separable reconstruction filter's 1D profile.
pub trait Kernel: Send + Sync + Debug {
    /// Support radius in pixels: the profile is zero outside `[-radius, radius]`.
    fn radius(&self) -> f32;
    /// The profile at offset `x` (pixels) from the pixel centre.
    fn eval(&self, x: f32) -> f32;
    /// Whether the profile is constant on its support (then offsets are drawn uniformly, weight 1).
    fn is_constant(&self) -> bool {
        false
    }
}

type Build = fn(&Props) -> Result<Arc<dyn Kernel>>;

/// The filter plugins by name.
const PLUGINS: &[(&str, Build)] = &[
    ("box", box_filter::build),
    ("tent", tent::build),
    ("gaussian", gaussian::build),
    ("mitchell", mitchell::build),
    ("catmullrom", catmullrom::build),
    ("lanczos", lanczos::build),
];

/// Builds the `<rfilter>` element `obj`.
pub(crate) fn build_filter<'a, 'i>(ctx: &Ctx<'a, 'i>, obj: Obj<'a, 'i>) -> Result<Arc<dyn Kernel>> {
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    let build = p.plugin(PLUGINS, |ty, names| format!("unsupported rfilter \"{ty}\"; expected one of: {names}"))?;
    build(&p)
}

/// Mitsuba's filter when the film names none: `gaussian` with its defaults.
pub fn default_filter() -> Arc<dyn Kernel> {
    gaussian::Gaussian::shared(0.5)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every profile peaks at the centre, is even and vanishes at its radius (Mitsuba's kernels).
    #[test]
    fn profiles_are_even_and_end_at_their_radius() {
        let kernels: Vec<Arc<dyn Kernel>> = vec![
            Arc::new(BoxFilter),
            Arc::new(tent::Tent { radius: 1.5 }),
            gaussian::Gaussian::shared(0.5),
            Arc::new(mitchell::Mitchell { b: 1.0 / 3.0, c: 1.0 / 3.0 }),
            Arc::new(catmullrom::CATMULL_ROM),
            Arc::new(lanczos::Lanczos { lobes: 3 }),
        ];
        for k in kernels {
            let r = k.radius();
            for i in 0..100 {
                let x = r * i as f32 / 100.0;
                assert_eq!(k.eval(x), k.eval(-x), "{k:?} at {x}");
                assert!(k.eval(x) <= k.eval(0.0) + 1e-6, "{k:?} at {x}");
            }
            assert!(k.eval(r * 1.01).abs() < 1e-6 && k.eval(r + 1.0) == 0.0, "{k:?}");
        }
        // Catmull-Rom interpolates: 1 at the centre, 0 at the neighbouring pixel centres.
        assert!(
            (catmullrom::CATMULL_ROM.eval(0.0) - 1.0).abs() < 1e-6 && catmullrom::CATMULL_ROM.eval(1.0).abs() < 1e-6
        );
    }
}
