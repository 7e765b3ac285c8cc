//! An instanced scene renders as its flattened twin, the same shapes written one by one with the
//! instance's transform after their own (per-pixel Z-test between independent renders): with the path
//! tracer on every backend, and with the five-term integrator, whose caustic photons are aimed at the
//! mirror and glass spheres of the instances.
//!
//! The two scenes are not bit-identical: an instanced hit point is rebuilt in the group's space and mapped
//! to the world, a flattened one is rebuilt from vertices mapped once, so they differ in the last bits.

mod common;

use caustic::accel::Backend;
use caustic::integrator::FiveTermDesc;
use caustic::photon::plan;
use caustic::scene::desc::{IntegratorDesc, SceneDesc};
use caustic::scene::render_scene::RenderScene;
use common::{render_desc, z_test};

/// The shapes of the two groups, each with its own `to_world` (inside the group).
const BLOCKS: &[(&str, &str, &str)] = &[
    ("cube", "<scale value=\"0.5\"/>", "<bsdf type=\"diffuse\"><rgb name=\"reflectance\" value=\"0.8, 0.45, 0.15\"/></bsdf>"),
    (
        "rectangle",
        "<scale x=\"0.3\" y=\"0.6\"/><translate x=\"0.9\"/>",
        "<bsdf type=\"twosided\"><bsdf type=\"diffuse\"><rgb name=\"reflectance\" value=\"0.3, 0.75, 0.3\"/></bsdf></bsdf>",
    ),
];
const BALLS: &[(&str, &str, &str)] = &[
    ("sphere", "<scale value=\"0.4\"/>", "<bsdf type=\"dielectric\"/>"),
    (
        "sphere",
        "<scale value=\"0.25\"/><translate x=\"0.7\"/>",
        "<bsdf type=\"conductor\"><string name=\"material\" value=\"none\"/></bsdf>",
    ),
];
/// Placements: non-uniform scales for the blocks, similarities for the balls (a flattened sphere stays a
/// sphere only under those).
const BLOCK_PLACES: &[&str] = &[
    "<scale x=\"0.3\" y=\"0.15\" z=\"0.2\"/><rotate x=\"1\" angle=\"20\"/><rotate z=\"1\" angle=\"35\"/><translate value=\"0.0, 0.4, -0.45\"/>",
    "<scale x=\"0.15\" y=\"0.3\" z=\"0.15\"/><rotate y=\"1\" angle=\"30\"/><translate value=\"-0.55, 0.2, 0.2\"/>",
    "<scale x=\"0.2\" y=\"0.1\" z=\"0.3\"/><rotate y=\"1\" angle=\"-50\"/><translate value=\"0.55, 0.1, 0.1\"/>",
];
const BALL_PLACES: &[&str] = &[
    "<scale value=\"0.3\"/><rotate z=\"1\" angle=\"40\"/><translate value=\"-0.35, -0.1, 0.3\"/>",
    "<scale value=\"0.2\"/><rotate y=\"1\" angle=\"70\"/><translate value=\"0.3, 0.55, 0.4\"/>",
    "<scale value=\"0.25\"/><translate value=\"0.1, -0.25, 0.55\"/>",
];

fn shape((ty, own, bsdf): &(&str, &str, &str), place: &str) -> String {
    format!("<shape type=\"{ty}\"><transform name=\"to_world\">{own}{place}</transform>{bsdf}</shape>\n")
}

/// The room of `tests/scenes/` with the two groups placed three times each; instanced, or flattened.
fn scene(instanced: bool, places: usize, integrator: &str) -> SceneDesc {
    let mut body = String::new();
    for (id, shapes, at) in [("blocks", BLOCKS, BLOCK_PLACES), ("balls", BALLS, BALL_PLACES)] {
        if instanced {
            body += &format!("<shape type=\"shapegroup\" id=\"{id}\">\n");
            body.extend(shapes.iter().map(|s| shape(s, "")));
            body += "</shape>\n";
            for place in &at[..places] {
                body += &format!(
                    "<shape type=\"instance\"><ref id=\"{id}\"/><transform name=\"to_world\">{place}</transform></shape>\n"
                );
            }
        } else {
            body.extend(at[..places].iter().flat_map(|place| shapes.iter().map(|s| shape(s, place))));
        }
    }
    common::room_scene(&body, integrator, "instanced_twin.xml")
}

const PATH: &str = "<integrator type=\"path\"><integer name=\"max_depth\" value=\"6\"/></integrator>";

/// The path-traced Z-test's false-rejection rate per backend (Sidak over the channels in `z_test`), so a change
/// that only reshuffles the random streams trips the test with probability 3e-4 on three backends.
const ALPHA: f64 = 1e-4;

#[test]
fn path_traced_instances_render_as_their_flattened_twin() {
    let (inst, flat) = (scene(true, 3, PATH), scene(false, 3, PATH));
    assert_eq!((inst.groups.len(), inst.instances.len(), flat.instances.len()), (2, 6, 0));
    let missing = scene(true, 2, PATH);
    for backend in common::backends() {
        let a = render_desc(&inst, backend, 256, 1);
        let b = render_desc(&flat, backend, 256, 2);
        let z = z_test(&a, &b, ALPHA);
        println!("{backend}: {} channels, min p = {:.3e}, rejected {}", z.tests, z.min_p, z.rejected);
        assert_eq!(z.rejected, 0, "{backend}: {z:?}");
        if backend == Backend::Octree {
            // The test has power: the scene without its third placements is told apart.
            let c = render_desc(&missing, backend, 256, 3);
            assert!(z_test(&c, &b, ALPHA).rejected > 0, "the Z-test cannot tell a missing instance apart");
        }
    }
}

/// The five-term integrator with the same seed on both scenes: a photon map is shared by the samples of a
/// pass, so the per-pixel variance of term 5 understates its noise and a Z-test between independent seeds
/// rejects even two renders of one scene (3 of 3,600 channels here); with one seed the two renders draw the
/// same numbers and must agree closely, which a caster missed in the instances (its photons lost) would break.
#[test]
fn five_term_caustics_through_instances_match_the_flattened_twin() {
    let five = "<integrator type=\"fiveterm\"><integer name=\"caustic_photons\" value=\"20000\"/></integrator>";
    let (inst, flat) = (scene(true, 3, five), scene(false, 3, five));
    let backend = common::backends().pop().expect("a backend");
    // Every mirror and glass sphere of the instances is a caster, aimed at in world space.
    let params = FiveTermDesc::default();
    let casters =
        |d: &SceneDesc| plan(&RenderScene::build(d, backend).expect("scene"), &params.caustics(), 1).expect("casters");
    let (ci, cf) = (casters(&inst), casters(&flat));
    assert_eq!((ci.shapes.len(), cf.shapes.len()), (6, 6));
    assert!(ci.shapes.iter().all(|c| c.instance != caustic::geometry::NO_INSTANCE));
    let caustics = |d: &SceneDesc| {
        let mut d = d.clone();
        d.integrator = IntegratorDesc::new(FiveTermDesc { terms: 0b10000, caustic_photons: 20_000, ..params.clone() });
        d
    };
    let close = |a: &caustic::film::Film, b: &caustic::film::Film, what: &str| {
        let z = z_test(a, b, 0.01);
        let (ma, mb) = (common::image_mean(a), common::image_mean(b));
        let rel = ((ma - mb).abs() / mb.max(glam::Vec3::splat(1e-6))).max_element();
        println!(
            "{backend} {what}: {} channels, min p = {:.3e}, rejected {}, means {ma} and {mb}",
            z.tests, z.min_p, z.rejected
        );
        z.rejected == 0 && rel < 0.01
    };
    let a = render_desc(&inst, backend, 256, 1);
    let b = render_desc(&flat, backend, 256, 1);
    assert!(close(&a, &b, "five-term"), "the instanced five-term render differs from its twin");
    let (a5, b5) = (render_desc(&caustics(&inst), backend, 256, 1), render_desc(&caustics(&flat), backend, 256, 1));
    assert!(common::image_mean(&a5).max_element() > 1e-3, "the instances cast caustics");
    assert!(close(&a5, &b5, "term 5"), "the instanced caustics differ from the twin's");
    // The test has power: the caustics of a scene without the third placements are told apart.
    let c5 = render_desc(&caustics(&scene(true, 2, five)), backend, 256, 1);
    assert!(!close(&c5, &b5, "term 5 without the third placements"), "a missing caster goes unnoticed");
}
