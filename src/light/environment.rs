//! `constant`: Mitsuba 3's constant environment, radiance `radiance` (default 1) arriving from every
//! direction at infinity. Rays that leave the scene see it; light samples pick a direction uniformly on the
//! sphere; its photons leave a disk facing a uniformly chosen direction that covers the scene's bounding
//! sphere (so its power is `4 pi L` times the disk's area).

use super::Directional;
use crate::scene::desc::Rgb;
use crate::scene::props::Props;
use crate::scene::Result;
use glam::Vec3;

/// A constant environment around a scene within the sphere of `centre` and `radius`.
#[derive(Clone, Copy, Debug)]
pub struct Environment {
    /// Radiance from every direction.
    pub radiance: Rgb,
    /// Centre of the scene's bounding sphere.
    pub centre: Vec3,
    /// Radius of the scene's bounding sphere.
    pub radius: f32,
}

impl Environment {
    /// The distant light its photons travelling along `direction` come from (irradiance: its radiance,
    /// the solid-angle density being accounted for by the caller).
    pub fn towards(&self, direction: Vec3) -> Directional {
        Directional::new(direction, self.radiance, self.centre, self.radius)
    }

    /// Emitted flux: the radiance over every direction through the disk covering the scene, `4 pi L pi r^2`.
    pub fn power(&self) -> Rgb {
        4.0 * std::f32::consts::PI * self.towards(Vec3::Z).disk_area() * self.radiance
    }
}

/// Reads a top-level `<emitter type="constant">`: its radiance.
pub(crate) fn build(p: &Props) -> Result<Rgb> {
    let radiance = p.color("radiance", Vec3::ONE, |c| c >= 0.0, "at least 0")?;
    p.finish(&["radiance"])?;
    Ok(radiance)
}
