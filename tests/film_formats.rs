//! The film's output channels (`pixel_format`): luminance, XYZ and alpha, in EXR and PNG.

mod common;
use caustic::accel::Backend;
use caustic::film::write_image;
use caustic::loader::load_scene_str;
use caustic::pipeline::RenderSettings;
use caustic::scene::desc::SceneDesc;
use common::render_with;
use std::collections::HashMap;
use std::path::Path;

/// ITU-R BT.709-6, Part 1, item 3.2: luminance Y = 0.2126 R + 0.7152 G + 0.0722 B of linear RGB.
const BT709_Y: [f64; 3] = [0.2126, 0.7152, 0.0722];

/// IEC 61966-2-1:1999 (sRGB), its linear-RGB-to-CIE-XYZ matrix (D65 white), rows X, Y, Z.
const IEC_SRGB_TO_XYZ: [[f64; 3]; 3] = [[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]];

/// Whether `got` is the published combination `w` of the linear RGB `c`. The standards print four decimals,
/// and a matrix derived from the primaries and D65 moves a coefficient by up to 3e-4 with the white's
/// chromaticity (IEC's (0.3127, 0.3290) or CIE 15's (0.31271, 0.32902); Mitsuba's matrix, which the film
/// follows, differs from IEC's by 2.7e-4 in Z's blue term): 5e-4 per coefficient, plus f32 rounding. The
/// mistakes this names differ by 0.08 or more in some coefficient (Rec. 601's luma 0.299, 0.587, 0.114, a
/// transposed or permuted matrix).
fn is_published(got: f32, w: [f64; 3], c: [f64; 3]) -> bool {
    let want: f64 = (0..3).map(|i| w[i] * c[i]).sum();
    (got as f64 - want).abs() <= 5e-4 * c.iter().sum::<f64>() + 1e-6 * want.abs()
}

/// A sphere of orange reflectance under a yellowish light, filling the middle of an otherwise empty view:
/// its pixels' R, G and B differ, so a permuted coefficient shows.
fn sphere_scene(pixel_format: &str) -> SceneDesc {
    let xml = format!(
        r#"<scene version="3.0.0">
        <sensor type="perspective"><float name="fov" value="40"/>
            <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
            <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="12"/>
                <string name="pixel_format" value="{pixel_format}"/><rfilter type="box"/></film>
        </sensor>
        <shape type="sphere"><float name="radius" value="0.8"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.05"/></bsdf></shape>
        <emitter type="point"><point name="position" value="0, 2, 4"/><rgb name="intensity" value="20, 14, 8"/></emitter>
        </scene>"#
    );
    load_scene_str(&xml, Path::new("formats.xml"), &[]).expect("scene")
}

fn exr_channels(path: &Path) -> HashMap<String, Vec<f32>> {
    let image = exr::prelude::read_all_flat_layers_from_file(path).expect("EXR");
    let layer = &image.layer_data[0];
    layer.channel_data.list.iter().map(|c| (c.name.to_string(), c.sample_data.values_as_f32().collect())).collect()
}

#[test]
fn each_pixel_format_writes_mitsubas_channels() {
    let dir = std::env::temp_dir().join(format!("caustic_formats_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let rgb_desc = sphere_scene("rgb");
    let rgb = render_with(&rgb_desc, &RenderSettings::on(Backend::Brute).spp(4)).film;
    for (format, names) in [
        ("rgb", vec!["B", "G", "R"]),
        ("rgba", vec!["A", "B", "G", "R"]),
        ("luminance", vec!["Y"]),
        ("luminance_alpha", vec!["A", "Y"]),
        ("xyz", vec!["X", "Y", "Z"]),
        ("xyza", vec!["A", "X", "Y", "Z"]),
    ] {
        let desc = sphere_scene(format);
        let film = render_with(&desc, &RenderSettings::on(Backend::Brute).spp(4)).film;
        let path = dir.join(format!("{format}.exr"));
        write_image(&film, &path, 0, desc.camera.film.pixel_format).unwrap();
        let channels = exr_channels(&path);
        let mut root: Vec<&str> = channels.keys().map(String::as_str).filter(|n| !n.contains('.')).collect();
        root.sort();
        assert_eq!(root, names, "{format}");
        let i = (6 * 16 + 8) as usize;
        let mut lit = 0;
        for (j, (x, y)) in (0..12u32).flat_map(|y| (0..16u32).map(move |x| (x, y))).enumerate() {
            let m = rgb.mean(x, y);
            let c = [m.x as f64, m.y as f64, m.z as f64];
            lit += (c[0] > 0.0) as u32;
            match format {
                "luminance" | "luminance_alpha" => {
                    assert!(is_published(channels["Y"][j], BT709_Y, c), "{format} ({x}, {y}): Y of {c:?}");
                }
                "xyz" | "xyza" => {
                    for (row, name) in IEC_SRGB_TO_XYZ.iter().zip(["X", "Y", "Z"]) {
                        assert!(is_published(channels[name][j], *row, c), "{format} ({x}, {y}): {name} of {c:?}");
                    }
                }
                _ => assert_eq!(channels["R"][j], m.x, "{format} ({x}, {y})"),
            }
        }
        assert!(lit >= 20, "{format}: only {lit} lit pixels");
        if let Some(a) = channels.get("A") {
            // The sphere covers the centre, nothing covers the corners.
            assert_eq!((a[i], a[0]), (1.0, 0.0), "{format}");
        }
        let png = dir.join(format!("{format}.png"));
        write_image(&film, &png, 0, desc.camera.film.pixel_format).unwrap();
        let decoded = image::open(&png).unwrap();
        let want = match format {
            "luminance" => image::ColorType::L8,
            "luminance_alpha" => image::ColorType::La8,
            "rgba" | "xyza" => image::ColorType::Rgba8,
            _ => image::ColorType::Rgb8,
        };
        assert_eq!(decoded.color(), want, "{format}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// The check above rejects the mistakes it names at the sphere's centre: Rec. 601's luma (ITU-R BT.601-7,
/// item 2.5.1), the XYZ matrix transposed, and its X and Z rows swapped.
#[test]
fn the_published_coefficient_check_rejects_near_misses() {
    let m = render_with(&sphere_scene("rgb"), &RenderSettings::on(Backend::Brute).spp(4)).film.mean(8, 6);
    let c = [m.x as f64, m.y as f64, m.z as f64];
    let combine = |w: [f64; 3]| (0..3).map(|i| w[i] * c[i]).sum::<f64>() as f32;
    assert!(is_published(combine(BT709_Y), BT709_Y, c), "the check rejects the published luminance");
    assert!(!is_published(combine([0.299, 0.587, 0.114]), BT709_Y, c), "Rec. 601 luma passes for {c:?}");
    let m3 = IEC_SRGB_TO_XYZ;
    for (k, row) in m3.iter().enumerate() {
        let transposed = [m3[0][k], m3[1][k], m3[2][k]];
        assert!(!is_published(combine(transposed), *row, c), "transposed row {k} passes for {c:?}");
    }
    assert!(!is_published(combine(m3[2]), m3[0], c), "Z's row passes as X for {c:?}");
    assert!(!is_published(combine(m3[0]), m3[2], c), "X's row passes as Z for {c:?}");
}

/// The same image always writes the same EXR file, byte for byte (the compressor works in parallel and must
/// not write the chunks in the order they finish): merged or resumed renders are compared as files.
#[test]
fn an_image_writes_the_same_exr_bytes_every_time() {
    let xml = r#"<scene version="3.0.0">
        <sensor type="perspective"><float name="fov" value="40"/>
            <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
            <film type="hdrfilm"><integer name="width" value="256"/><integer name="height" value="1024"/></film>
        </sensor>
        <shape type="sphere"><float name="radius" value="0.8"/></shape>
        <emitter type="point"><point name="position" value="0, 2, 4"/><rgb name="intensity" value="20"/></emitter>
        </scene>"#;
    let desc = load_scene_str(xml, Path::new("bytes.xml"), &[]).expect("scene");
    let film = render_with(&desc, &RenderSettings::on(Backend::Brute).spp(1)).film;
    let dir = std::env::temp_dir().join(format!("caustic_exr_bytes_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let first = dir.join("0.exr");
    write_image(&film, &first, 0, desc.camera.film.pixel_format).unwrap();
    let bytes = std::fs::read(&first).unwrap();
    for i in 1..8 {
        let path = dir.join(format!("{i}.exr"));
        write_image(&film, &path, 0, desc.camera.film.pixel_format).unwrap();
        assert!(std::fs::read(&path).unwrap() == bytes, "write {i} differs from the first");
    }
    std::fs::remove_dir_all(&dir).ok();
}
