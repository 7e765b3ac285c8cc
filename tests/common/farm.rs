//! Running `caustic` and the farm scripts (`scripts/farm`, `scripts/farm-task`) from tests: short fresh
//! directories, commands with a deadline, the renders the farm tests compare, and a local Ray cluster (on
//! loopback, with a token unless asked otherwise) stopped (by its PID) when dropped.

use std::io::{Read, Write};
use std::os::unix::fs::OpenOptionsExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// One Ray cluster at a time: the machine has two cores.
pub static RAY: Mutex<()> = Mutex::new(());

/// How long a render, a farm or a farm task may run: a deadline against a hang, not a measure of speed
/// (each finishes in well under a minute on an idle machine, a few minutes on a loaded one).
pub const FARM_DEADLINE: Duration = Duration::from_secs(900);

/// The variables that choose a Ray token, removed from every Ray command here: a test's token is its own.
const TOKEN_VARIABLES: [&str; 3] = ["RAY_AUTH_TOKEN", "RAY_AUTH_TOKEN_PATH", "RAY_ENABLE_K8S_TOKEN_AUTH"];

/// Ray's one-machine mode (`scripts/farm_cluster.py`'s `LOOPBACK_ONLY`): a node started on 127.0.0.1 keeps
/// that address, and so does a client given a loopback GCS address (Ray replaces both by the machine's
/// address otherwise).
const LOOPBACK_ONLY: (&str, &str) = ("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0");

/// The `caustic` binary of this build.
pub fn caustic() -> Command {
    Command::new(env!("CARGO_BIN_EXE_caustic"))
}

/// `scripts/NAME`, without a Ray address or token inherited from the environment.
pub fn script(name: &str) -> Command {
    let mut c = Command::new(Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts").join(name));
    c.env_remove("RAY_ADDRESS");
    for v in TOKEN_VARIABLES {
        c.env_remove(v);
    }
    c
}

/// The Python of `target/venv`, where Ray is.
pub fn venv_python() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("target/venv/bin/python")
}

/// The options of the five-term renders (the farm's `-- ...`): a small Cornell box whose chunk boundaries
/// cut photon passes.
pub fn fiveterm() -> Vec<String> {
    [
        "-D",
        "res_x=64",
        "-D",
        "res_y=48",
        "--integrator",
        "fiveterm",
        "--photons",
        "20000",
        "--backend",
        super::cli_backend(),
    ]
    .map(String::from)
    .to_vec()
}

/// The options of the path-traced renders: a smaller Cornell box.
pub fn path() -> Vec<String> {
    ["-D", "res_x=32", "-D", "res_y=24", "--integrator", "path", "--backend", super::cli_backend()]
        .map(String::from)
        .to_vec()
}

/// Panics with both outputs unless `out` is a success.
pub fn ok(out: &Output, what: &str) {
    assert!(
        out.status.success(),
        "{what} failed ({}):\n{}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// `caustic render` of the whole Cornell box in one process, into `d/out`; returns the file's bytes.
pub fn single(d: &Path, options: &[String], spp: u32, out: &str) -> Vec<u8> {
    let file = d.join(out);
    let o = output_within(
        caustic()
            .arg("render")
            .arg(shipped_scene("cornell.xml"))
            .args(options)
            .args(["--spp", &spp.to_string()])
            .args(["--quiet", "-o"])
            .arg(&file),
        FARM_DEADLINE,
        "caustic render",
    );
    ok(&o, "caustic render");
    std::fs::read(&file).expect("the single render")
}

/// `scripts/farm` with `flags`, rendering the Cornell box with `options` at `spp` into `d/out`, its
/// temporary files (a local cluster's among them) below `d`.
pub fn farm(d: &Path, spp: u32, chunks: u32, out: &str, flags: &[&str], options: &[String]) -> Command {
    let mut c = script("farm");
    c.arg(shipped_scene("cornell.xml"))
        .args(["--spp", &spp.to_string(), "--chunks", &chunks.to_string(), "-o"])
        .arg(d.join(out))
        .arg("--caustic")
        .arg(env!("CARGO_BIN_EXE_caustic"))
        .args(flags)
        .arg("--")
        .args(options)
        .env("TMPDIR", d);
    c
}

/// A fresh random token (64 hex digits, as Ray writes them) in the file `path`, readable by its owner only.
pub fn write_token(path: &Path) {
    let mut bytes = [0u8; 32];
    std::fs::File::open("/dev/urandom").and_then(|mut f| f.read_exact(&mut bytes)).expect("/dev/urandom");
    let hex: String = bytes.iter().map(|b| format!("{b:02x}")).collect();
    let mut f = std::fs::OpenOptions::new().write(true).create_new(true).mode(0o600).open(path).expect("token");
    f.write_all(hex.as_bytes()).expect("write the token");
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

/// Sets `cmd`'s Ray authentication: the token of the file `token`, or none (`RAY_AUTH_MODE=disabled`).
pub fn auth_env<'a>(cmd: &'a mut Command, token: Option<&Path>) -> &'a mut Command {
    for v in TOKEN_VARIABLES {
        cmd.env_remove(v);
    }
    match token {
        Some(token) => cmd.env("RAY_AUTH_MODE", "token").env("RAY_AUTH_TOKEN_PATH", token),
        None => cmd.env("RAY_AUTH_MODE", "disabled"),
    }
}

/// A local Ray cluster (`ray start --head --block` from `target/venv`) on loopback, stopped by SIGTERM to
/// that process, then SIGKILL, when dropped, even when the test fails.
pub struct RayCluster {
    child: Child,
    /// `HOST:PORT`, for `scripts/farm --address`.
    pub address: String,
    /// The file of the token the cluster requires (`RAY_AUTH_TOKEN_PATH` of its clients), if it requires one.
    pub token: Option<PathBuf>,
}

/// How long a cluster may take to serve: a deadline against a hung start, not a measure of speed (a head
/// node starts in a few seconds on an idle machine, well under a minute on a loaded one).
const CLUSTER_START: Duration = Duration::from_secs(600);

impl RayCluster {
    /// Starts a head node of `cpus` CPUs with its files under `dir`, requiring the token of `dir/auth_token`
    /// (`RAY_AUTH_MODE=token`); waits until it serves.
    pub fn start(dir: &Path, cpus: u32) -> RayCluster {
        let token = dir.join("auth_token");
        write_token(&token);
        RayCluster::launch(dir, cpus, Some(token))
    }

    /// Starts a head node as [`RayCluster::start`] does, but one that lets in any client
    /// (`RAY_AUTH_MODE=disabled`).
    pub fn start_without_token(dir: &Path, cpus: u32) -> RayCluster {
        RayCluster::launch(dir, cpus, None)
    }

    /// Sets the variables under which a client of this cluster authenticates (or, without a token, does not).
    pub fn client_env<'a>(&self, cmd: &'a mut Command) -> &'a mut Command {
        auth_env(cmd, self.token.as_deref())
    }

    /// Starts the head node; [`LOOPBACK_ONLY`] keeps its node address 127.0.0.1, so its servers listen on
    /// loopback only.
    ///
    /// Ray picks its ports (`--port 0`: the GCS binds a free port itself and publishes it, as every other
    /// server of the node does by default), so no port is chosen here and given away before Ray binds it;
    /// the address is read from the file `ray start` writes in its temp dir (`ray_current_cluster`).
    fn launch(dir: &Path, cpus: u32, token: Option<PathBuf>) -> RayCluster {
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
            .env(LOOPBACK_ONLY.0, LOOPBACK_ONLY.1)
            .stdout(Stdio::null())
            .stderr(std::fs::File::create(dir.join("ray-start.log")).expect("log file"));
        auth_env(&mut cmd, token.as_deref());
        let child = cmd.spawn().expect("start ray");
        let mut cluster = RayCluster { child, address: String::new(), token };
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
                let mut check = Command::new(venv.join("python"));
                check
                    .args([
                        "-c",
                        "import ray, sys; ray.init(address=sys.argv[1], logging_level='ERROR'); ray.shutdown()",
                    ])
                    .arg(&cluster.address)
                    .env_remove("RAY_ADDRESS")
                    .env(LOOPBACK_ONLY.0, LOOPBACK_ONLY.1);
                // A client that cannot reach the GCS retries on its own: it too has the cluster's deadline.
                let left = CLUSTER_START.saturating_sub(start.elapsed());
                if output_within(cluster.client_env(&mut check), left, "a client of the new Ray cluster")
                    .status
                    .success()
                {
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
