//! Irradiance from a polygon of uniform radiance, in closed form.

use glam::DVec3;

/// Irradiance at `p` with unit normal `n` from a polygon of unit radiance wholly above the receiver's horizon
/// (Lambert 1760: `E = 1/2 sum_i angle(v_i, v_i+1) n . unit(v_i x v_i+1)`).
pub fn lambert(p: DVec3, n: DVec3, corners: &[DVec3]) -> f64 {
    let mut e = 0.0;
    for i in 0..corners.len() {
        let (a, b) = ((corners[i] - p).normalize(), (corners[(i + 1) % corners.len()] - p).normalize());
        e += a.angle_between(b) * n.dot(a.cross(b).normalize());
    }
    0.5 * e.abs()
}

/// The polygon `corners` clipped to the half-space `n . (x - p) >= 0` (Sutherland and Hodgman 1974).
pub fn clip(p: DVec3, n: DVec3, corners: &[DVec3]) -> Vec<DVec3> {
    let mut out = Vec::new();
    for i in 0..corners.len() {
        let (a, b) = (corners[i], corners[(i + 1) % corners.len()]);
        let (da, db) = (n.dot(a - p), n.dot(b - p));
        if da >= 0.0 {
            out.push(a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            out.push(a + (b - a) * (da / (da - db)));
        }
    }
    out
}

/// Irradiance at `p` with normal `n` from the part of a polygon of unit radiance above its horizon.
pub fn irradiance(p: DVec3, n: DVec3, corners: &[DVec3]) -> f64 {
    let visible = clip(p, n, corners);
    if visible.len() < 3 {
        0.0
    } else {
        lambert(p, n, &visible)
    }
}
