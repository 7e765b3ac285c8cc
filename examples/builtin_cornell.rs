//! Renders the built-in Cornell box with the brute-force backend (a smoke test without scene files):
//! `cargo run --example builtin_cornell -- [fiveterm|path] [SPP]` writes /tmp/builtin_*.png and .exr.
use caustic::accel::Backend;
use caustic::builtin::cornell_box;
use caustic::film::write_image;
use caustic::integrator::PathParams;
use caustic::pipeline::{render, RenderSettings};
use caustic::scene::desc::IntegratorDesc;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let which = args.get(1).map(String::as_str).unwrap_or("fiveterm");
    let spp: u32 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(16);
    let mut desc = cornell_box(128, 128, spp);
    desc.camera.seed = 1;
    if which == "path" {
        desc.integrator = IntegratorDesc::new(PathParams::default());
    }
    let t = std::time::Instant::now();
    let r = render(&desc, &RenderSettings::on(Backend::Brute), None).expect("render");
    eprintln!("{which}: {:.2}s rays {} nan {}", t.elapsed().as_secs_f64(), r.stats.rays, r.stats.nan_samples);
    for ext in ["png", "exr"] {
        write_image(
            &r.film,
            std::path::Path::new(&format!("/tmp/builtin_{which}.{ext}")),
            0b11111,
            desc.camera.film.pixel_format,
        )
        .expect("write");
    }
}
