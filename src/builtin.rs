//! Small scenes built in code, for tests that need a scene without a file.

use crate::bsdf::{Bsdf, Dielectric, Lambertian};
use crate::camera::CameraDesc;
use crate::camera::Perspective;
use crate::color::Rgb;
use crate::film::FilmDesc;
use crate::filter::BoxFilter;
use crate::geometry::{Quad, Shape, Sphere};
use crate::integrator::FiveTermDesc;
use crate::light::AreaEmitterDesc;
use crate::light::PointLight;
use crate::plugin::SourceLoc;
use crate::scene::desc::*;
use glam::{Affine3A, Vec3};
use std::sync::Arc;

fn quad(origin: Vec3, eu: Vec3, ev: Vec3) -> Shape {
    Shape::Quad(Quad { origin, edge_u: eu, edge_v: ev })
}

fn shape(shape: Shape, bsdf: usize, emitter: Option<Rgb>) -> ShapeDesc {
    ShapeDesc {
        shape,
        bsdf,
        emitter: emitter.map(|radiance| AreaEmitterDesc { radiance }),
        flip_normals: false,
        uv: crate::geometry::UvMap::Primitive,
        loc: SourceLoc::default(),
    }
}

/// A Lambertian BSDF of albedo `reflectance`.
pub fn diffuse(reflectance: Rgb) -> Arc<dyn Bsdf> {
    Arc::new(Lambertian::new(reflectance))
}

/// A camera at `origin` looking at `target` (Mitsuba's `lookat` with up +y), `fov` degrees wide, with a
/// box filter.
pub fn camera(origin: Vec3, target: Vec3, fov: f32, width: u32, height: u32, spp: u32) -> CameraDesc {
    let dir = (target - origin).normalize();
    let left = Vec3::Y.cross(dir).normalize();
    let up = dir.cross(left);
    CameraDesc {
        to_world: Affine3A::from_cols(left.into(), up.into(), dir.into(), origin.into()),
        projection: std::sync::Arc::new(Perspective::new(fov, width as f32 / height as f32, glam::Vec2::ZERO)),
        near_clip: 1e-2,
        far_clip: 1e4,
        film: FilmDesc::new(width, height, std::sync::Arc::new(BoxFilter)),
        spp,
        seed: 0,
        sampler: crate::sampler::SamplerKind::Independent,
    }
}

/// A Cornell box spanning `[-1, 1]^3` (open at +z) with a ceiling light, red left and green right walls,
/// and two diffuse spheres; `extra` adds shapes (with BSDF indices from 4 on, appended to `bsdfs`).
pub fn cornell_box(width: u32, height: u32, spp: u32) -> SceneDesc {
    let white = 0;
    let red = 1;
    let green = 2;
    let light = 3;
    let bsdfs = vec![
        diffuse(Rgb::new(0.73, 0.73, 0.73)),
        diffuse(Rgb::new(0.63, 0.065, 0.05)),
        diffuse(Rgb::new(0.14, 0.45, 0.091)),
        diffuse(Rgb::ZERO),
    ];
    let shapes = vec![
        // Floor, ceiling, back wall (normals pointing into the box).
        shape(quad(Vec3::new(-1.0, -1.0, 1.0), Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -2.0)), white, None),
        shape(quad(Vec3::new(-1.0, 1.0, -1.0), Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 0.0, 2.0)), white, None),
        shape(quad(Vec3::new(-1.0, -1.0, -1.0), Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 2.0, 0.0)), white, None),
        shape(quad(Vec3::new(-1.0, -1.0, 1.0), Vec3::new(0.0, 0.0, -2.0), Vec3::new(0.0, 2.0, 0.0)), red, None),
        shape(quad(Vec3::new(1.0, -1.0, -1.0), Vec3::new(0.0, 0.0, 2.0), Vec3::new(0.0, 2.0, 0.0)), green, None),
        shape(
            quad(Vec3::new(-0.25, 0.99, -0.25), Vec3::new(0.5, 0.0, 0.0), Vec3::new(0.0, 0.0, 0.5)),
            light,
            Some(Rgb::new(17.0, 12.0, 4.0)),
        ),
        shape(Shape::Sphere(Sphere { center: Vec3::new(-0.45, -0.6, -0.3), radius: 0.4 }), white, None),
        shape(Shape::Sphere(Sphere { center: Vec3::new(0.45, -0.6, 0.3), radius: 0.4 }), white, None),
    ];
    SceneDesc {
        shapes,
        bsdfs,
        groups: Vec::new(),
        instances: Vec::new(),
        emitters: Vec::new(),
        camera: camera(Vec3::new(0.0, 0.0, 3.9), Vec3::ZERO, 39.3, width, height, spp),
        integrator: FiveTermDesc::default().into(),
        with_uv: false,
    }
}

/// The furnace: a closed sphere of radius 1, inward normals, diffuse albedo `albedo`, emitting `emission`,
/// with the camera at its centre. The radiance is `emission / (1 - albedo)` everywhere.
pub fn furnace(albedo: f32, emission: f32, width: u32, height: u32) -> SceneDesc {
    let mut s = shape(Shape::Sphere(Sphere { center: Vec3::ZERO, radius: 1.0 }), 0, Some(Rgb::splat(emission)));
    s.flip_normals = true;
    SceneDesc {
        shapes: vec![s],
        groups: Vec::new(),
        instances: Vec::new(),
        bsdfs: vec![diffuse(Rgb::splat(albedo))],
        emitters: Vec::new(),
        camera: camera(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0), 90.0, width, height, 16),
        integrator: FiveTermDesc::default().into(),
        with_uv: false,
    }
}

/// A glass sphere (radius 0.5, index 1.5) resting on a 6 x 6 diffuse floor at `y = 0`, lit from the side
/// by a square area light facing it, so the caustic falls beside the sphere where the camera sees it.
/// Shape 0 is the floor, 1 the sphere, 2 the light.
pub fn glass_sphere_caustic(width: u32, height: u32, spp: u32) -> SceneDesc {
    let bsdfs =
        vec![diffuse(Rgb::splat(0.8)), Arc::new(Dielectric::new(1.5, 1.0, Rgb::ONE, Rgb::ONE)), diffuse(Rgb::ZERO)];
    // The light faces the sphere's centre along (0.8, -0.6, 0).
    let (centre, axis) = (Vec3::new(-1.6, 1.7, 0.0), Vec3::new(0.8, -0.6, 0.0));
    let (eu, ev) = (Vec3::new(0.6, 0.8, 0.0) * 0.6, Vec3::new(0.0, 0.0, 0.6));
    debug_assert!(eu.cross(ev).dot(axis) > 0.0);
    let shapes = vec![
        shape(quad(Vec3::new(-3.0, 0.0, 3.0), Vec3::new(6.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -6.0)), 0, None),
        shape(Shape::Sphere(Sphere { center: Vec3::new(0.0, 0.5, 0.0), radius: 0.5 }), 1, None),
        shape(quad(centre - 0.5 * (eu + ev), eu, ev), 2, Some(Rgb::splat(10.0))),
    ];
    SceneDesc {
        shapes,
        bsdfs,
        groups: Vec::new(),
        instances: Vec::new(),
        emitters: Vec::new(),
        camera: camera(Vec3::new(0.4, 2.6, 2.4), Vec3::new(0.4, 0.0, 0.0), 32.0, width, height, spp),
        integrator: FiveTermDesc::default().into(),
        with_uv: false,
    }
}

/// A point light of intensity `intensity` at height `h` above the diffuse plane `z = 0` (a `2 size` square
/// centred on the origin, normal +z), and nothing else.
pub fn point_over_plane(h: f32, intensity: Rgb, size: f32) -> SceneDesc {
    let s = size;
    SceneDesc {
        shapes: vec![shape(
            quad(Vec3::new(-s, -s, 0.0), Vec3::new(2.0 * s, 0.0, 0.0), Vec3::new(0.0, 2.0 * s, 0.0)),
            0,
            None,
        )],
        groups: Vec::new(),
        instances: Vec::new(),
        bsdfs: vec![diffuse(Rgb::splat(0.5))],
        emitters: vec![EmitterDesc::new(PointLight { position: Vec3::new(0.0, 0.0, h), intensity })],
        camera: camera(Vec3::new(0.0, -2.0, 2.0), Vec3::ZERO, 60.0, 8, 8, 1),
        integrator: FiveTermDesc::default().into(),
        with_uv: false,
    }
}
