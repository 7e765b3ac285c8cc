//! Who can reach the farm's Ray cluster: the local cluster `scripts/farm` starts listens on loopback only and
//! refuses clients without the token it made for the run (which goes with its work folder), and the farm
//! joins a cluster given by `--address` that lets in clients without a token only with `--insecure-cluster`.
//! Needs Ray in target/venv (`scripts/install-deps --farm`); each command runs within a deadline.

mod common;

use common::farm::{
    auth_env, farm, ok, output_within, path, processes_mentioning, short_dir, single, venv_python, wait_within,
    RayCluster, FARM_DEADLINE, RAY,
};
use common::sockets::{listeners, process_tree, Listener};
use std::net::{TcpListener, UdpSocket};
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A client that sends what `RAY_AUTH_*` say to the GCS at argv[1] and reads its key list: exit 0 when let
/// in, 3 when refused for its token, 2 on any other error.
const CLIENT: &str = "
import sys
from ray._raylet import GcsClient
from ray.exceptions import AuthenticationError
try:
    GcsClient(address=sys.argv[1]).internal_kv_keys(b'', None, timeout=30)
except AuthenticationError:
    sys.exit(3)
except Exception as e:
    sys.exit(f'{type(e).__name__}: {e}')
";

/// The exit code of [`CLIENT`] against `address` with the token of the file `token` (`RAY_AUTH_MODE=token`),
/// or with none (`disabled`), `HOME` being `home` so that no `~/.ray/auth_token` is read.
fn client(address: &str, token: Option<&Path>, home: &Path) -> i32 {
    let mut c = Command::new(venv_python());
    c.args(["-c", CLIENT, address]).env("HOME", home).env_remove("RAY_ADDRESS");
    let out = output_within(auth_env(&mut c, token), FARM_DEADLINE, "a Ray client");
    out.status.code().unwrap_or(-1)
}

/// A `caustic` (a shell script before the real binary) whose run of the samples `held` makes the folder
/// `marker` and waits for the file `release` before it renders; every other run is the real binary.
fn waiting_caustic(d: &Path, held: &str, marker: &Path, release: &Path) -> String {
    let fake = d.join("waiting-caustic");
    let body = format!(
        "#!/bin/sh\ncase \"$*\" in *\"--samples {held} \"*) mkdir {} 2>/dev/null; \
         while [ ! -e {} ]; do sleep 0.05; done;; esac\nexec {} \"$@\"\n",
        marker.display(),
        release.display(),
        env!("CARGO_BIN_EXE_caustic")
    );
    std::fs::write(&fake, body).expect("write the waiting caustic");
    std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).expect("chmod");
    fake.display().to_string()
}

/// The farm's work folder below `d` (`tempfile.mkdtemp(prefix="cf-")` with `TMPDIR=d`), once it exists.
fn work_folder(d: &Path) -> Option<PathBuf> {
    std::fs::read_dir(d)
        .ok()?
        .flatten()
        .map(|e| e.path())
        .find(|p| p.is_dir() && p.file_name().and_then(|n| n.to_str()).is_some_and(|n| n.starts_with("cf-")))
}

#[test]
fn the_socket_reader_sees_listeners_beyond_loopback() {
    // The check of the farm test, on sockets whose addresses are known: it must be able to fail.
    let wide = TcpListener::bind("0.0.0.0:0").expect("bind 0.0.0.0");
    let local = TcpListener::bind("127.0.0.1:0").expect("bind 127.0.0.1");
    let udp = UdpSocket::bind("0.0.0.0:0").expect("bind udp");
    let v6 = TcpListener::bind("[::1]:0").ok();
    let found = listeners(&[std::process::id()]);
    let port = |l: &TcpListener| l.local_addr().expect("address").port();
    let at = |table: &str, p: u16| found.iter().find(|l| l.table.starts_with(table) && l.port == p);
    let wide_seen = at("tcp", port(&wide)).expect("the 0.0.0.0 listener is not seen");
    assert!(!wide_seen.is_loopback(), "0.0.0.0 taken for loopback: {wide_seen:?}");
    let local_seen = at("tcp", port(&local)).expect("the 127.0.0.1 listener is not seen");
    assert!(local_seen.is_loopback(), "127.0.0.1 not taken for loopback: {local_seen:?}");
    let udp_seen = at("udp", udp.local_addr().expect("address").port()).expect("the UDP socket is not seen");
    assert!(!udp_seen.is_loopback(), "a UDP socket on 0.0.0.0 taken for loopback: {udp_seen:?}");
    if let Some(v6) = &v6 {
        assert!(at("tcp6", port(v6)).expect("the [::1] listener is not seen").is_loopback());
    }
}

#[test]
fn local_farm_listens_on_loopback_only_and_refuses_clients_without_its_token() {
    let _one = RAY.lock().unwrap_or_else(|e| e.into_inner());
    let d = short_dir("auth");
    let expected = single(&d, &path(), 24, "single.png");
    let (marker, release) = (d.join("held"), d.join("release"));
    // Chunk 1 of 3 (samples 8..16) waits: the cluster is up, with a task in flight, while it is examined.
    let fake = waiting_caustic(&d, "8..16", &marker, &release);
    let flags = ["--workers", "2", "--caustic", &fake];
    let child = farm(&d, 24, 3, "farm.png", &flags, &path())
        .env("HOME", &d)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start the farm");
    let farm_pid = child.id();
    let start = Instant::now();
    while !marker.exists() {
        assert!(start.elapsed() < FARM_DEADLINE, "chunk 1 was not started within {FARM_DEADLINE:?}");
        std::thread::sleep(Duration::from_millis(50));
    }
    let release_farm = || std::fs::write(&release, b"").expect("release the chunk");
    let mut pids = process_tree(farm_pid);
    pids.extend(processes_mentioning(&d.display().to_string()).into_iter().map(|(pid, _)| pid));
    pids.sort_unstable();
    pids.dedup();
    let found = listeners(&pids);
    let wide: Vec<&Listener> = found.iter().filter(|l| !l.is_loopback()).collect();
    let gcs = found.iter().find(|l| l.name == "gcs_server" && l.table.starts_with("tcp")).cloned();
    let work = work_folder(&d).expect("the farm's work folder");
    let token = work.join("auth_token");
    let mode = std::fs::metadata(&token).map(|m| m.permissions().mode() & 0o777);
    let verdicts = gcs.as_ref().map(|g| {
        let address = format!("{}:{}", g.ip.to_canonical(), g.port);
        let wrong = d.join("wrong_token");
        common::farm::write_token(&wrong);
        [client(&address, None, &d), client(&address, Some(&wrong), &d), client(&address, Some(&token), &d)]
    });
    release_farm();
    let out = wait_within(child, FARM_DEADLINE, "scripts/farm");
    let leaked = processes_mentioning(&d.display().to_string());
    for (pid, _) in &leaked {
        let _ = Command::new("kill").args(["-KILL", &pid.to_string()]).status();
    }
    ok(&out, "scripts/farm");
    assert!(wide.is_empty(), "the farm's processes listen beyond loopback: {wide:?}");
    let gcs = gcs.unwrap_or_else(|| panic!("no gcs_server among the farm's listeners: {found:?}"));
    // The servers the check must have seen (`comm` keeps 15 bytes: `ray::render_chunk` is `ray::render_chu`).
    for name in ["raylet", "ray::render_chu"] {
        assert!(found.iter().any(|l| l.name == name), "no {name} among the farm's listeners: {found:?}");
    }
    assert_eq!(mode.ok(), Some(0o600), "the token file {} is not the owner's alone", token.display());
    let [none, wrong, right] = verdicts.expect("the clients ran");
    assert_eq!(none, 3, "a client without a token was not refused for it by the GCS at {gcs:?}");
    assert_eq!(wrong, 3, "a client with a wrong token was not refused for it");
    assert_eq!(right, 0, "a client with the farm's token was refused: the refusals above prove nothing");
    assert!(!work.exists(), "the farm's work folder (and its token) outlived it");
    assert!(!d.join(".ray/auth_token").exists(), "the farm left a token in its HOME (~/.ray/auth_token)");
    assert!(leaked.is_empty(), "processes of the farm's cluster outlived it: {leaked:?}");
    assert!(std::fs::read(d.join("farm.png")).expect("the farm's image") == expected, "the farm's PNG differs");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn farm_joins_a_cluster_without_token_only_when_told_it_is_insecure() {
    let _one = RAY.lock().unwrap_or_else(|e| e.into_inner());
    let d = short_dir("insecure");
    let expected = single(&d, &path(), 16, "single.png");
    let cluster = RayCluster::start_without_token(&d, 2);
    let address = ["--address", cluster.address.as_str()];
    let refused = output_within(&mut farm(&d, 16, 2, "refused.png", &address, &path()), FARM_DEADLINE, "farm");
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(!refused.status.success(), "the farm used a cluster that lets anyone in");
    assert!(stderr.contains("without a token") && stderr.contains("--insecure-cluster"), "{stderr}");
    assert!(!d.join("refused.png").exists(), "an image was written");
    let flags = ["--address", cluster.address.as_str(), "--insecure-cluster"];
    let out = output_within(&mut farm(&d, 16, 2, "farm.png", &flags, &path()), FARM_DEADLINE, "scripts/farm");
    ok(&out, "scripts/farm --insecure-cluster");
    assert!(std::fs::read(d.join("farm.png")).expect("the farm's image") == expected, "the farm's PNG differs");
    drop(cluster);
    // Without --address there is no cluster to be insecure about.
    let o = output_within(&mut farm(&d, 16, 2, "x.png", &["--insecure-cluster"], &path()), FARM_DEADLINE, "farm");
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("--insecure-cluster"));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn farm_without_the_token_of_a_cluster_that_requires_one_is_refused() {
    let _one = RAY.lock().unwrap_or_else(|e| e.into_inner());
    let d = short_dir("notoken");
    let cluster = RayCluster::start(&d, 2);
    let address = ["--address", cluster.address.as_str()];
    // HOME=d: no ~/.ray/auth_token of this machine's user is read.
    let o = output_within(farm(&d, 16, 2, "x.png", &address, &path()).env("HOME", &d), FARM_DEADLINE, "scripts/farm");
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "the farm joined a token cluster without its token");
    assert!(stderr.contains("RAY_AUTH_TOKEN"), "the message does not say how to give the token: {stderr}");
    assert!(!d.join("x.png").exists(), "an image was written");
    drop(cluster);
    let _ = std::fs::remove_dir_all(&d);
}
