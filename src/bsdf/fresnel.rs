//! Fresnel reflectances: smooth dielectric interfaces (exact and Schlick's), conductors, and the diffuse mean.

use crate::color::Rgb;

/// Schlick's approximation of the Fresnel reflectance (Schlick 1994, equation 24).
///
/// `cos_i` is the signed cosine of the incident direction with the normal (negative from the interior side) and
/// `eta` the interior index over the exterior one. Light coming from the denser medium uses the cosine of the
/// transmitted angle, and beyond the critical angle (total internal reflection) the result is 1. An
/// index-matched interface (`eta == 1`) is no interface and reflects nothing, where the bare formula would give
/// `(1 - cos)^5`.
pub fn schlick(cos_i: f32, eta: f32) -> f32 {
    debug_assert!(eta > 0.0 && eta.is_finite());
    if eta == 1.0 {
        return 0.0;
    }
    // R0 is the same from both sides.
    let r = (eta - 1.0) / (eta + 1.0);
    let r0 = r * r;
    let (cos_i, eta) = if cos_i < 0.0 { (-cos_i, 1.0 / eta) } else { (cos_i, eta) };
    let cos_i = cos_i.min(1.0);
    let cos = if eta < 1.0 {
        // Snell: sin_t = sin_i / eta.
        let sin2_t = (1.0 - cos_i * cos_i) / (eta * eta);
        if sin2_t >= 1.0 {
            return 1.0;
        }
        (1.0 - sin2_t).sqrt()
    } else {
        cos_i
    };
    let m = 1.0 - cos;
    let m2 = m * m;
    r0 + (1.0 - r0) * m2 * m2 * m
}

/// The exact unpolarised Fresnel reflectance of a smooth dielectric interface (Born and Wolf 1999, section
/// 1.5.2: the mean of the s- and p-polarised reflectances).
///
/// Same arguments as [`schlick`]: `cos_i` is signed (negative from the interior side) and `eta` is the
/// interior index over the exterior one. Beyond the critical angle the result is 1; an index-matched
/// interface reflects nothing.
pub fn dielectric(cos_i: f32, eta: f32) -> f32 {
    debug_assert!(eta > 0.0 && eta.is_finite());
    if eta == 1.0 {
        return 0.0;
    }
    let inside = cos_i < 0.0;
    let cos_i = cos_i.abs().min(1.0);
    if cos_i == 0.0 {
        return 1.0;
    }
    // Snell: sin_t = sin_i / eta_it, with eta_it the incident over the transmitted index. cos_t^2 is written
    // in `eta - 1` so that it does not cancel for an index near 1.
    let d = (eta - 1.0) * (eta + 1.0);
    let (eta_it, cos2_t) =
        if inside { (1.0 / eta, cos_i * cos_i * eta * eta - d) } else { (eta, (d + cos_i * cos_i) / (eta * eta)) };
    if cos2_t <= 0.0 {
        return 1.0;
    }
    let cos_t = cos2_t.sqrt();
    let r_s = (cos_i - eta_it * cos_t) / (cos_i + eta_it * cos_t);
    let r_p = (cos_t - eta_it * cos_i) / (cos_t + eta_it * cos_i);
    0.5 * (r_s * r_s + r_p * r_p)
}

/// The unpolarised Fresnel reflectance of a conductor of complex index `eta + i k` (relative to the
/// exterior), per channel, for light at `cos_i > 0` (Moeller, "Optics", 1988, the closed form of the s- and
/// p-polarised reflectances in terms of `a^2 + b^2`).
pub fn conductor(cos_i: f32, eta: Rgb, k: Rgb) -> Rgb {
    let c2 = cos_i * cos_i;
    let s2 = 1.0 - c2;
    let channel = |eta: f32, k: f32| {
        let t1 = eta * eta - k * k - s2;
        let a2_plus_b2 = (t1 * t1 + 4.0 * eta * eta * k * k).max(0.0).sqrt();
        let a = (0.5 * (a2_plus_b2 + t1)).max(0.0).sqrt();
        let t2 = 2.0 * cos_i * a;
        let r_s = (a2_plus_b2 + c2 - t2) / (a2_plus_b2 + c2 + t2);
        let t3 = a2_plus_b2 * c2 + s2 * s2;
        let t4 = t2 * s2;
        let r_p = r_s * (t3 - t4) / (t3 + t4);
        0.5 * (r_s + r_p)
    };
    Rgb::new(channel(eta.x, k.x), channel(eta.y, k.y), channel(eta.z, k.z))
}

/// The hemispherical mean of the Fresnel reflectance of a dielectric interface under uniform diffuse light
/// ("Fdr"), as Mitsuba 3 approximates it: Egan and Hilgeman's (1973) fit for `eta < 1`, d'Eon and Irving's
/// (2011) polynomial in `1 / eta` above.
pub fn diffuse_reflectance(eta: f32) -> f32 {
    if eta < 1.0 {
        return -1.4399 * eta * eta + 0.7099 * eta + 0.6681 + 0.0636 / eta;
    }
    let x = 1.0 / eta;
    let c = [0.919317f32, -3.4793, 6.75335, -7.80989, 4.98554, -1.36881];
    c.iter().rev().fold(0.0, |acc, &ci| acc * x + ci)
}
