//! Fresnel reflectance of a smooth dielectric interface.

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
