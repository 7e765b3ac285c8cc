//! `mask`, `null` and two-faced `twosided`: a fully transparent mask and a null surface render as if absent
//! (per-pixel Z-test against the room without them), an opaque mask as its nested BSDF, partial opacity
//! scales `f`, and a two-sided BSDF with two faces shows the second from behind.

mod common;

use caustic::bsdf::{Bsdf, Lambertian, Lobes, Null, ShadingPoint, Transport, TwoSided};
use common::{render_desc, room_scene, z_test};
use glam::{Vec2, Vec3};
use std::f32::consts::PI;
use std::sync::Arc;

const PATH: &str = "<integrator type=\"path\"><integer name=\"max_depth\" value=\"-1\"/></integrator>";

/// The Z-tests' false-rejection rate per comparison (Sidak over the channels in `z_test`): a correct BSDF fails a
/// run with probability 3e-4 over the three transparent cases, whatever seeds a change of the random streams
/// hands them.
const ALPHA: f64 = 1e-4;

/// A square between the camera and the room, facing the camera, with `bsdf`.
fn pane(bsdf: &str) -> String {
    format!(
        "<shape type=\"rectangle\"><transform name=\"to_world\"><scale value=\"0.6\"/><translate z=\"1.2\"/></transform>{bsdf}</shape>"
    )
}

#[test]
fn transparent_surfaces_render_as_if_absent() {
    let empty = room_scene("", PATH, "mask_empty.xml");
    let reference = render_desc(&empty, caustic::accel::Backend::Octree, 256, 1);
    let diffuse = "<bsdf type=\"diffuse\"><rgb name=\"reflectance\" value=\"0.9, 0.2, 0.2\"/></bsdf>";
    for (name, bsdf) in [
        ("mask 0", format!("<bsdf type=\"mask\"><float name=\"opacity\" value=\"0\"/>{diffuse}</bsdf>")),
        ("null", "<bsdf type=\"null\"/>".to_string()),
        ("twosided null", "<bsdf type=\"twosided\"><bsdf type=\"null\"/></bsdf>".to_string()),
    ] {
        let desc = room_scene(&pane(&bsdf), PATH, "mask_pane.xml");
        let img = render_desc(&desc, caustic::accel::Backend::Octree, 256, 2);
        let z = z_test(&img, &reference, ALPHA);
        println!("{name}: {} channels, min p = {:.3e}, rejected {}", z.tests, z.min_p, z.rejected);
        assert_eq!(z.rejected, 0, "{name}: {z:?}");
    }
    // The test can tell a pane apart: half opaque, and fully opaque (which is its nested BSDF).
    for opacity in ["0.5", "1"] {
        let bsdf = format!("<bsdf type=\"mask\"><float name=\"opacity\" value=\"{opacity}\"/>{diffuse}</bsdf>");
        let img = render_desc(&room_scene(&pane(&bsdf), PATH, "mask_pane.xml"), caustic::accel::Backend::Octree, 64, 2);
        assert!(z_test(&img, &reference, ALPHA).rejected > 0, "opacity {opacity} looks like no pane");
    }
}

#[test]
fn opacity_scales_the_nested_bsdf() {
    let xml = r#"<scene version="3.0.0"><sensor type="perspective"/>
        <shape type="sphere"><bsdf type="mask"><float name="opacity" value="0.3"/><bsdf type="diffuse"/></bsdf></shape>
        <shape type="sphere"><bsdf type="mask"><bsdf type="diffuse"/></bsdf></shape>
        <shape type="sphere"><bsdf type="twosided"><bsdf type="diffuse"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.2, 0.3"/></bsdf></bsdf></shape>
    </scene>"#;
    let desc = caustic::loader::load_scene_str(xml, std::path::Path::new("mask.xml"), &[]).expect("scene loads");
    let b = |i: usize| desc.bsdfs[desc.shapes[i].bsdf].clone();
    let (wo, wi) = (Vec3::new(0.0, 0.6, 0.8), Vec3::new(0.3, 0.0, 0.9).normalize());
    assert!(
        (b(0).eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL) - Vec3::splat(0.3 * 0.5 / PI)).abs().max_element() < 1e-7
    );
    // Mitsuba's default opacity is 0.5.
    assert!((b(1).eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL) - Vec3::splat(0.25 / PI)).abs().max_element() < 1e-7);
    assert_eq!(b(0).lobes(), Lobes::DIFFUSE | Lobes::SPECULAR_TRANSMISSION);
    // The null part: straight through, weight 1, chosen with probability 1 - opacity.
    let s = b(0)
        .sample(&ShadingPoint::ZERO, wo, 0.5, Vec2::splat(0.5), Lobes::ALL, Transport::Radiance)
        .expect("null sample");
    assert_eq!((s.wi, s.weight, s.lobe), (-wo, Vec3::ONE, Lobes::SPECULAR_TRANSMISSION));
    assert!((s.pdf - 0.7).abs() < 1e-6);
    // Two faces: the second BSDF from behind.
    let back = Vec3::new(0.1, 0.2, 0.3) / PI;
    assert!((b(2).eval(&ShadingPoint::ZERO, -wo, -wi, Lobes::ALL) - back).abs().max_element() < 1e-7);
    assert!((b(2).eval(&ShadingPoint::ZERO, wo, wi, Lobes::ALL) - Vec3::splat(0.5 / PI)).abs().max_element() < 1e-7);
    let s = b(2)
        .sample(&ShadingPoint::ZERO, -wo, 0.5, Vec2::splat(0.3), Lobes::ALL, Transport::Radiance)
        .expect("back sample");
    assert!(s.wi.z < 0.0 && (s.weight - back * PI).abs().max_element() < 1e-6);
}

#[test]
fn null_passes_everything_and_only_under_its_lobe() {
    let n = Null;
    for wo in [Vec3::Z, Vec3::new(0.6, 0.0, -0.8), Vec3::new(0.0, 0.8, 0.6)] {
        let s = n.sample(&ShadingPoint::ZERO, wo, 0.3, Vec2::ZERO, Lobes::ALL, Transport::Importance).expect("through");
        assert_eq!((s.wi, s.weight, s.pdf, s.eta), (-wo, Vec3::ONE, 1.0, 1.0));
        assert!(n
            .sample(
                &ShadingPoint::ZERO,
                wo,
                0.3,
                Vec2::ZERO,
                Lobes::SPECULAR_REFLECTION | Lobes::DIFFUSE,
                Transport::Radiance
            )
            .is_none());
        assert_eq!(n.eval(&ShadingPoint::ZERO, wo, -wo, Lobes::ALL), Vec3::ZERO);
    }
    let two = TwoSided::with_back(Arc::new(Lambertian::new(Vec3::ONE)), Arc::new(Null));
    assert_eq!(two.lobes(), Lobes::DIFFUSE | Lobes::SPECULAR_TRANSMISSION);
}
