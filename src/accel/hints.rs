//! What an accelerator build may know about the render it serves, and the BVH build quality chosen from it.

use serde::Serialize;
use std::fmt;

/// Embree's BVH build qualities (`RTCBuildQuality`, rtcSetSceneBuildQuality(3)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum BuildQuality {
    /// A fast build of a two-level structure, for scenes traced by few rays.
    Low,
    /// Embree's default: a binned SAH build.
    #[default]
    Medium,
    /// A spatial-split BVH for the triangles: the slowest build, the fastest tracing.
    High,
}

/// Expected rays per primitive from which a high-quality build is chosen.
///
/// Issue 7 quoted Embree HIGH at 7x MEDIUM's build time on 100k triangles for 10-30% faster tracing, which
/// would pay from about 250 rays per primitive (MEDIUM builds about 0.2 us per triangle and traces about
/// 50 ns per ray here). Measured in the renderer it did not: the 400-spp path-traced dragon (580 expected
/// rays per triangle) took 22.3 and 21.8 s with HIGH against 21.3 and 20.8 s with MEDIUM, alternating
/// runs. So HIGH is kept for scenes of very few primitives traced by very many rays, where either build
/// costs nothing.
pub const HIGH_RAYS_PER_PRIMITIVE: f64 = 100_000.0;

/// Expected rays per primitive below which a low-quality build is chosen.
///
/// Embree documents LOW as the fast build for dynamic scenes; assuming it halves MEDIUM's build (0.1 us
/// saved per primitive) and traces 30% slower (15 ns lost per ray), it pays below about 7 rays per
/// primitive. These two figures are assumptions that the benchmark (`--no-skip bvh-quality`) checks.
pub const LOW_RAYS_PER_PRIMITIVE: f64 = 7.0;

impl BuildQuality {
    /// The quality for `primitives` primitives traced by `expected_rays` rays: Embree's default when the
    /// ray count is unknown.
    pub fn choose(primitives: u64, expected_rays: Option<u64>) -> Self {
        let Some(rays) = expected_rays else { return BuildQuality::Medium };
        let per_primitive = rays as f64 / primitives.max(1) as f64;
        if per_primitive >= HIGH_RAYS_PER_PRIMITIVE {
            BuildQuality::High
        } else if per_primitive < LOW_RAYS_PER_PRIMITIVE {
            BuildQuality::Low
        } else {
            BuildQuality::Medium
        }
    }

    /// Lowercase name, as in the summary.
    pub fn name(self) -> &'static str {
        match self {
            BuildQuality::Low => "low",
            BuildQuality::Medium => "medium",
            BuildQuality::High => "high",
        }
    }
}

impl fmt::Display for BuildQuality {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// What an accelerator build may know about the render: backends use what applies to them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BuildHints {
    /// Rays the render expects to trace (pixels x spp x a rays-per-sample guess), when known.
    pub expected_rays: Option<u64>,
    /// A fixed build quality instead of the chosen one.
    pub quality: Option<BuildQuality>,
    /// Give Embree a user geometry even when no shape needs one: a box around the scene that no ray hits,
    /// so every ray through it pays for the callbacks (`--no-skip user-geometry`).
    pub force_user_geometry: bool,
}

impl BuildHints {
    /// The build quality for `primitives` primitives under these hints.
    pub fn quality_for(&self, primitives: u64) -> BuildQuality {
        self.quality.unwrap_or_else(|| BuildQuality::choose(primitives, self.expected_rays))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quality_follows_rays_per_primitive() {
        assert_eq!(BuildQuality::choose(100_000, None), BuildQuality::Medium);
        assert_eq!(BuildQuality::choose(100_000, Some(100_000)), BuildQuality::Low);
        assert_eq!(BuildQuality::choose(100_000, Some(5_000_000)), BuildQuality::Medium);
        assert_eq!(BuildQuality::choose(100_000, Some(100_000_000)), BuildQuality::Medium);
        assert_eq!(BuildQuality::choose(100, Some(100_000_000)), BuildQuality::High);
        assert_eq!(BuildQuality::choose(0, Some(1_000_000)), BuildQuality::High);
        let forced = BuildHints { quality: Some(BuildQuality::Medium), ..BuildHints::default() };
        assert_eq!(forced.quality_for(1), BuildQuality::Medium);
    }
}
