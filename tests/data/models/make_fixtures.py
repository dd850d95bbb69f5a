#!/usr/bin/env python3
"""make_fixtures.py — writes the good glTF fixtures of tests/assets.

Run from anywhere: python3 tests/data/models/make_fixtures.py
The files are committed; rerun only to change them (the output is
deterministic). What each one holds, and what the tests expect of it:

external/scene.gltf  buffers in external files whose URIs need decoding:
    "my%20buffer.bin" (the file "my buffer.bin") and "plus+sign.bin" (a '+'
    stays a '+'; tinygltf's own decoder would look for "plus sign.bin"); the
    base colour texture "checker texture.png" (a literal space). Scenes:
    scene 0 = [node 3], scene 1 = [node 0, node 2, node 3], "scene": 1.
    node 0: translation (1,2,3), rotation 90 deg about z stored x,y,z,w as
            (0, 0, 0.7071068, 0.7071068), scale 2, children [1]
    node 1: a matrix translating by (10,0,0), mesh 0
    node 2: translation (0,0,-5), mesh 0 (a second user of mesh 0)
    node 3: mesh 1
    mesh 0: one indexed triangle (0,0,0) (1,0,0) (0,1,0), normals +z,
            texcoords, material 0 (factor (1,0.5,0.25,1), the texture)
    mesh 1: two non-indexed triangles in the plane y=0, no normals (+y)
embedded.gltf  everything in data: URIs: one non-indexed triangle
    (0,0,0) (1,0,0) (0,1,0) without normals, under a node rotated 90 deg
    about x (normal expected (0,-1,0)); texcoords; a 2x2 PNG texture
    red, green / blue, white at alpha 128.
binary.glb  GLB with a BIN chunk: a triangle strip of 4 vertices with
    UNSIGNED_BYTE indices, normals +z, under a mirroring node (scale
    (-1,1,1)); an 8x8 grey (200) JPEG in a bufferView; no scenes (all root
    nodes are drawn).
bad/zip_bomb.png  a 1x1 RGBA PNG whose IDAT inflates to 64 MiB: decoding it
    must fail on the allocation limit, not allocate the 64 MiB (a seed of
    the bad-input corpus).
"""
import base64
import json
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
S = 0.7071068


def floats(values):
    return struct.pack("<%df" % len(values), *values)


def pad4(data, byte=b"\0"):
    return data + byte * (-len(data) % 4)


def png(width, height, rgba_rows):
    def chunk(kind, payload):
        body = kind + payload
        return struct.pack(">I", len(payload)) + body + struct.pack(">I", zlib.crc32(body))
    raw = b"".join(b"\0" + bytes(row) for row in rgba_rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def grey_jpeg(value):
    """A baseline 8x8 greyscale JPEG of one flat value: all-ones quantisation,
    only a DC coefficient, and one-symbol Huffman tables (1-bit codes)."""
    def segment(marker, payload):
        return struct.pack(">BBH", 0xFF, marker, len(payload) + 2) + payload
    dc = 8 * (value - 128)            # the forward DCT of a flat block
    category = max(dc, -dc).bit_length()
    bits = "0"                         # the DC table's only code: this category
    bits += format(dc if dc >= 0 else dc + (1 << category) - 1, "0%db" % category)
    bits += "0"                        # the AC table's only code: end of block
    bits += "1" * (-len(bits) % 8)
    scan = bytes(int(bits[i:i + 8], 2) for i in range(0, len(bits), 8)).replace(b"\xff", b"\xff\x00")
    one_code = bytes([1] + [0] * 15)
    return (b"\xff\xd8"
            + segment(0xDB, b"\x00" + b"\x01" * 64)
            + segment(0xC0, struct.pack(">BHHB", 8, 8, 8, 1) + b"\x01\x11\x00")
            + segment(0xC4, b"\x00" + one_code + bytes([category]))
            + segment(0xC4, b"\x10" + one_code + b"\x00")
            + segment(0xDA, b"\x01\x01\x00\x00\x3f\x00")
            + scan + b"\xff\xd9")


def data_uri(mime, data):
    return "data:%s;base64,%s" % (mime, base64.b64encode(data).decode())


def write(path, data):
    full = os.path.join(HERE, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    with open(full, "wb") as f:
        f.write(data)


def dump(doc):
    return json.dumps(doc, indent=1, sort_keys=False).encode() + b"\n"


def external():
    tri = floats([0, 0, 0, 1, 0, 0, 0, 1, 0])
    normals = floats([0, 0, 1] * 3)
    uvs = floats([0, 0, 1, 0, 0, 1])
    indices = pad4(struct.pack("<3H", 0, 1, 2))
    buffer0 = tri + normals + uvs + indices
    plane = floats([0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 1])
    write("external/my buffer.bin", buffer0)
    write("external/plus+sign.bin", plane)
    write("external/checker texture.png",
          png(2, 2, [[255, 255, 255, 255, 0, 0, 0, 255], [0, 0, 0, 255, 255, 255, 255, 255]]))
    doc = {
        "asset": {"version": "2.0", "generator": "gimbal make_fixtures.py"},
        "scene": 1,
        "scenes": [{"nodes": [3]}, {"nodes": [0, 2, 3]}],
        "nodes": [
            {"name": "parent", "translation": [1, 2, 3], "rotation": [0, 0, S, S], "scale": [2, 2, 2],
             "children": [1]},
            {"name": "child", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 0, 0, 1], "mesh": 0},
            {"name": "second user of mesh 0", "translation": [0, 0, -5], "mesh": 0},
            {"name": "plane", "mesh": 1},
        ],
        "meshes": [
            {"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                             "indices": 3, "material": 0}]},
            {"primitives": [{"attributes": {"POSITION": 4}}]},
        ],
        "materials": [{"name": "checker", "pbrMetallicRoughness": {
            "baseColorFactor": [1, 0.5, 0.25, 1], "baseColorTexture": {"index": 0},
            "metallicFactor": 0, "roughnessFactor": 0.8}, "doubleSided": True}],
        "textures": [{"source": 0}],
        "images": [{"uri": "checker texture.png"}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": 3, "type": "SCALAR"},
            {"bufferView": 4, "componentType": 5126, "count": 6, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 0, 1]},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 36},
            {"buffer": 0, "byteOffset": 72, "byteLength": 24},
            {"buffer": 0, "byteOffset": 96, "byteLength": 6},
            {"buffer": 1, "byteOffset": 0, "byteLength": 72},
        ],
        "buffers": [
            {"uri": "my%20buffer.bin", "byteLength": len(buffer0)},
            {"uri": "plus+sign.bin", "byteLength": len(plane)},
        ],
    }
    write("external/scene.gltf", dump(doc))


def embedded():
    data = floats([0, 0, 0, 1, 0, 0, 0, 1, 0]) + floats([0, 0, 1, 0, 0, 1])
    image = png(2, 2, [[255, 0, 0, 255, 0, 255, 0, 255], [0, 0, 255, 255, 255, 255, 255, 128]])
    doc = {
        "asset": {"version": "2.0", "generator": "gimbal make_fixtures.py"},
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "turned 90 deg about x", "rotation": [S, 0, 0, S], "mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        "textures": [{"source": 0}],
        "images": [{"uri": data_uri("image/png", image)}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
        ],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
        "buffers": [{"uri": data_uri("application/octet-stream", data), "byteLength": len(data)}],
    }
    write("embedded.gltf", dump(doc))


def binary():
    positions = floats([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0])
    normals = floats([0, 0, 1] * 4)
    indices = pad4(bytes([0, 1, 2, 3]))
    jpeg = pad4(grey_jpeg(200))
    bin_chunk = positions + normals + indices + jpeg
    doc = {
        "asset": {"version": "2.0", "generator": "gimbal make_fixtures.py"},
        "nodes": [{"name": "mirror", "scale": [-1, 1, 1], "mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2,
                                    "mode": 5, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        "textures": [{"source": 0}],
        "images": [{"bufferView": 3, "mimeType": "image/jpeg"}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5121, "count": 4, "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 48},
            {"buffer": 0, "byteOffset": 48, "byteLength": 48},
            {"buffer": 0, "byteOffset": 96, "byteLength": 4},
            {"buffer": 0, "byteOffset": 100, "byteLength": len(jpeg)},
        ],
        "buffers": [{"byteLength": len(bin_chunk)}],
    }
    text = pad4(json.dumps(doc, separators=(",", ":")).encode(), b" ")
    body = (struct.pack("<II", len(text), 0x4E4F534A) + text
            + struct.pack("<II", len(bin_chunk), 0x004E4942) + bin_chunk)
    write("binary.glb", struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)


def zip_bomb():
    def chunk(kind, payload):
        body = kind + payload
        return struct.pack(">I", len(payload)) + body + struct.pack(">I", zlib.crc32(body))
    idat = zlib.compress(b"\0" * (64 << 20), 9)
    write("bad/zip_bomb.png", b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 6, 0, 0, 0))
          + chunk(b"IDAT", idat) + chunk(b"IEND", b""))


if __name__ == "__main__":
    zip_bomb()
    external()
    embedded()
    binary()
