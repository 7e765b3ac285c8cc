//! The film's output channels (`pixel_format`): luminance, XYZ and alpha, in EXR and PNG.

mod common;
use caustic::accel::Backend;
use caustic::color::{luminance, srgb_to_xyz};
use caustic::film::write_image;
use caustic::pipeline::RenderSettings;
use caustic::scene::desc::SceneDesc;
use caustic::scene::load_scene_str;
use common::render_with;
use std::collections::HashMap;
use std::path::Path;

/// A lit sphere filling the middle of an otherwise empty view.
fn sphere_scene(pixel_format: &str) -> SceneDesc {
    let xml = format!(
        r#"<scene version="3.0.0">
        <sensor type="perspective"><float name="fov" value="40"/>
            <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
            <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="12"/>
                <string name="pixel_format" value="{pixel_format}"/><rfilter type="box"/></film>
        </sensor>
        <shape type="sphere"><float name="radius" value="0.8"/></shape>
        <emitter type="point"><point name="position" value="0, 2, 4"/><rgb name="intensity" value="20"/></emitter>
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
        let c = rgb.mean(8, 6);
        match format {
            "luminance" | "luminance_alpha" => assert_eq!(channels["Y"][i], luminance(c)),
            "xyz" | "xyza" => assert_eq!(channels["Z"][i], srgb_to_xyz(c).z),
            _ => assert_eq!(channels["R"][i], c.x),
        }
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
