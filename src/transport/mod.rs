//! What every estimator of light transport does at a path vertex, camera paths and photons alike: the
//! vertex set up from an intersection ([`Vertex`]) and the step of a chain of specular vertices with its
//! Russian roulette ([`SpecularChain`]). Above the scene and below the integrators and the photon pass,
//! which both build on it.

mod chain;
mod vertex;

pub use chain::{SpecularChain, SPECULAR_RR_DEPTH};
pub use vertex::Vertex;
