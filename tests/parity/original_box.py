#!/usr/bin/env python3
"""Writes the original demo's own box (data/models/box10_rounded-*.bin of
keaukraine/webgl-fur) as a glTF file for `fur render --mesh`, so that the
parity frames (docs/parity.md) draw the very vertices the original draws.

The original's files: -strides.bin, 8 little-endian floats a vertex
(position xyz, UV, normal xyz: FurRenderer.js's attribute pointers), and
-indices.bin, 16-bit triangle indices. The positions are kept as they are
(the demo's units and axes); the file says so in its asset and node.

    original_box.py ORIGINAL_DIR OUT.gltf
"""
import base64
import json
import struct
import sys


def main(argv):
    if len(argv) != 3:
        sys.stderr.write("usage: original_box.py ORIGINAL_DIR OUT.gltf\n")
        return 2
    root, out = argv[1], argv[2]
    strides_path = root + "/data/models/box10_rounded-strides.bin"
    indices_path = root + "/data/models/box10_rounded-indices.bin"
    with open(strides_path, "rb") as f:
        strides = f.read()
    with open(indices_path, "rb") as f:
        indices = f.read()
    if len(strides) % 32 != 0 or len(indices) % 6 != 0:
        sys.stderr.write(f"original_box.py: {strides_path} or {indices_path}: not 8 floats a vertex and "
                         "3 16-bit indices a triangle\n")
        return 1
    count = len(strides) // 32
    floats = struct.unpack(f"<{count * 8}f", strides)
    positions, uvs, normals = [], [], []
    for v in range(count):
        p = floats[v * 8: v * 8 + 8]
        positions += p[0:3]
        uvs += p[3:5]
        normals += p[5:8]
    index_count = len(indices) // 2
    largest = max(struct.unpack(f"<{index_count}H", indices))
    if largest >= count:
        sys.stderr.write(f"original_box.py: {indices_path}: index {largest} past the {count} vertices\n")
        return 1
    blobs = [struct.pack(f"<{len(positions)}f", *positions), struct.pack(f"<{len(normals)}f", *normals),
             struct.pack(f"<{len(uvs)}f", *uvs), indices + b"\0" * (-len(indices) % 4)]
    views, offset = [], 0
    for blob in blobs:
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(blob)})
        offset += len(blob)
    lo = [min(positions[k::3]) for k in range(3)]
    hi = [max(positions[k::3]) for k in range(3)]
    gltf = {
        "asset": {"version": "2.0", "generator": "Fur Studio tests/parity/original_box.py (the original demo's "
                  "box10_rounded, its own units and axes)"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "box10_rounded", "mesh": 0}],
        "meshes": [{"name": "box10_rounded", "primitives": [{
            "attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5126, "count": count, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": count, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": index_count, "type": "SCALAR"},
        ],
        "bufferViews": views,
        "buffers": [{"byteLength": offset, "uri": "data:application/octet-stream;base64," +
                     base64.b64encode(b"".join(blobs)).decode("ascii")}],
    }
    with open(out, "w") as f:
        json.dump(gltf, f)
    print(f"wrote {out}: {count} vertices, {index_count // 3} triangles, bounds {lo} .. {hi}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
