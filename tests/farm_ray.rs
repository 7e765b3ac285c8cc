//! `scripts/farm` on a local Ray cluster and `scripts/farm-task` run as a Slurm array would run it: the
//! merged image equals the single-process render byte for byte, also when a worker process is killed mid-run.
//! The Ray tests need Ray in target/venv (`scripts/install-deps --farm`, which `scripts/test` runs); they
//! run one at a time, each within a deadline, and stop every cluster they start.

mod common;

use common::farm::{
    caustic, farm, fiveterm, ok, output_within, path, processes_mentioning, script, shipped_scene, short_dir, single,
    wait_within, RayCluster, FARM_DEADLINE, RAY,
};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// The PID files of the farm's task runs: (chunk, worker PID, caustic PID).
fn runs(pids: &Path) -> Vec<(u32, u32, u32)> {
    let mut v: Vec<(u32, u32, u32)> = std::fs::read_dir(pids)
        .map(|es| {
            es.filter_map(|e| {
                let name = e.ok()?.file_name().into_string().ok()?;
                let mut it = name.strip_prefix("chunk-")?.split('.').map(|s| s.parse::<u32>().ok());
                Some((it.next()??, it.next()??, it.next()??))
            })
            .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

fn alive(pid: u32) -> bool {
    std::fs::read_to_string(format!("/proc/{pid}/stat")).is_ok_and(|s| !s.contains(") Z "))
}

/// A `caustic` (a shell script before the real binary) that holds the first run of the chunk of samples
/// `held` in flight: it makes the folder `marker` (at most one run can) and waits as `sleep`, which the death
/// of its worker kills (the farm's PR_SET_PDEATHSIG outlives exec). Every other run is the real binary.
fn holding_caustic(d: &Path, held: &str, marker: &Path) -> String {
    let fake = d.join("holding-caustic");
    let body = format!(
        "#!/bin/sh\ncase \"$*\" in *\"--samples {held} \"*) mkdir {} 2>/dev/null && exec sleep 3600;; esac\nexec {} \"$@\"\n",
        marker.display(),
        env!("CARGO_BIN_EXE_caustic")
    );
    std::fs::write(&fake, body).expect("write the holding caustic");
    let _ = Command::new("chmod").arg("+x").arg(&fake).status();
    fake.display().to_string()
}

#[test]
fn ray_farm_survives_a_killed_worker_bit_identical() {
    let _one = RAY.lock().unwrap_or_else(|e| e.into_inner());
    let d = short_dir("kill");
    let (spp, chunks, chunk) = (128, 5, 1);
    // The chunk's samples, as scripts/farm_common.py's chunk_range cuts them (25..51).
    let held = format!("{}..{}", chunk * spp / chunks, (chunk + 1) * spp / chunks);
    let expected = single(&d, &fiveterm(), spp, "single.exr");
    let cluster = RayCluster::start(&d, 2);
    let pids = d.join("pids");
    std::fs::create_dir_all(&pids).expect("pid dir");
    let marker = d.join("held");
    let fake = holding_caustic(&d, &held, &marker);
    let flags = ["--address", &cluster.address, "--pid-dir", "pids", "--caustic", &fake];
    let mut child = cluster
        .client_env(&mut farm(&d, spp, chunks, "farm.exr", &flags, &fiveterm()))
        .current_dir(&d)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start the farm");
    // Wait for the held run of the chunk (it waits until its worker dies, so it is in flight whatever the
    // machine's speed), then kill that worker by its PID. The deadline only ends a farm that hangs.
    let start = Instant::now();
    let (worker, caustic) = loop {
        if let Some(&(_, worker, caustic)) = runs(&pids).iter().find(|r| r.0 == chunk && alive(r.2)) {
            if marker.exists() {
                break (worker, caustic);
            }
        }
        if child.try_wait().expect("poll the farm").is_some() {
            let out = wait_within(child, FARM_DEADLINE, "scripts/farm");
            panic!("the farm ended before chunk {chunk} was held:\n{}", String::from_utf8_lossy(&out.stderr));
        }
        assert!(start.elapsed() < FARM_DEADLINE, "chunk {chunk} was not started within {FARM_DEADLINE:?}");
        std::thread::sleep(Duration::from_millis(50));
    };
    let _ = Command::new("kill").args(["-KILL", &worker.to_string()]).status();
    let out = wait_within(child, FARM_DEADLINE, "scripts/farm");
    ok(&out, "scripts/farm");
    let all = runs(&pids);
    assert!(
        all.iter().any(|r| r.0 == chunk && r.1 != worker),
        "chunk {chunk} was not run again after its worker {worker} was killed: {all:?}"
    );
    assert_eq!(all.iter().filter(|r| r.0 != chunk).count(), chunks as usize - 1, "runs of the other chunks: {all:?}");
    assert!(!alive(caustic), "the killed worker's caustic ({caustic}) outlived it");
    let merged = std::fs::read(d.join("farm.exr")).expect("the farm's image");
    assert!(merged == expected, "the farm's image differs from the single render");
    drop(cluster);
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn ray_farm_on_its_own_local_cluster_bit_identical_and_stopped() {
    let _one = RAY.lock().unwrap_or_else(|e| e.into_inner());
    let d = short_dir("local");
    let expected = single(&d, &path(), 24, "single.png");
    let stats = d.join("farm.json").display().to_string();
    let out = output_within(
        &mut farm(&d, 24, 3, "farm.png", &["--workers", "2", "--stats-json", &stats], &path()),
        FARM_DEADLINE,
        "scripts/farm",
    );
    let leaked = processes_mentioning(&d.display().to_string());
    for (pid, _) in &leaked {
        let _ = Command::new("kill").args(["-KILL", &pid.to_string()]).status();
    }
    ok(&out, "scripts/farm");
    assert!(leaked.is_empty(), "processes of the farm's cluster outlived it: {leaked:?}");
    assert!(std::fs::read(d.join("farm.png")).expect("the farm's image") == expected, "the farm's PNG differs");
    let stats: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("farm.json")).expect("stats")).expect("json");
    assert_eq!(stats["chunks"], 3);
    assert!(stats["part_seconds_sum"].as_f64().is_some_and(|s| s > 0.0), "no part seconds: {stats}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn farm_refuses_bad_arguments_before_starting_ray() {
    let d = short_dir("refuse");
    let cases: [(&[&str], &[&str], &str); 4] = [
        (&["--chunks", "0"], &[], "--chunks"),
        (&["--chunks", "25"], &[], "--chunks"),
        (&["--chunks", "2"], &["--spp", "4"], "--spp"),
        (&["--chunks", "2"], &["--samples", "0..3"], "--samples"),
    ];
    for (flags, options, word) in cases {
        let mut c = script("farm");
        c.arg(shipped_scene("cornell.xml")).args(["--spp", "24", "-o"]).arg(d.join("x.exr")).args(flags);
        let o = output_within(c.arg("--").args(options), FARM_DEADLINE, "scripts/farm");
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{flags:?} -- {options:?} accepted");
        assert!(stderr.contains(word), "{flags:?} -- {options:?}: no \"{word}\" in {stderr}");
    }
    let o = output_within(
        script("farm")
            .arg(d.join("missing.xml"))
            .args(["--spp", "4", "--chunks", "2", "--caustic", env!("CARGO_BIN_EXE_caustic"), "-o"])
            .arg(d.join("x.exr")),
        FARM_DEADLINE,
        "scripts/farm",
    );
    assert!(!o.status.success(), "a missing scene accepted");
    assert!(String::from_utf8_lossy(&o.stderr).contains("missing.xml"), "the message does not name the scene");
    assert!(!d.join("x.exr").exists());
    let _ = std::fs::remove_dir_all(&d);
}

/// `scripts/farm-task` for chunk `index` (given by `var`) of a `chunks`-chunk render into `parts`.
fn farm_task(parts: &Path, spp: u32, chunks: u32, var: Option<(&str, String)>) -> Output {
    let mut c = script("farm-task");
    c.arg(shipped_scene("cornell.xml"))
        .args(["--spp", &spp.to_string(), "--chunks", &chunks.to_string(), "--parts"])
        .arg(parts)
        .arg("--caustic")
        .arg(env!("CARGO_BIN_EXE_caustic"))
        .env_remove("SLURM_ARRAY_TASK_ID")
        .env_remove("JOB_COMPLETION_INDEX")
        .env_remove("SLURM_CPUS_PER_TASK")
        .arg("--")
        .args(fiveterm());
    if let Some((name, value)) = var {
        c.env(name, value);
    }
    output_within(&mut c, FARM_DEADLINE, "scripts/farm-task")
}

#[test]
fn slurm_array_tasks_merge_bit_identical() {
    let d = short_dir("slurm");
    let (spp, chunks) = (64, 6);
    let expected = single(&d, &fiveterm(), spp, "single.exr");
    let parts = d.join("parts");
    // As `sbatch --array=0-5` runs it: one task per index, in any order.
    for i in [3, 0, 5, 1, 4, 2] {
        ok(&farm_task(&parts, spp, chunks, Some(("SLURM_ARRAY_TASK_ID", i.to_string()))), "farm-task");
    }
    let mut files: Vec<PathBuf> = std::fs::read_dir(&parts).expect("parts").map(|e| e.expect("entry").path()).collect();
    files.sort();
    assert_eq!(files.len(), chunks as usize, "{files:?}");
    let merged = d.join("merged.exr");
    ok(&caustic().arg("merge").arg(&merged).args(&files).arg("--quiet").output().expect("merge"), "merge");
    assert!(std::fs::read(&merged).expect("merged") == expected, "the array's image differs from the single render");
    // A Kubernetes indexed Job's task writes the same chunk.
    std::fs::remove_file(&files[2]).expect("remove a part");
    ok(&farm_task(&parts, spp, chunks, Some(("JOB_COMPLETION_INDEX", "2".into()))), "farm-task");
    assert!(files[2].exists(), "the indexed Job's task wrote no part");
    // No index, an index past the chunks, a bad value: refused, naming the problem.
    for (var, word) in [(None, "SLURM_ARRAY_TASK_ID"), (Some("6"), "chunk 6"), (Some("x"), "not a chunk index")] {
        let o = farm_task(&parts, spp, chunks, var.map(|v| ("SLURM_ARRAY_TASK_ID", v.to_string())));
        assert!(!o.status.success(), "{var:?} accepted");
        assert!(String::from_utf8_lossy(&o.stderr).contains(word), "{var:?}: no \"{word}\"");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn ray_farm_names_a_failing_chunk_and_writes_no_image() {
    let _one = RAY.lock().unwrap_or_else(|e| e.into_inner());
    let d = short_dir("fail");
    // A caustic that fails the chunk of samples 8..16, and is read where it is (--shared-fs).
    let fake = d.join("fake-caustic");
    let body = format!(
        "#!/bin/sh\ncase \"$*\" in *\"--samples 8..16\"*) echo 'caustic: error: disk full' >&2; exit 1;; esac\nexec {} \"$@\"\n",
        env!("CARGO_BIN_EXE_caustic")
    );
    std::fs::write(&fake, body).expect("write the fake caustic");
    let _ = Command::new("chmod").arg("+x").arg(&fake).status();
    let fake = fake.display().to_string();
    // The last --caustic counts.
    let flags = ["--workers", "2", "--shared-fs", "--retries", "1", "--caustic", &fake];
    let o = output_within(&mut farm(&d, 32, 4, "farm.exr", &flags, &path()), FARM_DEADLINE, "scripts/farm");
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "a failing chunk was not reported");
    assert!(stderr.contains("chunk 1 (samples 8..16) failed") && stderr.contains("disk full"), "{stderr}");
    assert!(!d.join("farm.exr").exists(), "an image was written");
    let _ = std::fs::remove_dir_all(&d);
}
