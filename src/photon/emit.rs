//! Photon emission aimed at the caustic casters: the cones subtended by the casters' bounding spheres as
//! seen from the point on the light (Jensen 1996, "Global Illumination using Photon Maps", section 3.1,
//! with cones in place of his projection maps).
//!
//! Every direction whose first hit is a caster lies in that caster's cone, so directions outside all cones
//! can never start a caustic path and are not sampled. Cone `j` is chosen with probability `Omega_j /
//! sum Omega` and sampled uniformly; the mixture pdf of a direction is then `(cones holding it) / sum
//! Omega`, which divides the photon's flux.

use crate::bsdf::Lobes;
use crate::color::Rgb;
use crate::geometry::{offset_origin, Frame, Geometry, PlacedShape, Ray, Shape, Sphere};
use crate::light::{Aim, AreaSampler, Directional, EmissionSample, Light, LightPoint};
use crate::sampler::SampleStream;
use crate::sampling::square_to_uniform_sphere;
use crate::scene::render_scene::RenderScene;
use glam::{Vec2, Vec3};
use std::f32::consts::TAU;

/// With more casters than this, one sphere bounding them all is aimed at instead.
const MAX_CONES: usize = 16;

/// Relative enlargement of the bounding spheres, so rounding never loses a grazing hit.
const SPHERE_MARGIN: f32 = 1e-3;

/// Random-stream domain of the reachability test.
const DOMAIN_REACH: u64 = 0x7eac_4ab1e;

/// The bounding spheres photons are aimed at.
#[derive(Clone, Debug, Default)]
pub struct Casters {
    /// The caster shapes (a group's shape once per instance).
    pub shapes: Vec<PlacedShape>,
    spheres: Vec<(Vec3, f32)>,
}

/// The cone of directions from a point towards one bounding sphere.
#[derive(Clone, Copy, Debug)]
struct Cone {
    axis: Vec3,
    cos_max: f32,
    /// `1 - cos_max`, computed without cancellation.
    one_minus_cos: f32,
}

impl Cone {
    fn solid_angle(&self) -> f32 {
        TAU * self.one_minus_cos
    }

    fn contains(&self, d: Vec3) -> bool {
        self.cos_max <= -1.0 || d.dot(self.axis) >= self.cos_max
    }

    /// A uniform direction in the cone (pbrt-v4 `SampleUniformCone`, with `1 - cos` kept exact).
    fn sample(&self, u: Vec2) -> Vec3 {
        let t = u.x * self.one_minus_cos;
        let z = 1.0 - t;
        let r = (t * (2.0 - t)).max(0.0).sqrt();
        let phi = TAU * u.y;
        Frame::from_normal(self.axis).to_world(Vec3::new(r * phi.cos(), r * phi.sin(), z))
    }
}

/// Centre and radius of a sphere holding the placed shape `p`, in world space.
fn bounding_sphere(geometry: &Geometry, p: PlacedShape) -> (Vec3, f32) {
    let shape = &geometry.shapes[p.shape as usize];
    let (c, r) = match shape {
        Shape::Sphere(s) => (s.center, s.radius),
        _ => {
            let b = shape.bounds();
            (b.center(), 0.5 * b.extent().length())
        }
    };
    geometry.instances.get(p.instance as usize).map_or((c, r), |i| i.sphere_to_world(c, r))
}

impl Casters {
    /// Every placed shape with a specular lobe.
    pub fn all(scene: &RenderScene) -> Self {
        let shapes = (scene.geometry.placed().into_iter())
            .filter(|p| scene.bsdfs[scene.shapes[p.shape as usize].bsdf as usize].lobes().intersects(Lobes::SPECULAR))
            .collect();
        Self::from_shapes(scene, shapes)
    }

    /// The casters `shapes` of `scene`.
    pub fn from_shapes(scene: &RenderScene, shapes: Vec<PlacedShape>) -> Self {
        let mut spheres: Vec<(Vec3, f32)> = shapes.iter().map(|&p| bounding_sphere(&scene.geometry, p)).collect();
        if spheres.len() > MAX_CONES {
            let b = shapes.iter().fold(crate::geometry::Aabb::EMPTY, |b, &p| b.union(scene.geometry.placed_bounds(p)));
            spheres = vec![(b.center(), 0.5 * b.extent().length())];
        }
        spheres.retain(|(c, r)| c.is_finite() && r.is_finite() && *r >= 0.0);
        spheres.iter_mut().for_each(|s| s.1 = s.1 * (1.0 + SPHERE_MARGIN) + f32::MIN_POSITIVE);
        Self { shapes, spheres }
    }

    /// True when there is nothing to aim at.
    pub fn is_empty(&self) -> bool {
        self.spheres.is_empty()
    }

    /// The casters that a light reaches directly: for each caster, up to `tries` rays from points on the
    /// lights (picked by power) to points on the caster's surface; a caster is kept when one of them first
    /// hits it, or when it is the first hit of a ray aimed at another caster.
    ///
    /// A heuristic: a caster visible from the lights only through a gap that all tries miss is dropped
    /// (its caustic would be lost), which needs a visible fraction below about `3 / tries`.
    pub fn reachable(self, scene: &RenderScene, tries: u32, seed: u64) -> Self {
        let mut reached = vec![false; self.shapes.len()];
        let index: std::collections::HashMap<PlacedShape, usize> =
            self.shapes.iter().enumerate().map(|(k, &p)| (p, k)).collect();
        for (ci, &c) in self.shapes.iter().enumerate() {
            let shape = &scene.geometry.shapes[c.shape as usize];
            let sampler = AreaSampler::new(shape);
            let instance = scene.geometry.instances.get(c.instance as usize);
            // Shapes outside groups keep the stream of their shape index.
            let stream =
                if instance.is_some() { (c.instance as u64 + 1) << 32 | c.shape as u64 } else { c.shape as u64 };
            for t in 0..tries {
                if reached[ci] {
                    break;
                }
                let mut rng = SampleStream::for_domain(seed, DOMAIN_REACH, stream, t as u64);
                let Some((li, _, u_pick)) = scene.lights.pick(rng.next_1d()) else { return Self::default() };
                let q = |rng: &mut SampleStream| {
                    let q = sampler.sample(shape, rng.next_1d(), rng.next_2d()).p;
                    instance.map_or(q, |i| i.to_world.transform_point3(q))
                };
                let (o, d) = match scene.lights.get(li).aim(&scene.geometry, u_pick, rng.next_2d()) {
                    Aim::FromPoint { point, horizon } => {
                        let d = q(&mut rng) - point.p;
                        match horizon {
                            Some(n) if n.dot(d) <= 0.0 => continue,
                            Some(n) => (offset_origin(point.p, point.p_err, n, d), d),
                            None => (point.p, d),
                        }
                    }
                    Aim::FromSphere { sphere, .. } => {
                        let n = square_to_uniform_sphere(rng.next_2d());
                        let (p, p_err) = sphere.point(n);
                        let d = q(&mut rng) - p;
                        if n.dot(d) <= 0.0 {
                            continue;
                        }
                        (offset_origin(p, p_err, n, d), d)
                    }
                    Aim::Parallel { beam, .. } => (beam.upstream(q(&mut rng)), beam.direction),
                };
                if let Some(its) = scene.intersect(&Ray::new(o, d), f32::INFINITY) {
                    let hit = PlacedShape { shape: its.hit.shape, instance: its.hit.instance };
                    if let Some(&k) = index.get(&hit) {
                        reached[k] = true;
                    }
                }
            }
        }
        let shapes = self.shapes.into_iter().zip(reached).filter_map(|(c, r)| r.then_some(c)).collect();
        Self::from_shapes(scene, shapes)
    }

    /// The cones seen from `p`; with a normal `n` (area lights), cones wholly below its horizon are left out.
    fn cones(&self, p: Vec3, n: Option<Vec3>, out: &mut Vec<Cone>) {
        out.clear();
        for &(c, r) in &self.spheres {
            let v = c - p;
            let dist2 = v.length_squared();
            if dist2 <= r * r {
                out.push(Cone { axis: Vec3::Z, cos_max: -1.0, one_minus_cos: 2.0 });
                continue;
            }
            let sin2 = r * r / dist2;
            let cos_max = (1.0 - sin2).max(0.0).sqrt();
            let axis = v / dist2.sqrt();
            // Wholly below the horizon: the angle to the normal is at least 90 degrees plus the half-angle.
            if n.is_some_and(|n| axis.dot(n) <= -sin2.sqrt()) {
                continue;
            }
            out.push(Cone { axis, cos_max, one_minus_cos: sin2 / (1.0 + cos_max) });
        }
    }

    /// An emission from `light` aimed at the casters: a uniform point on the light, then a direction from
    /// the cone mixture. `None` when no cone is above the light's horizon there (no direction could start
    /// a caustic path, so the photon is emitted and wasted).
    ///
    /// Draws the point, cone and direction from `rng` in that order.
    pub fn sample_emission(
        &self,
        scene: &RenderScene,
        light: &dyn Light,
        u_pick: f32,
        rng: &mut SampleStream,
        scratch: &mut ConeScratch,
    ) -> Option<EmissionSample> {
        let ConeScratch { cones: scratch, caps } = scratch;
        let (u_pos, u_cone, u_dir) = (rng.next_2d(), rng.next_1d(), rng.next_2d());
        let (point, n) = match light.aim(&scene.geometry, u_pick, u_pos) {
            Aim::FromPoint { point, horizon } => (point, horizon),
            Aim::FromSphere { sphere, radiance } => {
                let point = self.sphere_point(&sphere, radiance, u_pick, u_pos, caps)?;
                (point, Some(point.n))
            }
            Aim::Parallel { beam, pdf_dir } => {
                let es = self.sample_distant(&beam, u_cone, u_dir)?;
                return Some(EmissionSample { pdf_dir: es.pdf_dir * pdf_dir, ..es });
            }
        };
        self.cones(point.p, n, scratch);
        let total: f32 = scratch.iter().map(Cone::solid_angle).sum();
        if total.is_nan() || total <= 0.0 {
            return None;
        }
        let mut target = u_cone * total;
        let chosen = scratch
            .iter()
            .position(|c| {
                target -= c.solid_angle();
                target < 0.0
            })
            .unwrap_or(scratch.len() - 1);
        let d = scratch[chosen].sample(u_dir);
        let holding = 1 + scratch.iter().enumerate().filter(|&(j, c)| j != chosen && c.contains(d)).count();
        let pdf_dir = holding as f32 / total;
        Some(EmissionSample { point, d, pdf_dir, emitted: light.emitted_toward(&point, d) })
    }
}

/// The points of a sphere light from which one caster's bounding sphere `(c, r)` rises above the horizon:
/// `n . (c - x) > -r` at `x = C + R n` is `n . (c - C) > R - r`, a cone of normals about the caster's
/// direction, whose normals are drawn as a [`Cone`]'s directions.
#[derive(Clone, Copy, Debug)]
struct Cap {
    normals: Cone,
    /// Its share of the points: the caster's solid angle seen from the light's centre.
    weight: f32,
}

impl Casters {
    /// The caps of `sphere` that see a caster, with their weights (see [`Cap`]).
    fn caps(&self, sphere: &Sphere, out: &mut Vec<Cap>) {
        out.clear();
        for &(c, r) in &self.spheres {
            let v = c - sphere.center;
            let dist = v.length();
            let cos_min = if dist > 0.0 { (sphere.radius - r) / dist } else { -1.0 };
            if !(cos_min < 1.0) {
                continue;
            }
            let (axis, cos_max) = if cos_min <= -1.0 { (Vec3::Z, -1.0) } else { (v / dist, cos_min) };
            let s = (r * r / (dist * dist)).min(1.0);
            let weight = if dist > r { s / (1.0 + (1.0 - s).sqrt()) } else { 2.0 };
            out.push(Cap { normals: Cone { axis, cos_max, one_minus_cos: 1.0 - cos_max }, weight });
        }
    }

    /// A point of a sphere light from which some caster is above the horizon: a cap chosen by weight with
    /// `u_cap`, a point uniform in it from `u`; its area density is the mixture's, `sum_j w_j [x in cap_j] /
    /// (W 2 pi R^2 (1 - cos_j))` over the caps holding it. `None` when no caster can be seen from the light.
    fn sphere_point(
        &self,
        sphere: &Sphere,
        radiance: Rgb,
        u_cap: f32,
        u: Vec2,
        caps: &mut Vec<Cap>,
    ) -> Option<LightPoint> {
        self.caps(sphere, caps);
        let total: f32 = caps.iter().map(|c| c.weight).sum();
        if !(total > 0.0) || !total.is_finite() {
            return None;
        }
        let mut target = u_cap * total;
        let chosen = caps
            .iter()
            .position(|c| {
                target -= c.weight;
                target < 0.0
            })
            .unwrap_or(caps.len() - 1);
        let n = caps[chosen].normals.sample(u).normalize();
        let area = TAU * sphere.radius * sphere.radius;
        let pdf_area: f32 = caps
            .iter()
            .filter(|c| c.normals.contains(n))
            .map(|c| c.weight / (total * area * c.normals.one_minus_cos))
            .sum();
        let (p, p_err) = sphere.point(n);
        Some(LightPoint { p, p_err, n, on_surface: true, emission: radiance, pdf_area })
    }

    /// An emission from a distant light aimed at the casters: a point of its plane drawn from the mixture of
    /// the casters' bounding spheres projected onto it (density: the number of disks holding the point over
    /// their total area), travelling along the light.
    fn sample_distant(&self, l: &Directional, u_disk: f32, u: Vec2) -> Option<EmissionSample> {
        let frame = Frame::from_normal(l.direction);
        let plane = l.centre - l.direction * l.radius;
        let disc = |&(c, r): &(Vec3, f32)| {
            let local = frame.to_local(c - plane);
            (Vec2::new(local.x, local.y), r)
        };
        let area = |r: f32| std::f32::consts::PI * r * r;
        let total: f32 = self.spheres.iter().map(|s| area(s.1)).sum();
        if !(total > 0.0) {
            return None;
        }
        let mut target = u_disk * total;
        let chosen = self
            .spheres
            .iter()
            .position(|s| {
                target -= area(s.1);
                target < 0.0
            })
            .unwrap_or(self.spheres.len() - 1);
        let (c, r) = disc(&self.spheres[chosen]);
        let offset = c + r * crate::sampling::square_to_disk(u);
        let holding =
            self.spheres.iter().map(disc).filter(|(c, r)| (offset - *c).length_squared() <= r * r).count().max(1);
        let point = LightPoint { pdf_area: holding as f32 / total, ..l.disk_point(l.plane_point(offset)) };
        Some(EmissionSample { point, d: l.direction, pdf_dir: 1.0, emitted: l.irradiance })
    }
}

/// Scratch space for [`Casters::sample_emission`], reused between photons.
#[derive(Clone, Debug, Default)]
pub struct ConeScratch {
    cones: Vec<Cone>,
    caps: Vec<Cap>,
}
