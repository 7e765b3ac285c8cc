#!/usr/bin/env python3
"""Writes the bitmaps of tests/scenes/, with the standard library only:
- grid.png (tests/scenes/bsdf_textured.xml): 32x16 8-bit sRGB pixels, a coloured ramp in u (red) and v (green)
  over a blue-and-white grid, with a dark notch in the corner at row 0, column 0, so that a flipped or
  transposed lookup, a wrong half-texel offset or a missed sRGB decoding shows;
- normals.png and bumps.png (tests/scenes/bsdf_normalmap.xml): a 32x32 normal map of 4x4 domes, tilted
  towards +u more than +v so that a swapped or mirrored tangent shows, and a 32x32 grey height field of
  ridges along v with a bump in one corner, for `raw` reading."""
import math, struct, zlib

W, H = 32, 16

def pixel(x, y):
    if x < 4 and y < 3:
        return (10, 10, 10)
    if x % 8 == 0 or y % 4 == 0:
        return (235, 235, 235)
    return (int(40 + 200 * x / (W - 1)), int(30 + 200 * y / (H - 1)), 150)

def normal(x, y):
    """A dome per 8x8 cell, its slope 0.8 along u and 0.5 along v, encoded (n + 1) / 2."""
    cx, cy = (x % 8 + 0.5) / 4 - 1, (y % 8 + 0.5) / 4 - 1
    n = (0.8 * cx, 0.5 * cy, 1.0)
    l = math.sqrt(sum(c * c for c in n))
    return tuple(int(round(255 * (c / l + 1) / 2)) for c in n)

def height(x, y):
    h = 0.5 + 0.35 * math.sin(2 * math.pi * x / 8)
    if x >= 24 and y >= 24:
        h += 0.1 * (4 - abs(x - 27.5)) * (4 - abs(y - 27.5)) / 16
    return (max(0, min(255, int(round(255 * h)))),)

def write_png(path, w, h, channels, pixel):
    rows = b"".join(b"\0" + bytes(c for x in range(w) for c in pixel(x, y)) for y in range(h))
    chunk = lambda kind, data: (struct.pack(">I", len(data)) + kind + data
                                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    colour = {1: 0, 3: 2}[channels]
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, colour, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(png)

if __name__ == "__main__":
    write_png("grid.png", W, H, 3, pixel)
    write_png("normals.png", 32, 32, 3, normal)
    write_png("bumps.png", 32, 32, 1, height)
