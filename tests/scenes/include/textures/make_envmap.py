#!/usr/bin/env python3
"""Writes sky.exr and sky.png, the environment map of tests/scenes/emitter_envmap*.xml, with the standard library only
(an uncompressed scanline OpenEXR of 32-bit float R, G, B): 64x32 pixels in Mitsuba's latitude-longitude
layout (row 0 at the +y pole), a blue sky brightening towards the horizon, a dark brown ground, a bright sun
of 3x2 pixels at 50 degrees from the zenith and a red patch on the horizon, so that a wrong orientation, a
wrong half-pixel offset or a missed sun shows. sky.png holds the same pixels sRGB-encoded in 8 bits (clipped
at 1), for the sRGB decoding of 8-bit maps."""
import math, struct, zlib

W, H = 64, 32

def pixel(x, y):
    theta = math.pi * y / (H - 1)
    phi = 2 * math.pi * (x + 0.5) / W
    if 21 <= x <= 23 and 9 <= y <= 10:
        return (60.0, 54.0, 42.0)
    if 44 <= x <= 47 and y == 15:
        return (1.5, 0.1, 0.05)
    if theta < math.pi / 2:
        c = math.cos(theta)
        return (0.25 + 0.5 * (1 - c), 0.4 + 0.4 * (1 - c), 0.9 + 0.1 * (1 - c))
    return (0.12 + 0.03 * math.sin(3 * phi), 0.08, 0.04)

def attr(name, kind, data):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(data)) + data

def write_exr(path):
    channels = b"".join(c.encode() + b"\0" + struct.pack("<iBBBBii", 2, 0, 0, 0, 0, 1, 1) for c in "BGR") + b"\0"
    box = struct.pack("<iiii", 0, 0, W - 1, H - 1)
    header = (struct.pack("<ii", 20000630, 2)
              + attr("channels", "chlist", channels)
              + attr("compression", "compression", b"\0")
              + attr("dataWindow", "box2i", box)
              + attr("displayWindow", "box2i", box)
              + attr("lineOrder", "lineOrder", b"\0")
              + attr("pixelAspectRatio", "float", struct.pack("<f", 1.0))
              + attr("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0))
              + attr("screenWindowWidth", "float", struct.pack("<f", 1.0))
              + b"\0")
    line_bytes = 3 * 4 * W
    first = len(header) + 8 * H
    offsets = b"".join(struct.pack("<Q", first + y * (8 + line_bytes)) for y in range(H))
    lines = b""
    for y in range(H):
        px = [pixel(x, y) for x in range(W)]
        data = b"".join(struct.pack("<%df" % W, *[p[c] for p in px]) for c in (2, 1, 0))
        lines += struct.pack("<ii", y, len(data)) + data
    with open(path, "wb") as f:
        f.write(header + offsets + lines)

def srgb(c):
    c = min(max(c, 0.0), 1.0)
    return round(255 * (12.92 * c if c <= 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055))

def write_png(path):
    raw = b"".join(b"\0" + bytes(srgb(c) for x in range(W) for c in pixel(x, y)) for y in range(H))
    chunk = lambda kind, data: (struct.pack(">I", len(data)) + kind + data
                                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 2, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(png)

if __name__ == "__main__":
    write_exr("sky.exr")
    write_png("sky.png")
