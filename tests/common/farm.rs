//! Running `caustic` and the farm scripts (`scripts/farm`, `scripts/farm-task`) from tests: short fresh
//! directories, commands with a deadline, and a local Ray cluster stopped (by its PID) when dropped.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// The `caustic` binary of this build.
pub fn caustic() -> Command {
    Command::new(env!("CARGO_BIN_EXE_caustic"))
}

/// `scripts/NAME`, without a Ray address inherited from the environment.
pub fn script(name: &str) -> Command {
    let mut c = Command::new(Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts").join(name));
    c.env_remove("RAY_ADDRESS");
    c
}

/// A shipped scene file.
pub fn shipped_scene(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(name)
}

/// A fresh directory `/tmp/cr-PID-NAME`, short because Ray's sockets live below it (Unix socket paths
/// are limited to 107 bytes).
pub fn short_dir(name: &str) -> PathBuf {
    let d = PathBuf::from(format!("/tmp/cr-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// Waits for `child` at most `limit`; on time-out ends it (by its PID: SIGTERM, then SIGKILL 30 s later, so
/// that a farm stops its cluster) and panics with `what`.
pub fn wait_within(child: Child, limit: Duration, what: &str) -> Output {
    let pid = child.id();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(child.wait_with_output());
    });
    match rx.recv_timeout(limit) {
        Ok(out) => out.expect("wait for the child"),
        Err(_) => {
            let _ = Command::new("kill").args(["-TERM", &pid.to_string()]).status();
            if rx.recv_timeout(Duration::from_secs(30)).is_err() {
                let _ = Command::new("kill").args(["-KILL", &pid.to_string()]).status();
                let _ = rx.recv_timeout(Duration::from_secs(10));
            }
            panic!("{what}: still running after {} s, killed", limit.as_secs());
        }
    }
}

/// Runs `cmd` (outputs captured) for at most `limit`.
pub fn output_within(cmd: &mut Command, limit: Duration, what: &str) -> Output {
    let child = cmd.stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("start the command");
    wait_within(child, limit, what)
}

/// A local Ray cluster (`ray start --head --block` from `target/venv`), stopped by SIGTERM to that
/// process, then SIGKILL, when dropped, even when the test fails.
pub struct RayCluster {
    child: Child,
    /// `HOST:PORT`, for `scripts/farm --address`.
    pub address: String,
}

/// How long a cluster may take to serve: a deadline against a hung start, not a measure of speed (a head
/// node starts in a few seconds on an idle machine, well under a minute on a loaded one).
const CLUSTER_START: Duration = Duration::from_secs(600);

impl RayCluster {
    /// Starts a head node of `cpus` CPUs with its files under `dir`; waits until it serves.
    ///
    /// Ray picks its ports (`--port 0`: the GCS binds a free port itself and publishes it, as every other
    /// server of the node does by default), so no port is chosen here and given away before Ray binds it;
    /// the address is read from the file `ray start` writes in its temp dir (`ray_current_cluster`).
    pub fn start(dir: &Path, cpus: u32) -> RayCluster {
        let venv = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/venv/bin");
        let ray = venv.join("ray");
        assert!(ray.exists(), "{}: missing; run scripts/install-deps --farm", ray.display());
        let temp = dir.join("ray");
        let mut cmd = Command::new(&ray);
        cmd.args(["start", "--head", "--block", "--disable-usage-stats", "--include-dashboard=false"])
            .args(["--node-ip-address", "127.0.0.1", "--num-cpus", &cpus.to_string()])
            .args(["--port", "0", "--dashboard-agent-listen-port", "0"])
            .arg("--temp-dir")
            .arg(&temp)
            .env_remove("RAY_ADDRESS")
            .stdout(Stdio::null())
            .stderr(std::fs::File::create(dir.join("ray-start.log")).expect("log file"));
        let child = cmd.spawn().expect("start ray");
        let mut cluster = RayCluster { child, address: String::new() };
        let log = || std::fs::read_to_string(dir.join("ray-start.log")).unwrap_or_default();
        let start = Instant::now();
        loop {
            if let Some(status) = cluster.child.try_wait().expect("poll ray start") {
                panic!("ray start ended ({status}) before its cluster served:\n{}", log());
            }
            if cluster.address.is_empty() {
                let written = std::fs::read_to_string(temp.join("ray_current_cluster")).unwrap_or_default();
                cluster.address = written.trim().to_string();
            }
            if !cluster.address.is_empty() {
                let status = Command::new(venv.join("python"))
                    .args([
                        "-c",
                        "import ray, sys; ray.init(address=sys.argv[1], logging_level='ERROR'); ray.shutdown()",
                    ])
                    .arg(&cluster.address)
                    .env_remove("RAY_ADDRESS")
                    .stdout(Stdio::null())
                    .stderr(Stdio::null())
                    .status()
                    .expect("python");
                if status.success() {
                    return cluster;
                }
            }
            assert!(
                start.elapsed() < CLUSTER_START,
                "the Ray cluster did not serve within {CLUSTER_START:?}:\n{}",
                log()
            );
            std::thread::sleep(Duration::from_millis(500));
        }
    }
}

impl Drop for RayCluster {
    fn drop(&mut self) {
        let pid = self.child.id().to_string();
        let _ = Command::new("kill").args(["-TERM", &pid]).status();
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(40) {
            if self.child.try_wait().ok().flatten().is_some() {
                return;
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The processes (PID, command line) whose command line mentions `text`, but this one.
pub fn processes_mentioning(text: &str) -> Vec<(u32, String)> {
    let me = std::process::id();
    let Ok(entries) = std::fs::read_dir("/proc") else { return Vec::new() };
    entries
        .filter_map(|e| e.ok()?.file_name().to_str()?.parse::<u32>().ok())
        .filter(|&pid| pid != me)
        .filter_map(|pid| {
            let cmd = std::fs::read(format!("/proc/{pid}/cmdline")).ok()?;
            let cmd = String::from_utf8_lossy(&cmd).replace('\0', " ");
            cmd.contains(text).then_some((pid, cmd))
        })
        .collect()
}
