//! Scenes that need no caustic photons trace none: no specular surface, terms 4 and 5 off, zero photons,
//! no light, or casters that no light reaches.

use caustic::accel::Backend;
use caustic::geometry::{Quad, Shape};
use caustic::photon::{plan, trace_caustic_photons, ProgressiveCaustics, Skip};
use caustic::scene::builtin::{cornell_box, glass_sphere_caustic};
use caustic::scene::desc::{FiveTermDesc, SceneDesc, ShapeDesc};
use caustic::scene::render_scene::RenderScene;
use glam::Vec3;

fn skip_of(desc: &SceneDesc, params: &FiveTermDesc) -> Option<Skip> {
    let scene = RenderScene::build(desc, Backend::Brute).expect("scene");
    let pass = trace_caustic_photons(&scene, params, 0, 1);
    let skip = plan(&scene, params, 1).err();
    if skip.is_some() {
        assert_eq!((pass.emitted, pass.stored, pass.map.len()), (0, 0, 0), "{skip:?} but photons were traced");
        assert_eq!(pass.time, std::time::Duration::ZERO);
        assert_eq!(ProgressiveCaustics::new(&scene, params, 1).err(), skip);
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
    assert_eq!(skip_of(&glass, &FiveTermDesc { terms: 0b00111, ..params.clone() }), Some(Skip::TermOff));
    // Term 4 looks caustics up at diffuse surfaces seen through specular ones.
    assert_eq!(skip_of(&glass, &FiveTermDesc { terms: 0b01000, ..params.clone() }), None);
    assert_eq!(skip_of(&glass, &FiveTermDesc { caustic_photons: 0, ..params.clone() }), Some(Skip::NoPhotons));
    let mut dark = glass.clone();
    dark.shapes[2].emitter = None;
    assert_eq!(skip_of(&dark, &params), Some(Skip::NoLight));
    // A diffuse wall between the light and the sphere: the sphere is unreachable.
    let mut walled = glass.clone();
    let wall = Shape::Quad(Quad {
        origin: Vec3::new(-1.0, 0.0, -3.0),
        edge_u: Vec3::new(0.0, 3.0, 0.0),
        edge_v: Vec3::new(0.0, 0.0, 6.0),
    });
    walled.shapes.push(ShapeDesc { shape: wall, emitter: None, ..walled.shapes[0].clone() });
    assert_eq!(skip_of(&walled, &params), Some(Skip::Unreachable));
}
