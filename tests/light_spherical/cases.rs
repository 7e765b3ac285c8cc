//! Solid angles, chi-square of the samplers, inversion, the bilinear warp and the mutants.

use super::*;

/// A rectangle case whose solid angle is in the spherical range, with its sampler.
fn rect_in_range(r: &mut Pcg64, kind: Kind) -> (SphericalRect, Vec3, Vec3, Vec3, Vec3, Vec3) {
    loop {
        let (p, o, eu, ev, n) = rect_case(r, kind);
        if let Some(rect) = SphericalRect::new(p, o, eu, ev) {
            return (rect, p, o, eu, ev, n);
        }
    }
}

/// A triangle case whose solid angle is in the spherical range.
fn tri_in_range(r: &mut Pcg64, kind: Kind) -> ([Vec3; 3], Vec3, Vec3) {
    loop {
        let (tri, p, n) = tri_case(r, kind);
        if in_spherical_range(triangle_solid_angle(tri, p)) {
            return (tri, p, n);
        }
    }
}

#[test]
fn solid_angles_match_double_precision() {
    let mut worst = (0.0f64, 0.0f64);
    for (k, kind) in KINDS.into_iter().enumerate() {
        let mut r = rng(100 + k as u64);
        for _ in 0..500 {
            let (rect, p, o, eu, ev, _) = rect_in_range(&mut r, kind);
            let exact = rect_omega64(d(p), d(o), d(eu), d(ev), (0.0, 1.0), (0.0, 1.0));
            worst.0 = worst.0.max((rect.solid_angle() as f64 - exact).abs() / exact);
            let (tri, p, _) = tri_in_range(&mut r, kind);
            let exact = tri_omega64(d(tri[0]), d(tri[1]), d(tri[2]), d(p));
            worst.1 = worst.1.max((triangle_solid_angle(tri, p) as f64 - exact).abs() / exact);
            let unit = tri.map(|v| (v - p).normalize());
            let area = spherical_triangle_area(unit[0], unit[1], unit[2]) as f64;
            assert!((area - exact).abs() <= 1e-4 * exact, "unit-vector area {area} against {exact}");
        }
    }
    println!("largest relative error of the solid angle: rectangle {:.2e}, triangle {:.2e}", worst.0, worst.1);
    assert!(worst.0 < 2e-5 && worst.1 < 2e-5, "{worst:?}");
}

#[test]
fn rectangle_solid_angle_above_a_corner_is_analytic() {
    // Seen from height h above a corner of an a x b rectangle: asin(ab / sqrt((a^2 + h^2)(b^2 + h^2))).
    for (a, b, h) in [(1.0f64, 1.0, 1.0), (2.0, 0.5, 0.1), (0.3, 3.0, 4.0), (1.0, 1.0, 0.01)] {
        let rect =
            SphericalRect::unbounded(Vec3::new(0.0, 0.0, h as f32), Vec3::ZERO, Vec3::X * a as f32, Vec3::Y * b as f32)
                .expect("a rectangle above its plane");
        let exact = (a * b / ((a * a + h * h) * (b * b + h * h)).sqrt()).asin();
        assert!((rect.solid_angle() as f64 - exact).abs() < 1e-6 * exact.max(1.0), "{a} {b} {h}");
    }
}

#[test]
fn rectangle_rejects_what_it_cannot_sample() {
    let (o, eu, ev) = (Vec3::ZERO, Vec3::X, Vec3::Y);
    assert!(SphericalRect::new(Vec3::new(0.5, 0.5, 0.0), o, eu, ev).is_none(), "receiver in the plane");
    assert!(SphericalRect::new(Vec3::new(0.5, 0.5, 1.0), o, eu, Vec3::ZERO).is_none(), "degenerate");
    assert!(SphericalRect::new(Vec3::Z, o, eu, Vec3::new(2e-5, 1.0, 0.0)).is_none(), "a parallelogram");
    assert!(SphericalRect::new(Vec3::Z, o, eu, Vec3::new(5e-6, 1.0, 0.0)).is_some(), "within the tolerance");
    assert!(SphericalRect::new(Vec3::new(0.5, 0.5, 1e3), o, eu, ev).is_none(), "too small a solid angle");
    assert!(SphericalRect::unbounded(Vec3::new(0.5, 0.5, 1e3), o, eu, ev).is_some());
    let tri = [Vec3::ZERO, Vec3::X, Vec3::Y];
    assert!(sample_spherical_triangle(tri, Vec3::new(0.2, 0.2, 1e3), Vec2::splat(0.5)).is_none());
    assert!(sample_spherical_triangle(tri, Vec3::new(0.2, 0.2, 0.0), Vec2::splat(0.5)).is_none());
    assert!(sample_spherical_triangle(tri, Vec3::new(0.2, 0.2, 1.0), Vec2::splat(0.5)).is_some());
}

/// Runs the seeds of one case and asserts each passes at the family's level.
fn assert_passes(name: &str, probs: &[f64], seeds: &[u64], hist: impl Fn(u64) -> Vec<u64>) {
    let total: f64 = probs.iter().sum();
    assert!((total - 1.0).abs() < 2e-3, "{name}: cell probabilities sum to {total}");
    for &seed in seeds {
        let p = p_value(&hist(seed), probs, SAMPLES);
        println!("chi2 {name:<28} p={p:.4}");
        assert!(p >= level(), "{name}: p = {p:.3e} below {:.3e}", level());
    }
}

/// Asserts every seed of one case is rejected at the family's level.
fn assert_rejected(name: &str, probs: &[f64], seeds: &[u64], hist: impl Fn(u64) -> Vec<u64>) {
    for &seed in seeds {
        let p = p_value(&hist(seed), probs, SAMPLES);
        println!("mutant {name:<28} p={p:.3e}");
        assert!(p < level(), "{name}: mutant accepted, p = {p:.3e}");
    }
}

#[test]
fn rectangle_samples_match_solid_angle_pdf() {
    for (k, kind) in KINDS.into_iter().enumerate() {
        let mut r = rng(200 + k as u64);
        for c in 0..CASES {
            let (rect, p, o, eu, ev, _) = rect_in_range(&mut r, kind);
            let probs = rect_cell_probs(p, o, eu, ev, 1.0 / rect.solid_angle() as f64);
            let name = format!("rect {kind:?} {c} omega={:.3e}", rect.solid_angle());
            let seeds = case_seeds(200 + 10 * k as u64 + c as u64);
            assert_passes(&name, &probs, &seeds, |s| rect_hist(s, o, eu, ev, |u| rect.sample(u)));
            if matches!(kind, Kind::Near) {
                let scaled: Vec<f64> = probs.iter().map(|q| q * 1.05).collect();
                assert_rejected(&format!("{name} pdf x1.05"), &scaled, &seeds, |s| {
                    rect_hist(s, o, eu, ev, |u| rect.sample(u))
                });
                assert_rejected(&format!("{name} by area"), &probs, &seeds, |s| {
                    rect_hist(s, o, eu, ev, |u| o + u.x * eu + u.y * ev)
                });
            }
        }
    }
}

#[test]
fn triangle_samples_match_solid_angle_pdf() {
    let point = |tri: [Vec3; 3], b: Vec3| b.x * tri[0] + b.y * tri[1] + b.z * tri[2];
    for (k, kind) in KINDS.into_iter().enumerate() {
        let mut r = rng(300 + k as u64);
        for c in 0..CASES {
            let (tri, p, _) = tri_in_range(&mut r, kind);
            let (_, pdf) = sample_spherical_triangle(tri, p, Vec2::splat(0.5)).expect("in range");
            let probs = tri_cell_probs(tri, p, pdf as f64);
            let name = format!("tri {kind:?} {c} omega={:.3e}", 1.0 / pdf);
            let seeds = case_seeds(300 + 10 * k as u64 + c as u64);
            let sample = |u| sample_spherical_triangle(tri, p, u).map_or(Vec3::ZERO, |s| s.0);
            assert_passes(&name, &probs, &seeds, |s| tri_hist(s, sample));
            if matches!(kind, Kind::Near) {
                let scaled: Vec<f64> = probs.iter().map(|q| q * 1.05).collect();
                assert_rejected(&format!("{name} pdf x1.05"), &scaled, &seeds, |s| tri_hist(s, sample));
                let by_area = |u: Vec2| {
                    let b = caustic::sampling::square_to_triangle(u);
                    Vec3::new(1.0 - b.x - b.y, b.x, b.y)
                };
                assert_rejected(&format!("{name} by area"), &probs, &seeds, |s| tri_hist(s, by_area));
            }
            // The barycentrics name the point whose direction was sampled.
            let b = sample(Vec2::new(0.3, 0.7));
            let wi = (point(tri, b) - p).normalize();
            let back = sample(invert_spherical_triangle_sample(tri, p, wi));
            assert!((point(tri, back) - point(tri, b)).length() < 1e-3 * (point(tri, b) - p).length());
        }
    }
}

/// Midpoint rule over `SUB x SUB` sub-cells per grid cell: the density at each sub-cell's centre times its
/// exact solid angle.
const SUB: usize = 4;

#[test]
fn warped_rectangle_matches_its_pdf() {
    for (k, kind) in KINDS.into_iter().enumerate() {
        let mut r = rng(400 + k as u64);
        for c in 0..CASES {
            let (rect, p, o, eu, ev, n) = rect_in_range(&mut r, kind);
            let w = cosine_warp_weights(n, rect.corners());
            let omega = rect.solid_angle() as f64;
            let g = (GRID * SUB) as f64;
            let mut probs = vec![0.0; GRID * GRID];
            for jj in 0..GRID * SUB {
                for ii in 0..GRID * SUB {
                    let (s, t) = ((ii as f64 + 0.5) / g, (jj as f64 + 0.5) / g);
                    let q = o + s as f32 * eu + t as f32 * ev;
                    let pdf = bilinear_pdf(rect.invert(q), w) as f64 / omega;
                    let cell = grid_cell(Vec2::new(s as f32, t as f32));
                    let (s0, t0) = (ii as f64 / g, jj as f64 / g);
                    probs[cell] += pdf * rect_omega64(d(p), d(o), d(eu), d(ev), (s0, s0 + 1.0 / g), (t0, t0 + 1.0 / g));
                }
            }
            let name = format!("rect warped {kind:?} {c} w=[{:.2},{:.2},{:.2},{:.2}]", w[0], w[1], w[2], w[3]);
            let seeds = case_seeds(400 + 10 * k as u64 + c as u64);
            let warped = |u| rect.sample(sample_bilinear(u, w));
            assert_passes(&name, &probs, &seeds, |s| rect_hist(s, o, eu, ev, warped));
            let spread = w.iter().cloned().fold(0.0f32, f32::max) / w.iter().cloned().fold(1.0f32, f32::min);
            if matches!(kind, Kind::Near) && spread > 2.0 {
                let plain = rect_cell_probs(p, o, eu, ev, 1.0 / omega);
                assert_rejected(&format!("{name} pdf unwarped"), &plain, &seeds, |s| rect_hist(s, o, eu, ev, warped));
            }
        }
    }
}

#[test]
fn warped_triangle_matches_its_pdf() {
    let n_sub = 1usize << (TRI_LEVEL + 2);
    let h = 1.0 / n_sub as f64;
    for (k, kind) in KINDS.into_iter().enumerate() {
        let mut r = rng(500 + k as u64);
        for c in 0..CASES {
            let (tri, p, n) = tri_in_range(&mut r, kind);
            let w = cosine_warp_weights(n, spherical_triangle_corners(tri, p));
            let omega = triangle_solid_angle(tri, p) as f64;
            let [v0, v1, v2] = tri.map(d);
            let at = |(b1, b2): (f64, f64)| v0 + b1 * (v1 - v0) + b2 * (v2 - v0);
            let mut probs = vec![0.0; tri_n_cells()];
            for j in 0..n_sub {
                for i in 0..n_sub - j {
                    let (x, y) = (i as f64 * h, j as f64 * h);
                    let mut add = |corners: [(f64, f64); 3]| {
                        let (cx, cy) = (
                            (corners[0].0 + corners[1].0 + corners[2].0) / 3.0,
                            (corners[0].1 + corners[1].1 + corners[2].1) / 3.0,
                        );
                        let wi = (at((cx, cy)) - d(p)).normalize().as_vec3();
                        let pdf = bilinear_pdf(invert_spherical_triangle_sample(tri, p, wi), w) as f64 / omega;
                        let [a, b, cc] = corners.map(at);
                        probs[tri_cell(cx as f32, cy as f32)] += pdf * tri_omega64(a, b, cc, d(p));
                    };
                    add([(x, y), (x + h, y), (x, y + h)]);
                    if i + j < n_sub - 1 {
                        add([(x + h, y), (x + h, y + h), (x, y + h)]);
                    }
                }
            }
            let name = format!("tri warped {kind:?} {c} w=[{:.2},{:.2},{:.2},{:.2}]", w[0], w[1], w[2], w[3]);
            let seeds = case_seeds(500 + 10 * k as u64 + c as u64);
            let warped = |u| sample_spherical_triangle(tri, p, sample_bilinear(u, w)).map_or(Vec3::ZERO, |s| s.0);
            assert_passes(&name, &probs, &seeds, |s| tri_hist(s, warped));
            let spread = w.iter().cloned().fold(0.0f32, f32::max) / w.iter().cloned().fold(1.0f32, f32::min);
            if matches!(kind, Kind::Near) && spread > 2.0 {
                let plain = tri_cell_probs(tri, p, 1.0 / omega);
                assert_rejected(&format!("{name} pdf unwarped"), &plain, &seeds, |s| tri_hist(s, warped));
            }
        }
    }
}

#[test]
fn bilinear_warp_matches_its_pdf() {
    let mut r = rng(600);
    let cell = 1.0 / GRID as f32;
    for c in 0..CASES {
        let w = [0; 4].map(|_| r.random_range(0.01..1.0f32));
        let probs: Vec<f64> = (0..GRID * GRID)
            .map(|k| {
                let centre = Vec2::new((k % GRID) as f32 + 0.5, (k / GRID) as f32 + 0.5) * cell;
                (bilinear_pdf(centre, w) * cell * cell) as f64
            })
            .collect();
        let hist = |seed| {
            let mut r = rng(seed);
            let mut hist = vec![0u64; GRID * GRID];
            for _ in 0..SAMPLES {
                hist[grid_cell(sample_bilinear(uniform(&mut r), w))] += 1;
            }
            hist
        };
        let name = format!("bilinear {c}");
        let seeds = case_seeds(600 + c as u64);
        assert_passes(&name, &probs, &seeds, hist);
        let scaled: Vec<f64> = probs.iter().map(|q| q * 1.05).collect();
        assert_rejected(&format!("{name} pdf x1.05"), &scaled, &seeds, hist);
        for _ in 0..1000 {
            let u = uniform(&mut r);
            let back = invert_bilinear(sample_bilinear(u, w), w);
            assert!((back - u).abs().max_element() < 1e-5, "{u} -> {back}");
        }
    }
}

#[test]
fn inversion_recovers_the_sample() {
    let mut worst = (0.0f32, 0.0f32);
    for (k, kind) in KINDS.into_iter().enumerate() {
        let mut r = rng(700 + k as u64);
        for _ in 0..200 {
            let (rect, ..) = rect_in_range(&mut r, kind);
            let (tri, p, _) = tri_in_range(&mut r, kind);
            for _ in 0..50 {
                let u = uniform(&mut r);
                worst.0 = worst.0.max((rect.invert(rect.sample(u)) - u).abs().max_element());
                let b = sample_spherical_triangle_unbounded(tri, p, u).expect("a triangle");
                let wi = (b.x * tri[0] + b.y * tri[1] + b.z * tri[2] - p).normalize();
                worst.1 = worst.1.max((invert_spherical_triangle_sample(tri, p, wi) - u).abs().max_element());
            }
        }
    }
    println!("largest |invert(sample(u)) - u|: rectangle {:.2e}, triangle {:.2e}", worst.0, worst.1);
    assert!(worst.0 < 2e-3 && worst.1 < 2e-3, "{worst:?}");
}
