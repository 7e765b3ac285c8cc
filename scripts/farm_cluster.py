"""Who may use scripts/farm's Ray cluster: the environment of a private local cluster (loopback only, token
authentication with a token made for the run) and the check that a cluster given by --address requires a
token. Ray runs whatever code a client sends it, so a cluster that lets anyone in lets anyone run commands as
the user who started it (https://docs.ray.io/en/latest/ray-security/index.html). Standard library only: Ray is
imported only by the probe's own process."""
import ipaddress, os, secrets, socket, subprocess, sys

# Token authentication (RAY_AUTH_MODE=token) is in Ray 2.52.0 and later.
RAY_FLOOR = (2, 52)

# Ray's one-machine mode (its default on macOS and Windows): the node address of a loopback host stays
# 127.0.0.1, where Ray otherwise replaces it by the machine's own address (and binds its servers to every
# interface); a client given a loopback GCS address then also keeps it.
LOOPBACK_ONLY = {"RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER": "0"}

# Variables that choose a token; a private cluster's token is the one made for it, whatever the caller has.
TOKEN_VARIABLES = ("RAY_AUTH_TOKEN", "RAY_AUTH_TOKEN_PATH", "RAY_ENABLE_K8S_TOKEN_AUTH")

# The probe: a GCS client that sends no token (RAY_AUTH_MODE=disabled) reads the cluster's key list. Exit 0:
# the cluster let it in; 3: it asked for a token; 2: anything else, its message on stderr.
PROBE = """
import sys
from ray._raylet import GcsClient
from ray.exceptions import AuthenticationError
try:
    GcsClient(address=sys.argv[1]).internal_kv_keys(b"", None, timeout=30)
except AuthenticationError:
    sys.exit(3)
except Exception as e:
    sys.exit(f"{type(e).__name__}: {e}")
"""


class ClusterError(Exception):
    """The cluster of --address cannot be used: unreachable, or it lets anyone in."""


def ray_version_ok(version):
    """Whether Ray `version` (as `ray.__version__` spells it) has token authentication."""
    try:
        return tuple(int(p) for p in version.split(".")[:2]) >= RAY_FLOOR
    except ValueError:
        return False


def local_cluster_env(work):
    """The variables of a private local cluster whose files are in `work`: its node address is loopback
    (LOOPBACK_ONLY: every gRPC server of the node, and the runtime-environment agent, then listen on
    127.0.0.1), and it requires the token written to `work/auth_token` (mode 0600, removed with `work`)."""
    token = os.path.join(work, "auth_token")
    fd = os.open(token, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    with os.fdopen(fd, "w") as f:
        f.write(secrets.token_hex(32))
    return {"RAY_AUTH_MODE": "token", "RAY_AUTH_TOKEN_PATH": token, **LOOPBACK_ONLY}


def host_port(address):
    """(host, port) of a `HOST:PORT` address (`[V6]:PORT` too), or a ClusterError."""
    host, sep, port = address.rpartition(":")
    host = host[1:-1] if host.startswith("[") and host.endswith("]") else host
    if not sep or not host or not port.isdigit() or "://" in address:
        raise ClusterError(f"--address {address}: give the head node's GCS address, HOST:PORT")
    return host, int(port)


def is_loopback(host):
    """Whether `host` (a name or an address) is this machine's loopback."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def requires_token(address):
    """Whether the cluster whose GCS is at `address` refuses a client without a token; a ClusterError when
    it cannot be reached."""
    host, port = host_port(address)
    try:
        socket.create_connection((host, port), timeout=10).close()
    except OSError as e:
        raise ClusterError(f"cannot reach the cluster at {address}: {e}")
    env = {k: v for k, v in os.environ.items() if k not in TOKEN_VARIABLES}
    env["RAY_AUTH_MODE"] = "disabled"
    try:
        probe = subprocess.run([sys.executable, "-c", PROBE, address], env=env, stdout=subprocess.DEVNULL,
                               stderr=subprocess.PIPE, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        raise ClusterError(f"the cluster at {address} did not answer within 120 s")
    if probe.returncode == 3:
        return True
    if probe.returncode == 0:
        return False
    last = probe.stderr.strip().splitlines()[-1:] or [f"exit code {probe.returncode}"]
    raise ClusterError(f"cannot ask the cluster at {address} whether it requires a token: {last[0]}")


def joined_cluster_env(address, insecure):
    """The variables under which the farm joins the cluster at `address`: RAY_AUTH_MODE=token (the caller's
    RAY_AUTH_TOKEN, RAY_AUTH_TOKEN_PATH or ~/.ray/auth_token gives the token) when the cluster requires one;
    RAY_AUTH_MODE=disabled when it does not and `insecure` (--insecure-cluster) allows that; else a
    ClusterError. A cluster on loopback is joined as one (LOOPBACK_ONLY), so that Ray keeps its address."""
    loopback = LOOPBACK_ONLY if is_loopback(host_port(address)[0]) else {}
    if requires_token(address):
        return {"RAY_AUTH_MODE": "token", **loopback}
    if not insecure:
        raise ClusterError(
            f"the cluster at {address} lets in clients without a token: anyone who reaches it can run commands "
            "as the user who started it. Start it with RAY_AUTH_MODE=token and give the farm its token "
            "(RAY_AUTH_TOKEN or RAY_AUTH_TOKEN_PATH), or pass --insecure-cluster to use it as it is")
    return {"RAY_AUTH_MODE": "disabled", **loopback}
