//! Spherical rectangle (Urena et al. 2013) and spherical triangle (Arvo 1995) sampling and the receiver-cosine
//! bilinear warp (pbrt-v4): solid angles against double-precision references, chi-square of the samples
//! against their pdf in the shape's own cells (each cell's probability its exact `f64` solid angle over the
//! whole), inversion, the warp alone and composed, mutants the family must reject, the `f32` accuracy of the
//! maps across solid angles, and the variance of the irradiance estimator by area, spherical and warped
//! spherical sampling.
//!
//! Chi-square family: [`N_TESTS`] tests, family-wise false-rejection rate [`ALPHA`], each at Sidak's level.

mod common;

use caustic::light::{
    in_spherical_range, invert_spherical_triangle_sample, sample_spherical_triangle,
    sample_spherical_triangle_unbounded, spherical_triangle_area, spherical_triangle_corners, triangle_solid_angle,
    SphericalRect,
};
use caustic::sampling::{bilinear_pdf, cosine_warp_weights, invert_bilinear, sample_bilinear};
use common::chi2::{chi2_sf, pearson, seeds, sidak};
use glam::{DVec3, Vec2, Vec3};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// Chi-square tests a correct implementation runs: 4 kinds x [`CASES`] cases x [`SEEDS`] seeds for the
/// rectangle, the same for the triangle and for the warped rectangle, the same for the warped triangle,
/// and [`CASES`] x [`SEEDS`] for the bilinear warp alone.
const N_TESTS: usize = 4 * 4 * CASES * SEEDS + CASES * SEEDS;
/// Family-wise false-rejection rate of the chi-square tests.
const ALPHA: f64 = 1e-3;
/// Random cases per kind of receiver.
const CASES: usize = 5;
/// Seeds (independent sample streams) per case.
const SEEDS: usize = 3;
/// Samples per chi-square test.
const SAMPLES: usize = 200_000;
/// Cells per side of the rectangle's grid, and subdivision depth of the triangle (`4^TRI_LEVEL` cells).
const GRID: usize = 16;
const TRI_LEVEL: u32 = 4;

/// Where the receiver sits relative to the shape.
#[derive(Clone, Copy, Debug)]
enum Kind {
    /// Within half the shape's size, above it.
    Near,
    /// Five to thirty sizes away.
    Far,
    /// One to five degrees above the shape's plane.
    Grazing,
    /// Off to the side, 10 to 40 degrees up.
    Oblique,
}

const KINDS: [Kind; 4] = [Kind::Near, Kind::Far, Kind::Grazing, Kind::Oblique];

fn rng(seed: u64) -> Pcg64 {
    Pcg64::seed_from_u64(seed)
}

fn unit(r: &mut Pcg64) -> Vec3 {
    loop {
        let v = Vec3::new(r.random_range(-1.0..1.0), r.random_range(-1.0..1.0), r.random_range(-1.0..1.0));
        if (0.01..1.0).contains(&v.length_squared()) {
            return v.normalize();
        }
    }
}

/// A random rectangle (origin, edge_u, edge_v) of sides 0.5 to 2 and a receiver of `kind` with a normal.
fn rect_case(r: &mut Pcg64, kind: Kind) -> (Vec3, Vec3, Vec3, Vec3, Vec3) {
    let (a, t) = (unit(r), unit(r));
    let b = a.cross(t).normalize();
    let (w, h) = (r.random_range(0.5..2.0f32), r.random_range(0.5..2.0f32));
    let origin = Vec3::new(r.random_range(-3.0..3.0), r.random_range(-3.0..3.0), r.random_range(-3.0..3.0));
    let (eu, ev) = (w * a, h * b);
    let centre = origin + 0.5 * (eu + ev);
    let p = receiver(r, kind, centre, a, b, a.cross(b), w.max(h));
    (p, origin, eu, ev, receiver_normal(r, p, centre))
}

/// A random triangle of sides about 0.5 to 2 and a receiver of `kind` with a normal.
fn tri_case(r: &mut Pcg64, kind: Kind) -> ([Vec3; 3], Vec3, Vec3) {
    let (a, t) = (unit(r), unit(r));
    let b = a.cross(t).normalize();
    let origin = Vec3::new(r.random_range(-3.0..3.0), r.random_range(-3.0..3.0), r.random_range(-3.0..3.0));
    let corner = |r: &mut Pcg64| origin + r.random_range(-1.0..1.0f32) * a + r.random_range(-1.0..1.0f32) * b;
    let tri = loop {
        let tri = [corner(r), corner(r), corner(r)];
        let area = 0.5 * (tri[1] - tri[0]).cross(tri[2] - tri[0]).length();
        let longest = (tri[1] - tri[0]).length().max((tri[2] - tri[1]).length()).max((tri[0] - tri[2]).length());
        if area > 0.1 * longest * longest {
            break tri;
        }
    };
    let centre = (tri[0] + tri[1] + tri[2]) / 3.0;
    let size = (tri[1] - tri[0]).length().max((tri[2] - tri[0]).length());
    let p = receiver(r, kind, centre, a, b, a.cross(b), size);
    (tri, p, receiver_normal(r, p, centre))
}

fn receiver(r: &mut Pcg64, kind: Kind, centre: Vec3, a: Vec3, b: Vec3, n: Vec3, size: f32) -> Vec3 {
    let side = if r.random::<bool>() { 1.0 } else { -1.0 };
    let phi = r.random_range(0.0..std::f32::consts::TAU);
    let across = phi.cos() * a + phi.sin() * b;
    let (dist, elev_deg, offset) = match kind {
        Kind::Near => (r.random_range(0.05..0.5) * size, r.random_range(20.0..90.0f32), 0.0),
        Kind::Far => (r.random_range(5.0..30.0) * size, r.random_range(10.0..90.0f32), 0.0),
        Kind::Grazing => (r.random_range(0.7..3.0) * size, r.random_range(1.0..5.0f32), 0.0),
        Kind::Oblique => (r.random_range(0.5..3.0) * size, r.random_range(10.0..40.0f32), size),
    };
    let e = elev_deg.to_radians();
    centre + offset * across + dist * (e.cos() * across + e.sin() * side * n)
}

/// A receiver normal within 60 degrees of the direction to the shape.
fn receiver_normal(r: &mut Pcg64, p: Vec3, centre: Vec3) -> Vec3 {
    let to = (centre - p).normalize();
    loop {
        let n = unit(r);
        if n.dot(to) > 0.5 {
            return n;
        }
    }
}

fn d(v: Vec3) -> DVec3 {
    v.as_dvec3()
}

/// Solid angle of the triangle `a b c` seen from `p`, in `f64` (Van Oosterom and Strackee, unit vectors).
fn tri_omega64(a: DVec3, b: DVec3, c: DVec3, p: DVec3) -> f64 {
    let (a, b, c) = ((a - p).normalize(), (b - p).normalize(), (c - p).normalize());
    (2.0 * a.dot(b.cross(c)).atan2(1.0 + a.dot(b) + a.dot(c) + b.dot(c))).abs()
}

/// Solid angle of the parallelogram `o + s eu + t ev`, `(s, t)` in `[s0, s1] x [t0, t1]`, seen from `p`, in
/// `f64`.
fn rect_omega64(p: DVec3, o: DVec3, eu: DVec3, ev: DVec3, s: (f64, f64), t: (f64, f64)) -> f64 {
    let at = |x: f64, y: f64| o + x * eu + y * ev;
    let (a, b, c, e) = (at(s.0, t.0), at(s.1, t.0), at(s.1, t.1), at(s.0, t.1));
    tri_omega64(a, b, c, p) + tri_omega64(a, c, e, p)
}

/// The rectangle's `(s, t)` of a point on it.
fn rect_st(q: Vec3, o: Vec3, eu: Vec3, ev: Vec3) -> Vec2 {
    let dq = q - o;
    Vec2::new(dq.dot(eu) / eu.length_squared(), dq.dot(ev) / ev.length_squared())
}

/// The cell of a `GRID x GRID` grid over the unit square.
fn grid_cell(st: Vec2) -> usize {
    let i = ((st.x * GRID as f32) as usize).min(GRID - 1);
    let j = ((st.y * GRID as f32) as usize).min(GRID - 1);
    j * GRID + i
}

/// The cell of the midpoint subdivision of depth [`TRI_LEVEL`] holding barycentrics `(b1, b2)`: lower cell
/// `(i, j)` at `j n + i`, upper at `n^2 + j n + i` (indices of neither are never used).
fn tri_cell(b1: f32, b2: f32) -> usize {
    let n = 1usize << TRI_LEVEL;
    let (x, y) = (b1 * n as f32, b2 * n as f32);
    let j = (y as usize).min(n - 1);
    let i = (x as usize).min(n - 1 - j);
    let upper = i + j < n - 1 && (x - i as f32) + (y - j as f32) > 1.0;
    tri_index(i, j, upper)
}

fn tri_index(i: usize, j: usize, upper: bool) -> usize {
    let n = 1usize << TRI_LEVEL;
    usize::from(upper) * n * n + j * n + i
}

/// The cells of [`tri_cell`] as barycentric `(b1, b2)` corners.
fn tri_cells() -> Vec<(usize, [(f64, f64); 3])> {
    let n = 1usize << TRI_LEVEL;
    let h = 1.0 / n as f64;
    let mut cells = Vec::new();
    for j in 0..n {
        for i in 0..n - j {
            let (x, y) = (i as f64 * h, j as f64 * h);
            cells.push((tri_index(i, j, false), [(x, y), (x + h, y), (x, y + h)]));
            if i + j < n - 1 {
                cells.push((tri_index(i, j, true), [(x + h, y), (x + h, y + h), (x, y + h)]));
            }
        }
    }
    cells
}

/// Cells in [`tri_cell`]'s numbering.
fn tri_n_cells() -> usize {
    2 << (2 * TRI_LEVEL)
}

/// Pearson's p-value of the counts against expected probabilities (scaled to the samples).
fn p_value(hist: &[u64], prob: &[f64], samples: usize) -> f64 {
    let expected: Vec<f64> = prob.iter().map(|p| p * samples as f64).collect();
    match pearson(hist, &expected) {
        Ok((chi2, dof)) => chi2_sf(chi2, dof),
        Err(_) => 0.0,
    }
}

fn uniform(r: &mut Pcg64) -> Vec2 {
    Vec2::new(r.random(), r.random())
}

/// The rectangle's cells' probabilities: `pdf` (per steradian) times the cells' exact solid angles.
fn rect_cell_probs(p: Vec3, o: Vec3, eu: Vec3, ev: Vec3, pdf: f64) -> Vec<f64> {
    let g = GRID as f64;
    (0..GRID * GRID)
        .map(|c| {
            let (i, j) = ((c % GRID) as f64, (c / GRID) as f64);
            pdf * rect_omega64(d(p), d(o), d(eu), d(ev), (i / g, (i + 1.0) / g), (j / g, (j + 1.0) / g))
        })
        .collect()
}

/// The triangle's cells' probabilities: `pdf` times the cells' exact solid angles.
fn tri_cell_probs(tri: [Vec3; 3], p: Vec3, pdf: f64) -> Vec<f64> {
    let [v0, v1, v2] = tri.map(d);
    let at = |(b1, b2): (f64, f64)| v0 + b1 * (v1 - v0) + b2 * (v2 - v0);
    let mut probs = vec![0.0; tri_n_cells()];
    for (k, [a, b, c]) in tri_cells() {
        probs[k] = pdf * tri_omega64(at(a), at(b), at(c), d(p));
    }
    probs
}

/// Counts of `n` rectangle samples per cell.
fn rect_hist(seed: u64, o: Vec3, eu: Vec3, ev: Vec3, mut sample: impl FnMut(Vec2) -> Vec3) -> Vec<u64> {
    let mut r = rng(seed);
    let mut hist = vec![0u64; GRID * GRID];
    for _ in 0..SAMPLES {
        hist[grid_cell(rect_st(sample(uniform(&mut r)), o, eu, ev))] += 1;
    }
    hist
}

/// Counts of triangle samples (barycentrics) per cell.
fn tri_hist(seed: u64, mut sample: impl FnMut(Vec2) -> Vec3) -> Vec<u64> {
    let mut r = rng(seed);
    let mut hist = vec![0u64; tri_n_cells()];
    for _ in 0..SAMPLES {
        let b = sample(uniform(&mut r));
        hist[tri_cell(b.y, b.z)] += 1;
    }
    hist
}

/// Per-test level of the family.
fn level() -> f64 {
    sidak(ALPHA, N_TESTS)
}

fn case_seeds(salt: u64) -> Vec<u64> {
    seeds(0x5eed_0035 ^ salt, SEEDS)
}

#[path = "light_spherical/cases.rs"]
mod cases;
#[path = "light_spherical/precision.rs"]
mod precision;
#[path = "light_spherical/variance.rs"]
mod variance;
