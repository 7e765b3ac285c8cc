//! Colour: the renderer's linear sRGB triple, the conversions to luminance and CIE XYZ, and spectra given
//! as `wavelength:value` lists turned into RGB as Mitsuba 3's RGB variants do.

mod tables;

use glam::{Mat3, Vec3};
use tables::{CIE_MAX, CIE_MIN, CIE_XYZ_D65};

/// Linear sRGB (Rec. 709 primaries, D65 white), one float per channel.
pub type Rgb = Vec3;

/// Luminance of linear sRGB (Rec. 709 weights, Mitsuba's `luminance`).
pub fn luminance(c: Rgb) -> f32 {
    0.212_671 * c.x + 0.715_160 * c.y + 0.072_169 * c.z
}

/// CIE XYZ of linear sRGB with a D65 white (Mitsuba's `srgb_to_xyz`).
pub fn srgb_to_xyz(c: Rgb) -> Vec3 {
    Vec3::new(
        0.412_453 * c.x + 0.357_580 * c.y + 0.180_423 * c.z,
        0.212_671 * c.x + 0.715_160 * c.y + 0.072_169 * c.z,
        0.019_334 * c.x + 0.119_193 * c.y + 0.950_227 * c.z,
    )
}

/// Linear sRGB of CIE XYZ (the inverse of [`srgb_to_xyz`], Mitsuba's `xyz_to_srgb`).
pub fn xyz_to_srgb(xyz: Vec3) -> Rgb {
    let m = Mat3::from_cols(
        Vec3::new(3.240_479, -0.969_256, 0.055_648),
        Vec3::new(-1.537_15, 1.875_991, -0.204_043),
        Vec3::new(-0.498_535, 0.041_556, 1.057_311),
    );
    m * xyz
}

/// The colour matching functions and D65 at wavelength `w` (nm), linearly interpolated.
fn cie(w: f32) -> [f32; 4] {
    let t = (w - CIE_MIN).clamp(0.0, CIE_MAX - CIE_MIN);
    let i = (t as usize).min(CIE_XYZ_D65.len() - 2);
    let f = t - i as f32;
    let (a, b) = (CIE_XYZ_D65[i], CIE_XYZ_D65[i + 1]);
    std::array::from_fn(|k| a[k] * (1.0 - f) + b[k] * f)
}

/// What a spectrum describes, which decides how it becomes RGB.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpectrumKind {
    /// A reflectance (or transmittance): integrated against the CIE curves under D65, so a flat spectrum
    /// is grey, and clamped to `[0, 1]`.
    Reflectance,
    /// Emitted radiance, or an unbounded quantity such as an index of refraction: integrated against the
    /// CIE curves alone and clamped below at 0.
    Unbounded,
}

/// Wavelength samples of Mitsuba's integration (`spectrum_list_to_srgb`: 1000 points over the CIE range).
const STEPS: usize = 1000;

/// The RGB of a spectrum given by increasing `wavelengths` (nm) and `values`, linear in between and zero
/// outside (Mitsuba 3's `spectrum_list_to_srgb`, normalised by the integral of the y curve, so that a flat
/// emission spectrum of 1 has Y = 1; a reflectance is weighted by D65 as Mitsuba's table scales it).
pub fn spectrum_to_srgb(wavelengths: &[f32], values: &[f32], kind: SpectrumKind) -> Rgb {
    debug_assert!(wavelengths.len() == values.len() && wavelengths.len() >= 2);
    let d65 = kind == SpectrumKind::Reflectance;
    let (mut xyz, mut norm) = (Vec3::ZERO, 0.0f64);
    let (first, last) = (wavelengths[0], wavelengths[wavelengths.len() - 1]);
    for i in 0..STEPS {
        let w = CIE_MIN + (i as f32 / (STEPS - 1) as f32) * (CIE_MAX - CIE_MIN);
        let [x, y, z, illuminant] = cie(w);
        let weight = if d65 { illuminant } else { 1.0 };
        norm += y as f64;
        if w < first || w > last {
            continue;
        }
        let k = wavelengths.partition_point(|&l| l <= w).clamp(1, wavelengths.len() - 1) - 1;
        let (w0, w1, v0, v1) = (wavelengths[k], wavelengths[k + 1], values[k], values[k + 1]);
        let v = ((w - w1) * v0 + (w0 - w) * v1) / (w0 - w1);
        xyz += Vec3::new(x, y, z) * v * weight;
    }
    let rgb = xyz_to_srgb(xyz / norm as f32);
    match kind {
        SpectrumKind::Reflectance => rgb.clamp(Vec3::ZERO, Vec3::ONE),
        SpectrumKind::Unbounded => rgb.max(Vec3::ZERO),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Values Mitsuba 3.9 (`scalar_rgb`) loads for the same spectra.
    #[test]
    fn spectra_convert_as_in_mitsuba() {
        let r = spectrum_to_srgb(&[400.0, 500.0, 600.0, 700.0], &[0.2, 0.6, 0.9, 0.4], SpectrumKind::Reflectance);
        assert!(r.abs_diff_eq(Vec3::new(0.851_721, 0.745_245, 0.371_197), 2e-5), "{r}");
        let e = spectrum_to_srgb(&[400.0, 500.0, 600.0, 700.0], &[1.0, 8.0, 15.6, 18.4], SpectrumKind::Unbounded);
        assert!(e.abs_diff_eq(Vec3::new(20.7417, 10.8156, 3.25938), 2e-4 * 20.0), "{e}");
        let spd = [400.0, 450.0, 500.0, 550.0, 600.0, 650.0, 700.0];
        let orange = spectrum_to_srgb(&spd, &[0.05, 0.08, 0.15, 0.45, 0.80, 0.85, 0.82], SpectrumKind::Reflectance);
        assert!(orange.abs_diff_eq(Vec3::new(0.967_743, 0.402_595, 0.039_293), 2e-5), "{orange}");
        let flat = spectrum_to_srgb(&[360.0, 830.0], &[0.5, 0.5], SpectrumKind::Reflectance);
        assert!(flat.abs_diff_eq(Vec3::new(0.499_493, 0.499_437, 0.499_401), 2e-5), "{flat}");
    }
}
