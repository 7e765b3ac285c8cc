//! Textures as Mitsuba 3's plugins define them: bitmap lookups against texels worked out by hand (nearest
//! and bilinear, each wrap mode, `to_uv`, sRGB and raw, a 1x1 and a non-square image), the checkerboard
//! and its mean, images shared between textures, and bad input refused with a located error. The test
//! images are written by the tests into a temporary folder.

use caustic::color::Rgb;
use caustic::loader::load_textures_str;
use caustic::texture::{BitmapTexture, Texture};
use glam::Vec2;
use std::any::Any;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A fresh folder for one test's files.
fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("caustic_texture_{}_{name}", std::process::id()));
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// The 4x2 grey image of the lookup tests, as 8-bit values: row 0 (top, v = 0) then row 1.
const GREY: [u8; 8] = [0, 50, 100, 150, 200, 250, 25, 75];

fn write_grey(d: &Path) {
    image::GrayImage::from_raw(4, 2, GREY.to_vec()).expect("image").save(d.join("grey.png")).expect("png");
}

/// The top-level textures of `body` (a scene's children), in order.
fn textures(d: &Path, body: &str) -> Vec<Arc<dyn Texture>> {
    let xml = format!("<scene version=\"3.0.0\">{body}</scene>");
    load_textures_str(&xml, &d.join("t.xml"), &[])
        .unwrap_or_else(|e| panic!("{e}"))
        .into_iter()
        .map(|(_, t)| t)
        .collect()
}

fn one(d: &Path, body: &str) -> Arc<dyn Texture> {
    textures(d, body).remove(0)
}

/// The error of loading `body`.
fn error(d: &Path, body: &str) -> String {
    let xml = format!("<scene version=\"3.0.0\">\n{body}</scene>");
    match load_textures_str(&xml, &d.join("t.xml"), &[]) {
        Ok(_) => panic!("{body} loads"),
        Err(e) => e.to_string(),
    }
}

fn bitmap(params: &str) -> String {
    format!(
        r#"<texture type="bitmap"><string name="filename" value="grey.png"/><boolean name="raw" value="true"/>{params}</texture>"#
    )
}

fn filter(f: &str, wrap: &str) -> String {
    bitmap(&format!(r#"<string name="filter_type" value="{f}"/><string name="wrap_mode" value="{wrap}"/>"#))
}

/// `v / 255` on every channel.
fn grey(v: f32) -> Rgb {
    Rgb::splat(v / 255.0)
}

fn close(a: Rgb, b: Rgb) -> bool {
    (a - b).abs().max_element() < 1e-5
}

#[test]
fn nearest_lookups_take_the_texel_under_the_point_wrapped() {
    let d = dir("nearest");
    write_grey(&d);
    let [repeat, mirror, clamp] = ["repeat", "mirror", "clamp"].map(|w| one(&d, &filter("nearest", w)));
    // Inside: texel (floor(4 u), floor(2 v)), row 0 at v = 0.
    for t in [&repeat, &mirror, &clamp] {
        assert!(close(t.eval(Vec2::new(0.1, 0.2)), grey(0.0)));
        assert!(close(t.eval(Vec2::new(0.6, 0.9)), grey(25.0)));
        assert!(close(t.eval(Vec2::new(0.99, 0.01)), grey(150.0)));
    }
    // Outside: texel (6, -1) repeats to (2, 1), mirrors to (1, 0), clamps to (3, 0).
    let far = Vec2::new(1.6, -0.1);
    assert!(close(repeat.eval(far), grey(25.0)));
    assert!(close(mirror.eval(far), grey(50.0)));
    assert!(close(clamp.eval(far), grey(150.0)));
    // Texel x = 5: repeat 1, mirror 2, clamp 3.
    let next = Vec2::new(1.25, 0.25);
    assert!(close(repeat.eval(next), grey(50.0)));
    assert!(close(mirror.eval(next), grey(100.0)));
    assert!(close(clamp.eval(next), grey(150.0)));
    // Exactly one period below: texel -4 mirrors to 3 (the second tile of a mirror is reversed).
    assert!(close(mirror.eval(Vec2::new(-0.9, 0.25)), grey(150.0)));
}

#[test]
fn bilinear_lookups_blend_the_four_texels_around_the_point() {
    let d = dir("bilinear");
    write_grey(&d);
    let [repeat, mirror, clamp] = ["repeat", "mirror", "clamp"].map(|w| one(&d, &filter("bilinear", w)));
    let default = one(&d, &bitmap(""));
    for t in [&repeat, &mirror, &clamp, &default] {
        // uv (0.375, 0.5) is texel coordinate (1, 0.5) past the half-texel shift: halfway down column 1.
        assert!(close(t.eval(Vec2::new(0.375, 0.5)), grey(150.0)));
        // (0.5, 0.25) is (1.5, 0): halfway between texels 1 and 2 of row 0.
        assert!(close(t.eval(Vec2::new(0.5, 0.25)), grey(75.0)));
        // A texel centre gives the texel.
        assert!(close(t.eval(Vec2::new(0.625, 0.75)), grey(25.0)));
    }
    // The corner (0, 0) is (-0.5, -0.5): texels x in {-1, 0}, y in {-1, 0}, a quarter each, wrapped one by one.
    let corner = Vec2::ZERO;
    assert!(close(repeat.eval(corner), grey((75.0 + 200.0 + 150.0 + 0.0) / 4.0)));
    assert!(close(default.eval(corner), grey((75.0 + 200.0 + 150.0 + 0.0) / 4.0)));
    assert!(close(mirror.eval(corner), grey(0.0)));
    assert!(close(clamp.eval(corner), grey(0.0)));
    // (1, 0.75) is (3.5, 1): texels 3 and 4 of row 1; texel 4 repeats to 0, mirrors and clamps to 3.
    let edge = Vec2::new(1.0, 0.75);
    assert!(close(repeat.eval(edge), grey(0.5 * (75.0 + 200.0))));
    assert!(close(mirror.eval(edge), grey(75.0)));
    assert!(close(clamp.eval(edge), grey(75.0)));
    // One channel: the float value is the grey value, the mean the mean texel.
    assert!((repeat.eval_1(Vec2::new(0.5, 0.25)) - 75.0 / 255.0).abs() < 1e-6);
    let mean = GREY.iter().map(|&v| v as f32).sum::<f32>() / 8.0 / 255.0;
    assert!((repeat.mean() - mean).abs() < 1e-6, "{} vs {mean}", repeat.mean());
}

#[test]
fn to_uv_maps_the_coordinates_before_the_lookup() {
    let d = dir("to_uv");
    write_grey(&d);
    let params = r#"<string name="filter_type" value="nearest"/>
        <transform name="to_uv"><scale x="2" y="1"/><translate x="0.25" y="0.5"/></transform>"#;
    let t = one(&d, &bitmap(params));
    // uv (0.1, 0.2) becomes (0.45, 0.7): texel (1, 1).
    assert!(close(t.eval(Vec2::new(0.1, 0.2)), grey(250.0)));
    // uv (0.4, 0.0) becomes (1.05, 0.5): texel (4, 1), repeated to (0, 1).
    assert!(close(t.eval(Vec2::new(0.4, 0.0)), grey(200.0)));
}

/// Mitsuba's `eval_1_grad`, which `bumpmap` reads: inside a bilinear cell the derivative of the
/// interpolation, by hand and against central differences of `eval_1`, carried through `to_uv` (a
/// rotation and a non-uniform scale on the non-square image); zero for `nearest`; none for a checkerboard.
#[test]
fn gradients_are_those_of_the_interpolation() {
    let d = dir("gradient");
    write_grey(&d);
    let t = one(&d, &filter("bilinear", "repeat"));
    // uv (0.5, 0.5) is texel coordinate (1.5, 0.5): f00..f11 = 50, 100, 250, 25 (texels 1 and 2 of rows 0
    // and 1), weights one half each; per pixel d/dx = (50 + (-225)) / 2, d/dy = (200 - 75) / 2, and uv
    // runs over 4 and 2 pixels.
    let g = t.eval_1_grad(Vec2::new(0.5, 0.5)).expect("a bitmap has a gradient");
    let want = Vec2::new(4.0 * (50.0 - 225.0) / 2.0, 2.0 * (200.0 - 75.0) / 2.0) / 255.0;
    assert!((g - want).abs().max_element() < 1e-4, "{g} vs {want}");
    let rotated = bitmap(
        r#"<transform name="to_uv"><scale x="0.7" y="1.3"/><rotate z="1" angle="25"/><translate x="0.1"/></transform>"#,
    );
    for tex in [t, one(&d, &rotated)] {
        for uv in [Vec2::new(0.41, 0.37), Vec2::new(0.13, 0.61), Vec2::new(0.77, 0.2)] {
            let h = 1e-3;
            let fd = Vec2::new(
                tex.eval_1(uv + Vec2::X * h) - tex.eval_1(uv - Vec2::X * h),
                tex.eval_1(uv + Vec2::Y * h) - tex.eval_1(uv - Vec2::Y * h),
            ) / (2.0 * h);
            let g = tex.eval_1_grad(uv).expect("gradient");
            assert!((g - fd).abs().max_element() < 2e-2 * (1.0 + fd.abs().max_element()), "uv {uv}: {g} vs {fd}");
        }
    }
    let nearest = one(&d, &filter("nearest", "repeat"));
    assert_eq!(nearest.eval_1_grad(Vec2::new(0.41, 0.37)), Some(Vec2::ZERO));
    // Mitsuba's texel formats are read (and the texels kept as f32).
    for f in ["auto", "variant", "float16", "uint8"] {
        let t = one(&d, &bitmap(&format!(r#"<string name="format" value="{f}"/>"#)));
        assert!((t.eval_1(Vec2::new(0.5, 0.25)) - 75.0 / 255.0).abs() < 1e-6, "{f}");
    }
    let checks = one(&d, r#"<texture type="checkerboard"/>"#);
    assert_eq!(checks.eval_1_grad(Vec2::new(0.3, 0.3)), None);
}

#[test]
fn srgb_images_are_decoded_unless_raw_and_one_pixel_is_a_constant() {
    let d = dir("srgb");
    image::RgbImage::from_raw(1, 1, vec![128, 64, 255]).expect("image").save(d.join("px.png")).expect("png");
    let [decoded, raw] = ["false", "true"].map(|r| {
        one(&d, &format!(r#"<texture type="bitmap"><string name="filename" value="px.png"/><boolean name="raw" value="{r}"/></texture>"#))
    });
    let srgb = Rgb::new(0.215_860_5, 0.051_269_46, 1.0);
    let linear = Rgb::new(128.0 / 255.0, 64.0 / 255.0, 1.0);
    for uv in [Vec2::ZERO, Vec2::new(0.3, 0.8), Vec2::new(-2.5, 7.25)] {
        assert!(close(decoded.eval(uv), srgb), "{}", decoded.eval(uv));
        assert!(close(raw.eval(uv), linear));
    }
    // An RGB image's float value and mean are luminances.
    let lum = |c: Rgb| 0.212_671 * c.x + 0.715_160 * c.y + 0.072_169 * c.z;
    assert!((decoded.eval_1(Vec2::splat(0.5)) - lum(srgb)).abs() < 1e-6);
    assert!((raw.mean() - lum(linear)).abs() < 1e-6);
    assert!((raw.max() - 1.0).abs() < 1e-6);
}

#[test]
fn images_are_decoded_once_per_file_and_raw_setting() {
    let d = dir("shared");
    write_grey(&d);
    let body = [bitmap(""), filter("nearest", "clamp"), bitmap("").replace("true", "false")].concat();
    let ts = textures(&d, &body);
    let image = |t: &Arc<dyn Texture>| {
        let any: &dyn Any = t.as_ref();
        any.downcast_ref::<BitmapTexture>().expect("a bitmap").image.clone()
    };
    assert!(Arc::ptr_eq(&image(&ts[0]), &image(&ts[1])), "same file, same raw: one image");
    assert!(!Arc::ptr_eq(&image(&ts[0]), &image(&ts[2])), "raw and decoded are two images");
}

#[test]
fn checkerboard_alternates_and_its_mean_is_that_of_its_colours() {
    let d = dir("checker");
    let default = one(&d, r#"<texture type="checkerboard"/>"#);
    assert!((default.mean() - 0.3).abs() < 1e-6);
    assert!(close(default.eval(Vec2::new(0.25, 0.25)), Rgb::splat(0.4)));
    assert!(close(default.eval(Vec2::new(0.75, 0.25)), Rgb::splat(0.2)));
    assert!(close(default.eval(Vec2::new(0.75, 0.75)), Rgb::splat(0.4)));
    // Mitsuba's eval_1 keeps the opposite ("legacy") assignment.
    assert!((default.eval_1(Vec2::new(0.25, 0.25)) - 0.2).abs() < 1e-6);
    let coloured = one(
        &d,
        r#"<texture type="checkerboard"><rgb name="color0" value="0.9, 0.5, 0.1"/><rgb name="color1" value="0.1, 0.2, 0.3"/>
            <transform name="to_uv"><scale value="3"/></transform></texture>"#,
    );
    let (c0, c1) = (Rgb::new(0.9, 0.5, 0.1), Rgb::new(0.1, 0.2, 0.3));
    let half = 0.5 * (c0 + c1);
    assert!((coloured.mean() - (half.x + half.y + half.z) / 3.0).abs() < 1e-6);
    // The average over the texture's domain, on a grid, is the mean colour.
    let n = 300;
    let mut sum = glam::DVec3::ZERO;
    for i in 0..n {
        for j in 0..n {
            sum += coloured.eval(Vec2::new((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32)).as_dvec3();
        }
    }
    let average = (sum / (n * n) as f64).as_vec3();
    assert!(close(average, half), "{average}");
    // A nested texture as a colour.
    let nested = one(
        &d,
        r#"<texture type="checkerboard"><texture name="color0" type="rawconstant"><vector name="value" value="1, 2, 3"/></texture></texture>"#,
    );
    assert!(close(nested.eval(Vec2::splat(0.1)), Rgb::new(1.0, 2.0, 3.0)));
}

#[test]
fn textures_are_referenced_by_id() {
    let d = dir("ref");
    let body = r#"<texture type="rawconstant" id="c"><float name="value" value="0.7"/></texture>
        <texture type="checkerboard"><ref id="c" name="color1"/></texture>"#;
    let ts = textures(&d, body);
    assert!(close(ts[1].eval(Vec2::new(0.75, 0.25)), Rgb::splat(0.7)));
    assert!((ts[1].mean() - 0.5 * (0.4 + 0.7)).abs() < 1e-6);
}

#[test]
fn bad_input_is_refused_with_its_location() {
    let d = dir("bad");
    write_grey(&d);
    std::fs::write(d.join("text.png"), "not an image").expect("write");
    // A PNG whose header claims 100000 x 100000 pixels.
    let mut png = vec![0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13];
    let mut ihdr = b"IHDR".to_vec();
    ihdr.extend(100_000u32.to_be_bytes());
    ihdr.extend(100_000u32.to_be_bytes());
    ihdr.extend([8, 2, 0, 0, 0]);
    let mut crc = flate2::Crc::new();
    crc.update(&ihdr);
    png.extend(&ihdr);
    png.extend(crc.sum().to_be_bytes());
    for chunk in [&b"IDAT"[..], &b"IEND"[..]] {
        let mut crc = flate2::Crc::new();
        crc.update(chunk);
        png.extend(0u32.to_be_bytes());
        png.extend(chunk);
        png.extend(crc.sum().to_be_bytes());
    }
    std::fs::write(d.join("huge.png"), png).expect("write");
    // An OpenEXR image with a NaN texel at (1, 0).
    exr::prelude::write_rgb_file(d.join("nan.exr"), 2, 2, |x, y| {
        if (x, y) == (1, 0) {
            (f32::NAN, 0.0, 0.0)
        } else {
            (0.5, 0.5, 0.5)
        }
    })
    .expect("exr");
    let tex = |file: &str, extra: &str| {
        format!(r#"<texture type="bitmap"><string name="filename" value="{file}"/>{extra}</texture>"#)
    };
    for (body, want) in [
        (tex("missing.png", ""), "cannot read image"),
        (tex("text.png", ""), "not an image of a known format"),
        (tex("huge.png", ""), "claims 100000x100000 pixels"),
        (tex("nan.exr", ""), "not finite at pixel (1, 0)"),
        (tex("grey.png", r#"<string name="filter_type" value="trilinear"/>"#), "unknown filter_type \"trilinear\""),
        (tex("grey.png", r#"<string name="format" value="fp32"/>"#), "invalid format \"fp32\""),
        (tex("grey.png", r#"<string name="wrap_mode" value="wrap"/>"#), "unknown wrap_mode \"wrap\""),
        (tex("grey.png", r#"<float name="gamma" value="2"/>"#), "`gamma` is not a parameter"),
        (r#"<texture type="bitmap"/>"#.to_string(), "needs <string name=\"filename\">"),
        (r#"<texture type="rawconstant"/>"#.to_string(), "needs `value`"),
        (r#"<texture type="noise"/>"#.to_string(), "unsupported texture type \"noise\""),
        (r#"<texture type="checkerboard"><float name="color0" value="0.1"/><texture name="color0" type="checkerboard"/></texture>"#.to_string(), "given twice"),
    ] {
        let e = error(&d, &body);
        assert!(e.contains(want), "{body}: {e}");
        assert!(e.contains("t.xml:2:"), "{body}: no location in {e}");
    }
}
