//! Scenes that need no caustic photons trace none: no specular surface, terms 4 and 5 off, zero photons,
//! no light, or casters that no light reaches. Forced (`--no-skip photons`), the pass is traced and the
//! image is bit-identical; term 4 alone still gets the photon map it shares with term 5.

mod common;
use caustic::accel::Backend;
use caustic::builtin::{cornell_box, glass_sphere_caustic};
use caustic::geometry::{Quad, Shape};
use caustic::integrator::{DeepCaustics, FiveTermDesc};
use caustic::photon::{plan, plan_with, trace_caustic_photons, ProgressiveCaustics, Skip};
use caustic::pipeline::RenderSettings;
use caustic::scene::desc::{IntegratorDesc, SceneDesc, ShapeDesc};
use caustic::scene::render_scene::RenderScene;
use caustic::skip::{SkipKind, SkipSet};
use glam::Vec3;
use std::path::Path;

fn skip_of(desc: &SceneDesc, params: &FiveTermDesc) -> Option<Skip> {
    let scene = RenderScene::build(desc, Backend::Brute).expect("scene");
    let pass = trace_caustic_photons(&scene, &params.caustics(), 0, 1);
    let skip = plan(&scene, &params.caustics(), 1).err();
    if skip.is_some() {
        assert_eq!((pass.emitted, pass.stored, pass.map.len()), (0, 0, 0), "{skip:?} but photons were traced");
        assert_eq!(pass.time, std::time::Duration::ZERO);
        assert_eq!(ProgressiveCaustics::new(&scene, &params.caustics(), 1).err(), skip);
    } else {
        assert!(pass.emitted > 0 && pass.stored > 0);
    }
    skip
}

#[test]
fn scenes_without_caustics_trace_no_photons() {
    let params = FiveTermDesc { caustic_photons: 10_000, ..Default::default() };
    assert_eq!(skip_of(&cornell_box(8, 8, 1), &params), Some(Skip::NoSpecular));
    let glass = glass_sphere_caustic(8, 8, 1);
    assert_eq!(skip_of(&glass, &params), None);
    assert_eq!(skip_of(&glass, &FiveTermDesc { terms: 0b00011, ..params.clone() }), Some(Skip::TermOff));
    // Term 3 looks caustics up at its diffuse vertices, unless they are traced.
    assert_eq!(skip_of(&glass, &FiveTermDesc { terms: 0b00111, ..params.clone() }), None);
    let traced = FiveTermDesc { terms: 0b00111, deep_caustics: DeepCaustics::Traced, ..params.clone() };
    assert_eq!(skip_of(&glass, &traced), Some(Skip::TermOff));
    // Term 4 looks caustics up at diffuse surfaces seen through specular ones.
    assert_eq!(skip_of(&glass, &FiveTermDesc { terms: 0b01000, ..params.clone() }), None);
    assert_eq!(skip_of(&glass, &FiveTermDesc { caustic_photons: 0, ..params.clone() }), Some(Skip::NoPhotons));
    let mut dark = glass.clone();
    dark.shapes[2].emitter = None;
    assert_eq!(skip_of(&dark, &params), Some(Skip::NoLight));
    assert_eq!(skip_of(&walled(&glass), &params), Some(Skip::Unreachable));
}

/// The glass sphere scene with a diffuse wall between the light and the sphere: a caster no light reaches.
fn walled(glass: &SceneDesc) -> SceneDesc {
    let mut walled = glass.clone();
    let wall = Shape::Quad(Quad {
        origin: Vec3::new(-1.0, 0.0, -3.0),
        edge_u: Vec3::new(0.0, 3.0, 0.0),
        edge_v: Vec3::new(0.0, 0.0, 6.0),
    });
    walled.shapes.push(ShapeDesc { shape: wall, emitter: None, ..walled.shapes[0].clone() });
    walled
}

#[test]
fn a_forced_photon_pass_is_traced_where_it_can_be() {
    let params = FiveTermDesc { caustic_photons: 4_000, ..Default::default() };
    let glass = glass_sphere_caustic(8, 8, 1);
    let plan_of = |desc: &SceneDesc, p: &FiveTermDesc| {
        let scene = RenderScene::build(desc, Backend::Brute).expect("scene");
        plan_with(&scene, &p.caustics(), 1, true)
            .map(|(casters, aim)| (casters.shapes.iter().map(|c| c.shape).collect::<Vec<_>>(), aim))
    };
    assert_eq!(plan_of(&cornell_box(8, 8, 1), &params), Ok((vec![], false)), "no caster: the whole lobe");
    assert_eq!(plan_of(&walled(&glass), &params), Ok((vec![1], true)), "unreachable casters are aimed at");
    assert_eq!(plan_of(&glass, &FiveTermDesc { terms: 0b00011, ..params.clone() }), Ok((vec![1], true)));
    assert_eq!(plan_of(&glass, &FiveTermDesc { caustic_photons: 0, ..params.clone() }), Err(Skip::NoPhotons));
    // Without a caster the forced pass emits photons and stores none.
    let scene = RenderScene::build(&cornell_box(8, 8, 1), Backend::Brute).expect("scene");
    let forced = ProgressiveCaustics::with_force(&scene, &params.caustics(), 1, true).expect("forced");
    let (map, traced) = forced.pass(&scene, 0);
    assert_eq!((traced.emitted, traced.stored, map.map.len()), (4_000, 0, 0));
}

/// Renders `spp` samples of `desc` with the five-term `params`, the photon pass forced when `force`.
fn render_caustics(desc: &SceneDesc, params: &FiveTermDesc, force: bool, spp: u32) -> caustic::film::Film {
    let mut desc = desc.clone();
    desc.integrator = IntegratorDesc::new(params.clone());
    desc.camera.seed = 5;
    let no_skip = if force { SkipSet::NONE.with(SkipKind::PhotonPass) } else { SkipSet::NONE };
    let settings = RenderSettings::on(Backend::Brute).spp(spp).no_skip(no_skip);
    common::render_with(&desc, &settings).film
}

#[test]
fn a_forced_photon_pass_without_casters_leaves_the_image_bit_identical() {
    let desc = cornell_box(12, 12, 1);
    let params = FiveTermDesc { caustic_photons: 4_000, ..Default::default() };
    let scene = RenderScene::build(&desc, Backend::Brute).expect("scene");
    assert_eq!(ProgressiveCaustics::new(&scene, &params.caustics(), 5).err(), Some(Skip::NoSpecular));
    assert!(ProgressiveCaustics::with_force(&scene, &params.caustics(), 5, true).is_ok(), "the forced pass runs");
    let skipped = render_caustics(&desc, &params, false, 20);
    let forced = render_caustics(&desc, &params, true, 20);
    for y in 0..12 {
        for x in 0..12 {
            for g in 0..5 {
                assert_eq!(skipped.group_mean(x, y, g), forced.group_mean(x, y, g), "({x}, {y}) term {}", g + 1);
            }
        }
    }
}

#[test]
fn term_4_alone_equals_term_4_of_the_full_render() {
    // scenes/cornell.xml: the mirror sphere shows the caustic of the glass sphere, a term-4 path E S D S L.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/cornell.xml");
    let defines = [("res_x", "16"), ("res_y", "12")].map(|(k, v)| (k.to_string(), v.to_string()));
    let desc = caustic::loader::load_scene(&path, &defines).expect("cornell.xml");
    let Some(base) = desc.integrator.get::<FiveTermDesc>() else { panic!("a five-term scene") };
    let full = FiveTermDesc { caustic_photons: 20_000, ..base.clone() };
    let alone = FiveTermDesc { terms: 0b01000, ..full.clone() };
    let a = render_caustics(&desc, &full, false, 16);
    let b = render_caustics(&desc, &alone, false, 16);
    let mut caustic_pixels = 0;
    for y in 0..12 {
        for x in 0..12 {
            assert_eq!(a.group_mean(x, y, 3), b.group_mean(x, y, 3), "term 4 at ({x}, {y})");
            caustic_pixels += (a.group_mean(x, y, 3) != Default::default()) as u32;
        }
    }
    assert!(caustic_pixels > 0, "term 4 is empty: the comparison would prove nothing");
}

/// Photons landing on a surface that reflects nothing are not stored (they would only crowd the k nearest
/// photons of the surfaces around it): with a black floor under the glass sphere the map stays empty and
/// every photon is counted as wasted; with the grey floor they are stored.
#[test]
fn photons_on_black_surfaces_are_not_stored() {
    let params = FiveTermDesc { caustic_photons: 20_000, ..Default::default() };
    let grey = glass_sphere_caustic(8, 8, 1);
    let mut black = grey.clone();
    black.bsdfs[0] = std::sync::Arc::new(caustic::bsdf::Lambertian::new(Vec3::ZERO));
    let pass = |desc: &SceneDesc| {
        let scene = RenderScene::build(desc, Backend::Brute).expect("scene");
        trace_caustic_photons(&scene, &params.caustics(), 0, 1)
    };
    let (g, b) = (pass(&grey), pass(&black));
    assert!(g.stored > 1000, "grey floor: {} stored", g.stored);
    assert_eq!((b.stored, b.map.len()), (0, 0), "black floor");
    assert_eq!((b.emitted, b.wasted), (g.emitted, g.emitted), "every photon wasted on the black floor");
}
