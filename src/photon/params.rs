//! What a five-term render asks of the photon passes: photons per pass, the gather and its kernel, the
//! progressive radius, and whether the terms rendered read the map at all.

/// Pixel filter kernel for the photon radiance estimate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum PhotonFilter {
    /// Constant kernel (the report's equation 16).
    #[default]
    Box,
    /// Jensen's cone filter, k = 1.
    Cone,
    /// Epanechnikov kernel.
    Epanechnikov,
}

impl PhotonFilter {
    /// The names the scene file's `photon_filter` and `--photon-filter` take.
    pub const NAMES: [&'static str; 3] = ["box", "cone", "epanechnikov"];

    /// The kernel called `name`.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "box" => Some(Self::Box),
            "cone" => Some(Self::Cone),
            "epanechnikov" => Some(Self::Epanechnikov),
            _ => None,
        }
    }
}

/// The photon passes' parameters (read from the five-term integrator's, see
/// `crate::integrator::FiveTermDesc::caustics`).
#[derive(Clone, Debug, PartialEq)]
pub struct CausticParams {
    /// Caustic photons per pass.
    pub caustic_photons: u32,
    /// Initial gather radius; `None` picks one from the scene size.
    pub radius: Option<f32>,
    /// Photons per k-nearest query.
    pub k_nearest: u32,
    /// Progressive radius reduction alpha (Knaus and Zwicker).
    pub alpha: f32,
    /// Density-estimation kernel.
    pub filter: PhotonFilter,
    /// Some term rendered reads the photon map.
    pub needed: bool,
    /// Caustic light is also looked up behind the first vertex, in a coarse copy of the map.
    pub deep_lookup: bool,
}
