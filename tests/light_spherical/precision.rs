//! The `f32` accuracy of the maps across solid angles: for each, the error of the solid angle and the largest
//! `|u64 - u|` where `u64` is the double-precision inverse of the `f32` sample of `u` (the error of the map's
//! cumulative distribution: a cell of width `c` in `u` has its probability off by at most `2 err / c` of its
//! share). Inside `[MIN_SPHERICAL_SOLID_ANGLE, MAX_SPHERICAL_SOLID_ANGLE]` both must stay small.

use super::*;
use caustic::light::{MAX_SPHERICAL_SOLID_ANGLE, MIN_SPHERICAL_SOLID_ANGLE};

/// The double-precision inverse of the rectangle map: the solid-angle share left of `q` and the share of
/// `h` below it on its line.
fn rect_invert64(p: DVec3, o: DVec3, eu: DVec3, ev: DVec3, q: DVec3) -> (f64, f64) {
    let (x, y) = (eu.normalize(), ev.normalize());
    let z = x.cross(y);
    let (s, t) = ((q - o).dot(eu) / eu.length_squared(), (q - o).dot(ev) / ev.length_squared());
    let u0 = rect_omega64(p, o, eu, ev, (0.0, s), (0.0, 1.0)) / rect_omega64(p, o, eu, ev, (0.0, 1.0), (0.0, 1.0));
    let dl = o - p;
    let (y0, z0) = (dl.dot(y), dl.dot(z));
    let xu = (q - p).dot(x);
    let ddsq = xu * xu + z0 * z0;
    let h = |yy: f64| yy / (ddsq + yy * yy).sqrt();
    let (h0, h1) = (h(y0), h(y0 + ev.length()));
    (u0, (h(y0 + t * ev.length()) - h0) / (h1 - h0))
}

/// The double-precision inverse of Arvo's map for the direction towards `q`.
fn tri_invert64(tri: [DVec3; 3], p: DVec3, q: DVec3) -> (f64, f64) {
    let [v0, v1, v2] = tri;
    let (b, w) = ((v1 - p).normalize(), (q - p).normalize());
    let m = b.cross(w);
    let t = ((p - v0).dot(m) / (v2 - v0).dot(m)).clamp(0.0, 1.0);
    let c = v0 + t * (v2 - v0);
    let u0 = tri_omega64(v0, v1, c, p) / tri_omega64(v0, v1, v2, p);
    let cp = (c - p).normalize();
    (u0, (w - b).length_squared() / (cp - b).length_squared())
}

/// Largest map error of the `f32` sampler over a grid of `u` strictly inside the square.
fn map_error(sample64: impl Fn(Vec2) -> Option<(f64, f64)>) -> f64 {
    let mut worst = 0.0f64;
    for i in 0..32 {
        for j in 0..32 {
            let u = Vec2::new((i as f32 + 0.5) / 32.0, (j as f32 + 0.5) / 32.0);
            let Some((a, b)) = sample64(u) else { return f64::INFINITY };
            worst = worst.max((a - u.x as f64).abs()).max((b - u.y as f64).abs());
        }
    }
    worst
}

/// Rectangle errors `(omega64, solid-angle relative error, map error)` for a receiver at `p`.
fn rect_errors(p: Vec3, o: Vec3, eu: Vec3, ev: Vec3) -> Option<(f64, f64, f64)> {
    let rect = SphericalRect::unbounded(p, o, eu, ev)?;
    let omega = rect_omega64(d(p), d(o), d(eu), d(ev), (0.0, 1.0), (0.0, 1.0));
    let err = map_error(|u| Some(rect_invert64(d(p), d(o), d(eu), d(ev), d(rect.sample(u)))));
    Some((omega, (rect.solid_angle() as f64 - omega).abs() / omega, err))
}

/// Triangle errors `(omega64, solid-angle relative error, map error)`.
fn tri_errors(tri: [Vec3; 3], p: Vec3) -> Option<(f64, f64, f64)> {
    let omega = tri_omega64(d(tri[0]), d(tri[1]), d(tri[2]), d(p));
    let err = map_error(|u| {
        let b = sample_spherical_triangle_unbounded(tri, p, u)?;
        let q = b.x as f64 * d(tri[0]) + b.y as f64 * d(tri[1]) + b.z as f64 * d(tri[2]);
        Some(tri_invert64(tri.map(d), d(p), q))
    });
    Some((omega, (triangle_solid_angle(tri, p) as f64 - omega).abs() / omega, err))
}

#[test]
fn accuracy_across_solid_angles() {
    // A unit square and a right triangle, seen head-on from above their centre and obliquely from beside them,
    // at distances spanning solid angles from 1e-8 sr to nearly 2 pi.
    let (o, eu, ev) = (Vec3::new(-0.5, -0.5, 0.0), Vec3::X, Vec3::Y);
    let tri = [Vec3::new(-0.5, -0.5, 0.0), Vec3::new(0.5, -0.5, 0.0), Vec3::new(-0.5, 0.5, 0.0)];
    let mut table: Vec<(&str, f64, f64, f64)> = Vec::new();
    for e in -12..=16 {
        let dist = 10f32.powf(e as f32 / 4.0);
        for (view, dir) in [("head-on", Vec3::Z), ("oblique", Vec3::new(0.8, 0.3, 0.52).normalize())] {
            let p = Vec3::new(0.0, 0.0, 0.0) + dist * dir;
            if let Some((om, es, em)) = rect_errors(p, o, eu, ev) {
                table.push((if view == "head-on" { "rect head-on" } else { "rect oblique" }, om, es, em));
            }
            let pt = Vec3::new(-1.0 / 6.0, -1.0 / 6.0, 0.0) + dist * dir;
            if let Some((om, es, em)) = tri_errors(tri, pt) {
                table.push((if view == "head-on" { "tri head-on" } else { "tri oblique" }, om, es, em));
            }
        }
    }
    println!("{:<14} {:>11} {:>12} {:>12} {:>14}", "case", "omega (sr)", "omega err", "map err", "32-cell pdf err");
    for (name, om, es, em) in &table {
        println!("{name:<14} {om:>11.3e} {es:>12.2e} {em:>12.2e} {:>14.2e}", 64.0 * em);
    }
    for (name, om, es, em) in &table {
        if (MIN_SPHERICAL_SOLID_ANGLE as f64..=MAX_SPHERICAL_SOLID_ANGLE as f64).contains(om) {
            assert!(*es < 1e-5, "{name} at {om:.3e} sr: solid angle off by {es:.2e}");
            assert!(*em < 5e-4, "{name} at {om:.3e} sr: map off by {em:.2e}");
        }
    }
}
