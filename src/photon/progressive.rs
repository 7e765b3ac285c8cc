//! Progressive radius reduction for consistent caustics (Knaus and Zwicker 2011, "Progressive Photon
//! Mapping: A Probabilistic Approach"): pass i gathers with radius r_i, r_{i+1}^2 = r_i^2 (i + alpha) / (i + 1),
//! and the per-pass estimates are averaged.

use super::PhotonError;
use crate::color::Rgb;
use crate::special::ln_gamma;

/// The radius schedule r_i of probabilistic progressive photon mapping; passes count from 1 (r_1 = r0).
///
/// For 0 < alpha < 1 the variance grows like 1 / r_i^2 ~ i^(1 - alpha) while the bias falls like r_i^2 ~
/// i^(alpha - 1), so the average of the passes converges (r_i -> 0 and sum r_i^2 diverges).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProgressiveRadius {
    /// Radius of the first pass.
    pub r0: f32,
    /// Fraction of new photons kept per pass, in (0, 1); 2/3 by default.
    pub alpha: f32,
}

impl ProgressiveRadius {
    /// A checked schedule.
    pub fn new(r0: f32, alpha: f32) -> Result<Self, PhotonError> {
        if !(r0 > 0.0 && r0.is_finite()) {
            return Err(PhotonError::Radius(r0));
        }
        if !(alpha > 0.0 && alpha < 1.0) {
            return Err(PhotonError::Alpha(alpha));
        }
        Ok(Self { r0, alpha })
    }

    /// r_i^2 in closed form: r0^2 prod_{j=1}^{i-1} (j + alpha) / (j + 1) = r0^2 Gamma(i + alpha) /
    /// (Gamma(1 + alpha) Gamma(i + 1)). Pass 0 is treated as pass 1.
    pub fn radius2(&self, pass: u32) -> f32 {
        let i = pass.max(1) as f64;
        let a = self.alpha as f64;
        let ratio = (ln_gamma(i + a) - ln_gamma(1.0 + a) - ln_gamma(i + 1.0)).exp();
        ((self.r0 as f64).powi(2) * ratio) as f32
    }

    /// r_i.
    pub fn radius(&self, pass: u32) -> f32 {
        self.radius2(pass).sqrt()
    }

    /// One step of the recurrence: r_{i+1}^2 from r_i^2.
    pub fn next_radius2(&self, r2: f32, pass: u32) -> f32 {
        let i = pass.max(1) as f32;
        r2 * (i + self.alpha) / (i + 1.0)
    }

    /// r_1^2, r_2^2, ... by the recurrence (carried in f64, so long runs do not drift).
    pub fn radii2(self) -> impl Iterator<Item = f32> {
        let alpha = self.alpha as f64;
        (1u32..).scan((self.r0 as f64).powi(2), move |r2, i| {
            let current = *r2;
            *r2 = current * (i as f64 + alpha) / (i as f64 + 1.0);
            Some(current as f32)
        })
    }
}

impl Default for ProgressiveRadius {
    fn default() -> Self {
        Self { r0: 1.0, alpha: 2.0 / 3.0 }
    }
}

/// Running mean of the per-pass estimates at one point (Knaus and Zwicker 2011).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ProgressiveAverage {
    mean: Rgb,
    passes: u32,
}

impl ProgressiveAverage {
    /// Adds one pass's estimate.
    pub fn add(&mut self, estimate: Rgb) {
        self.passes += 1;
        self.mean += (estimate - self.mean) / self.passes as f32;
    }

    /// Mean of the passes so far (zero before the first).
    pub fn mean(&self) -> Rgb {
        self.mean
    }

    /// Number of passes added.
    pub fn passes(&self) -> u32 {
        self.passes
    }
}
