//! `gaussian`: Mitsuba 3's windowed Gaussian, `max(0, exp(-x^2 / (2 stddev^2)) - exp(-r^2 / (2 stddev^2)))`
//! with `r = 4 stddev` (`stddev`, default 0.5 pixel); the film's filter when none is given.

use super::Kernel;
use crate::plugin::Props;
use crate::plugin::Result;
use std::sync::Arc;

/// A Gaussian cut off (and shifted to reach zero) at four standard deviations.
#[derive(Debug)]
pub struct Gaussian {
    stddev: f32,
    alpha: f32,
    bias: f32,
}

impl Gaussian {
    /// The filter of standard deviation `stddev` pixels.
    pub fn shared(stddev: f32) -> Arc<dyn Kernel> {
        let alpha = -1.0 / (2.0 * stddev * stddev);
        let r = 4.0 * stddev;
        Arc::new(Self { stddev, alpha, bias: (alpha * r * r).exp() })
    }
}

impl Kernel for Gaussian {
    fn radius(&self) -> f32 {
        4.0 * self.stddev
    }

    fn eval(&self, x: f32) -> f32 {
        ((self.alpha * x * x).exp() - self.bias).max(0.0)
    }
}

pub(super) fn build(p: &Props) -> Result<Arc<dyn Kernel>> {
    let stddev = p.float_in("stddev", 0.5, |s| s > 0.0 && s <= 16.0, "in (0, 16] pixels")?;
    p.finish(&["stddev"])?;
    Ok(Gaussian::shared(stddev))
}
