//! What the render loop drives: an integrator written as stages over path vertices, so that a batch of
//! paths advances together (pbrt-v4's wavefront integrator; the integrator plugins are in
//! [`crate::integrator`]).
//!
//! An integrator turns a camera sample into a [`Walker`] ([`Integrator::start`]) and, each time a walker's
//! closest-hit query comes back, shades the hit ([`Integrator::shade`]): it adds what it can to the sample's
//! values, asks for shadow rays whose contribution counts only if they arrive, may start new walkers (the
//! branches of a path), and sets the walker's next ray or ends it. The render loop
//! ([`super::wavefront`]) traces all the queries of a batch together. Nothing in an integrator depends on
//! which other paths share its batch, so the image is the same for any batch size.

use crate::accel::RayQuery;
use crate::color::Rgb;
use crate::sampler::SampleStream;
use crate::scene::render_scene::{Intersection, RenderScene};

/// Packet key of the walkers and shadow rays an integrator does not otherwise tell apart.
pub const ROLE_MAIN: u8 = 0;

/// One path, or one branch of a path, in flight: the query it waits for and the integrator's state.
///
/// `role` keys the packets: queries of one sample group are bundled per role, so the rays a term traces
/// meet the same packets whether or not the other terms are rendered.
#[derive(Clone, Debug)]
pub struct Walker<S> {
    /// The closest-hit query to trace next.
    pub query: RayQuery,
    /// Which packets the query joins.
    pub role: u8,
    /// The integrator's state.
    pub state: S,
}

/// A shadow ray and what it adds to its sample's output `group` if nothing blocks it.
#[derive(Clone, Copy, Debug)]
pub struct ShadowRay {
    /// The query (origin offset off the surface, `t_max` short of the light).
    pub query: RayQuery,
    /// Which packets the query joins.
    pub role: u8,
    /// Output group the contribution goes to.
    pub group: u8,
    /// The contribution.
    pub value: Rgb,
}

/// Where shading one walker puts its results: its sample's values, the batch's shadow rays and the
/// walkers it starts. The render loop adds a sample's contributions in the order its walkers made them.
pub struct Shading<'a, S> {
    /// The scene.
    pub scene: &'a RenderScene,
    values: &'a mut [Rgb],
    shadows: &'a mut Vec<ShadowRay>,
    spawned: &'a mut Vec<Walker<S>>,
}

impl<'a, S> Shading<'a, S> {
    /// Output for one walker of the sample whose values (one RGB per group) are `values`.
    pub fn new(
        scene: &'a RenderScene,
        values: &'a mut [Rgb],
        shadows: &'a mut Vec<ShadowRay>,
        spawned: &'a mut Vec<Walker<S>>,
    ) -> Self {
        Self { scene, values, shadows, spawned }
    }

    /// Adds `value` to output group `group` of the sample.
    #[inline]
    pub fn add(&mut self, group: usize, value: Rgb) {
        self.values[group] += value;
    }

    /// Asks for a shadow ray; `value` is added to `group` if the ray arrives.
    #[inline]
    pub fn shadow(&mut self, query: RayQuery, role: u8, group: usize, value: Rgb) {
        self.shadows.push(ShadowRay { query, role, group: group as u8, value });
    }

    /// Starts another walker of the same sample, traced from the next wave on.
    #[inline]
    pub fn spawn(&mut self, walker: Walker<S>) {
        self.spawned.push(walker);
    }
}

/// An estimator of the radiance along camera rays, as stages over path vertices.
pub trait Integrator: Send + Sync {
    /// What a walker carries from one vertex to the next.
    type State: Send;

    /// Number of separately accumulated outputs: 1, or 5 for the five terms.
    fn groups(&self) -> usize;

    /// The walker of a camera ray; `rng` is the sample's own random stream.
    fn start(&self, camera: RayQuery, rng: SampleStream) -> Walker<Self::State>;

    /// Shades the closest hit of `walker`'s query (`None`: it left the scene). Returns true when the
    /// walker goes on with the next query it has set, false when it ends.
    fn shade(
        &self,
        walker: &mut Walker<Self::State>,
        hit: Option<Intersection>,
        out: &mut Shading<Self::State>,
    ) -> bool;
}
