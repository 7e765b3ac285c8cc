//! The firefly clamp is off by default and, when asked for, bounds every sample and says how many it cut.

mod common;
use caustic::accel::Backend;
use caustic::builtin::cornell_box;
use caustic::pipeline::RenderSettings;
use caustic::render::RenderOptions;

#[test]
fn clamp_bounds_samples_only_when_asked() {
    let mut desc = cornell_box(16, 16, 8);
    desc.camera.seed = 3;
    let render = |clamp| {
        let r = common::render_with(
            &desc,
            &RenderSettings {
                render: RenderOptions { clamp, ..RenderOptions::default() },
                ..RenderSettings::on(Backend::Brute)
            },
        );
        (r.film, r.stats)
    };
    let (free, s_free) = render(None);
    assert_eq!(s_free.clamped_samples, 0);
    // The light is seen directly: samples reach its radiance, 17.
    assert!(s_free.max_sample >= 17.0, "largest sample {}", s_free.max_sample);
    let (cut, s_cut) = render(Some(1.0));
    assert!(s_cut.clamped_samples > 0);
    assert_eq!(s_cut.max_sample, s_free.max_sample, "the gauge reports the value before the clamp");
    for y in 0..16 {
        for x in 0..16 {
            assert!(cut.mean(x, y).max_element() <= 1.0 + 1e-6, "({x}, {y}): {}", cut.mean(x, y));
            assert!(cut.mean(x, y).max_element() <= free.mean(x, y).max_element() + 1e-6);
        }
    }
}
