#!/usr/bin/env python3
"""Writes the texture maps of the bundled `painted_cel` look and of the map tests.

Run from the repository root: python3 scripts/make_map_textures.py
Only the standard library is used (zlib, struct), so the PNGs are reproducible byte for byte; the
files are committed, and toonc only reads them. Texture coordinates follow the mesh convention of
docs/shader-interface.md: u = x / width to the right, v = y / height downward (v = 0 is the top
row), so on the uv sphere v is the colatitude from the north pole.
"""
import math
import struct
import zlib


def write_png(path, width, height, channels, pixel):
    """pixel(x, y) -> tuple of `channels` values in [0, 1], sRGB-encoded for color maps."""
    rows = bytearray()
    for y in range(height):
        rows.append(0)  # filter: none
        for x in range(width):
            for c in pixel(x, y):
                rows.append(max(0, min(255, int(round(c * 255)))))
    color_type = {1: 0, 2: 4, 3: 2, 4: 6}[channels]

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    ihdr = struct.pack(">IIBBBBB", width, height, 8, color_type, 0, 0, 0)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def lerp(a, b, t):
    return tuple(x + (y - x) * t for x, y in zip(a, b))


def smooth(e0, e1, x):
    t = max(0.0, min(1.0, (x - e0) / (e1 - e0)))
    return t * t * (3 - 2 * t)


def uv(x, y, size):
    return (x + 0.5) / size, (y + 0.5) / size


SIZE = 64


def base(x, y):
    """A peach surface with a soft rust belt below the equator, a little warmer on one side.
    No fine detail along u: near the sphere's poles a pixel covers every longitude, and how a
    GPU picks the mip level there is its own approximation (docs/shading-model.md, "Maps")."""
    u, v = uv(x, y, SIZE)
    belt = math.exp(-(((v - 0.62) / 0.12) ** 2))
    warm = 0.96 + 0.04 * math.cos(2 * math.pi * u)
    c = lerp((0.95, 0.79, 0.69), (0.78, 0.35, 0.27), belt)
    return tuple(ch * warm for ch in c)


def shade(x, y):
    """Painted shadows: violet on one side of the object, teal on the other."""
    u, _ = uv(x, y, SIZE)
    return lerp((0.60, 0.51, 0.80), (0.45, 0.62, 0.78), 0.5 + 0.5 * math.sin(2 * math.pi * u))


def control(x, y):
    """R: shading shift (0.5 = none): a painted shadow under the belt, lit cap on top.
    G: specular mask: highlights on the upper half only. B: rim mask, full. A: 1."""
    _, v = uv(x, y, SIZE)
    shift = 0.5 + 0.25 * (1 - smooth(0.10, 0.30, v)) - 0.35 * smooth(0.62, 0.80, v)
    spec = 1 - smooth(0.45, 0.60, v)
    return (shift, spec, 1.0, 1.0)


def normal(x, y):
    """Soft horizontal ridges: the normal tilts toward +v and -v (tangent space, +Y = image up)."""
    _, v = uv(x, y, SIZE)
    tilt = 0.35 * math.sin(2 * math.pi * 6 * v)
    nx, ny = 0.0, tilt
    nz = math.sqrt(1 - ny * ny)
    return (nx * 0.5 + 0.5, ny * 0.5 + 0.5, nz * 0.5 + 0.5)


def emission(x, y):
    """A glowing band around the equator."""
    _, v = uv(x, y, SIZE)
    g = math.exp(-(((v - 0.45) / 0.03) ** 2))
    return (g * 1.0, g * 0.6, g * 0.2)


if __name__ == "__main__":
    write_png("style_presets/textures/painted_cel_base.png", SIZE, SIZE, 3, base)
    write_png("style_presets/textures/painted_cel_shade.png", SIZE, SIZE, 3, shade)
    write_png("style_presets/textures/painted_cel_control.png", SIZE, SIZE, 4, control)
    write_png("tests/golden/inputs/textures/base.png", SIZE, SIZE, 3, base)
    write_png("tests/golden/inputs/textures/shade.png", SIZE, SIZE, 3, shade)
    write_png("tests/golden/inputs/textures/control.png", SIZE, SIZE, 4, control)
    write_png("tests/golden/inputs/textures/ridges_normal.png", SIZE, SIZE, 3, normal)
    write_png("tests/golden/inputs/textures/glow_band.png", SIZE, SIZE, 3, emission)
    write_png("tests/golden/inputs/textures/gray_alpha.png", 8, 8, 2, lambda x, y: (0.5, 1.0))
