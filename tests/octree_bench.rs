//! The accelerator benchmark runs end to end on tiny settings (no timing is checked: the numbers of a
//! 10k-ray run on a shared machine mean nothing).

use caustic::bench::{accel_bench, format_markdown, AccelBenchOptions};

#[test]
fn bench_runs_on_tiny_settings() {
    let dir = env!("CARGO_MANIFEST_DIR");
    let opts = AccelBenchOptions {
        meshes: vec![
            format!("{dir}/scenes/meshes/suzanne.obj").into(),
            format!("{dir}/scenes/meshes/bunny.obj").into(),
        ],
        rays: 10_000,
        repetitions: 1,
        brute: true,
        seed: 3,
    };
    let rows = accel_bench(&opts).expect("bench runs");
    let pools = if rayon::current_num_threads() > 1 { 2 } else { 1 };
    // Octree and brute force on both meshes (Embree rows come on top when it is built).
    assert!(rows.len() >= 2 * 2 * pools, "{} rows", rows.len());
    for r in &rows {
        let rates = [r.closest_coherent, r.closest_incoherent, r.occluded_coherent, r.occluded_incoherent];
        assert!(rates.iter().all(|x| x.is_finite() && *x > 0.0) && r.build_ms >= 0.0, "{r:?}");
    }
    assert!(rows.iter().any(|r| r.backend == "octree" && r.memory_bytes.is_some_and(|m| m > 0)));
    let table = format_markdown(&rows);
    println!("{table}");
    assert_eq!(table.lines().filter(|l| l.starts_with("| ") && !l.starts_with("| mesh")).count(), rows.len());
    let missing = AccelBenchOptions { meshes: vec!["no/such/mesh.obj".into()], ..opts };
    assert!(accel_bench(&missing).is_err());
}
