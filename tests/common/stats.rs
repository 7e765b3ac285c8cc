//! Render comparisons whose noise is measured, not assumed: a render split into independent batches (whole
//! photon passes, so each batch has its own photon maps), Student's and Welch's t-tests on batch means, and
//! the per-pixel and image-mean tests of two renders at one Sidak-corrected level.
//!
//! Why batches: a five-term pixel's samples of one pass share that pass's photon map, and neighbouring
//! pixels share its photons, so the film's per-sample variance understates the noise of a pixel mean where
//! term 5 contributes, and summing pixel variances understates the noise of any region mean. The means of
//! batches of whole passes are independent (each pass traces its own photons from its own seed), so their
//! spread measures all of it.
#![allow(dead_code)]

use caustic::accel::Backend;
use caustic::film::Film;
use caustic::render::PASS_SAMPLES;
use caustic::scene::desc::SceneDesc;
use caustic::special::{erfc, ln_gamma};

/// Sidak's per-test level for a family of `n` tests at family-wise rate `alpha` (Sidak 1967: exact for
/// independent tests, conservative for two-sided tests of jointly normal statistics of any correlation).
pub fn sidak(alpha: f64, n: usize) -> f64 {
    1.0 - (1.0 - alpha).powf(1.0 / n as f64)
}

/// Regularised incomplete beta function I_x(a, b) (Numerical Recipes, 2nd ed., 6.4: the continued fraction
/// by the modified Lentz method, on the side of x where it converges fast).
pub fn beta_inc(a: f64, b: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    if x >= 1.0 {
        return 1.0;
    }
    let front = (ln_gamma(a + b) - ln_gamma(a) - ln_gamma(b) + a * x.ln() + b * (1.0 - x).ln()).exp();
    if x < (a + 1.0) / (a + b + 2.0) {
        front * beta_cf(a, b, x) / a
    } else {
        1.0 - front * beta_cf(b, a, 1.0 - x) / b
    }
}

fn beta_cf(a: f64, b: f64, x: f64) -> f64 {
    const TINY: f64 = 1e-300;
    let guard = |v: f64| if v.abs() < TINY { TINY } else { v };
    let (qab, qap, qam) = (a + b, a + 1.0, a - 1.0);
    let mut c = 1.0;
    let mut d = 1.0 / guard(1.0 - qab * x / qap);
    let mut h = d;
    for m in 1..500 {
        let (m, m2) = (m as f64, 2.0 * m as f64);
        let aa = m * (b - m) * x / ((qam + m2) * (a + m2));
        d = 1.0 / guard(1.0 + aa * d);
        c = guard(1.0 + aa / c);
        h *= d * c;
        let aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
        d = 1.0 / guard(1.0 + aa * d);
        c = guard(1.0 + aa / c);
        let step = d * c;
        h *= step;
        if (step - 1.0).abs() < 1e-15 {
            break;
        }
    }
    h
}

/// Two-sided p-value of Student's t with `nu` degrees of freedom: P(|T| >= |t|) = I_{nu/(nu+t^2)}(nu/2, 1/2).
pub fn student_t_p(t: f64, nu: f64) -> f64 {
    beta_inc(0.5 * nu, 0.5, nu / (nu + t * t))
}

/// Mean of `v` and the variance of that mean (the unbiased sample variance over the count).
pub fn mean_and_variance(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    let s2 = v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0);
    (m, s2 / n)
}

/// Welch's two-sided test of equal means of two sets of independent values (Welch 1947, with
/// Satterthwaite's degrees of freedom); two noise-free sets must agree to float precision.
pub fn welch_p(a: &[f64], b: &[f64]) -> f64 {
    assert!(a.len() >= 2 && b.len() >= 2, "Welch's test needs two values on each side");
    let ((ma, va), (mb, vb)) = (mean_and_variance(a), mean_and_variance(b));
    let v = va + vb;
    if v <= 0.0 {
        return if (ma - mb).abs() <= 1e-6 * (ma.abs() + mb.abs()) + 1e-12 { 1.0 } else { 0.0 };
    }
    let nu = v * v / (va * va / (a.len() - 1) as f64 + vb * vb / (b.len() - 1) as f64);
    student_t_p((ma - mb) / v.sqrt(), nu)
}

/// A render as independent batches of equal size: consecutive sample ranges of whole photon passes.
pub struct Batches {
    /// One film per batch.
    pub films: Vec<Film>,
}

impl Batches {
    /// Renders `count` batches of `spp` samples (a multiple of the photon pass) of `desc` with `seed`.
    pub fn render(desc: &SceneDesc, backend: Backend, count: u32, spp: u32, seed: u64) -> Self {
        assert!(count >= 1 && spp.is_multiple_of(PASS_SAMPLES), "batches of whole photon passes");
        let threads = rayon::current_num_threads();
        let films = (0..count).map(|k| super::render_range(desc, backend, k * spp, spp, seed, threads)).collect();
        Self { films }
    }

    /// All batches merged: the render of all their samples, bit for bit.
    pub fn whole(&self) -> Film {
        let mut f = self.films[0].clone();
        self.films[1..].iter().for_each(|o| f.merge(o));
        f
    }

    /// `f` of every batch.
    pub fn values(&self, f: impl Fn(&Film) -> f64) -> Vec<f64> {
        self.films.iter().map(f).collect()
    }
}

/// Where the per-pixel tests take a pixel mean's noise from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PixelNoise {
    /// The film's per-sample variance over the sample count: honest only where a pixel's samples are
    /// independent, i.e. no photon map (the tests check that the scene traces none). The image mean's
    /// variance is then the sum of the pixels' over the pixel count squared: with a box filter and
    /// per-pixel random streams, pixels are independent too.
    Samples,
    /// The spread of the pixel's batch means (Welch's t): honest with photon maps too, as long as each batch
    /// holds enough of a pixel's events for its mean to be near normal (a light's sliver that a pixel sees in
    /// one sample of 500 is not: against a far more converged reference a 256-sample render without a hit is
    /// rejected, so the caustic checks test regions, where such pixels weigh little).
    Batches,
}

/// Two renders compared: per pixel and channel, the image mean per channel and optionally the scale test,
/// half the family's rate to the pixels and half to the rest.
#[derive(Debug)]
pub struct Comparison {
    /// Smallest two-sided p-value of the per-pixel tests.
    pub pixel_min_p: f64,
    /// Pixel channels rejected.
    pub pixels_rejected: usize,
    /// Per channel, the two-sided p-value of the image means' difference (a Z-test from the pixels'
    /// variances with [`PixelNoise::Samples`], Welch's t on batch image means with [`PixelNoise::Batches`]).
    pub image_p: [f64; 3],
    /// Relative difference of the image means (the first render's over the second's, minus one).
    pub image_ratio: [f64; 3],
    /// Two-sided p-value of the [`scale_test`] (1 without weights).
    pub scale_p: f64,
    /// Per-test level of the pixel channels: half the family's rate (Sidak), Sidak-corrected over them.
    pub level: f64,
    /// Per-test level of the image means and the scale test: the other half, Sidak-corrected over them.
    pub global_level: f64,
}

impl Comparison {
    /// Whether any test of the family rejects "the two renders have the same expectation".
    pub fn rejects(&self) -> bool {
        self.pixels_rejected > 0
            || self.image_p.iter().any(|&p| p < self.global_level)
            || self.scale_p < self.global_level
    }
}

/// Compares renders `a` and `b` (of the same film) at family-wise false-rejection rate `alpha`, with the
/// [`scale_test`] too when given its weights.
pub fn compare_renders(a: &Batches, b: &Batches, noise: PixelNoise, alpha: f64, weights: Option<&[f64]>) -> Comparison {
    let (fa, fb) = (a.whole(), b.whole());
    assert_eq!((fa.width, fa.height), (fb.width, fb.height));
    let channel = |f: &Film, x: u32, y: u32, c: usize| f.mean(x, y)[c] as f64;
    let mut ps = Vec::with_capacity((fa.width * fa.height * 3) as usize);
    for y in 0..fa.height {
        for x in 0..fa.width {
            for c in 0..3 {
                ps.push(match noise {
                    PixelNoise::Samples => {
                        let var =
                            fa.variance(x, y)[c] as f64 / fa.spp as f64 + fb.variance(x, y)[c] as f64 / fb.spp as f64;
                        let diff = channel(&fa, x, y, c) - channel(&fb, x, y, c);
                        if var > 0.0 {
                            erfc(diff.abs() / (2.0 * var).sqrt())
                        } else if diff.abs() <= 1e-5 * (channel(&fa, x, y, c).abs() + 1e-6) {
                            1.0
                        } else {
                            0.0
                        }
                    }
                    PixelNoise::Batches => {
                        welch_p(&a.values(|f| channel(f, x, y, c)), &b.values(|f| channel(f, x, y, c)))
                    }
                });
            }
        }
    }
    let half = sidak(alpha, 2);
    let (level, global_level) = (sidak(half, ps.len()), sidak(half, 3 + weights.is_some() as usize));
    let image = |f: &Film, c: usize| super::image_mean(f)[c] as f64;
    let image_p = [0, 1, 2].map(|c| match noise {
        PixelNoise::Samples => {
            let var = image_mean_variance(&fa)[c] + image_mean_variance(&fb)[c];
            let diff = image(&fa, c) - image(&fb, c);
            if var > 0.0 {
                erfc(diff.abs() / (2.0 * var).sqrt())
            } else {
                (diff.abs() <= 1e-5 * image(&fa, c).abs() + 1e-9) as u8 as f64
            }
        }
        PixelNoise::Batches => welch_p(&a.values(|f| image(f, c)), &b.values(|f| image(f, c))),
    });
    let image_ratio = [0, 1, 2].map(|c| image(&fa, c) / image(&fb, c) - 1.0);
    let scale_p = match (weights, noise) {
        (None, _) => 1.0,
        (Some(w), PixelNoise::Samples) => scale_test(&fa, &fb, w),
        (Some(w), PixelNoise::Batches) => welch_p(&a.values(|f| weighted_sum(f, w)), &b.values(|f| weighted_sum(f, w))),
    };
    Comparison {
        pixel_min_p: ps.iter().copied().fold(1.0, f64::min),
        pixels_rejected: ps.iter().filter(|&&p| p < level).count(),
        image_p,
        image_ratio,
        scale_p,
        level,
        global_level,
    }
}

/// A family of comparisons over seeds: each seed's [`Comparison`] (per pixel channel and image mean), and
/// one scale test over all seeds, Stouffer's sum of their scale Z-scores over the root of their count (a
/// common scale shifts every seed's the same way, so their sum gains what one seed lacks).
#[derive(Debug)]
pub struct SeedFamily {
    /// Per seed: pixels and image means, at the Sidak share of half the family's rate.
    pub seeds: Vec<Comparison>,
    /// Per seed, the signed Z-score of the [`scale_test`].
    pub scale_z: Vec<f64>,
    /// Two-sided p-value of the combined scale test.
    pub scale_p: f64,
    /// Its level: the other half of the family's rate.
    pub scale_level: f64,
}

impl SeedFamily {
    /// Whether any test of the family rejects "the two renders have the same expectation".
    pub fn rejects(&self) -> bool {
        self.seeds.iter().any(Comparison::rejects) || self.scale_p < self.scale_level
    }
}

/// The family of `a[i]` against `b[i]` over seeds `i` at family-wise rate `alpha`, the scale test's weights
/// for seed `i` taken from the pilot renders of the other seeds (`pilot`: the real renders, for a mutant
/// too, so that a mutant never chooses its own weights). Films' own variances ([`PixelNoise::Samples`]).
pub fn compare_seeds(a: &[Batches], b: &[Batches], pilot: (&[Batches], &[Batches]), alpha: f64) -> SeedFamily {
    let half = sidak(alpha, 2);
    let level = sidak(half, a.len());
    let others = |set: &[Batches], i: usize| -> Vec<Film> {
        set.iter().enumerate().filter(|(j, _)| *j != i).map(|(_, r)| r.whole()).collect()
    };
    let mut seeds = Vec::new();
    let mut scale_z = Vec::new();
    for i in 0..a.len() {
        let (pa, pb) = (others(pilot.0, i), others(pilot.1, i));
        let w = scale_weights(&pa.iter().collect::<Vec<_>>(), &pb.iter().collect::<Vec<_>>());
        seeds.push(compare_renders(&a[i], &b[i], PixelNoise::Samples, level, None));
        scale_z.push(scale_z_score(&a[i].whole(), &b[i].whole(), &w));
    }
    let z = scale_z.iter().sum::<f64>() / (scale_z.len() as f64).sqrt();
    SeedFamily { seeds, scale_p: erfc(z.abs() / std::f64::consts::SQRT_2), scale_z, scale_level: half }
}

/// `sum w m` over the pixel channels of `f`, in the order of [`scale_weights`].
fn weighted_sum(f: &Film, weights: &[f64]) -> f64 {
    let mut i = 0;
    let mut s = 0.0;
    for y in 0..f.height {
        for x in 0..f.width {
            let m = f.mean(x, y);
            for c in 0..3 {
                s += weights[i] * m[c] as f64;
                i += 1;
            }
        }
    }
    s
}

/// Variance of a film's image mean from its pixels' variances, for independent pixels: the sum of their
/// variances of the mean over the pixel count squared.
pub fn image_mean_variance(f: &Film) -> [f64; 3] {
    let mut v = [0.0f64; 3];
    for y in 0..f.height {
        for x in 0..f.width {
            let p = f.variance(x, y);
            (0..3).for_each(|c| v[c] += p[c] as f64 / f.spp as f64);
        }
    }
    v.map(|v| v / ((f.width * f.height) as f64).powi(2))
}

/// Whether `desc` renders without photon maps (not the five-term integrator, or its photon pass skipped
/// as the pipeline skips it): then no sample shares anything with another and [`PixelNoise::Samples`] is
/// honest.
pub fn traces_no_photons(desc: &SceneDesc) -> bool {
    let Some(params) = desc.integrator.get::<caustic::integrator::FiveTermDesc>() else { return true };
    let scene = caustic::scene::render_scene::RenderScene::build(desc, Backend::Brute).expect("scene builds");
    caustic::photon::ProgressiveCaustics::new(&scene, &params.caustics(), desc.camera.seed).is_err()
}

/// Renders samples `[first, first + spp)` of the five-term `desc` as the pipeline does, except that every
/// photon pass is traced in `photons`, the same scene with other light powers: the image of a photon flux
/// that is off by their ratio and nothing else (the casters, the radius schedule and the seeds are
/// `desc`'s). With `photons == desc` it is the pipeline's image bit for bit.
pub fn render_with_photons_of(desc: &SceneDesc, photons: &SceneDesc, first: u32, spp: u32, seed: u64) -> Film {
    use caustic::integrator::FiveTerm;
    use caustic::scene::render_scene::RenderScene;
    use std::sync::Arc;
    let Some(params) = desc.integrator.get::<caustic::integrator::FiveTermDesc>() else { panic!("a five-term scene") };
    let (mut d, mut ph) = (desc.clone(), photons.clone());
    d.camera.seed = seed;
    ph.camera.seed = seed;
    let scene = RenderScene::build(&d, Backend::Brute).expect("scene builds");
    let photon_scene = RenderScene::build(&ph, Backend::Brute).expect("scene builds");
    let caustics =
        caustic::photon::ProgressiveCaustics::new(&scene, &params.caustics(), seed).expect("the scene has casters");
    let mut make = |pass: u32| {
        let (map, _) = caustics.pass(&photon_scene, pass);
        Arc::new(FiveTerm::new(params.clone(), Some(Arc::new(map))))
    };
    let opts = caustic::pipeline::RenderSettings::on(Backend::Brute).samples(first, spp).render;
    caustic::render::render(&scene, &mut make, &opts, None).0
}

/// Weights of [`scale_test`] for each pixel channel: `m / v`, the mean over the variance of one sample of
/// the difference, from renders independent of the ones tested (so the weights are fixed numbers to the
/// test); channels without variance get none (the per-pixel test holds them to float precision).
pub fn scale_weights(a: &[&Film], b: &[&Film]) -> Vec<f64> {
    let (w, h) = (a[0].width, a[0].height);
    let avg = |fs: &[&Film], f: &dyn Fn(&Film) -> f64| fs.iter().map(|x| f(x)).sum::<f64>() / fs.len() as f64;
    let mut mv = Vec::with_capacity((w * h * 3) as usize);
    for y in 0..h {
        for x in 0..w {
            for c in 0..3 {
                let m = 0.5 * (avg(a, &|f| f.mean(x, y)[c] as f64) + avg(b, &|f| f.mean(x, y)[c] as f64));
                let v = avg(a, &|f| f.variance(x, y)[c] as f64) + avg(b, &|f| f.variance(x, y)[c] as f64);
                mv.push((m.max(0.0), v));
            }
        }
    }
    mv.into_iter().map(|(m, v)| if v > 0.0 { m / v } else { 0.0 }).collect()
}

/// Two-sided p-value of "`a` and `b` have the same expectation" against "one is the other scaled" (a light
/// too bright or too dim): the weighted sum of the pixel channels' differences, `sum w (a - b)`, over its
/// standard deviation from the films' own variances (independent samples and pixels). With `w = m / v` it is
/// the most powerful test of a small common scale for Gaussian pixel means (the likelihood ratio's score,
/// Neyman-Pearson), and far stronger than the image mean where a few pixels carry most of the noise.
pub fn scale_test(a: &Film, b: &Film, weights: &[f64]) -> f64 {
    erfc(scale_z_score(a, b, weights).abs() / std::f64::consts::SQRT_2)
}

/// The spread of [`scale_z_score`] between renders of equal expectation, measured: over 36 seeds of the
/// partition scenes (five-term against path, 256 and 1024 samples) the raw score's RMS is 1.6, not 1 (the
/// films' variances of heavy-tailed pixels run low, and the weights lean on the pixels where they do). The
/// score is divided by this bound on it so that its level is the stated one.
pub const SCALE_DISPERSION: f64 = 1.8;

/// The signed Z-score of [`scale_test`] over [`SCALE_DISPERSION`] (0 where nothing varies).
pub fn scale_z_score(a: &Film, b: &Film, weights: &[f64]) -> f64 {
    let (mut d, mut var) = (0.0f64, 0.0f64);
    let mut i = 0;
    for y in 0..a.height {
        for x in 0..a.width {
            let (ma, mb, va, vb) = (a.mean(x, y), b.mean(x, y), a.variance(x, y), b.variance(x, y));
            for c in 0..3 {
                let w = weights[i];
                i += 1;
                d += w * (ma[c] - mb[c]) as f64;
                var += w * w * (va[c] as f64 / a.spp as f64 + vb[c] as f64 / b.spp as f64);
            }
        }
    }
    if var > 0.0 {
        d / var.sqrt() / SCALE_DISPERSION
    } else {
        0.0
    }
}
