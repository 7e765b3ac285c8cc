//! Cross-check of the accelerators on seeded random rays: the octree against brute force (and against
//! Embree in a build with Embree, where a scene Embree refuses fails the test) on the real meshes, on a
//! sphere-and-quad scene and on an instanced scene; and every backend on the instanced scene against the
//! same backend on its flattened twin.
//!
//! Run with `cargo test --test accel_crosscheck -- --nocapture` to see the disagreement rates.

mod common;

use caustic::accel::{build, Accel, Backend};
use caustic::geometry::{Geometry, Hit, Ray, NO_INSTANCE};
use common::instancing::{flattened, instanced};
use common::{compare_closest, compare_occluded, near_edge, Verdict, T_TOL};
use rand::Rng;
use rayon::prelude::*;

/// Highest tolerated rate of disagreements (excused edge rays aside).
const MAX_RATE: f64 = 1e-5;
/// Rays per ray kind (incoherent, camera, surface) checked against brute force, per scene.
const SUZANNE: usize = 110_000;
const BUNNY: usize = 70_000;
const SPHERES: usize = 150_000;
/// Brute force is O(n) per ray on the 202k-triangle dragon, so it sees a subset.
const DRAGON_BRUTE: usize = 4_000;
/// Rays per kind on the dragon against Embree.
const DRAGON_EMBREE: usize = 100_000;
/// Rays per kind on the instanced scene against brute force (which tests about 3,900 primitives per ray),
/// and against Embree.
const INSTANCES: usize = 40_000;
const INSTANCES_EMBREE: usize = 120_000;
/// Rays of the instanced scene against its flattened twin, per backend.
const TWIN: usize = 60_000;
const _: () = assert!(3 * (SUZANNE + BUNNY + SPHERES + DRAGON_BRUTE) >= 1_000_000);

/// Embree over `g`; a build error fails the test (a scene Embree refuses is a bug, not a reason to skip).
#[cfg(embree)]
fn embree(g: &Geometry) -> Box<dyn Accel> {
    build(Backend::Embree, g).unwrap_or_else(|e| panic!("Embree did not build the scene: {e}"))
}

#[derive(Default)]
struct Tally {
    counts: [[u64; 3]; 2],
    examples: Vec<String>,
}

impl Tally {
    fn add(mut self, kind: usize, v: Verdict, what: impl FnOnce() -> String) -> Self {
        self.counts[kind][v as usize] += 1;
        if v == Verdict::Disagree && self.examples.len() < 5 {
            self.examples.push(what());
        }
        self
    }

    fn merge(mut self, o: Tally) -> Self {
        for k in 0..2 {
            for v in 0..3 {
                self.counts[k][v] += o.counts[k][v];
            }
        }
        self.examples.extend(o.examples);
        self.examples.truncate(5);
        self
    }
}

/// Compares `a` and `b` on closest hits and on occlusion up to a random distance; returns the worst rate.
///
/// Brute force's occlusion answer is read off its closest hit (the same primitive tests, so the same
/// answer), which halves the cost of the O(n) reference.
fn check(case: &str, g: &Geometry, rays: &[Ray], a: &dyn Accel, b: &dyn Accel, seed: u64) -> f64 {
    let b_is_brute = b.name() == "brute";
    let diag = g.bounds().extent().length();
    let mut r = common::rng(seed);
    let t_occ: Vec<f32> = rays.iter().map(|_| r.random_range(0.0..1.5) * diag).collect();
    let t = rays
        .par_iter()
        .zip(&t_occ)
        .fold(Tally::default, |t, (ray, &tm)| {
            let (ha, hb) = (a.intersect(ray, f32::INFINITY), b.intersect(ray, f32::INFINITY));
            let t = t.add(0, compare_closest(g, ray, f32::INFINITY, ha, hb), || {
                format!("closest {ray:?}: {ha:?} vs {hb:?}")
            });
            let ob = if b_is_brute { hb.is_some_and(|h| h.t < tm) } else { b.occluded(ray, tm) };
            let v = compare_occluded(g, ray, tm, (a, a.occluded(ray, tm)), (b, ob));
            t.add(1, v, || format!("occluded {ray:?} t_max {tm}"))
        })
        .reduce(Tally::default, Tally::merge);
    let mut worst = 0.0f64;
    for (k, label) in ["closest", "occluded"].iter().enumerate() {
        let [agree, excused, bad] = t.counts[k];
        let rate = bad as f64 / rays.len().max(1) as f64;
        worst = worst.max(rate);
        println!(
            "{case:34} {label:8} {} vs {}: {:>7} rays, {agree} agree, {excused} edge-excused, {bad} disagree, rate {rate:.2e}",
            a.name(),
            b.name(),
            rays.len()
        );
    }
    for e in &t.examples {
        println!("    {e}");
    }
    worst
}

/// The three ray kinds over `g`, `n` each, checked between the octree and `reference`.
fn check_scene(name: &str, g: &Geometry, n: usize, reference: &dyn Accel, seed: u64) {
    let octree = build(Backend::Octree, g).expect("the octree always builds");
    let b = g.bounds();
    let kinds = [
        ("incoherent", common::incoherent_rays(&b, n, seed)),
        ("camera", common::camera_rays(&b, n, seed + 1)),
        ("surface", common::surface_rays(g, octree.as_ref(), &b, n, seed + 2)),
    ];
    let mut failures = Vec::new();
    for (i, (kind, rays)) in kinds.iter().enumerate() {
        let case = format!("{name}/{kind}");
        let rate = check(&case, g, rays, octree.as_ref(), reference, seed + 10 + i as u64);
        if rate > MAX_RATE {
            failures.push(format!("{case}: {rate:.2e}"));
        }
    }
    assert!(failures.is_empty(), "disagreement above {MAX_RATE}: {failures:?}");
}

/// The octree against brute force on `n` rays per kind, and against Embree (in a build with Embree) on
/// `n_embree`, each half when its reference is among [`common::backends`] (`scripts/test` runs the Embree
/// half on the two Embree builds, the brute-force half on the build without Embree).
fn run(name: &str, g: &Geometry, n: usize, n_embree: usize, seed: u64) {
    let backends = common::backends();
    assert!(backends.contains(&Backend::Brute) || backends.contains(&Backend::Embree), "no half runs on {backends:?}");
    if backends.contains(&Backend::Brute) {
        let brute = build(Backend::Brute, g).expect("brute force always builds");
        check_scene(name, g, n, brute.as_ref(), seed);
    }
    #[cfg(embree)]
    if backends.contains(&Backend::Embree) {
        check_scene(name, g, n_embree, embree(g).as_ref(), seed + 100);
    }
    #[cfg(not(embree))]
    let _ = n_embree;
}

#[test]
fn suzanne() {
    run("suzanne", &common::mesh_geometry("suzanne.obj"), SUZANNE, SUZANNE, 1);
}

#[test]
fn bunny() {
    run("bunny", &common::mesh_geometry("bunny.obj"), BUNNY, BUNNY, 1000);
}

#[test]
fn spheres_and_quads() {
    run("spheres+quads", &common::spheres_and_quads(5), SPHERES, SPHERES, 2000);
}

#[test]
fn dragon() {
    run("dragon", &common::mesh_geometry("dragon.obj"), DRAGON_BRUTE, DRAGON_EMBREE, 3000);
}

/// Mitsuba `cylinder`s as the loader tessellates them (open tubes, tilted, thin and wide) beside spheres, a
/// disk, a cube and a mirrored rectangle, each with Mitsuba's parameterisation (texture coordinates and
/// `dp_du` are compared too); brute force is O(n) per ray on their 300k triangles, so it sees a subset.
#[test]
fn cylinders() {
    let xml = r#"<scene version="3.0.0"><sensor type="perspective"/>
        <shape type="cylinder"/>
        <shape type="cylinder"><point name="p0" value="-1, -1, 0.5"/><point name="p1" value="1, 2, -0.5"/><float name="radius" value="0.3"/></shape>
        <shape type="cylinder"><point name="p0" value="0.5, 0, 2"/><point name="p1" value="0.5, 0.05, -2"/><float name="radius" value="0.02"/></shape>
        <shape type="cylinder"><transform name="to_world"><scale x="2" y="0.5"/><rotate x="1" angle="40"/></transform></shape>
        <shape type="sphere"><point name="center" value="0, 0, 0.5"/><float name="radius" value="0.4"/></shape>
    </scene>"#;
    run("cylinders", &with_uv_maps(xml), 1_000, 60_000, 4000);
}

/// The shapes of a scene file with each one's Mitsuba parameterisation, so that the backends are compared
/// on texture coordinates and `dp_du` too.
fn with_uv_maps(xml: &str) -> Geometry {
    let desc = caustic::loader::load_scene_str(xml, std::path::Path::new("shapes.xml"), &[]).expect("scene loads");
    let uv_maps = desc.shapes.iter().map(|s| s.uv).collect();
    Geometry { uv_maps, ..Geometry::new(desc.shapes.into_iter().map(|s| s.shape).collect()) }
}

/// Every parameterisation: rotated and mirrored spheres, a disk (a fan here), a cube (four vertices a
/// face), a short cylinder, a mirrored rectangle and a mesh file with texture coordinates.
#[test]
fn parameterised_shapes() {
    let xml = r#"<scene version="3.0.0"><sensor type="perspective"/>
        <shape type="sphere"><transform name="to_world"><scale value="0.6"/><rotate x="1" y="2" angle="50"/><translate x="-1.5" y="1"/></transform></shape>
        <shape type="sphere"><transform name="to_world"><scale x="-0.5" y="0.5" z="0.5"/><translate x="0.2" y="-0.3" z="0.4"/></transform></shape>
        <shape type="disk"><transform name="to_world"><rotate y="1" angle="70"/><translate x="1.5" y="-1"/></transform></shape>
        <shape type="cube"><transform name="to_world"><scale x="0.3" y="0.2" z="0.4"/><rotate z="1" angle="20"/><translate x="-1.5" y="-1.2"/></transform></shape>
        <shape type="cylinder"><point name="p0" value="1, 1, -0.5"/><point name="p1" value="1.5, 1.5, 0.5"/><float name="radius" value="0.4"/></shape>
        <shape type="rectangle"><transform name="to_world"><scale x="-0.5" y="0.8"/><rotate x="1" angle="30"/><translate y="1.6"/></transform></shape>
        <shape type="ply"><string name="filename" value="tests/scenes/include/meshes/icosphere_ascii.ply"/><transform name="to_world"><scale value="0.4"/><translate x="0.3" y="-1.5"/></transform></shape>
    </scene>"#;
    let xml = xml.replace("tests/", &format!("{}/tests/", env!("CARGO_MANIFEST_DIR")));
    run("parameterised shapes", &with_uv_maps(&xml), 40_000, 60_000, 5000);
}

#[test]
fn instances() {
    let g = instanced(4000, false);
    assert_eq!((g.groups.len(), g.instances.len()), (2, 8));
    run("instances", &g, INSTANCES, INSTANCES_EMBREE, 4000);
}

/// The hit `h` of the instanced `g` as a hit of `flattened(g)`: its placed shape's index there.
fn as_flat(placed: &[caustic::geometry::PlacedShape], h: Hit) -> Hit {
    let p = caustic::geometry::PlacedShape { shape: h.shape, instance: h.instance };
    let k = placed.iter().position(|&q| q == p).expect("a placed shape");
    Hit { shape: k as u32, instance: NO_INSTANCE, ..h }
}

/// On every backend, the instanced scene and its flattened twin (the same shapes mapped into world space
/// one by one) give the same closest hits (t, primitive, surface coordinates), occlusion and surface points
/// (position, and normals parallel; for a mirroring instance the instanced normal is the inverse
/// transpose's, which keeps outward normals outward, where the flattened mesh's winding turns them in;
/// texture coordinates, and `dp_du` on spheres and quads).
#[test]
fn instances_match_their_flattened_twin() {
    let g = instanced(4100, true);
    let flat = flattened(&g);
    let placed = g.placed();
    let mut r = common::rng(4101);
    let rays = common::random_rays(&flat, &mut r, TWIN);
    for backend in common::backends() {
        let a = build(backend, &g).unwrap_or_else(|e| panic!("{backend} on the instanced scene: {e}"));
        let b = build(backend, &flat).unwrap_or_else(|e| panic!("{backend} on the flattened scene: {e}"));
        let (mut bad, mut hits, mut instanced_hits, mut mirrored) = (0, 0, 0, 0);
        for (ray, t_max) in &rays {
            let (ha, hb) = (a.intersect(ray, *t_max), b.intersect(ray, *t_max));
            let fa = ha.map(|h| as_flat(&placed, h));
            let closest = compare_closest(&flat, ray, *t_max, fa, hb);
            if closest == Verdict::Disagree {
                bad += 1;
                println!("{backend} closest {ray:?} t_max {t_max}: {ha:?} ({fa:?}) vs {hb:?}");
            }
            if let (Some(x), Some(y), Some(fx)) = (ha, hb, fa) {
                hits += 1;
                if fx.shape == y.shape && fx.prim == y.prim && closest == Verdict::Agree {
                    let (sa, sb) = (g.surface_point(ray, &x), flat.surface_point(ray, &y));
                    let scale = 1.0 + sa.p.abs().max_element();
                    let ok_p = (sa.p - sb.p).abs().max_element() <= 1e-4 * scale;
                    let ok_n = sa.ng.dot(sb.ng).abs() > 1.0 - 1e-4 && sa.ns.dot(sb.ns).abs() > 1.0 - 1e-3;
                    // Shading normals follow the geometric ones on both sides.
                    let ok_side = sa.ns.dot(sa.ng) >= 0.0 && sb.ns.dot(sb.ng) >= 0.0;
                    let inst = g.instances.get(x.instance as usize);
                    let mirror = inst.is_some_and(|i| i.to_world.matrix3.determinant() < 0.0);
                    let is_sphere = matches!(g.shapes[x.shape as usize], caustic::geometry::Shape::Sphere(_));
                    // Winding normals flip under a mirror; the instance's inverse transpose does not.
                    let ok_orient = is_sphere || (sa.ng.dot(sb.ng) < 0.0) == mirror;
                    // Texture coordinates come from the group's space; so does dp_du, mapped to the world,
                    // except on meshes without texture coordinates (coordinate_system of the group-space
                    // normal there, of the world normal on the copy).
                    let map = flat.uv_maps.get(y.shape as usize).copied().unwrap_or_default();
                    let ok_uv = (common::uv_place(map, sa.uv) - common::uv_place(map, sb.uv)).length() <= 1e-3;
                    let is_mesh = matches!(g.shapes[x.shape as usize], caustic::geometry::Shape::Mesh(_));
                    let tol = 1e-3 * (sa.dpdu.length() + sb.dpdu.length()) + 1e-6 * scale;
                    let ok_dpdu = is_mesh || (sa.dpdu - sb.dpdu).length() <= tol;
                    if !(ok_p && ok_n && ok_side && ok_orient && ok_uv && ok_dpdu) {
                        bad += 1;
                        println!("{backend} surface {ray:?}: {sa:?} vs {sb:?}");
                    }
                    instanced_hits += inst.is_some() as usize;
                    mirrored += mirror as usize;
                }
            }
            let (oa, ob) = (a.occluded(ray, *t_max), b.occluded(ray, *t_max));
            if oa != ob {
                let near = [a.intersect(ray, *t_max).map(|h| as_flat(&placed, h)), b.intersect(ray, *t_max)];
                let excused = near.iter().flatten().any(|h| near_edge(&flat, ray, h) || h.t > *t_max * (1.0 - T_TOL));
                if !excused {
                    bad += 1;
                    println!("{backend} occluded {ray:?} t_max {t_max}: {oa} vs {ob}");
                }
            }
        }
        println!(
            "{backend}: {} rays, {hits} hits, {instanced_hits} in instances ({mirrored} mirrored), {bad} bad",
            rays.len()
        );
        assert!(instanced_hits > rays.len() / 10 && mirrored > 100, "{instanced_hits} instanced, {mirrored} mirrored");
        assert_eq!(bad, 0, "{backend}: instanced and flattened scenes disagree");
    }
}
