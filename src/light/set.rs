//! The lights of a scene with the power-proportional selection distribution.

use super::Light;
use crate::color::Rgb;
use std::sync::Arc;

/// All lights of a scene with the power-proportional selection distribution.
#[derive(Clone, Debug, Default)]
pub struct LightSet {
    /// The lights.
    pub lights: Vec<Arc<dyn Light>>,
    cdf: Vec<f32>,
    pmf: Vec<f32>,
    /// The only light with power, which [`LightSet::pick`] returns without searching the CDF.
    single: Option<usize>,
    /// The light that rays leaving the scene see.
    environment: Option<usize>,
}

/// Scalar power used for light selection: the mean over the RGB channels.
fn scalar(c: Rgb) -> f32 {
    (c.x + c.y + c.z) / 3.0
}

impl LightSet {
    /// Builds the selection distribution; lights of zero power are never chosen.
    pub fn new(lights: Vec<Arc<dyn Light>>) -> Self {
        let powers: Vec<f32> = lights.iter().map(|l| scalar(l.power()).max(0.0)).collect();
        let total: f32 = powers.iter().sum();
        let pmf: Vec<f32> = if total > 0.0 && total.is_finite() {
            powers.iter().map(|p| p / total).collect()
        } else {
            vec![0.0; lights.len()]
        };
        let mut acc = 0.0;
        let cdf = pmf
            .iter()
            .map(|p| {
                acc += p;
                acc
            })
            .collect();
        let mut with_power = (0..pmf.len()).filter(|&i| pmf[i] > 0.0);
        let single = with_power.next().filter(|_| with_power.next().is_none());
        let environment = lights.iter().position(|l| l.is_environment());
        Self { lights, cdf, pmf, single, environment }
    }

    /// The same set, always picking by the CDF (`--no-skip light-pick`).
    pub fn without_shortcut(self) -> Self {
        Self { single: None, ..self }
    }

    /// The light [`LightSet::pick`] returns without a search, when only one light has power.
    pub fn single(&self) -> Option<usize> {
        self.single
    }

    /// Light `i`.
    pub fn get(&self, i: usize) -> &dyn Light {
        self.lights[i].as_ref()
    }

    /// The environment light and its index, if the scene has one.
    pub fn environment(&self) -> Option<(usize, &dyn Light)> {
        self.environment.map(|i| (i, self.get(i)))
    }

    /// True when no light can contribute.
    pub fn is_empty(&self) -> bool {
        self.pmf.iter().all(|&p| p == 0.0)
    }

    /// Picks a light with probability proportional to its power; returns its index, probability and the
    /// remapped uniform number.
    ///
    /// With one light of positive power the search is skipped: its pmf is `p / p = 1` and the lights
    /// before it have CDF 0, so the CDF would return it with `u` itself, clamped as here.
    pub fn pick(&self, u: f32) -> Option<(usize, f32, f32)> {
        if let Some(i) = self.single {
            return Some((i, self.pmf[i], u.clamp(0.0, 1.0 - f32::EPSILON)));
        }
        if self.is_empty() {
            return None;
        }
        let i = self.cdf.partition_point(|&c| c <= u).min(self.cdf.len() - 1);
        let i = (i..self.pmf.len()).chain((0..i).rev()).find(|&j| self.pmf[j] > 0.0)?;
        let lo = if i == 0 { 0.0 } else { self.cdf[i - 1] };
        let remapped = ((u - lo) / self.pmf[i]).clamp(0.0, 1.0 - f32::EPSILON);
        Some((i, self.pmf[i], remapped))
    }

    /// Probability that [`LightSet::pick`] chooses light `i`.
    pub fn pmf(&self, i: usize) -> f32 {
        self.pmf.get(i).copied().unwrap_or(0.0)
    }

    /// Total emitted flux.
    pub fn total_power(&self) -> Rgb {
        self.lights.iter().map(|l| l.power()).sum()
    }
}
