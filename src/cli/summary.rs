//! The end-of-render summary, printed for people and written as JSON for scripts.

use crate::accel::BuildQuality;
use serde::Serialize;

/// One light in the summary.
#[derive(Clone, Debug, Serialize)]
pub struct LightSummary {
    /// Kind: `area` or `point`.
    pub kind: &'static str,
    /// Emitted flux per channel, watts.
    pub flux_rgb: [f32; 3],
    /// Mean flux over the channels, watts.
    pub flux: f32,
}

/// Everything the summary reports.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    /// The scene file.
    pub scene: String,
    /// The output image.
    pub output: String,
    /// Integrator name.
    pub integrator: String,
    /// Intersection backend.
    pub backend: String,
    /// Image size.
    pub width: u32,
    /// Image size.
    pub height: u32,
    /// Total wall time, seconds.
    pub wall_seconds: f64,
    /// Scene loading, seconds.
    pub load_seconds: f64,
    /// Acceleration structure build, seconds.
    pub accel_seconds: f64,
    /// Photon passes, seconds.
    pub photon_seconds: f64,
    /// Sample loop, seconds.
    pub render_seconds: f64,
    /// Samples per pixel reached.
    pub spp: u64,
    /// Rays traced (closest-hit and shadow).
    pub rays: u64,
    /// Rays per second of the sample loop, millions.
    pub mrays_per_second: f64,
    /// Samples dropped for a NaN or infinite value.
    pub nan_samples: u64,
    /// Largest channel of any sample's value, before the clamp (the firefly gauge).
    pub max_sample: f32,
    /// Samples scaled down by `--clamp`.
    pub clamped_samples: u64,
    /// Samples clamped to the film's fixed-point range.
    pub saturated_samples: u64,
    /// Threads used.
    pub threads: usize,
    /// The lights and their flux.
    pub lights: Vec<LightSummary>,
    /// What happened to the caustic photon map.
    pub photons: String,
    /// Caustic photons emitted over all passes.
    pub photons_emitted: u64,
    /// Caustic photons stored over all passes.
    pub photons_stored: u64,
    /// Emitted caustic photons that stored nothing.
    pub photons_wasted: u64,
    /// Caustic photon passes traced.
    pub photon_passes: u32,
    /// Work the scene did not need and the render left out, with why (`photon pass (no light)`, ...).
    pub skipped: Vec<String>,
    /// Embree's BVH build quality (`low`, `medium`, `high`); null for the octree.
    pub bvh_quality: Option<BuildQuality>,
    /// Primitives the accelerator was built over.
    pub primitives: u64,
    /// Rays the BVH choice expected the render to trace; null when unknown (a time budget).
    pub expected_rays: Option<u64>,
    /// How shadow rays pick their light, and why (`tree (...)` or `power (...)`).
    pub light_pick: String,
}

impl Summary {
    /// The summary as text lines.
    pub fn to_text(&self) -> String {
        let mut s = format!(
            "{} -> {} ({}x{}, {} spp, {}, {} backend, {} threads)\n",
            self.scene, self.output, self.width, self.height, self.spp, self.integrator, self.backend, self.threads
        );
        s += &format!(
            "time: {:.2} s total = load {:.2} + accel {:.2} + photons {:.2} + render {:.2}\n",
            self.wall_seconds, self.load_seconds, self.accel_seconds, self.photon_seconds, self.render_seconds
        );
        s += &format!("rays: {} ({:.2} Mrays/s)\n", self.rays, self.mrays_per_second);
        s += &format!("NaN/inf samples dropped: {}; largest sample {:.4e}", self.nan_samples, self.max_sample);
        if self.clamped_samples > 0 {
            s += &format!(", clamped: {}", self.clamped_samples);
        }
        if self.saturated_samples > 0 {
            s += &format!(", samples clamped to the film range: {}", self.saturated_samples);
        }
        s += "\n";
        for (i, l) in self.lights.iter().enumerate() {
            s += &format!(
                "light {i}: {} flux {:.4} W (rgb {:.4} {:.4} {:.4})\n",
                l.kind, l.flux, l.flux_rgb[0], l.flux_rgb[1], l.flux_rgb[2]
            );
        }
        s += &format!("caustic photons: {}\n", self.photons);
        let skipped = if self.skipped.is_empty() { "nothing".to_string() } else { self.skipped.join(", ") };
        s += &format!("skipped: {skipped}\n");
        s += &format!("light pick: {}\n", self.light_pick);
        if let Some(q) = self.bvh_quality {
            let rays = self.expected_rays.map_or("an unknown number of".to_string(), |r| format!("{r:.1e}"));
            s += &format!("bvh: {q} build quality ({} primitives, {rays} rays expected)\n", self.primitives);
        }
        s
    }
}
