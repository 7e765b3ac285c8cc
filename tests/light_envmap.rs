//! The `envmap` emitter: lookups against hand-computed texels, importance sampling against its pdf
//! (chi-square, and the pdf integrating to 1), a constant map in a white furnace, the image readers, and a
//! glass sphere's caustic under a map rendered from photons and by path tracing.

mod common;
use caustic::accel::Backend;
use caustic::bitmap::{self, Bitmap};
use caustic::color::Rgb;
use caustic::geometry::Geometry;
use caustic::integrator::FiveTermDesc;
use caustic::integrator::PathParams;
use caustic::light::{EnvMap, EnvTable, Light, LightContext, SceneSphere};
use caustic::loader::load_scene_str;
use caustic::scene::desc::IntegratorDesc;
use common::chi2::{run, sidak, Chi2Config};
use common::stats::{
    compare_renders, image_mean_variance, mean_and_variance, render_with_photons_of, traces_no_photons, welch_p,
    Batches, PixelNoise,
};
use common::{image_mean, render_desc};
use glam::{Mat3, Vec2, Vec3};
use std::f32::consts::PI;
use std::path::PathBuf;
use std::sync::Arc;

/// A scratch folder of this test binary.
fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("caustic-envmap-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch folder");
    dir
}

fn write_exr(path: &std::path::Path, w: usize, h: usize, f: impl Fn(usize, usize) -> Rgb + Sync) {
    exr::prelude::write_rgb_file(path, w, h, |x, y| {
        let c = f(x, y);
        (c.x, c.y, c.z)
    })
    .expect("exr written");
}

/// A 16x8 map: a dim sky, a bright 2x1 sun and a red patch.
fn sky() -> Bitmap {
    let (w, h) = (16u32, 8u32);
    let pixels = (0..h)
        .flat_map(|y| {
            (0..w).map(move |x| match (x, y) {
                (5..=6, 2) => Rgb::new(40.0, 35.0, 30.0),
                (12, 4) => Rgb::new(2.0, 0.1, 0.0),
                _ => Rgb::new(0.2, 0.3, 0.5) * (1.0 + y as f32 * 0.1),
            })
        })
        .collect();
    Bitmap { width: w, height: h, pixels }
}

/// Mitsuba's local direction of texture coordinates `(u, v)`.
fn uv_to_direction(u: f32, v: f32) -> Vec3 {
    let (theta, phi) = (PI * v, 2.0 * PI * u);
    Vec3::new(phi.sin() * theta.sin(), theta.cos(), -phi.cos() * theta.sin())
}

#[test]
fn lookups_return_texels_at_pixel_centres_and_interpolate_between_them() {
    let image = sky();
    let table = EnvTable::new(&image, 2.0);
    let (w, h) = (image.width as f32, image.height as f32);
    // Column x sits at u = (x + 1/2) / W, row y at v = y / (H - 1); the scale multiplies.
    for (x, y) in [(5, 2), (12, 4), (0, 1), (15, 6), (3, 0), (9, 7)] {
        let d = uv_to_direction((x as f32 + 0.5) / w, y as f32 / (h - 1.0));
        let got = table.eval(d);
        let want = 2.0 * image.at(x, y);
        assert!((got - want).abs().max_element() < 1e-4 * want.max_element().max(1.0), "({x}, {y}): {got} vs {want}");
    }
    // Half-way between two columns and two rows: the mean of the four texels.
    let d = uv_to_direction(6.0 / w, 2.5 / (h - 1.0));
    let want = 0.5 * (image.at(5, 2) + image.at(6, 2) + image.at(5, 3) + image.at(6, 3));
    assert!((table.eval(d) - want).abs().max_element() < 1e-3, "{} vs {want}", table.eval(d));
    // Periodic in u: between the last and the first column.
    let d = uv_to_direction(0.0, 3.0 / (h - 1.0));
    let want = 1.0 * (image.at(15, 3) + image.at(0, 3));
    assert!((table.eval(d) - want).abs().max_element() < 1e-4, "{} vs {want}", table.eval(d));
}

fn rotated(table: Arc<EnvTable>) -> EnvMap {
    let to_world = Mat3::from_rotation_y(0.7) * Mat3::from_rotation_x(-0.4);
    EnvMap { table, to_world, sphere: SceneSphere::default() }
}

#[test]
fn sampling_matches_the_pdf_which_integrates_to_one() {
    let env = rotated(Arc::new(EnvTable::new(&sky(), 1.0)));
    let geometry = Geometry::default();
    let cfg = Chi2Config { z_bins: 20, phi_bins: 40, samples: 2_000_000, cells: 12, ..Chi2Config::default() };
    let mut mismatched = 0usize;
    let mut sample = |_: f32, u: Vec2| {
        let s = env.sample_li(&geometry, &LightContext::default(), 0.5, u)?;
        let again = env.pdf_li(&Geometry::default(), &LightContext::default(), None, s.wi);
        if (again - s.pdf).abs() > 1e-3 * s.pdf {
            mismatched += 1;
        }
        Some(s.wi)
    };
    let result = run(&cfg, &mut sample, &|d| env.pdf_li(&Geometry::default(), &LightContext::default(), None, d))
        .expect("chi-square test runs");
    println!("{result:?}");
    assert!((result.pdf_integral - 1.0).abs() < 2e-3, "pdf integrates to {}", result.pdf_integral);
    assert!(result.p_value > sidak(0.01, 1), "p = {}", result.p_value);
    // Cell borders aside, the density a sample reports is the density of its direction.
    assert!(mismatched < cfg.samples / 1000, "{mismatched} samples report another pdf");

    // The test has power: sampling the unrotated map against the rotated pdf is rejected.
    let plain = EnvMap { to_world: Mat3::IDENTITY, ..env.clone() };
    let mut wrong = |_: f32, u: Vec2| plain.sample_li(&geometry, &LightContext::default(), 0.5, u).map(|s| s.wi);
    let bad = run(&cfg, &mut wrong, &|d| env.pdf_li(&Geometry::default(), &LightContext::default(), None, d));
    assert!(bad.map_or(true, |r| r.p_value < 1e-6), "a wrong sampler passes");
}

#[test]
fn a_black_map_has_no_power_and_no_samples() {
    let black = Bitmap { width: 4, height: 3, pixels: vec![Rgb::ZERO; 12] };
    let env = rotated(Arc::new(EnvTable::new(&black, 1.0)));
    assert_eq!(env.power(), Rgb::ZERO);
    assert!(env.sample_li(&Geometry::default(), &LightContext::default(), 0.5, Vec2::splat(0.3)).is_none());
    assert_eq!(env.pdf_li(&Geometry::default(), &LightContext::default(), None, Vec3::Y), 0.0);
    // A scene lit only by it renders black, with every integrator.
    let file = scratch().join("black.exr");
    write_exr(&file, 4, 3, |_, _| Rgb::ZERO);
    let xml = format!(
        r#"<scene version="3.0.0"><sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
  <emitter type="envmap"><string name="filename" value="{}"/></emitter><shape type="sphere"><point name="center" value="0, 0, 4"/></shape></scene>"#,
        file.display()
    );
    let mut desc = load_scene_str(&xml, &file, &[]).expect("scene loads");
    for integrator in [IntegratorDesc::new(PathParams::default()), IntegratorDesc::new(FiveTermDesc::default())] {
        desc.integrator = integrator;
        assert!(render_desc(&desc, Backend::Octree, 4, 1).beauty().iter().all(|p| *p == Rgb::ZERO));
    }
}

/// A white Lambertian sphere (albedo 1) under a map of constant radiance `L`: every path leaves the convex
/// sphere after one bounce, so every pixel, sphere or sky, is `L`; and the map renders as `constant` does.
#[test]
fn a_constant_map_in_a_white_furnace_gives_its_value_everywhere() {
    let file = scratch().join("grey.exr");
    let l = Rgb::new(0.6, 0.7, 0.8);
    write_exr(&file, 8, 5, |_, _| l);
    let scene = |emitter: &str| {
        format!(
            r#"<scene version="3.0.0">
  <sensor type="perspective"><float name="fov" value="30"/>
    <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
    <film type="hdrfilm"><integer name="width" value="12"/><integer name="height" value="12"/><rfilter type="box"/></film>
  </sensor>
  {emitter}
  <shape type="sphere"><bsdf type="diffuse"><rgb name="reflectance" value="1"/></bsdf></shape>
</scene>"#
        )
    };
    let envmap = format!(r#"<emitter type="envmap"><string name="filename" value="{}"/></emitter>"#, file.display());
    let constant = r#"<emitter type="constant"><rgb name="radiance" value="0.6, 0.7, 0.8"/></emitter>"#;
    // Per integrator: 5 sigma per pixel channel (432 two-sided tests at 5.7e-7), 4.5 sigma on the image mean
    // (3 at 6.8e-6) and the envmap-constant comparison at 1e-4: 3.7e-4 of false rejection, 1.1e-3 for all
    // three. The sphere traces no photons (checked): samples and box-filtered pixels are independent.
    for integrator in common::light_integrators() {
        let mut desc = load_scene_str(&scene(&envmap), &file, &[]).expect("scene loads");
        desc.integrator = integrator.clone();
        assert!(traces_no_photons(&desc));
        let film = render_desc(&desc, Backend::Octree, 64, 1);
        for y in 0..12 {
            for x in 0..12 {
                let (p, sigma) = (film.mean(x, y), (film.variance(x, y) / 64.0).powf(0.5));
                let within = (p - l).abs().cmple(5.0 * sigma + Vec3::splat(1e-4)).all();
                assert!(within, "{integrator:?} ({x}, {y}): {p} +- {sigma}");
            }
        }
        let (m, var) = (image_mean(&film), image_mean_variance(&film));
        for c in 0..3 {
            assert!((m[c] - l[c]).abs() as f64 <= 4.5 * var[c].sqrt() + 1e-5, "{integrator:?}: mean {m} +- {var:?}");
        }
        let mut twin = load_scene_str(&scene(constant), &file, &[]).expect("scene loads");
        twin.integrator = desc.integrator.clone();
        let z = compare_renders(
            &Batches { films: vec![film] },
            &Batches { films: vec![render_desc(&twin, Backend::Octree, 64, 2)] },
            PixelNoise::Samples,
            1e-4,
            None,
        );
        assert!(!z.rejects(), "{integrator:?}: envmap and constant differ: {z:?}");
    }
}

#[test]
fn readers_decode_exr_hdr_and_srgb_png_to_the_same_linear_pixels() {
    let dir = scratch();
    let (w, h) = (5u32, 3u32);
    let value = |x: u32, y: u32| Rgb::new(0.1 + 0.2 * x as f32, 0.05 * (y + 1) as f32, 0.9 - 0.1 * x as f32);
    write_exr(&dir.join("a.exr"), w as usize, h as usize, |x, y| value(x as u32, y as u32));
    let hdr: Vec<image::Rgb<f32>> =
        (0..h).flat_map(|y| (0..w).map(move |x| image::Rgb(value(x, y).to_array()))).collect();
    let out = std::fs::File::create(dir.join("a.hdr")).expect("hdr file");
    image::codecs::hdr::HdrEncoder::new(out).encode(&hdr, w as usize, h as usize).expect("hdr written");
    let bytes: Vec<u8> = (0..h)
        .flat_map(|y| (0..w).flat_map(move |x| value(x, y).to_array().map(|c| (c * 255.0).round() as u8)))
        .collect();
    image::RgbImage::from_raw(w, h, bytes.clone()).expect("png").save(dir.join("a.png")).expect("png written");
    let rgb8 = image::RgbImage::from_raw(w, h, bytes.clone()).expect("image");
    for ext in ["tga", "bmp", "jpg"] {
        rgb8.save(dir.join(format!("a.{ext}"))).expect("written");
    }
    let exr = bitmap::read(&dir.join("a.exr")).expect("exr read");
    let hdr = bitmap::read(&dir.join("a.hdr")).expect("hdr read");
    let png = bitmap::read(&dir.join("a.png")).expect("png read");
    for img in [&exr, &hdr, &png] {
        assert_eq!((img.width, img.height), (w, h));
    }
    for y in 0..h {
        for x in 0..w {
            let v = value(x, y);
            assert_eq!(exr.at(x, y), v);
            assert!((hdr.at(x, y) - v).abs().max_element() < 0.01 * v.max_element(), "hdr {}", hdr.at(x, y));
            let i = 3 * (y * w + x) as usize;
            let srgb = Rgb::new(bytes[i] as f32, bytes[i + 1] as f32, bytes[i + 2] as f32) / 255.0;
            let linear = Rgb::new(
                bitmap::srgb_to_linear(srgb.x),
                bitmap::srgb_to_linear(srgb.y),
                bitmap::srgb_to_linear(srgb.z),
            );
            assert!((png.at(x, y) - linear).abs().max_element() < 1e-6, "png {} vs {linear}", png.at(x, y));
        }
    }
    // TGA (known by its extension) and BMP hold the same bytes; JPEG about them (lossy, chroma subsampled).
    for (ext, tolerance) in [("tga", 1e-6), ("bmp", 1e-6), ("jpg", 0.15)] {
        let img = bitmap::read(&dir.join(format!("a.{ext}"))).unwrap_or_else(|e| panic!("{ext}: {e}"));
        let worst = img.pixels.iter().zip(&png.pixels).map(|(a, b)| (*a - *b).abs().max_element()).fold(0.0, f32::max);
        assert!(worst < tolerance, "{ext}: {worst}");
    }
    // sRGB decoding: 0.5 encodes about 0.214 of linear light.
    assert!((bitmap::srgb_to_linear(0.5) - 0.214_04).abs() < 1e-4);
}

/// The glass sphere on a floor under a map with a broad bright sun (`scale` multiplies the map), rendered
/// by `integrator`.
fn sun_scene(file: &std::path::Path, scale: f32, integrator: IntegratorDesc) -> caustic::scene::desc::SceneDesc {
    let xml = format!(
        r#"<scene version="3.0.0">
  <sensor type="perspective"><float name="fov" value="40"/>
    <transform name="to_world"><lookat origin="0, 3, 3" target="-0.4, 0, 0" up="0, 1, 0"/></transform>
    <film type="hdrfilm"><integer name="width" value="20"/><integer name="height" value="20"/><rfilter type="box"/></film>
  </sensor>
  <emitter type="envmap"><string name="filename" value="{}"/><float name="scale" value="{scale}"/></emitter>
  <shape type="rectangle">
    <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf>
  </shape>
  <shape type="sphere"><point name="center" value="0, 0.5, 0"/><float name="radius" value="0.5"/>
    <bsdf type="dielectric"/></shape>
</scene>"#,
        file.display()
    );
    let mut desc = load_scene_str(&xml, file, &[]).expect("scene loads");
    desc.integrator = integrator;
    desc
}

/// False-rejection rate of the caustic check: 1e-4 (its region test and its per-pixel and image-mean
/// family at half of it each, Sidak).
const CAUSTIC_ALPHA: f64 = 1e-4;

/// The caustic check of `five` (16 batches of one photon pass each) against the path tracer (16 batches of
/// 64 samples) over `region`: Welch's t on the region's batch means (red channel), and per pixel channel
/// and image mean on batch means too, since the five-term pixels share each pass's photons (their own
/// variance would understate the noise). `Err` when rejected.
fn caustic_verdict(five: &Batches, path: &Batches, region: &[(u32, u32)]) -> Result<String, String> {
    let level = sidak(CAUSTIC_ALPHA, 2);
    let mean =
        |f: &caustic::film::Film| region.iter().map(|&(x, y)| f.mean(x, y).x as f64).sum::<f64>() / region.len() as f64;
    let (qa, qb) = (five.values(mean), path.values(mean));
    let p = welch_p(&qa, &qb);
    let image = compare_renders(five, path, PixelNoise::Batches, level, None);
    let (ma, mb) = (mean_and_variance(&qa), mean_and_variance(&qb));
    let note = format!(
        "caustic region ({} px): five-term {:.4} +- {:.4}, path {:.4} +- {:.4}, p = {p:.2e}; {image:?}",
        region.len(),
        ma.0,
        ma.1.sqrt(),
        mb.0,
        mb.1.sqrt()
    );
    if p < level || image.rejects() {
        Err(note)
    } else {
        Ok(note)
    }
}

/// A glass sphere on a floor under a map with a broad bright sun: the five-term integrator, whose caustic
/// comes from photons emitted by the map, agrees with the path tracer on the image and on the caustic; a
/// map 2% too bright is rejected.
#[test]
fn a_glass_sphere_under_a_map_casts_its_caustic_from_photons() {
    let file = scratch().join("sun.exr");
    // A sun 15 degrees wide at 45 degrees from the zenith, over a faint sky: the ball (focal length 1.5 radii
    // from its centre) focuses it on the floor beside itself.
    write_exr(&file, 32, 17, |x, y| {
        let d = uv_to_direction((x as f32 + 0.5) / 32.0, y as f32 / 16.0);
        let sun = Vec3::new(1.0, 1.0, 0.0).normalize();
        if d.dot(sun) > (7.5f32).to_radians().cos() {
            Rgb::splat(30.0)
        } else {
            Rgb::splat(0.05)
        }
    });
    let five_term = || IntegratorDesc::new(FiveTermDesc::default());
    let five = sun_scene(&file, 1.0, five_term());
    let path =
        Batches::render(&sun_scene(&file, 1.0, IntegratorDesc::new(PathParams::default())), Backend::Octree, 16, 64, 2);
    // The caustic region, from an independent render of term 5 alone (its own seed): the pixels where the
    // map's photons give more than a tenth of the peak.
    let region: Vec<(u32, u32)> = {
        let only = FiveTermDesc { terms: 0b10000, ..FiveTermDesc::default() };
        let t5 = render_desc(&sun_scene(&file, 1.0, IntegratorDesc::new(only)), Backend::Octree, 32, 3);
        let px: Vec<(u32, u32)> = (0..20).flat_map(|y| (0..20).map(move |x| (x, y))).collect();
        let peak = px.iter().map(|&(x, y)| t5.mean(x, y).x).fold(0.0, f32::max);
        assert!(peak > 1.0, "no caustic from the map's photons: brightest {peak}");
        px.into_iter().filter(|&(x, y)| t5.mean(x, y).x > 0.1 * peak).collect()
    };
    assert!(region.len() >= 4, "the caustic covers {} pixels", region.len());
    let batches = |desc: &caustic::scene::desc::SceneDesc, photons: &caustic::scene::desc::SceneDesc| Batches {
        films: (0..16).map(|k| render_with_photons_of(desc, photons, 16 * k, 16, 1)).collect(),
    };
    let verdict = caustic_verdict(&batches(&five, &five), &path, &region);
    println!("{verdict:?}");
    assert!(verdict.is_ok(), "{verdict:?}");
    let bright = sun_scene(&file, 1.02, five_term());
    let mutant = caustic_verdict(&batches(&bright, &bright), &path, &region);
    println!("map 2% too bright: {mutant:?}");
    assert!(mutant.is_err(), "a map 2% too bright passes: {mutant:?}");
    // A photon flux 3% off is beyond this check: the region's mean carries 2.5% of noise from the
    // five-term batches and 5.5% from the path tracer's (measured), so caustic_render checks that mutant,
    // against a reference cropped to its caustic.
}
