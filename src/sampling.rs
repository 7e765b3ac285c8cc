//! Warps from the unit square to the distributions the renderer samples (pbrt-v4, chapter A.5).

use crate::color::Rgb;
use glam::{Vec2, Vec3};
use std::f32::consts::{FRAC_1_PI, FRAC_PI_2, FRAC_PI_4, PI};

/// The largest survival probability of Russian roulette: no path survives for certain, however bright.
pub const ROULETTE_MAX: f32 = 0.95;

/// Concentric map of the unit square to the unit disk (Shirley and Chiu 1997).
pub fn square_to_disk(u: Vec2) -> Vec2 {
    let o = 2.0 * u - Vec2::ONE;
    if o == Vec2::ZERO {
        return Vec2::ZERO;
    }
    let (r, theta) =
        if o.x.abs() > o.y.abs() { (o.x, FRAC_PI_4 * (o.y / o.x)) } else { (o.y, FRAC_PI_2 - FRAC_PI_4 * (o.x / o.y)) };
    r * Vec2::new(theta.cos(), theta.sin())
}

/// Cosine-weighted hemisphere around +z (Malley's method); pdf `cos theta / pi`.
pub fn square_to_cosine_hemisphere(u: Vec2) -> Vec3 {
    let d = square_to_disk(u);
    let z = (1.0 - d.length_squared()).max(0.0).sqrt();
    Vec3::new(d.x, d.y, z)
}

/// Pdf of [`square_to_cosine_hemisphere`].
pub fn cosine_hemisphere_pdf(cos_theta: f32) -> f32 {
    cos_theta.max(0.0) * FRAC_1_PI
}

/// Uniform direction on the unit sphere; pdf `1 / (4 pi)`.
pub fn square_to_uniform_sphere(u: Vec2) -> Vec3 {
    let z = 1.0 - 2.0 * u.x;
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = 2.0 * PI * u.y;
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// Uniform direction in the cone around +z with `cos theta >= cos_max`; pdf `1 / (2 pi (1 - cos_max))`.
pub fn square_to_uniform_cone(u: Vec2, cos_max: f32) -> Vec3 {
    let z = 1.0 - u.x * (1.0 - cos_max);
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = 2.0 * PI * u.y;
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// Uniform barycentrics `(b1, b2)` on a triangle (Heitz 2019, "A Low-Distortion Map Between Triangle and
/// Square").
pub fn square_to_triangle(u: Vec2) -> Vec2 {
    if u.x < u.y {
        let b0 = u.x / 2.0;
        Vec2::new(b0, u.y - b0)
    } else {
        let b1 = u.y / 2.0;
        Vec2::new(u.x - b1, b1)
    }
}

/// The largest `f32` below 1, where warps of `[0, 1)` stop.
const ONE_MINUS_EPSILON: f32 = 1.0 - f32::EPSILON / 2.0;

/// Density on `[0, 1]` of the linear function from `a` at 0 to `b` at 1, both non-negative (pbrt-v4's
/// `LinearPDF`, A.4.2); uniform when both are 0.
pub fn linear_pdf(x: f32, a: f32, b: f32) -> f32 {
    if !(0.0..=1.0).contains(&x) {
        return 0.0;
    }
    if a + b <= 0.0 {
        return 1.0;
    }
    2.0 * (a + x * (b - a)) / (a + b)
}

/// Sample of [`linear_pdf`] by inverting its cdf in the cancellation-free form of pbrt-v4's `SampleLinear`.
pub fn sample_linear(u: f32, a: f32, b: f32) -> f32 {
    if a + b <= 0.0 {
        return u.min(ONE_MINUS_EPSILON);
    }
    if u == 0.0 && a == 0.0 {
        return 0.0;
    }
    let x = u * (a + b) / (a + (a * a + u * (b * b - a * a)).max(0.0).sqrt());
    x.min(ONE_MINUS_EPSILON)
}

/// The `u` that [`sample_linear`] maps to `x`: the cdf `x (a (2 - x) + b x) / (a + b)`.
pub fn invert_linear(x: f32, a: f32, b: f32) -> f32 {
    if a + b <= 0.0 {
        return x;
    }
    x * (a * (2.0 - x) + b * x) / (a + b)
}

/// Density on the unit square of the bilinear function with corner values `w` at `(0,0)`, `(1,0)`, `(0,1)`,
/// `(1,1)` (pbrt-v4's `BilinearPDF`, A.4.3); 1 when all weights are 0.
pub fn bilinear_pdf(p: Vec2, w: [f32; 4]) -> f32 {
    if !(0.0..=1.0).contains(&p.x) || !(0.0..=1.0).contains(&p.y) {
        return 0.0;
    }
    let sum = w[0] + w[1] + w[2] + w[3];
    if sum <= 0.0 {
        return 1.0;
    }
    let (x, y) = (p.x, p.y);
    4.0 * ((1.0 - x) * (1.0 - y) * w[0] + x * (1.0 - y) * w[1] + (1.0 - x) * y * w[2] + x * y * w[3]) / sum
}

/// Sample of [`bilinear_pdf`]: `y` from the marginal, then `x` from the conditional (pbrt-v4's
/// `SampleBilinear`).
pub fn sample_bilinear(u: Vec2, w: [f32; 4]) -> Vec2 {
    let y = sample_linear(u.y, w[0] + w[1], w[2] + w[3]);
    let x = sample_linear(u.x, w[0] + y * (w[2] - w[0]), w[1] + y * (w[3] - w[1]));
    Vec2::new(x, y)
}

/// The `u` that [`sample_bilinear`] maps to `p` (pbrt-v4's `InvertBilinearSample`).
pub fn invert_bilinear(p: Vec2, w: [f32; 4]) -> Vec2 {
    Vec2::new(
        invert_linear(p.x, w[0] + p.y * (w[2] - w[0]), w[1] + p.y * (w[3] - w[1])),
        invert_linear(p.y, w[0] + w[1], w[2] + w[3]),
    )
}

/// Corner weights of the receiver-cosine warp (pbrt-v4's `Triangle::Sample` and `BilinearPatch::Sample`):
/// `max(0.01, |n . d|)` for the unit directions `corners` from the receiver towards the four corners of a
/// spherical sample domain, in [`bilinear_pdf`]'s order; all 1 (no warp) when `n` is zero.
pub fn cosine_warp_weights(n: Vec3, corners: [Vec3; 4]) -> [f32; 4] {
    if n == Vec3::ZERO {
        return [1.0; 4];
    }
    corners.map(|d| n.dot(d).abs().max(0.01))
}

/// The power heuristic with beta 2 (Veach's thesis, equation 9.13).
pub fn power_heuristic(pdf_a: f32, pdf_b: f32) -> f32 {
    let (a, b) = (pdf_a * pdf_a, pdf_b * pdf_b);
    if a == f32::INFINITY {
        1.0
    } else if a + b > 0.0 {
        a / (a + b)
    } else {
        0.0
    }
}

/// The probability that Russian roulette lets a path with throughput `throughput` go on:
/// `min(max(throughput) * eta_scale, 0.95)`, Mitsuba 3's rule (`path.cpp`: `rr_prob = min(max(throughput) *
/// eta^2, .95)`; pbrt-v4's `PathIntegrator::Li` tests `beta * etaScale` the same way). `eta_scale` is the
/// product of the squared relative indices of the refractions behind the throughput: radiance is scaled by
/// `1 / eta^2` at each (Veach 1997, section 5.2), and undoing that keeps a path inside glass from being
/// ended for a factor it loses again on the way out. A throughput that refraction does not scale (importance,
/// the photons' flux) passes 1.
pub fn roulette_survival(throughput: Rgb, eta_scale: f32) -> f32 {
    (throughput.max_element() * eta_scale).min(ROULETTE_MAX)
}

/// A piecewise-constant distribution over `n` bins (pbrt-v4's `PiecewiseConstant1D`, on bin indices), its
/// cumulative weights in double precision so that the smallest bins of a large table keep their share.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Distribution1d {
    /// Normalised cumulative weights, one per bin (the last is 1).
    cdf: Vec<f64>,
    /// Sum of the weights.
    total: f64,
}

impl Distribution1d {
    /// The distribution of the non-negative, finite `weights` (summed in double precision).
    pub fn new(weights: impl IntoIterator<Item = f64>) -> Self {
        let mut acc = 0.0f64;
        let sums: Vec<f64> = weights
            .into_iter()
            .map(|w| {
                acc += w.max(0.0);
                acc
            })
            .collect();
        let cdf = if acc > 0.0 { sums.iter().map(|s| s / acc).collect() } else { vec![0.0; sums.len()] };
        Self { cdf, total: acc }
    }

    /// Probability of bin `i` (0 past the last bin).
    pub fn pmf(&self, i: usize) -> f64 {
        let lo = i.checked_sub(1).and_then(|k| self.cdf.get(k)).copied().unwrap_or(0.0);
        self.cdf.get(i).map_or(0.0, |hi| hi - lo)
    }

    /// The bin holding `u` in `[0, 1)` and `u` remapped to `[0, 1)` inside it; never a bin of weight 0.
    /// `None` when all weights are 0.
    pub fn sample(&self, u: f32) -> Option<(usize, f32)> {
        if !(self.total > 0.0) {
            return None;
        }
        let u = u as f64;
        let i = self.cdf.partition_point(|&c| c <= u).min(self.cdf.len() - 1);
        let i = (i..self.cdf.len()).chain((0..i).rev()).find(|&j| self.pmf(j) > 0.0)?;
        let lo = i.checked_sub(1).map_or(0.0, |k| self.cdf[k]);
        Some((i, (((u - lo) / self.pmf(i)) as f32).clamp(0.0, 1.0 - f32::EPSILON)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roulette_undoes_refraction_and_caps() {
        // Inside glass of index 1.5 a radiance throughput of 0.8 outside is 0.8 / 2.25: it survives as it
        // would outside.
        assert!((roulette_survival(Rgb::splat(0.8 / 2.25), 2.25) - 0.8).abs() < 1e-6);
        assert_eq!(roulette_survival(Rgb::new(0.2, 0.5, 0.1), 1.0), 0.5);
        assert_eq!(roulette_survival(Rgb::new(0.2, 3.0, 0.1), 1.0), ROULETTE_MAX);
        assert_eq!(roulette_survival(Rgb::splat(0.9), 2.25), ROULETTE_MAX);
    }
}
