//! Helpers of the stress tests: log-uniform numbers and points, random rigid motions, and scaling a whole
//! scene description.
#![allow(dead_code)]

use super::random_dir;
use caustic::geometry::Shape;
use caustic::scene::desc::SceneDesc;
use glam::{Affine3A, Vec3};
use rand::Rng;
use rand_pcg::Pcg64;

/// A number whose magnitude is log-uniform in `[lo, hi]`, with a random sign.
pub fn log_uniform(r: &mut Pcg64, lo: f32, hi: f32) -> f32 {
    let (a, b) = (lo.ln(), hi.ln());
    let m = (a + r.random::<f32>() * (b - a)).exp();
    if r.random::<bool>() {
        m
    } else {
        -m
    }
}

/// A point with log-uniform coordinates in `[lo, hi]`.
pub fn log_point(r: &mut Pcg64, lo: f32, hi: f32) -> Vec3 {
    Vec3::new(log_uniform(r, lo, hi), log_uniform(r, lo, hi), log_uniform(r, lo, hi))
}

/// A random rigid motion with a log-uniform translation in `[lo, hi]`.
pub fn random_rigid(r: &mut Pcg64, lo: f32, hi: f32) -> Affine3A {
    let axis = random_dir(r);
    let angle = std::f32::consts::TAU * r.random::<f32>();
    Affine3A::from_rotation_translation(glam::Quat::from_axis_angle(axis, angle), log_point(r, lo, hi))
}

/// Scales every shape, the camera position and the clip planes of `desc` by `k` (radiance is unchanged, so
/// the image is the same).
pub fn scale(desc: &SceneDesc, k: f32) -> SceneDesc {
    let mut d = desc.clone();
    for s in &mut d.shapes {
        match &mut s.shape {
            Shape::Mesh(m) => m.positions.iter_mut().for_each(|p| *p *= k),
            Shape::Sphere(sp) => {
                sp.center *= k;
                sp.radius *= k;
            }
            Shape::Quad(q) => {
                q.origin *= k;
                q.edge_u *= k;
                q.edge_v *= k;
            }
        }
    }
    for e in &mut d.emitters {
        e.light = e.light.scaled(k);
    }
    d.camera.to_world.translation *= k;
    d.camera.near_clip *= k;
    d.camera.far_clip *= k;
    d
}
