//! Chi-square goodness-of-fit test of a direction sampler against its pdf, after Mitsuba 3's `chi2` module.
//!
//! Directions are binned in `(cos theta, phi)`, where solid angle is `dz dphi`, so every bin has the same area;
//! the expected count of a bin is the pdf integrated over it by composite Gauss-Legendre quadrature. Bins
//! expecting fewer than [`POOL_THRESHOLD`] samples are pooled (see [`pool`]), and the p-value of Pearson's statistic comes
//! from the chi-square distribution (regularised upper incomplete gamma function, Numerical Recipes 6.2).
#![allow(dead_code)]

use glam::{Vec2, Vec3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use std::f64::consts::PI;

/// Bins with a smaller expected count are pooled (Mitsuba's threshold).
pub const POOL_THRESHOLD: f64 = 5.0;

/// Setup of one test.
#[derive(Clone, Copy, Debug)]
pub struct Chi2Config {
    /// Bins in `cos theta` over `[-1, 1]`.
    pub z_bins: usize,
    /// Bins in `phi` over `[-pi, pi]`.
    pub phi_bins: usize,
    /// Number of samples drawn.
    pub samples: usize,
    /// Quadrature cells per bin and axis (each with a 5-point Gauss-Legendre rule).
    pub cells: usize,
    /// Seed of the sample stream.
    pub seed: u64,
}

impl Default for Chi2Config {
    fn default() -> Self {
        Self { z_bins: 10, phi_bins: 20, samples: 1_000_000, cells: 4, seed: 7 }
    }
}

/// Outcome of one test.
#[derive(Clone, Debug)]
pub struct Chi2Result {
    /// Pearson's statistic.
    pub chi2: f64,
    /// Degrees of freedom after pooling.
    pub dof: usize,
    /// Probability of a statistic at least this large under the null hypothesis.
    pub p_value: f64,
    /// Integral of the pdf over the sphere.
    pub pdf_integral: f64,
    /// Fraction of samples that produced a direction.
    pub histogram_sum: f64,
}

/// Why a test was rejected before or by the statistic.
#[derive(Clone, Debug)]
pub enum Chi2Error {
    /// The pdf integrates to more than 1.1 (Mitsuba's pre-check).
    PdfIntegral(f64),
    /// More than 1.1 of the samples landed (Mitsuba's pre-check).
    HistogramSum(f64),
    /// Samples fell where the pdf is zero.
    ZeroExpected { bin: usize, observed: u64 },
    /// A sampled direction was not finite or not unit length.
    BadDirection(Vec3),
    /// Too few bins survived pooling.
    NoDof,
}

const GL5_X: [f64; 5] =
    [-0.906_179_845_938_664, -0.538_469_310_105_683, 0.0, 0.538_469_310_105_683, 0.906_179_845_938_664];
const GL5_W: [f64; 5] =
    [0.236_926_885_056_189, 0.478_628_670_499_366, 0.568_888_888_888_889, 0.478_628_670_499_366, 0.236_926_885_056_189];

fn direction(z: f64, phi: f64) -> Vec3 {
    let r = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new((r * phi.cos()) as f32, (r * phi.sin()) as f32, z as f32)
}

/// Expected probability of every bin, row-major in `(z, phi)`.
pub fn tabulate_pdf(cfg: &Chi2Config, pdf: &dyn Fn(Vec3) -> f32) -> Vec<f64> {
    let (dz, dphi) = (2.0 / cfg.z_bins as f64, 2.0 * PI / cfg.phi_bins as f64);
    let (hz, hphi) = (dz / cfg.cells as f64, dphi / cfg.cells as f64);
    let mut table = vec![0.0; cfg.z_bins * cfg.phi_bins];
    for (bin, t) in table.iter_mut().enumerate() {
        let (iz, ip) = (bin / cfg.phi_bins, bin % cfg.phi_bins);
        let (z0, p0) = (-1.0 + iz as f64 * dz, -PI + ip as f64 * dphi);
        let mut sum = 0.0;
        for cz in 0..cfg.cells {
            for cp in 0..cfg.cells {
                let (zc, pc) = (z0 + (cz as f64 + 0.5) * hz, p0 + (cp as f64 + 0.5) * hphi);
                for (xa, wa) in GL5_X.iter().zip(GL5_W) {
                    for (xb, wb) in GL5_X.iter().zip(GL5_W) {
                        let d = direction(zc + 0.5 * hz * xa, pc + 0.5 * hphi * xb);
                        sum += wa * wb * pdf(d) as f64;
                    }
                }
            }
        }
        *t = sum * 0.25 * hz * hphi;
    }
    table
}

/// Histogram of the sampled directions, and the number of samples that produced one.
pub fn histogram(
    cfg: &Chi2Config,
    sample: &mut dyn FnMut(f32, Vec2) -> Option<Vec3>,
) -> Result<(Vec<u64>, u64), Chi2Error> {
    let mut rng = Pcg64::seed_from_u64(cfg.seed);
    let mut hist = vec![0u64; cfg.z_bins * cfg.phi_bins];
    let mut landed = 0;
    for _ in 0..cfg.samples {
        let u_lobe: f32 = rng.random();
        let u = Vec2::new(rng.random(), rng.random());
        let Some(d) = sample(u_lobe, u) else { continue };
        if !d.is_finite() || (d.length() - 1.0).abs() > 1e-3 {
            return Err(Chi2Error::BadDirection(d));
        }
        let z = ((d.z as f64 + 1.0) * 0.5 * cfg.z_bins as f64) as usize;
        let phi = (((d.y as f64).atan2(d.x as f64) + PI) / (2.0 * PI) * cfg.phi_bins as f64) as usize;
        hist[z.min(cfg.z_bins - 1) * cfg.phi_bins + phi.min(cfg.phi_bins - 1)] += 1;
        landed += 1;
    }
    Ok((hist, landed))
}

/// The cells Pearson's statistic is taken over, as `(observed, expected)` pairs: bins expecting at least
/// [`POOL_THRESHOLD`] stay cells of their own; the others are visited in order of increasing expectation and
/// gathered into cells expecting at least the threshold (Mitsuba 3's `math::chi2`, which its Python harness
/// feeds the bins sorted by expectation). What is left over once the small bins run out is kept as a cell of its own
/// when it expects at least 1 (Cochran's rule, 1954: no cell below 1 and few below 5) and merged into the
/// last pooled cell otherwise, or into the smallest regular bin when there is none: no expected mass is
/// dropped. A bin expecting nothing must observe nothing.
pub fn pool(observed: &[u64], expected: &[f64]) -> Result<Vec<(f64, f64)>, Chi2Error> {
    let mut small = Vec::new();
    let mut cells = Vec::new();
    for (bin, (&o, &e)) in observed.iter().zip(expected).enumerate() {
        if e <= 0.0 {
            if o > 0 {
                return Err(Chi2Error::ZeroExpected { bin, observed: o });
            }
        } else if e < POOL_THRESHOLD {
            small.push((o as f64, e));
        } else {
            cells.push((o as f64, e));
        }
    }
    small.sort_by(|a, b| a.1.total_cmp(&b.1));
    let regular = cells.len();
    let mut pooled = 0;
    let mut acc = (0.0, 0.0);
    for (o, e) in small {
        acc = (acc.0 + o, acc.1 + e);
        if acc.1 >= POOL_THRESHOLD {
            cells.push(acc);
            pooled += 1;
            acc = (0.0, 0.0);
        }
    }
    if acc.1 > 0.0 {
        if acc.1 >= 1.0 || cells.is_empty() {
            cells.push(acc);
        } else {
            let into = if pooled > 0 {
                cells.len() - 1
            } else {
                (0..regular).min_by(|&a, &b| cells[a].1.total_cmp(&cells[b].1)).unwrap_or(0)
            };
            cells[into] = (cells[into].0 + acc.0, cells[into].1 + acc.1);
        }
    }
    Ok(cells)
}

/// Pearson's statistic over the cells of [`pool`]; returns `(statistic, dof)`.
pub fn pearson(observed: &[u64], expected: &[f64]) -> Result<(f64, usize), Chi2Error> {
    let cells = pool(observed, expected)?;
    if cells.len() < 2 {
        return Err(Chi2Error::NoDof);
    }
    let chi2 = cells.iter().map(|&(o, e)| (o - e).powi(2) / e).sum();
    Ok((chi2, cells.len() - 1))
}

/// Runs the whole test: pre-checks, histogram, statistic and p-value.
pub fn run(
    cfg: &Chi2Config,
    sample: &mut dyn FnMut(f32, Vec2) -> Option<Vec3>,
    pdf: &dyn Fn(Vec3) -> f32,
) -> Result<Chi2Result, Chi2Error> {
    let table = tabulate_pdf(cfg, pdf);
    run_tabulated(cfg, &table, sample)
}

/// The test on every seed of `seeds` (`cfg.seed` ignored), the pdf tabulated once; the results in order.
pub fn run_seeds(
    cfg: &Chi2Config,
    seeds: &[u64],
    sample: &mut dyn FnMut(f32, Vec2) -> Option<Vec3>,
    pdf: &dyn Fn(Vec3) -> f32,
) -> Result<Vec<Chi2Result>, Chi2Error> {
    let table = tabulate_pdf(cfg, pdf);
    seeds.iter().map(|&seed| run_tabulated(&Chi2Config { seed, ..*cfg }, &table, sample)).collect()
}

/// The test against a pdf already tabulated by [`tabulate_pdf`] with the same binning.
pub fn run_tabulated(
    cfg: &Chi2Config,
    table: &[f64],
    sample: &mut dyn FnMut(f32, Vec2) -> Option<Vec3>,
) -> Result<Chi2Result, Chi2Error> {
    let pdf_integral: f64 = table.iter().sum();
    if pdf_integral > 1.1 {
        return Err(Chi2Error::PdfIntegral(pdf_integral));
    }
    let (hist, landed) = histogram(cfg, sample)?;
    let histogram_sum = landed as f64 / cfg.samples as f64;
    if histogram_sum > 1.1 {
        return Err(Chi2Error::HistogramSum(histogram_sum));
    }
    let expected: Vec<f64> = table.iter().map(|p| p * cfg.samples as f64).collect();
    let (chi2, dof) = pearson(&hist, &expected)?;
    Ok(Chi2Result { chi2, dof, p_value: chi2_sf(chi2, dof), pdf_integral, histogram_sum })
}

/// Sidak's per-test level, reachable as `chi2::sidak` for the chi-square families.
#[allow(unused_imports)]
pub use super::stats::sidak;

/// The `z` beyond which a normal deviate falls, on either side, with probability `level`:
/// `P(|Z| > z) = erfc(z / sqrt 2) = level`, so `z = sqrt 2 erfinv(1 - level)`.
pub fn two_sided_z(level: f64) -> f64 {
    std::f64::consts::SQRT_2 * caustic::special::erfinv(1.0 - level)
}

/// The seeds of a family run over several streams: `n` seeds derived from `base` (SplitMix64 steps, so
/// that neighbouring bases give unrelated streams).
pub fn seeds(base: u64, n: usize) -> Vec<u64> {
    (1..=n as u64)
        .map(|i| {
            let mut z = base.wrapping_add(i.wrapping_mul(0x9e37_79b9_7f4a_7c15));
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^ (z >> 31)
        })
        .collect()
}

/// The library's `ln Gamma(x)`, which [`gamma_q`] uses (re-exported for the tests of it).
pub use caustic::special::ln_gamma;

/// Regularised upper incomplete gamma function `Q(a, x) = Gamma(a, x) / Gamma(a)`.
pub fn gamma_q(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 1.0;
    }
    let prefix = (-x + a * x.ln() - ln_gamma(a)).exp();
    if x < a + 1.0 {
        // Series for P(a, x).
        let (mut term, mut sum, mut ap) = (1.0 / a, 1.0 / a, a);
        for _ in 0..10_000 {
            ap += 1.0;
            term *= x / ap;
            sum += term;
            if term.abs() < sum.abs() * 1e-15 {
                break;
            }
        }
        (1.0 - sum * prefix).max(0.0)
    } else {
        // Continued fraction for Q(a, x), modified Lentz.
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..10_000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let delta = d * c;
            h *= delta;
            if (delta - 1.0).abs() < 1e-15 {
                break;
            }
        }
        prefix * h
    }
}

/// Survival function of the chi-square distribution with `dof` degrees of freedom.
pub fn chi2_sf(x: f64, dof: usize) -> f64 {
    gamma_q(0.5 * dof as f64, 0.5 * x)
}
