//! The firefly clamp is off by default and, when asked for, bounds every sample and says how many it cut.

use caustic::accel::Backend;
use caustic::integrator::{FiveTerm, Integrator};
use caustic::render::{render, RenderOptions};
use caustic::scene::builtin::cornell_box;
use caustic::scene::desc::{FilterDesc, FiveTermDesc};
use caustic::scene::render_scene::RenderScene;
use std::sync::Arc;

#[test]
fn clamp_bounds_samples_only_when_asked() {
    let desc = cornell_box(16, 16, 0);
    let scene = RenderScene::build(&desc, Backend::Brute).expect("scene");
    let it: Arc<dyn Integrator> = Arc::new(FiveTerm::new(FiveTermDesc::default(), None));
    let opts = |clamp| RenderOptions {
        spp: 8,
        first_sample: 0,
        time_limit: None,
        seed: 3,
        sampler: caustic::sampler::SamplerKind::Independent,
        antialias: true,
        filter: FilterDesc::Box,
        clamp,
    };
    let (free, s_free) = render(&scene, &mut |_| it.clone(), &opts(None), None);
    assert_eq!(s_free.clamped_samples, 0);
    // The light is seen directly: samples reach its radiance, 17.
    assert!(s_free.max_sample >= 17.0, "largest sample {}", s_free.max_sample);
    let (cut, s_cut) = render(&scene, &mut |_| it.clone(), &opts(Some(1.0)), None);
    assert!(s_cut.clamped_samples > 0);
    assert_eq!(s_cut.max_sample, s_free.max_sample, "the gauge reports the value before the clamp");
    for y in 0..16 {
        for x in 0..16 {
            assert!(cut.mean(x, y).max_element() <= 1.0 + 1e-6, "({x}, {y}): {}", cut.mean(x, y));
            assert!(cut.mean(x, y).max_element() <= free.mean(x, y).max_element() + 1e-6);
        }
    }
}
