//! `caustic`: a physically based offline renderer.
//!
//! The rendering equation is split into the five terms of the report it follows (emission and direct
//! specular light, direct diffuse light, indirect diffuse light, indirect specular light, and caustics from
//! a photon map), each estimated on its own and summed. Intersection runs on Debian's Embree or on a native
//! octree behind one [`accel::Accel`] trait.
#![warn(missing_docs)]
#![deny(unsafe_op_in_unsafe_fn)]
// `!(x > 0.0)` is how this crate rejects NaN together with the out-of-range values; keep it.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod accel;
pub mod bench;
pub mod bitmap;
pub mod bsdf;
pub mod builtin;
pub mod camera;
pub mod cli;
pub mod color;
pub mod farm;
pub mod film;
pub mod filter;
pub mod geometry;
pub mod integrator;
pub mod light;
pub mod loader;
pub mod photon;
pub mod pipeline;
pub mod plugin;
pub mod render;
pub mod sampler;
pub mod sampling;
pub mod scene;
pub mod skip;
pub mod special;
pub mod texture;
pub mod transport;
