//! The listening sockets of a set of processes, read from Linux's `/proc`: each process's socket inodes
//! (`/proc/PID/fd/*` -> `socket:[INODE]`) matched with the kernel's socket tables (`/proc/net/tcp`, `tcp6`,
//! `udp`, `udp6`, whose addresses are hex in the kernel's byte order). A TCP socket listens in state `0A`; a
//! UDP socket does when it is bound to a port and connected to nothing.

use std::collections::{HashMap, HashSet};
use std::net::{IpAddr, Ipv4Addr, Ipv6Addr};

/// A socket that accepts connections or datagrams.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Listener {
    /// `tcp`, `tcp6`, `udp` or `udp6`: the table it is in.
    pub table: &'static str,
    /// The local address it is bound to.
    pub ip: IpAddr,
    /// The local port.
    pub port: u16,
    /// The PID of a process holding it.
    pub pid: u32,
    /// That process's name (`/proc/PID/comm`).
    pub name: String,
}

impl Listener {
    /// Whether only this machine can reach it: bound to 127.0.0.0/8, ::1 or an IPv4-mapped loopback address.
    pub fn is_loopback(&self) -> bool {
        match self.ip {
            IpAddr::V4(v4) => v4.is_loopback(),
            IpAddr::V6(v6) => v6.is_loopback() || v6.to_ipv4_mapped().is_some_and(|v4| v4.is_loopback()),
        }
    }
}

/// The PIDs of `root` and of all its descendants now alive (from the parent PIDs of `/proc/PID/stat`).
pub fn process_tree(root: u32) -> Vec<u32> {
    let mut children: HashMap<u32, Vec<u32>> = HashMap::new();
    for pid in all_pids() {
        let Ok(stat) = std::fs::read_to_string(format!("/proc/{pid}/stat")) else { continue };
        // The name in parentheses may hold spaces; the fields after its closing parenthesis do not.
        let Some(after) = stat.rfind(')').map(|i| &stat[i + 1..]) else { continue };
        if let Some(ppid) = after.split_whitespace().nth(1).and_then(|p| p.parse::<u32>().ok()) {
            children.entry(ppid).or_default().push(pid);
        }
    }
    let mut tree = vec![root];
    let mut i = 0;
    while i < tree.len() {
        tree.extend(children.get(&tree[i]).into_iter().flatten().copied());
        i += 1;
    }
    tree
}

/// The listening sockets the processes `pids` hold.
pub fn listeners(pids: &[u32]) -> Vec<Listener> {
    let mut held: HashMap<u64, u32> = HashMap::new();
    for &pid in pids {
        let Ok(fds) = std::fs::read_dir(format!("/proc/{pid}/fd")) else { continue };
        for fd in fds.flatten() {
            let Ok(link) = std::fs::read_link(fd.path()) else { continue };
            let link = link.to_string_lossy();
            if let Some(inode) = link.strip_prefix("socket:[").and_then(|l| l.strip_suffix(']')) {
                if let Ok(inode) = inode.parse() {
                    held.entry(inode).or_insert(pid);
                }
            }
        }
    }
    let mut found = Vec::new();
    let mut seen = HashSet::new();
    for table in ["tcp", "tcp6", "udp", "udp6"] {
        let Ok(text) = std::fs::read_to_string(format!("/proc/net/{table}")) else { continue };
        for row in text.lines().skip(1) {
            let Some((ip, port, inode)) = listening_row(table, row) else { continue };
            if let Some(&pid) = held.get(&inode) {
                if seen.insert(inode) {
                    let name = std::fs::read_to_string(format!("/proc/{pid}/comm")).unwrap_or_default();
                    found.push(Listener { table, ip, port, pid, name: name.trim().to_string() });
                }
            }
        }
    }
    found
}

/// The local address, port and inode of a row of `/proc/net/TABLE` if the socket listens.
fn listening_row(table: &str, row: &str) -> Option<(IpAddr, u16, u64)> {
    let f: Vec<&str> = row.split_whitespace().collect();
    let (local, remote, state, inode) = (f.get(1)?, f.get(2)?, f.get(3)?, f.get(9)?.parse().ok()?);
    let (ip, port) = local.split_once(':')?;
    let port = u16::from_str_radix(port, 16).ok()?;
    let listens = if table.starts_with("tcp") {
        *state == "0A"
    } else {
        *state == "07" && port != 0 && remote.split_once(':').is_some_and(|(_, p)| p == "0000")
    };
    listens.then_some((kernel_ip(ip)?, port, inode))
}

/// An address as `/proc/net` prints it: 32-bit words in hex, each in the machine's byte order.
fn kernel_ip(hex: &str) -> Option<IpAddr> {
    let words: Option<Vec<u32>> =
        (0..hex.len() / 8).map(|i| u32::from_str_radix(hex.get(8 * i..8 * i + 8)?, 16).ok()).collect();
    let bytes: Vec<u8> = words?.iter().flat_map(|w| w.to_ne_bytes()).collect();
    match bytes.len() {
        4 => Some(IpAddr::V4(Ipv4Addr::new(bytes[0], bytes[1], bytes[2], bytes[3]))),
        16 => Some(IpAddr::V6(Ipv6Addr::from(<[u8; 16]>::try_from(bytes).ok()?))),
        _ => None,
    }
}

fn all_pids() -> Vec<u32> {
    std::fs::read_dir("/proc")
        .map(|es| es.filter_map(|e| e.ok()?.file_name().to_str()?.parse().ok()).collect())
        .unwrap_or_default()
}
