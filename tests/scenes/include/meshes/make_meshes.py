#!/usr/bin/env python3
"""Writes the meshes of tests/scenes/shape_ply.xml and shape_serialized.xml with the standard library only:
an icosphere (subdivided twice, unit normals) as binary PLY and ASCII PLY (with texture coordinates), and a
serialized file holding an octahedron (shape 0, no normals) and the icosphere (shape 1, with normals)."""
import math, struct, zlib

def icosphere(levels=2):
    t = (1 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
         (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
         (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        cache, nf = {}, []
        def mid(a, b):
            k = (min(a, b), max(a, b))
            if k not in cache:
                p = [(x + y) / 2 for x, y in zip(v[a], v[b])]
                n = math.sqrt(sum(c * c for c in p))
                v.append(tuple(c / n for c in p))
                cache[k] = len(v) - 1
            return cache[k]
        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    return v, f

def write_ply_binary(path, v, f):
    head = (f"ply\nformat binary_little_endian 1.0\ncomment icosphere, unit normals\nelement vertex {len(v)}\n"
            "property float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\n"
            f"property float nz\nelement face {len(f)}\nproperty list uchar int vertex_indices\nend_header\n")
    with open(path, "wb") as o:
        o.write(head.encode())
        for p in v:
            o.write(struct.pack("<6f", *p, *p))
        for t in f:
            o.write(struct.pack("<B3i", 3, *t))

def write_ply_ascii(path, v, f):
    with open(path, "w") as o:
        o.write(f"ply\nformat ascii 1.0\nelement vertex {len(v)}\nproperty float x\nproperty float y\n"
                f"property float z\nproperty float u\nproperty float v\nelement face {len(f)}\n"
                "property list uchar int vertex_indices\nend_header\n")
        for p in v:
            u = 0.5 + math.atan2(p[2], p[0]) / (2 * math.pi)
            o.write(f"{p[0]:.7f} {p[1]:.7f} {p[2]:.7f} {u:.6f} {0.5 - math.asin(p[1]) / math.pi:.6f}\n")
        for t in f:
            o.write(f"3 {t[0]} {t[1]} {t[2]}\n")

def serialized_shape(v, f, normals):
    flags = 0x1000 | (0x0001 if normals else 0)
    raw = struct.pack("<I", flags) + b"shape\0" + struct.pack("<QQ", len(v), len(f))
    raw += b"".join(struct.pack("<3f", *p) for p in v)
    if normals:
        raw += b"".join(struct.pack("<3f", *p) for p in v)
    raw += b"".join(struct.pack("<3I", *t) for t in f)
    return struct.pack("<HH", 0x041C, 4) + zlib.compress(raw)

def write_serialized(path, shapes):
    out, offsets = b"", []
    for s in shapes:
        offsets.append(len(out))
        out += s
    out += b"".join(struct.pack("<Q", o) for o in offsets) + struct.pack("<I", len(offsets))
    open(path, "wb").write(out)

v, f = icosphere()
write_ply_binary("icosphere.ply", v, f)
write_ply_ascii("icosphere_ascii.ply", v, f)
octa_v = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
octa_f = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
write_serialized("shapes.serialized", [serialized_shape(octa_v, octa_f, False), serialized_shape(v, f, True)])
