//! Renders the built-in Cornell box with the brute-force backend (a smoke test without scene files).
use caustic::accel::Backend;
use caustic::film::write_image;
use caustic::integrator::{FiveTerm, Integrator, PathTracer};
use caustic::render::{render, RenderOptions};
use caustic::scene::builtin::cornell_box;
use caustic::scene::desc::{FilterDesc, FiveTermDesc};
use caustic::scene::render_scene::RenderScene;
use std::sync::Arc;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let which = args.get(1).map(String::as_str).unwrap_or("fiveterm");
    let spp: u32 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(16);
    let desc = cornell_box(128, 128, spp);
    let scene = RenderScene::build(&desc, Backend::Brute).expect("scene");
    let it: Arc<dyn Integrator> = if which == "path" {
        Arc::new(PathTracer::new(-1, 5))
    } else {
        Arc::new(FiveTerm::new(FiveTermDesc::default(), None))
    };
    let opts = RenderOptions {
        spp,
        first_sample: 0,
        time_limit: None,
        seed: 1,
        sampler: desc.camera.sampler,
        antialias: true,
        filter: FilterDesc::Box,
        clamp: None,
    };
    let t = std::time::Instant::now();
    let (film, stats) = render(&scene, &mut |_| it.clone(), &opts, None);
    eprintln!("{which}: {:.2}s rays {} nan {}", t.elapsed().as_secs_f64(), stats.rays, stats.nan_samples);
    write_image(&film, std::path::Path::new(&format!("/tmp/builtin_{which}.png")), 0b11111).expect("write");
    write_image(&film, std::path::Path::new(&format!("/tmp/builtin_{which}.exr")), 0b11111).expect("write");
}
